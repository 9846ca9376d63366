/* aniso_cache.h - anisotropic texture filtering with cached ellipse coefficients.
   Single-file C99 library, no dependencies beyond the C library and libm.
   MIT license or public domain (your choice): see the end of this file.

   WHAT IT IS
   Heckbert's Elliptical Weighted Average (EWA) filter gives every screen pixel an
   ellipse in the texture: A U^2 + B U V + C V^2 = F. Computing A, B, C, F per pixel
   costs a dozen multiplications and several divisions. Romaniuk and Dudnyk (2016)
   observed that when many polygons share one projective map (a floor, a road, a
   wall), the coefficients depend only on the pixel position, so their intermediate
   results can be cached. This library implements their three caches, the two
   uncached baselines, and one more cache of ours (ANISO_CACHE_SEPARABLE), in float
   and double, plus a mip-mapped texture and the filters that consume the ellipses.

   BUILDING
   In exactly one C or C++ file:
       #define ANISO_CACHE_IMPLEMENTATION
       #include "aniso_cache.h"
   Every other file includes the header without the define. Link with -lm.

   CONFIGURATION (define before the #include that has ANISO_CACHE_IMPLEMENTATION)
       ANISO_CACHE_STATIC      every function static (private to that file)
       ANISO_MALLOC(size)      allocator; define ANISO_FREE(ptr) with it (both or neither)
       ANISO_FREE(ptr)         (per object, a caller's allocator with a user pointer: the
                               _with inits, see MEMORY AND THREADS)
       ANISO_ASSERT(x)         internal consistency checks (default: assert from <assert.h>)
       ANISO_MAX_DIMENSION     largest width or height accepted (default 16384)
       ANISO_NO_SIMD           the portable scalar code only (see SIMD below)
       ANISO_NO_DISPATCH       no run-time dispatch on x86-64: the compiler's flags alone choose (SIMD)
       ANISO_CACHE_HEADER_FILE this file's name where it is not "aniso_cache.h" (a dispatched build
                               includes itself: SIMD)
       ANISO_NO_AVX512         no AVX-512 kernels: AVX2's where the target has AVX2
       ANISO_NO_AVX2           no AVX2 nor AVX-512 kernels: SSE2's (implies ANISO_NO_AVX512)
       ANISO_NO_FMA            no fused multiply-add of the library's own (by default its vector helpers
                               fuse a * b + c where the target has FMA); with the compiler's contraction
                               off too (-ffp-contract=off in gcc and clang; gcc's -std=c* modes are off
                               already) an FMA target's build computes what the same kernels do without FMA
       ANISO_NO_CLOCK          no <time.h>: aniso_choose_method's MEASURE acts as
                               ESTIMATE (embedded builds without a clock)
       ANISO_FLOAT_ONLY        per-pixel work in float (see FLOAT-ONLY): automatic on
                               Cortex-M (a double FPU's M7 too: the faster path there);
                               define it for other single-precision FPUs (ESP32-S3)
       ANISO_NO_FLOAT_ONLY     the double per-pixel path on Cortex-M, as on other targets
       ANISO_SPAN_CHUNK        pixels a span call works on at once (8 to 64, a multiple
                               of 8; 64, or 16 in float-only builds): its stack
       ANISO_NO_TRILINEAR, ANISO_NO_ANISOTROPIC, ANISO_NO_EWA_FAST, ANISO_NO_EWA
                               that filter left out of the code (NEAREST and BILINEAR
                               stay): a sampler that asks for it gets the next kept one
                               in EWA, EWA_FAST, ANISOTROPIC, TRILINEAR, BILINEAR; all
                               four: the levels' choice and the plans go too (the
                               magnification test and the texture builds stay)
       ANISO_NO_CLASSIC, ANISO_NO_ACCELERATED, ANISO_NO_CACHE_ELLIPSE, ANISO_NO_CACHE_NUMERATORS,
       ANISO_NO_CACHE_NUMERATORS_DENOMINATORS, ANISO_NO_CACHE_SEPARABLE
                               that method left out of the code: aniso_cache_init
                               refuses it (ANISO_ERROR_UNSUPPORTED, the cache untouched),
                               aniso_cache_bytes gives 0, aniso_choose_method picks among
                               the others
       ANISO_NO_DOUBLE_CACHE   no ANISO_DOUBLE caches (refused the same way); the double
                               query, aniso_cache_ellipse_span_d, widens a float cache's
       ANISO_NO_PYRAMID        no pyramid builder: a texture keeps the levels it is given
                               (aniso_texture_init_rgba8 and _rgba32f: level 0 alone), as
                               a short view does, and aniso_texture_storage_bytes counts
                               level 0 (what NEAREST and BILINEAR read)

   USAGE
       aniso_map map;                       // screen (x, y) -> texture (u, v)
       aniso_map_from_quad(&map, screen_xy, tex_uv);
       aniso_cache cache;                   // may live on the stack
       aniso_cache_init(&cache, ANISO_CACHE_SEPARABLE, ANISO_FLOAT, &map, width, height);
       aniso_texture tex;                   // copies the pixels, builds the pyramid
       aniso_texture_init_rgba8(&tex, pixels, tex_w, tex_h, 0, 1);   // 1: sRGB bytes
       aniso_sampler sampler;
       aniso_sampler_default(&sampler);     // EWA, repeat, max anisotropy 16
       for (y = 0; y < height; y++)         // per scanline, from any thread
         aniso_shade_span_rgba8(&cache, &tex, &sampler, y, 0, width, frame + 4 * width * y, 1);
       // next frame: rebuilds only what the new map changed (nothing for a scroll)
       aniso_cache_update(&cache, &next_map, width, height);
       ...
       aniso_texture_free(&tex);
       aniso_cache_free(&cache);
   The ellipses alone: aniso_cache_ellipse_span(&cache, y, x0, count, ellipses).
   A triangle mesh: each triangle drawn with perspective-correct interpolation has its
   own projective map, aniso_map_from_triangle(&map, screen_xy, inv_w, tex_uv); shade
   its spans through a cache over its bounding box (aniso_cache_init_rect): a live
   method (ANISO_ACCELERATED, nothing built) for small triangles, ANISO_CACHE_SEPARABLE
   for large ones (examples/mesh.c measures where they break even). A rasterizer with
   its own (u, v) and derivatives: aniso_ellipse_from_derivatives, then aniso_sample_n.

   WHAT IS WHERE (the header reads in the order the data flows)
     the map             aniso_map_from_quad, aniso_map_from_plane (a 3D camera),
                         aniso_map_from_triangle (a mesh's triangle), aniso_map_uv,
                         aniso_map_scroll
     coefficients        aniso_cache_init / _init_rect (and their _with), _update, _free,
                         the ellipse queries, aniso_cache_bytes,
                         aniso_ellipse_from_derivatives (a caller's own Jacobian)
     texture, pyramid    aniso_texture_init_rgba8 / _rgba32f (and their _with), the caller's
                         own mip chain (_rgba8_mips_with / _rgba32f_mips_with), another
                         storage (_mips_as_with), texels read in place
                         (aniso_texture_view_mips_with), aniso_texture_free
     filters             aniso_sampler_default, aniso_sample. The implementation: the vector
                         layer (aniso_simd_name), the cache's kernels in lanes, texels and
                         wraps, the footprint, a chunk's coordinates and footprints, the
                         level of detail, then a section per filter family (NEAREST to
                         TRILINEAR, the probes, EWA), each its scalar code first, its lane
                         kernels after it
     outputs             a chunk's linear floats to RGBA8 (sRGB or linear) and RGB565
     the lean path       the scalar builds' NEAREST, BILINEAR and TRILINEAR from the
                         coordinates alone, their integer blends straight to the codes
     spans               aniso_shade_span, _rgba8, _rgb565 (what a rasterizer
                         calls per scanline: coordinates, ellipses and filtering),
                         aniso_sample_n (the caller's coordinates and ellipses)
     choosing a method   aniso_choose_method (last: it plans over the rest)
     runtime dispatch    aniso_simd_cap; a default x86-64 build's passes, cpuid, the choice
   Each section's declarations carry their own documentation.

   CONVENTIONS
   - Screen: x to the right, y down, row 0 at the top. Pixel (x, y) covers
     [x, x+1) x [y, y+1); its values are those at its centre (x + 0.5, y + 0.5).
   - Texture coordinates are normalized: u = 1 is one texture width, v = 1 one
     texture height; texel (i, j) is centred at ((i + 0.5)/w, (j + 0.5)/h); texture
     row j = 0 is the first row in memory.
   - The map is u = (a x + b y + c) / Dn, v = (d x + e y + f) / Dn with
     Dn = g x + h y + i. Where Dn <= 0 the pixel sees the plane at or beyond the
     horizon (or behind the eye): it has no footprint.
   - Derivatives are the exact (analytic) Jacobian of the map at the pixel centre.
     With the numerators (the paper's, corrected: errata 2 and 4)
         n1(y) = a i - c g + (a h - b g) y     du/dx = n1 / Dn^2
         n2(y) = d i - f g + (d h - e g) y     dv/dx = n2 / Dn^2
         n3(x) = b i - c h + (b g - a h) x     du/dy = n3 / Dn^2
         n4(x) = e i - f h + (e g - d h) x     dv/dy = n4 / Dn^2
     the ellipse coefficients are the paper's formula (2) with F's sign corrected:
         A = (n2^2 + n4^2) / Dn^4,  B = -2 (n1 n2 + n3 n4) / Dn^4,
         C = (n1^2 + n3^2) / Dn^4,  F = det(map)^2 / Dn^6 = (Ux Vy - Uy Vx)^2
     in normalized texture units. F is computed from the determinant (errata 5),
     so it is positive at every valid pixel however eccentric the ellipse. No
     reconstruction term is added here; the filters add it, in texel units.
   - A pixel with no valid footprint gets the invalid ellipse A = B = C = F = 0:
     Dn <= 0, or a coefficient that would not be finite in the chosen precision.

   THE METHODS (extra memory for a w x h cache, float / double)
     ANISO_CLASSIC                        0 / 0      u, v and the four derivatives per
                                                     pixel from the map, quotient rule
     ANISO_ACCELERATED                    0 / 0      row numerators once per row, column
                                                     numerators and Dn per pixel
     ANISO_CACHE_ELLIPSE          (paper 1)  16wh / 32wh        A, B, C, F per pixel
     ANISO_CACHE_NUMERATORS       (paper 2)  8(w+h) / 16(w+h)   n1, n2 per row, n3, n4
                                                                per column; Dn live
     ANISO_CACHE_NUMERATORS_DENOMINATORS (3) 8(w+h)+4wh / 16(w+h)+8wh   method 2 plus
                                                                Dn per pixel
     ANISO_CACHE_SEPARABLE        (ours)     12(w+h) / 24(w+h)  the row and column parts
                                  of A, B, C Dn^4 (errata 5): n2^2, -2 n1 n2, n1^2 per
                                  row and n4^2, -2 n3 n4, n3^2 per column; Dn live
   aniso_cache_bytes() returns exactly these figures, and they are exactly what the
   cache allocates (one allocation per cache; none for the first two methods).
   Every method gives the same coefficients to its precision's rounding: they differ
   only in what they keep and what they compute per pixel.

   ACCURACY
   Error measure: |dA|, |dB|, |dC| over (|A| + |C|), |dF| over ((|A| + |C|)/2)^2,
   against exact arithmetic. At every pixel whose centre lies at least 2 pixels in
   front of the horizon: at most 1e-4 for float and 1e-9 for double. Dn is the one
   ill-conditioned quantity: it vanishes at the horizon while its terms g x, h y, i
   do not. Every method evaluates it in double, float caches too, so its relative
   error is about k * 1.1e-16 with k = (|g x| + |h y| + |i|) / |Dn|, and A, B, C, F
   inherit at most 6 k of it. 2 pixels from the horizon k is about the distance to
   the screen origin in pixels: the double bound holds while k < 1e6, i.e. for any
   rectangle within a few hundred thousand pixels of the origin; beyond, the error
   grows in proportion to k. Closer to the horizon every value is finite and either
   valid (F > 0) or the invalid ellipse. Results do not depend on how a row is split
   into spans (see DETERMINISM). Builds that contract a * b + c into one FMA (gcc's
   default in GNU modes, clang with -march=native) round differently from builds that
   do not (-ffp-contract=off): their values differ in the last bits, within the bounds above. -ffast-math
   voids these promises (spans cut differently may then differ; the SIMD code's
   finiteness tests may be removed).

   DYNAMIC CACHING
   aniso_cache_update() compares the new map with what the cache was built from,
   group by group (row terms, column terms, denominators), and rebuilds only the
   groups that changed, keeping what a new size leaves valid. A map that differs only
   by a translation of (u, v), a texture scroll (see aniso_map_scroll), leaves every
   derivative unchanged: nothing is rebuilt. aniso_cache_last_rebuild() says what the
   last init or update computed (ANISO_REBUILT_* bits), aniso_cache_last_rebuild_counts()
   how many rows, columns and pixels.

   MEMORY AND THREADS
   The caller owns every struct (they may live on the stack); the library owns the
   memory behind a cache or texture (one block each) and frees it in aniso_cache_free()
   and aniso_texture_free(). The rules of that block:
   - init does not read what the struct held: init over a live cache or texture leaks
     its block (free it first); init into garbage is fine.
   - a failed init leaves the struct exactly as it was (garbage stays garbage).
   - a by-value copy shares the block: free one of the two, once, and use neither after.
   - a view (aniso_texture_view_mips_with) reads the caller's texels, which must outlive it
     unchanged; its block holds only its tables.
   - free is safe on a zeroed (= {0}), freed or successfully initialized struct only;
     free zeroes it, so a second free does nothing. (Given a never-initialized struct,
     free and the queries see no cache or texture unless its garbage happens to hold
     1 in the private initialized field: do not rely on it.)
   Memory with a context: each init's _with form (aniso_cache_init_with / _init_rect_with,
   aniso_texture_init_rgba8_with / _rgba32f_with / _rgba8_mips_with / _rgba32f_mips_with /
   _mips_as_with, aniso_texture_view_mips_with) takes a const aniso_allocator * last
   (alloc(size, user), free(ptr, user), user; NULL: ANISO_MALLOC / ANISO_FREE), which the
   object keeps and uses for every allocation and free it makes (a cache's updates too),
   e.g. one arena per frame for per-triangle rectangle caches (aniso_choose_method's
   MEASURE uses ANISO_MALLOC). The chains and views have only the _with form.
   A built cache is read only for queries: any number of threads may query one cache
   at once. init, update and free need exclusive access. The one global state is a dispatched
   build's choice of instruction set (SIMD): one integer, set by the first call that reaches the
   lanes (the same value whichever thread comes first: an atomic compare-and-swap) or by
   aniso_simd_cap, read atomically by every span; a cap set while other threads shade takes effect
   at their next call. Nothing else is shared.

   SIMD
   The span functions run in phases over chunks of 64 pixels: the ellipses (the
   cache's kernel), the coordinates and footprints, each pixel's levels, where its
   texel reads fall, then the reads. AVX-512 where __AVX512F__, AVX2 where __AVX2__, SSE2
   on every x86-64 build, NEON on AArch64 (8, 4, 2 and 2 doubles a vector; 16, 8, 4 and
   4 floats); ANISO_NO_AVX512 and ANISO_NO_AVX2 cap the choice at AVX2 and SSE2.
   Run-time dispatch: an x86-64 build whose flags have no AVX2 (gcc or clang with no -m flags;
   MSVC without /arch:AVX2, not tested) holds three paths, the same code compiled for SSE2, for
   AVX2 with FMA and for AVX-512 (F, BW, DQ, VL): the cache's ellipse kernels and the sections
   "SIMD" to "spans". The header includes itself once per extra path (RUNTIME DISPATCH at the
   end), each pass renaming what it defines. The first call that reaches them (a span, an ellipse
   query, aniso_sample, aniso_sample_n) picks the best path the processor and the operating
   system run (cpuid, and xgetbv for the saved AVX and AVX-512 registers), once, from any thread;
   each later call costs one indirect call. Capping it: ANISO_NO_AVX512 (two paths) or
   ANISO_NO_AVX2 (SSE2 alone, no dispatch) at build time; the environment's ANISO_SIMD=sse2,
   avx2 or avx512 (at most that path; an unknown name is ignored) before the first call;
   aniso_simd_cap("avx2") at any time (an error, and nothing changed, for a name that is none of
   this build's paths or one the processor lacks). aniso_simd_name() says which runs.
   ANISO_NO_DISPATCH, -mavx2, -march=native and every other target keep one path, chosen by the
   compiler's flags alone, with no dispatch. Each path shades what the single-path build of its
   flags shades (SSE2: the default build with ANISO_NO_DISPATCH; -mavx2 -mfma; AVX-512), bit for
   bit where a * b + c is not contracted (gcc's -std=c* modes, -ffp-contract=off); where the
   compiler contracts (gcc's GNU modes, clang's default), the textures, built by the SSE2 code in
   every path, may differ from that build's in the last bits (tests/test_dispatch.c: none with
   clang 14). Between the paths images differ as the single-path builds do: the tolerances below;
   where the compiler contracts, the AVX2 and AVX-512 paths' scalar EWA walk fuses too, and a
   texel within rounding of a weight bin's edge may take the next bin's weight (up to 2.7e-4 of
   the range from the scalar build: clang 14, tests/test_simd.c).
   ANISO_NO_SIMD keeps the portable scalar code, which stays complete: it is
   the reference every SIMD build is tested against (tests/test_simd.c, with a
   tolerance per filter), and what aniso_simd_name() reports as "scalar".
   In double lanes, with the scalar code's operations in the same order (so its values
   bit for bit, unless the compiler contracts a * b + c into FMAs, as gcc does in GNU
   modes and clang where the target has FMA, or computes in x87 registers): the cache's
   kernels (the ellipse queries' and the spans'; a float cache's in float lanes), every
   filter's coordinates and footprints, NEAREST's and BILINEAR's texel positions, the
   probe filters' plans, EWA's plans, shapes and walk frames, and with AVX2 and AVX-512
   the levels of the filters after TRILINEAR. In float lanes, where float's precision serves:
   - TRILINEAR: levels, taps (every wrap) and weights, from coordinates reduced to their
     period in double, and its eight taps summed as two sums (each row's first and second
     taps apart, in one vector with AVX2 and AVX-512), then added; up to 6.6e-6 of the
     texels' range from the scalar build on the suite's 256-texel textures, 1.1e-5 at 1024
     (the rounding grows with the width; allowed 3e-5). A texture of more than 2^24 texels
     keeps the double phases.
   - ANISOTROPIC and EWA_FAST: every probe's taps for 16, 8 or 4 pixels at once, a probe
     placed as its line's centre texel (exact) plus an offset of at most 256 texels, so
     within 2^-16 texel; up to 5.2e-7 (allowed 1e-5). Longer lines, levels of more than
     2^24 texels and taps across a border edge take the scalar code.
   - EWA, AVX-512 and AVX2: a level's lines 16 (8) at a time and every texel listed (its
     position wrapped in lanes), then read 16 (8) at a time with each texel's Q found from
     its position (not stepped from the last) and its weight by a polynomial equal to
     the table's within 1.3e-6; a texel within rounding of a bin's edge may take the
     next bin's weight: up to 9.7e-4 (allowed 4e-3). The border, packed storages and
     levels of 2^29 texels take the scalar walk, as every level does in the 4-lane
     builds, SSE2 and NEON (where it did not pay: docs/PERFORMANCE.md).
   The texel arithmetic (four channels, one texel at a time) uses SSE2 or NEON vectors,
   four floats in the scalar build; where the helpers fuse a * b + c (-mfma, AVX-512,
   NEON; not under ANISO_NO_FMA) blends differ by up to 2.4e-7, 1.6e-6 for ANISOTROPIC's
   long sums on random textures. A double cache's span rounds its ellipses to float before the footprints,
   in every build. The vector lanes of pixels with no footprint, or with coordinates the
   scalar code takes over (|u| or |v| of 2^30 or more), may raise floating-point
   exception flags (invalid, overflow, division by zero) that the scalar code would not:
   do not shade with floating-point traps enabled. A span call keeps its chunk on the
   stack: at most about 32 KB in SIMD builds (gcc 12 -O2; per filter:
   docs/PERFORMANCE.md), 15 KB in the scalar one, under 4 KB in float-only builds
   (FLOAT-ONLY).

   THE LEAN PATH
   In the scalar and float-only builds the spans of NEAREST, BILINEAR and TRILINEAR read
   per pixel only what they use: the coordinates, the wrap (a mask where a side is a
   power of two that repeats), the texels and the weights. TRILINEAR takes its levels
   from the pixel's ellipse by the rule of the filters below, without a plan or the rest
   of the footprint: the major radius F lmax / det and one log2, so the same level of
   detail, levels and weights as the footprint's, bit for bit (issue 25 allows 0.01 of a
   level; tests/test_lean.c measures 0 on random ellipses), and the same pixels with a
   footprint. Those quick loops of TRILINEAR (float-only builds) step the major radius
   along the row from the row's numerators instead, no ellipse (aniso__row_major2: the
   radius from lmax alone, F = det there; for a plain sampler the level and weight from the
   radius's exponent bits and two terms of the log2's series, aniso__quick_level): its level
   of detail within 1e-3 of the footprint's (tests/test_lean.c measures 3.3e-5), the same
   pixels written; an ellipse whose radii lie more than about 45 to 1 apart (their squares
   2,047 to 1) takes the footprint's rule. NEAREST and BILINEAR compute no ellipse: the
   cache keeps the range of Dn inside which every method's ellipse is valid in float (A +
   C at most 2^60, F at least 2^-100, with margins), and only a chunk with a pixel outside
   it (near the horizon) or a mag filter takes the ellipses, which then decide which
   pixels are written, as everywhere. The texels, the weights and the pixels written are
   those of the footprint path (tests/test_lean.c compares the two bit for bit for every
   cache method and precision). The SIMD builds keep their phases in lanes, NEAREST and
   BILINEAR without the ellipses by the same rule.
   Into bytes or RGB565 (no mag filter, no huge border) the scalar and float-only spans of
   NEAREST, BILINEAR and TRILINEAR (where BILINEAR blends in integers) write codes with no
   chunk of floats between; in the float-only builds NEAREST and BILINEAR (every wrap but
   border) and TRILINEAR's blends run over the rest of the span while a group of the quick
   walk serves (FLOAT-ONLY below), with the same values.
   NEAREST copies each texel or encodes it (its 16-bit linear values, a packed storage's
   through its tables, into bytes or RGB565 in integers, by tables: the codes of the float
   encoders, tests/test_lean.c checks every value; in the quick walk an RGB565 level's
   channels through a table of their codes where the span asks for 96 pixels or more).
   BILINEAR blends in integers, each weight rounded to 12 sub-texel bits (under every wrap but
   border where the coordinate lies within 1,024 texels of 0, from the coordinate in fixed
   point, ties to even, the texels wrapped in integers; else from the float taps, ties up): the
   codes of linear RGBA8 or RGB565 texels into a linear output (bytes, or RGB565 without
   ANISO_RGB565_SRGB), rounded to the output's code; RGBA16's 16-bit linear values into bytes
   (sRGB or linear) or linear RGB565, rounded to 16 bits and encoded as NEAREST's (sRGB bytes:
   an 8,192-byte table); the float-only builds' coordinate times the side, a float, is not
   first reduced to its period as the float taps' is. TRILINEAR takes
   each level's taps so and blends the two levels exactly, the second's weight rounded to 16
   bits (the quick loops' truncated): RGBA16's eight texels in 64-bit sums, rounded once to 16
   bits; each level's codes' sums blended in 64 bits. Such a code is within one code of
   aniso_shade_span's float output encoded exactly, and differs from it only where that value
   lies near a code's rounding edge: for the codes' blend within 2^-13 (d_u + d_v) + 0.003 of
   a code, d_u and d_v the taps' largest change along each side in the output's codes (at
   most its levels n: 255, 63 or 31); for the 16-bit blend within 2^-13 (d_u + d_v) + 2^-16
   in linear units (d_u and d_v in linear units, at most 1), which sRGB's steepest slope
   (12.92 x 255 codes, near black) makes at most 0.86 of a code; for TRILINEAR's within 2^-13
   (d_u + d_v) + (2^-16 + L) d_l + 2^-17 (d_u and d_v the larger of the two levels', d_l the
   levels' difference, L the level of detail's difference from the footprint's: 0 but in
   the float-only quick loops, whose stepped levels tests/test_lean.c measures within 3.3e-5),
   at most 0.88 of a code where L is 0, and for its codes' sums within 2^-13 (d_u + d_v) +
   (2^-16 + L) d_l + 0.003 of a code; tests/test_lean.c checks them. sRGB RGB565 out, packed
   texels (but linear ones into a linear output, for BILINEAR and TRILINEAR) and a pixel with
   a tap beyond a border edge keep the float blend.
   ANISOTROPIC's and EWA_FAST's spans into bytes or RGB565 (scalar and float-only builds) read
   each probe in integers where its level's sides are masks and its line lies within 2^9 texels
   of 0: the taps in fixed point as BILINEAR's, RGBA16's 16-bit values blended as BILINEAR's, a
   linear packed level's codes summed with the weights (scaled to 16-bit units once a line); the
   probes' weights and the levels' blend stay in floats, and without a mag filter the mean is
   rounded to 16 bits and encoded as NEAREST's, straight into the output (no chunk of floats). A
   probe's value is then within BILINEAR's bounds above of the float probe's (the tables' rounding
   adds 2^-17 for packed texels), and so is the weighted mean, which its rounding to 16 bits moves
   by 2^-17 more in linear units (at sRGB's steepest slope 0.88 of a code in all, against
   BILINEAR's 0.86): within one code (tests/test_lean.c). RGBA32F and sRGB packed texels, other
   sizes and wraps keep the float reads.

   FLOAT-ONLY
   Where doubles are library calls (single-precision FPUs: Cortex-M4F, M33, the
   ESP32-S3; Cortex-M0+ and M3 have none), and on every Cortex-M (a Cortex-M7's double
   FPU takes more instructions and cycles for the same pixel: docs/EMBEDDED.md), the
   per-pixel calls compute in float:
   aniso_shade_span, aniso_shade_span_rgba8, aniso_sample, aniso_sample_n,
   aniso_cache_ellipse and aniso_cache_ellipse_span make no double operation for a
   float cache (tests/embedded checks it on a Cortex-M4F by wrapping the compiler's
   double routines). On when ANISO_FLOAT_ONLY_ACTIVE is defined (this header defines it
   for M-profile ARM unless ANISO_NO_FLOAT_ONLY is defined, and where ANISO_FLOAT_ONLY is
   defined); it implies the scalar code. Set-up stays in double:
   maps, cache builds and updates, textures (their cost on a Cortex-M4F: docs/EMBEDDED.md).
   A double cache still works there, at software double's speed. Precision: where a
   double build evaluates Dn in double, the cache keeps Dn, the map's numerators and the
   row and column numerators as pairs of floats (about 48 bits; steps 33), set up in
   double, so the ellipses keep the float bound of ACCURACY (1e-4) with Dn's conditioning
   k at about 2^-33 k instead of 1.1e-16 k (ANISO_MAX_DIMENSION up to 32768 there); u and
   v come from those pairs over blocks of 64 columns, less an even multiple of Dn where the
   wrap repeats or mirrors (found at the block's first column, and again at a pixel where u
   has moved more than 16 from there, as across a tilted horizon), so a huge coordinate
   keeps its fraction: their error, in the texture's units, is at most 2^-22 (d + 64
   |du/dx| + 2) with d u's change since the block's first column (at most 16), plus
   2^-30 k (|u| + 1) where Dn cancels (tests/test_lean.c: at most 0.7 of this on random
   planes). The spans step through groups of 32, 16 or 8 of those columns in single floats
   from the pairs at the group's first column (reduced there), the largest group whose
   error bound, found once for it, is within this (else each pixel from the pairs), and
   NEAREST's first the whole 64 from the row's pairs, its bound counting d; a clamped or
   bordered coordinate a texture's width or more outside it, where every read is the
   edge's or the border, may err more.
   Measured against the double scalar build (tests/test_simd.c, pixels 2 or more in front
   of the horizon, of the texels' range): BILINEAR 6.6e-5, EWA 1.1e-3 (a weight bin of
   its table crossed), the other filters 1.3e-5 (its scenes repeat their textures a few
   times); NEAREST reads the same texels but at texel edges. Nearer the horizon, clamped
   and bordered coordinates lose their fraction (a float's 24 bits). Results still do
   not depend on how a row is split. Spans keep a chunk of 16 pixels (their stack on a
   Cortex-M4F: docs/EMBEDDED.md).
   Hostile input as in the double builds: non-finite coordinates and coefficients give
   no footprint, sampler fields act as the sampler says; finite ones beyond float's
   products are caught where they enter: an ellipse whose footprint would overflow or
   underflow float is first rescaled by a power of two (the same ellipse), a major
   radius over 1e9 texels (double: 1e15) covers the whole texture, and no float
   becomes an int unless it fits: results stay finite and within the texels' range
   (tests/test_extremes.c, the fuzz targets built float-only).

   STORAGE
   aniso_texture_init_rgba8 keeps 16 bits a channel in linear light
   (ANISO_STORAGE_RGBA16: 8 bytes a texel, about 10.7 w h bytes with the pyramid);
   aniso_texture_init_rgba32f keeps floats (ANISO_STORAGE_RGBA32F: 16 bytes a texel,
   about 21.3 w h). aniso_texture_init_mips_as_with keeps a storage of the caller's choice,
   among them the bytes as given (ANISO_STORAGE_RGBA8: 4 bytes, about 5.3 w h) or
   RGB565 values (ANISO_STORAGE_RGB565: 2 bytes, about 2.7 w h; 256 x 256 with its
   pyramid: 177,198 bytes), decoded by table on read into the same 16-bit units (level
   0 of RGBA8 reads exactly as RGBA16 of the same bytes; coarser levels are rounded to
   the nearest code). aniso_texture_view_mips_with reads RGBA8 or RGB565 levels where they
   are (flash), allocating only 3076 or 2436 bytes of tables; its chain may be short (the
   level of detail is then clamped to the coarsest level given). aniso_texture_storage_bytes
   gives the exact figure of each.

   DETERMINISM
   One build gives the same bits run after run, however a row is split into spans,
   whichever thread shades it: each pixel's value is a function of its position alone,
   and a span's tail runs through the same kernels as its middle. Builds differ in the
   last bits only (FMA above; the ACCURACY bounds hold for every build).

   ERRORS
   Functions that can fail return aniso_result; aniso_result_string() names it. On
   failure nothing is allocated and the object passed in is left exactly as it was.

   CHANGES (in full: docs/CHANGES.md)
   0.5.0  (in progress) names that say what they do: aniso_texture_rgba32f_bytes, a _with form of every init
          with an allocator (the old names deprecated aliases through 0.5.x); ANISO_NO_AVX512, _AVX2, _FMA and
          ANISO_NO_<filter>; the lean NEAREST to TRILINEAR path (scalar, float-only); 8-bit outputs in lanes;
          float-only hardened against hostile input; -O3 -march=native's AVX-512 crash fixed; run-time
          dispatch on x86-64 (SSE2, AVX2, AVX-512 in a default build), aniso_simd_cap, ANISO_SIMD.
   0.4.0  faster SIMD spans: TRILINEAR and the probe filters' taps in float lanes, AVX-512's EWA by listed
          texels (within 1e-3 of the scalar walk); the scalar and float-only builds' images are 0.3.0's.
   0.3.0  microcontrollers: float-only pixels, ANISO_SPAN_CHUNK, RGBA8 and RGB565 storages and views,
          RGB565 out; aniso_sampler's mag_filter; aniso_texture and aniso_cache grow.
   0.2.3  faster spans (sRGB bytes, footprints, TRILINEAR's levels), the same images and bytes.
   0.2.2  faster SIMD spans; EWA_FAST's weights sum in a fixed order (up to 5e-7 of the range).
   0.2.1  faster SIMD spans (wraps in lanes, the probe filters in phases), the same images.
   0.2.0  16-bit storage for 8-bit sources, SIMD spans, a sharper EWA, EWA_FAST, aniso_sampler's lod and
          border fields (a sampler filled by hand must start from aniso_sampler_default).
   0.1.0  the first release.
*/
#ifndef ANISO_CACHE_H
#define ANISO_CACHE_H

#include <stddef.h>

#define ANISO_CACHE_VERSION_MAJOR 0
#define ANISO_CACHE_VERSION_MINOR 4
#define ANISO_CACHE_VERSION_PATCH 0
#define ANISO_CACHE_VERSION_STRING "0.4.0"

#ifndef ANISO_MAX_DIMENSION
#define ANISO_MAX_DIMENSION 16384
#endif

/* Float-only mode (see FLOAT-ONLY at the top): on M-profile ARM (Cortex-M0+, M3, M4F, M33 without
   double-precision hardware, M7 with it) unless ANISO_NO_FLOAT_ONLY is defined, or where
   ANISO_FLOAT_ONLY is defined. Defined here so that a program can test it. */
#if defined(ANISO_FLOAT_ONLY) || \
    (defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M' && !defined(ANISO_NO_FLOAT_ONLY))
#define ANISO_FLOAT_ONLY_ACTIVE 1
#endif

#ifndef ANISODEF
#if defined(ANISO_CACHE_STATIC) && (defined(__GNUC__) || defined(__clang__))
#define ANISODEF static __attribute__((unused)) /* no warning for what a file does not call */
#elif defined(ANISO_CACHE_STATIC)
#define ANISODEF static
#elif defined(__cplusplus)
#define ANISODEF extern "C"
#else
#define ANISODEF extern
#endif
#endif

/* Marks the names kept one release after their rename (CHANGES); define it empty to silence the warning. */
#ifndef ANISO_DEPRECATED
#if defined(__GNUC__) || defined(__clang__)
#define ANISO_DEPRECATED(message) __attribute__((deprecated(message)))
#elif defined(_MSC_VER)
#define ANISO_DEPRECATED(message) __declspec(deprecated(message))
#else
#define ANISO_DEPRECATED(message)
#endif
#endif

/* ---- results --------------------------------------------------------------------------------- */

typedef enum aniso_result {
  ANISO_OK = 0,
  ANISO_ERROR_NULL_POINTER,     /* a required pointer argument is NULL */
  ANISO_ERROR_BAD_SIZE,         /* w or h <= 0 or > ANISO_MAX_DIMENSION, or the rectangle overflows int */
  ANISO_ERROR_NOT_FINITE,       /* a map coefficient is NaN or infinite */
  ANISO_ERROR_SINGULAR_MAP,     /* |det| <= 16 DBL_EPSILON |r1| |r2| |r3| (the rows' lengths), the
                                   nine normalized: zero to rounding; any common scale is accepted */
  ANISO_ERROR_DEGENERATE_QUAD,  /* two equal or three collinear points, a non-convex quad, or a non-finite coordinate */
  ANISO_ERROR_OUT_OF_MEMORY,    /* ANISO_MALLOC (or the caller's allocator) returned NULL */
  ANISO_ERROR_BAD_ENUM,         /* a method, precision or other enum argument out of range */
  ANISO_ERROR_NOT_INITIALIZED,  /* a cache that was never initialized, or was freed */
  ANISO_ERROR_BAD_STRIDE,       /* a stride other than 0 smaller than one row, or overflowing */
  ANISO_ERROR_BEHIND_CAMERA,    /* a triangle vertex with inv_w <= 0 (at or behind the eye): clip first */
  ANISO_ERROR_UNSUPPORTED       /* an instruction set this processor or operating system does not run; a
                                   method or precision left out at compile time (ANISO_NO_* at the top) */
} aniso_result;

/* A short English description of r ("ok", "out of memory", ...); never NULL. */
ANISODEF const char *aniso_result_string(aniso_result r);

/* ---- memory with a context ------------------------------------------------------------------- */

/* The caller's allocator for one object (a cache or a texture), with its user pointer:
   given to an init's _with variant (NULL: ANISO_MALLOC / ANISO_FREE), kept in the
   object, used for every allocation and free of it (init, update's reallocations,
   free). alloc returns NULL for failure; both functions must be set. */
typedef struct aniso_allocator {
  void *(*alloc)(size_t size, void *user);
  void (*free)(void *ptr, void *user);
  void *user;
} aniso_allocator;

/* ---- the projective map ---------------------------------------------------------------------- */

/* u = (a x + b y + c) / (g x + h y + i),  v = (d x + e y + f) / (g x + h y + i) */
typedef struct aniso_map { double a, b, c, d, e, f, g, h, i; } aniso_map;

/* The map that sends screen point k = (screen_xy[2k], screen_xy[2k+1]) to
   (tex_uv[2k], tex_uv[2k+1]), k = 0..3 (Heckbert's square-to-quad construction,
   composed with its inverse). Its sign is chosen so that g x + h y + i > 0 inside
   the quad. The points go round the quad in order (either direction); both quads
   must be convex (a bow-tie, a dart or an arrowhead is ANISO_ERROR_DEGENERATE_QUAD). */
ANISODEF aniso_result aniso_map_from_quad(aniso_map *map, const double screen_xy[8], const double tex_uv[8]);

/* The projective map of a triangle drawn with perspective-correct interpolation: vertex k at screen
   (screen_xy[2k], screen_xy[2k+1]) with inv_w[k] = 1 / (its clip w) and texture coordinates
   (tex_uv[2k], tex_uv[2k+1]). All inv_w equal gives the affine map. Errors: ANISO_ERROR_NULL_POINTER,
   ANISO_ERROR_NOT_FINITE, ANISO_ERROR_DEGENERATE_QUAD (a zero-area triangle on screen or in the texture),
   and for inv_w <= 0 (a vertex at or behind the eye: clip first) ANISO_ERROR_BEHIND_CAMERA, appended to
   aniso_result; *map unchanged on failure. A triangle whose three vertices share one uv has no footprint:
   the README says how to draw it (one aniso_sample at that uv with a tiny ellipse).
   u q, v q and q = 1/w are affine in screen space, so the map is their quotient: g x + h y + i is the
   interpolated inv_w (positive over the triangle, 1 / clip w as for aniso_map_from_plane). Screen
   coordinates are continuous, as everywhere (pixel (x, y)'s centre is (x + 0.5, y + 0.5)); with
   aniso_map_from_plane's viewport, x = (clip x / w + 1) width / 2, y = (1 - clip y / w) height / 2. */
ANISODEF aniso_result aniso_map_from_triangle(aniso_map *map, const double screen_xy[6], const double inv_w[3],
                                              const double tex_uv[6]);

/* 1 and (u, v) where g x + h y + i > 0 and both results are finite; 0 (nothing
   written) at or beyond the horizon, for a NULL argument or non-finite input. */
ANISODEF int aniso_map_uv(const aniso_map *map, double x, double y, double *u, double *v);

/* Adds (du, dv) to the texture coordinates the map gives: a texture scroll. The
   derivatives stay exactly the same, so aniso_cache_update rebuilds nothing. */
ANISODEF void aniso_map_scroll(aniso_map *map, double du, double dv);

/* The map of a textured plane seen by a 3D camera: the plane's points are
   origin + s axis_u + t axis_v for texture coordinates (u, v) = (s, t); clip_from_world
   is projection times view (clip = M p for column vectors, element [4 row + column]:
   transpose a column-major OpenGL array), drawn into a viewport of w x h pixels (clip
   x = -1 at the left edge, y = +1 at the top). Dn is then a positive multiple of
   1 / clip w, positive in front of the camera. Errors: ANISO_ERROR_NULL_POINTER,
   ANISO_ERROR_BAD_SIZE (w, h not in 1..ANISO_MAX_DIMENSION), ANISO_ERROR_NOT_FINITE,
   ANISO_ERROR_SINGULAR_MAP (the plane seen edge-on, or parallel axes: the pixels-to-plane
   matrix's |det| <= 16 DBL_EPSILON times its rows' lengths, as for the map); *map is
   unchanged on failure. */
ANISODEF aniso_result aniso_map_from_plane(aniso_map *map, const double clip_from_world[16], int w, int h,
                                           const double origin[3], const double axis_u[3], const double axis_v[3]);

/* ---- ellipse coefficients and their caches --------------------------------------------------- */

typedef enum aniso_method {
  ANISO_CLASSIC,                        /* everything per pixel from formula (1); no cache */
  ANISO_ACCELERATED,                    /* the accelerated derivatives (corrected), no cache */
  ANISO_CACHE_ELLIPSE,                  /* paper's method 1: A, B, C, F for every pixel */
  ANISO_CACHE_NUMERATORS,               /* method 2: numerators per row and per column */
  ANISO_CACHE_NUMERATORS_DENOMINATORS,  /* method 3: method 2 plus one denominator per pixel */
  ANISO_CACHE_SEPARABLE                 /* ours, beyond the paper: errata 5, row terms + column terms */
} aniso_method;
#define ANISO_METHOD_COUNT 6

typedef enum aniso_precision { ANISO_FLOAT, ANISO_DOUBLE } aniso_precision;

/* F <= 0 (and A = B = C = 0) marks a pixel with no valid footprint. */
typedef struct aniso_ellipse { float A, B, C, F; } aniso_ellipse;
typedef struct aniso_ellipse_d { double A, B, C, F; } aniso_ellipse_d;

/* Extra memory the method keeps for a w x h cache, in bytes (see THE METHODS above).
   0 for ANISO_CLASSIC and ANISO_ACCELERATED, for a bad method or precision (or one left
   out: ANISO_NO_* at the top), for a size out of range, and where the count would overflow
   size_t. */
ANISODEF size_t aniso_cache_bytes(aniso_method method, aniso_precision precision, int w, int h);

/* What the last init or update computed (aniso_cache_last_rebuild bits). */
#define ANISO_REBUILT_CONSTANTS 1u  /* the derivative constants changed (every method) */
#define ANISO_REBUILT_ROWS      2u  /* per-row terms were computed */
#define ANISO_REBUILT_COLUMNS   4u  /* per-column terms were computed */
#define ANISO_REBUILT_PIXELS    8u  /* per-pixel values were computed (methods 1 and 3) */
#define ANISO_REBUILT_RESIZED  16u  /* the cache's memory was allocated anew */

/* The constants one group of cached terms was computed from (private). */
typedef struct aniso__terms {
  double n1_0, n1_y, n2_0, n2_y;  /* row numerators n(y) = n_0 + n_y * (y + 0.5) */
  double n3_0, n3_x, n4_0, n4_x;  /* column numerators n(x) = n_0 + n_x * (x + 0.5) */
  double g, h, i;                 /* denominator Dn = g (x + 0.5) + h (y + 0.5) + i */
  double det;                     /* determinant of the normalized map */
  double classic[9], classic_det; /* ANISO_CLASSIC's own copy of the map, every |coefficient| < 1 */
} aniso__terms;

/* An affine function c + x col + y row of a pixel's column and row in a cache's rectangle,
   each coefficient a pair of floats hi + lo (private). x_hi and y_hi have 9 bits, so that
   their products with a column or row below 2^15 are exact: float-only builds evaluate
   Dn, the coordinates' numerators and the numerators of the ellipses with them, to
   about double's accuracy where Dn cancels near the horizon. */
typedef struct aniso__affine { float c_hi, c_lo, x_hi, x_lo, y_hi, y_lo; } aniso__affine;
enum { ANISO__DN, ANISO__NU, ANISO__NV, ANISO__DM, ANISO__N1, ANISO__N2, ANISO__N3, ANISO__N4, ANISO__AFFINES };
typedef struct aniso__live {
  aniso__affine at[ANISO__AFFINES]; /* the terms' Dn; the classic map's u and v numerators and Dn; n1..n4 */
  float det, classic_det, classic[9];
  double valid_dn[2]; /* Dn of the map's coordinates within which every pixel's ellipse is valid (the lean path) */
  float valid_dm[2];  /* the same for the float pairs' Dn (ANISO__DM's scale) */
} aniso__live;

/* Public so that it can live on the stack or inside another struct; every field
   is private: use the functions. */
typedef struct aniso_cache {
  aniso_method method;
  aniso_precision precision;
  int x0, y0, w, h;        /* the screen rectangle covered */
  aniso_map map;           /* the current map (texture coordinates), normalized (aniso__normalize9) */
  aniso__terms terms;      /* what the stored terms were built from (normalized map) */
  aniso__live live;        /* the per-pixel constants in float pairs, from terms (float-only builds) */
  void *memory;            /* row terms, column terms, per-pixel values: one block */
  size_t bytes;
  unsigned rebuilt;        /* ANISO_REBUILT_* of the last init or update */
  int rebuilt_rows, rebuilt_columns;
  size_t rebuilt_pixels;
  int initialized;
  aniso_allocator allocator; /* the caller's, or all zeros for ANISO_MALLOC / ANISO_FREE */
} aniso_cache;

/* Builds a cache for the screen rectangle [0, w) x [0, h). The cache struct must be
   new or freed (init does not free what it held). Cost: the whole cache's terms. A method
   or precision left out at compile time (ANISO_NO_* at the top): ANISO_ERROR_UNSUPPORTED. */
ANISODEF aniso_result aniso_cache_init(aniso_cache *cache, aniso_method method, aniso_precision precision,
                                       const aniso_map *map, int w, int h);
/* A cache that covers only [x0, x0+w) x [y0, y0+h), e.g. one polygon's bounding box
   where every polygon has its own map. Queries still take screen coordinates;
   memory follows the rectangle. x0, y0 may be negative. */
ANISODEF aniso_result aniso_cache_init_rect(aniso_cache *cache, aniso_method method, aniso_precision precision,
                                            const aniso_map *map, int x0, int y0, int w, int h);
/* The two with the caller's allocator (NULL: ANISO_MALLOC), kept for the cache's updates and its free; an
   allocator without both functions: ANISO_ERROR_NULL_POINTER. */
ANISODEF aniso_result aniso_cache_init_with(aniso_cache *cache, aniso_method method, aniso_precision precision,
                                            const aniso_map *map, int w, int h, const aniso_allocator *allocator);
ANISODEF aniso_result aniso_cache_init_rect_with(aniso_cache *cache, aniso_method method, aniso_precision precision,
                                                 const aniso_map *map, int x0, int y0, int w, int h,
                                                 const aniso_allocator *allocator);
/* The paper's dynamic caching: rebuilds only what the new map or size invalidates
   (nothing for the same map and size or a texture scroll). Keeps the origin. On
   failure the cache keeps its previous, valid state. */
ANISODEF aniso_result aniso_cache_update(aniso_cache *cache, const aniso_map *map, int w, int h);
/* Frees the cache's memory and marks it uninitialized; NULL, a zeroed or a freed cache
   is fine (a never-initialized one: see MEMORY AND THREADS at the top). */
ANISODEF void aniso_cache_free(aniso_cache *cache);

/* 0 when the last init or update rebuilt nothing; otherwise ANISO_REBUILT_* bits. */
ANISODEF unsigned aniso_cache_last_rebuild(const aniso_cache *cache);
/* How many rows, columns and pixels of terms the last init or update computed
   (any pointer may be NULL). */
ANISODEF void aniso_cache_last_rebuild_counts(const aniso_cache *cache, int *rows, int *columns, size_t *pixels);

/* The ellipse of pixel (x, y), and of count pixels of row y from x0 (the hot path).
   Read-only and thread-safe. Pixels outside the cache's rectangle, a NULL or
   uninitialized cache, give the invalid ellipse; count <= 0 or a NULL out writes
   nothing. Any x0 and count are accepted. The _d variant returns double values (of
   float precision for a float cache); the float variant rounds a double cache's. */
ANISODEF void aniso_cache_ellipse(const aniso_cache *cache, int x, int y, aniso_ellipse *out);
ANISODEF void aniso_cache_ellipse_span(const aniso_cache *cache, int y, int x0, int count, aniso_ellipse *out);
ANISODEF void aniso_cache_ellipse_span_d(const aniso_cache *cache, int y, int x0, int count, aniso_ellipse_d *out);

/* The ellipse of a pixel from its screen derivatives in normalized texture units (du/dx, dv/dx, du/dy,
   dv/dy): the same A, B, C, F as the caches give for the same Jacobian; the invalid ellipse for a zero
   determinant or non-finite input. For a rasterizer that has its own derivatives (per 2x2 quad, as
   GPUs take them): computed in double and rounded to float, as a double cache's float span. A NULL
   out writes nothing. */
ANISODEF void aniso_ellipse_from_derivatives(float dudx, float dvdx, float dudy, float dvdy, aniso_ellipse *out);

/* ==== TEXTURE, PYRAMID, FILTERS, SPANS: declarations (filters section) ==== */

/* TEXTURES AND FILTERS (this section)
   aniso_texture_init_rgba8 / _rgba32f copy an RGBA image and build its whole mip
   pyramid in linear light (sRGB colour decoded first on request; alpha is always
   linear). aniso_sample filters one pixel from its (u, v) and ellipse;
   aniso_shade_span and aniso_shade_span_rgba8 filter a scanline straight from a
   cache, which is what a software rasterizer calls per row:
       aniso_texture tex;
       aniso_sampler smp;
       aniso_texture_init_rgba8(&tex, pixels, tw, th, 0, 1);   // 1: sRGB bytes
       aniso_sampler_default(&smp);                             // EWA, repeat, 16
       aniso_shade_span_rgba8(&cache, &tex, &smp, y, x0, n, row_pixels, 1);
       aniso_texture_free(&tex);
   The filters, from cheapest to best: NEAREST and BILINEAR read level 0 only;
   TRILINEAR blends two levels picked by the ellipse's major radius (isotropic, so
   blurry on oblique surfaces); ANISOTROPIC is the rule of GPUs
   (EXT_texture_filter_anisotropic): up to max_anisotropy trilinear probes along the
   major axis, equally weighted (the sharpest against a box pixel filter, but it
   flickers); EWA_FAST weighs about twice as many probes by EWA's Gaussian (smooth,
   no flicker, 2 dB under EWA, at a little more than ANISOTROPIC's cost: docs/PERFORMANCE.md);
   EWA is Heckbert's elliptical weighted average, a Gaussian over the ellipse, the one to
   use with a Gaussian pixel filter. The sampler's mag_filter may replace
   any of them where the pixel is magnified (the major radius's level of detail at or
   below 0: see aniso_sampler) by NEAREST's or BILINEAR's read of level 0. Channels are filtered
   independently: premultiply alpha before init if it should weigh colour.
   Memory: aniso_texture_storage_bytes(storage, w, h), one allocation per texture (8
   bytes per texel over all levels for 8-bit sources, 16 for float ones, 4 or 2 for the
   packed storages, plus 2 to 3 KB of tables; a view the tables alone; see STORAGE
   above). A built texture is read
   only: any number of threads may sample it at once, with one cache or many.
   Quality on a receding ground plane (tests/test_quality.c, 256x192, PSNR against a
   supersampled truth with the Gaussian pixel filter): nearest 19 dB, bilinear 22,
   trilinear 30, anisotropic 32, EWA_FAST 44, EWA 46 (exact EWA on level 0: 46.3);
   with a box pixel filter anisotropic 37.5. */

/* Anisotropy beyond this acts as this. It bounds the texels an EWA pixel reads (about
   30 * max_anisotropy at most on a square texture, never over about 4200 on any) and
   the probes of ANISO_FILTER_ANISOTROPIC and ANISO_FILTER_EWA_FAST (63 at most). */
#define ANISO_MAX_ANISOTROPY 64

/* Per axis. MIRROR is mirrored repeat (GL_MIRRORED_REPEAT): 0..1 forwards,
   1..2 backwards, and so on. CLAMP repeats the edge texels outwards. BORDER reads
   the sampler's border colour beyond the edge (on every level). */
typedef enum aniso_wrap {
  ANISO_WRAP_REPEAT,
  ANISO_WRAP_CLAMP,
  ANISO_WRAP_MIRROR,
  ANISO_WRAP_BORDER /* texels outside [0, 1) read as the sampler's border colour (GL_CLAMP_TO_BORDER) */
} aniso_wrap;

typedef enum aniso_filter {
  ANISO_FILTER_NEAREST,     /* the texel under (u, v), level 0 */
  ANISO_FILTER_BILINEAR,    /* the four nearest texels, level 0 */
  ANISO_FILTER_TRILINEAR,   /* bilinear on the two levels of log2(major radius), blended */
  ANISO_FILTER_ANISOTROPIC, /* N = min(ceil(major/minor), max_anisotropy) trilinear probes
                               along the major axis, level log2(major / N) */
  ANISO_FILTER_EWA,         /* Heckbert's EWA, Gaussian weights, on the level where the kept
                               minor radius is 1.19 to 2.38 texels, blended with the next
                               coarser over the top quarter of that range */
  ANISO_FILTER_EWA_FAST     /* Gaussian-weighted trilinear probes along the major axis, about
                               one per minor diameter: EWA's look at the GPU rule's cost */
} aniso_filter;

/* How a texture keeps its texels (aniso_texture_storage_bytes gives the memory). */
typedef enum aniso_storage {
  ANISO_STORAGE_RGBA32F, /* 16 bytes a texel: float, any finite range (HDR); aniso_texture_init_rgba32f */
  ANISO_STORAGE_RGBA16,  /* 8 bytes a texel: 16 bits a channel, linear light; aniso_texture_init_rgba8 */
  ANISO_STORAGE_RGBA8,   /* 4 bytes a texel: the bytes as given, sRGB or linear, decoded by table on read */
  ANISO_STORAGE_RGB565   /* 2 bytes a texel, one native-order unsigned short: bits 15-11 red, 10-5 green,
                            4-0 blue, sRGB or linear, decoded by table on read; alpha reads 1 */
} aniso_storage;

/* One level of the pyramid (private): texels, texels16 or packed is set, as the storage says. */
typedef struct aniso__level {
  int w, h;
  double inv_w, inv_h; /* 1 / w, 1 / h */
  float *texels;
  unsigned short *texels16;
  const void *packed;  /* RGBA8 bytes or RGB565 values: the texture's block, or a view's caller's */
  const float *decode; /* packed's tables, to 16-bit units: RGBA8 colour[256]; RGB565 red and blue[32], green[64] */
  int rgb565;          /* packed holds RGB565 values (else RGBA8 bytes) */
} aniso__level;
#define ANISO__MAX_LEVELS 32

/* Public so that it can live on the stack or inside another struct; every field
   is private: use the functions. A zeroed struct is an empty texture. */
typedef struct aniso_texture {
  int w, h, levels;                    /* level 0's size; levels down to 1 x 1 (or those a view was given) */
  double inv_w, inv_h;                 /* 1 / w, 1 / h */
  float inv_w_float, inv_h_float;      /* the same in float, for float-only builds */
  aniso_storage storage;
  float unit;                          /* the linear value of a stored 1: 1, 2^k for huge floats, or 1 / 65535 */
  float least[4], most[4];             /* each channel's range over the texels, stored units */
  aniso__level level[ANISO__MAX_LEVELS];
  const float *ewa_weight;             /* the Gaussian of Q, ANISO__EWA_TABLE + 1 entries */
  const float *srgb_threshold;         /* 256 linear values where sRGB bytes change */
  void *memory;                        /* texels of every level and the tables: one block */
  size_t bytes;
  aniso_allocator allocator;           /* the caller's, or all zeros for ANISO_MALLOC / ANISO_FREE */
  int initialized;                     /* 1 once built: only then is memory ours to read or free */
  int srgb;                            /* packed levels: their colour decodes as sRGB */
} aniso_texture;

/* Bytes a w x h texture allocates with the given storage: 16 bytes (RGBA32F), 8 (RGBA16),
   4 (RGBA8) or 2 (RGB565) per texel of every level, the levels halving each side (rounded
   down, odd sizes included) down to 1 x 1, plus 2052 bytes of tables, and the decode
   tables: 1024 more for RGBA8, 384 for RGB565; one allocation. A 1024 x 1024 texture:
   22,371,668 bytes as RGBA32F, 11,186,860 as RGBA16, 5,595,480 as RGBA8, 2,798,638 as
   RGB565 (256 x 256: 177,198). A view (aniso_texture_view_mips_with) allocates the tables
   alone: 3076 bytes (RGBA8) or 2436 (RGB565). 0 for a bad storage, a size out of range
   or one that overflows. Under ANISO_NO_PYRAMID level 0 alone (a chain given to a _mips init
   keeps its levels). */
ANISODEF size_t aniso_texture_storage_bytes(aniso_storage storage, int w, int h);
/* The same for ANISO_STORAGE_RGBA32F (what aniso_texture_init_rgba32f allocates). */
ANISODEF size_t aniso_texture_rgba32f_bytes(int w, int h);

/* Copies the pixels (4 channels, any width and height from 1 to ANISO_MAX_DIMENSION,
   rows stride_bytes / stride_floats apart, 0 = tightly packed) and builds the whole
   mip pyramid: each level is the exact area average of the finer one (2 x 2 boxes
   for even sizes, three weighted texels per axis for odd ones), so every level's
   mean is level 0's. srgb != 0: the colour bytes are sRGB-encoded and decoded to
   linear light first; alpha is always linear. Storage: an 8-bit source is kept as
   ANISO_STORAGE_RGBA16, 16 bits a channel in linear light (each value rounded to the
   nearest 1/65535, every level too, each from the rounded one above it: level l
   within about (l + 1) 7.7e-6 of float storage, 1.5e-5 measured at most, and
   half the memory and bandwidth); a float source as ANISO_STORAGE_RGBA32F, with its
   range. Float texels that are not finite are stored as 0. A float texture with a
   texel beyond 2^100 in magnitude (up to FLT_MAX) is kept times a power of two, so
   that no filter's sum overflows: exact, except that its values below 2^-126 of that
   power (below about 3e-30 for FLT_MAX texels) lose precision as denormals.
   Errors: ANISO_ERROR_NULL_POINTER (t or pixels NULL),
   ANISO_ERROR_BAD_SIZE (w or h out of range, or a byte count that overflows),
   ANISO_ERROR_BAD_STRIDE (negative, smaller than a row, or overflowing),
   ANISO_ERROR_OUT_OF_MEMORY. On failure *t is left as it was. The texture must be
   new or freed. Cost: about 1.4 w h texel writes. Under ANISO_NO_PYRAMID level 0 alone. */
ANISODEF aniso_result aniso_texture_init_rgba8(aniso_texture *t, const unsigned char *pixels, int w, int h,
                                               int stride_bytes, int srgb);
ANISODEF aniso_result aniso_texture_init_rgba32f(aniso_texture *t, const float *pixels, int w, int h,
                                                 int stride_floats);
/* The same with the caller's allocator (NULL: ANISO_MALLOC), kept for aniso_texture_free;
   an allocator without both functions: ANISO_ERROR_NULL_POINTER. */
ANISODEF aniso_result aniso_texture_init_rgba8_with(aniso_texture *t, const unsigned char *pixels, int w, int h,
                                                    int stride_bytes, int srgb, const aniso_allocator *allocator);
ANISODEF aniso_result aniso_texture_init_rgba32f_with(aniso_texture *t, const float *pixels, int w, int h,
                                                      int stride_floats, const aniso_allocator *allocator);

/* A caller's own mip chain (from an asset pipeline, or a better downsampling filter
   than the box): level l of the pyramid is levels[l], each half the size of the one
   before (rounded down, odd sizes included) to 1 x 1, level_count of them (the full
   chain: 11 for 1024 x 1024, 1 for 1 x 1), copied as the inits above copy level 0
   (same storage, sRGB decoding, non-finite floats as 0). pixels is RGBA8 bytes for
   _rgba8_mips_with, RGBA32F floats for _rgba32f_mips_with; stride as above, per level. Errors:
   those of the inits above, per level, and ANISO_ERROR_BAD_SIZE for a chain of the
   wrong sizes or length. allocator: as for the _with inits (NULL: ANISO_MALLOC).
   Cost: the copy of every level. */
typedef struct aniso_mip_level {
  const void *pixels;
  int w, h;
  int stride;   /* bytes (rgba8) or floats (rgba32f) between rows; 0 = tightly packed */
} aniso_mip_level;
ANISODEF aniso_result aniso_texture_init_rgba8_mips_with(aniso_texture *t, const aniso_mip_level *levels,
                                                         int level_count, int srgb, const aniso_allocator *allocator);
ANISODEF aniso_result aniso_texture_init_rgba32f_mips_with(aniso_texture *t, const aniso_mip_level *levels,
                                                           int level_count, const aniso_allocator *allocator);
/* The first level_count levels of a chain (1 to the full chain, sizes as above), copied
   into the given storage; the library builds the rest of the pyramid (area averages in
   linear light, each level from the one above, then encoded into the storage: RGBA8 and
   RGB565 rounded to the nearest code of the sRGB or linear encoding, alpha linear).
   levels[k].pixels: RGBA8 bytes for ANISO_STORAGE_RGBA8 and ANISO_STORAGE_RGBA16 (kept as
   aniso_texture_init_rgba8 keeps them), RGB565 unsigned shorts (native byte order) for
   ANISO_STORAGE_RGB565, RGBA floats for ANISO_STORAGE_RGBA32F (srgb ignored: linear);
   stride in bytes between rows (0 = packed), a multiple of the element (2 bytes RGB565, 4
   floats), the pixels aligned to it. srgb != 0: colour is sRGB-encoded. Errors: as
   _rgba8_mips_with (a chain of the wrong sizes: ANISO_ERROR_BAD_SIZE), ANISO_ERROR_BAD_ENUM for
   a storage out of range, ANISO_ERROR_BAD_STRIDE for a stride or pointer off the
   element; *t unchanged on failure. Memory: aniso_texture_storage_bytes(storage, w, h),
   one allocation. Cost: the copy, and about 0.33 w h texels averaged. */
ANISODEF aniso_result aniso_texture_init_mips_as_with(aniso_texture *t, aniso_storage storage,
                                                      const aniso_mip_level *levels, int level_count, int srgb,
                                                      const aniso_allocator *allocator);
/* A texture that reads the caller's levels where they are (const arrays in flash, or a
   buffer the caller owns), ANISO_STORAGE_RGBA8 or ANISO_STORAGE_RGB565 only (others:
   ANISO_ERROR_BAD_ENUM), pixels as for aniso_texture_init_mips_as_with but with packed rows
   only (stride 0 or exactly a row: else ANISO_ERROR_BAD_STRIDE). The data must not change
   while it is viewed. level_count may be short of the full chain (level 0 alone is the
   usual case): the filters then clamp the level of detail to the coarsest level given,
   as max_lod would; there a footprint beyond the filter's texel bound is shrunk to it
   (EWA's about 32 max_anisotropy texels, the probes' line 65536), and one that covers the whole
   texture (beyond 1e15 texels, or degenerate) reads that level as a one-texel footprint
   would (a full chain reads its 1 x 1 mean). Memory: one allocation of 3076 bytes (RGBA8)
   or 2436 (RGB565), the tables; aniso_texture_free frees that alone. Cost: one pass over
   the given levels (each channel's range). Errors and allocator as above. */
ANISODEF aniso_result aniso_texture_view_mips_with(aniso_texture *t, aniso_storage storage,
                                                   const aniso_mip_level *levels, int level_count, int srgb,
                                                   const aniso_allocator *allocator);
/* Frees the texture's memory and zeroes it; NULL, a zeroed or a freed texture is fine
   (a never-initialized one: see MEMORY AND THREADS at the top). */
ANISODEF void aniso_texture_free(aniso_texture *t);

/* The names before 0.5.0, kept through 0.5.x: each is the function it names, the same arguments and results. */
ANISODEF ANISO_DEPRECATED("use aniso_texture_rgba32f_bytes")
size_t aniso_texture_bytes(int w, int h);
ANISODEF ANISO_DEPRECATED("use aniso_texture_init_rgba8_mips_with")
aniso_result aniso_texture_init_rgba8_mips(aniso_texture *t, const aniso_mip_level *levels, int level_count, int srgb,
                                           const aniso_allocator *allocator);
ANISODEF ANISO_DEPRECATED("use aniso_texture_init_rgba32f_mips_with")
aniso_result aniso_texture_init_rgba32f_mips(aniso_texture *t, const aniso_mip_level *levels, int level_count,
                                             const aniso_allocator *allocator);
ANISODEF ANISO_DEPRECATED("use aniso_texture_init_mips_as_with")
aniso_result aniso_texture_init_mips_as(aniso_texture *t, aniso_storage storage, const aniso_mip_level *levels,
                                        int level_count, int srgb, const aniso_allocator *allocator);
ANISODEF ANISO_DEPRECATED("use aniso_texture_view_mips_with")
aniso_result aniso_texture_view_mips(aniso_texture *t, aniso_storage storage, const aniso_mip_level *levels,
                                     int level_count, int srgb, const aniso_allocator *allocator);

/* How to filter: start from aniso_sampler_default (a zero max_lod means level 0, as
   Vulkan's maxLod), then change what differs. A field out of range never
   gives NaN: an unknown filter acts as ANISO_FILTER_EWA, an unknown wrap as
   ANISO_WRAP_REPEAT, max_anisotropy below 1 or NaN as 1, above ANISO_MAX_ANISOTROPY
   (infinity included) as ANISO_MAX_ANISOTROPY; a NaN lod field as its default, a
   min_lod above max_lod as max_lod, a border channel that is not finite as 0.
   The level of detail of TRILINEAR, ANISOTROPIC, EWA_FAST and EWA is
   clamp(log2(radius) + lod_bias, min_lod, max_lod), then clamped to the pyramid, with
   radius in level-0 texels: TRILINEAR's the major radius, ANISOTROPIC's the major
   radius over its probe count, EWA_FAST's 1.22 times the kept minor radius, EWA's the
   kept minor radius over 2^(1/4) (see the filters). NEAREST and BILINEAR read level 0
   whatever these say (as GL's filters without mipmaps). EWA's bound on the texels a
   pixel reads (see ANISO_MAX_ANISOTROPY), and the probe filters' bound of 65536
   texels on their line of probes, still move them to a coarser level than max_lod
   allows. With ANISO_WRAP_BORDER the last level (1 x 1) is the texture's mean
   everywhere: a footprint that covers the whole texture does not see the border. A
   view's short chain (aniso_texture_view_mips_with) has no such level: its coarsest level
   is clamped to as max_lod would, and sees the border beyond its edges as the others.
   mag_filter (GL's magnification filter): where a pixel is magnified, that is where
   clamp(log2(major radius in level-0 texels) + lod_bias, min_lod, max_lod) <= 0 (GL's
   rule on the footprint's larger axis, the same test for every filter; a footprint
   that covers the texture is never magnified unless max_lod <= 0), ANISO_MAG_NEAREST
   reads level 0 as ANISO_FILTER_NEAREST does and ANISO_MAG_LINEAR as
   ANISO_FILTER_BILINEAR does, bit for bit (the scalar builds' 8-bit outputs within one
   code: THE LEAN PATH's integer blends serve spans without a mag filter); elsewhere, and
   everywhere with ANISO_MAG_DEFAULT (0: a zero-filled sampler's) or an unknown value, the
   filter acts alone. */
typedef enum aniso_mag_filter { ANISO_MAG_DEFAULT = 0, ANISO_MAG_NEAREST, ANISO_MAG_LINEAR } aniso_mag_filter;
typedef struct aniso_sampler {
  aniso_filter filter;
  aniso_wrap wrap_u, wrap_v;
  float max_anisotropy;   /* the eccentricity EWA and EWA_FAST keep, the probes ANISOTROPIC takes */
  float lod_bias;         /* added to the level of detail (default 0): + 1 reads a level coarser */
  float min_lod, max_lod; /* its bounds (defaults 0 and 1000), fractional levels allowed */
  float border[4];        /* ANISO_WRAP_BORDER's colour, linear RGBA as given (default 0, 0, 0, 0) */
  aniso_mag_filter mag_filter; /* where magnified (default and unknown: ANISO_MAG_DEFAULT) */
} aniso_sampler;

/* EWA, repeat both ways, max anisotropy 16, no bias, lod in [0, 1000], a transparent
   black border, ANISO_MAG_DEFAULT; sets every field. */
ANISODEF void aniso_sampler_default(aniso_sampler *s);

/* One pixel: (u, v) its texture coordinates, e its ellipse (from any cache), in
   normalized texture units. out: linear RGBA, each channel within that channel's range
   over the texels (clamped: rounding never crosses it, nor overflows). An
   invalid ellipse (F <= 0, A or C negative), non-finite input, or a NULL t, s or e
   (or a texture not initialized) writes transparent black (0, 0, 0, 0); a NULL out
   writes nothing. Cost in texels read: NEAREST 1, BILINEAR 4, TRILINEAR 8,
   ANISOTROPIC 8 per probe, EWA_FAST 8 per probe (2 ratio + 1 probes, the ratio of
   the axes clamped to max_anisotropy), EWA about 5 + 10 * that ratio, each line of
   texels over its exact extent (a second level over a quarter of the range). */
ANISODEF void aniso_sample(const aniso_texture *t, const aniso_sampler *s, float u, float v,
                           const aniso_ellipse *e, float out[4]);

/* The instruction set this file's implementation was compiled for: "avx512", "avx2",
   "sse2", "neon", or "scalar" (ANISO_NO_SIMD, or none of those). */
ANISODEF const char *aniso_simd_name(void);

/* Runs the lanes of the instruction set named ("sse2", "avx2", "avx512", as aniso_simd_name says) from now
   on, in a build that dispatches at run time (see SIMD at the top): for the same images on every machine, or
   to test a path. ANISO_ERROR_NULL_POINTER for NULL, ANISO_ERROR_BAD_ENUM for a name that none of this
   build's paths has, ANISO_ERROR_UNSUPPORTED for one this processor or operating system does not run; on
   error nothing changes. A build with one path (any other) accepts only its own name. The environment's
   ANISO_SIMD caps the first choice the same way (a name it does not know, it ignores). Call it before
   other threads shade: a span already running keeps its path. */
ANISODEF aniso_result aniso_simd_cap(const char *name);

/* count pixels of row y from x0: (u, v) from the cache's map at the pixel centres,
   in double and wrapped before they are scaled to texels (no precision is lost near
   the horizon), ellipses from the cache, filtered. out_rgba: count * 4 floats,
   linear RGBA; pixels with no footprint, or outside the cache's rectangle, are left
   untouched; a NULL argument or count <= 0 writes nothing. Thread-safe: no state
   but the arguments, works on 64 pixels at a time on the stack. */
ANISODEF void aniso_shade_span(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s,
                               int y, int x0, int count, float *out_rgba);
/* The same into count * 4 bytes of RGBA8 (a game's or display's frame buffer): each
   channel rounded to the nearest byte, colour sRGB-encoded when srgb != 0 (exactly
   rounded: a guess and a comparison, or a table and two), alpha always linear. */
ANISODEF void aniso_shade_span_rgba8(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s,
                                     int y, int x0, int count, unsigned char *out_rgba8, int srgb);
/* The same into count RGB565 values (a display's frame buffer: bits 15-11 red, 10-5 green,
   4-0 blue; alpha dropped): each channel clamped to [0, 1], encoded (sRGB with
   ANISO_RGB565_SRGB, else as it is) and exactly rounded to the nearest of 32 levels (red,
   blue) or 64 (green): by a table and one comparison (every float in [0, 1.5] checked in
   the scalar, float-only and AVX-512 builds), cheaper than the sRGB bytes (a Cortex-M4F's
   figures: docs/EMBEDDED.md). ANISO_RGB565_SWAP swaps the two bytes of each value (SPI
   displays). */
#define ANISO_RGB565_SRGB 1
#define ANISO_RGB565_SWAP 2
ANISODEF void aniso_shade_span_rgb565(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s,
                                      int y, int x0, int count, unsigned short *out_rgb565, int flags);

/* n pixels given by their own (u, v) and ellipses, filtered into out (4 floats each), through the same
   SIMD path as the spans (from the ellipse, as the spans of method 1 do); pixels with an invalid ellipse
   are left untouched (aniso_sample writes zeros there: the one difference). For a rasterizer with its
   own coordinates and derivatives (aniso_ellipse_from_derivatives). A NULL argument or n <= 0 writes
   nothing. Thread-safe, 64 pixels at a time on the stack, as the spans. */
ANISODEF void aniso_sample_n(const aniso_texture *t, const aniso_sampler *s, int n, const float *u, const float *v,
                             const aniso_ellipse *e, float *out_rgba);

/* ==== end of filters declarations ==== */

/* ==== CHOOSING A METHOD: declarations (benchmarks section) ==== */

/* How aniso_choose_method decides. */
typedef enum aniso_choose {
  ANISO_CHOOSE_ESTIMATE,  /* from a fixed cost model; runs nothing, allocates nothing */
  ANISO_CHOOSE_MEASURE    /* times the candidates on this machine for a bounded time */
} aniso_choose;

/* The longest MEASURE may run, in milliseconds of the clock below (default 4). */
#ifndef ANISO_CHOOSE_MEASURE_MS
#define ANISO_CHOOSE_MEASURE_MS 4
#endif

/* The fastest method whose aniso_cache_bytes(method, precision, w, h) is at most
   memory_budget bytes: never one over budget, and with a budget of 0 one of the two
   methods that keep no memory (ANISO_CLASSIC, ANISO_ACCELERATED). "Fastest" means the
   span queries of a built cache (built once, queried every frame); where the map
   changes every frame the build counts too, and methods 1 and 3 lose (see the
   README's benchmarks).
   ESTIMATE ranks the methods by a fixed model of their cost per pixel, measured for
   the portable -O2 build on a 64-bit desktop core: the arithmetic of each method,
   plus the memory traffic of methods 1 and 3 (16 / 4 bytes per pixel in float, twice
   that in double) once their per-pixel array is larger than a desktop's last-level
   cache (8 MB). It runs nothing and allocates nothing.
   MEASURE builds each candidate for a strip of the screen (at most 1024 x 4 pixels,
   under 200 KB each, freed before it returns), queries them in turn, 64 pixels at a
   time, for at most ANISO_CHOOSE_MEASURE_MS of processor time by C's clock(), and
   adds the model's memory traffic (the strip is hot in the processor's caches, so it
   cannot show that). It falls back to ESTIMATE where clock() is missing or coarser
   than 1/64 of the bound (it waits for two ticks to find out) and where no strip can
   be allocated. clock() counts the processor time of the whole process: call it
   while the program's other threads are idle (at start-up, say), or their work both
   shortens the bound and blurs the timing. Under ANISO_NO_CLOCK, MEASURE is ESTIMATE.
   An invalid size or precision gives ANISO_ACCELERATED. Methods left out at compile time
   (ANISO_NO_* at the top) are never chosen, and a precision left out is an invalid one (its
   ANISO_ACCELERATED still cannot be built in it: aniso_cache_init gives ANISO_ERROR_UNSUPPORTED); where
   ANISO_ACCELERATED is left out too, or no kept method fits the budget, the result is
   ANISO_METHOD_COUNT, which aniso_cache_init refuses (ANISO_ERROR_BAD_ENUM). Thread-safe; no
   global state. */
ANISODEF aniso_method aniso_choose_method(int w, int h, aniso_precision precision, size_t memory_budget,
                                          aniso_choose how);

/* ==== end of choosing declarations ==== */

#endif /* ANISO_CACHE_H */

/* ========================================================================== */
/* Stop here if you only want the API: the implementation follows.            */
/* ========================================================================== */

#ifdef ANISO_CACHE_IMPLEMENTATION
#if !defined(ANISO_CACHE_IMPLEMENTATION_DONE) || defined(ANISO__PASS)
/* ANISO__PASS: this file included again by itself, for one more instruction set (RUNTIME DISPATCH at
   the end): only the lane region (the "SIMD" section to "spans") is compiled again. */
#if !defined(ANISO__PASS)
#define ANISO_CACHE_IMPLEMENTATION_DONE

#if defined(ANISO_MALLOC) != defined(ANISO_FREE)
#error "define both ANISO_MALLOC and ANISO_FREE, or neither"
#endif
#ifndef ANISO_MALLOC
#include <stdlib.h>
#define ANISO_MALLOC(size) malloc(size)
#define ANISO_FREE(ptr) free(ptr)
#endif
#ifndef ANISO_ASSERT
#include <assert.h>
#define ANISO_ASSERT(x) assert(x)
#endif
#include <math.h>
#include <float.h>
#include <limits.h>
#include <string.h>
#include <stdint.h>

/* The precision of the per-pixel work (coordinates, footprints, plans, texel positions):
   double, or float in float-only builds, where every double operation is a library call.
   ANISO__R(x) writes a constant in it (a cast the compiler folds). */
#if defined(ANISO_FLOAT_ONLY_ACTIVE) && ANISO_MAX_DIMENSION > 32768
#error "float-only builds take ANISO_MAX_DIMENSION up to 32768 (float pairs' steps: 9 bits beside a 15-bit column)"
#endif
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
typedef float aniso__real;
#define ANISO__SQRT sqrtf
#define ANISO__FABS fabsf
#define ANISO__HUGE 1e38f /* a radius^2 at least this picks the last level */
#define ANISO__TINY 1e-30f
#else
typedef double aniso__real;
#define ANISO__SQRT sqrt
#define ANISO__FABS fabs
#define ANISO__HUGE 1e300
#define ANISO__TINY 1e-300
#endif
#define ANISO__R(x) ((aniso__real)(x))
/* a in float-only builds, b in the others */
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
#define ANISO__FLOAT_ONLY_OR(a, b) (a)
#else
#define ANISO__FLOAT_ONLY_OR(a, b) (b)
#endif
/* 1 / w and 1 / h of a texture or level in that precision */
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
#define ANISO__INV_W(t) ((t)->inv_w_float)
#define ANISO__INV_H(t) ((t)->inv_h_float)
#else
#define ANISO__INV_W(t) ((t)->inv_w)
#define ANISO__INV_H(t) ((t)->inv_h)
#endif

/* Private helpers are static; in ANISO_CACHE_STATIC builds some may go unused. */
#if defined(__GNUC__) || defined(__clang__)
#define ANISO__PRIVATE static __attribute__((unused))
#else
#define ANISO__PRIVATE static
#endif
/* The few helpers of the hot loops (the per-pixel kernels, texel access) are forced
   inline, where the compilers' own choice at -O2 leaves calls; at -Os (code size first)
   the choice is the compiler's. */
#if (defined(__GNUC__) || defined(__clang__)) && defined(__OPTIMIZE_SIZE__) /* -Os: the compiler's choice, for size */
#define ANISO__INLINE static __inline__ __attribute__((unused))
#elif defined(__GNUC__) || defined(__clang__)
#define ANISO__INLINE static __inline__ __attribute__((unused, always_inline))
#else
#define ANISO__INLINE ANISO__PRIVATE
#endif
/* A loop of at most n iterations unrolled (gcc, clang): -O2 leaves the hot loops' few fixed iterations rolled, and
   arrays of vectors indexed by the counter in memory, where -O3 unrolls them. */
#if defined(__GNUC__) || defined(__clang__)
#define ANISO__PRAGMA(text) _Pragma(#text)
#endif
#if ((defined(__GNUC__) && __GNUC__ >= 8) || defined(__clang__)) && defined(__OPTIMIZE__) && !defined(__OPTIMIZE_SIZE__)
#define ANISO__UNROLL(n) ANISO__PRAGMA(GCC unroll n) /* (gcc 8 on; -O0 would warn that it ignores it) */
#else
#define ANISO__UNROLL(n)
#endif
/* Lane arrays aligned to the widest vector: a vectorizing compiler may store into them with
   aligned moves. */
#if defined(__GNUC__) || defined(__clang__)
#define ANISO__ALIGNED __attribute__((aligned(64)))
#elif defined(_MSC_VER)
#define ANISO__ALIGNED __declspec(align(64))
#else
#define ANISO__ALIGNED
#endif
/* Kept a call of its own: its frame is then on the stack only while it runs. */
#if defined(__GNUC__) || defined(__clang__)
#define ANISO__OUT_OF_LINE static __attribute__((unused, noinline))
#elif defined(_MSC_VER)
#define ANISO__OUT_OF_LINE static __declspec(noinline)
#else
#define ANISO__OUT_OF_LINE ANISO__PRIVATE
#endif

/* ==== CORE IMPLEMENTATION ==== */

/* ---- results --------------------------------------------------------------------------------- */

ANISODEF const char *aniso_result_string(aniso_result r) {
  switch (r) {
    case ANISO_OK: return "ok";
    case ANISO_ERROR_NULL_POINTER: return "a required pointer is NULL";
    case ANISO_ERROR_BAD_SIZE: return "size out of range (w, h in 1..ANISO_MAX_DIMENSION, rectangle within int)";
    case ANISO_ERROR_NOT_FINITE: return "a map coefficient is not finite";
    case ANISO_ERROR_SINGULAR_MAP: return "the map is singular (determinant zero or not finite)";
    case ANISO_ERROR_DEGENERATE_QUAD: return "degenerate quad (equal or collinear points, non-convex, non-finite)";
    case ANISO_ERROR_OUT_OF_MEMORY: return "out of memory";
    case ANISO_ERROR_BAD_ENUM: return "an enum argument is out of range";
    case ANISO_ERROR_NOT_INITIALIZED: return "the cache is not initialized (never built, or freed)";
    case ANISO_ERROR_BAD_STRIDE: return "bad stride (smaller than a row, or overflowing)";
    case ANISO_ERROR_BEHIND_CAMERA:
      return "a vertex at or behind the eye (inv_w <= 0): clip against the near plane first";
    case ANISO_ERROR_UNSUPPORTED:
      return "an instruction set this processor or operating system does not run, or a part left out (ANISO_NO_*)";
  }
  return "unknown aniso_result";
}

/* ---- memory with a context ------------------------------------------------------------------- */

/* The allocator an object keeps: the caller's, or all zeros for ANISO_MALLOC / ANISO_FREE.
   0 for one with a function missing. */
ANISO__PRIVATE int aniso__allocator_from(const aniso_allocator *given, aniso_allocator *kept) {
  memset(kept, 0, sizeof(*kept));
  if (!given) return 1;
  if (!given->alloc || !given->free) return 0;
  *kept = *given;
  return 1;
}
ANISO__PRIVATE void *aniso__alloc(const aniso_allocator *a, size_t size) {
  return a->alloc ? (a->alloc)(size, a->user) : ANISO_MALLOC(size);
}
ANISO__PRIVATE void aniso__free(const aniso_allocator *a, void *ptr) {
  if (!ptr) return;
  if (a->alloc) (a->free)(ptr, a->user); /* parenthesized: a caller's free macro cannot take it */
  else ANISO_FREE(ptr);
}

/* ---- the projective map ---------------------------------------------------------------------- */

/* A screen, viewport or texture size the library accepts. */
ANISO__PRIVATE int aniso__size_ok(int w, int h) {
  return w >= 1 && h >= 1 && w <= ANISO_MAX_DIMENSION && h <= ANISO_MAX_DIMENSION;
}

ANISO__PRIVATE int aniso__map_is_finite(const aniso_map *m) {
  const double *k = &m->a;
  int n;
  for (n = 0; n < 9; n++)
    if (!isfinite(k[n])) return 0;
  return 1;
}

/* The determinant of the nine coefficients k[0..8] (a..i). */
ANISO__PRIVATE double aniso__det9(const double *k) {
  return k[0] * (k[4] * k[8] - k[5] * k[7]) - k[1] * (k[3] * k[8] - k[5] * k[6]) + k[2] * (k[3] * k[7] - k[4] * k[6]);
}

/* 1 where the normalized nine k[0..8] are singular to double's rounding: |det| <=
   ANISO__SINGULAR_C DBL_EPSILON |r1| |r2| |r3|, the rows' Euclidean lengths (each scaled
   by its largest element, so that no square underflows). */
#define ANISO__SINGULAR_C 16.0
ANISO__PRIVATE double aniso__row_length(const double *r) {
  double b = fmax(fabs(r[0]), fmax(fabs(r[1]), fabs(r[2])));
  return b > 0.0 ? b * sqrt((r[0] / b) * (r[0] / b) + (r[1] / b) * (r[1] / b) + (r[2] / b) * (r[2] / b)) : 0.0;
}
ANISO__PRIVATE int aniso__singular9(const double *k) {
  return !(fabs(aniso__det9(k)) > ANISO__SINGULAR_C * DBL_EPSILON * aniso__row_length(k) * aniso__row_length(k + 3) *
                                      aniso__row_length(k + 6));
}

/* The nine coefficients k[0..8] scaled by a power of two (exact while none becomes a
   denormal) so that the largest |coefficient| is in [0.5, 1). The map is homogeneous:
   the same map, whose determinant and products neither overflow nor underflow
   whatever the caller's scale (1e-300 or 1e300 times another map). Returns 0, out
   a copy of k, when the nine are all zero or one is not finite; out may be k. */
ANISO__PRIVATE int aniso__normalize9(const double *k, double *out) {
  double big = 0.0;
  int n, exponent = 0;
  for (n = 0; n < 9; n++) big = isfinite(k[n]) ? fmax(big, fabs(k[n])) : (double)INFINITY;
  if (!(big > 0.0 && big <= DBL_MAX)) {
    for (n = 0; n < 9; n++) out[n] = k[n];
    return 0;
  }
  frexp(big, &exponent);
  for (n = 0; n < 9; n++) out[n] = ldexp(k[n], -exponent);
  return 1;
}

/* The contract's checks on a map: finite coefficients first, then a determinant
   that is not zero to rounding (aniso__singular9), once normalized (so that no scale of
   the map is refused). */
ANISO__PRIVATE aniso_result aniso__map_check(const aniso_map *m) {
  double n[9];
  if (!aniso__map_is_finite(m)) return ANISO_ERROR_NOT_FINITE;
  if (!aniso__normalize9(&m->a, n) || aniso__singular9(n)) return ANISO_ERROR_SINGULAR_MAP;
  return ANISO_OK;
}

/* The adjugate of a 3x3 matrix (row-major): its inverse times its determinant. */
ANISO__PRIVATE void aniso__adjugate(const double *S, double *adj) {
  adj[0] = S[4] * S[8] - S[5] * S[7]; adj[1] = S[2] * S[7] - S[1] * S[8]; adj[2] = S[1] * S[5] - S[2] * S[4];
  adj[3] = S[5] * S[6] - S[3] * S[8]; adj[4] = S[0] * S[8] - S[2] * S[6]; adj[5] = S[2] * S[3] - S[0] * S[5];
  adj[6] = S[3] * S[7] - S[4] * S[6]; adj[7] = S[1] * S[6] - S[0] * S[7]; adj[8] = S[0] * S[4] - S[1] * S[3];
}

/* Heckbert's square-to-quad map: the unit square's corners (0,0), (1,0), (1,1), (0,1)
   go to the quad's points 0..3. Column-vector convention: [X Y W] = M [s t 1]. */
ANISO__PRIVATE void aniso__square_to_quad(const double *p, double M[9]) {
  double dx1 = p[2] - p[4], dx2 = p[6] - p[4], dx3 = p[0] - p[2] + p[4] - p[6];
  double dy1 = p[3] - p[5], dy2 = p[7] - p[5], dy3 = p[1] - p[3] + p[5] - p[7];
  double g = 0.0, h = 0.0;
  if (dx3 != 0.0 || dy3 != 0.0) { /* projective; an affine quad (a parallelogram) has g = h = 0 */
    double den = dx1 * dy2 - dx2 * dy1;
    g = (dx3 * dy2 - dx2 * dy3) / den;
    h = (dx1 * dy3 - dx3 * dy1) / den;
  }
  M[0] = p[2] - p[0] + g * p[2]; M[1] = p[6] - p[0] + h * p[6]; M[2] = p[0];
  M[3] = p[3] - p[1] + g * p[3]; M[4] = p[7] - p[1] + h * p[7]; M[5] = p[1];
  M[6] = g;                      M[7] = h;                      M[8] = 1.0;
}

/* Twice the signed area of the triangle o, q, r (points of two coordinates), and whether it is
   not clearly non-zero (within the rounding of its two edge vectors: equal or collinear points). */
ANISO__PRIVATE double aniso__turn(const double *o, const double *q, const double *r, int *flat) {
  double ux = q[0] - o[0], uy = q[1] - o[1], vx = r[0] - o[0], vy = r[1] - o[1];
  double cross = ux * vy - uy * vx, scale = sqrt((ux * ux + uy * uy) * (vx * vx + vy * vy));
  *flat = !(fabs(cross) > 64.0 * DBL_EPSILON * scale);
  return cross;
}

/* Two equal points, three collinear ones (within rounding), a non-finite coordinate,
   or a quad that is not convex: the turns at its four corners (consecutive cross
   products) must all have one sign, whichever it is. No projective map sends a convex
   quad to a non-convex one, and Dn would not be positive at all four corners. */
ANISO__PRIVATE int aniso__quad_is_degenerate(const double *p) {
  int k, left = 0, flat;
  for (k = 0; k < 8; k++)
    if (!isfinite(p[k])) return 1;
  for (k = 0; k < 4; k++) {
    double cross = aniso__turn(p + 2 * k, p + 2 * ((k + 1) % 4), p + 2 * ((k + 2) % 4), &flat);
    if (flat) return 1;
    left += cross > 0.0;
  }
  return left != 0 && left != 4;
}

ANISODEF aniso_result aniso_map_from_quad(aniso_map *map, const double screen_xy[8], const double tex_uv[8]) {
  double S[9], T[9], adj[9], M[9], cx = 0.0, cy = 0.0;
  aniso_map m;
  int r, k;
  aniso_result res;
  if (!map || !screen_xy || !tex_uv) return ANISO_ERROR_NULL_POINTER;
  if (aniso__quad_is_degenerate(screen_xy) || aniso__quad_is_degenerate(tex_uv)) return ANISO_ERROR_DEGENERATE_QUAD;
  aniso__square_to_quad(screen_xy, S);
  aniso__square_to_quad(tex_uv, T);
  aniso__adjugate(S, adj); /* screen -> square is S's inverse; the adjugate serves, the scale cancels */
  for (r = 0; r < 3; r++)
    for (k = 0; k < 3; k++) M[3 * r + k] = T[3 * r] * adj[k] + T[3 * r + 1] * adj[3 + k] + T[3 * r + 2] * adj[6 + k];
  m.a = M[0]; m.b = M[1]; m.c = M[2]; m.d = M[3]; m.e = M[4]; m.f = M[5]; m.g = M[6]; m.h = M[7]; m.i = M[8];
  for (k = 0; k < 4; k++) { cx += 0.25 * screen_xy[2 * k]; cy += 0.25 * screen_xy[2 * k + 1]; }
  if (m.g * cx + m.h * cy + m.i < 0.0) {
    double *c = &m.a;
    for (k = 0; k < 9; k++) c[k] = -c[k];
  }
  res = aniso__map_check(&m);
  if (res != ANISO_OK) return res == ANISO_ERROR_NOT_FINITE ? ANISO_ERROR_DEGENERATE_QUAD : res;
  *map = m;
  return ANISO_OK;
}

/* The affine function (coefficients of x, y, 1) through value[k] at screen vertex k,
   relative to vertex 0 (better conditioned far from the origin); cross: aniso__turn of the three vertices. */
ANISO__PRIVATE void aniso__affine_through(const double *p, double cross, const double value[3], double *k) {
  double d1 = value[1] - value[0], d2 = value[2] - value[0];
  k[0] = (d1 * (p[5] - p[1]) - d2 * (p[3] - p[1])) / cross;
  k[1] = (d2 * (p[2] - p[0]) - d1 * (p[4] - p[0])) / cross;
  k[2] = value[0] - k[0] * p[0] - k[1] * p[1];
}

ANISODEF aniso_result aniso_map_from_triangle(aniso_map *map, const double screen_xy[6], const double inv_w[3],
                                              const double tex_uv[6]) {
  double cross, uq[3], vq[3];
  aniso_map m;
  int k, flat_screen, flat_texture;
  aniso_result res;
  if (!map || !screen_xy || !inv_w || !tex_uv) return ANISO_ERROR_NULL_POINTER;
  for (k = 0; k < 6; k++)
    if (!isfinite(screen_xy[k]) || !isfinite(tex_uv[k]) || !isfinite(inv_w[k / 2])) return ANISO_ERROR_NOT_FINITE;
  for (k = 0; k < 3; k++)
    if (!(inv_w[k] > 0.0)) return ANISO_ERROR_BEHIND_CAMERA;
  cross = aniso__turn(screen_xy, screen_xy + 2, screen_xy + 4, &flat_screen);
  (void)aniso__turn(tex_uv, tex_uv + 2, tex_uv + 4, &flat_texture);
  if (flat_screen || flat_texture) return ANISO_ERROR_DEGENERATE_QUAD;
  for (k = 0; k < 3; k++) { uq[k] = tex_uv[2 * k] * inv_w[k]; vq[k] = tex_uv[2 * k + 1] * inv_w[k]; }
  aniso__affine_through(screen_xy, cross, uq, &m.a);
  aniso__affine_through(screen_xy, cross, vq, &m.d);
  aniso__affine_through(screen_xy, cross, inv_w, &m.g);
  res = aniso__map_check(&m);
  if (res != ANISO_OK) return res == ANISO_ERROR_NOT_FINITE ? res : ANISO_ERROR_DEGENERATE_QUAD;
  *map = m;
  return ANISO_OK;
}

/* aniso_map_uv on a normalized map (the cache's): no product can overflow there. */
ANISO__PRIVATE int aniso__map_uv(const aniso_map *map, double x, double y, double *u, double *v) {
  double dn, uu, vv;
  dn = map->g * x + map->h * y + map->i;
  if (!(dn > 0.0)) return 0; /* also rejects NaN */
  uu = (map->a * x + map->b * y + map->c) / dn;
  vv = (map->d * x + map->e * y + map->f) / dn;
  if (!isfinite(uu) || !isfinite(vv)) return 0;
  *u = uu;
  *v = vv;
  return 1;
}

ANISODEF int aniso_map_uv(const aniso_map *map, double x, double y, double *u, double *v) {
  aniso_map n;
  if (!map || !u || !v || !aniso__normalize9(&map->a, &n.a)) return 0;
  return aniso__map_uv(&n, x, y, u, v);
}

ANISODEF void aniso_map_scroll(aniso_map *map, double du, double dv) {
  if (!map) return;
  map->a += du * map->g; map->b += du * map->h; map->c += du * map->i;
  map->d += dv * map->g; map->e += dv * map->h; map->f += dv * map->i;
}

ANISODEF aniso_result aniso_map_from_plane(aniso_map *map, const double clip_from_world[16], int w, int h,
                                           const double origin[3], const double axis_u[3], const double axis_v[3]) {
  const double *M = clip_from_world;
  double K[12], H[9], adj[9], det, *c;
  aniso_map m;
  int r, k;
  aniso_result res;
  if (!map || !M || !origin || !axis_u || !axis_v) return ANISO_ERROR_NULL_POINTER;
  if (!aniso__size_ok(w, h)) return ANISO_ERROR_BAD_SIZE;
  for (k = 0; k < 16; k++)
    if (!isfinite(M[k])) return ANISO_ERROR_NOT_FINITE;
  for (k = 0; k < 3; k++)
    if (!isfinite(origin[k]) || !isfinite(axis_u[k]) || !isfinite(axis_v[k])) return ANISO_ERROR_NOT_FINITE;
  /* clip = K (s, t, 1): the plane's parametrization through the camera */
  for (r = 0; r < 4; r++) {
    const double *row = M + 4 * r;
    K[3 * r + 0] = row[0] * axis_u[0] + row[1] * axis_u[1] + row[2] * axis_u[2];
    K[3 * r + 1] = row[0] * axis_v[0] + row[1] * axis_v[1] + row[2] * axis_v[2];
    K[3 * r + 2] = row[0] * origin[0] + row[1] * origin[1] + row[2] * origin[2] + row[3];
  }
  /* to homogeneous pixels: X = (x + w) W / 2, Y = (W - y) H / 2, W = clip w */
  for (k = 0; k < 3; k++) {
    H[k] = 0.5 * w * (K[k] + K[9 + k]);
    H[3 + k] = 0.5 * h * (K[9 + k] - K[3 + k]);
    H[6 + k] = K[9 + k];
  }
  /* pixels -> (s, t) is H's inverse: its adjugate with det's sign keeps Dn, a positive
     multiple of 1 / W, positive; H normalized first, so that no scale of M is refused */
  if (!aniso__normalize9(H, H)) return ANISO_ERROR_SINGULAR_MAP;
  aniso__adjugate(H, adj);
  det = aniso__det9(H);
  if (aniso__singular9(H)) return ANISO_ERROR_SINGULAR_MAP;
  for (c = &m.a, k = 0; k < 9; k++) c[k] = det > 0.0 ? adj[k] : -adj[k];
  res = aniso__map_check(&m);
  if (res != ANISO_OK) return ANISO_ERROR_SINGULAR_MAP;
  *map = m;
  return ANISO_OK;
}

/* ---- derivative constants -------------------------------------------------------------------- */

/* 2^-e with e the exponent of big: big times it is in [0.5, 1). */
ANISO__PRIVATE double aniso__power_of_two_below(double big) {
  int exponent = 0;
  if (big > 0.0) frexp(big, &exponent);
  return ldexp(1.0, -exponent);
}

/* The map is homogeneous: scaling all nine coefficients changes nothing. Scale by a
   power of two (exact) so that max(|g|, |h|, |i|) is in [0.5, 1): equal maps up to
   such a scale, and scrolled maps (same g, h, i), give identical denominators.
   ANISO_CLASSIC, which evaluates u and v themselves, gets a copy scaled so that all
   nine are below 1: then no per-pixel value can leave float's range. */
ANISO__PRIVATE void aniso__terms_from_map(aniso__terms *k, const aniso_map *m) {
  double raw[9], big = 0.0, n[9], s;
  int j;
  aniso__normalize9(&m->a, raw); /* first, so that no scale of the map overflows below */
  s = aniso__power_of_two_below(fmax(fabs(raw[6]), fmax(fabs(raw[7]), fabs(raw[8]))));
  for (j = 0; j < 9; j++) { n[j] = raw[j] * s; big = fmax(big, fabs(raw[j])); }
  /* n = a b c / d e f / g h i, normalized */
  k->n1_0 = n[0] * n[8] - n[2] * n[6]; k->n1_y = n[0] * n[7] - n[1] * n[6];
  k->n2_0 = n[3] * n[8] - n[5] * n[6]; k->n2_y = n[3] * n[7] - n[4] * n[6];
  k->n3_0 = n[1] * n[8] - n[2] * n[7]; k->n3_x = n[1] * n[6] - n[0] * n[7];
  k->n4_0 = n[4] * n[8] - n[5] * n[7]; k->n4_x = n[4] * n[6] - n[3] * n[7];
  k->g = n[6]; k->h = n[7]; k->i = n[8];
  k->det = aniso__det9(n);
  s = aniso__power_of_two_below(big);
  for (j = 0; j < 9; j++) k->classic[j] = raw[j] * s;
  k->classic_det = aniso__det9(k->classic);
}

ANISO__PRIVATE int aniso__terms_are_finite(const aniso__terms *k) {
  const double *v = &k->n1_0;
  size_t n;
  for (n = 0; n < sizeof(*k) / sizeof(double); n++)
    if (!isfinite(v[n])) return 0;
  return k->det != 0.0 && k->classic_det != 0.0;
}

/* Numerators agree over the rectangle when they agree at its first and last row
   (or column): they are linear. Tolerance: far below float rounding, and below the
   double accuracy bound, relative to the new map's largest numerator in the
   rectangle (so a repeated update with the same map decides the same way). */
#define ANISO__SAME_TERMS_TOLERANCE 1e-11

ANISO__PRIVATE double aniso__max4(double p, double q, double r, double s) {
  return fmax(fmax(fabs(p), fabs(q)), fmax(fabs(r), fabs(s)));
}

ANISO__PRIVATE double aniso__numerator_scale(const aniso__terms *k, double y0, double y1, double x0, double x1) {
  return fmax(
      fmax(aniso__max4(k->n1_0 + k->n1_y * y0, k->n1_0 + k->n1_y * y1, k->n2_0 + k->n2_y * y0, k->n2_0 + k->n2_y * y1),
           aniso__max4(k->n3_0 + k->n3_x * x0, k->n3_0 + k->n3_x * x1, k->n4_0 + k->n4_x * x0, k->n4_0 + k->n4_x * x1)),
      DBL_MIN);
}

/* Do two linear functions p0 + p1 t and q0 + q1 t agree at t = t0 and t = t1? */
ANISO__PRIVATE int aniso__linear_same(double p0, double p1, double q0, double q1, double t0, double t1, double tol) {
  return fabs((p0 + p1 * t0) - (q0 + q1 * t0)) <= tol && fabs((p0 + p1 * t1) - (q0 + q1 * t1)) <= tol;
}

/* ---- what each method keeps ------------------------------------------------------------------ */

/* Row terms (h values each), column terms (w values each), values per pixel. The
   memory formulas, the allocation and the layout all come from this one table. */
static const unsigned char aniso__kept[ANISO_METHOD_COUNT][3] = {
  {0, 0, 0}, /* ANISO_CLASSIC */
  {0, 0, 0}, /* ANISO_ACCELERATED */
  {0, 0, 4}, /* ANISO_CACHE_ELLIPSE: A, B, C, F */
  {2, 2, 0}, /* ANISO_CACHE_NUMERATORS: n1, n2 per row; n3, n4 per column */
  {2, 2, 1}, /* ANISO_CACHE_NUMERATORS_DENOMINATORS: the same and Dn per pixel */
  {3, 3, 0}  /* ANISO_CACHE_SEPARABLE: n2^2, -2 n1 n2, n1^2 per row; n4^2, -2 n3 n4, n3^2 per column */
};

/* unsigned: where enums are short (arm-none-eabi-gcc), a test of >= 0 is always true and warns */
ANISO__PRIVATE int aniso__method_ok(aniso_method m) { return (unsigned)m < (unsigned)ANISO_METHOD_COUNT; }
ANISO__PRIVATE int aniso__precision_ok(aniso_precision p) { return p == ANISO_FLOAT || p == ANISO_DOUBLE; }

/* The methods and the double caches left out at compile time (ANISO_NO_* at the top): bit m for method m.
   Constant tests, so that the compiler drops their code: ANISO__IS(m, M) is m == M where M is compiled in, 0
   where it is left out; ANISO__IS_DOUBLE(p) likewise. */
#if defined(ANISO_NO_CLASSIC)
#define ANISO__NO_CLASSIC (1 << ANISO_CLASSIC)
#else
#define ANISO__NO_CLASSIC 0
#endif
#if defined(ANISO_NO_ACCELERATED)
#define ANISO__NO_ACCELERATED (1 << ANISO_ACCELERATED)
#else
#define ANISO__NO_ACCELERATED 0
#endif
#if defined(ANISO_NO_CACHE_ELLIPSE)
#define ANISO__NO_CACHE_ELLIPSE (1 << ANISO_CACHE_ELLIPSE)
#else
#define ANISO__NO_CACHE_ELLIPSE 0
#endif
#if defined(ANISO_NO_CACHE_NUMERATORS)
#define ANISO__NO_CACHE_NUMERATORS (1 << ANISO_CACHE_NUMERATORS)
#else
#define ANISO__NO_CACHE_NUMERATORS 0
#endif
#if defined(ANISO_NO_CACHE_NUMERATORS_DENOMINATORS)
#define ANISO__NO_CACHE_NUMERATORS_DENOMINATORS (1 << ANISO_CACHE_NUMERATORS_DENOMINATORS)
#else
#define ANISO__NO_CACHE_NUMERATORS_DENOMINATORS 0
#endif
#if defined(ANISO_NO_CACHE_SEPARABLE)
#define ANISO__NO_CACHE_SEPARABLE (1 << ANISO_CACHE_SEPARABLE)
#else
#define ANISO__NO_CACHE_SEPARABLE 0
#endif
#if defined(ANISO_NO_DOUBLE_CACHE)
#define ANISO__NO_DOUBLE_CACHE 1
#else
#define ANISO__NO_DOUBLE_CACHE 0
#endif
#define ANISO__METHODS_LEFT_OUT                                                                          \
  (ANISO__NO_CLASSIC | ANISO__NO_ACCELERATED | ANISO__NO_CACHE_ELLIPSE | ANISO__NO_CACHE_NUMERATORS |      \
   ANISO__NO_CACHE_NUMERATORS_DENOMINATORS | ANISO__NO_CACHE_SEPARABLE)
#define ANISO__METHOD_IN(M) ((ANISO__METHODS_LEFT_OUT >> (M) & 1) == 0)
#define ANISO__IS(m, M) (ANISO__METHOD_IN(M) && (m) == (M))
#define ANISO__IS_DOUBLE(p) (!ANISO__NO_DOUBLE_CACHE && (p) == ANISO_DOUBLE)
/* whether a method compiled in keeps row and column terms (methods 2, 3, ours), values per pixel (methods 1, 3) */
#define ANISO__LINES_IN \
  (ANISO__METHOD_IN(ANISO_CACHE_NUMERATORS) || ANISO__METHOD_IN(ANISO_CACHE_NUMERATORS_DENOMINATORS) || \
   ANISO__METHOD_IN(ANISO_CACHE_SEPARABLE))
#define ANISO__PIXELS_IN \
  (ANISO__METHOD_IN(ANISO_CACHE_ELLIPSE) || ANISO__METHOD_IN(ANISO_CACHE_NUMERATORS_DENOMINATORS))
ANISO__PRIVATE int aniso__compiled_in(aniso_method m, aniso_precision p) {
  return ANISO__METHOD_IN(m) && (!ANISO__NO_DOUBLE_CACHE || p != ANISO_DOUBLE);
}

ANISODEF size_t aniso_cache_bytes(aniso_method method, aniso_precision precision, int w, int h) {
  size_t sw, sh, per_pixel, per_row, per_column, values, size;
  if (!aniso__method_ok(method) || !aniso__precision_ok(precision) || !aniso__compiled_in(method, precision) ||
      !aniso__size_ok(w, h))
    return 0;
  sw = (size_t)w; sh = (size_t)h;
  per_row = aniso__kept[method][0]; per_column = aniso__kept[method][1]; per_pixel = aniso__kept[method][2];
  size = precision == ANISO_FLOAT ? sizeof(float) : sizeof(double);
  if (per_pixel && sw > SIZE_MAX / sh / per_pixel) return 0;
  values = per_pixel * sw * sh;
  if (per_row * sh > SIZE_MAX - values) return 0;
  values += per_row * sh;
  if (per_column * sw > SIZE_MAX - values) return 0;
  values += per_column * sw;
  if (values > SIZE_MAX / size) return 0;
  return values * size;
}

#endif /* !ANISO__PASS: the core up to here */

/* ---- the instruction set (see SIMD at the top) ----------------------------------------------- */

/* The gates are the compiler's own macros (gcc, clang and MSVC define them for the target they build for):
   AVX-512 where __AVX512F__, AVX2 where __AVX2__, SSE2 on every x86-64 build, NEON on AArch64. The caller's
   ANISO_NO_SIMD (the portable scalar code, the reference every SIMD build is tested against), ANISO_NO_AVX2
   (at most SSE2) and ANISO_NO_AVX512 (at most AVX2) lower them; ANISO_NO_FMA keeps a * b + c in two roundings.
   An x86-64 build whose flags have no AVX2 (a default build) dispatches (ANISO__DISPATCH, unless
   ANISO_NO_DISPATCH): from here the ellipse kernels, then the sections "SIMD" to "spans", are compiled as
   SSE2, then again in each pass (ANISO__PASS: RUNTIME DISPATCH at the end of the implementation), whose
   instruction set stands in for the compiler's macros. */

/* The macros that differ between passes, or that one pass defines and another does not (a redefinition warns,
   a macro left defined does not: gcc -dM -E of the -mavx2 -mfma and AVX-512 builds shows them): the baseline's
   kept, restored after the pass (the pop list at the end of "spans"). */
#if defined(ANISO__PASS)
#pragma push_macro("ANISO__AVX512")
#pragma push_macro("ANISO__AVX2")
#pragma push_macro("ANISO__FMA")
#pragma push_macro("ANISO__ISA_SUFFIX")
#pragma push_macro("ANISO__VD")
#pragma push_macro("ANISO__VF")
#pragma push_macro("ANISO__EWA_WALK")
#pragma push_macro("ANISO__EWA_LISTED")
#pragma push_macro("ANISO__EWA_LISTS")
#undef ANISO__AVX512
#undef ANISO__AVX2
#undef ANISO__FMA
#undef ANISO__ISA_SUFFIX
#undef ANISO__VD
#undef ANISO__VF
#undef ANISO__EWA_WALK
#undef ANISO__EWA_LISTED
#undef ANISO__EWA_LISTS
#endif
#if !defined(ANISO_NO_SIMD) && !defined(ANISO_FLOAT_ONLY_ACTIVE) /* float-only: the scalar code */
#if !defined(ANISO__PASS) && !defined(ANISO_NO_DISPATCH) && !defined(ANISO_NO_AVX2) && !defined(__AVX2__) && \
    (defined(__x86_64__) || defined(_M_X64)) && (defined(__GNUC__) || defined(__clang__) || defined(_MSC_VER))
#define ANISO__DISPATCH 1
#define ANISO__PASS_AVX2 2
#define ANISO__PASS_AVX512 3
#endif
#if defined(ANISO__PASS) && ANISO__PASS == ANISO__PASS_AVX512
#define ANISO__AVX512 1
#elif defined(ANISO__PASS)
#define ANISO__AVX2 1
#elif defined(__AVX512F__) && !defined(ANISO_NO_AVX512) && !defined(ANISO_NO_AVX2)
#define ANISO__AVX512 1
#elif defined(__AVX2__) && !defined(ANISO_NO_AVX2)
#define ANISO__AVX2 1
#endif
#if defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2)
#define ANISO__SSE2 1
#include <emmintrin.h>
#if defined(ANISO__AVX512) || defined(ANISO__AVX2) || defined(ANISO__DISPATCH)
#include <immintrin.h>
#endif
#elif (defined(__ARM_NEON) || defined(_M_ARM64)) && (defined(__aarch64__) || defined(_M_ARM64))
#define ANISO__NEON 1
#include <arm_neon.h>
#endif
#endif
#if defined(ANISO__SSE2) || defined(ANISO__NEON)
#define ANISO__SIMD 1
#endif
/* A hint that the cache line at an address is read soon: no fault, no value changes. */
#if !defined(ANISO__PREFETCH) && (defined(__GNUC__) || defined(__clang__))
#define ANISO__PREFETCH(address) __builtin_prefetch(address)
#elif !defined(ANISO__PREFETCH) && defined(ANISO__SSE2)
#define ANISO__PREFETCH(address) _mm_prefetch((const char *)(address), _MM_HINT_T0)
#elif !defined(ANISO__PREFETCH)
#define ANISO__PREFETCH(address) ((void)(address))
#endif
/* The helpers' madd as one fused multiply-add where the target has it (AVX-512 and AArch64 always do; x86
   otherwise with __FMA__), unless ANISO_NO_FMA. */
#if !defined(ANISO_NO_FMA) && (defined(ANISO__AVX512) || defined(ANISO__NEON) || defined(ANISO__PASS) || \
                               (defined(ANISO__SSE2) && (defined(__FMA__) || (defined(_MSC_VER) && defined(__AVX2__)))))
#define ANISO__FMA 1
#if defined(ANISO__SSE2) && !defined(ANISO__AVX512) && !defined(ANISO__AVX2)
#include <immintrin.h>
#endif
#endif

/* A pass's functions are compiled for its instruction set (MSVC compiles any intrinsic without flags), and
   every file-scope name the region defines carries the pass's suffix (none in the baseline): the list below. */
#if defined(ANISO__PASS) && defined(__clang__) && ANISO__PASS == ANISO__PASS_AVX512
#pragma clang attribute push(__attribute__((target("avx512f,avx512bw,avx512dq,avx512vl,avx2,fma"))), \
                             apply_to = function)
#elif defined(ANISO__PASS) && defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#elif defined(ANISO__PASS) && defined(__GNUC__)
#pragma GCC push_options
#if ANISO__PASS == ANISO__PASS_AVX512
#pragma GCC target("avx512f,avx512bw,avx512dq,avx512vl,avx2,fma")
#else
#pragma GCC target("avx2,fma")
#endif
#endif
#if defined(ANISO__AVX512) && defined(__GNUC__) && !defined(__clang__)
/* gcc's own AVX-512 intrinsics warn: g++ 12's _mm512_undefined_pd, inlined, "may be used uninitialized" (gcc
   bug 105593); at -O0, where some are macros, their casts' sign conversions */
#pragma GCC diagnostic push
#if __GNUC__ < 13
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#if !defined(__OPTIMIZE__)
#pragma GCC diagnostic ignored "-Wsign-conversion"
#endif
#endif
#if defined(ANISO__DISPATCH)
#if !defined(ANISO__PASS)
#define ANISO__ISA_SUFFIX
#elif ANISO__PASS == ANISO__PASS_AVX512
#define ANISO__ISA_SUFFIX _avx512
#else
#define ANISO__ISA_SUFFIX _avx2
#endif
#define ANISO__ISA_NAME(name) ANISO__ISA_CAT(name, ANISO__ISA_SUFFIX)
#define ANISO__ISA_CAT(a, b) ANISO__ISA_CAT2(a, b)
#define ANISO__ISA_CAT2(a, b) a##b
#endif
/* Every function, table, struct tag and typedef the passes compile (the ellipse kernels, "SIMD" to "spans")
   defines at file scope, but for the parts a pass skips (texture and pyramid, the public functions), renamed
   per pass. Keep it sorted. A name missing is a
   redefinition error in a dispatched build (make test's dispatch configurations) unless one pass alone
   defines it (AVX-512's EWA listing); a name the region no longer defines is harmless. */
#if defined(ANISO__DISPATCH) && !defined(ANISO__PASS)
#define aniso__bilinear ANISO__ISA_NAME(aniso__bilinear)
#define aniso__bilinear4 ANISO__ISA_NAME(aniso__bilinear4)
#define aniso__bilinear_at ANISO__ISA_NAME(aniso__bilinear_at)
#define aniso__bilinear_inline ANISO__ISA_NAME(aniso__bilinear_inline)
#define aniso__bilinear_lanes16 ANISO__ISA_NAME(aniso__bilinear_lanes16)
#define aniso__bilinear_numbered ANISO__ISA_NAME(aniso__bilinear_numbered)
#define aniso__bilinear_reads ANISO__ISA_NAME(aniso__bilinear_reads)
#define aniso__bilinear_taps ANISO__ISA_NAME(aniso__bilinear_taps)
#define aniso__bilinear_taps_simd ANISO__ISA_NAME(aniso__bilinear_taps_simd)
#define aniso__bilinear_uv ANISO__ISA_NAME(aniso__bilinear_uv)
#define aniso__bilinear_value ANISO__ISA_NAME(aniso__bilinear_value)
#define aniso__block ANISO__ISA_NAME(aniso__block)
#define aniso__block_footprint ANISO__ISA_NAME(aniso__block_footprint)
#define aniso__bound_probe_line ANISO__ISA_NAME(aniso__bound_probe_line)
#define aniso__ceil ANISO__ISA_NAME(aniso__ceil)
#define aniso__centre_kept ANISO__ISA_NAME(aniso__centre_kept)
#define aniso__chunk ANISO__ISA_NAME(aniso__chunk)
#define aniso__chunk_arrays ANISO__ISA_NAME(aniso__chunk_arrays)
#define aniso__chunk_ellipses ANISO__ISA_NAME(aniso__chunk_ellipses)
#define aniso__chunk_footprint ANISO__ISA_NAME(aniso__chunk_footprint)
#define aniso__code565 ANISO__ISA_NAME(aniso__code565)
#define aniso__codes_out ANISO__ISA_NAME(aniso__codes_out)
#define aniso__columns_group_d ANISO__ISA_NAME(aniso__columns_group_d)
#define aniso__columns_group_f ANISO__ISA_NAME(aniso__columns_group_f)
#define aniso__coords ANISO__ISA_NAME(aniso__coords)
#define aniso__encode_chunk ANISO__ISA_NAME(aniso__encode_chunk)
#define aniso__encode_rgb565 ANISO__ISA_NAME(aniso__encode_rgb565)
#define aniso__encode_rgba8 ANISO__ISA_NAME(aniso__encode_rgba8)
#define aniso__ewa_axes ANISO__ISA_NAME(aniso__ewa_axes)
#define aniso__ewa_block ANISO__ISA_NAME(aniso__ewa_block)
#define aniso__ewa_fast_weights ANISO__ISA_NAME(aniso__ewa_fast_weights)
#define aniso__ewa_frame ANISO__ISA_NAME(aniso__ewa_frame)
#define aniso__ewa_frame_from ANISO__ISA_NAME(aniso__ewa_frame_from)
#define aniso__ewa_frame_of ANISO__ISA_NAME(aniso__ewa_frame_of)
#define aniso__ewa_frames_simd ANISO__ISA_NAME(aniso__ewa_frames_simd)
#define aniso__ewa_lane_axes ANISO__ISA_NAME(aniso__ewa_lane_axes)
#define aniso__ewa_lane_shapes ANISO__ISA_NAME(aniso__ewa_lane_shapes)
#define aniso__ewa_level ANISO__ISA_NAME(aniso__ewa_level)
#define aniso__ewa_line_state ANISO__ISA_NAME(aniso__ewa_line_state)
#define aniso__ewa_lines ANISO__ISA_NAME(aniso__ewa_lines)
#define aniso__ewa_lines_of ANISO__ISA_NAME(aniso__ewa_lines_of)
#define aniso__ewa_list ANISO__ISA_NAME(aniso__ewa_list)
#define aniso__ewa_list_of ANISO__ISA_NAME(aniso__ewa_list_of)
#define aniso__ewa_list_walk ANISO__ISA_NAME(aniso__ewa_list_walk)
#define aniso__ewa_listable ANISO__ISA_NAME(aniso__ewa_listable)
#define aniso__ewa_listed_sum ANISO__ISA_NAME(aniso__ewa_listed_sum)
#define aniso__ewa_listed_walk ANISO__ISA_NAME(aniso__ewa_listed_walk)
#define aniso__ewa_prefetch ANISO__ISA_NAME(aniso__ewa_prefetch)
#define aniso__ewa_run ANISO__ISA_NAME(aniso__ewa_run)
#define aniso__ewa_setup ANISO__ISA_NAME(aniso__ewa_setup)
#define aniso__ewa_shape ANISO__ISA_NAME(aniso__ewa_shape)
#define aniso__ewa_shape_at ANISO__ISA_NAME(aniso__ewa_shape_at)
#define aniso__ewa_shapes_at ANISO__ISA_NAME(aniso__ewa_shapes_at)
#define aniso__ewa_sum_walks ANISO__ISA_NAME(aniso__ewa_sum_walks)
#define aniso__ewa_sums ANISO__ISA_NAME(aniso__ewa_sums)
#define aniso__ewa_texel ANISO__ISA_NAME(aniso__ewa_texel)
#define aniso__ewa_texels16 ANISO__ISA_NAME(aniso__ewa_texels16)
#define aniso__ewa_texels32 ANISO__ISA_NAME(aniso__ewa_texels32)
#define aniso__ewa_walk ANISO__ISA_NAME(aniso__ewa_walk)
#define aniso__ewa_walk_listed ANISO__ISA_NAME(aniso__ewa_walk_listed)
#define aniso__ewa_walk_simd ANISO__ISA_NAME(aniso__ewa_walk_simd)
#define aniso__ewa_walks ANISO__ISA_NAME(aniso__ewa_walks)
#define aniso__ewa_weights ANISO__ISA_NAME(aniso__ewa_weights)
#define aniso__ewa_wrap ANISO__ISA_NAME(aniso__ewa_wrap)
#define aniso__filter ANISO__ISA_NAME(aniso__filter)
#define aniso__filter_anisotropic ANISO__ISA_NAME(aniso__filter_anisotropic)
#define aniso__filter_chunk ANISO__ISA_NAME(aniso__filter_chunk)
#define aniso__filter_ewa ANISO__ISA_NAME(aniso__filter_ewa)
#define aniso__filter_ewa_fast ANISO__ISA_NAME(aniso__filter_ewa_fast)
#define aniso__float_normal ANISO__ISA_NAME(aniso__float_normal)
#define aniso__floor ANISO__ISA_NAME(aniso__floor)
#define aniso__footprint ANISO__ISA_NAME(aniso__footprint)
#define aniso__footprint_of ANISO__ISA_NAME(aniso__footprint_of)
#define aniso__footprints_simd ANISO__ISA_NAME(aniso__footprints_simd)
#define aniso__from_derivatives_d ANISO__ISA_NAME(aniso__from_derivatives_d)
#define aniso__from_derivatives_f ANISO__ISA_NAME(aniso__from_derivatives_f)
#define aniso__from_numerators_d ANISO__ISA_NAME(aniso__from_numerators_d)
#define aniso__from_numerators_f ANISO__ISA_NAME(aniso__from_numerators_f)
#define aniso__huge_border_linear ANISO__ISA_NAME(aniso__huge_border_linear)
#define aniso__iceilf ANISO__ISA_NAME(aniso__iceilf)
#define aniso__ifloor ANISO__ISA_NAME(aniso__ifloor)
#define aniso__ifloorf ANISO__ISA_NAME(aniso__ifloorf)
#define aniso__isa_name ANISO__ISA_NAME(aniso__isa_name)
#define aniso__isotropic_bilinear ANISO__ISA_NAME(aniso__isotropic_bilinear)
#define aniso__isotropic_chunk ANISO__ISA_NAME(aniso__isotropic_chunk)
#define aniso__isotropic_filter ANISO__ISA_NAME(aniso__isotropic_filter)
#define aniso__isotropic_levels ANISO__ISA_NAME(aniso__isotropic_levels)
#define aniso__isotropic_positions ANISO__ISA_NAME(aniso__isotropic_positions)
#define aniso__isotropic_reads ANISO__ISA_NAME(aniso__isotropic_reads)
#define aniso__lane_accelerated_d ANISO__ISA_NAME(aniso__lane_accelerated_d)
#define aniso__lane_accelerated_f ANISO__ISA_NAME(aniso__lane_accelerated_f)
#define aniso__lane_classic_d ANISO__ISA_NAME(aniso__lane_classic_d)
#define aniso__lane_classic_f ANISO__ISA_NAME(aniso__lane_classic_f)
#define aniso__lane_ellipses_of ANISO__ISA_NAME(aniso__lane_ellipses_of)
#define aniso__lane_from_derivatives_d ANISO__ISA_NAME(aniso__lane_from_derivatives_d)
#define aniso__lane_from_derivatives_f ANISO__ISA_NAME(aniso__lane_from_derivatives_f)
#define aniso__lane_from_numerators_d ANISO__ISA_NAME(aniso__lane_from_numerators_d)
#define aniso__lane_from_numerators_f ANISO__ISA_NAME(aniso__lane_from_numerators_f)
#define aniso__lane_major_direction ANISO__ISA_NAME(aniso__lane_major_direction)
#define aniso__lane_map ANISO__ISA_NAME(aniso__lane_map)
#define aniso__lane_map_of ANISO__ISA_NAME(aniso__lane_map_of)
#define aniso__lane_map_uv ANISO__ISA_NAME(aniso__lane_map_uv)
#define aniso__lane_numerators_d ANISO__ISA_NAME(aniso__lane_numerators_d)
#define aniso__lane_numerators_f ANISO__ISA_NAME(aniso__lane_numerators_f)
#define aniso__lane_separable_d ANISO__ISA_NAME(aniso__lane_separable_d)
#define aniso__lane_separable_f ANISO__ISA_NAME(aniso__lane_separable_f)
#define aniso__lane_sides ANISO__ISA_NAME(aniso__lane_sides)
#define aniso__lane_store_d ANISO__ISA_NAME(aniso__lane_store_d)
#define aniso__lane_store_f ANISO__ISA_NAME(aniso__lane_store_f)
#define aniso__lane_uv ANISO__ISA_NAME(aniso__lane_uv)
#define aniso__lanes_valid ANISO__ISA_NAME(aniso__lanes_valid)
#define aniso__lean_at ANISO__ISA_NAME(aniso__lean_at)
#define aniso__lean_bilinear ANISO__ISA_NAME(aniso__lean_bilinear)
#define aniso__lean_chunk ANISO__ISA_NAME(aniso__lean_chunk)
#define aniso__lean_coords ANISO__ISA_NAME(aniso__lean_coords)
#define aniso__lean_filter ANISO__ISA_NAME(aniso__lean_filter)
#define aniso__lean_footprints_simd ANISO__ISA_NAME(aniso__lean_footprints_simd)
#define aniso__lean_level ANISO__ISA_NAME(aniso__lean_level)
#define aniso__lean_mask ANISO__ISA_NAME(aniso__lean_mask)
#define aniso__lean_nearest_at ANISO__ISA_NAME(aniso__lean_nearest_at)
#define aniso__lean_read ANISO__ISA_NAME(aniso__lean_read)
#define aniso__lean_taps ANISO__ISA_NAME(aniso__lean_taps)
#define aniso__level565 ANISO__ISA_NAME(aniso__level565)
#define aniso__level_sides ANISO__ISA_NAME(aniso__level_sides)
#define aniso__level_sum ANISO__ISA_NAME(aniso__level_sum)
#define aniso__line_at_d ANISO__ISA_NAME(aniso__line_at_d)
#define aniso__line_d ANISO__ISA_NAME(aniso__line_d)
#define aniso__line_f ANISO__ISA_NAME(aniso__line_f)
#define aniso__line_group_d ANISO__ISA_NAME(aniso__line_group_d)
#define aniso__line_group_f ANISO__ISA_NAME(aniso__line_group_f)
#define aniso__linear_byte ANISO__ISA_NAME(aniso__linear_byte)
#define aniso__linear_level5 ANISO__ISA_NAME(aniso__linear_level5)
#define aniso__linear_level6 ANISO__ISA_NAME(aniso__linear_level6)
#define aniso__lod_of ANISO__ISA_NAME(aniso__lod_of)
#define aniso__lod_plain ANISO__ISA_NAME(aniso__lod_plain)
#define aniso__log2_inv ANISO__ISA_NAME(aniso__log2_inv)
#define aniso__log2_step ANISO__ISA_NAME(aniso__log2_step)
#define aniso__mag_chunk ANISO__ISA_NAME(aniso__mag_chunk)
#define aniso__magnified ANISO__ISA_NAME(aniso__magnified)
#define aniso__major_direction ANISO__ISA_NAME(aniso__major_direction)
#define aniso__masked_index ANISO__ISA_NAME(aniso__masked_index)
#define aniso__masked_texel ANISO__ISA_NAME(aniso__masked_texel)
#define aniso__md ANISO__ISA_NAME(aniso__md)
#define aniso__md_and ANISO__ISA_NAME(aniso__md_and)
#define aniso__md_bits ANISO__ISA_NAME(aniso__md_bits)
#define aniso__md_or ANISO__ISA_NAME(aniso__md_or)
#define aniso__mf ANISO__ISA_NAME(aniso__mf)
#define aniso__mf_and ANISO__ISA_NAME(aniso__mf_and)
#define aniso__mf_bits ANISO__ISA_NAME(aniso__mf_bits)
#define aniso__mf_or ANISO__ISA_NAME(aniso__mf_or)
#define aniso__mod ANISO__ISA_NAME(aniso__mod)
#define aniso__nearest_at ANISO__ISA_NAME(aniso__nearest_at)
#define aniso__nearest_index ANISO__ISA_NAME(aniso__nearest_index)
#define aniso__nearest_index_near ANISO__ISA_NAME(aniso__nearest_index_near)
#define aniso__nearest_lanes16 ANISO__ISA_NAME(aniso__nearest_lanes16)
#define aniso__nearest_out ANISO__ISA_NAME(aniso__nearest_out)
#define aniso__nearest_reads ANISO__ISA_NAME(aniso__nearest_reads)
#define aniso__nearest_texel ANISO__ISA_NAME(aniso__nearest_texel)
#define aniso__next_filter ANISO__ISA_NAME(aniso__next_filter)
#define aniso__ones ANISO__ISA_NAME(aniso__ones)
#define aniso__or ANISO__ISA_NAME(aniso__or)
#define aniso__pack565 ANISO__ISA_NAME(aniso__pack565)
#define aniso__params ANISO__ISA_NAME(aniso__params)
#define aniso__params_from ANISO__ISA_NAME(aniso__params_from)
#define aniso__pick_level ANISO__ISA_NAME(aniso__pick_level)
#define aniso__pick_level_inline ANISO__ISA_NAME(aniso__pick_level_inline)
#define aniso__pick_level_of ANISO__ISA_NAME(aniso__pick_level_of)
#define aniso__pick_levels ANISO__ISA_NAME(aniso__pick_levels)
#define aniso__pixels ANISO__ISA_NAME(aniso__pixels)
#define aniso__plan ANISO__ISA_NAME(aniso__plan)
#define aniso__plan_anisotropic ANISO__ISA_NAME(aniso__plan_anisotropic)
#define aniso__plan_chunk ANISO__ISA_NAME(aniso__plan_chunk)
#define aniso__plan_ewa ANISO__ISA_NAME(aniso__plan_ewa)
#define aniso__plan_ewa_bound ANISO__ISA_NAME(aniso__plan_ewa_bound)
#define aniso__plan_ewa_fast ANISO__ISA_NAME(aniso__plan_ewa_fast)
#define aniso__plan_ewa_levels ANISO__ISA_NAME(aniso__plan_ewa_levels)
#define aniso__plan_ewa_shapes_simd ANISO__ISA_NAME(aniso__plan_ewa_shapes_simd)
#define aniso__plan_ewa_simd ANISO__ISA_NAME(aniso__plan_ewa_simd)
#define aniso__plan_finish ANISO__ISA_NAME(aniso__plan_finish)
#define aniso__plan_of ANISO__ISA_NAME(aniso__plan_of)
#define aniso__plan_probes_simd ANISO__ISA_NAME(aniso__plan_probes_simd)
#define aniso__plan_start ANISO__ISA_NAME(aniso__plan_start)
#define aniso__plan_trilinear ANISO__ISA_NAME(aniso__plan_trilinear)
#define aniso__planned_filter ANISO__ISA_NAME(aniso__planned_filter)
#define aniso__prefetch ANISO__ISA_NAME(aniso__prefetch)
#define aniso__prefetch_box ANISO__ISA_NAME(aniso__prefetch_box)
#define aniso__prefetch_texel ANISO__ISA_NAME(aniso__prefetch_texel)
#define aniso__prepare ANISO__ISA_NAME(aniso__prepare)
#define aniso__probe_batch ANISO__ISA_NAME(aniso__probe_batch)
#define aniso__probe_centre_lanes ANISO__ISA_NAME(aniso__probe_centre_lanes)
#define aniso__probe_centres_far ANISO__ISA_NAME(aniso__probe_centres_far)
#define aniso__probe_chunk ANISO__ISA_NAME(aniso__probe_chunk)
#define aniso__probe_group ANISO__ISA_NAME(aniso__probe_group)
#define aniso__probe_group_drop ANISO__ISA_NAME(aniso__probe_group_drop)
#define aniso__probe_group_inside ANISO__ISA_NAME(aniso__probe_group_inside)
#define aniso__probe_group_lanes ANISO__ISA_NAME(aniso__probe_group_lanes)
#define aniso__probe_group_of ANISO__ISA_NAME(aniso__probe_group_of)
#define aniso__probe_line ANISO__ISA_NAME(aniso__probe_line)
#define aniso__probe_line_clear ANISO__ISA_NAME(aniso__probe_line_clear)
#define aniso__probe_line_of ANISO__ISA_NAME(aniso__probe_line_of)
#define aniso__probe_line_simd ANISO__ISA_NAME(aniso__probe_line_simd)
#define aniso__probe_lines ANISO__ISA_NAME(aniso__probe_lines)
#define aniso__probe_plans ANISO__ISA_NAME(aniso__probe_plans)
#define aniso__probe_quad_sum ANISO__ISA_NAME(aniso__probe_quad_sum)
#define aniso__probe_read ANISO__ISA_NAME(aniso__probe_read)
#define aniso__probe_reads ANISO__ISA_NAME(aniso__probe_reads)
#define aniso__probe_slots ANISO__ISA_NAME(aniso__probe_slots)
#define aniso__probe_sum ANISO__ISA_NAME(aniso__probe_sum)
#define aniso__probe_sum_fixed ANISO__ISA_NAME(aniso__probe_sum_fixed)
#define aniso__probe_sums ANISO__ISA_NAME(aniso__probe_sums)
#define aniso__probe_taps ANISO__ISA_NAME(aniso__probe_taps)
#define aniso__probe_unit ANISO__ISA_NAME(aniso__probe_unit)
#define aniso__probes ANISO__ISA_NAME(aniso__probes)
#define aniso__probes_encoded ANISO__ISA_NAME(aniso__probes_encoded)
#define aniso__probes_encoded_of ANISO__ISA_NAME(aniso__probes_encoded_of)
#define aniso__probes_fixed ANISO__ISA_NAME(aniso__probes_fixed)
#define aniso__probes_fixed_of ANISO__ISA_NAME(aniso__probes_fixed_of)
#define aniso__real_add ANISO__ISA_NAME(aniso__real_add)
#define aniso__real_log2 ANISO__ISA_NAME(aniso__real_log2)
#define aniso__real_lookup16 ANISO__ISA_NAME(aniso__real_lookup16)
#define aniso__real_mul ANISO__ISA_NAME(aniso__real_mul)
#define aniso__real_set1 ANISO__ISA_NAME(aniso__real_set1)
#define aniso__real_split ANISO__ISA_NAME(aniso__real_split)
#define aniso__real_sub ANISO__ISA_NAME(aniso__real_sub)
#define aniso__rgb565 ANISO__ISA_NAME(aniso__rgb565)
#define aniso__row16 ANISO__ISA_NAME(aniso__row16)
#define aniso__row16_load ANISO__ISA_NAME(aniso__row16_load)
#define aniso__row16_pair ANISO__ISA_NAME(aniso__row16_pair)
#define aniso__row16_texel ANISO__ISA_NAME(aniso__row16_texel)
#define aniso__row_d ANISO__ISA_NAME(aniso__row_d)
#define aniso__row_f ANISO__ISA_NAME(aniso__row_f)
#define aniso__row_line_d ANISO__ISA_NAME(aniso__row_line_d)
#define aniso__row_line_f ANISO__ISA_NAME(aniso__row_line_f)
#define aniso__row_of_d ANISO__ISA_NAME(aniso__row_of_d)
#define aniso__row_of_f ANISO__ISA_NAME(aniso__row_of_f)
#define aniso__rows16 ANISO__ISA_NAME(aniso__rows16)
#define aniso__sample ANISO__ISA_NAME(aniso__sample)
#define aniso__sample_d ANISO__ISA_NAME(aniso__sample_d)
#define aniso__sample_n ANISO__ISA_NAME(aniso__sample_n)
#define aniso__shade_chunk ANISO__ISA_NAME(aniso__shade_chunk)
#define aniso__shade_span ANISO__ISA_NAME(aniso__shade_span)
#define aniso__span_accelerated_d ANISO__ISA_NAME(aniso__span_accelerated_d)
#define aniso__span_accelerated_f ANISO__ISA_NAME(aniso__span_accelerated_f)
#define aniso__span_classic_d ANISO__ISA_NAME(aniso__span_classic_d)
#define aniso__span_classic_f ANISO__ISA_NAME(aniso__span_classic_f)
#define aniso__span_d ANISO__ISA_NAME(aniso__span_d)
#define aniso__span_ellipse_d ANISO__ISA_NAME(aniso__span_ellipse_d)
#define aniso__span_ellipse_f ANISO__ISA_NAME(aniso__span_ellipse_f)
#define aniso__span_f ANISO__ISA_NAME(aniso__span_f)
#define aniso__span_numerators_d ANISO__ISA_NAME(aniso__span_numerators_d)
#define aniso__span_numerators_f ANISO__ISA_NAME(aniso__span_numerators_f)
#define aniso__span_scalar_d ANISO__ISA_NAME(aniso__span_scalar_d)
#define aniso__span_scalar_f ANISO__ISA_NAME(aniso__span_scalar_f)
#define aniso__span_separable_d ANISO__ISA_NAME(aniso__span_separable_d)
#define aniso__span_separable_f ANISO__ISA_NAME(aniso__span_separable_f)
#define aniso__srgb_bucket ANISO__ISA_NAME(aniso__srgb_bucket)
#define aniso__srgb_bucket5 ANISO__ISA_NAME(aniso__srgb_bucket5)
#define aniso__srgb_bucket6 ANISO__ISA_NAME(aniso__srgb_bucket6)
#define aniso__srgb_byte_of ANISO__ISA_NAME(aniso__srgb_byte_of)
#define aniso__srgb_code ANISO__ISA_NAME(aniso__srgb_code)
#define aniso__srgb_level5 ANISO__ISA_NAME(aniso__srgb_level5)
#define aniso__srgb_level6 ANISO__ISA_NAME(aniso__srgb_level6)
#define aniso__srgb_pieces ANISO__ISA_NAME(aniso__srgb_pieces)
#define aniso__srgb_poly ANISO__ISA_NAME(aniso__srgb_poly)
#define aniso__store_d ANISO__ISA_NAME(aniso__store_d)
#define aniso__store_f ANISO__ISA_NAME(aniso__store_f)
#define aniso__store_linear ANISO__ISA_NAME(aniso__store_linear)
#define aniso__store_linear_held ANISO__ISA_NAME(aniso__store_linear_held)
#define aniso__stored16_out ANISO__ISA_NAME(aniso__stored16_out)
#define aniso__tap ANISO__ISA_NAME(aniso__tap)
#define aniso__tap_slots ANISO__ISA_NAME(aniso__tap_slots)
#define aniso__taps ANISO__ISA_NAME(aniso__taps)
#define aniso__taps4 ANISO__ISA_NAME(aniso__taps4)
#define aniso__taps4_add16 ANISO__ISA_NAME(aniso__taps4_add16)
#define aniso__taps4_sum ANISO__ISA_NAME(aniso__taps4_sum)
#define aniso__taps4_zero ANISO__ISA_NAME(aniso__taps4_zero)
#define aniso__taps_simd ANISO__ISA_NAME(aniso__taps_simd)
#define aniso__texel ANISO__ISA_NAME(aniso__texel)
#define aniso__texel_at ANISO__ISA_NAME(aniso__texel_at)
#define aniso__texel_centre ANISO__ISA_NAME(aniso__texel_centre)
#define aniso__texel_centre_inline ANISO__ISA_NAME(aniso__texel_centre_inline)
#define aniso__texel_numbered ANISO__ISA_NAME(aniso__texel_numbered)
#define aniso__texel_quad ANISO__ISA_NAME(aniso__texel_quad)
#define aniso__texel_terms ANISO__ISA_NAME(aniso__texel_terms)
#define aniso__texel_terms_of ANISO__ISA_NAME(aniso__texel_terms_of)
#define aniso__to_double ANISO__ISA_NAME(aniso__to_double)
#define aniso__to_float ANISO__ISA_NAME(aniso__to_float)
#define aniso__trilinear ANISO__ISA_NAME(aniso__trilinear)
#define aniso__trilinear_chunk ANISO__ISA_NAME(aniso__trilinear_chunk)
#define aniso__trilinear_coords ANISO__ISA_NAME(aniso__trilinear_coords)
#define aniso__trilinear_in_float ANISO__ISA_NAME(aniso__trilinear_in_float)
#define aniso__trilinear_level ANISO__ISA_NAME(aniso__trilinear_level)
#define aniso__trilinear_masked ANISO__ISA_NAME(aniso__trilinear_masked)
#define aniso__trilinear_reads ANISO__ISA_NAME(aniso__trilinear_reads)
#define aniso__trilinear_sum ANISO__ISA_NAME(aniso__trilinear_sum)
#define aniso__trilinear_taps ANISO__ISA_NAME(aniso__trilinear_taps)
#define aniso__trilinear_taps_of ANISO__ISA_NAME(aniso__trilinear_taps_of)
#define aniso__trilinear_texels ANISO__ISA_NAME(aniso__trilinear_texels)
#define aniso__uv_chunk ANISO__ISA_NAME(aniso__uv_chunk)
#define aniso__uv_walk ANISO__ISA_NAME(aniso__uv_walk)
#define aniso__uv_walk_at ANISO__ISA_NAME(aniso__uv_walk_at)
#define aniso__uv_walk_start ANISO__ISA_NAME(aniso__uv_walk_start)
#define aniso__v4 ANISO__ISA_NAME(aniso__v4)
#define aniso__v4_add ANISO__ISA_NAME(aniso__v4_add)
#define aniso__v4_fast_weight ANISO__ISA_NAME(aniso__v4_fast_weight)
#define aniso__v4_lerp ANISO__ISA_NAME(aniso__v4_lerp)
#define aniso__v4_load ANISO__ISA_NAME(aniso__v4_load)
#define aniso__v4_load16 ANISO__ISA_NAME(aniso__v4_load16)
#define aniso__v4_load16_pair ANISO__ISA_NAME(aniso__v4_load16_pair)
#define aniso__v4_madd ANISO__ISA_NAME(aniso__v4_madd)
#define aniso__v4_max ANISO__ISA_NAME(aniso__v4_max)
#define aniso__v4_min ANISO__ISA_NAME(aniso__v4_min)
#define aniso__v4_mul ANISO__ISA_NAME(aniso__v4_mul)
#define aniso__v4_set1 ANISO__ISA_NAME(aniso__v4_set1)
#define aniso__v4_store ANISO__ISA_NAME(aniso__v4_store)
#define aniso__v8 ANISO__ISA_NAME(aniso__v8)
#define aniso__v8_fold ANISO__ISA_NAME(aniso__v8_fold)
#define aniso__v8_join ANISO__ISA_NAME(aniso__v8_join)
#define aniso__v8_load16_pair ANISO__ISA_NAME(aniso__v8_load16_pair)
#define aniso__v8_madd ANISO__ISA_NAME(aniso__v8_madd)
#define aniso__v8_mul ANISO__ISA_NAME(aniso__v8_mul)
#define aniso__v8_set2 ANISO__ISA_NAME(aniso__v8_set2)
#define aniso__vd ANISO__ISA_NAME(aniso__vd)
#define aniso__vd_abs ANISO__ISA_NAME(aniso__vd_abs)
#define aniso__vd_add ANISO__ISA_NAME(aniso__vd_add)
#define aniso__vd_clear ANISO__ISA_NAME(aniso__vd_clear)
#define aniso__vd_div ANISO__ISA_NAME(aniso__vd_div)
#define aniso__vd_floor ANISO__ISA_NAME(aniso__vd_floor)
#define aniso__vd_ge ANISO__ISA_NAME(aniso__vd_ge)
#define aniso__vd_gt ANISO__ISA_NAME(aniso__vd_gt)
#define aniso__vd_iota ANISO__ISA_NAME(aniso__vd_iota)
#define aniso__vd_keep ANISO__ISA_NAME(aniso__vd_keep)
#define aniso__vd_load ANISO__ISA_NAME(aniso__vd_load)
#define aniso__vd_load4_float ANISO__ISA_NAME(aniso__vd_load4_float)
#define aniso__vd_load_float ANISO__ISA_NAME(aniso__vd_load_float)
#define aniso__vd_log2 ANISO__ISA_NAME(aniso__vd_log2)
#define aniso__vd_lookup16 ANISO__ISA_NAME(aniso__vd_lookup16)
#define aniso__vd_max ANISO__ISA_NAME(aniso__vd_max)
#define aniso__vd_min ANISO__ISA_NAME(aniso__vd_min)
#define aniso__vd_mul ANISO__ISA_NAME(aniso__vd_mul)
#define aniso__vd_period ANISO__ISA_NAME(aniso__vd_period)
#define aniso__vd_select ANISO__ISA_NAME(aniso__vd_select)
#define aniso__vd_set1 ANISO__ISA_NAME(aniso__vd_set1)
#define aniso__vd_split ANISO__ISA_NAME(aniso__vd_split)
#define aniso__vd_sqrt ANISO__ISA_NAME(aniso__vd_sqrt)
#define aniso__vd_store ANISO__ISA_NAME(aniso__vd_store)
#define aniso__vd_store4 ANISO__ISA_NAME(aniso__vd_store4)
#define aniso__vd_store_float ANISO__ISA_NAME(aniso__vd_store_float)
#define aniso__vd_store_int ANISO__ISA_NAME(aniso__vd_store_int)
#define aniso__vd_sub ANISO__ISA_NAME(aniso__vd_sub)
#define aniso__vd_wrap2 ANISO__ISA_NAME(aniso__vd_wrap2)
#define aniso__vf ANISO__ISA_NAME(aniso__vf)
#define aniso__vf_abs ANISO__ISA_NAME(aniso__vf_abs)
#define aniso__vf_add ANISO__ISA_NAME(aniso__vf_add)
#define aniso__vf_clear ANISO__ISA_NAME(aniso__vf_clear)
#define aniso__vf_code ANISO__ISA_NAME(aniso__vf_code)
#define aniso__vf_code565 ANISO__ISA_NAME(aniso__vf_code565)
#define aniso__vf_div ANISO__ISA_NAME(aniso__vf_div)
#define aniso__vf_fast_weight ANISO__ISA_NAME(aniso__vf_fast_weight)
#define aniso__vf_floor ANISO__ISA_NAME(aniso__vf_floor)
#define aniso__vf_fold4 ANISO__ISA_NAME(aniso__vf_fold4)
#define aniso__vf_ge ANISO__ISA_NAME(aniso__vf_ge)
#define aniso__vf_greater ANISO__ISA_NAME(aniso__vf_greater)
#define aniso__vf_gt ANISO__ISA_NAME(aniso__vf_gt)
#define aniso__vf_halved ANISO__ISA_NAME(aniso__vf_halved)
#define aniso__vf_int ANISO__ISA_NAME(aniso__vf_int)
#define aniso__vf_keep ANISO__ISA_NAME(aniso__vf_keep)
#define aniso__vf_linear_byte ANISO__ISA_NAME(aniso__vf_linear_byte)
#define aniso__vf_load ANISO__ISA_NAME(aniso__vf_load)
#define aniso__vf_load4 ANISO__ISA_NAME(aniso__vf_load4)
#define aniso__vf_load_quad ANISO__ISA_NAME(aniso__vf_load_quad)
#define aniso__vf_log2 ANISO__ISA_NAME(aniso__vf_log2)
#define aniso__vf_lookup ANISO__ISA_NAME(aniso__vf_lookup)
#define aniso__vf_lookup16 ANISO__ISA_NAME(aniso__vf_lookup16)
#define aniso__vf_madd ANISO__ISA_NAME(aniso__vf_madd)
#define aniso__vf_max ANISO__ISA_NAME(aniso__vf_max)
#define aniso__vf_min ANISO__ISA_NAME(aniso__vf_min)
#define aniso__vf_mul ANISO__ISA_NAME(aniso__vf_mul)
#define aniso__vf_of_vd ANISO__ISA_NAME(aniso__vf_of_vd)
#define aniso__vf_piece_entry ANISO__ISA_NAME(aniso__vf_piece_entry)
#define aniso__vf_round ANISO__ISA_NAME(aniso__vf_round)
#define aniso__vf_select ANISO__ISA_NAME(aniso__vf_select)
#define aniso__vf_set1 ANISO__ISA_NAME(aniso__vf_set1)
#define aniso__vf_split ANISO__ISA_NAME(aniso__vf_split)
#define aniso__vf_spread4 ANISO__ISA_NAME(aniso__vf_spread4)
#define aniso__vf_sqrt ANISO__ISA_NAME(aniso__vf_sqrt)
#define aniso__vf_srgb_byte ANISO__ISA_NAME(aniso__vf_srgb_byte)
#define aniso__vf_srgb_guess ANISO__ISA_NAME(aniso__vf_srgb_guess)
#define aniso__vf_srgb_piece ANISO__ISA_NAME(aniso__vf_srgb_piece)
#define aniso__vf_store ANISO__ISA_NAME(aniso__vf_store)
#define aniso__vf_store4 ANISO__ISA_NAME(aniso__vf_store4)
#define aniso__vf_store_int ANISO__ISA_NAME(aniso__vf_store_int)
#define aniso__vf_store_rgba8 ANISO__ISA_NAME(aniso__vf_store_rgba8)
#define aniso__vf_store_u16 ANISO__ISA_NAME(aniso__vf_store_u16)
#define aniso__vf_sub ANISO__ISA_NAME(aniso__vf_sub)
#define aniso__vf_texels ANISO__ISA_NAME(aniso__vf_texels)
#define aniso__vf_texels16 ANISO__ISA_NAME(aniso__vf_texels16)
#define aniso__vf_texels4_16 ANISO__ISA_NAME(aniso__vf_texels4_16)
#define aniso__vf_total ANISO__ISA_NAME(aniso__vf_total)
#define aniso__vf_trunc ANISO__ISA_NAME(aniso__vf_trunc)
#define aniso__vf_unit ANISO__ISA_NAME(aniso__vf_unit)
#define aniso__vf_wrap2 ANISO__ISA_NAME(aniso__vf_wrap2)
#define aniso__vi ANISO__ISA_NAME(aniso__vi)
#define aniso__vi_add ANISO__ISA_NAME(aniso__vi_add)
#define aniso__vi_and ANISO__ISA_NAME(aniso__vi_and)
#define aniso__vi_float ANISO__ISA_NAME(aniso__vi_float)
#define aniso__vi_gt ANISO__ISA_NAME(aniso__vi_gt)
#define aniso__vi_iota ANISO__ISA_NAME(aniso__vi_iota)
#define aniso__vi_mul ANISO__ISA_NAME(aniso__vi_mul)
#define aniso__vi_select ANISO__ISA_NAME(aniso__vi_select)
#define aniso__vi_set1 ANISO__ISA_NAME(aniso__vi_set1)
#define aniso__vi_store ANISO__ISA_NAME(aniso__vi_store)
#define aniso__vi_sub ANISO__ISA_NAME(aniso__vi_sub)
#define aniso__wrap_index ANISO__ISA_NAME(aniso__wrap_index)
#define aniso__wrap_near ANISO__ISA_NAME(aniso__wrap_near)
#define aniso__wrap_ok ANISO__ISA_NAME(aniso__wrap_ok)
#define aniso__wrap_run ANISO__ISA_NAME(aniso__wrap_run)
#endif

/* Where a span goes: floats (f), bytes (rgba8) or RGB565 values (rgb565), the one not NULL; flags:
   ANISO_RGB565_SRGB (both encodings), ANISO_RGB565_SWAP. One type for every pass (their entries share it). */
#if !defined(ANISO__PASS)
typedef struct aniso__span_out {
  float *f;
  unsigned char *rgba8;
  unsigned short *rgb565;
  int flags;
} aniso__span_out;
#endif

/* The public calls that reach the lanes go through the chosen pass's entries (RUNTIME DISPATCH), else
   straight to this build's. */
#if defined(ANISO__DISPATCH) && !defined(ANISO__PASS)
typedef struct aniso__isa {
  const char *(*isa_name)(void);
  void (*span_f)(const aniso_cache *c, int row, int col, int n, aniso_ellipse *out);
  void (*span_d)(const aniso_cache *c, int row, int col, int n, aniso_ellipse_d *out);
  void (*shade_span)(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s, int y, int x0, int count,
                     const aniso__span_out *out);
  void (*sample)(const aniso_texture *t, const aniso_sampler *s, float u, float v, const aniso_ellipse *e,
                 float out[4]);
  void (*sample_n)(const aniso_texture *t, const aniso_sampler *s, int n, const float *u, const float *v,
                   const aniso_ellipse *e, float *out_rgba);
} aniso__isa;
ANISO__PRIVATE const aniso__isa *aniso__isa_chosen(void);
#define ANISO__DISPATCHED(entry) (aniso__isa_chosen()->entry)
#elif !defined(ANISO__DISPATCH)
#define ANISO__DISPATCHED(entry) aniso__##entry
#endif


/* ---- per-pixel kernels, written once for float and once for double --------------------------- */

/* A function of the column j along one row: at0 + step j (the double kernels, and every
   kernel outside float-only builds), or in float-only builds a float pair hi + lo plus
   the pair x_hi + x_lo times j (x_hi j exact), summed as (hi + x_hi j) + (lo + x_lo j):
   one rounding of the result, plus what the pairs miss (about 2^-48 of the terms). */
typedef struct aniso__line_d { double at0, step; } aniso__line_d;
ANISO__INLINE double aniso__line_at_d(const aniso__line_d *l, int j) { return l->at0 + l->step * j; }
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
typedef struct aniso__line_f { float hi, lo, x_hi, x_lo; } aniso__line_f;
ANISO__INLINE float aniso__line_at_f(const aniso__line_f *l, int j) {
  float t = (float)j;
  return (l->hi + l->x_hi * t) + (l->lo + l->x_lo * t);
}
#else
typedef aniso__line_d aniso__line_f;
#define aniso__line_at_f aniso__line_at_d
#endif

/* What the kernels of one precision T need of one row (row relative to the rectangle):
   Dn along it (the terms' dn; the classic map's dm with its numerators nu, nv), the row
   numerators, the column numerators at column 0 with their step, the determinant, and
   ANISO_CLASSIC's map; map says which half a kernel reads: the classic map's (1) or the
   rest (0). From the double terms (as the kernels always computed them), or in
   float-only builds' float kernels from the float pairs of c->live. */
#define ANISO__DEFINE_ROW(T, SUF, TO_T)                                                                 \
  typedef struct aniso__row_##SUF {                                                                     \
    aniso__line_##SUF dn, nu, nv, dm;                                                                   \
    T n1, n2, n3_0, n3_x, n4_0, n4_x, det, classic[9], classic_det;                                     \
  } aniso__row_##SUF;                                                                                   \
  ANISO__INLINE aniso__line_##SUF aniso__row_line_##SUF(const aniso_cache *c, const double *k, int row) { \
    aniso__line_##SUF l; /* k: the coefficients of x, y, 1 */                                           \
    l.at0 = k[0] * (c->x0 + 0.5) + k[1] * (c->y0 + row + 0.5) + k[2];                                   \
    l.step = k[0];                                                                                      \
    return l;                                                                                           \
  }                                                                                                     \
  ANISO__INLINE void aniso__row_of_##SUF(const aniso_cache *c, int row, int map, aniso__row_##SUF *r) {  \
    const aniso__terms *k = &c->terms;                                                                  \
    double x0 = c->x0 + 0.5, yc = c->y0 + row + 0.5;                                                    \
    if (map) {                                                                                          \
      int j;                                                                                            \
      r->nu = aniso__row_line_##SUF(c, k->classic, row);                                                \
      r->nv = aniso__row_line_##SUF(c, k->classic + 3, row);                                            \
      r->dm = aniso__row_line_##SUF(c, k->classic + 6, row);                                            \
      for (j = 0; j < 9; j++) r->classic[j] = (T)k->classic[j];                                         \
      r->classic_det = (T)k->classic_det;                                                               \
      return;                                                                                           \
    }                                                                                                   \
    r->dn = aniso__row_line_##SUF(c, &k->g, row);                                                       \
    r->n1 = TO_T(k->n1_0 + k->n1_y * yc); r->n2 = TO_T(k->n2_0 + k->n2_y * yc);                         \
    r->n3_0 = TO_T(k->n3_0 + k->n3_x * x0); r->n4_0 = TO_T(k->n4_0 + k->n4_x * x0);                     \
    r->n3_x = TO_T(k->n3_x); r->n4_x = TO_T(k->n4_x); r->det = TO_T(k->det);                            \
  }

/* Converting a double beyond float's range to float is undefined in C: clamp to
   +-FLT_MAX first (NaN becomes a bound too). The validity test below treats a
   coefficient sum that reaches FLT_MAX as not finite, so a clamped value never
   passes for a real one. Written as selects so that loops stay vectorizable. */
ANISO__PRIVATE float aniso__to_float(double v) {
  double up = v < (double)FLT_MAX ? v : (double)FLT_MAX;
  return (float)(up > -(double)FLT_MAX ? up : -(double)FLT_MAX);
}
ANISO__PRIVATE double aniso__to_double(double v) { return v; }

ANISO__DEFINE_ROW(double, d, aniso__to_double)
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
typedef struct aniso__row_f {
  aniso__line_f dn, nu, nv, dm;
  float n1, n2, n3_0, n3_x, n4_0, n4_x, det, classic[9], classic_det;
} aniso__row_f;
/* a's value along row `row`: the row's part added to the constant as a float pair (two-sum) */
ANISO__INLINE aniso__line_f aniso__row_line_live(const aniso__affine *a, int row) {
  aniso__line_f l;
  float p = a->y_hi * (float)row, s = a->c_hi + p, b = s - a->c_hi;
  l.hi = s;
  l.lo = ((a->c_hi - (s - b)) + (p - b)) + (a->c_lo + a->y_lo * (float)row);
  l.x_hi = a->x_hi;
  l.x_lo = a->x_lo;
  return l;
}
ANISO__INLINE void aniso__row_of_f(const aniso_cache *c, int row, int map, aniso__row_f *r) {
  const aniso__affine *a = c->live.at;
  aniso__line_f n1, n2, n3, n4;
  if (map) {
    r->nu = aniso__row_line_live(&a[ANISO__NU], row);
    r->nv = aniso__row_line_live(&a[ANISO__NV], row);
    r->dm = aniso__row_line_live(&a[ANISO__DM], row);
    memcpy(r->classic, c->live.classic, sizeof r->classic);
    r->classic_det = c->live.classic_det;
    return;
  }
  n1 = aniso__row_line_live(&a[ANISO__N1], row);
  n2 = aniso__row_line_live(&a[ANISO__N2], row);
  n3 = aniso__row_line_live(&a[ANISO__N3], 0);
  n4 = aniso__row_line_live(&a[ANISO__N4], 0);
  r->dn = aniso__row_line_live(&a[ANISO__DN], row);
  r->n1 = n1.hi + n1.lo; r->n2 = n2.hi + n2.lo;
  r->n3_0 = n3.hi + n3.lo; r->n4_0 = n4.hi + n4.lo;
  r->n3_x = n3.x_hi + n3.x_lo; r->n4_x = n4.x_hi + n4.x_lo; r->det = c->live.det;
}
#else
ANISO__DEFINE_ROW(float, f, aniso__to_float)
#endif

/* The kernels for one precision T: every cached and uncached method, one row segment
   of n pixels starting at column col of row row (both relative to the cache's
   rectangle). Dn is evaluated in double (its terms cancel near the horizon; in float
   pairs by the float kernels of float-only builds), the rest in T; it needs no
   saturation on the way to float, as the normalized map has |g|, |h|, |i| < 1 and
   |x|, |y| <= 2^31. Every value is a function of the pixel's place in the rectangle
   alone, so results never depend on how a row is split into spans. Each kernel ends in
   store, which writes the invalid ellipse where the footprint is not finite and
   positive. */
#define ANISO__DEFINE_KERNELS(T, E, SUF, TMAX)                                                          \
  ANISO__INLINE void aniso__store_##SUF(E *o, T dn, T A, T B, T C, T F) {                              \
    int ok = (dn > 0) & (F > 0) & (A + C + F < TMAX); /* no branches: loops stay vectorizable */   \
    o->A = ok ? A : (T)0; o->B = ok ? B : (T)0; o->C = ok ? C : (T)0; o->F = ok ? F : (T)0;             \
  }                                                                                                     \
  /* q = det / Dn^3, so that F = q^2 = (Ux Vy - Uy Vx)^2 without cancellation */                       \
  ANISO__INLINE void aniso__from_derivatives_##SUF(E *o, T dn, T ux, T vx, T uy, T vy, T q) {          \
    aniso__store_##SUF(o, dn, vx * vx + vy * vy, (T)-2 * (ux * vx + uy * vy), ux * ux + uy * uy, q * q);\
  }                                                                                                     \
  ANISO__INLINE void aniso__from_numerators_##SUF(E *o, T dn, T n1, T n2, T n3, T n4, T det) {         \
    T t = (T)1 / dn, t2 = t * t;                                                                        \
    aniso__from_derivatives_##SUF(o, dn, n1 * t2, n2 * t2, n3 * t2, n4 * t2, det * t2 * t);            \
  }                                                                                                     \
  static void aniso__span_classic_##SUF(const aniso__row_##SUF *r, int col, int n, E *out) {           \
    const T *m = r->classic, a = m[0], b = m[1], d = m[3], e = m[4], g = m[6], h = m[7];               \
    int j;                                                                                              \
    for (j = col; j < col + n; j++) { /* formula (1) and the quotient rule, per pixel */                \
      T dn = (T)aniso__line_at_##SUF(&r->dm, j), nu = (T)aniso__line_at_##SUF(&r->nu, j);               \
      T nv = (T)aniso__line_at_##SUF(&r->nv, j), u = nu / dn, v = nv / dn;                              \
      aniso__from_derivatives_##SUF(out + j - col, dn, (a - g * u) / dn, (d - g * v) / dn,              \
                                    (b - h * u) / dn, (e - h * v) / dn, r->classic_det / (dn * dn * dn)); \
    }                                                                                                   \
  }                                                                                                     \
  static void aniso__span_accelerated_##SUF(const aniso__row_##SUF *r, int col, int n, E *out) {        \
    int j;                                                                                              \
    for (j = col; j < col + n; j++) /* row numerators once; column numerators one multiply-add */      \
      aniso__from_numerators_##SUF(out + j - col, (T)aniso__line_at_##SUF(&r->dn, j), r->n1, r->n2,      \
                                   r->n3_0 + r->n3_x * (T)j, r->n4_0 + r->n4_x * (T)j, r->det);         \
  }                                                                                                     \
  static void aniso__span_ellipse_##SUF(const aniso_cache *c, int row, int col, int n, E *out) {        \
    memcpy(out, (const T *)c->memory + 4 * ((size_t)row * (size_t)c->w + (size_t)col), (size_t)n * sizeof(E)); \
  }                                                                                                     \
  static void aniso__span_numerators_##SUF(const aniso_cache *c, const aniso__row_##SUF *r, int row,   \
                                           int col, int n, E *out) {                                    \
    const T *rows = (const T *)c->memory, *cols = rows + 2 * c->h;                                      \
    const T *n3 = cols + col, *n4 = cols + c->w + col;                                                  \
    T n1 = rows[row], n2 = rows[c->h + row], det = r->det;                                              \
    int j;                                                                                              \
    if (ANISO__IS(c->method, ANISO_CACHE_NUMERATORS_DENOMINATORS)) { /* Dn cached per pixel */          \
      const T *dn = cols + 2 * c->w + (size_t)row * (size_t)c->w + col;                                 \
      for (j = 0; j < n; j++) aniso__from_numerators_##SUF(out + j, dn[j], n1, n2, n3[j], n4[j], det);  \
    } else {                                                                                            \
      for (j = 0; j < n; j++)                                                                           \
        aniso__from_numerators_##SUF(out + j, (T)aniso__line_at_##SUF(&r->dn, col + j), n1, n2, n3[j],   \
                                     n4[j], det);                                                       \
    }                                                                                                   \
  }                                                                                                     \
  static void aniso__span_separable_##SUF(const aniso_cache *c, const aniso__row_##SUF *r, int row,    \
                                          int col, int n, E *out) {                                     \
    const T *rows = (const T *)c->memory, *cols = rows + 3 * c->h;                                      \
    const T *cA = cols + col, *cB = cols + c->w + col, *cC = cols + 2 * c->w + col;                     \
    T rA = rows[row], rB = rows[c->h + row], rC = rows[2 * c->h + row], det = r->det;                   \
    int j;                                                                                              \
    for (j = 0; j < n; j++) { /* A Dn^4 = row term + column term; likewise B, C */                     \
      T dn = (T)aniso__line_at_##SUF(&r->dn, col + j), t = (T)1 / dn, t2 = t * t, t4 = t2 * t2;         \
      T q = det * t2 * t;                                                                               \
      aniso__store_##SUF(out + j, dn, (rA + cA[j]) * t4, (rB + cB[j]) * t4, (rC + cC[j]) * t4, q * q);  \
    }                                                                                                   \
  }                                                                                                     \
  static void aniso__span_scalar_##SUF(const aniso_cache *c, int row, int col, int n, E *out) {         \
    aniso__row_##SUF r;                                                                                 \
    ANISO_ASSERT(row >= 0 && row < c->h && col >= 0 && n >= 0 && col <= c->w - n);                      \
    if (ANISO__IS(c->method, ANISO_CACHE_ELLIPSE)) {                                                    \
      aniso__span_ellipse_##SUF(c, row, col, n, out);                                                   \
      return;                                                                                           \
    }                                                                                                   \
    aniso__row_of_##SUF(c, row, ANISO__IS(c->method, ANISO_CLASSIC), &r);                                \
    switch (c->method) { /* the methods compiled in (init refuses the others) */                         \
      case ANISO_CLASSIC:                                                                               \
        if (ANISO__METHOD_IN(ANISO_CLASSIC)) aniso__span_classic_##SUF(&r, col, n, out);                \
        break;                                                                                          \
      case ANISO_ACCELERATED:                                                                           \
        if (ANISO__METHOD_IN(ANISO_ACCELERATED)) aniso__span_accelerated_##SUF(&r, col, n, out);        \
        break;                                                                                          \
      case ANISO_CACHE_NUMERATORS:                                                                      \
      case ANISO_CACHE_NUMERATORS_DENOMINATORS:                                                         \
        if (ANISO__METHOD_IN(ANISO_CACHE_NUMERATORS) || ANISO__METHOD_IN(ANISO_CACHE_NUMERATORS_DENOMINATORS)) \
          aniso__span_numerators_##SUF(c, &r, row, col, n, out);                                        \
        break;                                                                                          \
      default:                                                                                          \
        if (ANISO__METHOD_IN(ANISO_CACHE_SEPARABLE)) aniso__span_separable_##SUF(c, &r, row, col, n, out); \
        break;                                                                                          \
    }                                                                                                   \
  }

ANISO__DEFINE_KERNELS(float, aniso_ellipse, f, FLT_MAX)
ANISO__DEFINE_KERNELS(double, aniso_ellipse_d, d, DBL_MAX)
/* A row segment's ellipses as this build gives them: SIMD builds in lanes (the kernels again on the vector
   helpers, below), the others by the kernels above. */
#if defined(ANISO__SIMD)
static void aniso__span_f(const aniso_cache *c, int row, int col, int n, aniso_ellipse *out);
static void aniso__span_d(const aniso_cache *c, int row, int col, int n, aniso_ellipse_d *out);
#else
#define aniso__span_f aniso__span_scalar_f
#define aniso__span_d aniso__span_scalar_d
#endif
#if !defined(ANISO__PASS) /* the rest of the core: once */

/* A double ellipse rounded to float, checked again: it may not be finite there. */
ANISO__PRIVATE void aniso__narrow(aniso_ellipse *o, const aniso_ellipse_d *e) {
  aniso__store_f(o, 1.0f, aniso__to_float(e->A), aniso__to_float(e->B), aniso__to_float(e->C), aniso__to_float(e->F));
}

ANISODEF void aniso_ellipse_from_derivatives(float dudx, float dvdx, float dudy, float dvdy, aniso_ellipse *out) {
  double ux = (double)dudx, vx = (double)dvdx, uy = (double)dudy, vy = (double)dvdy;
  aniso_ellipse_d e;
  if (!out) return;
  /* the caches' own kernel, with Dn = 1 and q the Jacobian's determinant */
  aniso__from_derivatives_d(&e, 1.0, ux, vx, uy, vy, ux * vy - uy * vx);
  aniso__narrow(out, &e);
}

/* ---- building the cached terms (in double, stored in the cache's precision) ------------------ */

ANISO__PRIVATE void aniso__put(const aniso_cache *c, size_t index, double v) {
  if (ANISO__IS_DOUBLE(c->precision)) ((double *)c->memory)[index] = v;
  else ((float *)c->memory)[index] = aniso__to_float(v);
}

/* The terms of rows (or columns) [from, to), the origin's y0 (x0) before them, count of them in each
   array, the first at `at`: from n the row numerators n1_0, n1_y, n2_0, n2_y (the column ones n3_0, n3_x,
   n4_0, n4_x), p = n[0] + n[1] (o + line + 0.5), q = n[2] + n[3] (o + line + 0.5); stored p, q, or for
   ANISO_CACHE_SEPARABLE q^2, -2 p q, p^2. */
ANISO__PRIVATE void aniso__build_lines(const aniso_cache *c, const double *n, int o, size_t at, size_t count,
                                       int from, int to) {
  size_t l;
  for (l = (size_t)from; l < (size_t)to; l++) {
    double lc = o + (double)l + 0.5, p = n[0] + n[1] * lc, q = n[2] + n[3] * lc;
    if (ANISO__IS(c->method, ANISO_CACHE_SEPARABLE)) {
      aniso__put(c, at + l, q * q);
      aniso__put(c, at + count + l, -2.0 * p * q);
      aniso__put(c, at + 2 * count + l, p * p);
    } else {
      aniso__put(c, at + l, p); aniso__put(c, at + count + l, q);
    }
  }
}

/* Per-pixel values of rows [r0, r1) x columns [x0, x1): the ellipse (method 1, from
   the double accelerated kernel) or Dn (method 3). */
ANISO__PRIVATE void aniso__build_pixels(const aniso_cache *c, int r0, int r1, int x0, int x1) {
  const aniso__terms *k = &c->terms;
  size_t w = (size_t)c->w,
         at = ((size_t)aniso__kept[c->method][0] * (size_t)c->h + (size_t)aniso__kept[c->method][1] * w);
  int r, x, j;
  for (r = r0; r < r1; r++) {
    size_t base = at + (size_t)r * w * aniso__kept[c->method][2];
    aniso__row_d row;
    if (ANISO__IS(c->method, ANISO_CACHE_NUMERATORS_DENOMINATORS)) {
      double yc = c->y0 + r + 0.5;
      for (x = x0; x < x1; x++) aniso__put(c, base + (size_t)x, k->g * (c->x0 + x + 0.5) + k->h * yc + k->i);
      continue;
    }
    for (x = x0; ANISO__METHOD_IN(ANISO_CACHE_ELLIPSE) && x < x1; x += 64) { /* the ellipses (method 1) */
      aniso_ellipse_d e[64];
      int n = x1 - x < 64 ? x1 - x : 64;
      aniso__row_of_d(c, r, 0, &row);
      aniso__span_accelerated_d(&row, x, n, e);
      if (ANISO__IS_DOUBLE(c->precision)) {
        memcpy((double *)c->memory + base + 4 * (size_t)x, e, (size_t)n * sizeof(e[0]));
      } else {
        aniso_ellipse *o = (aniso_ellipse *)((float *)c->memory + base) + x;
        for (j = 0; j < n; j++) aniso__narrow(o + j, &e[j]);
      }
    }
  }
}

/* ---- the cache: init, update, free ----------------------------------------------------------- */

/* Sizes and the map, in the order of the contract's error list. */
ANISO__PRIVATE aniso_result aniso__check(const aniso_map *map, int x0, int y0, int w, int h, aniso__terms *terms) {
  aniso_result r;
  if (!aniso__size_ok(w, h) || (long long)x0 + w > INT_MAX || (long long)y0 + h > INT_MAX) return ANISO_ERROR_BAD_SIZE;
  r = aniso__map_check(map);
  if (r != ANISO_OK) return r;
  aniso__terms_from_map(terms, map);
  return aniso__terms_are_finite(terms) ? ANISO_OK : ANISO_ERROR_SINGULAR_MAP;
}

ANISO__PRIVATE size_t aniso__value_size(const aniso_cache *c) {
  return ANISO__IS_DOUBLE(c->precision) ? sizeof(double) : sizeof(float);
}

/* v as hi + lo floats, hi rounded to `bits` significant bits (0: to float). */
ANISO__PRIVATE void aniso__split(double v, int bits, float *hi, float *lo) {
  double h = v;
  int e = 0;
  if (bits > 0 && v != 0.0 && isfinite(v)) {
    double m = frexp(v, &e); /* first: e is read below */
    h = ldexp(floor(ldexp(m, bits) + 0.5), e - bits);
  }
  *hi = aniso__to_float(h);
  *lo = aniso__to_float(v - (double)*hi);
}
ANISO__PRIVATE void aniso__affine_set(aniso__affine *a, double at0, double x, double y) {
  aniso__split(at0, 0, &a->c_hi, &a->c_lo);
  aniso__split(x, 9, &a->x_hi, &a->x_lo);
  aniso__split(y, 9, &a->y_hi, &a->y_lo);
}
/* c->live from c->terms: each function at the rectangle's first pixel centre, and its
   steps per column and row. */
ANISO__PRIVATE void aniso__live_from(aniso_cache *c) {
  const aniso__terms *k = &c->terms;
  const double *m = k->classic;
  double x0 = c->x0 + 0.5, y0 = c->y0 + 0.5;
  aniso__affine *a = c->live.at;
  int j;
  aniso__affine_set(&a[ANISO__DN], k->g * x0 + k->h * y0 + k->i, k->g, k->h);
  for (j = 0; j < 3; j++) /* ANISO__NU, ANISO__NV, ANISO__DM: the classic map's three rows */
    aniso__affine_set(&a[ANISO__NU + j], m[3 * j] * x0 + m[3 * j + 1] * y0 + m[3 * j + 2], m[3 * j], m[3 * j + 1]);
  aniso__affine_set(&a[ANISO__N1], k->n1_0 + k->n1_y * y0, 0.0, k->n1_y);
  aniso__affine_set(&a[ANISO__N2], k->n2_0 + k->n2_y * y0, 0.0, k->n2_y);
  aniso__affine_set(&a[ANISO__N3], k->n3_0 + k->n3_x * x0, k->n3_x, 0.0);
  aniso__affine_set(&a[ANISO__N4], k->n4_0 + k->n4_x * x0, k->n4_x, 0.0);
  c->live.det = aniso__to_float(k->det);
  c->live.classic_det = aniso__to_float(k->classic_det);
  for (j = 0; j < 9; j++) c->live.classic[j] = (float)m[j];
}

/* The range of Dn within which every method's ellipse is valid in float whatever its
   rounding, so that NEAREST and BILINEAR need no ellipse there: A + C at most 2^60 (A + C
   + F, and the footprint's squares, then stay finite in float) and F at least 2^-100 (no
   underflow), with A + C <= 4 S^2 / Dn^4 (S the largest numerator over the rectangle),
   F = det^2 / Dn^6, each bound 2x inside; Dn at least 2^-20 of its terms (its float
   pairs' relative error then below 2^-13) and 2^-30 in the classic map's scale (no
   power of 1 / Dn overflows). An empty range where these cross. */
ANISO__PRIVATE void aniso__valid_range(aniso_cache *c) {
  const aniso__terms *k = &c->terms;
  const double *m = &c->map.a;
  double st = aniso__power_of_two_below(fmax(fabs(m[6]), fmax(fabs(m[7]), fabs(m[8])))), sc, big = 0.0, lo, hi;
  double x1 = fabs(c->x0 + 0.5) + c->w, y1 = fabs(c->y0 + 0.5) + c->h;
  int j;
  for (j = 0; j < 9; j++) big = fmax(big, fabs(m[j]));
  sc = aniso__power_of_two_below(big); /* the classic map's scale; the terms' is st */
  lo = sqrt(2.0 * aniso__numerator_scale(k, c->y0 + 0.5, c->y0 + c->h - 0.5, c->x0 + 0.5, c->x0 + c->w - 0.5)) *
       ldexp(1.0, -14);
  lo = fmax(lo, ldexp(fabs(k->g) * x1 + fabs(k->h) * y1 + fabs(k->i), -20));
  lo = fmax(lo, ldexp(st / sc, -30));
  hi = cbrt(fabs(k->det)) * ldexp(1.0, 15);
  if (!(lo < hi)) lo = hi = 0.0; /* empty: no Dn passes lo < Dn < hi */
  c->live.valid_dn[0] = lo / st;
  c->live.valid_dn[1] = hi / st;
  c->live.valid_dm[0] = aniso__to_float(lo * sc / st * (1.0 + ldexp(1.0, -20))); /* float: rounded inwards */
  c->live.valid_dm[1] = aniso__to_float(hi * sc / st * (1.0 - ldexp(1.0, -20)));
}

/* Which groups of the terms *old (NULL: a new cache) was built from still serve the new
   terms k over the rectangle of next (its new size w x h): the row terms, the column
   terms, Dn. */
typedef struct aniso__kept_groups {
  int rows, columns, dn;
} aniso__kept_groups;
ANISO__PRIVATE aniso__kept_groups aniso__kept_groups_of(const aniso_cache *next, const aniso_cache *old,
                                                        const aniso__terms *k) {
  aniso__kept_groups keep = {0, 0, 0};
  double ylo = next->y0 + 0.5, yhi = next->y0 + next->h - 0.5, xlo = next->x0 + 0.5, xhi = next->x0 + next->w - 0.5;
  const aniso__terms *was;
  double tol;
  if (!old) return keep;
  was = &old->terms;
  tol = ANISO__SAME_TERMS_TOLERANCE * aniso__numerator_scale(k, ylo, yhi, xlo, xhi); /* the new map decides */
  keep.rows = aniso__linear_same(was->n1_0, was->n1_y, k->n1_0, k->n1_y, ylo, yhi, tol) &&
              aniso__linear_same(was->n2_0, was->n2_y, k->n2_0, k->n2_y, ylo, yhi, tol);
  keep.columns = aniso__linear_same(was->n3_0, was->n3_x, k->n3_0, k->n3_x, xlo, xhi, tol) &&
                 aniso__linear_same(was->n4_0, was->n4_x, k->n4_0, k->n4_x, xlo, xhi, tol);
  keep.dn = was->g == k->g && was->h == k->h && was->i == k->i;
  return keep;
}

/* The constants of k into *to: each group not kept takes k's (a kept group keeps those its
   stored terms were built from); the live ones (the determinant, ANISO_CLASSIC's map)
   always follow k. */
ANISO__PRIVATE void aniso__adopt_terms(aniso__terms *to, const aniso__terms *k, aniso__kept_groups keep) {
  if (!keep.rows) {
    to->n1_0 = k->n1_0;
    to->n1_y = k->n1_y;
    to->n2_0 = k->n2_0;
    to->n2_y = k->n2_y;
  }
  if (!keep.columns) {
    to->n3_0 = k->n3_0;
    to->n3_x = k->n3_x;
    to->n4_0 = k->n4_0;
    to->n4_x = k->n4_x;
  }
  if (!keep.dn) {
    to->g = k->g;
    to->h = k->h;
    to->i = k->i;
  }
  to->det = k->det;
  memcpy(to->classic, k->classic, sizeof(k->classic));
  to->classic_det = k->classic_det;
}

/* The row terms [0, kh) and column terms [0, kw) of old's memory into next's, another
   allocation for another size. */
ANISO__PRIVATE void aniso__carry_lines(const aniso_cache *next, const aniso_cache *old, int kh, int kw) {
  const unsigned char *kept = aniso__kept[next->method];
  size_t vs = aniso__value_size(next), w = (size_t)next->w, h = (size_t)next->h;
  size_t ow = (size_t)old->w, oh = (size_t)old->h;
  int t;
  for (t = 0; t < kept[0]; t++)
    memcpy((char *)next->memory + vs * (size_t)t * h, (const char *)old->memory + vs * (size_t)t * oh,
           vs * (size_t)kh);
  for (t = 0; t < kept[1]; t++)
    memcpy((char *)next->memory + vs * ((size_t)kept[0] * h + (size_t)t * w),
           (const char *)old->memory + vs * ((size_t)kept[0] * oh + (size_t)t * ow), vs * (size_t)kw);
}

/* The per-pixel values (methods 1 and 3): those old holds for the new map where keep_pixels
   (carried into next's memory where the size changed), the others built. */
ANISO__PRIVATE void aniso__rebuild_pixels(aniso_cache *next, const aniso_cache *old, int keep_pixels, int same_size) {
  const unsigned char *kept = aniso__kept[next->method];
  int w = next->w, h = next->h, ph = 0, pw = 0, r;
  size_t vs = aniso__value_size(next);
  if (old && keep_pixels) {
    ph = h < old->h ? h : old->h;
    pw = w < old->w ? w : old->w;
  }
  if (!same_size && ph > 0) {
    size_t nv = kept[2], from = (size_t)kept[0] * (size_t)old->h + (size_t)kept[1] * (size_t)old->w;
    size_t to = (size_t)kept[0] * (size_t)h + (size_t)kept[1] * (size_t)w;
    for (r = 0; r < ph; r++)
      memcpy((char *)next->memory + vs * (to + nv * (size_t)r * (size_t)w),
             (const char *)old->memory + vs * (from + nv * (size_t)r * (size_t)old->w), vs * nv * (size_t)pw);
  }
  aniso__build_pixels(next, 0, ph, pw, w); /* the strip right of what was kept */
  aniso__build_pixels(next, ph, h, 0, w);  /* and every row below it */
  next->rebuilt_pixels = (size_t)w * (size_t)h - (size_t)pw * (size_t)ph;
}

/* Makes *c describe map k over w x h, computing only what *old (NULL for a new
   cache) does not already hold for it. Nothing is changed unless it succeeds. */
ANISO__PRIVATE aniso_result aniso__rebuild(aniso_cache *c, const aniso_cache *old, const aniso__terms *k,
                                           const aniso_map *map, int w, int h) {
  aniso_cache next = old ? *old : *c;
  const unsigned char *kept = aniso__kept[next.method];
  aniso__kept_groups keep;
  int same_size = old && w == old->w && h == old->h, keep_pixels, kh = 0, kw = 0;
  next.w = w;
  next.h = h;
  aniso__normalize9(&map->a, &next.map.a); /* the same (u, v), and no overflow in the span's */
  keep = aniso__kept_groups_of(&next, old, k);
  keep_pixels = keep.dn && (next.method != ANISO_CACHE_ELLIPSE || (keep.rows && keep.columns));
  next.rebuilt = keep.rows && keep.columns && keep.dn ? 0u : ANISO_REBUILT_CONSTANTS;
  next.rebuilt_rows = next.rebuilt_columns = 0;
  next.rebuilt_pixels = 0;
  aniso__adopt_terms(&next.terms, k, keep);
  if (!same_size) {
    next.bytes = aniso_cache_bytes(next.method, next.precision, w, h);
    next.memory = NULL;
    if (next.bytes) {
      next.memory = aniso__alloc(&next.allocator, next.bytes);
      if (!next.memory) return ANISO_ERROR_OUT_OF_MEMORY;
      next.rebuilt |= ANISO_REBUILT_RESIZED;
    }
  }
  /* What the old memory still holds for the new map: rows [0, kh), columns [0, kw). */
  if (old && keep.rows) kh = h < old->h ? h : old->h;
  if (old && keep.columns) kw = w < old->w ? w : old->w;
  if (ANISO__LINES_IN && !same_size && old && old->memory) aniso__carry_lines(&next, old, kh, kw);
  if (ANISO__LINES_IN && kept[0] && kh < h) {
    aniso__build_lines(&next, &next.terms.n1_0, next.y0, 0, (size_t)h, kh, h);
    next.rebuilt_rows = h - kh;
  }
  if (ANISO__LINES_IN && kept[1] && kw < w) {
    aniso__build_lines(&next, &next.terms.n3_0, next.x0, (size_t)kept[0] * (size_t)h, (size_t)w, kw, w);
    next.rebuilt_columns = w - kw;
  }
  if (ANISO__PIXELS_IN && kept[2]) aniso__rebuild_pixels(&next, old, keep_pixels, same_size);
  if (next.rebuilt_rows) next.rebuilt |= ANISO_REBUILT_ROWS;
  if (next.rebuilt_columns) next.rebuilt |= ANISO_REBUILT_COLUMNS;
  if (next.rebuilt_pixels) next.rebuilt |= ANISO_REBUILT_PIXELS;
  if (!same_size && old) aniso__free(&old->allocator, old->memory);
  next.initialized = 1;
  aniso__live_from(&next);
  aniso__valid_range(&next);
  *c = next;
  return ANISO_OK;
}

ANISODEF aniso_result aniso_cache_init_rect_with(aniso_cache *cache, aniso_method method, aniso_precision precision,
                                                 const aniso_map *map, int x0, int y0, int w, int h,
                                                 const aniso_allocator *allocator) {
  aniso_cache fresh;
  aniso__terms k;
  aniso_result r;
  memset(&fresh, 0, sizeof(fresh));
  if (!cache || !map || !aniso__allocator_from(allocator, &fresh.allocator)) return ANISO_ERROR_NULL_POINTER;
  if (!aniso__method_ok(method) || !aniso__precision_ok(precision)) return ANISO_ERROR_BAD_ENUM;
  if (!aniso__compiled_in(method, precision)) return ANISO_ERROR_UNSUPPORTED;
  r = aniso__check(map, x0, y0, w, h, &k);
  if (r != ANISO_OK) return r;
  fresh.method = method; fresh.precision = precision; fresh.x0 = x0; fresh.y0 = y0;
  r = aniso__rebuild(&fresh, NULL, &k, map, w, h);
  if (r == ANISO_OK) *cache = fresh;
  return r;
}

ANISODEF aniso_result aniso_cache_init_rect(aniso_cache *cache, aniso_method method, aniso_precision precision,
                                            const aniso_map *map, int x0, int y0, int w, int h) {
  return aniso_cache_init_rect_with(cache, method, precision, map, x0, y0, w, h, NULL);
}

ANISODEF aniso_result aniso_cache_init_with(aniso_cache *cache, aniso_method method, aniso_precision precision,
                                            const aniso_map *map, int w, int h, const aniso_allocator *allocator) {
  return aniso_cache_init_rect_with(cache, method, precision, map, 0, 0, w, h, allocator);
}

ANISODEF aniso_result aniso_cache_init(aniso_cache *cache, aniso_method method, aniso_precision precision,
                                       const aniso_map *map, int w, int h) {
  return aniso_cache_init_rect_with(cache, method, precision, map, 0, 0, w, h, NULL);
}

ANISODEF aniso_result aniso_cache_update(aniso_cache *cache, const aniso_map *map, int w, int h) {
  aniso__terms k;
  aniso_result r;
  if (!cache || !map) return ANISO_ERROR_NULL_POINTER;
  if (cache->initialized != 1) return ANISO_ERROR_NOT_INITIALIZED;
  r = aniso__check(map, cache->x0, cache->y0, w, h, &k);
  if (r != ANISO_OK) return r;
  return aniso__rebuild(cache, cache, &k, map, w, h);
}

ANISODEF void aniso_cache_free(aniso_cache *cache) {
  if (!cache) return;
  if (cache->initialized == 1) aniso__free(&cache->allocator, cache->memory);
  memset(cache, 0, sizeof(*cache));
}

ANISODEF unsigned aniso_cache_last_rebuild(const aniso_cache *cache) {
  return cache && cache->initialized == 1 ? cache->rebuilt : 0u;
}

ANISODEF void aniso_cache_last_rebuild_counts(const aniso_cache *cache, int *rows, int *columns, size_t *pixels) {
  int ok = cache && cache->initialized == 1;
  if (rows) *rows = ok ? cache->rebuilt_rows : 0;
  if (columns) *columns = ok ? cache->rebuilt_columns : 0;
  if (pixels) *pixels = ok ? cache->rebuilt_pixels : 0;
}

/* ---- queries --------------------------------------------------------------------------------- */

/* Splits [x0, x0 + count) of row y into the part inside the cache's rectangle,
   [*in0, *in1) in screen columns, and what lies outside; 64-bit so that no sum
   overflows. Returns 0 when nothing is inside. */
ANISO__PRIVATE int aniso__clip_span(const aniso_cache *c, int y, int x0, int count, long long *in0, long long *in1) {
  long long b = x0, e = (long long)x0 + count;
  if (!c || c->initialized != 1 || y < c->y0 || (long long)y >= (long long)c->y0 + c->h) return 0;
  *in0 = b > c->x0 ? b : c->x0;
  *in1 = e < (long long)c->x0 + c->w ? e : (long long)c->x0 + c->w;
  return *in0 < *in1;
}

/* Writes the invalid ellipse (all zeros) wherever [x0, x0 + count) of row y lies
   outside the cache, elements of size bytes; 0 when nothing is inside. */
ANISO__PRIVATE int aniso__clear_outside(const aniso_cache *c, int y, int x0, int count, void *out, size_t size,
                                        long long *in0, long long *in1) {
  char *o = (char *)out;
  if (!aniso__clip_span(c, y, x0, count, in0, in1)) {
    memset(o, 0, (size_t)count * size);
    return 0;
  }
  memset(o, 0, (size_t)(*in0 - x0) * size);
  memset(o + (size_t)(*in1 - x0) * size, 0, (size_t)((long long)x0 + count - *in1) * size);
  return 1;
}

/* Pixels of a double cache narrowed at a time (their double ellipses on the stack: 2 KB,
   512 bytes in float-only builds, whose stacks are small). */
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
#define ANISO__NARROWED 16
#else
#define ANISO__NARROWED 64
#endif
ANISODEF void aniso_cache_ellipse_span(const aniso_cache *cache, int y, int x0, int count, aniso_ellipse *out) {
  long long in0 = 0, in1 = 0, x;
  if (!out || count <= 0 || !aniso__clear_outside(cache, y, x0, count, out, sizeof(*out), &in0, &in1)) return;
  if (!ANISO__IS_DOUBLE(cache->precision)) {
    ANISO__DISPATCHED(span_f)(cache, y - cache->y0, (int)(in0 - cache->x0), (int)(in1 - in0), out + (in0 - x0));
    return;
  }
  for (x = in0; x < in1; x += ANISO__NARROWED) { /* a double cache, rounded to float and checked again */
    aniso_ellipse_d e[ANISO__NARROWED];
    int n = in1 - x < ANISO__NARROWED ? (int)(in1 - x) : ANISO__NARROWED, j;
    ANISO__DISPATCHED(span_d)(cache, y - cache->y0, (int)(x - cache->x0), n, e);
    for (j = 0; j < n; j++) aniso__narrow(out + (x - x0) + j, &e[j]);
  }
}

ANISODEF void aniso_cache_ellipse_span_d(const aniso_cache *cache, int y, int x0, int count, aniso_ellipse_d *out) {
  long long in0 = 0, in1 = 0, x;
  if (!out || count <= 0 || !aniso__clear_outside(cache, y, x0, count, out, sizeof(*out), &in0, &in1)) return;
  if (ANISO__IS_DOUBLE(cache->precision)) {
    ANISO__DISPATCHED(span_d)(cache, y - cache->y0, (int)(in0 - cache->x0), (int)(in1 - in0), out + (in0 - x0));
    return;
  }
  for (x = in0; x < in1; x += 64) { /* a float cache: its values, widened exactly */
    aniso_ellipse e[64];
    int n = in1 - x < 64 ? (int)(in1 - x) : 64, j;
    ANISO__DISPATCHED(span_f)(cache, y - cache->y0, (int)(x - cache->x0), n, e);
    for (j = 0; j < n; j++) {
      aniso_ellipse_d *o = out + (x - x0) + j;
      o->A = (double)e[j].A; o->B = (double)e[j].B; o->C = (double)e[j].C; o->F = (double)e[j].F;
    }
  }
}

ANISODEF void aniso_cache_ellipse(const aniso_cache *cache, int x, int y, aniso_ellipse *out) {
  aniso_cache_ellipse_span(cache, y, x, 1, out);
}

/* ==== end of core implementation ==== */
#endif /* !ANISO__PASS */

/* ==== TEXTURE AND PYRAMID, FILTERS, SPANS: implementation (filters section) ==== */

/* ---- SIMD: the vector helpers, on the instruction set chosen before the ellipse kernels ------ */

/* Two kinds of vector, each a thin set of helpers, so that the code using them is written once:
   - aniso__v4: the four channels of one texel (SSE2 or NEON; four floats in a struct
     in the scalar build). All texel arithmetic of the filters goes through it.
   - aniso__vd: as many doubles as the widest register holds (8, 4 or 2), for the
     span's coordinate and footprint phase; SIMD builds only. */
ANISO__PRIVATE const char *aniso__isa_name(void) {
#if defined(ANISO__AVX512) && defined(ANISO__SSE2)
  return "avx512";
#elif defined(ANISO__AVX2) && defined(ANISO__SSE2)
  return "avx2";
#elif defined(ANISO__SSE2)
  return "sse2";
#elif defined(ANISO__NEON)
  return "neon";
#else
  return "scalar";
#endif
}
#if !defined(ANISO__PASS)
ANISODEF const char *aniso_simd_name(void) { return ANISO__DISPATCHED(isa_name)(); }
#endif

#if defined(ANISO__SSE2)
typedef __m128 aniso__v4;
ANISO__INLINE aniso__v4 aniso__v4_set1(float x) { return _mm_set1_ps(x); }
ANISO__INLINE aniso__v4 aniso__v4_load(const float *p) { return _mm_loadu_ps(p); }
ANISO__INLINE aniso__v4 aniso__v4_load16(const unsigned short *p) { /* 4 x 16 bits, widened, to float */
  return _mm_cvtepi32_ps(_mm_unpacklo_epi16(_mm_loadl_epi64((const __m128i *)(const void *)p), _mm_setzero_si128()));
}
/* Two adjacent texels of 4 x 16 bits (8 shorts at p), widened, to float: one load */
ANISO__INLINE void aniso__v4_load16_pair(const unsigned short *p, aniso__v4 *first, aniso__v4 *second) {
  __m128i both = _mm_loadu_si128((const __m128i *)(const void *)p), zero = _mm_setzero_si128();
  *first = _mm_cvtepi32_ps(_mm_unpacklo_epi16(both, zero));
  *second = _mm_cvtepi32_ps(_mm_unpackhi_epi16(both, zero));
}
ANISO__INLINE void aniso__v4_store(float *o, aniso__v4 a) { _mm_storeu_ps(o, a); }
ANISO__INLINE aniso__v4 aniso__v4_add(aniso__v4 a, aniso__v4 b) { return _mm_add_ps(a, b); }
ANISO__INLINE aniso__v4 aniso__v4_mul(aniso__v4 a, aniso__v4 b) { return _mm_mul_ps(a, b); }
ANISO__INLINE aniso__v4 aniso__v4_min(aniso__v4 a, aniso__v4 b) { return _mm_min_ps(a, b); }
ANISO__INLINE aniso__v4 aniso__v4_max(aniso__v4 a, aniso__v4 b) { return _mm_max_ps(a, b); }
#if defined(ANISO__FMA)
ANISO__INLINE aniso__v4 aniso__v4_madd(aniso__v4 a, aniso__v4 b, aniso__v4 c) { return _mm_fmadd_ps(a, b, c); }
#else
ANISO__INLINE aniso__v4 aniso__v4_madd(aniso__v4 a, aniso__v4 b, aniso__v4 c) {
  return _mm_add_ps(_mm_mul_ps(a, b), c);
}
#endif
#elif defined(ANISO__NEON)
typedef float32x4_t aniso__v4;
ANISO__INLINE aniso__v4 aniso__v4_set1(float x) { return vdupq_n_f32(x); }
ANISO__INLINE aniso__v4 aniso__v4_load(const float *p) { return vld1q_f32(p); }
ANISO__INLINE aniso__v4 aniso__v4_load16(const unsigned short *p) { return vcvtq_f32_u32(vmovl_u16(vld1_u16(p))); }
ANISO__INLINE void aniso__v4_load16_pair(const unsigned short *p, aniso__v4 *first, aniso__v4 *second) {
  uint16x8_t both = vld1q_u16(p);
  *first = vcvtq_f32_u32(vmovl_u16(vget_low_u16(both)));
  *second = vcvtq_f32_u32(vmovl_u16(vget_high_u16(both)));
}
ANISO__INLINE void aniso__v4_store(float *o, aniso__v4 a) { vst1q_f32(o, a); }
ANISO__INLINE aniso__v4 aniso__v4_add(aniso__v4 a, aniso__v4 b) { return vaddq_f32(a, b); }
ANISO__INLINE aniso__v4 aniso__v4_mul(aniso__v4 a, aniso__v4 b) { return vmulq_f32(a, b); }
ANISO__INLINE aniso__v4 aniso__v4_min(aniso__v4 a, aniso__v4 b) { return vminq_f32(a, b); }
ANISO__INLINE aniso__v4 aniso__v4_max(aniso__v4 a, aniso__v4 b) { return vmaxq_f32(a, b); }
#if defined(ANISO__FMA)
ANISO__INLINE aniso__v4 aniso__v4_madd(aniso__v4 a, aniso__v4 b, aniso__v4 c) { return vfmaq_f32(c, a, b); }
#else
ANISO__INLINE aniso__v4 aniso__v4_madd(aniso__v4 a, aniso__v4 b, aniso__v4 c) { return vaddq_f32(vmulq_f32(a, b), c); }
#endif
#else
/* Four floats; where the target has no vectors of four floats (Cortex-M: neither SSE
   nor NEON), gcc unrolls the lanes first, else its structs stay on the stack (every
   texel blend through memory); elsewhere the loops are left to its vectorizer, which
   does better than the unrolled code (docs/PERFORMANCE.md). */
#if !defined(__SSE__) && !defined(__ARM_NEON) && defined(__GNUC__) && !defined(__clang__)
#define ANISO__UNROLL4 ANISO__PRAGMA(GCC unroll 4)
#else
#define ANISO__UNROLL4
#endif
typedef struct aniso__v4 { float c[4]; } aniso__v4;
ANISO__INLINE aniso__v4 aniso__v4_set1(float x) {
  aniso__v4 r;
  r.c[0] = r.c[1] = r.c[2] = r.c[3] = x;
  return r;
}
ANISO__INLINE aniso__v4 aniso__v4_load(const float *p) {
  aniso__v4 r;
  int k;
  ANISO__UNROLL4 for (k = 0; k < 4; k++) r.c[k] = p[k];
  return r;
}
ANISO__INLINE aniso__v4 aniso__v4_load16(const unsigned short *p) {
  aniso__v4 r;
  int k;
  ANISO__UNROLL4 for (k = 0; k < 4; k++) r.c[k] = (float)p[k];
  return r;
}
ANISO__INLINE void aniso__v4_store(float *o, aniso__v4 a) {
  int k;
  ANISO__UNROLL4 for (k = 0; k < 4; k++) o[k] = a.c[k];
}
ANISO__INLINE aniso__v4 aniso__v4_add(aniso__v4 a, aniso__v4 b) {
  int k;
  ANISO__UNROLL4 for (k = 0; k < 4; k++) a.c[k] += b.c[k];
  return a;
}
ANISO__INLINE aniso__v4 aniso__v4_mul(aniso__v4 a, aniso__v4 b) {
  int k;
  ANISO__UNROLL4 for (k = 0; k < 4; k++) a.c[k] *= b.c[k];
  return a;
}
ANISO__INLINE aniso__v4 aniso__v4_min(aniso__v4 a, aniso__v4 b) { /* as SSE's: b where either is NaN */
  int k;
  ANISO__UNROLL4 for (k = 0; k < 4; k++) a.c[k] = a.c[k] < b.c[k] ? a.c[k] : b.c[k];
  return a;
}
ANISO__INLINE aniso__v4 aniso__v4_max(aniso__v4 a, aniso__v4 b) {
  int k;
  ANISO__UNROLL4 for (k = 0; k < 4; k++) a.c[k] = a.c[k] > b.c[k] ? a.c[k] : b.c[k];
  return a;
}
ANISO__INLINE aniso__v4 aniso__v4_madd(aniso__v4 a, aniso__v4 b, aniso__v4 c) {
  int k;
  ANISO__UNROLL4 for (k = 0; k < 4; k++) c.c[k] += a.c[k] * b.c[k];
  return c;
}
#endif
/* (1 - f) a + f b */
ANISO__INLINE aniso__v4 aniso__v4_lerp(aniso__v4 a, aniso__v4 b, float f) {
  return aniso__v4_madd(b, aniso__v4_set1(f), aniso__v4_mul(a, aniso__v4_set1(1.0f - f)));
}
/* A hint to bring p's cache line in (nothing where the compiler offers none). */
ANISO__INLINE void aniso__prefetch(const char *p) {
#if defined(ANISO__SSE2)
  _mm_prefetch(p, _MM_HINT_T0);
#elif defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

/* aniso__v8: two texels' four channels side by side (the first's in lanes 0-3), a row's two taps in one vector: one
   register with AVX2 and AVX-512, two aniso__v4 otherwise (SIMD builds). load16_pair: the two adjacent texels of
   4 x 16 bits at p, widened; join: a, then b; set2: x in the first's lanes, y in the second's; fold: the first's
   channels plus the second's. */
#if defined(ANISO__SIMD) && (defined(ANISO__AVX2) || defined(ANISO__AVX512))
typedef __m256 aniso__v8;
ANISO__INLINE aniso__v8 aniso__v8_load16_pair(const unsigned short *p) {
  return _mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(_mm_loadu_si128((const __m128i *)(const void *)p)));
}
ANISO__INLINE aniso__v8 aniso__v8_join(aniso__v4 a, aniso__v4 b) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(a), b, 1);
}
ANISO__INLINE aniso__v8 aniso__v8_set2(float x, float y) { return aniso__v8_join(_mm_set1_ps(x), _mm_set1_ps(y)); }
ANISO__INLINE aniso__v8 aniso__v8_mul(aniso__v8 a, aniso__v8 b) { return _mm256_mul_ps(a, b); }
#if defined(ANISO__FMA)
ANISO__INLINE aniso__v8 aniso__v8_madd(aniso__v8 a, aniso__v8 b, aniso__v8 c) { return _mm256_fmadd_ps(a, b, c); }
#else
ANISO__INLINE aniso__v8 aniso__v8_madd(aniso__v8 a, aniso__v8 b, aniso__v8 c) {
  return _mm256_add_ps(_mm256_mul_ps(a, b), c);
}
#endif
ANISO__INLINE aniso__v4 aniso__v8_fold(aniso__v8 a) {
  return _mm_add_ps(_mm256_castps256_ps128(a), _mm256_extractf128_ps(a, 1));
}
#elif defined(ANISO__SIMD)
typedef struct aniso__v8 {
  aniso__v4 lo, hi;
} aniso__v8;
ANISO__INLINE aniso__v8 aniso__v8_load16_pair(const unsigned short *p) {
  aniso__v8 r;
  aniso__v4_load16_pair(p, &r.lo, &r.hi);
  return r;
}
ANISO__INLINE aniso__v8 aniso__v8_join(aniso__v4 a, aniso__v4 b) {
  aniso__v8 r;
  r.lo = a;
  r.hi = b;
  return r;
}
ANISO__INLINE aniso__v8 aniso__v8_set2(float x, float y) {
  return aniso__v8_join(aniso__v4_set1(x), aniso__v4_set1(y));
}
ANISO__INLINE aniso__v8 aniso__v8_mul(aniso__v8 a, aniso__v8 b) {
  return aniso__v8_join(aniso__v4_mul(a.lo, b.lo), aniso__v4_mul(a.hi, b.hi));
}
ANISO__INLINE aniso__v8 aniso__v8_madd(aniso__v8 a, aniso__v8 b, aniso__v8 c) {
  return aniso__v8_join(aniso__v4_madd(a.lo, b.lo, c.lo), aniso__v4_madd(a.hi, b.hi, c.hi));
}
ANISO__INLINE aniso__v4 aniso__v8_fold(aniso__v8 a) { return aniso__v4_add(a.lo, a.hi); }
#endif

/* aniso__vd: doubles, ANISO__VD lanes; aniso__md: a mask of lanes; iota: the lane numbers 0, 1, ...; store4
   interleaves four vectors, o[4 j + k] lane j of the k-th (as aniso__vf_store4); keep(m, a): a where m, else 0,
   clear(m, a): 0 where m, else a (one operation where select emulates a blend: a + keep(m, b) adds b where m);
   abs: |a| (NaN stays NaN). */
#if defined(ANISO__AVX512) && defined(ANISO__SSE2)
#define ANISO__VD 8
typedef __m512d aniso__vd;
typedef __mmask8 aniso__md;
ANISO__INLINE aniso__vd aniso__vd_set1(double x) { return _mm512_set1_pd(x); }
ANISO__INLINE aniso__vd aniso__vd_iota(void) { return _mm512_setr_pd(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0); }
ANISO__INLINE aniso__vd aniso__vd_load(const double *p) { return _mm512_loadu_pd(p); }
ANISO__INLINE aniso__vd aniso__vd_load_float(const float *p) { return _mm512_cvtps_pd(_mm256_loadu_ps(p)); }
/* ANISO__VD records of four floats from p: their first fields in *a, ... their fourth in *d, in double lanes */
ANISO__INLINE void aniso__vd_load4_float(const float *p, aniso__vd *a, aniso__vd *b, aniso__vd *c, aniso__vd *d) {
  const __m512i first = _mm512_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28, 1, 5, 9, 13, 17, 21, 25, 29); /* a's, b's */
  const __m512 lo = _mm512_loadu_ps(p), hi = _mm512_loadu_ps(p + 16);
  const __m512 ab = _mm512_permutex2var_ps(lo, first, hi);
  const __m512 cd = _mm512_permutex2var_ps(lo, _mm512_add_epi32(first, _mm512_set1_epi32(2)), hi);
  *a = _mm512_cvtps_pd(_mm512_castps512_ps256(ab));
  *b = _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(ab), 1)));
  *c = _mm512_cvtps_pd(_mm512_castps512_ps256(cd));
  *d = _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(cd), 1)));
}
ANISO__INLINE void aniso__vd_store(double *o, aniso__vd a) { _mm512_storeu_pd(o, a); }
ANISO__INLINE aniso__vd aniso__vd_add(aniso__vd a, aniso__vd b) { return _mm512_add_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_sub(aniso__vd a, aniso__vd b) { return _mm512_sub_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_mul(aniso__vd a, aniso__vd b) { return _mm512_mul_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_div(aniso__vd a, aniso__vd b) { return _mm512_div_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_sqrt(aniso__vd a) { return _mm512_sqrt_pd(a); }
ANISO__INLINE aniso__md aniso__vd_gt(aniso__vd a, aniso__vd b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
ANISO__INLINE aniso__vd aniso__vd_abs(aniso__vd a) { return _mm512_abs_pd(a); }
ANISO__INLINE aniso__md aniso__vd_ge(aniso__vd a, aniso__vd b) { return _mm512_cmp_pd_mask(a, b, _CMP_GE_OQ); }
ANISO__INLINE aniso__md aniso__md_and(aniso__md a, aniso__md b) { return (aniso__md)(a & b); }
ANISO__INLINE aniso__md aniso__md_or(aniso__md a, aniso__md b) { return (aniso__md)(a | b); }
ANISO__INLINE aniso__vd aniso__vd_min(aniso__vd a, aniso__vd b) { return _mm512_min_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_max(aniso__vd a, aniso__vd b) { return _mm512_max_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_select(aniso__md m, aniso__vd a, aniso__vd b) {
  return _mm512_mask_blend_pd(m, b, a);
}
ANISO__INLINE aniso__vd aniso__vd_keep(aniso__md m, aniso__vd a) { return _mm512_maskz_mov_pd(m, a); }
ANISO__INLINE aniso__vd aniso__vd_clear(aniso__md m, aniso__vd a) { return _mm512_maskz_mov_pd((aniso__md)~m, a); }
ANISO__INLINE int aniso__md_bits(aniso__md m) { return (int)m; }
ANISO__INLINE aniso__vd aniso__vd_floor(aniso__vd a) {
  return _mm512_roundscale_pd(a, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
}
ANISO__INLINE void aniso__vd_store_int(int *o, aniso__vd a) {
  _mm256_storeu_si256((__m256i *)(void *)o, _mm512_cvttpd_epi32(a));
}
ANISO__INLINE void aniso__vd_store_float(float *o, aniso__vd a) { _mm256_storeu_ps(o, _mm512_cvtpd_ps(a)); }
ANISO__INLINE void aniso__vd_store4(double *o, aniso__vd a, aniso__vd b, aniso__vd c, aniso__vd d) {
  /* lanes j of a and b side by side, j = 0-3 (first) and 4-7; then two such pairs a lane */
  const __m512i first = _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11);
  const __m512i second = _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15);
  const __m512i pairs0 = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11);
  const __m512i pairs1 = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
  __m512d ab0 = _mm512_permutex2var_pd(a, first, b), ab1 = _mm512_permutex2var_pd(a, second, b);
  __m512d cd0 = _mm512_permutex2var_pd(c, first, d), cd1 = _mm512_permutex2var_pd(c, second, d);
  _mm512_storeu_pd(o, _mm512_permutex2var_pd(ab0, pairs0, cd0));
  _mm512_storeu_pd(o + 8, _mm512_permutex2var_pd(ab0, pairs1, cd0));
  _mm512_storeu_pd(o + 16, _mm512_permutex2var_pd(ab1, pairs0, cd1));
  _mm512_storeu_pd(o + 24, _mm512_permutex2var_pd(ab1, pairs1, cd1));
}
ANISO__INLINE aniso__vd aniso__vd_split(aniso__vd a, aniso__vd *e) { /* a > 0 normal: a = 2^e m, m in [1, 2) */
  *e = _mm512_getexp_pd(a);
  return _mm512_getmant_pd(a, _MM_MANT_NORM_1_2, _MM_MANT_SIGN_zero);
}
ANISO__INLINE aniso__vd aniso__vd_lookup16(const double *table, aniso__vd a) { /* table[a's mantissa bits 51-48] */
  return _mm512_permutex2var_pd(_mm512_loadu_pd(table), _mm512_srli_epi64(_mm512_castpd_si512(a), 48),
                                _mm512_loadu_pd(table + 8));
}
#elif defined(ANISO__AVX2) && defined(ANISO__SSE2)
#define ANISO__VD 4
typedef __m256d aniso__vd;
typedef __m256d aniso__md;
ANISO__INLINE aniso__vd aniso__vd_set1(double x) { return _mm256_set1_pd(x); }
ANISO__INLINE aniso__vd aniso__vd_iota(void) { return _mm256_setr_pd(0.0, 1.0, 2.0, 3.0); }
ANISO__INLINE aniso__vd aniso__vd_load(const double *p) { return _mm256_loadu_pd(p); }
ANISO__INLINE aniso__vd aniso__vd_load_float(const float *p) { return _mm256_cvtps_pd(_mm_loadu_ps(p)); }
ANISO__INLINE void aniso__vd_load4_float(const float *p, aniso__vd *a, aniso__vd *b, aniso__vd *c, aniso__vd *d) {
  __m128 m0 = _mm_loadu_ps(p), m1 = _mm_loadu_ps(p + 4), m2 = _mm_loadu_ps(p + 8), m3 = _mm_loadu_ps(p + 12);
  __m128 t0 = _mm_unpacklo_ps(m0, m1), t1 = _mm_unpacklo_ps(m2, m3); /* a0 a1 b0 b1, a2 a3 b2 b3 */
  __m128 t2 = _mm_unpackhi_ps(m0, m1), t3 = _mm_unpackhi_ps(m2, m3);
  *a = _mm256_cvtps_pd(_mm_movelh_ps(t0, t1));
  *b = _mm256_cvtps_pd(_mm_movehl_ps(t1, t0));
  *c = _mm256_cvtps_pd(_mm_movelh_ps(t2, t3));
  *d = _mm256_cvtps_pd(_mm_movehl_ps(t3, t2));
}
ANISO__INLINE void aniso__vd_store(double *o, aniso__vd a) { _mm256_storeu_pd(o, a); }
ANISO__INLINE aniso__vd aniso__vd_add(aniso__vd a, aniso__vd b) { return _mm256_add_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_sub(aniso__vd a, aniso__vd b) { return _mm256_sub_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_mul(aniso__vd a, aniso__vd b) { return _mm256_mul_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_div(aniso__vd a, aniso__vd b) { return _mm256_div_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_sqrt(aniso__vd a) { return _mm256_sqrt_pd(a); }
ANISO__INLINE aniso__md aniso__vd_gt(aniso__vd a, aniso__vd b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
ANISO__INLINE aniso__vd aniso__vd_abs(aniso__vd a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
ANISO__INLINE aniso__md aniso__vd_ge(aniso__vd a, aniso__vd b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
ANISO__INLINE aniso__md aniso__md_and(aniso__md a, aniso__md b) { return _mm256_and_pd(a, b); }
ANISO__INLINE aniso__md aniso__md_or(aniso__md a, aniso__md b) { return _mm256_or_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_min(aniso__vd a, aniso__vd b) { return _mm256_min_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_max(aniso__vd a, aniso__vd b) { return _mm256_max_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_select(aniso__md m, aniso__vd a, aniso__vd b) { return _mm256_blendv_pd(b, a, m); }
ANISO__INLINE aniso__vd aniso__vd_keep(aniso__md m, aniso__vd a) { return _mm256_and_pd(m, a); }
ANISO__INLINE aniso__vd aniso__vd_clear(aniso__md m, aniso__vd a) { return _mm256_andnot_pd(m, a); }
ANISO__INLINE int aniso__md_bits(aniso__md m) { return _mm256_movemask_pd(m); }
ANISO__INLINE aniso__vd aniso__vd_floor(aniso__vd a) { return _mm256_floor_pd(a); }
ANISO__INLINE void aniso__vd_store_int(int *o, aniso__vd a) {
  _mm_storeu_si128((__m128i *)(void *)o, _mm256_cvttpd_epi32(a));
}
ANISO__INLINE void aniso__vd_store_float(float *o, aniso__vd a) { _mm_storeu_ps(o, _mm256_cvtpd_ps(a)); }
ANISO__INLINE void aniso__vd_store4(double *o, aniso__vd a, aniso__vd b, aniso__vd c, aniso__vd d) {
  __m256d ab0 = _mm256_unpacklo_pd(a, b), ab1 = _mm256_unpackhi_pd(a, b); /* a0 b0 a2 b2, a1 b1 a3 b3 */
  __m256d cd0 = _mm256_unpacklo_pd(c, d), cd1 = _mm256_unpackhi_pd(c, d);
  _mm256_storeu_pd(o, _mm256_permute2f128_pd(ab0, cd0, 0x20));
  _mm256_storeu_pd(o + 4, _mm256_permute2f128_pd(ab1, cd1, 0x20));
  _mm256_storeu_pd(o + 8, _mm256_permute2f128_pd(ab0, cd0, 0x31));
  _mm256_storeu_pd(o + 12, _mm256_permute2f128_pd(ab1, cd1, 0x31));
}
ANISO__INLINE aniso__vd aniso__vd_split(aniso__vd a, aniso__vd *e) { /* a > 0 normal: a = 2^e m, m in [1, 2) */
  __m256i bits = _mm256_castpd_si256(a);
  /* the biased exponent as the low bits of 2^52's double, then 2^52 + 1023 off */
  *e = _mm256_sub_pd(
      _mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64(bits, 52), _mm256_set1_epi64x(0x4330000000000000))),
      _mm256_set1_pd(4503599627371519.0));
  return _mm256_castsi256_pd(_mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi64x(0x000fffffffffffff)),
                                             _mm256_set1_epi64x(0x3ff0000000000000)));
}
ANISO__INLINE aniso__vd aniso__vd_lookup16(const double *table, aniso__vd a) { /* table[a's mantissa bits 51-48] */
  double lane[4]; /* four loads: as fast as a gather here */
  uint64_t bits;
  int j;
  _mm256_storeu_pd(lane, a);
  for (j = 0; j < 4; j++) {
    memcpy(&bits, &lane[j], sizeof bits);
    lane[j] = table[(bits >> 48) & 15];
  }
  return _mm256_loadu_pd(lane);
}
#elif defined(ANISO__SSE2)
#define ANISO__VD 2
typedef __m128d aniso__vd;
typedef __m128d aniso__md;
ANISO__INLINE aniso__vd aniso__vd_set1(double x) { return _mm_set1_pd(x); }
ANISO__INLINE aniso__vd aniso__vd_iota(void) { return _mm_setr_pd(0.0, 1.0); }
ANISO__INLINE aniso__vd aniso__vd_load(const double *p) { return _mm_loadu_pd(p); }
ANISO__INLINE aniso__vd aniso__vd_load_float(const float *p) {
  return _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64((const __m128i *)(const void *)p)));
}
ANISO__INLINE void aniso__vd_load4_float(const float *p, aniso__vd *a, aniso__vd *b, aniso__vd *c, aniso__vd *d) {
  __m128 ab = _mm_unpacklo_ps(_mm_loadu_ps(p), _mm_loadu_ps(p + 4)); /* a0 a1 b0 b1 */
  __m128 cd = _mm_unpackhi_ps(_mm_loadu_ps(p), _mm_loadu_ps(p + 4));
  *a = _mm_cvtps_pd(ab);
  *b = _mm_cvtps_pd(_mm_movehl_ps(ab, ab));
  *c = _mm_cvtps_pd(cd);
  *d = _mm_cvtps_pd(_mm_movehl_ps(cd, cd));
}
ANISO__INLINE void aniso__vd_store(double *o, aniso__vd a) { _mm_storeu_pd(o, a); }
ANISO__INLINE aniso__vd aniso__vd_add(aniso__vd a, aniso__vd b) { return _mm_add_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_sub(aniso__vd a, aniso__vd b) { return _mm_sub_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_mul(aniso__vd a, aniso__vd b) { return _mm_mul_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_div(aniso__vd a, aniso__vd b) { return _mm_div_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_sqrt(aniso__vd a) { return _mm_sqrt_pd(a); }
ANISO__INLINE aniso__md aniso__vd_gt(aniso__vd a, aniso__vd b) { return _mm_cmpgt_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_abs(aniso__vd a) { return _mm_andnot_pd(_mm_set1_pd(-0.0), a); }
ANISO__INLINE aniso__md aniso__vd_ge(aniso__vd a, aniso__vd b) { return _mm_cmpge_pd(a, b); }
ANISO__INLINE aniso__md aniso__md_and(aniso__md a, aniso__md b) { return _mm_and_pd(a, b); }
ANISO__INLINE aniso__md aniso__md_or(aniso__md a, aniso__md b) { return _mm_or_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_min(aniso__vd a, aniso__vd b) { return _mm_min_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_max(aniso__vd a, aniso__vd b) { return _mm_max_pd(a, b); }
ANISO__INLINE aniso__vd aniso__vd_select(aniso__md m, aniso__vd a, aniso__vd b) {
  return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b));
}
ANISO__INLINE aniso__vd aniso__vd_keep(aniso__md m, aniso__vd a) { return _mm_and_pd(m, a); }
ANISO__INLINE aniso__vd aniso__vd_clear(aniso__md m, aniso__vd a) { return _mm_andnot_pd(m, a); }
ANISO__INLINE int aniso__md_bits(aniso__md m) { return _mm_movemask_pd(m); }
ANISO__INLINE aniso__vd aniso__vd_floor(aniso__vd a) { /* exact where |a| < 2^31, the only lanes used */
  aniso__vd t = _mm_cvtepi32_pd(_mm_cvttpd_epi32(a));
  return _mm_sub_pd(t, _mm_and_pd(_mm_cmpgt_pd(t, a), _mm_set1_pd(1.0)));
}
ANISO__INLINE void aniso__vd_store_int(int *o, aniso__vd a) {
  _mm_storel_epi64((__m128i *)(void *)o, _mm_cvttpd_epi32(a));
}
ANISO__INLINE void aniso__vd_store_float(float *o, aniso__vd a) { _mm_storel_pi((__m64 *)(void *)o, _mm_cvtpd_ps(a)); }
ANISO__INLINE void aniso__vd_store4(double *o, aniso__vd a, aniso__vd b, aniso__vd c, aniso__vd d) {
  _mm_storeu_pd(o, _mm_unpacklo_pd(a, b));
  _mm_storeu_pd(o + 2, _mm_unpacklo_pd(c, d));
  _mm_storeu_pd(o + 4, _mm_unpackhi_pd(a, b));
  _mm_storeu_pd(o + 6, _mm_unpackhi_pd(c, d));
}
#elif defined(ANISO__NEON)
#define ANISO__VD 2
typedef float64x2_t aniso__vd;
typedef uint64x2_t aniso__md;
ANISO__INLINE aniso__vd aniso__vd_set1(double x) { return vdupq_n_f64(x); }
ANISO__INLINE aniso__vd aniso__vd_iota(void) {
  static const double iota[2] = {0.0, 1.0};
  return vld1q_f64(iota);
}
ANISO__INLINE aniso__vd aniso__vd_load(const double *p) { return vld1q_f64(p); }
ANISO__INLINE aniso__vd aniso__vd_load_float(const float *p) { return vcvt_f64_f32(vld1_f32(p)); }
ANISO__INLINE void aniso__vd_load4_float(const float *p, aniso__vd *a, aniso__vd *b, aniso__vd *c, aniso__vd *d) {
  float32x2x4_t x = vld4_f32(p);
  *a = vcvt_f64_f32(x.val[0]);
  *b = vcvt_f64_f32(x.val[1]);
  *c = vcvt_f64_f32(x.val[2]);
  *d = vcvt_f64_f32(x.val[3]);
}
ANISO__INLINE void aniso__vd_store(double *o, aniso__vd a) { vst1q_f64(o, a); }
ANISO__INLINE aniso__vd aniso__vd_add(aniso__vd a, aniso__vd b) { return vaddq_f64(a, b); }
ANISO__INLINE aniso__vd aniso__vd_sub(aniso__vd a, aniso__vd b) { return vsubq_f64(a, b); }
ANISO__INLINE aniso__vd aniso__vd_mul(aniso__vd a, aniso__vd b) { return vmulq_f64(a, b); }
ANISO__INLINE aniso__vd aniso__vd_div(aniso__vd a, aniso__vd b) { return vdivq_f64(a, b); }
ANISO__INLINE aniso__vd aniso__vd_sqrt(aniso__vd a) { return vsqrtq_f64(a); }
ANISO__INLINE aniso__md aniso__vd_gt(aniso__vd a, aniso__vd b) { return vcgtq_f64(a, b); }
ANISO__INLINE aniso__vd aniso__vd_abs(aniso__vd a) { return vabsq_f64(a); }
ANISO__INLINE aniso__md aniso__vd_ge(aniso__vd a, aniso__vd b) { return vcgeq_f64(a, b); }
ANISO__INLINE aniso__md aniso__md_and(aniso__md a, aniso__md b) { return vandq_u64(a, b); }
ANISO__INLINE aniso__md aniso__md_or(aniso__md a, aniso__md b) { return vorrq_u64(a, b); }
ANISO__INLINE aniso__vd aniso__vd_min(aniso__vd a, aniso__vd b) { return vminq_f64(a, b); }
ANISO__INLINE aniso__vd aniso__vd_max(aniso__vd a, aniso__vd b) { return vmaxq_f64(a, b); }
ANISO__INLINE aniso__vd aniso__vd_select(aniso__md m, aniso__vd a, aniso__vd b) { return vbslq_f64(m, a, b); }
ANISO__INLINE aniso__vd aniso__vd_keep(aniso__md m, aniso__vd a) {
  return vreinterpretq_f64_u64(vandq_u64(m, vreinterpretq_u64_f64(a)));
}
ANISO__INLINE aniso__vd aniso__vd_clear(aniso__md m, aniso__vd a) {
  return vreinterpretq_f64_u64(vbicq_u64(vreinterpretq_u64_f64(a), m));
}
ANISO__INLINE int aniso__md_bits(aniso__md m) {
  return (int)(vgetq_lane_u64(m, 0) & 1u) | (int)((vgetq_lane_u64(m, 1) & 1u) << 1);
}
ANISO__INLINE aniso__vd aniso__vd_floor(aniso__vd a) { return vrndmq_f64(a); }
ANISO__INLINE void aniso__vd_store_int(int *o, aniso__vd a) { vst1_s32(o, vmovn_s64(vcvtq_s64_f64(a))); }
ANISO__INLINE void aniso__vd_store_float(float *o, aniso__vd a) { vst1_f32(o, vcvt_f32_f64(a)); }
ANISO__INLINE void aniso__vd_store4(double *o, aniso__vd a, aniso__vd b, aniso__vd c, aniso__vd d) {
  const float64x2x4_t q = {{a, b, c, d}};
  vst4q_f64(o, q);
}
#endif

#if defined(ANISO__SSE2)
/* 16-bit texels p[0..3] as two rows of 16 bytes, (p[0], p[1]) and (p[2], p[3]) (texels4_16's loads). */
ANISO__INLINE void aniso__rows16(const unsigned short *const *p, int pairs, __m128i *t01, __m128i *t23) {
  if (pairs) {
    *t01 = _mm_loadu_si128((const __m128i *)(const void *)p[0]);
    *t23 = _mm_loadu_si128((const __m128i *)(const void *)p[2]);
    return;
  }
  *t01 = _mm_unpacklo_epi64(_mm_loadl_epi64((const __m128i *)(const void *)p[0]),
                            _mm_loadl_epi64((const __m128i *)(const void *)p[1]));
  *t23 = _mm_unpacklo_epi64(_mm_loadl_epi64((const __m128i *)(const void *)p[2]),
                            _mm_loadl_epi64((const __m128i *)(const void *)p[3]));
}
#endif

/* aniso__vf: floats, ANISO__VF lanes (16 AVX-512, 8 AVX2, 4 SSE2 and NEON: twice
   aniso__vd's), for the phases that float's precision serves (TRILINEAR's kernel, the
   probe filters' taps, EWA's listed walk); aniso__mf: a mask of lanes; aniso__vi: as many
   ints. madd fuses where aniso__v4_madd does; store4 interleaves four vectors, o[4 j + k]
   lane j of the k-th (a lane's four values beside each other). Texel-wise (a texel's four
   channels in four lanes, plain loads, no gather): texels and texels16 (16 bits widened) read
   the ANISO__VF / 4 texels x + at[j]; texels4_16 texels p[0..3] into 16 / ANISO__VF vectors,
   o[j] holding texels j ANISO__VF / 4 on (pairs: p[1], p[3] lie right after p[0], p[2], each
   pair one load); spread4 gives lane r ANISO__VF / 4 + j of a to lanes 4 j .. 4 j + 3 (the
   weights of the r-th vector of texels; load_quad puts four floats in lanes 0-3); fold4 sums
   the groups of four lanes, halves first. vi_and: the bits of both; keep and clear as aniso__vd's; trunc: toward
   0 (floor where a >= 0, one operation fewer in SSE2); round: to the nearest
   integer, ties to even (|a| < 2^31 in SSE2); greater: a where a > b, else b (b where either is NaN: x86's max). */
#if defined(ANISO__AVX512) && defined(ANISO__SSE2)
#define ANISO__VF 16
typedef __m512 aniso__vf;
typedef __mmask16 aniso__mf;
ANISO__INLINE aniso__vf aniso__vf_of_vd(aniso__vd lo, aniso__vd hi) { /* two double vectors rounded, lo first */
  return _mm512_castpd_ps(_mm512_insertf64x4(_mm512_castps_pd(_mm512_castps256_ps512(_mm512_cvtpd_ps(lo))),
                                             _mm256_castps_pd(_mm512_cvtpd_ps(hi)), 1));
}
ANISO__INLINE aniso__vf aniso__vf_set1(float x) { return _mm512_set1_ps(x); }
ANISO__INLINE aniso__vf aniso__vf_load(const float *p) { return _mm512_loadu_ps(p); }
ANISO__INLINE void aniso__vf_store(float *o, aniso__vf a) { _mm512_storeu_ps(o, a); }
ANISO__INLINE aniso__vf aniso__vf_add(aniso__vf a, aniso__vf b) { return _mm512_add_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_sub(aniso__vf a, aniso__vf b) { return _mm512_sub_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_mul(aniso__vf a, aniso__vf b) { return _mm512_mul_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_div(aniso__vf a, aniso__vf b) { return _mm512_div_ps(a, b); }
#if defined(ANISO__FMA)
ANISO__INLINE aniso__vf aniso__vf_madd(aniso__vf a, aniso__vf b, aniso__vf c) { return _mm512_fmadd_ps(a, b, c); }
#else
ANISO__INLINE aniso__vf aniso__vf_madd(aniso__vf a, aniso__vf b, aniso__vf c) {
  return _mm512_add_ps(_mm512_mul_ps(a, b), c);
}
#endif
ANISO__INLINE aniso__vf aniso__vf_min(aniso__vf a, aniso__vf b) { return _mm512_min_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_max(aniso__vf a, aniso__vf b) { return _mm512_max_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_floor(aniso__vf a) {
  return _mm512_roundscale_ps(a, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
}
ANISO__INLINE aniso__vf aniso__vf_trunc(aniso__vf a) {
  return _mm512_roundscale_ps(a, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
}
ANISO__INLINE aniso__vf aniso__vf_round(aniso__vf a) {
  return _mm512_roundscale_ps(a, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
}
ANISO__INLINE aniso__vf aniso__vf_abs(aniso__vf a) { return _mm512_abs_ps(a); }
ANISO__INLINE aniso__vf aniso__vf_greater(aniso__vf a, aniso__vf b) { return _mm512_max_ps(a, b); }
ANISO__INLINE aniso__mf aniso__vf_gt(aniso__vf a, aniso__vf b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ); }
ANISO__INLINE aniso__mf aniso__vf_ge(aniso__vf a, aniso__vf b) { return _mm512_cmp_ps_mask(a, b, _CMP_GE_OQ); }
ANISO__INLINE aniso__mf aniso__mf_and(aniso__mf a, aniso__mf b) { return (aniso__mf)(a & b); }
ANISO__INLINE aniso__vf aniso__vf_select(aniso__mf m, aniso__vf a, aniso__vf b) {
  return _mm512_mask_blend_ps(m, b, a);
}
ANISO__INLINE aniso__vf aniso__vf_keep(aniso__mf m, aniso__vf a) { return _mm512_maskz_mov_ps(m, a); }
ANISO__INLINE aniso__vf aniso__vf_clear(aniso__mf m, aniso__vf a) { return _mm512_maskz_mov_ps((aniso__mf)~m, a); }
ANISO__INLINE int aniso__mf_bits(aniso__mf m) { return (int)m; }
ANISO__INLINE void aniso__vf_store_int(int *o, aniso__vf a) { _mm512_storeu_si512((void *)o, _mm512_cvttps_epi32(a)); }
ANISO__INLINE void aniso__vf_store4(float *o, aniso__vf a, aniso__vf b, aniso__vf c, aniso__vf d) {
  /* lanes j of a and b side by side (one double each), j = 0-7 (first) and 8-15; then two such pairs a lane */
  const __m512i first = _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
  const __m512i second = _mm512_setr_epi32(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
  const __m512i pairs0 = _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11);
  const __m512i pairs1 = _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15);
  __m512d ab0 = _mm512_castps_pd(_mm512_permutex2var_ps(a, first, b));
  __m512d ab1 = _mm512_castps_pd(_mm512_permutex2var_ps(a, second, b));
  __m512d cd0 = _mm512_castps_pd(_mm512_permutex2var_ps(c, first, d));
  __m512d cd1 = _mm512_castps_pd(_mm512_permutex2var_ps(c, second, d));
  _mm512_storeu_ps(o, _mm512_castpd_ps(_mm512_permutex2var_pd(ab0, pairs0, cd0)));
  _mm512_storeu_ps(o + 16, _mm512_castpd_ps(_mm512_permutex2var_pd(ab0, pairs1, cd0)));
  _mm512_storeu_ps(o + 32, _mm512_castpd_ps(_mm512_permutex2var_pd(ab1, pairs0, cd1)));
  _mm512_storeu_ps(o + 48, _mm512_castpd_ps(_mm512_permutex2var_pd(ab1, pairs1, cd1)));
}
ANISO__INLINE aniso__mf aniso__mf_or(aniso__mf a, aniso__mf b) { return (aniso__mf)(a | b); }
ANISO__INLINE aniso__vf aniso__vf_split(aniso__vf a, aniso__vf *e) { /* a > 0 normal: a = 2^e m, m in [1, 2) */
  *e = _mm512_getexp_ps(a);
  return _mm512_getmant_ps(a, _MM_MANT_NORM_1_2, _MM_MANT_SIGN_zero);
}
ANISO__INLINE aniso__vf aniso__vf_lookup16(const double *table, aniso__vf a) { /* table[a's mantissa bits 22-19] */
  __m256 lo = _mm512_cvtpd_ps(_mm512_loadu_pd(table)), hi = _mm512_cvtpd_ps(_mm512_loadu_pd(table + 8));
  __m512 t =
      _mm512_castpd_ps(_mm512_insertf64x4(_mm512_castps_pd(_mm512_castps256_ps512(lo)), _mm256_castps_pd(hi), 1));
  return _mm512_permutexvar_ps(_mm512_srli_epi32(_mm512_castps_si512(a), 19), t);
}
ANISO__INLINE aniso__vf aniso__vf_halved(aniso__vf a, aniso__vf n) { /* a 2^-n (n integer-valued; normal) */
  return _mm512_castsi512_ps(_mm512_sub_epi32(_mm512_castps_si512(a), _mm512_slli_epi32(_mm512_cvttps_epi32(n), 23)));
}
ANISO__INLINE aniso__vf aniso__vf_sqrt(aniso__vf a) { return _mm512_sqrt_ps(a); }
ANISO__INLINE void aniso__vf_load4(const float *p, aniso__vf *a, aniso__vf *b, aniso__vf *c, aniso__vf *d) {
  __m512 m0 = _mm512_loadu_ps(p), m1 = _mm512_loadu_ps(p + 16);
  __m512 m2 = _mm512_loadu_ps(p + 32), m3 = _mm512_loadu_ps(p + 48);
  /* n[i]'s block k: lane 4 k + i's four; then each block transposed */
  __m512 t0 = _mm512_shuffle_f32x4(m0, m1, 0x44), t1 = _mm512_shuffle_f32x4(m2, m3, 0x44);
  __m512 t2 = _mm512_shuffle_f32x4(m0, m1, 0xee), t3 = _mm512_shuffle_f32x4(m2, m3, 0xee);
  __m512 n0 = _mm512_shuffle_f32x4(t0, t1, 0x88), n1 = _mm512_shuffle_f32x4(t0, t1, 0xdd);
  __m512 n2 = _mm512_shuffle_f32x4(t2, t3, 0x88), n3 = _mm512_shuffle_f32x4(t2, t3, 0xdd);
  __m512d q0 = _mm512_castps_pd(_mm512_unpacklo_ps(n0, n1)), q1 = _mm512_castps_pd(_mm512_unpackhi_ps(n0, n1));
  __m512d q2 = _mm512_castps_pd(_mm512_unpacklo_ps(n2, n3)), q3 = _mm512_castps_pd(_mm512_unpackhi_ps(n2, n3));
  *a = _mm512_castpd_ps(_mm512_unpacklo_pd(q0, q2));
  *b = _mm512_castpd_ps(_mm512_unpackhi_pd(q0, q2));
  *c = _mm512_castpd_ps(_mm512_unpacklo_pd(q1, q3));
  *d = _mm512_castpd_ps(_mm512_unpackhi_pd(q1, q3));
}
ANISO__INLINE aniso__vf aniso__vf_lookup(const float *table, aniso__vf i) { /* table[i], i integer-valued, >= 0 */
  return _mm512_i32gather_ps(_mm512_cvttps_epi32(i), table, 4);
}
ANISO__INLINE void aniso__vf_store_rgba8(unsigned char *o, aniso__vf r, aniso__vf g, aniso__vf b, aniso__vf a) {
  __m512i rg = _mm512_or_si512(_mm512_cvttps_epi32(r), _mm512_slli_epi32(_mm512_cvttps_epi32(g), 8));
  __m512i ba = _mm512_or_si512(_mm512_slli_epi32(_mm512_cvttps_epi32(b), 16),
                               _mm512_slli_epi32(_mm512_cvttps_epi32(a), 24));
  _mm512_storeu_si512((void *)o, _mm512_or_si512(rg, ba));
}
ANISO__INLINE void aniso__vf_store_u16(unsigned short *o, aniso__vf a) {
  _mm256_storeu_si256((__m256i *)(void *)o, _mm512_cvtepi32_epi16(_mm512_cvttps_epi32(a)));
}
/* aniso__vi: ints, as many as aniso__vf's lanes (their masks are aniso__mf) */
typedef __m512i aniso__vi;
ANISO__INLINE aniso__vi aniso__vi_set1(int x) { return _mm512_set1_epi32(x); }
ANISO__INLINE void aniso__vi_store(int *o, aniso__vi a) { _mm512_storeu_si512((void *)o, a); }
ANISO__INLINE aniso__vi aniso__vi_iota(void) {
  return _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
}
ANISO__INLINE aniso__vi aniso__vi_add(aniso__vi a, aniso__vi b) { return _mm512_add_epi32(a, b); }
ANISO__INLINE aniso__vi aniso__vi_sub(aniso__vi a, aniso__vi b) { return _mm512_sub_epi32(a, b); }
ANISO__INLINE aniso__vi aniso__vi_and(aniso__vi a, aniso__vi b) { return _mm512_and_si512(a, b); }
ANISO__INLINE aniso__vi aniso__vi_mul(aniso__vi a, aniso__vi b) { return _mm512_mullo_epi32(a, b); }
ANISO__INLINE aniso__mf aniso__vi_gt(aniso__vi a, aniso__vi b) { return _mm512_cmpgt_epi32_mask(a, b); }
ANISO__INLINE aniso__vi aniso__vi_select(aniso__mf m, aniso__vi a, aniso__vi b) {
  return _mm512_mask_blend_epi32(m, b, a);
}
ANISO__INLINE aniso__vi aniso__vf_int(aniso__vf a) { return _mm512_cvttps_epi32(a); }
ANISO__INLINE aniso__vf aniso__vi_float(aniso__vi a) { return _mm512_cvtepi32_ps(a); }
ANISO__INLINE float aniso__vf_total(aniso__vf a) { return _mm512_reduce_add_ps(a); }
ANISO__INLINE aniso__vf aniso__vf_load_quad(const float *p) { return _mm512_castps128_ps512(_mm_loadu_ps(p)); }
ANISO__INLINE aniso__vf aniso__vf_spread4(aniso__vf a, int r) {
  return _mm512_permutexvar_ps(_mm512_add_epi32(_mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3),
                                                _mm512_set1_epi32(4 * r)), a);
}
ANISO__INLINE aniso__v4 aniso__vf_fold4(aniso__vf a) {
  __m256 half = _mm256_add_ps(_mm512_castps512_ps256(a),
                              _mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(a), 1)));
  return _mm_add_ps(_mm256_castps256_ps128(half), _mm256_extractf128_ps(half, 1));
}
ANISO__INLINE aniso__vf aniso__vf_texels(const float *x, const int *at) {
  __m256 t01 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(x + at[0])), _mm_loadu_ps(x + at[1]), 1);
  __m256 t23 = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(x + at[2])), _mm_loadu_ps(x + at[3]), 1);
  return _mm512_castpd_ps(_mm512_insertf64x4(_mm512_castps_pd(_mm512_castps256_ps512(t01)), _mm256_castps_pd(t23), 1));
}
ANISO__INLINE void aniso__vf_texels4_16(const unsigned short *const *p, int pairs, aniso__vf *o) {
  __m128i t01, t23;
  aniso__rows16(p, pairs, &t01, &t23);
  o[0] = _mm512_cvtepi32_ps(_mm512_cvtepu16_epi32(_mm256_inserti128_si256(_mm256_castsi128_si256(t01), t23, 1)));
}
ANISO__INLINE aniso__vf aniso__vf_texels16(const unsigned short *x, const int *at) {
  const unsigned short *p[4];
  aniso__vf o;
  p[0] = x + at[0];
  p[1] = x + at[1];
  p[2] = x + at[2];
  p[3] = x + at[3];
  aniso__vf_texels4_16(p, 0, &o);
  return o;
}
#elif defined(ANISO__AVX2) && defined(ANISO__SSE2)
#define ANISO__VF 8
typedef __m256 aniso__vf;
typedef __m256 aniso__mf;
ANISO__INLINE aniso__vf aniso__vf_of_vd(aniso__vd lo, aniso__vd hi) { /* two double vectors rounded, lo first */
  return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(lo)), _mm256_cvtpd_ps(hi), 1);
}
ANISO__INLINE aniso__vf aniso__vf_set1(float x) { return _mm256_set1_ps(x); }
ANISO__INLINE aniso__vf aniso__vf_load(const float *p) { return _mm256_loadu_ps(p); }
ANISO__INLINE void aniso__vf_store(float *o, aniso__vf a) { _mm256_storeu_ps(o, a); }
ANISO__INLINE aniso__vf aniso__vf_add(aniso__vf a, aniso__vf b) { return _mm256_add_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_sub(aniso__vf a, aniso__vf b) { return _mm256_sub_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_mul(aniso__vf a, aniso__vf b) { return _mm256_mul_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_div(aniso__vf a, aniso__vf b) { return _mm256_div_ps(a, b); }
#if defined(ANISO__FMA)
ANISO__INLINE aniso__vf aniso__vf_madd(aniso__vf a, aniso__vf b, aniso__vf c) { return _mm256_fmadd_ps(a, b, c); }
#else
ANISO__INLINE aniso__vf aniso__vf_madd(aniso__vf a, aniso__vf b, aniso__vf c) {
  return _mm256_add_ps(_mm256_mul_ps(a, b), c);
}
#endif
ANISO__INLINE aniso__vf aniso__vf_min(aniso__vf a, aniso__vf b) { return _mm256_min_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_max(aniso__vf a, aniso__vf b) { return _mm256_max_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_floor(aniso__vf a) { return _mm256_floor_ps(a); }
ANISO__INLINE aniso__vf aniso__vf_trunc(aniso__vf a) {
  return _mm256_round_ps(a, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
}
ANISO__INLINE aniso__vf aniso__vf_round(aniso__vf a) {
  return _mm256_round_ps(a, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
}
ANISO__INLINE aniso__vf aniso__vf_abs(aniso__vf a) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a); }
ANISO__INLINE aniso__vf aniso__vf_greater(aniso__vf a, aniso__vf b) { return _mm256_max_ps(a, b); }
ANISO__INLINE aniso__mf aniso__vf_gt(aniso__vf a, aniso__vf b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
ANISO__INLINE aniso__mf aniso__vf_ge(aniso__vf a, aniso__vf b) { return _mm256_cmp_ps(a, b, _CMP_GE_OQ); }
ANISO__INLINE aniso__mf aniso__mf_and(aniso__mf a, aniso__mf b) { return _mm256_and_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_select(aniso__mf m, aniso__vf a, aniso__vf b) { return _mm256_blendv_ps(b, a, m); }
ANISO__INLINE aniso__vf aniso__vf_keep(aniso__mf m, aniso__vf a) { return _mm256_and_ps(m, a); }
ANISO__INLINE aniso__vf aniso__vf_clear(aniso__mf m, aniso__vf a) { return _mm256_andnot_ps(m, a); }
ANISO__INLINE int aniso__mf_bits(aniso__mf m) { return _mm256_movemask_ps(m); }
ANISO__INLINE void aniso__vf_store_int(int *o, aniso__vf a) {
  _mm256_storeu_si256((__m256i *)(void *)o, _mm256_cvttps_epi32(a));
}
ANISO__INLINE void aniso__vf_store4(float *o, aniso__vf a, aniso__vf b, aniso__vf c, aniso__vf d) {
  __m256d ab0 = _mm256_castps_pd(_mm256_unpacklo_ps(a, b)), ab1 = _mm256_castps_pd(_mm256_unpackhi_ps(a, b));
  __m256d cd0 = _mm256_castps_pd(_mm256_unpacklo_ps(c, d)), cd1 = _mm256_castps_pd(_mm256_unpackhi_ps(c, d));
  /* q[r]'s half k: lane 4 k + r's four */
  __m256 q0 = _mm256_castpd_ps(_mm256_unpacklo_pd(ab0, cd0)), q1 = _mm256_castpd_ps(_mm256_unpackhi_pd(ab0, cd0));
  __m256 q2 = _mm256_castpd_ps(_mm256_unpacklo_pd(ab1, cd1)), q3 = _mm256_castpd_ps(_mm256_unpackhi_pd(ab1, cd1));
  _mm256_storeu_ps(o, _mm256_permute2f128_ps(q0, q1, 0x20));
  _mm256_storeu_ps(o + 8, _mm256_permute2f128_ps(q2, q3, 0x20));
  _mm256_storeu_ps(o + 16, _mm256_permute2f128_ps(q0, q1, 0x31));
  _mm256_storeu_ps(o + 24, _mm256_permute2f128_ps(q2, q3, 0x31));
}
ANISO__INLINE aniso__mf aniso__mf_or(aniso__mf a, aniso__mf b) { return _mm256_or_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_split(aniso__vf a, aniso__vf *e) { /* a > 0 normal: a = 2^e m, m in [1, 2) */
  __m256i bits = _mm256_castps_si256(a);
  *e = _mm256_cvtepi32_ps(_mm256_sub_epi32(_mm256_srli_epi32(bits, 23), _mm256_set1_epi32(127)));
  return _mm256_castsi256_ps(
      _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi32(0x007fffff)), _mm256_set1_epi32(0x3f800000)));
}
ANISO__INLINE aniso__vf aniso__vf_lookup16(const double *table, aniso__vf a) { /* table[a's mantissa bits 22-19] */
  __m256 lo = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(_mm256_loadu_pd(table))),
                                   _mm256_cvtpd_ps(_mm256_loadu_pd(table + 4)), 1);
  __m256 hi = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(_mm256_loadu_pd(table + 8))),
                                   _mm256_cvtpd_ps(_mm256_loadu_pd(table + 12)), 1);
  __m256i i = _mm256_srli_epi32(_mm256_castps_si256(a), 19); /* permutevar8x32 reads bits 2-0, blendv bit 3 */
  return _mm256_blendv_ps(_mm256_permutevar8x32_ps(lo, i), _mm256_permutevar8x32_ps(hi, i),
                          _mm256_castsi256_ps(_mm256_slli_epi32(i, 28)));
}
ANISO__INLINE aniso__vf aniso__vf_halved(aniso__vf a, aniso__vf n) { /* a 2^-n (n integer-valued; normal) */
  return _mm256_castsi256_ps(_mm256_sub_epi32(_mm256_castps_si256(a), _mm256_slli_epi32(_mm256_cvttps_epi32(n), 23)));
}
ANISO__INLINE aniso__vf aniso__vf_sqrt(aniso__vf a) { return _mm256_sqrt_ps(a); }
ANISO__INLINE void aniso__vf_load4(const float *p, aniso__vf *a, aniso__vf *b, aniso__vf *c, aniso__vf *d) {
  __m256 m0 = _mm256_loadu_ps(p), m1 = _mm256_loadu_ps(p + 8);
  __m256 m2 = _mm256_loadu_ps(p + 16), m3 = _mm256_loadu_ps(p + 24);
  /* n[i]'s half k: lane 4 k + i's four; then each half transposed */
  __m256 n0 = _mm256_permute2f128_ps(m0, m2, 0x20), n1 = _mm256_permute2f128_ps(m0, m2, 0x31);
  __m256 n2 = _mm256_permute2f128_ps(m1, m3, 0x20), n3 = _mm256_permute2f128_ps(m1, m3, 0x31);
  __m256d q0 = _mm256_castps_pd(_mm256_unpacklo_ps(n0, n1)), q1 = _mm256_castps_pd(_mm256_unpackhi_ps(n0, n1));
  __m256d q2 = _mm256_castps_pd(_mm256_unpacklo_ps(n2, n3)), q3 = _mm256_castps_pd(_mm256_unpackhi_ps(n2, n3));
  *a = _mm256_castpd_ps(_mm256_unpacklo_pd(q0, q2));
  *b = _mm256_castpd_ps(_mm256_unpackhi_pd(q0, q2));
  *c = _mm256_castpd_ps(_mm256_unpacklo_pd(q1, q3));
  *d = _mm256_castpd_ps(_mm256_unpackhi_pd(q1, q3));
}
ANISO__INLINE aniso__vf aniso__vf_lookup(const float *table, aniso__vf i) { /* table[i], i integer-valued, >= 0 */
  return _mm256_i32gather_ps(table, _mm256_cvttps_epi32(i), 4);
}
ANISO__INLINE void aniso__vf_store_rgba8(unsigned char *o, aniso__vf r, aniso__vf g, aniso__vf b, aniso__vf a) {
  __m256i rg = _mm256_or_si256(_mm256_cvttps_epi32(r), _mm256_slli_epi32(_mm256_cvttps_epi32(g), 8));
  __m256i ba = _mm256_or_si256(_mm256_slli_epi32(_mm256_cvttps_epi32(b), 16),
                               _mm256_slli_epi32(_mm256_cvttps_epi32(a), 24));
  _mm256_storeu_si256((__m256i *)(void *)o, _mm256_or_si256(rg, ba));
}
ANISO__INLINE void aniso__vf_store_u16(unsigned short *o, aniso__vf a) { /* a in [0, 65535] */
  __m256i i = _mm256_cvttps_epi32(a), packed = _mm256_permute4x64_epi64(_mm256_packus_epi32(i, i), 0x08);
  _mm_storeu_si128((__m128i *)(void *)o, _mm256_castsi256_si128(packed));
}
typedef __m256i aniso__vi;
ANISO__INLINE aniso__vi aniso__vi_set1(int x) { return _mm256_set1_epi32(x); }
ANISO__INLINE void aniso__vi_store(int *o, aniso__vi a) { _mm256_storeu_si256((__m256i *)(void *)o, a); }
ANISO__INLINE aniso__vi aniso__vi_iota(void) { return _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7); }
ANISO__INLINE aniso__vi aniso__vi_add(aniso__vi a, aniso__vi b) { return _mm256_add_epi32(a, b); }
ANISO__INLINE aniso__vi aniso__vi_sub(aniso__vi a, aniso__vi b) { return _mm256_sub_epi32(a, b); }
ANISO__INLINE aniso__vi aniso__vi_and(aniso__vi a, aniso__vi b) { return _mm256_and_si256(a, b); }
ANISO__INLINE aniso__vi aniso__vi_mul(aniso__vi a, aniso__vi b) { return _mm256_mullo_epi32(a, b); }
ANISO__INLINE aniso__mf aniso__vi_gt(aniso__vi a, aniso__vi b) { return _mm256_castsi256_ps(_mm256_cmpgt_epi32(a, b)); }
ANISO__INLINE aniso__vi aniso__vi_select(aniso__mf m, aniso__vi a, aniso__vi b) {
  return _mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(b), _mm256_castsi256_ps(a), m));
}
ANISO__INLINE aniso__vi aniso__vf_int(aniso__vf a) { return _mm256_cvttps_epi32(a); }
ANISO__INLINE aniso__vf aniso__vi_float(aniso__vi a) { return _mm256_cvtepi32_ps(a); }
ANISO__INLINE float aniso__vf_total(aniso__vf a) {
  __m128 h = _mm_add_ps(_mm256_castps256_ps128(a), _mm256_extractf128_ps(a, 1));
  h = _mm_add_ps(h, _mm_movehl_ps(h, h));
  return _mm_cvtss_f32(_mm_add_ss(h, _mm_shuffle_ps(h, h, 0x55)));
}
ANISO__INLINE aniso__vf aniso__vf_load_quad(const float *p) { return _mm256_castps128_ps256(_mm_loadu_ps(p)); }
ANISO__INLINE aniso__vf aniso__vf_spread4(aniso__vf a, int r) {
  const __m256i each = _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1);
  return _mm256_permutevar8x32_ps(a, _mm256_add_epi32(each, _mm256_set1_epi32(2 * r)));
}
ANISO__INLINE aniso__v4 aniso__vf_fold4(aniso__vf a) {
  return _mm_add_ps(_mm256_castps256_ps128(a), _mm256_extractf128_ps(a, 1));
}
ANISO__INLINE aniso__vf aniso__vf_texels(const float *x, const int *at) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(x + at[0])), _mm_loadu_ps(x + at[1]), 1);
}
ANISO__INLINE aniso__vf aniso__vf_texels16(const unsigned short *x, const int *at) {
  __m128i t01 = _mm_unpacklo_epi64(_mm_loadl_epi64((const __m128i *)(const void *)(x + at[0])),
                                   _mm_loadl_epi64((const __m128i *)(const void *)(x + at[1])));
  return _mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(t01));
}
ANISO__INLINE void aniso__vf_texels4_16(const unsigned short *const *p, int pairs, aniso__vf *o) {
  __m128i t01, t23;
  aniso__rows16(p, pairs, &t01, &t23);
  o[0] = _mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(t01));
  o[1] = _mm256_cvtepi32_ps(_mm256_cvtepu16_epi32(t23));
}
#elif defined(ANISO__SSE2)
#define ANISO__VF 4
typedef __m128 aniso__vf;
typedef __m128 aniso__mf;
ANISO__INLINE aniso__vf aniso__vf_of_vd(aniso__vd lo, aniso__vd hi) { /* two double vectors rounded, lo first */
  return _mm_movelh_ps(_mm_cvtpd_ps(lo), _mm_cvtpd_ps(hi));
}
ANISO__INLINE aniso__vf aniso__vf_set1(float x) { return _mm_set1_ps(x); }
ANISO__INLINE aniso__vf aniso__vf_load(const float *p) { return _mm_loadu_ps(p); }
ANISO__INLINE void aniso__vf_store(float *o, aniso__vf a) { _mm_storeu_ps(o, a); }
ANISO__INLINE aniso__vf aniso__vf_add(aniso__vf a, aniso__vf b) { return _mm_add_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_sub(aniso__vf a, aniso__vf b) { return _mm_sub_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_mul(aniso__vf a, aniso__vf b) { return _mm_mul_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_div(aniso__vf a, aniso__vf b) { return _mm_div_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_madd(aniso__vf a, aniso__vf b, aniso__vf c) { return aniso__v4_madd(a, b, c); }
ANISO__INLINE aniso__vf aniso__vf_min(aniso__vf a, aniso__vf b) { return _mm_min_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_max(aniso__vf a, aniso__vf b) { return _mm_max_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_trunc(aniso__vf a) { return _mm_cvtepi32_ps(_mm_cvttps_epi32(a)); } /* |a| < 2^31 */
ANISO__INLINE aniso__vf aniso__vf_round(aniso__vf a) { return _mm_cvtepi32_ps(_mm_cvtps_epi32(a)); } /* |a| < 2^31 */
ANISO__INLINE aniso__vf aniso__vf_abs(aniso__vf a) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), a); }
ANISO__INLINE aniso__vf aniso__vf_greater(aniso__vf a, aniso__vf b) { return _mm_max_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_floor(aniso__vf a) { /* exact where |a| < 2^31, the only lanes used */
  aniso__vf t = aniso__vf_trunc(a);
  return _mm_sub_ps(t, _mm_and_ps(_mm_cmpgt_ps(t, a), _mm_set1_ps(1.0f)));
}
ANISO__INLINE aniso__mf aniso__vf_gt(aniso__vf a, aniso__vf b) { return _mm_cmpgt_ps(a, b); }
ANISO__INLINE aniso__mf aniso__vf_ge(aniso__vf a, aniso__vf b) { return _mm_cmpge_ps(a, b); }
ANISO__INLINE aniso__mf aniso__mf_and(aniso__mf a, aniso__mf b) { return _mm_and_ps(a, b); }
ANISO__INLINE aniso__mf aniso__mf_or(aniso__mf a, aniso__mf b) { return _mm_or_ps(a, b); }
ANISO__INLINE aniso__vf aniso__vf_select(aniso__mf m, aniso__vf a, aniso__vf b) {
  return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b));
}
ANISO__INLINE aniso__vf aniso__vf_keep(aniso__mf m, aniso__vf a) { return _mm_and_ps(m, a); }
ANISO__INLINE aniso__vf aniso__vf_clear(aniso__mf m, aniso__vf a) { return _mm_andnot_ps(m, a); }
ANISO__INLINE int aniso__mf_bits(aniso__mf m) { return _mm_movemask_ps(m); }
ANISO__INLINE void aniso__vf_store_int(int *o, aniso__vf a) {
  _mm_storeu_si128((__m128i *)(void *)o, _mm_cvttps_epi32(a));
}
ANISO__INLINE void aniso__vf_store4(float *o, aniso__vf a, aniso__vf b, aniso__vf c, aniso__vf d) {
  __m128d ab0 = _mm_castps_pd(_mm_unpacklo_ps(a, b)), ab1 = _mm_castps_pd(_mm_unpackhi_ps(a, b));
  __m128d cd0 = _mm_castps_pd(_mm_unpacklo_ps(c, d)), cd1 = _mm_castps_pd(_mm_unpackhi_ps(c, d));
  _mm_storeu_ps(o, _mm_castpd_ps(_mm_unpacklo_pd(ab0, cd0)));
  _mm_storeu_ps(o + 4, _mm_castpd_ps(_mm_unpackhi_pd(ab0, cd0)));
  _mm_storeu_ps(o + 8, _mm_castpd_ps(_mm_unpacklo_pd(ab1, cd1)));
  _mm_storeu_ps(o + 12, _mm_castpd_ps(_mm_unpackhi_pd(ab1, cd1)));
}
ANISO__INLINE aniso__vf aniso__vf_split(aniso__vf a, aniso__vf *e) { /* a > 0 normal: a = 2^e m, m in [1, 2) */
  __m128i bits = _mm_castps_si128(a);
  *e = _mm_cvtepi32_ps(_mm_sub_epi32(_mm_srli_epi32(bits, 23), _mm_set1_epi32(127)));
  return _mm_castsi128_ps(_mm_or_si128(_mm_and_si128(bits, _mm_set1_epi32(0x007fffff)), _mm_set1_epi32(0x3f800000)));
}
ANISO__INLINE aniso__vf aniso__vf_lookup16(const double *table, aniso__vf a) { /* table[a's mantissa bits 22-19] */
  uint32_t k[4];
  _mm_storeu_si128((__m128i *)(void *)k, _mm_srli_epi32(_mm_castps_si128(a), 19));
  return _mm_setr_ps((float)table[k[0] & 15], (float)table[k[1] & 15], (float)table[k[2] & 15],
                     (float)table[k[3] & 15]);
}
ANISO__INLINE aniso__vf aniso__vf_halved(aniso__vf a, aniso__vf n) { /* a 2^-n (n integer-valued; normal) */
  return _mm_castsi128_ps(_mm_sub_epi32(_mm_castps_si128(a), _mm_slli_epi32(_mm_cvttps_epi32(n), 23)));
}
ANISO__INLINE aniso__vf aniso__vf_sqrt(aniso__vf a) { return _mm_sqrt_ps(a); }
ANISO__INLINE void aniso__vf_load4(const float *p, aniso__vf *a, aniso__vf *b, aniso__vf *c, aniso__vf *d) {
  __m128 m0 = _mm_loadu_ps(p), m1 = _mm_loadu_ps(p + 4), m2 = _mm_loadu_ps(p + 8), m3 = _mm_loadu_ps(p + 12);
  __m128d q0 = _mm_castps_pd(_mm_unpacklo_ps(m0, m1)), q1 = _mm_castps_pd(_mm_unpackhi_ps(m0, m1));
  __m128d q2 = _mm_castps_pd(_mm_unpacklo_ps(m2, m3)), q3 = _mm_castps_pd(_mm_unpackhi_ps(m2, m3));
  *a = _mm_castpd_ps(_mm_unpacklo_pd(q0, q2));
  *b = _mm_castpd_ps(_mm_unpackhi_pd(q0, q2));
  *c = _mm_castpd_ps(_mm_unpacklo_pd(q1, q3));
  *d = _mm_castpd_ps(_mm_unpackhi_pd(q1, q3));
}
ANISO__INLINE aniso__vf aniso__vf_lookup(const float *table, aniso__vf i) { /* table[i], i integer-valued, >= 0 */
  int k[4];
  _mm_storeu_si128((__m128i *)(void *)k, _mm_cvttps_epi32(i));
  return _mm_setr_ps(table[k[0]], table[k[1]], table[k[2]], table[k[3]]);
}
ANISO__INLINE void aniso__vf_store_rgba8(unsigned char *o, aniso__vf r, aniso__vf g, aniso__vf b, aniso__vf a) {
  __m128i rg = _mm_or_si128(_mm_cvttps_epi32(r), _mm_slli_epi32(_mm_cvttps_epi32(g), 8));
  __m128i ba = _mm_or_si128(_mm_slli_epi32(_mm_cvttps_epi32(b), 16), _mm_slli_epi32(_mm_cvttps_epi32(a), 24));
  _mm_storeu_si128((__m128i *)(void *)o, _mm_or_si128(rg, ba));
}
ANISO__INLINE void aniso__vf_store_u16(unsigned short *o, aniso__vf a) { /* a in [0, 65535]: signed packs, 2^15 off */
  __m128i i = _mm_sub_epi32(_mm_cvttps_epi32(a), _mm_set1_epi32(32768));
  _mm_storel_epi64((__m128i *)(void *)o, _mm_xor_si128(_mm_packs_epi32(i, i), _mm_set1_epi16(-32768)));
}
typedef __m128i aniso__vi;
ANISO__INLINE aniso__vi aniso__vi_set1(int x) { return _mm_set1_epi32(x); }
ANISO__INLINE void aniso__vi_store(int *o, aniso__vi a) { _mm_storeu_si128((__m128i *)(void *)o, a); }
ANISO__INLINE aniso__vi aniso__vi_iota(void) { return _mm_setr_epi32(0, 1, 2, 3); }
ANISO__INLINE aniso__vi aniso__vi_add(aniso__vi a, aniso__vi b) { return _mm_add_epi32(a, b); }
ANISO__INLINE aniso__vi aniso__vi_sub(aniso__vi a, aniso__vi b) { return _mm_sub_epi32(a, b); }
ANISO__INLINE aniso__vi aniso__vi_and(aniso__vi a, aniso__vi b) { return _mm_and_si128(a, b); }
ANISO__INLINE aniso__vi aniso__vi_mul(aniso__vi a, aniso__vi b) { /* the low 32 bits: lanes 0, 2 then 1, 3 */
  __m128i even = _mm_mul_epu32(a, b), odd = _mm_mul_epu32(_mm_srli_epi64(a, 32), _mm_srli_epi64(b, 32));
  return _mm_unpacklo_epi32(_mm_shuffle_epi32(even, 0x08), _mm_shuffle_epi32(odd, 0x08));
}
ANISO__INLINE aniso__mf aniso__vi_gt(aniso__vi a, aniso__vi b) { return _mm_castsi128_ps(_mm_cmpgt_epi32(a, b)); }
ANISO__INLINE aniso__vi aniso__vi_select(aniso__mf m, aniso__vi a, aniso__vi b) {
  return _mm_castps_si128(aniso__vf_select(m, _mm_castsi128_ps(a), _mm_castsi128_ps(b)));
}
ANISO__INLINE aniso__vi aniso__vf_int(aniso__vf a) { return _mm_cvttps_epi32(a); }
ANISO__INLINE aniso__vf aniso__vi_float(aniso__vi a) { return _mm_cvtepi32_ps(a); }
ANISO__INLINE float aniso__vf_total(aniso__vf a) {
  __m128 h = _mm_add_ps(a, _mm_movehl_ps(a, a));
  return _mm_cvtss_f32(_mm_add_ss(h, _mm_shuffle_ps(h, h, 0x55)));
}
ANISO__INLINE aniso__vf aniso__vf_load_quad(const float *p) { return _mm_loadu_ps(p); }
ANISO__INLINE aniso__vf aniso__vf_spread4(aniso__vf a, int r) { /* lane r everywhere (r a constant at each call) */
  __m128i bits = _mm_castps_si128(a); /* pshufd leaves a's register as it was (shufps overwrites it: a copy first) */
  switch (r) {
  case 0: return _mm_castsi128_ps(_mm_shuffle_epi32(bits, 0x00));
  case 1: return _mm_castsi128_ps(_mm_shuffle_epi32(bits, 0x55));
  case 2: return _mm_castsi128_ps(_mm_shuffle_epi32(bits, 0xaa));
  default: return _mm_castsi128_ps(_mm_shuffle_epi32(bits, 0xff));
  }
}
ANISO__INLINE aniso__v4 aniso__vf_fold4(aniso__vf a) { return a; }
ANISO__INLINE aniso__vf aniso__vf_texels(const float *x, const int *at) { return _mm_loadu_ps(x + at[0]); }
ANISO__INLINE aniso__vf aniso__vf_widen16(__m128i a, int high) { /* four of a's 16-bit lanes, to float */
  const __m128i zero = _mm_setzero_si128();
  return _mm_cvtepi32_ps(high ? _mm_unpackhi_epi16(a, zero) : _mm_unpacklo_epi16(a, zero));
}
ANISO__INLINE aniso__vf aniso__vf_texels16(const unsigned short *x, const int *at) {
  return aniso__vf_widen16(_mm_loadl_epi64((const __m128i *)(const void *)(x + at[0])), 0);
}
ANISO__INLINE void aniso__vf_texels4_16(const unsigned short *const *p, int pairs, aniso__vf *o) {
  __m128i t01, t23;
  if (!pairs) { /* a vector a texel: widened from its own load, not paired first */
    o[0] = aniso__vf_widen16(_mm_loadl_epi64((const __m128i *)(const void *)p[0]), 0);
    o[1] = aniso__vf_widen16(_mm_loadl_epi64((const __m128i *)(const void *)p[1]), 0);
    o[2] = aniso__vf_widen16(_mm_loadl_epi64((const __m128i *)(const void *)p[2]), 0);
    o[3] = aniso__vf_widen16(_mm_loadl_epi64((const __m128i *)(const void *)p[3]), 0);
    return;
  }
  aniso__rows16(p, pairs, &t01, &t23);
  o[0] = aniso__vf_widen16(t01, 0);
  o[1] = aniso__vf_widen16(t01, 1);
  o[2] = aniso__vf_widen16(t23, 0);
  o[3] = aniso__vf_widen16(t23, 1);
}
#elif defined(ANISO__NEON)
#define ANISO__VF 4
typedef float32x4_t aniso__vf;
typedef uint32x4_t aniso__mf;
ANISO__INLINE aniso__vf aniso__vf_of_vd(aniso__vd lo, aniso__vd hi) { /* two double vectors rounded, lo first */
  return vcombine_f32(vcvt_f32_f64(lo), vcvt_f32_f64(hi));
}
ANISO__INLINE aniso__vf aniso__vf_set1(float x) { return vdupq_n_f32(x); }
ANISO__INLINE aniso__vf aniso__vf_load(const float *p) { return vld1q_f32(p); }
ANISO__INLINE void aniso__vf_store(float *o, aniso__vf a) { vst1q_f32(o, a); }
ANISO__INLINE aniso__vf aniso__vf_add(aniso__vf a, aniso__vf b) { return vaddq_f32(a, b); }
ANISO__INLINE aniso__vf aniso__vf_sub(aniso__vf a, aniso__vf b) { return vsubq_f32(a, b); }
ANISO__INLINE aniso__vf aniso__vf_mul(aniso__vf a, aniso__vf b) { return vmulq_f32(a, b); }
ANISO__INLINE aniso__vf aniso__vf_div(aniso__vf a, aniso__vf b) { return vdivq_f32(a, b); }
#if defined(ANISO__FMA)
ANISO__INLINE aniso__vf aniso__vf_madd(aniso__vf a, aniso__vf b, aniso__vf c) { return vfmaq_f32(c, a, b); }
#else
ANISO__INLINE aniso__vf aniso__vf_madd(aniso__vf a, aniso__vf b, aniso__vf c) { return vaddq_f32(vmulq_f32(a, b), c); }
#endif
ANISO__INLINE aniso__vf aniso__vf_min(aniso__vf a, aniso__vf b) { return vminq_f32(a, b); }
ANISO__INLINE aniso__vf aniso__vf_max(aniso__vf a, aniso__vf b) { return vmaxq_f32(a, b); }
ANISO__INLINE aniso__vf aniso__vf_floor(aniso__vf a) { return vrndmq_f32(a); }
ANISO__INLINE aniso__vf aniso__vf_trunc(aniso__vf a) { return vrndq_f32(a); }
ANISO__INLINE aniso__vf aniso__vf_round(aniso__vf a) { return vrndnq_f32(a); }
ANISO__INLINE aniso__vf aniso__vf_abs(aniso__vf a) { return vabsq_f32(a); }
ANISO__INLINE aniso__vf aniso__vf_greater(aniso__vf a, aniso__vf b) { return vbslq_f32(vcgtq_f32(a, b), a, b); }
ANISO__INLINE aniso__mf aniso__vf_gt(aniso__vf a, aniso__vf b) { return vcgtq_f32(a, b); }
ANISO__INLINE aniso__mf aniso__vf_ge(aniso__vf a, aniso__vf b) { return vcgeq_f32(a, b); }
ANISO__INLINE aniso__mf aniso__mf_and(aniso__mf a, aniso__mf b) { return vandq_u32(a, b); }
ANISO__INLINE aniso__vf aniso__vf_select(aniso__mf m, aniso__vf a, aniso__vf b) { return vbslq_f32(m, a, b); }
ANISO__INLINE aniso__vf aniso__vf_keep(aniso__mf m, aniso__vf a) {
  return vreinterpretq_f32_u32(vandq_u32(m, vreinterpretq_u32_f32(a)));
}
ANISO__INLINE aniso__vf aniso__vf_clear(aniso__mf m, aniso__vf a) {
  return vreinterpretq_f32_u32(vbicq_u32(vreinterpretq_u32_f32(a), m));
}
ANISO__INLINE int aniso__mf_bits(aniso__mf m) {
  static const uint32_t bit[4] = {1u, 2u, 4u, 8u};
  return (int)vaddvq_u32(vandq_u32(m, vld1q_u32(bit)));
}
ANISO__INLINE void aniso__vf_store_int(int *o, aniso__vf a) { vst1q_s32(o, vcvtq_s32_f32(a)); }
ANISO__INLINE void aniso__vf_store4(float *o, aniso__vf a, aniso__vf b, aniso__vf c, aniso__vf d) {
  float32x4x4_t q;
  q.val[0] = a;
  q.val[1] = b;
  q.val[2] = c;
  q.val[3] = d;
  vst4q_f32(o, q);
}
ANISO__INLINE aniso__mf aniso__mf_or(aniso__mf a, aniso__mf b) { return vorrq_u32(a, b); }
ANISO__INLINE aniso__vf aniso__vf_split(aniso__vf a, aniso__vf *e) { /* a > 0 normal: a = 2^e m, m in [1, 2) */
  uint32x4_t bits = vreinterpretq_u32_f32(a);
  *e = vcvtq_f32_s32(vsubq_s32(vreinterpretq_s32_u32(vshrq_n_u32(bits, 23)), vdupq_n_s32(127)));
  return vreinterpretq_f32_u32(vorrq_u32(vandq_u32(bits, vdupq_n_u32(0x007fffffu)), vdupq_n_u32(0x3f800000u)));
}
ANISO__INLINE aniso__vf aniso__vf_lookup16(const double *table, aniso__vf a) { /* table[a's mantissa bits 22-19] */
  uint32x4_t k = vandq_u32(vshrq_n_u32(vreinterpretq_u32_f32(a), 19), vdupq_n_u32(15u));
  aniso__vf r = vdupq_n_f32((float)table[vgetq_lane_u32(k, 0)]);
  r = vsetq_lane_f32((float)table[vgetq_lane_u32(k, 1)], r, 1);
  r = vsetq_lane_f32((float)table[vgetq_lane_u32(k, 2)], r, 2);
  return vsetq_lane_f32((float)table[vgetq_lane_u32(k, 3)], r, 3);
}
ANISO__INLINE aniso__vf aniso__vf_halved(aniso__vf a, aniso__vf n) { /* a 2^-n (n integer-valued; normal) */
  return vreinterpretq_f32_s32(vsubq_s32(vreinterpretq_s32_f32(a), vshlq_n_s32(vcvtq_s32_f32(n), 23)));
}
ANISO__INLINE aniso__vf aniso__vf_sqrt(aniso__vf a) { return vsqrtq_f32(a); }
ANISO__INLINE void aniso__vf_load4(const float *p, aniso__vf *a, aniso__vf *b, aniso__vf *c, aniso__vf *d) {
  float32x4x4_t q = vld4q_f32(p);
  *a = q.val[0];
  *b = q.val[1];
  *c = q.val[2];
  *d = q.val[3];
}
ANISO__INLINE aniso__vf aniso__vf_lookup(const float *table, aniso__vf i) { /* table[i], i integer-valued, >= 0 */
  int32x4_t k = vcvtq_s32_f32(i);
  aniso__vf r = vdupq_n_f32(table[vgetq_lane_s32(k, 0)]);
  r = vsetq_lane_f32(table[vgetq_lane_s32(k, 1)], r, 1);
  r = vsetq_lane_f32(table[vgetq_lane_s32(k, 2)], r, 2);
  return vsetq_lane_f32(table[vgetq_lane_s32(k, 3)], r, 3);
}
ANISO__INLINE void aniso__vf_store_rgba8(unsigned char *o, aniso__vf r, aniso__vf g, aniso__vf b, aniso__vf a) {
  uint8x8_t rg = vmovn_u16(vcombine_u16(vmovn_u32(vcvtq_u32_f32(r)), vmovn_u32(vcvtq_u32_f32(g))));
  uint8x8_t ba = vmovn_u16(vcombine_u16(vmovn_u32(vcvtq_u32_f32(b)), vmovn_u32(vcvtq_u32_f32(a))));
  uint8x8x2_t rb_ga = vzip_u8(rg, ba), px = vzip_u8(rb_ga.val[0], rb_ga.val[1]); /* r b r b .., g a g a .. */
  vst1q_u8(o, vcombine_u8(px.val[0], px.val[1]));
}
ANISO__INLINE void aniso__vf_store_u16(unsigned short *o, aniso__vf a) { vst1_u16(o, vmovn_u32(vcvtq_u32_f32(a))); }
typedef int32x4_t aniso__vi;
ANISO__INLINE aniso__vi aniso__vi_set1(int x) { return vdupq_n_s32(x); }
ANISO__INLINE void aniso__vi_store(int *o, aniso__vi a) { vst1q_s32(o, a); }
ANISO__INLINE aniso__vi aniso__vi_iota(void) {
  static const int32_t iota[4] = {0, 1, 2, 3};
  return vld1q_s32(iota);
}
ANISO__INLINE aniso__vi aniso__vi_add(aniso__vi a, aniso__vi b) { return vaddq_s32(a, b); }
ANISO__INLINE aniso__vi aniso__vi_sub(aniso__vi a, aniso__vi b) { return vsubq_s32(a, b); }
ANISO__INLINE aniso__vi aniso__vi_and(aniso__vi a, aniso__vi b) { return vandq_s32(a, b); }
ANISO__INLINE aniso__vi aniso__vi_mul(aniso__vi a, aniso__vi b) { return vmulq_s32(a, b); }
ANISO__INLINE aniso__mf aniso__vi_gt(aniso__vi a, aniso__vi b) { return vcgtq_s32(a, b); }
ANISO__INLINE aniso__vi aniso__vi_select(aniso__mf m, aniso__vi a, aniso__vi b) { return vbslq_s32(m, a, b); }
ANISO__INLINE aniso__vi aniso__vf_int(aniso__vf a) { return vcvtq_s32_f32(a); }
ANISO__INLINE aniso__vf aniso__vi_float(aniso__vi a) { return vcvtq_f32_s32(a); }
ANISO__INLINE float aniso__vf_total(aniso__vf a) { return vaddvq_f32(a); }
ANISO__INLINE aniso__vf aniso__vf_load_quad(const float *p) { return vld1q_f32(p); }
ANISO__INLINE aniso__vf aniso__vf_spread4(aniso__vf a, int r) { /* lane r everywhere (r a constant at each call) */
  switch (r) {
  case 0: return vdupq_laneq_f32(a, 0);
  case 1: return vdupq_laneq_f32(a, 1);
  case 2: return vdupq_laneq_f32(a, 2);
  default: return vdupq_laneq_f32(a, 3);
  }
}
ANISO__INLINE aniso__v4 aniso__vf_fold4(aniso__vf a) { return a; }
ANISO__INLINE aniso__vf aniso__vf_texels(const float *x, const int *at) { return vld1q_f32(x + at[0]); }
ANISO__INLINE aniso__vf aniso__vf_texels16(const unsigned short *x, const int *at) {
  return vcvtq_f32_u32(vmovl_u16(vld1_u16(x + at[0])));
}
ANISO__INLINE void aniso__vf_texels4_16(const unsigned short *const *p, int pairs, aniso__vf *o) {
  uint16x8_t t01, t23;
  if (pairs) {
    t01 = vld1q_u16(p[0]);
    t23 = vld1q_u16(p[2]);
  } else {
    t01 = vcombine_u16(vld1_u16(p[0]), vld1_u16(p[1]));
    t23 = vcombine_u16(vld1_u16(p[2]), vld1_u16(p[3]));
  }
  o[0] = vcvtq_f32_u32(vmovl_u16(vget_low_u16(t01)));
  o[1] = vcvtq_f32_u32(vmovl_u16(vget_high_u16(t01)));
  o[2] = vcvtq_f32_u32(vmovl_u16(vget_low_u16(t23)));
  o[3] = vcvtq_f32_u32(vmovl_u16(vget_high_u16(t23)));
}
#endif

/* The lane wrap and reduction: SIMD builds only. */
#if defined(ANISO__SIMD)
/* The lane wrap, one body for double lanes (aniso__vd_wrap2) and float lanes (aniso__vf_wrap2):
   integer-valued lanes x and x + 1 onto 0..n-1 as aniso__wrap_index puts them (exact while
   |x| < 2^30 in double, 2^24 in float; inv: 1 / n). Where x is known to lie in [-1, 2n] (a
   coordinate reduced to its period: reduced) repeat and mirror need no quotient. Clamp and
   border clamp; *off0, *off1: the border's lanes of x, of x + 1, off the axis (none otherwise). */
#define ANISO__DEFINE_WRAP2(P, V, Q, M)                                                                               \
  ANISO__INLINE void aniso__##P##_wrap2(V x, V n, V inv, aniso_wrap mode, int reduced, V *x0, V *x1, M *off0,   \
                                        M *off1) {                                                             \
    const V zero = aniso__##P##_set1(0), one = aniso__##P##_set1(1), last = aniso__##P##_sub(n, one);          \
    V next = aniso__##P##_add(x, one);                                                                         \
    *off0 = *off1 = aniso__##P##_gt(zero, zero);                                                               \
    if (mode == ANISO_WRAP_REPEAT || mode == ANISO_WRAP_MIRROR) {                                              \
      int mirror = mode == ANISO_WRAP_MIRROR;                                                                  \
      V period = mirror ? aniso__##P##_add(n, n) : n, end = aniso__##P##_sub(period, one), m = x, m1;          \
      if (!reduced) { /* m = x - q period, exact: integers */                                                  \
        V q = aniso__##P##_mul(x, mirror ? aniso__##P##_mul(inv, aniso__##P##_set1(0.5)) : inv);               \
        m = aniso__##P##_sub(x, aniso__##P##_mul(aniso__##P##_floor(q), period));                              \
      }                                                                                                        \
      m = aniso__##P##_add(m, aniso__##P##_keep(aniso__##P##_gt(zero, m), period)); /* q's rounding */        \
      m = aniso__##P##_sub(m, aniso__##P##_keep(aniso__##P##_ge(m, period), period));                          \
      m1 = aniso__##P##_clear(aniso__##P##_ge(m, end), aniso__##P##_add(m, one));                              \
      if (mirror) { /* the second half of the period runs back */                                              \
        m = aniso__##P##_select(aniso__##P##_ge(m, n), aniso__##P##_sub(end, m), m);                           \
        m1 = aniso__##P##_select(aniso__##P##_ge(m1, n), aniso__##P##_sub(end, m1), m1);                       \
      }                                                                                                        \
      *x0 = m;                                                                                                 \
      *x1 = m1;                                                                                                \
      return;                                                                                                  \
    }                                                                                                          \
    *x0 = aniso__##P##_min(aniso__##P##_max(x, zero), last);                                                   \
    *x1 = aniso__##P##_min(aniso__##P##_max(next, zero), last);                                                \
    if (mode != ANISO_WRAP_BORDER) return;                                                                     \
    *off0 = aniso__##Q##_or(aniso__##P##_gt(zero, x), aniso__##P##_gt(x, last));                               \
    *off1 = aniso__##Q##_or(aniso__##P##_gt(zero, next), aniso__##P##_gt(next, last));                         \
  }
ANISO__DEFINE_WRAP2(vd, aniso__vd, md, aniso__md)
ANISO__DEFINE_WRAP2(vf, aniso__vf, mf, aniso__mf)

/* A coordinate reduced to its period in double lanes, as aniso__texel_centre reduces it:
   repeat's 1, mirror's 2 (forwards, then back); clamp and border as it is. */
ANISO__INLINE aniso__vd aniso__vd_period(aniso__vd x, aniso_wrap mode) {
  if (mode == ANISO_WRAP_MIRROR)
    return aniso__vd_sub(x, aniso__vd_mul(aniso__vd_set1(2.0), aniso__vd_floor(aniso__vd_mul(aniso__vd_set1(0.5), x))));
  return mode == ANISO_WRAP_REPEAT ? aniso__vd_sub(x, aniso__vd_floor(x)) : x;
}

#if defined(ANISO__AVX512) || defined(ANISO__AVX2)
/* AVX-512 and AVX2 only: the piece of the sRGB encoder's table (ANISO__SRGB_PIECES from 2^-8) that holds x > 0, clamped
   to the first and last: a quarter octave on AVX-512 (the exponent and top two mantissa bits, less 2^-8's), an octave
   on AVX2 (the exponent); and a table's entry at it, the table held in registers (no gather). */
#undef ANISO__SRGB_PIECES
#if defined(ANISO__AVX512)
#define ANISO__SRGB_PIECES 32
ANISO__INLINE aniso__vi aniso__vf_srgb_piece(aniso__vf x) {
  __m512i q = _mm512_sub_epi32(_mm512_srli_epi32(_mm512_castps_si512(x), 21), _mm512_set1_epi32(119 << 2));
  return _mm512_min_epi32(_mm512_max_epi32(q, _mm512_setzero_si512()), _mm512_set1_epi32(31));
}
ANISO__INLINE aniso__vf aniso__vf_piece_entry(const float *table, aniso__vi i) {
  return _mm512_permutex2var_ps(_mm512_loadu_ps(table), i, _mm512_loadu_ps(table + 16));
}
#else
#define ANISO__SRGB_PIECES 8
ANISO__INLINE aniso__vi aniso__vf_srgb_piece(aniso__vf x) {
  __m256i q = _mm256_sub_epi32(_mm256_srli_epi32(_mm256_castps_si256(x), 23), _mm256_set1_epi32(119));
  return _mm256_min_epi32(_mm256_max_epi32(q, _mm256_setzero_si256()), _mm256_set1_epi32(7));
}
ANISO__INLINE aniso__vf aniso__vf_piece_entry(const float *table, aniso__vi i) {
  return _mm256_permutevar8x32_ps(_mm256_loadu_ps(table), i);
}
#endif
#endif

#endif

/* ---- the cache's kernels in lanes (SIMD builds' aniso__span_f and aniso__span_d) ------------- */
#if defined(ANISO__SIMD)

/* Line l at columns j, j + 1, ... of a group, and those columns, as the precision's lanes: in double (the
   kernels' Dn), for the float kernels rounded as aniso__line_at_f's value is. */
ANISO__INLINE aniso__vd aniso__line_group_d(const aniso__line_d *l, int j) {
  aniso__vd at = aniso__vd_add(aniso__vd_iota(), aniso__vd_set1((double)j));
  return aniso__vd_add(aniso__vd_set1(l->at0), aniso__vd_mul(aniso__vd_set1(l->step), at));
}
ANISO__INLINE aniso__vf aniso__line_group_f(const aniso__line_d *l, int j) {
  return aniso__vf_of_vd(aniso__line_group_d(l, j), aniso__line_group_d(l, j + ANISO__VD));
}
ANISO__INLINE aniso__vd aniso__columns_group_d(int j) {
  return aniso__vd_add(aniso__vd_iota(), aniso__vd_set1((double)j));
}
ANISO__INLINE aniso__vf aniso__columns_group_f(int j) {
  return aniso__vi_float(aniso__vi_add(aniso__vi_iota(), aniso__vi_set1(j)));
}

/* ANISO__DEFINE_KERNELS's kernels for one precision T on its lanes V (vf or vd, masks M, LANES wide): the same
   operations in the same order, so the same values bit for bit (unless the compiler contracts a * b + c), whole
   groups at a time, so that no build depends on the compiler vectorizing the scalar loops (gcc's -O2 does not);
   ANISO_CACHE_ELLIPSE's copy and the pixels past the last whole group by the scalar kernels. Each method's
   kernel returns how many pixels it wrote. */
#define ANISO__DEFINE_LANE_KERNELS(T, E, SUF, V, M, LANES, TMAX)                                                       \
  ANISO__INLINE void aniso__lane_store_##SUF(E *o, aniso__##V dn, aniso__##V A, aniso__##V B, aniso__##V C,            \
                                            aniso__##V F) {                                                            \
    const aniso__##V zero = aniso__##V##_set1((T)0);                                                                   \
    aniso__##M ok = aniso__##M##_and(aniso__##V##_gt(dn, zero), aniso__##V##_gt(F, zero));                             \
    ok = aniso__##M##_and(ok, aniso__##V##_gt(aniso__##V##_set1(TMAX), aniso__##V##_add(aniso__##V##_add(A, C), F)));  \
    aniso__##V##_store4((T *)(void *)o, aniso__##V##_keep(ok, A), aniso__##V##_keep(ok, B), aniso__##V##_keep(ok, C),  \
                        aniso__##V##_keep(ok, F));                                                                     \
  }                                                                                                                    \
  ANISO__INLINE void aniso__lane_from_derivatives_##SUF(E *o, aniso__##V dn, aniso__##V ux, aniso__##V vx,             \
                                                       aniso__##V uy, aniso__##V vy, aniso__##V q) {                   \
    aniso__##V A = aniso__##V##_add(aniso__##V##_mul(vx, vx), aniso__##V##_mul(vy, vy));                               \
    aniso__##V B = aniso__##V##_add(aniso__##V##_mul(ux, vx), aniso__##V##_mul(uy, vy));                               \
    aniso__##V C = aniso__##V##_add(aniso__##V##_mul(ux, ux), aniso__##V##_mul(uy, uy));                               \
    aniso__lane_store_##SUF(o, dn, A, aniso__##V##_mul(aniso__##V##_set1((T)-2), B), C, aniso__##V##_mul(q, q));       \
  }                                                                                                                    \
  ANISO__INLINE void aniso__lane_from_numerators_##SUF(E *o, aniso__##V dn, aniso__##V n1, aniso__##V n2,              \
                                                      aniso__##V n3, aniso__##V n4, aniso__##V det) {                  \
    aniso__##V t = aniso__##V##_div(aniso__##V##_set1((T)1), dn), t2 = aniso__##V##_mul(t, t);                         \
    aniso__lane_from_derivatives_##SUF(o, dn, aniso__##V##_mul(n1, t2), aniso__##V##_mul(n2, t2),                      \
                                       aniso__##V##_mul(n3, t2), aniso__##V##_mul(n4, t2),                             \
                                       aniso__##V##_mul(aniso__##V##_mul(det, t2), t));                                \
  }                                                                                                                    \
  static int aniso__lane_classic_##SUF(const aniso__row_##SUF *r, int col, int n, E *out) {                            \
    const T *m = r->classic;                                                                                           \
    const aniso__##V a = aniso__##V##_set1(m[0]), b = aniso__##V##_set1(m[1]), d = aniso__##V##_set1(m[3]);            \
    const aniso__##V e = aniso__##V##_set1(m[4]), g = aniso__##V##_set1(m[6]), h = aniso__##V##_set1(m[7]);            \
    const aniso__##V det = aniso__##V##_set1(r->classic_det);                                                          \
    int j;                                                                                                             \
    for (j = 0; j + LANES <= n; j += LANES) {                                                                          \
      aniso__##V dn = aniso__line_group_##SUF(&r->dm, col + j);                                                        \
      aniso__##V u = aniso__##V##_div(aniso__line_group_##SUF(&r->nu, col + j), dn);                                   \
      aniso__##V v = aniso__##V##_div(aniso__line_group_##SUF(&r->nv, col + j), dn);                                   \
      aniso__lane_from_derivatives_##SUF(                                                                              \
          out + j, dn, aniso__##V##_div(aniso__##V##_sub(a, aniso__##V##_mul(g, u)), dn),                              \
          aniso__##V##_div(aniso__##V##_sub(d, aniso__##V##_mul(g, v)), dn),                                           \
          aniso__##V##_div(aniso__##V##_sub(b, aniso__##V##_mul(h, u)), dn),                                           \
          aniso__##V##_div(aniso__##V##_sub(e, aniso__##V##_mul(h, v)), dn),                                           \
          aniso__##V##_div(det, aniso__##V##_mul(aniso__##V##_mul(dn, dn), dn)));                                      \
    }                                                                                                                  \
    return j;                                                                                                          \
  }                                                                                                                    \
  static int aniso__lane_accelerated_##SUF(const aniso__row_##SUF *r, int col, int n, E *out) {                        \
    const aniso__##V n1 = aniso__##V##_set1(r->n1), n2 = aniso__##V##_set1(r->n2), det = aniso__##V##_set1(r->det);    \
    const aniso__##V n3_0 = aniso__##V##_set1(r->n3_0), n3_x = aniso__##V##_set1(r->n3_x);                             \
    const aniso__##V n4_0 = aniso__##V##_set1(r->n4_0), n4_x = aniso__##V##_set1(r->n4_x);                             \
    int j;                                                                                                             \
    for (j = 0; j + LANES <= n; j += LANES) {                                                                          \
      aniso__##V x = aniso__columns_group_##SUF(col + j);                                                              \
      aniso__lane_from_numerators_##SUF(out + j, aniso__line_group_##SUF(&r->dn, col + j), n1, n2,                     \
                                        aniso__##V##_add(n3_0, aniso__##V##_mul(n3_x, x)),                             \
                                        aniso__##V##_add(n4_0, aniso__##V##_mul(n4_x, x)), det);                       \
    }                                                                                                                  \
    return j;                                                                                                          \
  }                                                                                                                    \
  static int aniso__lane_numerators_##SUF(const aniso_cache *c, const aniso__row_##SUF *r, int row, int col, int n,    \
                                         E *out) {                                                                     \
    const T *rows = (const T *)c->memory, *cols = rows + 2 * c->h;                                                     \
    const T *n3 = cols + col, *n4 = cols + c->w + col;                                                                 \
    const T *dn = aniso__kept[c->method][2] ? cols + 2 * c->w + (size_t)row * (size_t)c->w + col : NULL;               \
    const aniso__##V n1 = aniso__##V##_set1(rows[row]), n2 = aniso__##V##_set1(rows[c->h + row]);                      \
    const aniso__##V det = aniso__##V##_set1(r->det);                                                                  \
    int j;                                                                                                             \
    for (j = 0; j + LANES <= n; j += LANES) /* method 3 with Dn cached per pixel */                                    \
      aniso__lane_from_numerators_##SUF(out + j,                                                                       \
                                        dn ? aniso__##V##_load(dn + j) : aniso__line_group_##SUF(&r->dn, col + j),     \
                                        n1, n2, aniso__##V##_load(n3 + j), aniso__##V##_load(n4 + j), det);            \
    return j;                                                                                                          \
  }                                                                                                                    \
  static int aniso__lane_separable_##SUF(const aniso_cache *c, const aniso__row_##SUF *r, int row, int col, int n,     \
                                        E *out) {                                                                      \
    const T *rows = (const T *)c->memory, *cols = rows + 3 * c->h;                                                     \
    const T *cA = cols + col, *cB = cols + c->w + col, *cC = cols + 2 * c->w + col;                                    \
    const aniso__##V rA = aniso__##V##_set1(rows[row]), rB = aniso__##V##_set1(rows[c->h + row]);                      \
    const aniso__##V rC = aniso__##V##_set1(rows[2 * c->h + row]), det = aniso__##V##_set1(r->det);                    \
    const aniso__##V one = aniso__##V##_set1((T)1);                                                                    \
    int j;                                                                                                             \
    for (j = 0; j + LANES <= n; j += LANES) {                                                                          \
      aniso__##V dn = aniso__line_group_##SUF(&r->dn, col + j), t = aniso__##V##_div(one, dn);                         \
      aniso__##V t2 = aniso__##V##_mul(t, t), t4 = aniso__##V##_mul(t2, t2);                                           \
      aniso__##V q = aniso__##V##_mul(aniso__##V##_mul(det, t2), t);                                                   \
      aniso__lane_store_##SUF(out + j, dn, aniso__##V##_mul(aniso__##V##_add(rA, aniso__##V##_load(cA + j)), t4),      \
                              aniso__##V##_mul(aniso__##V##_add(rB, aniso__##V##_load(cB + j)), t4),                   \
                              aniso__##V##_mul(aniso__##V##_add(rC, aniso__##V##_load(cC + j)), t4),                   \
                              aniso__##V##_mul(q, q));                                                                 \
    }                                                                                                                  \
    return j;                                                                                                          \
  }                                                                                                                    \
  static void aniso__span_##SUF(const aniso_cache *c, int row, int col, int n, E *out) {                               \
    aniso__row_##SUF r;                                                                                                \
    int done = 0;                                                                                                      \
    ANISO_ASSERT(row >= 0 && row < c->h && col >= 0 && n >= 0 && col <= c->w - n);                                     \
    if (c->method != ANISO_CACHE_ELLIPSE) {                                                                            \
      aniso__row_of_##SUF(c, row, c->method == ANISO_CLASSIC, &r);                                                     \
      switch (c->method) {                                                                                             \
        case ANISO_CLASSIC: done = aniso__lane_classic_##SUF(&r, col, n, out); break;                                  \
        case ANISO_ACCELERATED: done = aniso__lane_accelerated_##SUF(&r, col, n, out); break;                          \
        case ANISO_CACHE_NUMERATORS:                                                                                   \
        case ANISO_CACHE_NUMERATORS_DENOMINATORS: done = aniso__lane_numerators_##SUF(c, &r, row, col, n, out); break; \
        default: done = aniso__lane_separable_##SUF(c, &r, row, col, n, out); break;                                   \
      }                                                                                                                \
    }                                                                                                                  \
    if (done < n) aniso__span_scalar_##SUF(c, row, col + done, n - done, out + done);                                  \
  }

ANISO__DEFINE_LANE_KERNELS(float, aniso_ellipse, f, vf, mf, ANISO__VF, FLT_MAX)
ANISO__DEFINE_LANE_KERNELS(double, aniso_ellipse_d, d, vd, md, ANISO__VD, DBL_MAX)
#endif

/* ---- texture and pyramid --------------------------------------------------------------------- */
#if !defined(ANISO__PASS) /* once: textures are the same for every instruction set */

#define ANISO__EWA_TABLE 256     /* Gaussian weights over Q in [0, 1), one more (0) beyond */
#define ANISO__EWA_ALPHA 2.0     /* weight exp(-alpha r^2), r = 1 at the ellipse's edge */
#define ANISO__TABLE_FLOATS (ANISO__EWA_TABLE + 1 + 256)
#define ANISO__UNORM16 65535.0   /* a 16-bit stored value v means v / 65535 */

/* Each side halves, rounded down, and stops at 1. */
ANISO__PRIVATE int aniso__half(int n) { return n > 1 ? n / 2 : 1; }

/* The pyramid builder left out (ANISO_NO_PYRAMID at the top): a texture keeps the levels it is given. */
#if defined(ANISO_NO_PYRAMID)
#define ANISO__NO_PYRAMID 1
#else
#define ANISO__NO_PYRAMID 0
#endif

/* Texels over the first `levels` levels of a w x h pyramid; 0 when the size is out of range. */
ANISO__PRIVATE size_t aniso__pyramid_texels(int w, int h, int levels) {
  size_t total = 0;
  if (!aniso__size_ok(w, h)) return 0;
  for (;;) {
    total += (size_t)w * (size_t)h;
    if ((w == 1 && h == 1) || --levels == 0) break;
    w = aniso__half(w);
    h = aniso__half(h);
  }
  return total;
}

ANISO__PRIVATE int aniso__storage_ok(aniso_storage storage) {
  return (unsigned)storage <= (unsigned)ANISO_STORAGE_RGB565; /* compared as unsigned: short enums */
}
ANISO__PRIVATE size_t aniso__texel_bytes(aniso_storage storage) {
  return storage == ANISO_STORAGE_RGBA16 ? 4 * sizeof(unsigned short) : storage == ANISO_STORAGE_RGBA8 ? 4
         : storage == ANISO_STORAGE_RGB565 ? sizeof(unsigned short) : 4 * sizeof(float);
}
/* The decode tables of the packed storages: RGBA8's colour (alpha is b * 257), RGB565's
   5-bit red and blue, then 6-bit green; in floats after the other tables. */
ANISO__PRIVATE size_t aniso__decode_floats(aniso_storage storage) {
  return storage == ANISO_STORAGE_RGBA8 ? 256 : storage == ANISO_STORAGE_RGB565 ? 32 + 64 : 0;
}
ANISO__PRIVATE size_t aniso__table_bytes(aniso_storage storage) {
  return sizeof(float) * (ANISO__TABLE_FLOATS + aniso__decode_floats(storage));
}

/* The bytes of a texture of the first `levels` levels of a w x h pyramid and the tables. */
ANISO__PRIVATE size_t aniso__texture_bytes(aniso_storage storage, int w, int h, int levels) {
  size_t texels = aniso__pyramid_texels(w, h, levels), tables, each;
  if (!aniso__storage_ok(storage)) return 0;
  tables = aniso__table_bytes(storage);
  each = aniso__texel_bytes(storage);
  if (texels == 0 || texels > (((size_t)-1) - tables) / each) return 0;
  return texels * each + tables;
}

ANISODEF size_t aniso_texture_storage_bytes(aniso_storage storage, int w, int h) {
  return aniso__texture_bytes(storage, w, h, ANISO__NO_PYRAMID ? 1 : ANISO__MAX_LEVELS);
}

ANISODEF size_t aniso_texture_rgba32f_bytes(int w, int h) {
  return aniso_texture_storage_bytes(ANISO_STORAGE_RGBA32F, w, h);
}
ANISODEF size_t aniso_texture_bytes(int w, int h) { return aniso_texture_rgba32f_bytes(w, h); }

ANISO__PRIVATE double aniso__srgb_decode(double c) {
  return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}

/* Code k of n + 1 levels (k / n, sRGB-decoded where srgb) in 16-bit linear units, rounded
   to the nearest: what every 8-bit and 565 source reads as. */
ANISO__PRIVATE unsigned short aniso__unorm16(int k, int n, int srgb) {
  double linear = srgb ? aniso__srgb_decode((double)k / n) : (double)k / n;
  return (unsigned short)(linear * ANISO__UNORM16 + 0.5);
}

/* The Gaussian, offset and scaled so that it is 1 at the centre and reaches 0 at the
   edge (Q = 1) continuously, sampled at the middle of each bin of Q; and the linear
   values halfway between consecutive sRGB bytes, where rounding changes. */
ANISO__PRIVATE void aniso__build_tables(float *ewa, float *srgb) {
  int k;
#if !defined(ANISO_NO_EWA) /* EWA's table alone: zeros (and no exp) where it is left out */
  double edge = exp(-ANISO__EWA_ALPHA);
  for (k = 0; k < ANISO__EWA_TABLE; k++) {
    double q = (k + 0.5) / ANISO__EWA_TABLE;
    ewa[k] = (float)((exp(-ANISO__EWA_ALPHA * q) - edge) / (1.0 - edge));
  }
#else
  memset(ewa, 0, sizeof(float) * ANISO__EWA_TABLE);
#endif
  ewa[ANISO__EWA_TABLE] = 0.0f;
  for (k = 0; k < 255; k++) srgb[k] = (float)aniso__srgb_decode((k + 0.5) / 255.0);
  srgb[255] = FLT_MAX;
}

/* Output texel i of m covers input texels [i n/m, (i+1) n/m) of n: their weights by
   area (0.5, 0.5 for n = 2m; three for an odd n). Returns how many, from *first. */
ANISO__PRIVATE int aniso__box_taps(int i, int n, int m, int *first, double weight[3]) {
  long long lo = (long long)i * n, hi = lo + n; /* in units of 1/m input texel */
  int k = (int)(lo / m), count = 0;
  *first = k;
  for (; (long long)k * m < hi && count < 3; k++) {
    long long a = (long long)k * m > lo ? (long long)k * m : lo;
    long long b = (long long)(k + 1) * m < hi ? (long long)(k + 1) * m : hi;
    weight[count++] = (double)(b - a) / (double)n;
  }
  return count;
}

/* The packed storages' texels, at k = 4 * texel (aniso__texel_at's offsets), in stored
   units: 16-bit linear (0..65535, as RGBA16), colour through the level's tables, RGBA8's
   alpha as b * 257 (linear), RGB565's as 65535. */
ANISO__INLINE aniso__v4 aniso__texel8(const aniso__level *L, size_t k) {
  const unsigned char *p = (const unsigned char *)L->packed + k;
  float c[4];
  c[0] = L->decode[p[0]];
  c[1] = L->decode[p[1]];
  c[2] = L->decode[p[2]];
  c[3] = (float)(257 * p[3]);
  return aniso__v4_load(c);
}
ANISO__INLINE aniso__v4 aniso__texel565(const aniso__level *L, size_t k) {
  unsigned v = ((const unsigned short *)L->packed)[k >> 2];
  float c[4];
  c[0] = L->decode[v >> 11];
  c[1] = L->decode[32 + ((v >> 5) & 63u)];
  c[2] = L->decode[v & 31u];
  c[3] = (float)ANISO__UNORM16;
  return aniso__v4_load(c);
}
ANISO__INLINE aniso__v4 aniso__texel_packed(const aniso__level *L, size_t k) {
  return L->rgb565 ? aniso__texel565(L, k) : aniso__texel8(L, k);
}

/* Texel i of a level in stored units, and its write: rounded to the nearest 16-bit value
   where the level stores 16 bits, to the nearest code (in the encoding's own scale:
   round(n enc(x))) where it is packed, through the thresholds in e. */
typedef struct aniso__encoding {
  float mid[2][255]; /* stored values where the code changes: RGBA8 colour or 565 red and blue; 565 green */
  int n[2];          /* how many: 255 (RGBA8), or 31 and 63 (RGB565) */
} aniso__encoding;
/* A built texture's packed level, writable: in the texture's own block. */
ANISO__PRIVATE unsigned char *aniso__own(const aniso_texture *n, const aniso__level *L) {
  return (unsigned char *)n->memory + ((const unsigned char *)L->packed - (const unsigned char *)n->memory);
}
ANISO__PRIVATE void aniso__stored_texel(const aniso__level *L, size_t i, double v[4]) {
  float c[4];
  int k;
  if (L->texels) for (k = 0; k < 4; k++) v[k] = (double)L->texels[4 * i + (size_t)k];
  else if (L->texels16) for (k = 0; k < 4; k++) v[k] = (double)L->texels16[4 * i + (size_t)k];
  else {
    aniso__v4_store(c, aniso__texel_packed(L, 4 * i));
    for (k = 0; k < 4; k++) v[k] = (double)c[k];
  }
}
ANISO__PRIVATE unsigned aniso__code(double v, const float *mid, int n) { /* how many mid[k] <= v */
  int lo = 0, hi = n; /* the answer lies in [lo, hi] */
  while (lo < hi) {
    int m = (lo + hi) / 2;
    if ((double)mid[m] <= v) lo = m + 1;
    else hi = m;
  }
  return (unsigned)lo;
}
ANISO__PRIVATE void aniso__store_texel(const aniso_texture *n, const aniso__level *L, size_t i, const double v[4],
                                       const aniso__encoding *e) {
  int k;
  if (L->texels) for (k = 0; k < 4; k++) L->texels[4 * i + (size_t)k] = (float)v[k];
  else if (L->texels16) /* v is an average of values in 0..65535 */
    for (k = 0; k < 4; k++) L->texels16[4 * i + (size_t)k] = (unsigned short)(v[k] + 0.5);
  else {
    unsigned char *o = aniso__own(n, L);
    if (L->rgb565) {
      unsigned short c =
          (unsigned short)(aniso__code(v[0], e->mid[0], e->n[0]) << 11 | aniso__code(v[1], e->mid[1], e->n[1]) << 5 |
                           aniso__code(v[2], e->mid[0], e->n[0]));
      memcpy(o + 2 * i, &c, sizeof c);
    } else {
      for (k = 0; k < 3; k++) o[4 * i + (size_t)k] = (unsigned char)aniso__code(v[k], e->mid[0], e->n[0]);
      o[4 * i + 3] = (unsigned char)(v[3] / 257.0 + 0.5);
    }
  }
}

/* The thresholds of a packed level's codes: sRGB or linear, halfway between codes in the
   encoding's scale (linear light at (k + 1/2) / n encoded), in 16-bit units. */
ANISO__PRIVATE void aniso__encoding_of(aniso_storage storage, int srgb, aniso__encoding *e) {
  int m, k;
  e->n[0] = storage == ANISO_STORAGE_RGB565 ? 31 : 255;
  e->n[1] = storage == ANISO_STORAGE_RGB565 ? 63 : 0;
  for (m = 0; m < 2; m++)
    for (k = 0; k < e->n[m]; k++) {
      double x = (k + 0.5) / e->n[m];
      e->mid[m][k] = (float)((srgb ? aniso__srgb_decode(x) : x) * ANISO__UNORM16);
    }
}

/* The exact area average of src onto dst's size: every level keeps level 0's mean (to
   the rounding of each level, where the texture stores 16 bits or packed codes). */
ANISO__PRIVATE void aniso__downsample(const aniso_texture *n, const aniso__level *src, const aniso__level *dst,
                                      const aniso__encoding *e) {
  int x, y, i, j, c;
  for (y = 0; y < dst->h; y++) {
    double wy[3];
    int y0, ny = aniso__box_taps(y, src->h, dst->h, &y0, wy);
    for (x = 0; x < dst->w; x++) {
      double wx[3], sum[4] = {0.0, 0.0, 0.0, 0.0}, texel[4];
      int x0, nx = aniso__box_taps(x, src->w, dst->w, &x0, wx);
      for (j = 0; j < ny; j++)
        for (i = 0; i < nx; i++) {
          aniso__stored_texel(src, (size_t)(y0 + j) * (size_t)src->w + (size_t)(x0 + i), texel);
          for (c = 0; c < 4; c++) sum[c] += wy[j] * wx[i] * texel[c];
        }
      aniso__store_texel(n, dst, (size_t)y * (size_t)dst->w + (size_t)x, sum, e);
    }
  }
}

/* Arguments of every init; stride and row in elements (bytes, floats or RGB565 values),
   per_texel of them a texel; element: the bytes of one where the stride is in bytes (the
   pixels and the stride must then be multiples of it), 0 where it is in elements. */
ANISO__PRIVATE aniso_result aniso__texture_check(const aniso_texture *t, const void *pixels, int w, int h,
                                                 int stride, size_t per_texel, size_t element, size_t *row) {
  size_t packed;
  if (!t || !pixels) return ANISO_ERROR_NULL_POINTER;
  if (aniso_texture_rgba32f_bytes(w, h) == 0) return ANISO_ERROR_BAD_SIZE;
  if (element > 1) {
    if (stride % (int)element != 0 || (uintptr_t)pixels % element != 0) return ANISO_ERROR_BAD_STRIDE;
    stride /= (int)element;
  }
  packed = (size_t)w * per_texel;
  if (stride < 0 || (stride > 0 && (size_t)stride < packed)) return ANISO_ERROR_BAD_STRIDE;
  *row = stride > 0 ? (size_t)stride : packed;
  if ((size_t)(h - 1) > (((size_t)-1) - packed) / *row) return ANISO_ERROR_BAD_STRIDE;
  return ANISO_OK;
}

/* One block: the tables (the decode tables of a packed storage last), then the levels one
   after the other (the first `given` alone without the pyramid builder); a view's block is the tables
   alone (its levels are the caller's). */
ANISO__PRIVATE aniso_result aniso__texture_alloc(aniso_texture *n, int w, int h, int given, aniso_storage storage,
                                                 int srgb, int view, const aniso_allocator *allocator) {
  int levels = ANISO__NO_PYRAMID ? given : ANISO__MAX_LEVELS;
  size_t bytes = view ? aniso__table_bytes(storage) : aniso__texture_bytes(storage, w, h, levels), at = 0, k;
  float *mem = (float *)aniso__alloc(allocator, bytes), *decode, *tex;
  int l = 0;
  if (!mem) return ANISO_ERROR_OUT_OF_MEMORY;
  memset(n, 0, sizeof(*n));
  n->allocator = *allocator;
  n->w = w;
  n->h = h;
  n->inv_w = 1.0 / w;
  n->inv_h = 1.0 / h;
  n->inv_w_float = 1.0f / (float)w;
  n->inv_h_float = 1.0f / (float)h;
  n->storage = storage;
  n->srgb = srgb != 0;
  n->unit = storage != ANISO_STORAGE_RGBA32F ? (float)(1.0 / ANISO__UNORM16) : 1.0f;
  n->memory = mem;
  n->bytes = bytes;
  n->initialized = 1;
  aniso__build_tables(mem, mem + ANISO__EWA_TABLE + 1);
  n->ewa_weight = mem;
  n->srgb_threshold = mem + ANISO__EWA_TABLE + 1;
  decode = mem + ANISO__TABLE_FLOATS;
  tex = decode + aniso__decode_floats(storage);
  if (storage == ANISO_STORAGE_RGBA8)
    for (k = 0; k < 256; k++) decode[k] = (float)aniso__unorm16((int)k, 255, srgb);
  if (storage == ANISO_STORAGE_RGB565)
    for (k = 0; k < 64; k++) {
      if (k < 32) decode[k] = (float)aniso__unorm16((int)k, 31, srgb);
      decode[32 + k] = (float)aniso__unorm16((int)k, 63, srgb);
    }
  for (;; l++) { /* at: texels before this level */
    aniso__level *L = &n->level[l];
    L->w = w;
    L->h = h;
    L->inv_w = 1.0 / w;
    L->inv_h = 1.0 / h;
    if (storage == ANISO_STORAGE_RGBA16) L->texels16 = (unsigned short *)(void *)tex + 4 * at;
    else if (storage == ANISO_STORAGE_RGBA32F) L->texels = tex + 4 * at;
    else if (!view) L->packed = (unsigned char *)(void *)tex + aniso__texel_bytes(storage) * at;
    L->decode = decode;
    L->rgb565 = storage == ANISO_STORAGE_RGB565;
    at += (size_t)w * (size_t)h;
    if ((w == 1 && h == 1) || l + 1 == levels) break;
    w = aniso__half(w);
    h = aniso__half(h);
  }
  n->levels = l + 1;
  return ANISO_OK;
}

/* Each channel's least and greatest stored value over the given levels [0, count);
   then the rest of the pyramid (averages, within that range: the packed codes round to
   one of the two codes about an average, both within it). */
ANISO__PRIVATE void aniso__build_pyramid(aniso_texture *n, int count, int srgb) {
  aniso__encoding e;
  double x[4];
  int l, c;
  size_t k;
  aniso__stored_texel(&n->level[0], 0, x);
  for (c = 0; c < 4; c++) n->least[c] = n->most[c] = (float)x[c];
  for (l = 0; l < count; l++)
    for (k = 0; k < (size_t)n->level[l].w * (size_t)n->level[l].h; k++) {
      aniso__stored_texel(&n->level[l], k, x);
      for (c = 0; c < 4; c++) {
        n->least[c] = (float)x[c] < n->least[c] ? (float)x[c] : n->least[c];
        n->most[c] = (float)x[c] > n->most[c] ? (float)x[c] : n->most[c];
      }
    }
  memset(&e, 0, sizeof e); /* unread but for packed levels: gcc's static builds warn all the same */
  if (ANISO__NO_PYRAMID) return; /* the levels given alone */
  if (count < n->levels && n->level[0].packed) aniso__encoding_of(n->storage, srgb, &e);
  for (l = count; l < n->levels; l++) aniso__downsample(n, &n->level[l - 1], &n->level[l], &e);
}

/* Float texels up to this magnitude are stored as given: a filter's float sums of up to
   about 4200 weighted texels stay far from overflow. 2^100. */
#define ANISO__LARGEST_STORED 1.2676506002282294e30

/* Float levels [0, count) with larger texels are stored times 2^-k, the unit becoming
   2^k: exact (but for values below 2^-126 of 2^k, which become denormals, and are
   negligible beside the texture's large ones), so the results, scaled back once, are
   the same. */
ANISO__PRIVATE void aniso__scale_huge_texels(aniso_texture *n, int count) {
  float big = 0.0f, scale;
  size_t k;
  int exponent = 0, l;
  if (!n->level[0].texels) return;
  for (l = 0; l < count; l++)
    for (k = 0; k < (size_t)n->level[l].w * (size_t)n->level[l].h * 4; k++)
      big = fmaxf(big, fabsf(n->level[l].texels[k]));
  if (!((double)big > ANISO__LARGEST_STORED)) return;
  frexpf(big, &exponent);
  exponent -= 100;
  scale = ldexpf(1.0f, -exponent);
  for (l = 0; l < count; l++)
    for (k = 0; k < (size_t)n->level[l].w * (size_t)n->level[l].h * 4; k++) n->level[l].texels[k] *= scale;
  n->unit = ldexpf(1.0f, exponent);
}

/* Copies level L of texture t from the caller's pixels, rows row elements apart: 8-bit
   sources of RGBA16 colour through the table colour (byte -> 16-bit linear) and alpha as
   257 b (b / 255 is 257 b / 65535), floats with non-finite values as 0, the packed storages as
   they are. */
ANISO__PRIVATE void aniso__copy_level(const aniso_texture *t, const aniso__level *L, const void *pixels, size_t row,
                                      const unsigned short *colour) {
  size_t x, y, n = (size_t)L->w * 4;
  for (y = 0; y < (size_t)L->h; y++) {
    if (L->packed) {
      size_t bytes = L->rgb565 ? (size_t)L->w * 2 : n, element = L->rgb565 ? 2 : 1;
      memcpy(aniso__own(t, L) + y * bytes, (const unsigned char *)pixels + y * row * element, bytes);
    } else if (L->texels16) {
      const unsigned char *p = (const unsigned char *)pixels + y * row;
      unsigned short *o = L->texels16 + y * n;
      for (x = 0; x < n; x += 4) {
        o[x] = colour[p[x]];
        o[x + 1] = colour[p[x + 1]];
        o[x + 2] = colour[p[x + 2]];
        o[x + 3] = (unsigned short)(257 * p[x + 3]);
      }
    } else {
      const float *p = (const float *)pixels + y * row;
      float *o = L->texels + y * n;
      for (x = 0; x < n; x++) o[x] = isfinite(p[x]) ? p[x] : 0.0f;
    }
  }
}

/* Every init: the caller's levels [0, count) copied, the rest built by area averages;
   or, for a view, read where they are. how: ANISO__WHOLE_CHAIN (the levels must be the
   full pyramid, each half the one before, rounded down, to 1 x 1), ANISO__BYTE_STRIDES
   (strides in bytes, not elements), ANISO__VIEW (packed storages only, packed rows). */
#define ANISO__WHOLE_CHAIN 1
#define ANISO__BYTE_STRIDES 2
#define ANISO__VIEW 4
ANISO__PRIVATE aniso_result aniso__texture_init(aniso_texture *t, const aniso_mip_level *levels, int count, int how,
                                                aniso_storage storage, int srgb, const aniso_allocator *allocator) {
  aniso_allocator kept;
  aniso_texture n;
  unsigned short colour[256];
  size_t row[ANISO__MAX_LEVELS], per_texel = storage == ANISO_STORAGE_RGB565 ? 1 : 4, element = 0;
  int k, l, view = (how & ANISO__VIEW) != 0;
  aniso_result r;
  if (!t || !levels || !aniso__allocator_from(allocator, &kept)) return ANISO_ERROR_NULL_POINTER;
  if (!aniso__storage_ok(storage) || (view && aniso__decode_floats(storage) == 0)) return ANISO_ERROR_BAD_ENUM;
  if (count < 1 || count > ANISO__MAX_LEVELS) return ANISO_ERROR_BAD_SIZE;
  if (how & ANISO__BYTE_STRIDES)
    element = storage == ANISO_STORAGE_RGBA32F ? sizeof(float) : storage == ANISO_STORAGE_RGB565 ? 2 : 1;
  for (l = 0; l < count; l++) {
    const aniso_mip_level *L = &levels[l];
    r = aniso__texture_check(t, L->pixels, L->w, L->h, L->stride, per_texel, element, &row[l]);
    if (r != ANISO_OK) return r;
    if (l > 0 && (L->w != aniso__half(levels[l - 1].w) || L->h != aniso__half(levels[l - 1].h) ||
                  (levels[l - 1].w == 1 && levels[l - 1].h == 1)))
      return ANISO_ERROR_BAD_SIZE;
    if (view && row[l] != (size_t)L->w * per_texel) return ANISO_ERROR_BAD_STRIDE; /* read in place: packed rows */
  }
  if ((how & ANISO__WHOLE_CHAIN) && (levels[count - 1].w != 1 || levels[count - 1].h != 1)) return ANISO_ERROR_BAD_SIZE;
  r = aniso__texture_alloc(&n, levels[0].w, levels[0].h, count, storage, srgb, view, &kept);
  if (r != ANISO_OK) return r;
  if (view) {
    for (l = 0; l < count; l++) n.level[l].packed = levels[l].pixels;
    n.levels = count;
  } else {
    for (k = 0; k < 256; k++) colour[k] = aniso__unorm16(k, 255, srgb);
    for (l = 0; l < count; l++) aniso__copy_level(&n, &n.level[l], levels[l].pixels, row[l], colour);
    aniso__scale_huge_texels(&n, count);
  }
  aniso__build_pyramid(&n, count, srgb);
  *t = n;
  return ANISO_OK;
}

/* Level 0 alone, as the caller's chain of one. */
ANISO__PRIVATE aniso_mip_level aniso__only_level(const void *pixels, int w, int h, int stride) {
  aniso_mip_level L;
  L.pixels = pixels;
  L.w = w;
  L.h = h;
  L.stride = stride;
  return L;
}

ANISODEF aniso_result aniso_texture_init_rgba8_with(aniso_texture *t, const unsigned char *pixels, int w, int h,
                                                    int stride_bytes, int srgb, const aniso_allocator *allocator) {
  aniso_mip_level L = aniso__only_level(pixels, w, h, stride_bytes);
  return aniso__texture_init(t, &L, 1, 0, ANISO_STORAGE_RGBA16, srgb, allocator);
}

ANISODEF aniso_result aniso_texture_init_rgba32f_with(aniso_texture *t, const float *pixels, int w, int h,
                                                      int stride_floats, const aniso_allocator *allocator) {
  aniso_mip_level L = aniso__only_level(pixels, w, h, stride_floats);
  return aniso__texture_init(t, &L, 1, 0, ANISO_STORAGE_RGBA32F, 0, allocator);
}

ANISODEF aniso_result aniso_texture_init_rgba8(aniso_texture *t, const unsigned char *pixels, int w, int h,
                                               int stride_bytes, int srgb) {
  return aniso_texture_init_rgba8_with(t, pixels, w, h, stride_bytes, srgb, NULL);
}

ANISODEF aniso_result aniso_texture_init_rgba32f(aniso_texture *t, const float *pixels, int w, int h,
                                                 int stride_floats) {
  return aniso_texture_init_rgba32f_with(t, pixels, w, h, stride_floats, NULL);
}

ANISODEF aniso_result aniso_texture_init_rgba8_mips_with(aniso_texture *t, const aniso_mip_level *levels,
                                                         int level_count, int srgb, const aniso_allocator *allocator) {
  return aniso__texture_init(t, levels, level_count, ANISO__WHOLE_CHAIN, ANISO_STORAGE_RGBA16, srgb, allocator);
}

ANISODEF aniso_result aniso_texture_init_rgba32f_mips_with(aniso_texture *t, const aniso_mip_level *levels,
                                                           int level_count, const aniso_allocator *allocator) {
  return aniso__texture_init(t, levels, level_count, ANISO__WHOLE_CHAIN, ANISO_STORAGE_RGBA32F, 0, allocator);
}

ANISODEF aniso_result aniso_texture_init_mips_as_with(aniso_texture *t, aniso_storage storage,
                                                      const aniso_mip_level *levels, int level_count, int srgb,
                                                      const aniso_allocator *allocator) {
  return aniso__texture_init(t, levels, level_count, ANISO__BYTE_STRIDES, storage, srgb, allocator);
}

ANISODEF aniso_result aniso_texture_view_mips_with(aniso_texture *t, aniso_storage storage,
                                                   const aniso_mip_level *levels, int level_count, int srgb,
                                                   const aniso_allocator *allocator) {
  return aniso__texture_init(t, levels, level_count, ANISO__BYTE_STRIDES | ANISO__VIEW, storage, srgb, allocator);
}

/* The names before 0.5.0 (deprecated). */
ANISODEF aniso_result aniso_texture_init_rgba8_mips(aniso_texture *t, const aniso_mip_level *levels, int level_count,
                                                    int srgb, const aniso_allocator *allocator) {
  return aniso_texture_init_rgba8_mips_with(t, levels, level_count, srgb, allocator);
}
ANISODEF aniso_result aniso_texture_init_rgba32f_mips(aniso_texture *t, const aniso_mip_level *levels, int level_count,
                                                      const aniso_allocator *allocator) {
  return aniso_texture_init_rgba32f_mips_with(t, levels, level_count, allocator);
}
ANISODEF aniso_result aniso_texture_init_mips_as(aniso_texture *t, aniso_storage storage, const aniso_mip_level *levels,
                                                 int level_count, int srgb, const aniso_allocator *allocator) {
  return aniso_texture_init_mips_as_with(t, storage, levels, level_count, srgb, allocator);
}
ANISODEF aniso_result aniso_texture_view_mips(aniso_texture *t, aniso_storage storage, const aniso_mip_level *levels,
                                              int level_count, int srgb, const aniso_allocator *allocator) {
  return aniso_texture_view_mips_with(t, storage, levels, level_count, srgb, allocator);
}

ANISODEF void aniso_texture_free(aniso_texture *t) {
  if (!t) return;
  if (t->initialized == 1 && t->memory) aniso__free(&t->allocator, t->memory);
  memset(t, 0, sizeof(*t));
}

ANISO__PRIVATE int aniso__texture_ok(const aniso_texture *t) {
  return t && t->initialized == 1 && t->memory && t->levels >= 1 && t->levels <= ANISO__MAX_LEVELS;
}
#endif /* !ANISO__PASS: texture and pyramid */
/* ---- texel access and wrapping --------------------------------------------------------------- */

ANISO__PRIVATE int aniso__mod(int i, int n) {
  int k = i % n;
  return k < 0 ? k + n : k;
}

/* Texels i..last of a row or column of n, wrapped, as one run of consecutive memory:
   returns its length, its first texel in *first and its step (1; 0 beyond a clamped
   edge; -1 in a mirrored copy). Beyond a border edge *first is -1: the run is the
   border colour. Every wrapped access goes through here. */
ANISO__PRIVATE int aniso__wrap_run(int i, int last, int n, aniso_wrap mode, int *first, int *step) {
  int left = last - i + 1, len;
  *step = 1;
  if (i >= 0 && i < n) {
    *first = i;
    len = n - i;
  } else if (mode == ANISO_WRAP_CLAMP || mode == ANISO_WRAP_BORDER) {
    *step = 0;
    *first = mode == ANISO_WRAP_BORDER ? -1 : i < 0 ? 0 : n - 1;
    len = i < 0 ? -i : left;
  } else if (mode == ANISO_WRAP_MIRROR) {
    int k = aniso__mod(i, 2 * n);
    if (k < n) {
      *first = k;
      len = n - k;
    } else {
      *first = 2 * n - 1 - k;
      *step = -1;
      len = *first + 1;
    }
  } else {
    *first = aniso__mod(i, n);
    len = n - *first;
  }
  return len < left ? len : left;
}

/* Texel i's place along an axis of n, wrapped; -1 beyond a border edge. */
ANISO__PRIVATE int aniso__wrap_index(int i, int n, aniso_wrap mode) {
  int first, step;
  aniso__wrap_run(i, i, n, mode, &first, &step);
  return first;
}

/* From here on an aniso__real has no fraction: 2^52 (double), 2^23 (float). */
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
#define ANISO__EXACT 8388608.0f
#else
#define ANISO__EXACT 4503599627370496.0
#endif

/* floor and ceil without a libm call (the filters call them per probe and per level),
   through int where the value fits one: 64-bit conversions are library calls on 32-bit
   targets (a Cortex-M7 made 12 a NEAREST pixel). */
ANISO__PRIVATE aniso__real aniso__floor(aniso__real x) {
  aniso__real t;
  if (x > ANISO__R(-2147483648.0) && x < ANISO__R(2147483648.0)) {
    t = (aniso__real)(int)x;
    return t > x ? t - 1 : t;
  }
#if !defined(ANISO_FLOAT_ONLY_ACTIVE) /* in float, such a value has no fraction */
  if (x > -ANISO__EXACT && x < ANISO__EXACT) {
    t = (aniso__real)(long long)x;
    return t > x ? t - 1 : t;
  }
#endif
  return x;
}
ANISO__PRIVATE aniso__real aniso__ceil(aniso__real x) { return -aniso__floor(-x); }
ANISO__PRIVATE int aniso__ifloorf(float x) { /* branch free: called per line, unpredictable */
  int i = (int)x;
  return i - ((float)i > x);
}
ANISO__INLINE int aniso__ifloor(aniso__real x) { /* aniso__ifloorf in aniso__real; |x| < 2^31 */
  const int i = (int)x;
  return (aniso__real)i > x ? i - 1 : i;
}
ANISO__PRIVATE int aniso__iceilf(float x) {
  int i = (int)x;
  return i + ((float)i < x);
}

/* Texel (i, j) of a level, in stored units (a 16-bit or packed level's 0..65535): the
   filters work in stored units and scale by the texture's unit once, at the end. */
ANISO__INLINE aniso__v4 aniso__texel_at(const aniso__level *L, size_t k) { /* k: 4 * (j w + i) */
  if (L->texels) return aniso__v4_load(L->texels + k);
  return L->texels16 ? aniso__v4_load16(L->texels16 + k) : aniso__texel_packed(L, k);
}
/* A hint to bring texel k's line into the cache: the SIMD phases find where a whole
   chunk reads before reading, so its cache misses overlap instead of queueing. */
ANISO__INLINE void aniso__prefetch_texel(const aniso__level *L, size_t k) {
  const char *at = L->texels ? (const char *)(const void *)(L->texels + k)
                   : L->texels16 ? (const char *)(const void *)(L->texels16 + k)
                   : (const char *)L->packed + (L->rgb565 ? (k >> 2) * 2 : k);
  aniso__prefetch(at);
}
ANISO__INLINE aniso__v4 aniso__texel(const aniso__level *L, int i, int j) {
  return aniso__texel_at(L, ((size_t)j * (size_t)L->w + (size_t)i) * 4);
}

/* Whether aniso__texel_centre leaves s = u n - 1/2 as it is: under repeat and mirror (u
   reduced first), and under clamp and border within its bounds lo and hi (which it tests
   itself, once, on its clamped path). */
ANISO__INLINE int aniso__centre_kept(aniso__real s, int n, aniso_wrap mode, aniso__real reach) {
  if (mode != ANISO_WRAP_CLAMP && mode != ANISO_WRAP_BORDER) return 1;
  return s >= -reach - 2 && s <= (aniso__real)n + reach + 1;
}

/* Where u falls along an axis of n texels, in texels (texel k's centre at k). Repeat
   and mirror reduce u to its period first, in aniso__real, so that a huge coordinate keeps
   its fraction and every index fits an int. Clamp and border move a far centre by
   whole texels to just beyond the edge: the filter, reading up to reach texels away,
   then sees the same edge texels (or border) with the same weights. */
ANISO__INLINE aniso__real aniso__texel_centre_inline(aniso__real u, int n, aniso_wrap mode, aniso__real reach) {
  aniso__real s, lo, hi;
  if (mode == ANISO_WRAP_MIRROR) u -= 2 * aniso__floor(ANISO__R(0.5) * u);
  else if (mode == ANISO_WRAP_REPEAT) u -= aniso__floor(u);
  s = u * (aniso__real)n - ANISO__R(0.5);
  if (mode != ANISO_WRAP_CLAMP && mode != ANISO_WRAP_BORDER) return s;
  lo = -reach - 2; /* beyond: every read, to reach away and nearest's rounding, is outside */
  hi = (aniso__real)n + reach + 1;
  if (s < lo) s = s > -ANISO__EXACT ? s + aniso__ceil(lo - s) : aniso__floor(lo);
  if (s > hi) s = s < ANISO__EXACT ? s - aniso__ceil(s - hi) : aniso__ceil(hi);
  return s;
}

ANISO__PRIVATE aniso__real aniso__texel_centre(aniso__real u, int n, aniso_wrap mode, aniso__real reach) {
  return aniso__texel_centre_inline(u, n, mode, reach);
}

/* Texel i along a side of n wrapped by mode (as aniso__wrap_index), where i lies in [0, n] under repeat and [0, 2n]
   under mirror (a texel of a coordinate reduced to its period, or the next one), anywhere under clamp and border. */
ANISO__INLINE int aniso__wrap_near(int i, int n, aniso_wrap mode) {
  if (mode == ANISO_WRAP_REPEAT || mode == ANISO_WRAP_MIRROR) {
    if (i < n) return i;
    return mode == ANISO_WRAP_REPEAT || i >= 2 * n ? 0 : 2 * n - 1 - i;
  }
  if (i >= 0 && i < n) return i;
  return mode == ANISO_WRAP_BORDER ? -1 : i < 0 ? 0 : n - 1;
}

/* NEAREST's texel along an axis of n, wrapped by mode: floor(s + 1/2) of aniso__texel_centre's s (reach 0)
   through aniso__wrap_index, -1 beyond a border edge. Where |u n| < 2^30 (aniso__nearest_index_near; the same
   rounding steps, the wrap of that one texel in a few integer steps: s moved by aniso__texel_centre only where every
   texel it could round to wraps to the same), else that way. */
ANISO__INLINE int aniso__nearest_index_near(aniso__real u, int n, aniso_wrap mode) {
  aniso__real s;
  if (mode == ANISO_WRAP_REPEAT || mode == ANISO_WRAP_MIRROR) {
    if (mode == ANISO_WRAP_REPEAT) u -= (aniso__real)aniso__ifloor(u);
    else u -= 2 * (aniso__real)aniso__ifloor(ANISO__R(0.5) * u);
    s = u * (aniso__real)n - ANISO__R(0.5);
    return aniso__wrap_near((int)(s + ANISO__R(0.5)), n, mode); /* s + 1/2 in [0, n] or [0, 2n]: truncation floors */
  }
  s = u * (aniso__real)n - ANISO__R(0.5);
  /* clamp: truncated (what lies left of texel 0 clamps to it either way), else floored */
  return aniso__wrap_near(mode == ANISO_WRAP_CLAMP ? (int)(s + ANISO__R(0.5)) : aniso__ifloor(s + ANISO__R(0.5)), n,
                          mode);
}
ANISO__INLINE int aniso__nearest_index(aniso__real u, int n, aniso_wrap mode) {
  if (ANISO__FABS(u * (aniso__real)n) < ANISO__R(1073741824.0)) return aniso__nearest_index_near(u, n, mode);
  return aniso__wrap_index((int)aniso__floor(aniso__texel_centre(u, n, mode, 0) + ANISO__R(0.5)), n, mode);
}

/* Asks for the cache lines of level L's texels in the box s0..s1 across, t0..t1 down (texel
   coordinates), row by row, before a filter reads them: where a camera is rolled, the
   filters' reads move across the level's rows, and the processor's prefetchers, which follow
   addresses along a row, fall behind. A box of more than 64 texels a side is left alone.
   EWA asks for a block of ANISO__PREFETCH_BLOCK pixels' texels at a time; the probe filters ask for none (their
   boxes cost more than they saved, the rolled scene too: docs/PERFORMANCE.md). */
#define ANISO__PREFETCH_BLOCK 8 /* pixels: a multiple of every ANISO__VD */
ANISO__INLINE void aniso__prefetch_box(const aniso__level *L, float s0, float s1, float t0, float t1) {
  const char *texels;
  size_t bytes, row_bytes, first, last;
  int r, r1;
  s0 = s0 > 0.0f ? s0 : 0.0f;
  t0 = t0 > 0.0f ? t0 : 0.0f;
  s1 = s1 < (float)(L->w - 1) ? s1 : (float)(L->w - 1);
  t1 = t1 < (float)(L->h - 1) ? t1 : (float)(L->h - 1);
  if (!(s0 <= s1 && t0 <= t1 && s1 - s0 <= 64.0f && t1 - t0 <= 64.0f)) return;
  bytes = L->texels ? 4 * sizeof(float) : L->texels16 ? 4 * sizeof(unsigned short) : L->rgb565 ? 2 : 4;
  texels = L->texels ? (const char *)L->texels : L->texels16 ? (const char *)L->texels16 : (const char *)L->packed;
  row_bytes = bytes * (size_t)L->w;
  first = bytes * (size_t)s0;
  last = bytes * (size_t)s1;
  for (r = (int)t0, r1 = (int)t1; r <= r1; r++) {
    const char *row = texels + row_bytes * (size_t)r;
    size_t at;
    for (at = first; at < last; at += 64) ANISO__PREFETCH(row + at); /* no pointer past the row */
    ANISO__PREFETCH(row + last);
  }
}

/* ---- the sampler and the footprint ----------------------------------------------------------- */

/* The filters left out at compile time (ANISO_NO_* at the top): bit f for filter f, and
   what a left-out filter becomes, the next one down in EWA, EWA_FAST, ANISOTROPIC,
   TRILINEAR, BILINEAR (a constant test, so that the compiler drops their code). */
#define ANISO__LEFT_OUT_BIT(f, left_out) ((left_out) ? 1 << (f) : 0)
#if defined(ANISO_NO_TRILINEAR)
#define ANISO__NO_TRILINEAR 1
#else
#define ANISO__NO_TRILINEAR 0
#endif
#if defined(ANISO_NO_ANISOTROPIC)
#define ANISO__NO_ANISOTROPIC 1
#else
#define ANISO__NO_ANISOTROPIC 0
#endif
#if defined(ANISO_NO_EWA_FAST)
#define ANISO__NO_EWA_FAST 1
#else
#define ANISO__NO_EWA_FAST 0
#endif
#if defined(ANISO_NO_EWA)
#define ANISO__NO_EWA 1
#else
#define ANISO__NO_EWA 0
#endif
#define ANISO__LEFT_OUT                                                                          \
  (ANISO__LEFT_OUT_BIT(ANISO_FILTER_TRILINEAR, ANISO__NO_TRILINEAR) |                              \
   ANISO__LEFT_OUT_BIT(ANISO_FILTER_ANISOTROPIC, ANISO__NO_ANISOTROPIC) |                          \
   ANISO__LEFT_OUT_BIT(ANISO_FILTER_EWA_FAST, ANISO__NO_EWA_FAST) |                                \
   ANISO__LEFT_OUT_BIT(ANISO_FILTER_EWA, ANISO__NO_EWA))
#define ANISO__KEPT(f) (!((ANISO__LEFT_OUT >> (int)(f)) & 1))
/* Whether a filter after f in aniso_filter's order is kept: without one, the code that only
   those read (the levels past 0, the plans) compiles out. */
#define ANISO__AFTER(f) (((1 << (ANISO_FILTER_EWA_FAST + 1)) - 1) & ~((2 << (int)(f)) - 1)) /* EWA_FAST: the last */
#define ANISO__KEPT_AFTER(f) ((ANISO__LEFT_OUT & ANISO__AFTER(f)) != ANISO__AFTER(f))
static const unsigned char aniso__next_filter[6] = { /* by aniso_filter's values */
    ANISO_FILTER_NEAREST, ANISO_FILTER_BILINEAR, ANISO_FILTER_BILINEAR, ANISO_FILTER_TRILINEAR,
    ANISO_FILTER_EWA_FAST, ANISO_FILTER_ANISOTROPIC};

/* The sampler with every field made safe. */
typedef struct aniso__params {
  aniso_filter filter;
  aniso_wrap wrap_u, wrap_v;
  aniso__real anisotropy;                /* 1 .. ANISO_MAX_ANISOTROPY */
  aniso__real lod_bias, min_lod, max_lod; /* not NaN; min_lod <= max_lod */
  float border[4];                  /* finite, linear */
  float border_stored[4];           /* the same in the texture's stored units */
  float least[4], most[4];          /* the results' range, stored units: the texels', and the border's if read */
  int huge_border;                  /* bit c: border_stored[c] clamped to +-ANISO__LARGEST_STORED */
  aniso_filter mag;                 /* the filter where magnified (NEAREST or BILINEAR); filter itself: none */
  int integer_reads;                /* scalar builds' probes in integers (a span into bytes or RGB565) */
} aniso__params;

#if !defined(ANISO__PASS)
ANISODEF void aniso_sampler_default(aniso_sampler *s) {
  if (!s) return;
  s->filter = ANISO_FILTER_EWA;
  s->wrap_u = ANISO_WRAP_REPEAT;
  s->wrap_v = ANISO_WRAP_REPEAT;
  s->max_anisotropy = 16.0f;
  s->lod_bias = 0.0f;
  s->min_lod = 0.0f;
  s->max_lod = 1000.0f;
  s->border[0] = s->border[1] = s->border[2] = s->border[3] = 0.0f;
  s->mag_filter = ANISO_MAG_DEFAULT;
}
#endif

ANISO__PRIVATE aniso_wrap aniso__wrap_ok(int w) {
  return w >= (int)ANISO_WRAP_REPEAT && w <= (int)ANISO_WRAP_BORDER ? (aniso_wrap)w : ANISO_WRAP_REPEAT;
}

ANISO__PRIVATE aniso__real aniso__or(float x, aniso__real otherwise) { return x == x ? (aniso__real)x : otherwise; }

ANISO__PRIVATE void aniso__params_from(const aniso_texture *t, const aniso_sampler *s, aniso__params *p) {
  int f = (int)s->filter, c;
  aniso__real a = (aniso__real)s->max_anisotropy;
  p->filter = f >= (int)ANISO_FILTER_NEAREST && f <= (int)ANISO_FILTER_EWA_FAST ? (aniso_filter)f : ANISO_FILTER_EWA;
  while (!ANISO__KEPT(p->filter)) p->filter = (aniso_filter)aniso__next_filter[p->filter]; /* a filter left out */
  p->wrap_u = aniso__wrap_ok((int)s->wrap_u);
  p->wrap_v = aniso__wrap_ok((int)s->wrap_v);
  p->anisotropy = !(a >= 1) ? 1 : a > ANISO_MAX_ANISOTROPY ? (aniso__real)ANISO_MAX_ANISOTROPY : a;
  p->lod_bias = aniso__or(s->lod_bias, 0);
  p->max_lod = aniso__or(s->max_lod, 1000);
  p->min_lod = aniso__or(s->min_lod, 0);
  if (p->min_lod > p->max_lod) p->min_lod = p->max_lod;
  p->integer_reads = 0; /* the spans into bytes or RGB565 set it */
  c = (int)s->mag_filter; /* a mag filter that is the filter itself changes nothing */
  p->mag = c == (int)ANISO_MAG_NEAREST  ? ANISO_FILTER_NEAREST
           : c == (int)ANISO_MAG_LINEAR ? ANISO_FILTER_BILINEAR
                                        : p->filter;
  for (c = 0; c < 4; c++) {
    p->border[c] = isfinite(s->border[c]) ? s->border[c] : 0.0f;
    p->border_stored[c] = p->border[c] / t->unit; /* +-inf for a huge border in the 16-bit unit: clamped, */
    if (c == 0) p->huge_border = 0;                /* as huge texels are scaled, so that sums stay finite */
    if (!(fabsf(p->border_stored[c]) <= (float)ANISO__LARGEST_STORED) &&
        (p->wrap_u == ANISO_WRAP_BORDER || p->wrap_v == ANISO_WRAP_BORDER)) {
      p->border_stored[c] = p->border[c] > 0.0f ? (float)ANISO__LARGEST_STORED : -(float)ANISO__LARGEST_STORED;
      p->huge_border |= 1 << c;
    }
    p->least[c] = t->least[c];
    p->most[c] = t->most[c];
    if (p->wrap_u == ANISO_WRAP_BORDER || p->wrap_v == ANISO_WRAP_BORDER) {
      p->least[c] = p->border_stored[c] < p->least[c] ? p->border_stored[c] : p->least[c];
      p->most[c] = p->border_stored[c] > p->most[c] ? p->border_stored[c] : p->most[c];
    }
  }
}

/* The ellipse's true semi-axes in level-0 texels (the singular values of the pixel's
   Jacobian for the library's ellipses), squared: the filters need the squares, and
   square roots only where they use a length. */
typedef struct aniso__footprint {
  aniso__real major2, minor2;
  aniso__real at, bt, ct, lmin; /* [A B/2; B/2 C] in texel units and its smaller eigenvalue */
  int unbounded;           /* degenerate or longer than any texture: covers the whole texture */
} aniso__footprint;

/* 0 for what is no ellipse. The eigenvalues of [A B/2; B/2 C] in texel units, without
   cancellation: the larger from the trace, the smaller as det / larger. Only what the
   filter reads, as the SIMD footprints: NEAREST and BILINEAR no axis, TRILINEAR major2
   (and unbounded), the others all. Unbounded: major over 1e15 texels (or NaN), 1e9 in
   float-only builds, whose EWA shapes square it. There a product that leaves float's
   range (in double, products of floats always fit) rescales the ellipse and starts
   again (aniso__footprint_rescaled), so that every value the filters read is finite. */
#define ANISO__UNBOUNDED2 ANISO__R(ANISO__FLOAT_ONLY_OR(1e18, 1e30))
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
ANISO__OUT_OF_LINE int aniso__footprint_rescaled(const aniso_texture *t, float A, float B, float C, float F,
                                                 aniso_filter filter, aniso__footprint *fp);
/* x is no positive normal float (0, a denormal, negative, infinite or NaN): one integer
   comparison of its bits, cheaper than two of floats on a Cortex-M4F */
ANISO__INLINE int aniso__not_normal(float x) {
  uint32_t bits;
  memcpy(&bits, &x, sizeof bits);
  return bits - 0x00800000u >= 0x7f000000u;
}
#define ANISO__RESCALE(out_of_range)                                   \
  if (out_of_range) {                                                  \
    int rescaled = aniso__footprint_rescaled(t, A, B, C, F, filter, fp); \
    if (rescaled >= 0) return rescaled;                                \
  }
#else
#define ANISO__RESCALE(out_of_range)
#endif
/* [A B/2; B/2 C] in level-0 texel units (at, bt, ct), its determinant det there and its
   larger eigenvalue lmax: what every footprint starts from (TRILINEAR's lean level too). */
typedef struct aniso__texel_terms {
  aniso__real at, bt, ct, det, lmax;
} aniso__texel_terms;
ANISO__INLINE void aniso__texel_terms_of(const aniso_texture *t, aniso__real A, aniso__real B, aniso__real C,
                                         aniso__texel_terms *m) {
  aniso__real iw = ANISO__INV_W(t), ih = ANISO__INV_H(t), half;
  m->at = A * iw * iw;
  m->bt = B * iw * ih;
  m->ct = C * ih * ih;
  m->det = (A * C - ANISO__R(0.25) * B * B) * (iw * iw) * (ih * ih);
  half = ANISO__R(0.5) * (m->at - m->ct);
  m->lmax = ANISO__R(0.5) * (m->at + m->ct) + ANISO__SQRT(half * half + ANISO__R(0.25) * m->bt * m->bt);
}
ANISO__PRIVATE int aniso__footprint_of(const aniso_texture *t, aniso__real A, aniso__real B, aniso__real C,
                                       aniso__real F, aniso_filter filter, aniso__footprint *fp) {
  aniso__texel_terms m;
  aniso__real det, lmax;
  aniso__texel_terms_of(t, A, B, C, &m);
  det = m.det;
  lmax = m.lmax;
  if (!(F > 0) || !(A >= 0) || !(C >= 0) || !(lmax > 0) || !isfinite(lmax)) {
    ANISO__RESCALE(1);
    return 0;
  }
  fp->at = m.at;
  fp->bt = m.bt;
  fp->ct = m.ct;
  fp->unbounded = 0;
  if (filter <= ANISO_FILTER_BILINEAR) return 1;
  fp->major2 = det > 0 ? F * lmax / det : F / lmax;
  ANISO__RESCALE(aniso__not_normal(det));
  fp->unbounded = !(det > 0) || !(fp->major2 < ANISO__UNBOUNDED2);
  if (filter == ANISO_FILTER_TRILINEAR) return 1;
  fp->lmin = det / lmax;
  fp->minor2 = F / lmax;
  ANISO__RESCALE(aniso__not_normal(fp->minor2));
  return 1;
}
#undef ANISO__RESCALE

#if defined(ANISO_FLOAT_ONLY_ACTIVE)
/* Float-only builds: the footprint of a valid ellipse as the same ellipse (it is
   homogeneous, as the map is: aniso__normalize9) times the power of two that puts the
   largest of A, |B|, C in [0.5, 1), F raised to FLT_MIN (a smaller one is a point at
   float's precision): its products then fit wherever the ellipse's shape allows. -1
   where that changes nothing (scaled already) or there is no ellipse to scale. */
ANISO__OUT_OF_LINE int aniso__footprint_rescaled(const aniso_texture *t, float A, float B, float C, float F,
                                                 aniso_filter filter, aniso__footprint *fp) {
  float big = fmaxf(fmaxf(A, C), fabsf(B));
  int exponent;
  if (!(F > 0.0f && A >= 0.0f && C >= 0.0f && big > 0.0f) || (big >= 0.5f && big < 1.0f && F >= FLT_MIN)) return -1;
  frexpf(big, &exponent);
  F = ldexpf(F, -exponent);
  return aniso__footprint_of(t, ldexpf(A, -exponent), ldexpf(B, -exponent), ldexpf(C, -exponent),
                             F > FLT_MIN ? F : FLT_MIN, filter, fp);
}
#endif

/* The unit vector along the major axis (level-0 texel space): of the two forms of the
   eigenvector of the smaller eigenvalue, the better conditioned. */
ANISO__PRIVATE void aniso__major_direction(const aniso__footprint *fp, aniso__real *ds, aniso__real *dt) {
  aniso__real vs = ANISO__R(0.5) * fp->bt, vt = fp->lmin - fp->at;
  aniso__real ws = fp->lmin - fp->ct, wt = ANISO__R(0.5) * fp->bt, n;
  if (ws * ws + wt * wt > vs * vs + vt * vt) {
    vs = ws;
    vt = wt;
  }
  n = ANISO__SQRT(vs * vs + vt * vt);
  *ds = n > 0 ? vs / n : 1;
  *dt = n > 0 ? vt / n : 0;
}

/* ---- a chunk of pixels: its coordinates and footprints --------------------------------------- */

/* Pixels a span call works on at a time, on its stack (ANISO_SPAN_CHUNK, a multiple of 8
   from 8 to 64): 64 by default, 16 in float-only builds, whose callers are small
   stacks (about 3 KB there: see FLOAT-ONLY at the top). Fewer pixels, less stack, a
   little more set-up per pixel; the values do not change. */
#ifndef ANISO_SPAN_CHUNK
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
#define ANISO_SPAN_CHUNK 16
#else
#define ANISO_SPAN_CHUNK 64
#endif
#endif
#if ANISO_SPAN_CHUNK < 8 || ANISO_SPAN_CHUNK > 64 || ANISO_SPAN_CHUNK % 8 != 0
#error "ANISO_SPAN_CHUNK must be a multiple of 8 from 8 to 64"
#endif
#define ANISO__CHUNK ANISO_SPAN_CHUNK /* a multiple of every ANISO__VD */
/* A bit a pixel of a chunk: 32 bits where they suffice (a 64-bit shift is a library-free
   but 9-instruction affair on a Cortex-M4F, per pixel and pass). */
#if ANISO__CHUNK <= 32
typedef uint32_t aniso__pixels;
#else
typedef unsigned long long aniso__pixels;
#endif

#if defined(ANISO_FLOAT_ONLY_ACTIVE)
/* hi + lo plus x, kept exactly as a pair (a two-sum). */
ANISO__INLINE void aniso__pair_add(float *hi, float *lo, float x) {
  float s = *hi + x, b = s - *hi;
  *lo += (*hi - (s - b)) + (x - b);
  *hi = s;
}
/* x rounded towards zero to its top `bits` significant bits (its other mantissa bits cleared). */
ANISO__INLINE float aniso__top_bits(float x, int bits) {
  uint32_t b;
  memcpy(&b, &x, sizeof b);
  b &= ~((1u << (24 - bits)) - 1u);
  memcpy(&x, &b, sizeof b);
  return x;
}

/* Float-only coordinates over 64 columns of a row (counted from the cache's first column,
   so a pixel's 64 do not depend on the span): Dn and the numerators of u and v as float
   pairs at the first of them, the numerators less k Dn (and l Dn for v), k an even
   integer near u there where the wrap repeats or mirrors (period 2 serves both): u - k
   reads the same texels, and its fraction keeps float's precision however many times the
   texture repeats (up to 2^23 times; beyond, u as it is). The numerators' steps, less k
   times Dn's, are kept as pairs too (the high part 9 bits: its products with the column
   are exact). Where u - k still exceeds 16 at a column (a horizon tilted across the 64:
   u runs far from the k of their first column), that column's own pair is reduced again
   (aniso__columns_uv), so that u keeps its fraction there too. */
typedef struct aniso__uv_columns {
  float dh, dl, dxh, dxl;         /* Dn: the pair at the first column, and its step (dxh t exact) */
  float nh[2], nl[2], sh[2], sl[2]; /* u's and v's numerators, less k Dn: pair, step in two parts */
  int reduced;                    /* bit c: axis c repeats or mirrors (its numerator reduced) */
  int clamped;                    /* bit c: axis c clamps or has a border */
} aniso__uv_columns;
/* The numerator pair (hi, lo) less kk Dn, Dn the pair (dh, dl) > 0, kk an even integer of
   12 significant bits, so that its products with Dn's high part, split into two 12-bit
   halves, and with a 9-bit step are exact; the step pair (sth, stl) loses kk times Dn's
   step (dxh, dxl) alike. aniso__pair_reduce takes an even kk near (hi + lo) / Dn, in two
   passes (the second takes what the first left, up to the quotient's top bits' unit). */
ANISO__INLINE void aniso__pair_less(float *hi, float *lo, float kk, float dh, float dl, float *sth, float *stl,
                                    float dxh, float dxl) {
  float top = aniso__top_bits(dh, 12);
  aniso__pair_add(hi, lo, -kk * top);
  aniso__pair_add(hi, lo, -kk * (dh - top));
  *lo -= kk * dl;
  aniso__pair_add(sth, stl, -kk * dxh);
  *stl -= kk * dxl;
}
/* The even integer nearest q, to its top 12 bits (kk of aniso__pair_less); |q| below 2^23. */
ANISO__INLINE float aniso__even_near(float q) {
  return aniso__top_bits(2.0f * (float)aniso__ifloorf(0.5f * q + 0.5f), 12);
}
ANISO__INLINE void aniso__pair_reduce(float *hi, float *lo, float dh, float dl, float *sth, float *stl, float dxh,
                                      float dxl) {
  int pass;
  for (pass = 0; pass < 2; pass++) {
    float q = (*hi + *lo) / (dh + dl), kk;
    if (!(fabsf(q) < 8388608.0f) || (kk = aniso__even_near(q)) == 0.0f) break; /* kk 0: nothing to take */
    aniso__pair_less(hi, lo, kk, dh, dl, sth, stl, dxh, dxl);
  }
}
ANISO__PRIVATE void aniso__uv_columns_at(const aniso__row_f *r, int j0, const aniso__params *p, aniso__uv_columns *b) {
  const aniso__line_f *num[2];
  float t = (float)j0;
  int c;
  num[0] = &r->nu;
  num[1] = &r->nv;
  b->dh = r->dm.hi;
  b->dl = r->dm.lo + r->dm.x_lo * t;
  aniso__pair_add(&b->dh, &b->dl, r->dm.x_hi * t); /* x_hi t is exact */
  b->dxh = r->dm.x_hi;
  b->dxl = r->dm.x_lo;
  b->reduced = b->clamped = 0;
  for (c = 0; c < 2; c++) {
    aniso_wrap wrap = c ? p->wrap_v : p->wrap_u;
    b->clamped |= (wrap == ANISO_WRAP_CLAMP || wrap == ANISO_WRAP_BORDER) << c;
    float hi = num[c]->hi, lo = num[c]->lo + num[c]->x_lo * t, sth = num[c]->x_hi, stl = num[c]->x_lo;
    aniso__pair_add(&hi, &lo, num[c]->x_hi * t);
    if ((wrap == ANISO_WRAP_REPEAT || wrap == ANISO_WRAP_MIRROR) && b->dh > 0.0f) {
      aniso__pair_reduce(&hi, &lo, b->dh, b->dl, &sth, &stl, b->dxh, b->dxl);
      b->reduced |= 1 << c;
    }
    b->nh[c] = hi;
    b->nl[c] = lo;
    b->sh[c] = aniso__top_bits(sth, 9);
    b->sl[c] = (sth - b->sh[c]) + stl;
  }
}
/* Axis c's (u or v, less an even integer) at column t of the 64, reduced at that column:
   the numerator's and Dn's pairs there (the steps' high parts times t exact), then
   aniso__pair_reduce; inv: 1 / Dn. The columns by value: a caller's copy stays in registers. */
ANISO__PRIVATE float aniso__columns_reduced(aniso__uv_columns b, int c, float ft, float inv) {
  float hi = b.nh[c], lo = b.nl[c] + b.sl[c] * ft, dh = b.dh, dl = b.dl + b.dxl * ft, sth = 0.0f, stl = 0.0f;
  aniso__pair_add(&hi, &lo, b.sh[c] * ft);
  aniso__pair_add(&dh, &dl, b.dxh * ft);
  if (dh > 0.0f) aniso__pair_reduce(&hi, &lo, dh, dl, &sth, &stl, 0.0f, 0.0f);
  return (hi + lo) * inv;
}
/* (u - k, v - l) at column j0 + t of the 64, and its Dn; 0 where aniso__map_uv gives none. */
ANISO__INLINE int aniso__columns_uv(const aniso__uv_columns *b, int t, float *u, float *v, float *dn) {
  float ft = (float)t, dm = (b->dh + b->dxh * ft) + (b->dl + b->dxl * ft), inv, uu, vv;
  *dn = dm;
  if (!(dm > 0.0f)) return 0; /* also rejects NaN */
  inv = 1.0f / dm; /* one division: a reciprocal's rounding is within float's tolerances */
  uu = ((b->nh[0] + b->sh[0] * ft) + (b->nl[0] + b->sl[0] * ft)) * inv;
  vv = ((b->nh[1] + b->sh[1] * ft) + (b->nl[1] + b->sl[1] * ft)) * inv;
  if (!isfinite(uu) || !isfinite(vv)) return 0;
  if ((b->reduced & 1) && !(fabsf(uu) <= 16.0f)) uu = aniso__columns_reduced(*b, 0, ft, inv);
  if ((b->reduced & 2) && !(fabsf(vv) <= 16.0f)) vv = aniso__columns_reduced(*b, 1, ft, inv);
  *u = uu;
  *v = vv;
  return 1;
}

/* The quick walk of a group of the 64 columns (32, 16 or 8 of them, from a multiple of that):
   single floats, Dn + t dd and (n_c + t s_c) / Dn at column t of the group, the numerators
   reduced at its first column (aniso__pair_less) where the wrap repeats or mirrors, so that
   |u| starts below 1. It serves where its error, bounded below, stays within the stated one
   (FLOAT-ONLY at the top) at each column of the group. A pixel takes the largest group that
   serves (a function of its column and the filter alone: NEAREST's may be all 64,
   aniso__uv_group64_of), else aniso__columns_uv. */
#define ANISO__UV_GROUP 32 /* the largest group of 32, 16 and 8 (NEAREST's: 64) */
typedef struct aniso__uv_group {
  float d0, dd, n0[2], s[2];
} aniso__uv_group;
/* The group of columns t0 to t0 + T of the 64 of b (T = len - 1), and whether it serves. Its
   error at column t, ulp 2^-24: Dn's sum, step and product roundings, relative to Dn at most
   ed = ulp (d0 + 2 T |dd| + dmax) / dmin; a numerator's likewise ulp (|n0| + 2 T |s| + umax
   dmax), umax the larger |u| of the group's ends (u is monotonic between); the reciprocal
   and the product 2 ulp |u|. The stated error there is at least 2^-22 (2 + 64 |du/dx|),
   |du/dx| = |det| / (Dn_t Dn_t+1) at least the ends' mean slope times (dmin / dmax)^2. A
   clamped or bordered axis serves too where the whole group lies a texture's width or more
   outside the texture (every read there the edge's texels or the border, whatever the error). */
ANISO__PRIVATE int aniso__uv_group_at(const aniso__uv_columns *b, int t0, int len, aniso__uv_group *g) {
  const float ulp = 5.9604645e-8f, stated = 2.3841858e-7f; /* 2^-24, 2^-22 */
  const float last = (float)(len - 1);
  float ft = (float)t0, dh = b->dh, dl = b->dl + b->dxl * ft, d_last, d_next, dmin, dmax, ed, r0, r_last;
  int c;
  aniso__pair_add(&dh, &dl, b->dxh * ft); /* exact products: 9-bit steps, t0 below 64 */
  g->d0 = dh + dl;
  g->dd = b->dxh + b->dxl;
  d_last = g->d0 + g->dd * last; /* the last column's */
  d_next = g->d0 + g->dd * (last + 1.0f); /* the next one's, for the slope */
  if (!(g->d0 > 0.0f && d_last > 0.0f && d_next > 0.0f)) return 0; /* also rejects NaN */
  dmin = g->d0 < d_last ? g->d0 : d_last;
  dmax = g->d0 > d_next ? g->d0 : d_next;
  ed = ulp * (g->d0 + 2.0f * last * fabsf(g->dd) + dmax) / dmin;
  r0 = 1.0f / g->d0;
  r_last = 1.0f / d_last;
  for (c = 0; c < 2; c++) {
    float hi = b->nh[c], lo = b->nl[c] + b->sl[c] * ft, sth = b->sh[c], stl = b->sl[c], u0, u_last, umax, err, slope;
    aniso__pair_add(&hi, &lo, b->sh[c] * ft);
    if ((b->reduced >> c) & 1) {
      float q = (hi + lo) * r0, kk;
      if (!(fabsf(q) < 2048.0f)) return 0;
      if ((kk = aniso__even_near(q)) != 0.0f) aniso__pair_less(&hi, &lo, kk, dh, dl, &sth, &stl, b->dxh, b->dxl);
    }
    g->n0[c] = hi + lo;
    g->s[c] = sth + stl;
    u0 = g->n0[c] * r0;
    u_last = (g->n0[c] + g->s[c] * last) * r_last;
    umax = fabsf(u0) > fabsf(u_last) ? fabsf(u0) : fabsf(u_last);
    if (!(umax < 1e6f)) return 0; /* also rejects NaN */
    err = 1.001f * (ulp * (fabsf(g->n0[c]) + 2.0f * last * fabsf(g->s[c]) + umax * dmax) / dmin +
                    umax * (ed + 2.0f * ulp));
    slope = fabsf(u_last - u0) - 2.0f * err;
    slope = slope > 0.0f ? slope / last * (dmin / dmax) * (dmin / dmax) * (1.0f - 8.0f * ed) : 0.0f;
    if (!(err <= stated * (2.0f + 64.0f * slope)) &&
        !(((b->clamped >> c) & 1) && ((u0 > 2.0f + 2.0f * err && u_last > 2.0f + 2.0f * err) ||
                                      (u0 < -1.0f - 2.0f * err && u_last < -1.0f - 2.0f * err))))
      return 0;
  }
  return 1;
}
/* (u, v) of the group g at its column ft, and Dn there. */
ANISO__INLINE float aniso__group_uv(const aniso__uv_group *g, float ft, float *u, float *v) {
  float dm = g->d0 + g->dd * ft, inv = 1.0f / dm;
  *u = (g->n0[0] + g->s[0] * ft) * inv;
  *v = (g->n0[1] + g->s[1] * ft) * inv;
  return dm;
}

/* NEAREST's group of the whole 64 columns from j0 (a multiple of 64), straight from the row's pairs r (no
   aniso__uv_columns): the numerators reduced once at its first column where the wrap repeats or mirrors (|u| there
   under 2^11, else it does not serve), and whether it serves. Its error at column t (T = 63), as
   aniso__uv_group_at's but each term at that column: A + B |u_t|, A = ulp (|n0| + 2 T |s|) / dmin and B = ulp (4 +
   (d0 + 2 T |dd|) / dmin). The stated error there also grows with u's change since the first column, d_t = |u_t -
   u_0| (counted up to 16); as |u_t| <= |u_0| + d_t, the bound less the stated error is convex in d_t, so it holds at
   every column where it holds at d_t = 0 and at the last column's d_t. The clamped axes' rule is
   aniso__uv_group_at's. */
ANISO__PRIVATE int aniso__uv_group64_of(const aniso__row_f *r, int j0, const aniso__params *p, aniso__uv_group *g) {
  const float ulp = 5.9604645e-8f, stated = 2.3841858e-7f; /* 2^-24, 2^-22 */
  const float last = 63.0f, t = (float)j0;
  const aniso__line_f *num[2];
  float dh = r->dm.hi, dl = r->dm.lo + r->dm.x_lo * t, d_last, d_next, dmin, dmax, r0, r_last, B, inv_dmin, slope_of;
  int c;
  num[0] = &r->nu;
  num[1] = &r->nv;
  aniso__pair_add(&dh, &dl, r->dm.x_hi * t); /* x_hi t is exact */
  g->d0 = dh + dl;
  g->dd = r->dm.x_hi + r->dm.x_lo;
  d_last = g->d0 + g->dd * last;
  d_next = g->d0 + g->dd * (last + 1.0f); /* the next block's first column's, for the slope */
  if (!(g->d0 > 0.0f && d_last > 0.0f && d_next > 0.0f)) return 0; /* also rejects NaN */
  dmin = g->d0 < d_last ? g->d0 : d_last;
  dmax = g->d0 > d_next ? g->d0 : d_next;
  inv_dmin = 1.0f / dmin;
  slope_of = 64.0f / last * (dmin / dmax) * (dmin / dmax); /* 64 times the least slope over a change */
  B = ulp * (4.0f + (g->d0 + 2.0f * last * fabsf(g->dd)) * inv_dmin);
  r0 = 1.0f / g->d0;
  r_last = 1.0f / d_last;
  for (c = 0; c < 2; c++) {
    const aniso_wrap wrap = c ? p->wrap_v : p->wrap_u;
    float hi = num[c]->hi, lo = num[c]->lo + num[c]->x_lo * t, sth = num[c]->x_hi, stl = num[c]->x_lo;
    float u0, u_last, A, err, moved, least, stated0, e0;
    aniso__pair_add(&hi, &lo, num[c]->x_hi * t);
    if (wrap == ANISO_WRAP_REPEAT || wrap == ANISO_WRAP_MIRROR) {
      float q = (hi + lo) * r0, kk;
      if (!(fabsf(q) < 2048.0f)) return 0;
      kk = 2.0f * (float)(int)(0.5f * q + (q < 0.0f ? -0.5f : 0.5f)); /* an even integer nearest q: 12 bits */
      if (kk != 0.0f) aniso__pair_less(&hi, &lo, kk, dh, dl, &sth, &stl, r->dm.x_hi, r->dm.x_lo);
    }
    g->n0[c] = hi + lo;
    g->s[c] = sth + stl;
    u0 = g->n0[c] * r0;
    u_last = (g->n0[c] + g->s[c] * last) * r_last;
    if (!(fabsf(u0) < 1e6f && fabsf(u_last) < 1e6f)) return 0; /* also rejects NaN */
    A = ulp * (fabsf(g->n0[c]) + 2.0f * last * fabsf(g->s[c])) * inv_dmin;
    err = 1.001f * (A + B * (fabsf(u0) > fabsf(u_last) ? fabsf(u0) : fabsf(u_last))); /* at any column */
    moved = fabsf(u_last - u0);
    least = moved > 2.0f * err ? (moved - 2.0f * err) * (1.0f - 8.0f * B) : 0.0f; /* u's least change over the group */
    stated0 = stated * (2.0f + slope_of * least);
    e0 = 1.001f * (A + B * (fabsf(u0) + err)); /* at d_t = 0, then at the last column's */
    if (!(e0 <= stated0 &&
          e0 + 1.001f * B * (moved + 2.0f * err) <= stated0 + stated * (least < 16.0f ? least : 16.0f)) &&
        !((wrap == ANISO_WRAP_CLAMP || wrap == ANISO_WRAP_BORDER) &&
          ((u0 > 2.0f + 2.0f * err && u_last > 2.0f + 2.0f * err) ||
           (u0 < -1.0f - 2.0f * err && u_last < -1.0f - 2.0f * err))))
      return 0;
  }
  return 1;
}
#endif

/* What a span keeps of its row's coordinates from chunk to chunk: in float-only builds
   the row's float pairs, the 64 columns last used (aniso__uv_columns) and the group of them
   last used (aniso__uv_group, and whether it serves). */
typedef struct aniso__uv_walk {
  int columns_at; /* the first of those 64 columns in the cache, -1 before the first */
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
  int group_at, group_len, quick; /* the group's first column in the cache (-1 before the first), its columns */
  int failed_at[2];               /* the last group of 32 and of 16 columns that did not serve, or -1 */
  int failed64_at;                /* the last of NEAREST's groups of 64 (aniso__uv_group64_of) that did not, or -1 */
  aniso__row_f row;
  aniso__uv_columns columns;
  aniso__uv_group group;
#endif
} aniso__uv_walk;

/* Where a chunk's texture coordinates come from: the map at the pixel centres of row y
   from x (the spans; walk the span's, aniso__uv_walk_start), or with map NULL the
   caller's u[k], v[k] (aniso_sample_n). */
typedef struct aniso__coords {
  const aniso_map *map;
  const aniso_cache *cache; /* the map's cache (float-only builds take the coordinates from its float pairs) */
  int y, x;
  const float *u, *v;
  aniso__uv_walk *walk;
} aniso__coords;

/* The walk of row y of cache c, before its first chunk. */
ANISO__INLINE void aniso__uv_walk_start(aniso__uv_walk *w, const aniso_cache *c, int y) {
  w->columns_at = -1;
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
  w->group_at = w->failed_at[0] = w->failed_at[1] = w->failed64_at = -1;
  w->group_len = w->quick = 0;
  memset(&w->columns, 0, sizeof w->columns); /* set before its first use: gcc cannot see that */
  memset(&w->group, 0, sizeof w->group);
  aniso__row_of_f(c, y - c->y0, 1, &w->row);
#else
  (void)c;
  (void)y;
#endif
}
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
/* The group of the quick walk that holds column j of the cache (w's columns already j's):
   the largest of 32, 16 and 8 columns that serves, else the group of 8 that does not. */
ANISO__PRIVATE void aniso__uv_group_find(aniso__uv_walk *w, int j) {
  int level, len;
  for (level = 0, len = ANISO__UV_GROUP; level < 3; level++, len >>= 1) {
    int at = j & ~(len - 1);
    if (level < 2 && w->failed_at[level] == at) continue; /* known not to serve */
    w->quick = aniso__uv_group_at(&w->columns, at & 63, len, &w->group);
    if (w->quick || level == 2) break;
    w->failed_at[level] = at;
  }
  w->group_at = j & ~(len - 1);
  w->group_len = len;
}
/* Whether NEAREST's group of the 64 columns that hold column j of the cache serves (aniso__uv_group64_of, tried once
   a block): then it is the walk's group. */
ANISO__PRIVATE int aniso__uv_group64_at(aniso__uv_walk *w, const aniso__params *p, int j) {
  aniso__uv_group g; /* the walk's group stays whole where the 64 do not serve */
  if (w->failed64_at == (j & ~63)) return 0;
  if (!aniso__uv_group64_of(&w->row, j & ~63, p, &g)) {
    w->failed64_at = j & ~63;
    return 0;
  }
  w->group = g;
  w->quick = 1;
  w->group_at = j & ~63;
  w->group_len = 64;
  return 1;
}
#endif

/* Pixel k's (u, v) and, from the map, its Dn in the scale of the cache's valid range
   (aniso__valid_range; 0 for the caller's coordinates); 0 where it has none. */
ANISO__INLINE int aniso__uv_walk_at(const aniso__coords *src, const aniso__params *p, int k, aniso__real *u,
                                    aniso__real *v, aniso__real *dn) {
  if (!src->map) {
    *u = (aniso__real)src->u[k];
    *v = (aniso__real)src->v[k];
    *dn = 0;
    return 1;
  }
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
  {
    aniso__uv_walk *w = src->walk;
    int j = src->x - src->cache->x0 + k;
    if ((j & ~63) != w->columns_at) aniso__uv_columns_at(&w->row, w->columns_at = j & ~63, p, &w->columns);
    return aniso__columns_uv(&w->columns, j - w->columns_at, u, v, dn);
  }
#else
  {
    const aniso_map *m = src->map;
    double x = (double)src->x + k + 0.5, y = src->y + 0.5;
    (void)p;
    *dn = m->g * x + m->h * y + m->i;
    return aniso__map_uv(m, x, y, u, v);
  }
#endif
}

#if defined(ANISO_FLOAT_ONLY_ACTIVE)
/* The part of a span's chunk from pixel k in one group of 32, 16 or 8 of the quick walk: its end (at most n)
   in *end, pixel k's column in the group in *t; whether the group serves (its terms: walk->group). */
ANISO__INLINE int aniso__uv_part(const aniso__coords *src, const aniso__params *p, int k, int n, int *t, int *end) {
  aniso__uv_walk *w = src->walk;
  int j = src->x - src->cache->x0 + k;
  if ((j & ~63) != w->columns_at) aniso__uv_columns_at(&w->row, w->columns_at = j & ~63, p, &w->columns);
  /* a group of 64 is NEAREST's alone: the other filters' pixels keep their own groups' coordinates (a mag filter) */
  if (j < w->group_at || j >= w->group_at + w->group_len || w->group_len == 64) aniso__uv_group_find(w, j);
  *t = j - w->group_at;
  *end = k + w->group_len - *t < n ? k + w->group_len - *t : n;
  return w->quick;
}
/* aniso__uv_part in the walk of p's filter: NEAREST's first takes the whole 64 columns where they serve
   (aniso__uv_group64_at: no aniso__uv_columns for them). */
ANISO__INLINE int aniso__uv_part_of(const aniso__coords *src, const aniso__params *p, int k, int n, int *t, int *end) {
  if (p->filter == ANISO_FILTER_NEAREST) {
    aniso__uv_walk *w = src->walk;
    const int j = src->x - src->cache->x0 + k;
    if (((j & ~63) == w->group_at && w->group_len == 64) || aniso__uv_group64_at(w, p, j)) {
      *t = j - w->group_at;
      *end = k + 64 - *t < n ? k + 64 - *t : n;
      return 1;
    }
  }
  return aniso__uv_part(src, p, k, n, t, end);
}
/* Whether no pixel of a span's chunk from k to *end (the end of k's 64 columns, at most n; the walk's columns k's,
   as after aniso__uv_part) has coordinates: aniso__columns_uv's Dn below 0 at each. Dn is linear in the column and
   its float sum within 2^-22 of its terms' magnitude, so both ends below 2^-20 of it serve. */
ANISO__INLINE int aniso__uv_unmapped(const aniso__coords *src, int k, int n, int *end) {
  const aniso__uv_columns *b = &src->walk->columns;
  const int t = src->x - src->cache->x0 + k - src->walk->columns_at;
  const float margin = 9.5367432e-7f * (fabsf(b->dh) + 64.0f * fabsf(b->dxh) + fabsf(b->dl) + 64.0f * fabsf(b->dxl));
  float f0 = (float)t, f1, d0, d1;
  *end = k + 64 - t < n ? k + 64 - t : n;
  f1 = f0 + (float)(*end - k - 1);
  d0 = (b->dh + b->dxh * f0) + (b->dl + b->dxl * f0);
  d1 = (b->dh + b->dxh * f1) + (b->dl + b->dxl * f1);
  return d0 < -margin && d1 < -margin; /* not for NaN */
}
/* The valid range of Dn (lo, hi) that the quick walk tests, 2^-16 inside. */
ANISO__INLINE void aniso__quick_range(float lo, float hi, float *lo_in, float *hi_in) {
  *lo_in = lo * (1.0f + 1.0f / 65536.0f);
  *hi_in = hi * (1.0f - 1.0f / 65536.0f);
}
#endif

/* aniso__uv_walk_at for pixels 0 to n - 1 of the chunk: which have coordinates, bit k for
   pixel k, and in *inside which of those have lo < Dn < hi. Float-only builds walk each group
   of the quick walk with a copy of its aniso__uv_group (else of its aniso__uv_columns), which
   the compiler keeps in registers (the arrays written could alias the walk's own); Dn there
   is monotonic, so a part inside the range at both ends (with a margin of 2^-16) is inside. */
ANISO__INLINE aniso__pixels aniso__uv_chunk(const aniso__coords *src, const aniso__params *p, int n, aniso__real lo,
                                           aniso__real hi, aniso__real *u, aniso__real *v, aniso__pixels *inside) {
  aniso__pixels mapped = 0u, in = 0u;
  aniso__real dn;
  int k = 0;
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
  float lo_in, hi_in;
  aniso__quick_range(lo, hi, &lo_in, &hi_in);
  while (src->map && k < n) {
    const aniso__uv_walk *w = src->walk;
    int t, end, j;
    if (aniso__uv_part_of(src, p, k, n, &t, &end)) {
      const aniso__uv_group g = w->group;
      const aniso__pixels part = (((aniso__pixels)2 << (end - k - 1)) - 1u) << k;
      float ft = (float)t, first = g.d0 + g.dd * ft, last = g.d0 + g.dd * (ft + (float)(end - k - 1));
      int all_in = first > lo_in && first < hi_in && last > lo_in && last < hi_in;
      mapped |= part;
      in |= all_in ? part : 0u;
      for (; k < end; k++, ft += 1.0f) {
        float dm = aniso__group_uv(&g, ft, &u[k], &v[k]);
        if (!all_in) in |= (aniso__pixels)(dm > lo_in && dm < hi_in) << k;
      }
    } else {
      aniso__uv_columns b = w->columns;
      for (j = (w->group_at & 63) + t; k < end; k++, j++)
        if (aniso__columns_uv(&b, j, &u[k], &v[k], &dn)) {
          mapped |= (aniso__pixels)1 << k;
          in |= (aniso__pixels)(dn > lo && dn < hi) << k;
        }
    }
  }
#endif
  for (; k < n; k++)
    if (aniso__uv_walk_at(src, p, k, &u[k], &v[k], &dn)) {
      mapped |= (aniso__pixels)1 << k;
      in |= (aniso__pixels)(dn > lo && dn < hi) << k;
    }
  *inside = in;
  return mapped;
}

#if defined(ANISO__SIMD)
/* A chunk's ellipses from its cache, as aniso_cache_ellipse_span gives them: a float cache's straight from this
   pass's kernels. The chunk lies inside the cache. */
ANISO__PRIVATE void aniso__chunk_ellipses(const aniso_cache *c, int y, int x, int n, aniso_ellipse *out) {
  if (c->precision == ANISO_FLOAT) aniso__span_f(c, y - c->y0, x - c->x0, n, out);
  else aniso_cache_ellipse_span(c, y, x, n, out);
}
#else
#define aniso__chunk_ellipses aniso_cache_ellipse_span
#endif

#if defined(ANISO__SIMD)
/* A chunk between the phases of a SIMD build, one array per quantity (what the vector
   kernels load and store): the coordinates, and the footprint as aniso__footprint. Each array starts on a
   64-byte line, so that no vector of the widest lanes straddles two (-O3's vectorizer aligns such arrays, -O2
   does not). */
#define ANISO__CHUNK_VF ((ANISO__CHUNK + ANISO__VF - 1) / ANISO__VF * ANISO__VF) /* whole groups of float lanes */
typedef struct aniso__chunk_arrays {
  /* (ANISOTROPIC and EWA_FAST load a group's lanes at once) */
  ANISO__ALIGNED double u[ANISO__CHUNK_VF];
  ANISO__ALIGNED double v[ANISO__CHUNK_VF];
  ANISO__ALIGNED double at[ANISO__CHUNK];
  ANISO__ALIGNED double bt[ANISO__CHUNK];
  ANISO__ALIGNED double ct[ANISO__CHUNK];
  ANISO__ALIGNED double lmin[ANISO__CHUNK];
  ANISO__ALIGNED double major2[ANISO__CHUNK];
  ANISO__ALIGNED double minor2[ANISO__CHUNK];
  ANISO__ALIGNED double radius2[ANISO__CHUNK]; /* the radius^2 that picks the levels: TRILINEAR's, then the later
                                                  filters' plans' */
  aniso__pixels done, unbounded; /* bit k: pixel k has a footprint; an unbounded one */
} aniso__chunk_arrays;

/* Pixel k's footprint, for the filters after TRILINEAR (the others' arrays lack it). */
ANISO__PRIVATE void aniso__chunk_footprint(const aniso__chunk_arrays *B, int k, aniso__footprint *f) {
  f->at = B->at[k];
  f->bt = B->bt[k];
  f->ct = B->ct[k];
  f->lmin = B->lmin[k];
  f->major2 = B->major2[k];
  f->minor2 = B->minor2[k];
  f->unbounded = (int)((B->unbounded >> k) & 1u);
}

/* A chunk's ellipses as its lanes load them, ANISO__VD at a time (aniso__vd_load4_float): e itself where its
   pixels fill whole groups of lanes, else a copy in own whose lanes past n take the invalid ellipse (zeros).
   With no map, the caller's coordinates into B. */
ANISO__INLINE const aniso_ellipse *aniso__lane_ellipses_of(const aniso__coords *src, int n, const aniso_ellipse *e,
                                                           aniso_ellipse *own, aniso__chunk_arrays *B) {
  int k, lanes = (n + ANISO__VD - 1) / ANISO__VD * ANISO__VD;
  for (k = 0; !src->map && k < lanes; k++) {
    int in = k < n;
    B->u[k] = in ? (double)src->u[k] : 0.0;
    B->v[k] = in ? (double)src->v[k] : 0.0;
  }
  if (n == lanes) return e;
  memcpy(own, e, (size_t)n * sizeof *e);
  memset(own + n, 0, (size_t)(lanes - n) * sizeof *e);
  return own;
}

/* The lanes whose footprint is valid, as aniso__prepare tests it: Dn and F positive, A and C
   not negative, lmax positive, and every value finite (x - x is 0, not NaN: their sum is 0 where
   all are finite, NaN where one is not, so one comparison tests them all). A, B and C are finite
   where lmax is: an infinite or NaN coefficient makes lmax infinite or NaN, and float ones cannot
   overflow it in double (at, bt and ct are at most A, B and C, the inverse sides at most 1). */
ANISO__INLINE aniso__md aniso__lanes_valid(aniso__vd dn, aniso__vd uu, aniso__vd vv, aniso__vd A, aniso__vd C,
                                          aniso__vd F, aniso__vd lmax) {
  const aniso__vd zero = aniso__vd_set1(0.0), one = aniso__vd_set1(1.0);
  aniso__vd nan = aniso__vd_add(aniso__vd_add(aniso__vd_sub(uu, uu), aniso__vd_sub(vv, vv)),
                                aniso__vd_add(aniso__vd_sub(F, F), aniso__vd_sub(lmax, lmax)));
  aniso__md ok = aniso__md_and(aniso__vd_gt(dn, zero), aniso__vd_gt(F, zero));
  ok = aniso__md_and(ok, aniso__md_and(aniso__vd_ge(A, zero), aniso__vd_ge(C, zero)));
  return aniso__md_and(ok, aniso__md_and(aniso__vd_gt(lmax, zero), aniso__vd_gt(one, nan)));
}

/* The map's terms in lanes (zeros but i with no map), those of y times the centre y of the chunk's row
   (aniso_map_uv's products), and the centres x of its first lanes. */
typedef struct aniso__lane_map {
  aniso__vd a, by, c, d, ey, f, g, hy, i, x;
} aniso__lane_map;
ANISO__INLINE void aniso__lane_map_of(const aniso__coords *src, aniso__lane_map *L) {
  static const aniso_map none = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0};
  const aniso_map *m = src->map ? src->map : &none;
  const double y = src->y + 0.5;
  L->a = aniso__vd_set1(m->a);
  L->by = aniso__vd_set1(m->b * y);
  L->c = aniso__vd_set1(m->c);
  L->d = aniso__vd_set1(m->d);
  L->ey = aniso__vd_set1(m->e * y);
  L->f = aniso__vd_set1(m->f);
  L->g = aniso__vd_set1(m->g);
  L->hy = aniso__vd_set1(m->h * y);
  L->i = aniso__vd_set1(m->i);
  /* x + k + 0.5, the lanes' centres, stepped by ANISO__VD: the integers' sums are exact */
  L->x = aniso__vd_add(aniso__vd_add(aniso__vd_set1((double)src->x), aniso__vd_iota()), aniso__vd_set1(0.5));
}

/* Dn at the centres X, and their u and v, from the map as aniso_map_uv computes them. */
ANISO__INLINE aniso__vd aniso__lane_map_uv(const aniso__lane_map *L, aniso__vd X, aniso__vd *uu, aniso__vd *vv) {
  aniso__vd dn = aniso__vd_add(aniso__vd_add(aniso__vd_mul(L->g, X), L->hy), L->i);
  *uu = aniso__vd_div(aniso__vd_add(aniso__vd_add(aniso__vd_mul(L->a, X), L->by), L->c), dn);
  *vv = aniso__vd_div(aniso__vd_add(aniso__vd_add(aniso__vd_mul(L->d, X), L->ey), L->f), dn);
  return dn;
}
/* The same, or with no map the caller's u and v, in B from lane k, and Dn 1. */
ANISO__INLINE aniso__vd aniso__lane_uv(const aniso__coords *src, const aniso__lane_map *L, aniso__vd X,
                                       const aniso__chunk_arrays *B, int k, aniso__vd *uu, aniso__vd *vv) {
  if (src->map) return aniso__lane_map_uv(L, X, uu, vv);
  *uu = aniso__vd_load(B->u + k);
  *vv = aniso__vd_load(B->v + k);
  return aniso__vd_set1(1.0);
}

/* The lean path's coordinate phase (NEAREST and BILINEAR without ellipses): inside the
   cache's valid range of Dn every ellipse is valid, so the pixels with a footprint are those
   with finite coordinates; a pixel whose Dn is not positive (the sky) has none, ellipse or
   not. 0 where a pixel of the chunk with a positive Dn lies outside that range: the chunk
   then needs its ellipses. Else 1. */
ANISO__INLINE int aniso__lean_footprints_simd(const aniso__coords *src, int n, aniso__chunk_arrays *B) {
  const aniso__vd one = aniso__vd_set1(1.0), zero = aniso__vd_set1(0.0), step = aniso__vd_set1((double)ANISO__VD);
  const aniso__vd lo = aniso__vd_set1(src->cache->live.valid_dn[0]), hi = aniso__vd_set1(src->cache->live.valid_dn[1]);
  aniso__lane_map L; /* a span's map: the lean path has no caller's coordinates */
  aniso__vd X;
  aniso__pixels ahead = 0u, inside = 0u, finite = 0u, wanted = ((aniso__pixels)2 << (n - 1)) - 1u;
  int k, lanes = (n + ANISO__VD - 1) / ANISO__VD * ANISO__VD;
  aniso__lane_map_of(src, &L);
  for (k = 0, X = L.x; k < lanes; k += ANISO__VD, X = aniso__vd_add(X, step)) {
    aniso__vd uu, vv, dn = aniso__lane_map_uv(&L, X, &uu, &vv);
    aniso__vd_store(B->u + k, uu);
    aniso__vd_store(B->v + k, vv);
    ahead |= (aniso__pixels)aniso__md_bits(aniso__vd_gt(dn, zero)) << k;
    inside |= (aniso__pixels)aniso__md_bits(aniso__md_and(aniso__vd_gt(dn, lo), aniso__vd_gt(hi, dn))) << k;
    finite |= (aniso__pixels)aniso__md_bits(aniso__md_and(aniso__vd_gt(one, aniso__vd_sub(uu, uu)),
                                                          aniso__vd_gt(one, aniso__vd_sub(vv, vv))))
              << k;
  }
  B->unbounded = 0u;
  B->done = inside & finite & wanted;
  return !(ahead & ~inside & wanted);
}

/* The coordinate and footprint phase of a chunk in SIMD, ANISO__VD pixels at a time:
   the operations of aniso_map_uv and aniso__prepare in the same order, so the same
   values bit for bit (unless the compiler contracts a * b + c, as gcc does in GNU
   modes). Every lane runs the same code; the lanes past n see the invalid ellipse
   and are not used. The coordinates come from the map at the centres of row y from x,
   or with no map from the caller's arrays (aniso_sample_n). Only what the filter reads
   is stored (the divisions cost most): NEAREST and BILINEAR the coordinates and done,
   TRILINEAR radius2 too, the later filters all but radius2. With e NULL, the lean path's
   aniso__lean_footprints_simd and its result; else 1. */
ANISO__INLINE int aniso__footprints_simd(const aniso__coords *src, const aniso_texture *t, int n,
                                          const aniso_ellipse *e, aniso_filter filter, aniso__chunk_arrays *B) {
  aniso_ellipse own[ANISO__CHUNK];
  const aniso_ellipse *lane_e;
  aniso__lane_map L;
  double iw2 = t->inv_w * t->inv_w, ih2 = t->inv_h * t->inv_h;
  const aniso__vd zero = aniso__vd_set1(0.0), half = aniso__vd_set1(0.5);
  const aniso__vd quarter = aniso__vd_set1(0.25), iw = aniso__vd_set1(t->inv_w), ih = aniso__vd_set1(t->inv_h);
  const aniso__vd huge = aniso__vd_set1(1e30), step = aniso__vd_set1((double)ANISO__VD);
  aniso__vd X;
  aniso__pixels done = 0u, unbounded = 0u;
  int k, lanes = (n + ANISO__VD - 1) / ANISO__VD * ANISO__VD;
  if (!e) return aniso__lean_footprints_simd(src, n, B);
  lane_e = aniso__lane_ellipses_of(src, n, e, own, B);
  aniso__lane_map_of(src, &L);
  for (k = 0, X = L.x; k < lanes; k += ANISO__VD, X = aniso__vd_add(X, step)) {
    aniso__vd A, Bc, C, F, uu, vv, dn, at, bt, ct, det, hd, lmax;
    aniso__vd_load4_float((const float *)(const void *)(lane_e + k), &A, &Bc, &C, &F);
    dn = aniso__lane_uv(src, &L, X, B, k, &uu, &vv);
    at = aniso__vd_mul(aniso__vd_mul(A, iw), iw);
    bt = aniso__vd_mul(aniso__vd_mul(Bc, iw), ih);
    ct = aniso__vd_mul(aniso__vd_mul(C, ih), ih);
    det = aniso__vd_sub(aniso__vd_mul(A, C), aniso__vd_mul(aniso__vd_mul(quarter, Bc), Bc));
    det = aniso__vd_mul(aniso__vd_mul(det, aniso__vd_set1(iw2)), aniso__vd_set1(ih2));
    hd = aniso__vd_mul(half, aniso__vd_sub(at, ct));
    lmax = aniso__vd_add(
        aniso__vd_mul(half, aniso__vd_add(at, ct)),
        aniso__vd_sqrt(aniso__vd_add(aniso__vd_mul(hd, hd), aniso__vd_mul(aniso__vd_mul(quarter, bt), bt))));
    aniso__vd_store(B->u + k, uu);
    aniso__vd_store(B->v + k, vv);
    done |= (aniso__pixels)aniso__md_bits(aniso__lanes_valid(dn, uu, vv, A, C, F, lmax)) << k;
    if (filter >= ANISO_FILTER_TRILINEAR) { /* major2: F lmax / det, or F / lmax where det is not positive */
      aniso__md wide = aniso__vd_gt(det, zero);
      aniso__vd major2 =
          aniso__vd_div(aniso__vd_select(wide, aniso__vd_mul(F, lmax), F), aniso__vd_select(wide, det, lmax));
      aniso__md bounded = aniso__md_and(wide, aniso__vd_gt(huge, major2));
      if (filter == ANISO_FILTER_TRILINEAR) {
        aniso__vd_store(B->radius2 + k, aniso__vd_select(bounded, major2, aniso__vd_set1(1e300)));
        continue;
      }
      aniso__vd_store(B->at + k, at);
      aniso__vd_store(B->bt + k, bt);
      aniso__vd_store(B->ct + k, ct);
      aniso__vd_store(B->lmin + k, aniso__vd_div(det, lmax));
      aniso__vd_store(B->major2 + k, major2);
      aniso__vd_store(B->minor2 + k, aniso__vd_div(F, lmax));
      unbounded |= (aniso__pixels)(~aniso__md_bits(bounded) & ((1 << ANISO__VD) - 1)) << k;
    }
  }
  B->done = n < ANISO__CHUNK ? done & (((aniso__pixels)1 << n) - 1u) : done; /* less the tail's lanes */
  B->unbounded = unbounded;
  return 1;
}

#endif

/* ---- the level of detail --------------------------------------------------------------------- */

/* log2 of a positive normal x, to about 1e-10, without libm's slower log2 and without a
   division: x = 2^e m with m in [1, 2), and
   m = (1 + r) / inv with inv picked by m's top four bits (|r| < 1/32), so
   log2 x = e - log2(inv) + log2(1 + r), the last from five terms of its series. */
static const aniso__real aniso__log2_inv[16] = { /* 1 / (1 + (i + 1/2) / 16) */
    ANISO__R(0.9696969696969697), ANISO__R(0.9142857142857143), ANISO__R(0.8648648648648649),
    ANISO__R(0.8205128205128205), ANISO__R(0.7804878048780488), ANISO__R(0.7441860465116279),
    ANISO__R(0.7111111111111111), ANISO__R(0.6808510638297872), ANISO__R(0.6530612244897959),
    ANISO__R(0.6274509803921569), ANISO__R(0.6037735849056604), ANISO__R(0.5818181818181818),
    ANISO__R(0.5614035087719298), ANISO__R(0.5423728813559322), ANISO__R(0.5245901639344263),
    ANISO__R(0.5079365079365079)};
static const aniso__real aniso__log2_step[16] = { /* -log2 of the above */
    ANISO__R(0.044394119358453395), ANISO__R(0.12928301694496649), ANISO__R(0.2094533656289497),
    ANISO__R(0.28540221886224837), ANISO__R(0.35755200461808362), ANISO__R(0.42626475470209796),
    ANISO__R(0.49185309632967467), ANISO__R(0.55458885167763738), ANISO__R(0.61470984411520835),
    ANISO__R(0.67242534197149562), ANISO__R(0.7279204545631992), ANISO__R(0.78135971352465972),
    ANISO__R(0.83289001416474173), ANISO__R(0.88264304936184124), ANISO__R(0.93073733756288624),
    ANISO__R(0.97727992349991655)};
/* The scalar lane: aniso__real under the vector helpers' names, so that a rule written once
   on the layer (the log2 below) is also the scalar code. */
ANISO__INLINE aniso__real aniso__real_set1(aniso__real x) { return x; }
ANISO__INLINE aniso__real aniso__real_add(aniso__real a, aniso__real b) { return a + b; }
ANISO__INLINE aniso__real aniso__real_sub(aniso__real a, aniso__real b) { return a - b; }
ANISO__INLINE aniso__real aniso__real_mul(aniso__real a, aniso__real b) { return a * b; }
#if defined(ANISO_FLOAT_ONLY_ACTIVE) /* float: 8 exponent bits, 23 of mantissa */
ANISO__INLINE aniso__real aniso__real_split(aniso__real a, aniso__real *e) { /* a > 0 normal: a = 2^e m, m in [1, 2) */
  uint32_t bits;
  memcpy(&bits, &a, sizeof bits);
  *e = (aniso__real)((int)((bits >> 23) & 0xff) - 127);
  bits = (bits & 0x007fffffu) | 0x3f800000u;
  memcpy(&a, &bits, sizeof a);
  return a;
}
ANISO__INLINE aniso__real aniso__real_lookup16(const aniso__real *table, aniso__real a) { /* by mantissa bits 22-19 */
  uint32_t bits;
  memcpy(&bits, &a, sizeof bits);
  return table[(bits >> 19) & 15];
}
#else
ANISO__INLINE aniso__real aniso__real_split(aniso__real a, aniso__real *e) {
  uint64_t bits;
  memcpy(&bits, &a, sizeof bits);
  *e = (aniso__real)((int)((bits >> 52) & 0x7ff) - 1023);
  bits = (bits & UINT64_C(0x000fffffffffffff)) | UINT64_C(0x3ff0000000000000);
  memcpy(&a, &bits, sizeof a);
  return a;
}
ANISO__INLINE aniso__real aniso__real_lookup16(const aniso__real *table, aniso__real a) { /* by mantissa bits 51-48 */
  uint64_t bits;
  memcpy(&bits, &a, sizeof bits);
  return table[(bits >> 48) & 15];
}
#endif
/* One body: aniso__real_log2 (the scalar code), where the double lanes have the table
   lookup (AVX2, AVX-512) aniso__vd_log2 (aniso__pick_levels), and in float lanes
   aniso__vf_log2 (TRILINEAR's levels; S: the lanes' scalar type); ln(1 + r) = r - r^2/2 +
   r^3/3 - r^4/4 + r^5/5, grouped so that the terms overlap. */
#define ANISO__DEFINE_LOG2(P, V, S)                                                                                  \
  ANISO__INLINE V aniso__##P##_log2(V x) {                                                                     \
    V e, m = aniso__##P##_split(x, &e), r, r2, ln;                                                             \
    r = aniso__##P##_sub(aniso__##P##_mul(m, aniso__##P##_lookup16(aniso__log2_inv, m)), aniso__##P##_set1(1));   \
    r2 = aniso__##P##_mul(r, r);                                                                               \
    ln = aniso__##P##_mul(aniso__##P##_mul(r2, r),                                                             \
                          aniso__##P##_add(aniso__##P##_sub(aniso__##P##_set1((S)(1.0 / 3)),                   \
                                                            aniso__##P##_mul(aniso__##P##_set1((S)0.25), r)),  \
                                           aniso__##P##_mul(aniso__##P##_set1((S)0.2), r2)));                  \
    ln = aniso__##P##_add(aniso__##P##_sub(r, aniso__##P##_mul(aniso__##P##_set1((S)0.5), r2)), ln);           \
    return aniso__##P##_add(aniso__##P##_add(e, aniso__##P##_lookup16(aniso__log2_step, m)),                   \
                            aniso__##P##_mul(aniso__##P##_set1((S)1.4426950408889634), ln));                   \
  }
ANISO__DEFINE_LOG2(real, aniso__real, aniso__real)
#if defined(ANISO__SIMD) && ANISO__VD > 2
ANISO__DEFINE_LOG2(vd, aniso__vd, double)
#endif
#if defined(ANISO__SIMD)
ANISO__DEFINE_LOG2(vf, aniso__vf, float)
#endif

/* The level of detail of a radius in level-0 texels (given squared): its log2 plus the
   sampler's bias, clamped to the sampler's bounds; a radius^2 of ANISO__HUGE or more
   (infinity included) has the largest, one of ANISO__TINY or less (NaN included) the least. */
ANISO__INLINE aniso__real aniso__lod_of(const aniso__params *p, aniso__real radius2) {
  aniso__real lod = radius2 >= ANISO__HUGE  ? ANISO__R(1e9)
                    : radius2 > ANISO__TINY ? ANISO__R(0.5) * aniso__real_log2(radius2)
                                            : ANISO__R(-1e9);
  lod += p->lod_bias;
  return lod < p->min_lod ? p->min_lod : lod > p->max_lod ? p->max_lod : lod;
}

/* The level choice (aniso__pick_levels makes it for many pixels): the level of detail of a
   radius given squared, clamped to the pyramid; *frac is the weight of the next coarser
   level. Inline where a loop makes it per pixel (TRILINEAR's lean levels). plain: the
   sampler leaves the log2 of a radius over 1 as it is within the pyramid (aniso__lod_plain),
   so the same level without its terms. */
ANISO__INLINE int aniso__pick_level_of(const aniso_texture *t, const aniso__params *p, aniso__real radius2, int plain,
                                       float *frac) {
  aniso__real lod;
  int l;
  *frac = 0.0f;
  if (!(radius2 > 1) && (plain || (p->lod_bias <= 0 && p->min_lod <= 0))) return 0; /* magnified: level 0 */
  lod = !plain                     ? aniso__lod_of(p, radius2)
        : radius2 >= ANISO__HUGE ? ANISO__R(1e9)
                                   : ANISO__R(0.5) * aniso__real_log2(radius2);
  if (!(lod > 0)) return 0;
  if (lod >= (aniso__real)(t->levels - 1)) return t->levels - 1;
  l = (int)lod;
  *frac = (float)(lod - (aniso__real)l);
  return l;
}
ANISO__INLINE int aniso__pick_level_inline(const aniso_texture *t, const aniso__params *p, aniso__real radius2,
                                           float *frac) {
  return aniso__pick_level_of(t, p, radius2, 0, frac);
}
/* Whether the sampler leaves a level of detail over 0 as it is within t's pyramid: no bias, the bounds outside it. */
ANISO__INLINE int aniso__lod_plain(const aniso_texture *t, const aniso__params *p) {
  return p->lod_bias == 0 && p->min_lod <= 0 && p->max_lod >= (aniso__real)(t->levels - 1);
}
ANISO__PRIVATE int aniso__pick_level(const aniso_texture *t, const aniso__params *p, aniso__real radius2, float *frac) {
  return aniso__pick_level_inline(t, p, radius2, frac);
}

/* The mag filter's test: 1 where ellipse (A, B, C, F) is magnified, GL's rule:
   clamp(log2(major radius) + lod_bias, min_lod, max_lod) <= 0, the major radius in
   level-0 texels as TRILINEAR's (an unbounded footprint: the largest level of detail);
   no footprint: 0 (the filter rejects it either way). */
ANISO__PRIVATE int aniso__magnified(const aniso_texture *t, const aniso__params *p, aniso__real A, aniso__real B,
                                    aniso__real C, aniso__real F) {
  aniso__footprint fp;
  if (!isfinite(A) || !isfinite(B) || !isfinite(C) || !isfinite(F) ||
      !aniso__footprint_of(t, A, B, C, F, ANISO_FILTER_TRILINEAR, &fp))
    return 0;
  return !(aniso__lod_of(p, fp.unbounded ? ANISO__HUGE : fp.major2) > 0);
}

#if defined(ANISO__SIMD)
/* aniso__pick_level for n pixels (a multiple of ANISO__VD), ANISO__VD at a time where
   there are 4 lanes or more: the same operations, aniso__real_log2's included, so the same
   levels and weights. The lanes the scalar code keeps from aniso__real_log2 (too large, too
   small, NaN) take log2(1). At 2 lanes (SSE2, NEON) the scalar loop, the faster there. */
ANISO__PRIVATE void aniso__pick_levels(const aniso_texture *t, const aniso__params *p, const double *radius2, int n,
                                       int *level, float *frac) {
#if ANISO__VD == 2
  int k;
  for (k = 0; k < n; k++) level[k] = aniso__pick_level_inline(t, p, radius2[k], &frac[k]);
#else
  const aniso__vd zero = aniso__vd_set1(0.0), one = aniso__vd_set1(1.0), half = aniso__vd_set1(0.5);
  const aniso__vd huge = aniso__vd_set1(1e300), tiny = aniso__vd_set1(1e-300), top = aniso__vd_set1(t->levels - 1.0);
  const aniso__vd least = aniso__vd_set1(p->min_lod), most = aniso__vd_set1(p->max_lod);
  int magnified = p->lod_bias <= 0.0 && p->min_lod <= 0.0, k;
  for (k = 0; k + ANISO__VD <= n; k += ANISO__VD) {
    aniso__vd x = aniso__vd_load(radius2 + k), lod, l, f;
    aniso__md big = aniso__vd_ge(x, huge), normal = aniso__vd_gt(x, tiny), inside, last;
    if (magnified && !aniso__md_bits(aniso__vd_gt(x, one))) { /* the shortcut, for all lanes */
      aniso__vd_store_int(level + k, zero);
      aniso__vd_store_float(frac + k, zero);
      continue;
    }
    lod = aniso__vd_log2(aniso__vd_select(normal, aniso__vd_select(big, one, x), one)); /* normal lanes only */
    lod = aniso__vd_select(big, aniso__vd_set1(1e9),
                           aniso__vd_select(normal, aniso__vd_mul(half, lod), aniso__vd_set1(-1e9)));
    lod = aniso__vd_add(lod, aniso__vd_set1(p->lod_bias));
    lod = aniso__vd_select(aniso__vd_gt(least, lod), least, aniso__vd_select(aniso__vd_gt(lod, most), most, lod));
    inside = aniso__vd_gt(lod, zero); /* !(lod > 0): level 0 */
    if (magnified) inside = aniso__md_and(inside, aniso__vd_gt(x, one));
    last = aniso__vd_ge(lod, top);
    l = aniso__vd_floor(lod);
    f = aniso__vd_select(inside, aniso__vd_select(last, zero, aniso__vd_sub(lod, l)), zero);
    aniso__vd_store_int(level + k, aniso__vd_select(inside, aniso__vd_select(last, top, l), zero));
    aniso__vd_store_float(frac + k, f);
  }
#endif
}
#endif

/* ---- the filters: their results, their plans ------------------------------------------------- */

/* A filter's result in stored units to linear out: clamped to the texels' range and the border's (the
   rounding of a sum may cross it, and 2^k times a crossing FLT_MAX / 2^k overflows),
   then times the texture's unit (the one multiply of the 16-bit storage). held: the range and the unit as a loop
   holds them in registers (its stores to out would reload them from p and t: they could alias). */
ANISO__INLINE void aniso__store_linear_held(aniso__v4 r, aniso__v4 most, aniso__v4 least, aniso__v4 unit, float *out) {
  aniso__v4_store(out, aniso__v4_mul(aniso__v4_max(aniso__v4_min(r, most), least), unit));
}
ANISO__INLINE void aniso__store_linear(const aniso_texture *t, const aniso__params *p, aniso__v4 r, float *out) {
  aniso__store_linear_held(r, aniso__v4_load(p->most), aniso__v4_load(p->least), aniso__v4_set1(t->unit), out);
}
/* A channel whose border was clamped to +-ANISO__LARGEST_STORED: r between the texels'
   edge on the border's side and the clamped border is the border's share a of the
   footprint, about, so out is (1 - a) edge + a border in linear units (the border
   itself where only the border is read), within the hull of the texels and the border. */
ANISO__PRIVATE void aniso__huge_border_linear(const aniso_texture *t, const aniso__params *p, float *out) {
  float in[4];
  int c;
  for (c = 0; c < 4; c++) in[c] = out[c] / t->unit; /* back to stored units: the share is approximate anyway */
  for (c = 0; c < 4; c++) {
    float b = p->border_stored[c], edge = b > 0.0f ? t->most[c] : t->least[c], x = edge * t->unit, y = p->border[c];
    float d = b - edge, a, o;
    if (!(p->huge_border >> c & 1) || (b > 0.0f ? in[c] <= edge : in[c] >= edge)) continue;
    a = d != 0.0f ? (in[c] - edge) / d : 1.0f;
    o = a >= 1.0f ? y : (1.0f - a) * x + a * y;
    out[c] = o < fminf(x, y) ? fminf(x, y) : o > fmaxf(x, y) ? fmaxf(x, y) : o;
  }
}

/* EWA: the level's Gaussian over Q(ds, dt) = (c ds^2 - 2 b ds dt + a dt^2) / det <= 1
   (ds, dt in the level's texels from the centre), the inverse of the covariance
   [a b; b c]. It is walked in lines (rows, or columns where the ellipse is taller than
   wide, so that there are fewer lines). Along a row Q is a parabola,
   Q = A (ds - slope dt)^2 + dt^2 / c with A = c / det, slope = b / c (for columns swap
   a and c, ds and dt): that gives each line's exact extent, and a Q that never cancels. */
typedef struct aniso__ewa_shape {
  aniso__real a, b, c, det; /* the covariance, reconstruction included */
  aniso__real rs, rt, root; /* half extents sqrt(a), sqrt(c); sqrt(det), area / pi */
  int by_column;       /* walk columns */
  float across;        /* the variance across the lines: c for rows, a for columns */
  float A;             /* across / det */
  float slope;         /* b / across: how far a line's middle moves per line */
  float width;         /* sqrt(det) / across: a line's half width over sqrt(across - d^2) */
  float inv_across;    /* 1 / across */
} aniso__ewa_shape;

/* The axes EWA keeps: squared, in level-0 texels, the major along (cs, ct). */
typedef struct aniso__ewa_axes { aniso__real major2, minor2, cs, ct; } aniso__ewa_axes;

/* A pixel's filtering, decided before any texel is read: which levels, and what is read
   there. A span plans all pixels of a chunk before it reads any texel. A plan is made
   in two halves about its level choice (aniso__plan_start, aniso__plan_finish), so that
   a span can pick the levels of a chunk's pixels together. */
typedef struct aniso__plan {
  int level;             /* the finer level */
  float frac;            /* the weight of level + 1 (0: level alone) */
  int probes;            /* ANISOTROPIC: how many along (mu, mv); 0: one trilinear probe */
  int unbounded;         /* EWA: the footprint covers the texture: the last level's texel */
  aniso__real mu, mv;         /* ANISOTROPIC: the line of probes, normalized units */
  float step2;           /* EWA_FAST: (probe spacing / major radius)^2 */
  aniso__ewa_axes axes;  /* EWA: the kept ellipse */
  aniso__ewa_shape shape; /* EWA: it on the finer level */
} aniso__plan;

/* ---- NEAREST, BILINEAR, TRILINEAR ------------------------------------------------------------ */

/* The offset (as aniso__texel_at's) of the texel nearest (u, v) on level L, wrapped;
   ANISO__BORDER where it lies beyond a border edge. */
#define ANISO__BORDER ((size_t)-1)
ANISO__PRIVATE size_t aniso__nearest_at(const aniso__level *L, const aniso__params *p, aniso__real u, aniso__real v) {
  int wi = aniso__nearest_index(u, L->w, p->wrap_u), wj = aniso__nearest_index(v, L->h, p->wrap_v);
  return wi < 0 || wj < 0 ? ANISO__BORDER : ((size_t)wj * (size_t)L->w + (size_t)wi) * 4;
}

/* Writes the texel at offset k of level 0 in linear units; the border colour exactly
   as given, not through the stored units. */
ANISO__INLINE void aniso__nearest_out(const aniso_texture *t, const aniso__params *p, size_t k, float out[4]) {
  if (k == ANISO__BORDER) memcpy(out, p->border, sizeof p->border);
  else aniso__v4_store(out, aniso__v4_mul(aniso__texel_at(&t->level[0], k), aniso__v4_set1(t->unit)));
}

/* What bilinear at (s, r) reads (in the level's texels, texel (i, j)'s centre at
   (i, j)): four texels (offsets as aniso__texel_at's: i0 j0, i1 j0, i0 j1, i1 j1) and
   the weights of the second column and row; border: bit k set where tap k lies beyond
   a border edge and reads fill (the border colour in stored units) instead. */
typedef struct aniso__texel_quad {
  size_t at[4];
  float a, b;
  unsigned border;
  const float *fill;
} aniso__texel_quad;

ANISO__INLINE void aniso__bilinear_taps(const aniso__level *L, const aniso__params *p, aniso__real s, aniso__real r,
                                        aniso__texel_quad *k) {
  aniso__real fs = aniso__floor(s), fr = aniso__floor(r);
  int i0 = (int)fs, j0 = (int)fr, i1 = i0 + 1, j1 = j0 + 1;
  size_t w = (size_t)L->w;
  k->a = (float)(s - fs);
  k->b = (float)(r - fr);
  k->border = 0u;
  if (i0 < 0 || i1 >= L->w) {
    i0 = aniso__wrap_index(i0, L->w, p->wrap_u);
    i1 = aniso__wrap_index(i1, L->w, p->wrap_u);
  }
  if (j0 < 0 || j1 >= L->h) {
    j0 = aniso__wrap_index(j0, L->h, p->wrap_v);
    j1 = aniso__wrap_index(j1, L->h, p->wrap_v);
  }
  if ((i0 | i1 | j0 | j1) < 0) { /* a border edge: those taps read the border colour */
    k->border =
        (unsigned)((i0 < 0 || j0 < 0) | (i1 < 0 || j0 < 0) << 1 | (i0 < 0 || j1 < 0) << 2 | (i1 < 0 || j1 < 0) << 3);
    k->fill = p->border_stored;
    i0 = i0 < 0 ? 0 : i0;
    i1 = i1 < 0 ? 0 : i1;
    j0 = j0 < 0 ? 0 : j0;
    j1 = j1 < 0 ? 0 : j1;
  }
  k->at[0] = ((size_t)j0 * w + (size_t)i0) * 4;
  k->at[1] = ((size_t)j0 * w + (size_t)i1) * 4;
  k->at[2] = ((size_t)j1 * w + (size_t)i0) * 4;
  k->at[3] = ((size_t)j1 * w + (size_t)i1) * 4;
}

/* Bilinear of four texels: the lerp along the row, then across (aniso__v4_lerp's
   arithmetic), each weight broadcast once (the faster form in the scalar build). */
ANISO__INLINE aniso__v4 aniso__bilinear4(aniso__v4 p00, aniso__v4 p10, aniso__v4 p01, aniso__v4 p11, float a, float b) {
  aniso__v4 fa = aniso__v4_set1(a), ga = aniso__v4_set1(1.0f - a);
  aniso__v4 top = aniso__v4_madd(p10, fa, aniso__v4_mul(p00, ga)),
            bottom = aniso__v4_madd(p11, fa, aniso__v4_mul(p01, ga));
  return aniso__v4_madd(bottom, aniso__v4_set1(b), aniso__v4_mul(top, aniso__v4_set1(1.0f - b)));
}

/* Tap k's texel, or the border colour. */
ANISO__PRIVATE aniso__v4 aniso__tap(const aniso__level *L, const aniso__texel_quad *k, int n) {
  return (k->border >> n) & 1u ? aniso__v4_load(k->fill) : aniso__texel_at(L, k->at[n]);
}

/* The taps' value; the storage is tested once for the four texels. */
ANISO__INLINE aniso__v4 aniso__bilinear_value(const aniso__level *L, const aniso__texel_quad *k) {
  if (k->border)
    return aniso__bilinear4(aniso__tap(L, k, 0), aniso__tap(L, k, 1), aniso__tap(L, k, 2), aniso__tap(L, k, 3), k->a,
                            k->b);
  if (L->texels16) {
    const unsigned short *q = L->texels16;
    return aniso__bilinear4(aniso__v4_load16(q + k->at[0]), aniso__v4_load16(q + k->at[1]),
                            aniso__v4_load16(q + k->at[2]), aniso__v4_load16(q + k->at[3]), k->a, k->b);
  } else if (L->texels) {
    const float *q = L->texels;
    return aniso__bilinear4(aniso__v4_load(q + k->at[0]), aniso__v4_load(q + k->at[1]), aniso__v4_load(q + k->at[2]),
                            aniso__v4_load(q + k->at[3]), k->a, k->b);
  } else if (L->rgb565) {
    return aniso__bilinear4(aniso__texel565(L, k->at[0]), aniso__texel565(L, k->at[1]), aniso__texel565(L, k->at[2]),
                            aniso__texel565(L, k->at[3]), k->a, k->b);
  } else {
    return aniso__bilinear4(aniso__texel8(L, k->at[0]), aniso__texel8(L, k->at[1]), aniso__texel8(L, k->at[2]),
                            aniso__texel8(L, k->at[3]), k->a, k->b);
  }
}

/* The same where no wrap is needed: texel (i0, j0) at offset at, the others beside it. */
ANISO__INLINE aniso__v4 aniso__bilinear_at(const aniso__level *L, size_t at, float a, float b) {
  aniso__texel_quad k;
  k.at[0] = at;
  k.at[1] = at + 4;
  k.at[2] = at + 4 * (size_t)L->w;
  k.at[3] = k.at[2] + 4;
  k.a = a;
  k.b = b;
  k.border = 0u;
  return aniso__bilinear_value(L, &k);
}

#if defined(ANISO__SIMD)

/* The sides of the levels of ANISO__VD lanes, and their reciprocals. */
typedef struct aniso__lane_sides {
  aniso__vd w, h, iw, ih; /* each lane's level is w x h texels; iw = 1 / w, ih = 1 / h */
} aniso__lane_sides;

/* Where the taps of ANISO__VD lanes go: the texel numbers of tap k at at + k stride, the
   fractions between the taps at a and b (a float a lane each). */
typedef struct aniso__tap_slots {
  int *at;
  int stride;
  float *a, *b;
} aniso__tap_slots;

/* Where bilinear reads at (s, r) (ANISO__VD lanes, in texels of the levels of sides)
   take their four taps, as aniso__bilinear_taps finds them: the texel numbers of
   (i0, j0), (i1, j0), (i0, j1) and (i1, j1), wrapped, as taps 0 to 3 of slots, and the
   fractions; where no lane wraps, only tap 0 (the others are beside it:
   aniso__bilinear_at), and *spread is 0, else a bit per lane. Returns the lanes left to
   the scalar taps: a tap across a border edge, a position 2^30 texels out, all where
   texel numbers may pass an int. */
ANISO__INLINE int aniso__bilinear_taps_simd(const aniso__params *p, aniso__vd s, aniso__vd r,
                                            const aniso__lane_sides *sides, int numbered,
                                            const aniso__tap_slots *slots, int *spread) {
  const aniso__vd w = sides->w, h = sides->h;
  int *at = slots->at, stride = slots->stride;
  const aniso__vd zero = aniso__vd_set1(0.0), one = aniso__vd_set1(1.0), far = aniso__vd_set1(1073741824.0);
  const aniso__vd near = aniso__vd_set1(-1073741824.0);
  aniso__vd fs = aniso__vd_floor(s), fr = aniso__vd_floor(r), i0, i1, j0, j1;
  aniso__md off0, off1, ok;
  aniso__md in = aniso__md_and(aniso__md_and(aniso__vd_ge(fs, zero), aniso__vd_gt(aniso__vd_sub(w, one), fs)),
                               aniso__md_and(aniso__vd_ge(fr, zero), aniso__vd_gt(aniso__vd_sub(h, one), fr)));
  int all = (1 << ANISO__VD) - 1;
  aniso__vd_store_float(slots->a, aniso__vd_sub(s, fs));
  aniso__vd_store_float(slots->b, aniso__vd_sub(r, fr));
  if (aniso__md_bits(in) == all) { /* no wrap, the usual case: one texel number a lane */
    aniso__vd_store_int(at, aniso__vd_add(aniso__vd_mul(fr, w), fs));
    *spread = 0;
    return numbered ? 0 : all;
  }
  ok = aniso__md_and(aniso__md_and(aniso__vd_gt(far, s), aniso__vd_gt(s, near)),
                     aniso__md_and(aniso__vd_gt(far, r), aniso__vd_gt(r, near))); /* and not NaN */
  if (p->wrap_u == ANISO_WRAP_BORDER)
    ok = aniso__md_and(ok, aniso__md_and(aniso__vd_ge(fs, zero), aniso__vd_gt(aniso__vd_sub(w, one), fs)));
  if (p->wrap_v == ANISO_WRAP_BORDER)
    ok = aniso__md_and(ok, aniso__md_and(aniso__vd_ge(fr, zero), aniso__vd_gt(aniso__vd_sub(h, one), fr)));
  aniso__vd_wrap2(fs, w, sides->iw, p->wrap_u, 0, &i0, &i1, &off0, &off1); /* ok holds the border's tests */
  aniso__vd_wrap2(fr, h, sides->ih, p->wrap_v, 0, &j0, &j1, &off0, &off1);
  j0 = aniso__vd_select(ok, aniso__vd_mul(j0, w), zero); /* the scalar taps' lanes: texel 0, a real texel */
  j1 = aniso__vd_select(ok, aniso__vd_mul(j1, w), zero);
  i0 = aniso__vd_select(ok, i0, zero);
  i1 = aniso__vd_select(ok, i1, zero);
  aniso__vd_store_int(at, aniso__vd_add(j0, i0));
  aniso__vd_store_int(at + stride, aniso__vd_add(j0, i1));
  aniso__vd_store_int(at + 2 * stride, aniso__vd_add(j1, i0));
  aniso__vd_store_int(at + 3 * stride, aniso__vd_add(j1, i1));
  *spread = all;
  return (numbered ? ~aniso__md_bits(ok) : ~0) & all;
}

/* Bilinear of the taps that aniso__bilinear_taps_simd numbered (tap k at at[k * stride], or the
   others beside the first where spread is 0). */
ANISO__INLINE aniso__v4 aniso__bilinear_numbered(const aniso__level *L, const int *at, int stride, float a, float b,
                                                 int spread) {
  aniso__texel_quad k;
  if (!spread) return aniso__bilinear_at(L, 4 * (size_t)at[0], a, b);
  k.at[0] = 4 * (size_t)at[0];
  k.at[1] = 4 * (size_t)at[stride];
  k.at[2] = 4 * (size_t)at[2 * stride];
  k.at[3] = 4 * (size_t)at[3 * stride];
  k.a = a;
  k.b = b;
  k.border = 0u;
  return aniso__bilinear_value(L, &k);
}
#endif

ANISO__INLINE aniso__v4 aniso__bilinear_inline(const aniso__level *L, const aniso__params *p, aniso__real s,
                                               aniso__real r) {
  aniso__texel_quad k;
  aniso__bilinear_taps(L, p, s, r, &k);
  return aniso__bilinear_value(L, &k);
}

/* Bilinear at (u, v); inlined into trilinear, so that its two levels overlap. */
ANISO__INLINE aniso__v4 aniso__bilinear_uv(const aniso__level *L, const aniso__params *p, aniso__real u,
                                           aniso__real v) {
  return aniso__bilinear_inline(L, p, aniso__texel_centre_inline(u, L->w, p->wrap_u, 1.0),
                                aniso__texel_centre_inline(v, L->h, p->wrap_v, 1.0));
}

ANISO__PRIVATE aniso__v4 aniso__bilinear(const aniso__level *L, const aniso__params *p, aniso__real u, aniso__real v) {
  return aniso__bilinear_uv(L, p, u, v);
}

/* mask_w or mask_h of the lean path for a side of n texels wrapped by mode: n - 1 where n
   is a power of two that repeats (the wrap is then a mask), else -1. */
ANISO__INLINE int aniso__lean_mask(int n, aniso_wrap mode) {
  return mode == ANISO_WRAP_REPEAT && (n & (n - 1)) == 0 ? n - 1 : -1;
}

/* The taps of bilinear on level L at (u, v) for the lean path where both sides are masks
   (the same texels and weights as the reduction to the period), straight from the
   coordinates; returns 0 where they are not, or the coordinates lie 2^22 texels out or more. */
ANISO__INLINE int aniso__lean_taps(const aniso__level *L, int mask_w, int mask_h, aniso__real u, aniso__real v,
                                   aniso__texel_quad *k) {
  const aniso__real far = ANISO__R(4194304.0);
  aniso__real s = u * (aniso__real)L->w - ANISO__R(0.5), r = v * (aniso__real)L->h - ANISO__R(0.5);
  size_t w = (size_t)L->w;
  int i0, j0, i1, j1;
  if ((mask_w | mask_h) < 0 || !(ANISO__FABS(s) < far && ANISO__FABS(r) < far)) return 0;
  i0 = aniso__ifloor(s);
  j0 = aniso__ifloor(r);
  k->a = (float)(s - (aniso__real)i0);
  k->b = (float)(r - (aniso__real)j0);
  i1 = (i0 + 1) & mask_w;
  j1 = (j0 + 1) & mask_h;
  i0 &= mask_w;
  j0 &= mask_h;
  k->border = 0u;
  k->at[0] = ((size_t)j0 * w + (size_t)i0) * 4;
  k->at[1] = ((size_t)j0 * w + (size_t)i1) * 4;
  k->at[2] = ((size_t)j1 * w + (size_t)i0) * 4;
  k->at[3] = ((size_t)j1 * w + (size_t)i1) * 4;
  return 1;
}

/* Bilinear of level L at (u, v) for the lean path: by aniso__lean_taps, else through
   aniso__bilinear (a call: the wraps' code once). */
ANISO__INLINE aniso__v4 aniso__lean_bilinear(const aniso__level *L, const aniso__params *p, int mask_w, int mask_h,
                                            aniso__real u, aniso__real v) {
  aniso__texel_quad k;
  if (!aniso__lean_taps(L, mask_w, mask_h, u, v, &k)) return aniso__bilinear(L, p, u, v);
  return aniso__bilinear_value(L, &k);
}

/* The same on level l of t, its masks found there (TRILINEAR's two levels: a call each). */
ANISO__PRIVATE aniso__v4 aniso__lean_level(const aniso_texture *t, const aniso__params *p, int l, aniso__real u,
                                           aniso__real v) {
  const aniso__level *L = &t->level[l];
  return aniso__lean_bilinear(L, p, aniso__lean_mask(L->w, p->wrap_u), aniso__lean_mask(L->h, p->wrap_v), u, v);
}

/* NEAREST's texel number at (u, v) on a level of w x h texels whose sides are masks (mask_w
   and mask_h, not negative), in *at; 0 where u w or v h lies 2^22 texels out or more. */
ANISO__INLINE size_t aniso__masked_index(aniso__real s, aniso__real q, int mask_w, int mask_h) { /* s = u w, q = v h */
  return (size_t)(aniso__ifloor(q) & mask_h) * (size_t)(mask_w + 1) + (size_t)(aniso__ifloor(s) & mask_w);
}
ANISO__INLINE int aniso__masked_texel(aniso__real u, aniso__real v, aniso__real w, aniso__real h, int mask_w,
                                      int mask_h, size_t *at) {
  const aniso__real far = ANISO__R(4194304.0);
  aniso__real s = u * w, q = v * h;
  if (!(ANISO__FABS(s) < far && ANISO__FABS(q) < far)) return 0;
  *at = aniso__masked_index(s, q, mask_w, mask_h);
  return 1;
}

/* NEAREST's offset on the lean path, as aniso__nearest_at's: by the masks where both sides have one. */
ANISO__INLINE size_t aniso__lean_nearest_at(const aniso__level *L, const aniso__params *p, int mask_w, int mask_h,
                                            aniso__real u, aniso__real v) {
  size_t at;
  return (mask_w | mask_h) >= 0 && aniso__masked_texel(u, v, (aniso__real)L->w, (aniso__real)L->h, mask_w, mask_h, &at)
             ? at * 4
             : aniso__nearest_at(L, p, u, v);
}

/* What a lean read reads: filter (a constant where inlined) NEAREST or BILINEAR on level 0,
   whose masks are mask_w and mask_h (aniso__lean_mask; NEAREST's as lean_bilinear's), or
   TRILINEAR on level l and with weight frac on l + 1 (its levels picked as aniso__plan_of
   picks them). */
typedef struct aniso__lean_read {
  aniso_filter filter;
  int mask_w, mask_h, l;
  float frac;
} aniso__lean_read;

/* The lean path's filters (THE LEAN PATH at the top), out in linear units from the
   coordinates alone (no plan; for NEAREST and BILINEAR no footprint either). */
ANISO__INLINE void aniso__lean_filter(const aniso_texture *t, const aniso__params *p, const aniso__lean_read *read,
                                      aniso__real u, aniso__real v, float *out) {
  const aniso__level *L = &t->level[0];
  const aniso_filter filter = read->filter;
  const int mask_w = read->mask_w, mask_h = read->mask_h, l = read->l;
  const float frac = read->frac;
  aniso__v4 r;
  if (filter == ANISO_FILTER_NEAREST) {
    aniso__nearest_out(t, p, aniso__lean_nearest_at(L, p, mask_w, mask_h, u, v), out);
    return;
  }
  if (filter == ANISO_FILTER_BILINEAR) {
    r = aniso__lean_bilinear(L, p, mask_w, mask_h, u, v);
  } else {
    r = aniso__lean_level(t, p, l, u, v);
    if (frac > 0.0f) r = aniso__v4_lerp(r, aniso__lean_level(t, p, l + 1, u, v), frac);
  }
  aniso__store_linear(t, p, r, out);
}

/* Bilinear on level l and, with weight frac, on level l + 1. */
ANISO__PRIVATE aniso__v4 aniso__trilinear(const aniso_texture *t, const aniso__params *p, int l, float frac,
                                          aniso__real u, aniso__real v) {
  aniso__v4 out = aniso__bilinear_uv(&t->level[l], p, u, v);
  if (frac > 0.0f) out = aniso__v4_lerp(out, aniso__bilinear_uv(&t->level[l + 1], p, u, v), frac);
  return out;
}

/* Each filter's plan up to its level choice: the squared radius whose level it reads.
   Trilinear: the levels of the major radius. */
ANISO__PRIVATE aniso__real aniso__plan_trilinear(const aniso__footprint *fp, aniso__plan *pl) {
  pl->probes = 0;
  return fp->unbounded ? ANISO__HUGE : fp->major2;
}

#if defined(ANISO__SIMD)
/* The sides of the levels of ANISO__VD pixels (aniso__lane_sides). Neighbouring pixels
   mostly share a level, and then they are one broadcast. */
ANISO__INLINE void aniso__level_sides(const aniso_texture *t, const int *level, aniso__lane_sides *sides) {
  double side[4][ANISO__VD];
  int j, same = 1;
  ANISO__UNROLL(8) for (j = 1; j < ANISO__VD; j++) same &= level[j] == level[0];
  if (same) {
    const aniso__level *L = &t->level[level[0]];
    sides->w = aniso__vd_set1(L->w);
    sides->h = aniso__vd_set1(L->h);
    sides->iw = aniso__vd_set1(L->inv_w);
    sides->ih = aniso__vd_set1(L->inv_h);
    return;
  }
  ANISO__UNROLL(8) for (j = 0; j < ANISO__VD; j++) {
    const aniso__level *L = &t->level[level[j]];
    side[0][j] = L->w;
    side[1][j] = L->h;
    side[2][j] = L->inv_w;
    side[3][j] = L->inv_h;
  }
  sides->w = aniso__vd_load(side[0]);
  sides->h = aniso__vd_load(side[1]);
  sides->iw = aniso__vd_load(side[2]);
  sides->ih = aniso__vd_load(side[3]);
}

/* What aniso__isotropic_chunk finds for its pixels on their level (m = 0) and, for
   TRILINEAR's blended pixels, the next one (m = 1): the levels and the second's weight
   frac; where each pixel reads, ANISO__VD at a time (texel numbers at, bilinear's fractions
   a and b; spread: the pixels whose four taps are not side by side); wrapped: the pixels
   whose reads take the scalar code, and their taps. The lanes' arrays start on 64-byte lines (as
   aniso__chunk_arrays'). */
typedef struct aniso__isotropic_reads {
  aniso__texel_quad taps[2][ANISO__CHUNK];
  ANISO__ALIGNED int at[2][4 * ANISO__CHUNK];
  ANISO__ALIGNED int level[2][ANISO__CHUNK];
  ANISO__ALIGNED float a[2][ANISO__CHUNK];
  ANISO__ALIGNED float b[2][ANISO__CHUNK];
  ANISO__ALIGNED float frac[ANISO__CHUNK];
  aniso__pixels wrapped[2], spread[2], blended;
} aniso__isotropic_reads;

/* The levels: TRILINEAR's of the major radius (aniso__plan_trilinear's, picked by
   aniso__pick_levels; those of pixels without a footprint are unused), level 0 for
   NEAREST and BILINEAR. */
ANISO__INLINE void aniso__isotropic_levels(const aniso_texture *t, const aniso__params *p,
                                           const aniso__chunk_arrays *B, int pad, aniso__isotropic_reads *R) {
  const aniso__vd zero = aniso__vd_set1(0.0);
  int k;
  R->wrapped[0] = R->wrapped[1] = R->spread[0] = R->spread[1] = R->blended = 0u;
  if (p->filter != ANISO_FILTER_TRILINEAR) {
    memset(R->level[0], 0, sizeof R->level[0]);
    return;
  }
  aniso__pick_levels(t, p, B->radius2, pad, R->level[0], R->frac);
  for (k = 0; k < pad; k++) R->level[1][k] = R->level[0][k] + (R->frac[k] > 0.0f);
  for (k = 0; k < pad; k += ANISO__VD)
    R->blended |= (aniso__pixels)aniso__md_bits(aniso__vd_gt(aniso__vd_load_float(R->frac + k), zero)) << k;
  R->blended &= B->done;
}

/* Where the pixels of level m read, ANISO__VD at a time, as aniso__texel_centre and
   aniso__bilinear_taps find it (the same operations, so the same values), wraps included
   (aniso__bilinear_taps_simd); a pixel whose reads cross a border edge, or NEAREST's
   across any edge, gets the scalar code's taps. */
ANISO__INLINE void aniso__isotropic_positions(const aniso_texture *t, const aniso__params *p,
                                              const aniso__chunk_arrays *B, int n, int m, aniso_filter filter,
                                              aniso__isotropic_reads *R) {
  const aniso__vd zero = aniso__vd_set1(0.0), half = aniso__vd_set1(0.5);
  const aniso_wrap wrap_u = p->wrap_u, wrap_v = p->wrap_v; /* copies: the compiler sees the stores leave them */
  aniso__lane_sides level0;
  int nearest = filter == ANISO_FILTER_NEAREST, trilinear = filter == ANISO_FILTER_TRILINEAR, k, j;
  int numbered = (double)t->w * t->h < INT_MAX; /* level 0's texel numbers, the largest, fit an int */
  /* level 0 under a minified footprint: neighbours read texels far apart, so the reads are
     announced as soon as they are known; not for trilinear, whose taps are neighbours */
  int sparse = !trilinear && numbered;
  double reach = nearest ? 0.0 : 1.0;
  level0.w = aniso__vd_set1(t->level[0].w);
  level0.h = aniso__vd_set1(t->level[0].h);
  level0.iw = aniso__vd_set1(t->inv_w);
  level0.ih = aniso__vd_set1(t->inv_h);
  for (k = 0; k < n; k += ANISO__VD) {
    int slow, *at = R->at[m] + k;
    aniso__vd s = aniso__vd_load(B->u + k), r = aniso__vd_load(B->v + k);
    aniso__lane_sides sides = level0;
    aniso__vd w, h;
    if (trilinear) aniso__level_sides(t, R->level[m] + k, &sides);
    w = sides.w;
    h = sides.h;
    /* aniso__texel_centre: repeat and mirror reduce to the period (clamp and border
       move nothing that lies inside, and the lanes far outside are the scalar code's) */
    s = aniso__vd_sub(aniso__vd_mul(aniso__vd_period(s, wrap_u), w), half);
    r = aniso__vd_sub(aniso__vd_mul(aniso__vd_period(r, wrap_v), h), half);
    if (nearest) { /* the texel floor(s + 1/2), where inside (an edge's wrap is the scalar code's) */
      aniso__vd fs = aniso__vd_floor(aniso__vd_add(s, half)), fr = aniso__vd_floor(aniso__vd_add(r, half));
      aniso__md in = aniso__md_and(aniso__md_and(aniso__vd_ge(fs, zero), aniso__vd_gt(w, fs)),
                                   aniso__md_and(aniso__vd_ge(fr, zero), aniso__vd_gt(h, fr)));
      /* texel (fs, fr) is number fr w + fs of its level (exact in double) */
      aniso__vd_store_int(at, aniso__vd_select(in, aniso__vd_add(aniso__vd_mul(fr, w), fs), zero));
      slow = (numbered ? ~aniso__md_bits(in) : ~0) & ((1 << ANISO__VD) - 1);
    } else {
      aniso__tap_slots slots;
      int apart;
      slots.at = at;
      slots.stride = ANISO__CHUNK;
      slots.a = R->a[m] + k;
      slots.b = R->b[m] + k;
      slow = aniso__bilinear_taps_simd(p, s, r, &sides, numbered, &slots, &apart);
      R->spread[m] |= (aniso__pixels)apart << k;
    }
    if (sparse) {
      ANISO__UNROLL(8) for (j = 0; j < ANISO__VD; j++) aniso__prefetch_texel(t->level, 4 * (size_t)at[j]);
    }
    slow &= (int)((B->done >> k) & ((1u << ANISO__VD) - 1));
    R->wrapped[m] |= (aniso__pixels)slow << k;
    for (j = 0; slow && j < ANISO__VD; j++) {
      const aniso__level *L = &t->level[R->level[m][k + j]];
      aniso__texel_quad *tp = &R->taps[m][k + j];
      if (!((slow >> j) & 1)) continue;
      if (nearest) {
        tp->at[0] = aniso__nearest_at(L, p, B->u[k + j], B->v[k + j]);
      } else {
        aniso__bilinear_taps(L, p, aniso__texel_centre(B->u[k + j], L->w, p->wrap_u, reach),
                             aniso__texel_centre(B->v[k + j], L->h, p->wrap_v, reach), tp);
      }
    }
  }
}

/* Pixel k's bilinear read on level m: its scalar taps where it wrapped, else its lanes'. */
ANISO__INLINE aniso__v4 aniso__isotropic_bilinear(const aniso__level *L, const aniso__isotropic_reads *R, int m,
                                                  int k) {
  if ((R->wrapped[m] >> k) & 1u) return aniso__bilinear_value(L, &R->taps[m][k]);
  return aniso__bilinear_numbered(L, R->at[m] + k, ANISO__CHUNK, R->a[m][k], R->b[m][k],
                                  (int)((R->spread[m] >> k) & 1u));
}

/* Texel number at of level L: RGBA16 where sixteen (a constant where inlined), else any storage. */
ANISO__INLINE aniso__v4 aniso__nearest_texel(const aniso__level *L, int sixteen, int at) {
  return sixteen ? aniso__v4_load16(L->texels16 + 4 * (size_t)at) : aniso__texel_at(L, 4 * (size_t)at);
}
/* NEAREST's RGBA16 texels numbered at[0] to at[n - 1] in linear units, four a step (aniso__vf_texels4_16: the
   same values as aniso__v4_load16's); returns the pixels done. */
ANISO__INLINE int aniso__nearest_lanes16(const aniso_texture *t, const int *at, int n, float *out) {
  const unsigned short *texels = t->level[0].texels16; /* a copy, which the stores to out cannot change */
  const aniso__vf unit = aniso__vf_set1(t->unit);
  int k, j;
  for (k = 0; k + 4 <= n; k += 4) {
    const unsigned short *p[4];
    aniso__vf texel[16 / ANISO__VF];
    ANISO__UNROLL(4) for (j = 0; j < 4; j++) p[j] = texels + 4 * (size_t)at[k + j];
    aniso__vf_texels4_16(p, 0, texel);
    ANISO__UNROLL(4) for (j = 0; j < 16 / ANISO__VF; j++)
      aniso__vf_store(out + 4 * k + ANISO__VF * j, aniso__vf_mul(texel[j], unit));
  }
  return k;
}
/* NEAREST's texels of a chunk in linear units: a texel lies within the texels' range, so no
   clamp (as aniso__nearest_out). A chunk whose pixels all read inside the texture, the usual
   one, has no test per pixel. */
ANISO__INLINE void aniso__nearest_reads(const aniso_texture *t, const aniso__params *p, const aniso__chunk_arrays *B,
                                        const aniso__isotropic_reads *R, int n, int sixteen, float *out) {
  const aniso__v4 unit = aniso__v4_set1(t->unit);
  const int *at = R->at[0];
  int k;
  if (!R->wrapped[0] && B->done == ((aniso__pixels)2 << (n - 1)) - 1u) {
    for (k = sixteen ? aniso__nearest_lanes16(t, at, n, out) : 0; k < n; k++)
      aniso__v4_store(out + 4 * k, aniso__v4_mul(aniso__nearest_texel(t->level, sixteen, at[k]), unit));
    return;
  }
  for (k = 0; k < n; k++) {
    if (!((B->done >> k) & 1u)) continue;
    if ((R->wrapped[0] >> k) & 1u) aniso__nearest_out(t, p, R->taps[0][k].at[0], out + 4 * k);
    else aniso__v4_store(out + 4 * k, aniso__v4_mul(aniso__nearest_texel(t->level, sixteen, at[k]), unit));
  }
}

/* BILINEAR's reads of RGBA16 level L as aniso__bilinear_reads', four pixels a step (aniso__vf_texels4_16: a
   pixel's four channels in four lanes, aniso__bilinear4's and aniso__store_linear's operations lane by lane, so the
   same values); returns the pixels done. */
ANISO__INLINE int aniso__bilinear_lanes16(const aniso_texture *t, const aniso__params *p, const aniso__level *L,
                                          const int *at, const float *a, const float *b, int n, float *out) {
  const unsigned short *row0 = L->texels16, *row1 = L->texels16 + 4 * (size_t)L->w;
  const aniso__vf one = aniso__vf_set1(1.0f), unit = aniso__vf_set1(t->unit);
  ANISO__ALIGNED float most[ANISO__VF], least[ANISO__VF];
  int k, j;
  aniso__vf high, low;
  for (k = 0; k < ANISO__VF; k++) {
    most[k] = p->most[k & 3];
    least[k] = p->least[k & 3];
  }
  high = aniso__vf_load(most);
  low = aniso__vf_load(least);
  for (k = 0; k + 4 <= n; k += 4) {
    const unsigned short *p00[4], *p10[4], *p01[4], *p11[4]; /* the taps (i0, j0), (i1, j0), (i0, j1), (i1, j1) */
    aniso__vf t00[16 / ANISO__VF], t10[16 / ANISO__VF], t01[16 / ANISO__VF], t11[16 / ANISO__VF];
    aniso__vf qa = aniso__vf_load_quad(a + k), qb = aniso__vf_load_quad(b + k);
    ANISO__UNROLL(4) for (j = 0; j < 4; j++) {
      p00[j] = row0 + 4 * (size_t)at[k + j];
      p10[j] = p00[j] + 4;
      p01[j] = row1 + 4 * (size_t)at[k + j];
      p11[j] = p01[j] + 4;
    }
    aniso__vf_texels4_16(p00, 0, t00);
    aniso__vf_texels4_16(p10, 0, t10);
    aniso__vf_texels4_16(p01, 0, t01);
    aniso__vf_texels4_16(p11, 0, t11);
    ANISO__UNROLL(4) for (j = 0; j < 16 / ANISO__VF; j++) { /* vector j: pixels k + j ANISO__VF / 4 on */
      aniso__vf fa = aniso__vf_spread4(qa, j), fb = aniso__vf_spread4(qb, j);
      aniso__vf ga = aniso__vf_sub(one, fa), gb = aniso__vf_sub(one, fb);
      aniso__vf top = aniso__vf_madd(t10[j], fa, aniso__vf_mul(t00[j], ga));
      aniso__vf bottom = aniso__vf_madd(t11[j], fa, aniso__vf_mul(t01[j], ga));
      aniso__vf r = aniso__vf_madd(bottom, fb, aniso__vf_mul(top, gb));
      aniso__vf_store(out + 4 * k + ANISO__VF * j, aniso__vf_mul(aniso__vf_max(aniso__vf_min(r, high), low), unit));
    }
  }
  return k;
}

/* BILINEAR's reads on level 0 where each pixel's four taps are neighbours from texel number at[k], its
   fractions a[k] and b[k]. */
ANISO__INLINE void aniso__bilinear_reads(const aniso_texture *t, const aniso__params *p, const int *at, const float *a,
                                         const float *b, int n, float *out) {
  const aniso__level L = t->level[0]; /* a copy, which the stores to out cannot change */
  int k;
  if (L.texels16) { /* RGBA16, the usual storage, in a loop of its own: its storage test leaves the loop */
    k = aniso__bilinear_lanes16(t, p, &L, at, a, b, n, out);
    for (; k < n; k++)
      aniso__store_linear(t, p, aniso__bilinear_at(&L, 4 * (size_t)at[k], a[k], b[k]), out + 4 * k);
  } else {
    for (k = 0; k < n; k++)
      aniso__store_linear(t, p, aniso__bilinear_at(&L, 4 * (size_t)at[k], a[k], b[k]), out + 4 * k);
  }
}

/* NEAREST, BILINEAR and TRILINEAR in SIMD builds: the levels, where each pixel reads on
   them, then the texels, pixel after pixel. */
ANISO__OUT_OF_LINE void aniso__isotropic_chunk(const aniso_texture *t, const aniso__params *p,
                                               const aniso__chunk_arrays *B, int n, float *out) {
  aniso__isotropic_reads R;
  int nearest = p->filter == ANISO_FILTER_NEAREST, k, m, pad = (n + ANISO__VD - 1) / ANISO__VD * ANISO__VD;
  aniso__isotropic_levels(t, p, B, pad, &R);
  for (m = 0; m < (R.blended ? 2 : 1); m++) /* each filter's positions compiled for it */
    if (nearest) aniso__isotropic_positions(t, p, B, n, m, ANISO_FILTER_NEAREST, &R);
    else if (p->filter == ANISO_FILTER_BILINEAR) aniso__isotropic_positions(t, p, B, n, m, ANISO_FILTER_BILINEAR, &R);
    else aniso__isotropic_positions(t, p, B, n, m, ANISO_FILTER_TRILINEAR, &R);
  if (nearest) { /* a loop each: no test of the filter per pixel */
    if (t->level[0].texels16) aniso__nearest_reads(t, p, B, &R, n, 1, out);
    else aniso__nearest_reads(t, p, B, &R, n, 0, out);
    return;
  }
  if (p->filter == ANISO_FILTER_BILINEAR && !R.wrapped[0] && !R.spread[0] &&
      B->done == ((aniso__pixels)2 << (n - 1)) - 1u) { /* the usual chunk: four neighbours a pixel, no test */
    aniso__bilinear_reads(t, p, R.at[0], R.a[0], R.b[0], n, out);
    return;
  }
  for (k = 0; k < n; k++) {
    const aniso__level *L = &t->level[R.level[0][k]];
    aniso__v4 value;
    if (!((B->done >> k) & 1u)) continue;
    value = aniso__isotropic_bilinear(L, &R, 0, k);
    if ((R.blended >> k) & 1u) value = aniso__v4_lerp(value, aniso__isotropic_bilinear(L + 1, &R, 1, k), R.frac[k]);
    aniso__store_linear(t, p, value, out + 4 * k);
  }
}

/* TRILINEAR's kernel in SIMD builds, ANISO__VF float lanes at a time. Float holds a
   level's texel numbers exactly where the texture has at most 2^24 texels (the others
   take aniso__isotropic_chunk); its coordinates are reduced to their period in double
   first, so that float keeps their fraction. */
ANISO__PRIVATE int aniso__trilinear_in_float(const aniso_texture *t) { return (double)t->w * t->h <= 16777216.0; }

/* The storage a read is compiled for (a constant at each call): 16-bit, float, or any (the
   baseline's, which the passes share: enumerators cannot take a pass's name). */
#if !defined(ANISO__PASS)
typedef enum aniso__texels_as { ANISO__TEXELS_ANY, ANISO__TEXELS_16, ANISO__TEXELS_FLOAT } aniso__texels_as;
#endif

/* Texel number at of level L, of storage as. */
ANISO__INLINE aniso__v4 aniso__texel_numbered(const aniso__level *L, aniso__texels_as as, int at) {
  size_t k = 4 * (size_t)at;
  if (as == ANISO__TEXELS_16) return aniso__v4_load16(L->texels16 + k);
  return as == ANISO__TEXELS_FLOAT ? aniso__v4_load(L->texels + k) : aniso__texel_at(L, k);
}

/* What aniso__trilinear_chunk found for its pixels: the levels (the second the first where
   a pixel reads one), texel numbers and weights of the eight taps (four a level), the
   weight of the border colour, the pixels left to the scalar code, and the pixels whose
   rows' two taps are neighbours in memory on both levels (no wrap between them). */
typedef struct aniso__trilinear_texels {
  int level[2][ANISO__CHUNK_VF], at[8][ANISO__CHUNK_VF];
  float weight[8][ANISO__CHUNK_VF], border[ANISO__CHUNK_VF];
  aniso__pixels scalar, paired;
} aniso__trilinear_texels;

/* Pixel k's taps first to first + 3 (one level's), weighted, into *sum (the first level's, first 0) or added to it:
   a row's two taps side by side (aniso__v8), where paired (16-bit texels, the two neighbours in memory) one load. */
ANISO__INLINE void aniso__level_sum(const aniso__level *L, aniso__texels_as as, const aniso__trilinear_texels *T,
                                    int first, int paired, int k, aniso__v8 *sum) {
  int j;
  ANISO__UNROLL(2) for (j = 0; j < 2; j++) {
    const int at0 = T->at[first + 2 * j][k], at1 = T->at[first + 2 * j + 1][k];
    aniso__v8 row = paired ? aniso__v8_load16_pair(L->texels16 + 4 * (size_t)at0)
                           : aniso__v8_join(aniso__texel_numbered(L, as, at0), aniso__texel_numbered(L, as, at1));
    aniso__v8 weight = aniso__v8_set2(T->weight[first + 2 * j][k], T->weight[first + 2 * j + 1][k]);
    *sum = first || j ? aniso__v8_madd(row, weight, *sum) : aniso__v8_mul(row, weight);
  }
}

/* Pixel k's two levels summed, the second's only where it has a weight (the magnified
   pixels and the last level's have none); the rows' first and second taps apart, then folded. */
ANISO__INLINE aniso__v4 aniso__trilinear_sum(const aniso_texture *t, aniso__texels_as as,
                                             const aniso__trilinear_texels *T, int paired, int k) {
  const int l0 = T->level[0][k], l1 = T->level[1][k]; /* compared as numbers: no addresses found to compare */
  aniso__v8 sum;
  aniso__level_sum(&t->level[l0], as, T, 0, paired, k, &sum);
  if (l1 != l0) aniso__level_sum(&t->level[l1], as, T, 4, paired, k, &sum);
  return aniso__v8_fold(sum);
}

/* The reads, pixel after pixel: the usual pixel (16-bit texels, paired) on one test. */
ANISO__INLINE void aniso__trilinear_reads(const aniso_texture *t, const aniso__params *p, const aniso__chunk_arrays *B,
                                          int n, const aniso__trilinear_texels *T, aniso__texels_as as, int bordered,
                                          float *out) {
  aniso__pixels usual = as == ANISO__TEXELS_16 ? B->done & ~T->scalar & T->paired : 0u;
  const aniso__v4 most = aniso__v4_load(p->most), least = aniso__v4_load(p->least), unit = aniso__v4_set1(t->unit);
  int k;
  for (k = 0; k < n; k++) {
    aniso__v4 r;
    if ((usual >> k) & 1u) {
      r = aniso__trilinear_sum(t, as, T, 1, k);
    } else if (!((B->done >> k) & 1u)) {
      continue;
    } else if ((T->scalar >> k) & 1u) {
      float frac;
      int l = aniso__pick_level(t, p, B->radius2[k], &frac);
      aniso__store_linear(t, p, aniso__trilinear(t, p, l, frac, B->u[k], B->v[k]), out + 4 * (size_t)k);
      continue;
    } else {
      r = aniso__trilinear_sum(t, as, T, 0, k);
    }
    if (bordered) r = aniso__v4_madd(aniso__v4_load(p->border_stored), aniso__v4_set1(T->border[k]), r);
    aniso__store_linear_held(r, most, least, unit, out + 4 * (size_t)k);
  }
}

/* TRILINEAR's first phase, in double, ANISO__VD pixels at a time: u and v reduced to their
   period (as aniso__texel_centre; wrap_u and wrap_v: p's, constants where inlined) and radius2,
   into float; the pixels whose radius2 float does not hold are returned, T->scalar: those with |u| or |v| of 2^30
   or more, or NaN (the scalar code's). Their lanes go on as they are (any value: the later lane phases make
   finite levels of anything, and their taps are not read): the scalar code redoes those levels and pixels. */
ANISO__INLINE aniso__pixels aniso__trilinear_coords(aniso_wrap wrap_u, aniso_wrap wrap_v, const aniso__chunk_arrays *B,
                                                    int n, aniso__trilinear_texels *T, float *u, float *v,
                                                    float *lod) {
  const aniso__vd reach = aniso__vd_set1(1073741824.0);
  int k, pad = (n + ANISO__VD - 1) / ANISO__VD * ANISO__VD, padf = (n + ANISO__VF - 1) / ANISO__VF * ANISO__VF;
  int all = (1 << ANISO__VD) - 1;
  aniso__pixels odd = 0u;
  T->scalar = 0u;
  for (k = 0; k < pad; k += ANISO__VD) {
    aniso__vd s = aniso__vd_load(B->u + k), r = aniso__vd_load(B->v + k), x = aniso__vd_load(B->radius2 + k);
    aniso__md near = aniso__md_and(aniso__vd_gt(reach, aniso__vd_abs(s)), aniso__vd_gt(reach, aniso__vd_abs(r)));
    aniso__md normal = aniso__md_and(aniso__vd_gt(x, aniso__vd_set1(1e-30)), aniso__vd_gt(aniso__vd_set1(1e30), x));
    if ((aniso__md_bits(near) & aniso__md_bits(normal)) != all) { /* rare: a lane far out or its radius odd */
      T->scalar |= (aniso__pixels)(~aniso__md_bits(near) & all) << k;
      odd |= (aniso__pixels)(~aniso__md_bits(normal) & all) << k;
    }
    aniso__vd_store_float(u + k, aniso__vd_period(s, wrap_u));
    aniso__vd_store_float(v + k, aniso__vd_period(r, wrap_v));
    aniso__vd_store_float(lod + k, x);
  }
  for (k = pad; k < padf; k++) u[k] = v[k] = 0.0f, lod[k] = 1.0f;
  return odd;
}

/* Trilinear's texel numbers on an axis that repeats with a power-of-two side n (every level's side is then
   one) and a power-of-two stride: the floored positions fs and fs + 1 wrapped, times the stride (1 along u,
   the row's w along v), as aniso__vf_wrap2 finds them but with masks, (fs mod n) stride = (fs stride) &
   ((n - 1) stride) (exact: the products are integers below 2^24). */
ANISO__INLINE void aniso__trilinear_masked(aniso__vf fs, aniso__vf n, aniso__vf stride, aniso__vi *t0, aniso__vi *t1) {
  aniso__vi first = aniso__vf_int(aniso__vf_mul(fs, stride));
  aniso__vi mask = aniso__vf_int(aniso__vf_mul(aniso__vf_sub(n, aniso__vf_set1(1.0f)), stride));
  *t0 = aniso__vi_and(first, mask);
  *t1 = aniso__vi_and(aniso__vi_add(first, aniso__vf_int(stride)), mask);
}

/* Where each pixel's two levels read (aniso__bilinear_taps' texels, wraps included) and
   their four weights each, multiplied out with the level's share, a tap beyond a border
   edge giving its weight to the border colour: float lanes over padf pixels. masked_u, masked_v:
   the axes that take aniso__trilinear_masked (they repeat: no border, nothing outside). */
ANISO__INLINE void aniso__trilinear_taps_of(const aniso_texture *t, const aniso__params *p, int masked_u, int masked_v,
                                            int padf, const float *lod, const float *frac, const float *u,
                                            const float *v, aniso__trilinear_texels *T) {
  const aniso__vf zero = aniso__vf_set1(0.0f), one = aniso__vf_set1(1.0f), half = aniso__vf_set1(0.5f);
  const aniso__vf w0 = aniso__vf_set1((float)t->w), h0 = aniso__vf_set1((float)t->h);
  int k, m, q;
  int bordered = (!masked_u && p->wrap_u == ANISO_WRAP_BORDER) || (!masked_v && p->wrap_v == ANISO_WRAP_BORDER);
  int outside_u = !masked_u && (p->wrap_u == ANISO_WRAP_CLAMP || p->wrap_u == ANISO_WRAP_BORDER);
  int outside_v = !masked_v && (p->wrap_v == ANISO_WRAP_CLAMP || p->wrap_v == ANISO_WRAP_BORDER);
  T->paired = 0u;
  for (k = 0; k < padf; k += ANISO__VF) { /* the taps */
    aniso__vf l0 = aniso__vf_load(lod + k), f = aniso__vf_load(frac + k);
    aniso__vf uu = aniso__vf_load(u + k), vv = aniso__vf_load(v + k);
    aniso__vf to_border = zero;
    int paired = (1 << ANISO__VF) - 1;
    for (m = 0; m < 2; m++) {
      aniso__vf l = m ? aniso__vf_add(l0, aniso__vf_keep(aniso__vf_gt(f, zero), one)) : l0;
      aniso__vf share = m ? f : aniso__vf_sub(one, f);
      aniso__vf w = aniso__vf_halved(w0, l), h = aniso__vf_halved(h0, l), s, r, fs, fr, a, b, i[2], j[2], wt[4];
      aniso__vi ti[2], tj[2];
      aniso__mf bi[2], bj[2];
      /* aniso__half's sides: truncated, but where masked (a power of two: an integer, or below 1) */
      if (!masked_u && !masked_v) w = aniso__vf_trunc(w);
      if (!masked_v) h = aniso__vf_trunc(h);
      w = aniso__vf_max(w, one);
      h = aniso__vf_max(h, one);
      s = aniso__vf_sub(aniso__vf_mul(uu, w), half);
      r = aniso__vf_sub(aniso__vf_mul(vv, h), half);
      /* off the texture, clamp and border read the same texels 2 texels out as further */
      if (outside_u) s = aniso__vf_min(aniso__vf_max(s, aniso__vf_set1(-2.0f)), aniso__vf_add(w, one));
      if (outside_v) r = aniso__vf_min(aniso__vf_max(r, aniso__vf_set1(-2.0f)), aniso__vf_add(h, one));
      fs = aniso__vf_floor(s);
      fr = aniso__vf_floor(r);
      a = aniso__vf_sub(s, fs);
      b = aniso__vf_sub(r, fr);
      /* texel numbers as ints, summed as ints (exact below 2^24; shorter waits than float adds) */
      bi[0] = bi[1] = bj[0] = bj[1] = aniso__vf_gt(zero, zero); /* a wrap that repeats has no border */
      if (masked_u) {
        aniso__trilinear_masked(fs, w, one, &ti[0], &ti[1]);
      } else {
        aniso__vf_wrap2(fs, w, w, p->wrap_u, 1, &i[0], &i[1], &bi[0], &bi[1]); /* reduced: inv unread */
        ti[0] = aniso__vf_int(i[0]);
        ti[1] = aniso__vf_int(i[1]);
      }
      if (masked_v) {
        aniso__trilinear_masked(fr, h, w, &tj[0], &tj[1]);
      } else {
        aniso__vf_wrap2(fr, h, h, p->wrap_v, 1, &j[0], &j[1], &bj[0], &bj[1]);
        tj[0] = aniso__vf_int(aniso__vf_mul(j[0], w));
        tj[1] = aniso__vf_int(aniso__vf_mul(j[1], w));
      }
      /* every wrap puts texel ti[1] right of ti[0] only as its neighbour, ti[0] + 1 */
      paired &= aniso__mf_bits(aniso__vi_gt(ti[1], ti[0]));
      wt[1] = aniso__vf_mul(a, aniso__vf_mul(aniso__vf_sub(one, b), share));
      wt[0] = aniso__vf_sub(aniso__vf_mul(aniso__vf_sub(one, b), share), wt[1]);
      wt[3] = aniso__vf_mul(a, aniso__vf_mul(b, share));
      wt[2] = aniso__vf_sub(aniso__vf_mul(b, share), wt[3]);
      ANISO__UNROLL(4) for (q = 0; q < 4; q++) {
        if (bordered) { /* a tap off either axis: the border's weight */
          aniso__mf off = aniso__mf_or(bi[q & 1], bj[q >> 1]);
          to_border = aniso__vf_add(to_border, aniso__vf_keep(off, wt[q]));
          wt[q] = aniso__vf_clear(off, wt[q]);
        }
        aniso__vi_store(T->at[4 * m + q] + k, aniso__vi_add(tj[q >> 1], ti[q & 1]));
        aniso__vf_store(T->weight[4 * m + q] + k, wt[q]);
      }
      aniso__vf_store_int(T->level[m] + k, l);
    }
    T->paired |= (aniso__pixels)paired << k;
    aniso__vf_store(T->border + k, to_border);
  }
}

/* TRILINEAR where aniso__trilinear_in_float: the coordinates and radii (in double), then in
   float lanes the levels (aniso__pick_level's rule, aniso__vf_log2) and the taps, then the
   reads. A pixel with |u| or |v| of 2^30 or more takes the scalar code, a radius beyond
   float's range (1e30, 1e-30) the scalar level. */
ANISO__OUT_OF_LINE void aniso__trilinear_chunk(const aniso_texture *t, const aniso__params *p,
                                               const aniso__chunk_arrays *B, int n, float *out) {
  aniso__trilinear_texels T;
  ANISO__ALIGNED float u[ANISO__CHUNK_VF], v[ANISO__CHUNK_VF], frac[ANISO__CHUNK_VF];
  ANISO__ALIGNED float lod[ANISO__CHUNK_VF]; /* radius2, then the level */
  aniso__pixels odd;
  const aniso__vf zero = aniso__vf_set1(0.0f), half = aniso__vf_set1(0.5f);
  const aniso__vf top = aniso__vf_set1((float)(t->levels - 1)), bias = aniso__vf_set1((float)p->lod_bias);
  const aniso__vf least = aniso__vf_set1((float)p->min_lod), most = aniso__vf_set1((float)p->max_lod);
  int k, padf = (n + ANISO__VF - 1) / ANISO__VF * ANISO__VF;
  int bordered = p->wrap_u == ANISO_WRAP_BORDER || p->wrap_v == ANISO_WRAP_BORDER;
  int masked_u = p->wrap_u == ANISO_WRAP_REPEAT && (t->w & (t->w - 1)) == 0;
  /* along v the stride w must be a power of two too, for (fr w) & ((h - 1) w) to be (fr mod h) w */
  int masked_v = p->wrap_v == ANISO_WRAP_REPEAT && (t->h & (t->h - 1)) == 0 && (t->w & (t->w - 1)) == 0;
  if (masked_u && masked_v) /* the usual wrap: the periods compiled for it */
    odd = aniso__trilinear_coords(ANISO_WRAP_REPEAT, ANISO_WRAP_REPEAT, B, n, &T, u, v, lod);
  else
    odd = aniso__trilinear_coords(p->wrap_u, p->wrap_v, B, n, &T, u, v, lod);
  for (k = 0; k < padf; k += ANISO__VF) { /* the levels: lod = log2(radius) + bias, clamped */
    aniso__vf l = aniso__vf_madd(aniso__vf_log2(aniso__vf_load(lod + k)), half, bias); /* lod holds radius2 */
    aniso__mf inside, last;
    l = aniso__vf_select(aniso__vf_gt(least, l), least, aniso__vf_min(l, most)); /* l is finite */
    inside = aniso__vf_gt(l, zero); /* !(lod > 0): level 0 */
    last = aniso__vf_ge(l, top);
    aniso__vf_store(frac + k, aniso__vf_keep(inside, aniso__vf_clear(last, aniso__vf_sub(l, aniso__vf_floor(l)))));
    aniso__vf_store(lod + k, aniso__vf_keep(inside, aniso__vf_select(last, top, aniso__vf_floor(l))));
  }
  odd &= B->done; /* radius2 is not set where a pixel has no footprint */
  for (k = 0; odd && k < n; k++)
    if ((odd >> k) & 1u) lod[k] = (float)aniso__pick_level(t, p, B->radius2[k], &frac[k]);
  if (masked_u && masked_v) /* the usual texture and wrap: taps compiled for them */
    aniso__trilinear_taps_of(t, p, 1, 1, padf, lod, frac, u, v, &T);
  else
    aniso__trilinear_taps_of(t, p, masked_u, masked_v, padf, lod, frac, u, v, &T);
  if (t->storage == ANISO_STORAGE_RGBA16 && !bordered) /* the usual texture and wrap: reads compiled for them */
    aniso__trilinear_reads(t, p, B, n, &T, ANISO__TEXELS_16, 0, out);
  else if (t->storage == ANISO_STORAGE_RGBA16)
    aniso__trilinear_reads(t, p, B, n, &T, ANISO__TEXELS_16, 1, out);
  else if (t->storage == ANISO_STORAGE_RGBA32F)
    aniso__trilinear_reads(t, p, B, n, &T, ANISO__TEXELS_FLOAT, bordered, out);
  else
    aniso__trilinear_reads(t, p, B, n, &T, ANISO__TEXELS_ANY, bordered, out);
}


#endif

/* ---- ANISOTROPIC and EWA_FAST: probes along the major axis ----------------------------------- */

/* A line of n bilinear probes on level l, spread evenly over the vector (mu, mv)
   (normalized units) about (u, v): probe i at (i / (n + 1) - 1/2) (mu, mv). */
typedef struct aniso__probe_line_of {
  int l, n;
  aniso__real u, v, mu, mv;
} aniso__probe_line_of;

/* The GPU rule's probe weights (all probes alike), which the scalar builds' integer reads sum
   without a multiply. */
static const float aniso__ones[ANISO_MAX_ANISOTROPY] = {
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};

#if !defined(ANISO__SIMD)
/* A plan's probes at (u, v) on its levels in integers where a span writes bytes or RGB565 (THE LEAN PATH's
   fixed-point taps and blends, defined with them), weighted (weight NULL: weights of 1) and scaled, the levels
   blended, into *out; returns 0 where those do not serve (out then untouched). */
ANISO__PRIVATE int aniso__probes_fixed_of(const aniso_texture *t, const aniso__plan *pl, aniso__real u, aniso__real v,
                                          const float *weight, float scale, aniso__v4 *out);
#endif

/* A line's probes summed with the weights and scaled: the probe positions in the level's
   texels are found once and stepped, as they stay within a few hundred texels of the centre. */
ANISO__PRIVATE aniso__v4 aniso__probe_line(const aniso_texture *t, const aniso__params *p,
                                           const aniso__probe_line_of *line, const float *weight, float scale) {
  const aniso__level *L = &t->level[line->l];
  aniso__real u = line->u, v = line->v, mu = line->mu, mv = line->mv;
  int n = line->n;
  aniso__real ms = mu * (aniso__real)L->w, mt = mv * (aniso__real)L->h, s, r, step;
  aniso__v4 sum = aniso__v4_set1(0.0f);
  int i;
  if (L->w == 1 && L->h == 1) return aniso__texel(L, 0, 0); /* the last level: its one texel, however long the line */
  s = aniso__texel_centre(u, L->w, p->wrap_u, ANISO__R(0.5) * ANISO__FABS(ms) + 1);
  r = aniso__texel_centre(v, L->h, p->wrap_v, ANISO__R(0.5) * ANISO__FABS(mt) + 1);
  step = 1 / (aniso__real)(n + 1); /* a multiply per probe, not a division */
  for (i = 1; i <= n; i++) {
    aniso__real o = (aniso__real)i * step - ANISO__R(0.5);
    sum = aniso__v4_madd(aniso__bilinear_inline(L, p, s + o * ms, r + o * mt), aniso__v4_set1(weight[i - 1]), sum);
  }
  return aniso__v4_mul(sum, aniso__v4_set1(scale));
}

#if defined(ANISO__SIMD)
/* The same in SIMD builds, in two steps that a chunk can also take for all its pixels
   at once (aniso__probe_chunk). First the taps of the n probes of level l, ANISO__VD at a
   time (the operations above and aniso__bilinear_taps', so the same values): probe i's in
   lane i of to (as aniso__bilinear_taps_simd says in *spread, a bit a probe); returns the
   probes left to the scalar taps (those across a border edge), a bit each. */
ANISO__PRIVATE unsigned long long aniso__probe_taps(const aniso_texture *t, const aniso__params *p,
                                                    const aniso__probe_line_of *line, const aniso__tap_slots *to,
                                                    unsigned long long *spread) {
  static const double lane[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  const aniso__level *L = &t->level[line->l];
  const int n = line->n;
  double ms = line->mu * L->w, mt = line->mv * L->h;
  double s0 = aniso__texel_centre_inline(line->u, L->w, p->wrap_u, 0.5 * fabs(ms) + 1.0);
  double r0 = aniso__texel_centre_inline(line->v, L->h, p->wrap_v, 0.5 * fabs(mt) + 1.0);
  const aniso__vd half = aniso__vd_set1(0.5), vstep = aniso__vd_set1(1.0 / (n + 1));
  const aniso__vd vs0 = aniso__vd_set1(s0), vr0 = aniso__vd_set1(r0), vms = aniso__vd_set1(ms),
                  vmt = aniso__vd_set1(mt);
  aniso__lane_sides sides;
  aniso__tap_slots slots;
  int numbered = (double)t->w * t->h < INT_MAX, i;
  unsigned long long slow = 0u;
  *spread = 0u;
  sides.w = aniso__vd_set1(L->w);
  sides.h = aniso__vd_set1(L->h);
  sides.iw = aniso__vd_set1(L->inv_w);
  sides.ih = aniso__vd_set1(L->inv_h);
  slots.stride = to->stride;
  for (i = 0; i < n; i += ANISO__VD) {
    aniso__vd o =
        aniso__vd_sub(aniso__vd_mul(aniso__vd_add(aniso__vd_set1((double)i), aniso__vd_load(lane)), vstep), half);
    aniso__vd s = aniso__vd_add(vs0, aniso__vd_mul(o, vms)), r = aniso__vd_add(vr0, aniso__vd_mul(o, vmt));
    int apart;
    slots.at = to->at + i;
    slots.a = to->a + i;
    slots.b = to->b + i;
    slow |= (unsigned long long)aniso__bilinear_taps_simd(p, s, r, &sides, numbered, &slots, &apart) << i;
    *spread |= (unsigned long long)apart << i;
  }
  return n < 64 ? slow & ((1ull << n) - 1u) : slow;
}

/* Then the reads: the weighted sum of n probes whose taps are all numbered. */
ANISO__INLINE aniso__v4 aniso__probe_sum(const aniso__level *L, int n, const int *at, int stride, const float *a,
                                         const float *b, unsigned long long spread, const float *weight) {
  aniso__v4 sum = aniso__v4_set1(0.0f);
  int i;
  for (i = 0; i < n; i++)
    sum = aniso__v4_madd(aniso__bilinear_numbered(L, at + i, stride, a[i], b[i], (int)((spread >> i) & 1u)),
                         aniso__v4_set1(weight[i]), sum);
  return sum;
}

ANISO__PRIVATE aniso__v4 aniso__probe_line_simd(const aniso_texture *t, const aniso__params *p,
                                                const aniso__probe_line_of *line, const float *weight, float scale) {
  enum { most = ANISO_MAX_ANISOTROPY + ANISO__VD };
  const aniso__level *L = &t->level[line->l];
  const double u = line->u, v = line->v, mu = line->mu, mv = line->mv;
  const int n = line->n;
  int at[4 * most], i;
  float a[most], b[most];
  unsigned long long slow, spread;
  aniso__tap_slots to;
  aniso__v4 sum;
  if (L->w == 1 && L->h == 1) return aniso__texel(L, 0, 0); /* the last level: its one texel */
  to.at = at;
  to.stride = most;
  to.a = a;
  to.b = b;
  slow = aniso__probe_taps(t, p, line, &to, &spread);
  if (!slow) return aniso__v4_mul(aniso__probe_sum(L, n, at, most, a, b, spread, weight), aniso__v4_set1(scale));
  sum = aniso__v4_set1(0.0f);
  for (i = 0; i < n; i++) { /* some across a border edge */
    aniso__v4 value;
    if ((slow >> i) & 1u) {
      double o = (double)(i + 1) * (1.0 / (n + 1)) - 0.5, ms = mu * L->w, mt = mv * L->h;
      aniso__texel_quad taps;
      aniso__bilinear_taps(L, p, aniso__texel_centre(u, L->w, p->wrap_u, 0.5 * fabs(ms) + 1.0) + o * ms,
                           aniso__texel_centre(v, L->h, p->wrap_v, 0.5 * fabs(mt) + 1.0) + o * mt, &taps);
      value = aniso__bilinear_value(L, &taps);
    } else {
      value = aniso__bilinear_numbered(L, at + i, most, a[i], b[i], (int)((spread >> i) & 1u));
    }
    sum = aniso__v4_madd(value, aniso__v4_set1(weight[i]), sum);
  }
  return aniso__v4_mul(sum, aniso__v4_set1(scale));
}
#define ANISO__PROBE_LINE aniso__probe_line_simd
#else
#define ANISO__PROBE_LINE aniso__probe_line
#endif

/* A line of probes longer than this many texels of its finer level (a long footprint
   held on a fine level by max_lod or a negative lod_bias) moves to coarser levels,
   as EWA's texel bound does: probe positions then stay far inside an int. On the
   coarsest level of a short chain (a view's) the line is shortened to the bound. */
#define ANISO__PROBE_REACH 65536.0
ANISO__PRIVATE void aniso__bound_probe_line(const aniso_texture *t, aniso__plan *pl) {
  const aniso__level *L;
  aniso__real reach;
  while (pl->level < t->levels - 1 &&
         ANISO__FABS(pl->mu) * (aniso__real)t->level[pl->level].w +
                 ANISO__FABS(pl->mv) * (aniso__real)t->level[pl->level].h >
             ANISO__R(ANISO__PROBE_REACH))
    pl->level++;
  if (pl->level < t->levels - 1) return;
  pl->frac = 0.0f;
  L = &t->level[pl->level];
  reach = ANISO__FABS(pl->mu) * (aniso__real)L->w + ANISO__FABS(pl->mv) * (aniso__real)L->h;
  if (reach > ANISO__R(ANISO__PROBE_REACH) && (L->w > 1 || L->h > 1)) { /* a full chain's 1 x 1 level reads its texel */
    pl->mu *= ANISO__R(ANISO__PROBE_REACH) / reach;
    pl->mv *= ANISO__R(ANISO__PROBE_REACH) / reach;
  }
}

/* EXT_texture_filter_anisotropic: N trilinear probes spread evenly over the major axis
   M (the pixel's extent along it), at (i/(N+1) - 1/2) M, on the level of major / N.
   Their mean is the blend of each level's mean. */
ANISO__PRIVATE aniso__real aniso__plan_anisotropic(const aniso_texture *t, const aniso__params *p,
                                              const aniso__footprint *fp, aniso__plan *pl) {
  int most = aniso__ifloor(p->anisotropy), n; /* anisotropy in [1, 64] */
  aniso__real ratio, major, ds, dt;
  if (fp->unbounded) return aniso__plan_trilinear(fp, pl);
  ratio = ANISO__SQRT(fp->major2 / fp->minor2);
  major = ANISO__SQRT(fp->major2);
  n = ratio < (aniso__real)most ? -aniso__ifloor(-ratio) : most; /* ceil: ratio in [1, most) */
  if (n < 1) n = 1;
  pl->probes = n;
  aniso__major_direction(fp, &ds, &dt);
  pl->mu = major * ds * ANISO__INV_W(t);
  pl->mv = major * dt * ANISO__INV_H(t);
  return fp->major2 / ((aniso__real)n * (aniso__real)n);
}

/* The probes of a plan on its two levels, with the given weights. Weights of 1 and a
   scale of 1 / n give the GPU rule's mean, exactly as a sum and a division would. */
ANISO__PRIVATE aniso__v4 aniso__probes(const aniso_texture *t, const aniso__params *p, const aniso__plan *pl,
                                       aniso__real u, aniso__real v, const float *weight, float scale) {
  aniso__probe_line_of line;
  aniso__v4 out;
  if (pl->probes == 0) return aniso__trilinear(t, p, pl->level, pl->frac, u, v);
#if !defined(ANISO__SIMD)
  if (p->integer_reads && aniso__probes_fixed_of(t, pl, u, v, weight == aniso__ones ? NULL : weight, scale, &out))
    return out;
#endif
  line.l = pl->level;
  line.n = pl->probes;
  line.u = u;
  line.v = v;
  line.mu = pl->mu;
  line.mv = pl->mv;
  out = ANISO__PROBE_LINE(t, p, &line, weight, scale);
  if (pl->frac > 0.0f) {
    line.l++;
    out = aniso__v4_lerp(out, ANISO__PROBE_LINE(t, p, &line, weight, scale), pl->frac);
  }
  return out;
}

ANISO__PRIVATE aniso__v4 aniso__filter_anisotropic(const aniso_texture *t, const aniso__params *p,
                                                   const aniso__plan *pl, aniso__real u, aniso__real v) {
  return aniso__probes(t, p, pl, u, v, aniso__ones, pl->probes > 0 ? 1.0f / (float)pl->probes : 1.0f);
}

/* EWA_FAST: trilinear probes one kept minor radius m apart along the major axis, at
   k m for |k m| < the major radius R, weighted by EWA's Gaussian of Q = (k m / R)^2,
   on the level of log2(1.22 m). A probe enters at the edge with weight 0, so the
   filter is continuous as the ellipse turns or stretches. The spacing and the level are
   the best of those tried on tests/test_quality.c's scene (docs/PERFORMANCE.md). A single
   trilinear probe is no Gaussian: the pixels of low anisotropy need the three probes that
   m apart gives them. */
#define ANISO__FAST_LEVEL 1.5 /* the probes' radius^2 over m^2: 0.29 of a level coarser */
ANISO__PRIVATE aniso__real aniso__plan_ewa_fast(const aniso_texture *t, const aniso__params *p,
                                           const aniso__footprint *fp, aniso__plan *pl) {
  aniso__real minor2 = fp->minor2, spacing, reach, ds, dt;
  int half;
  if (fp->unbounded) return aniso__plan_trilinear(fp, pl);
  if (fp->major2 > p->anisotropy * p->anisotropy * minor2) minor2 = fp->major2 / (p->anisotropy * p->anisotropy);
  spacing = ANISO__SQRT(minor2);
  reach = ANISO__SQRT(fp->major2) / spacing; /* the major radius in probe steps */
  if (reach > ANISO_MAX_ANISOTROPY / 2) { /* 63 probes at most: wider steps beyond anisotropy 32 */
    spacing *= reach / (ANISO_MAX_ANISOTROPY / 2);
    reach = ANISO_MAX_ANISOTROPY / 2;
  }
  half = (int)reach;
  if ((aniso__real)half == reach && half > 0) half--; /* a probe on the edge would weigh 0 */
  pl->probes = 2 * half + 1;
  pl->step2 = (float)(1 / (reach * reach));
  aniso__major_direction(fp, &ds, &dt);
  /* (mu, mv): probe i of n at (i / (n + 1) - 1/2) of it */
  pl->mu = (aniso__real)(2 * half + 2) * spacing * ds * ANISO__INV_W(t);
  pl->mv = (aniso__real)(2 * half + 2) * spacing * dt * ANISO__INV_H(t);
  return minor2 * ANISO__R(ANISO__FAST_LEVEL);
}

/* EWA_FAST's weight of a probe at Q, (1 - Q) (1 + Q (c1 + Q (c2 + c3 Q))), one body for the
   texel vector (the scalar filter) and the float lanes (the probes' lane kernel). */
#define ANISO__DEFINE_FAST_WEIGHT(P, V)                                                                               \
  ANISO__INLINE V aniso__##P##_fast_weight(V q) {                                                              \
    V w = aniso__##P##_madd(q, aniso__##P##_set1(-0.2985690f), aniso__##P##_set1(0.9046840f));                 \
    w = aniso__##P##_madd(q, w, aniso__##P##_set1(-1.3018601f));                                               \
    w = aniso__##P##_madd(q, w, aniso__##P##_set1(1.0f));                                                      \
    return aniso__##P##_mul(aniso__##P##_madd(q, aniso__##P##_set1(-1.0f), aniso__##P##_set1(1.0f)), w);       \
  }
ANISO__DEFINE_FAST_WEIGHT(v4, aniso__v4)
#if defined(ANISO__SIMD)
ANISO__DEFINE_FAST_WEIGHT(vf, aniso__vf)
#endif

/* EWA_FAST's probe weights, weight[i] for probe i of a plan: EWA's weight of Q = (i -
   half)^2 step2, (exp(-2 Q) - exp(-2)) / (1 - exp(-2)), as a cubic times (1 - Q): within
   3.7e-4 of it over [0, 1], 1 at 0 and 0 at 1, smooth (the table's bins would step).
   Four at a time, in aniso__v4 in every build, so that SIMD and scalar spans sum them
   alike; returns 1 / their sum. weight holds ANISO_MAX_ANISOTROPY floats. */
ANISO__PRIVATE float aniso__ewa_fast_weights(const aniso__plan *pl, float *weight) {
  static const float in[8] = {1, 1, 1, 1, 0, 0, 0, 0}; /* from 4 - (probes left): the lanes in use */
  static const float lane[4] = {0, 1, 2, 3};
  aniso__v4 sum = aniso__v4_set1(0.0f), step2;
  float part[4];
  int half = (pl->probes - 1) / 2, k;
  if (pl->probes <= 0) return 1.0f; /* one trilinear probe, unweighted (step2 unset) */
  step2 = aniso__v4_set1(pl->step2);
  for (k = 0; k < pl->probes; k += 4) {
    aniso__v4 d = aniso__v4_add(aniso__v4_load(lane), aniso__v4_set1((float)(k - half))), q, w;
    q = aniso__v4_mul(aniso__v4_mul(d, d), step2);
    w = aniso__v4_mul(aniso__v4_fast_weight(q), aniso__v4_load(in + (pl->probes - k < 4 ? 4 - (pl->probes - k) : 0)));
    aniso__v4_store(weight + k, w);
    sum = aniso__v4_add(sum, w);
  }
  aniso__v4_store(part, sum);
  return 1.0f / ((part[0] + part[1]) + (part[2] + part[3]));
}

ANISO__PRIVATE aniso__v4 aniso__filter_ewa_fast(const aniso_texture *t, const aniso__params *p,
                                                const aniso__plan *pl, aniso__real u, aniso__real v) {
  float weight[ANISO_MAX_ANISOTROPY];
  float scale = aniso__ewa_fast_weights(pl, weight);
  return aniso__probes(t, p, pl, u, v, weight, scale);
}


#if defined(ANISO__SIMD)
/* The probe filters' lane kernels, below, leave some pixels to the scalar filter, whose
   plans they finish as aniso__plan_of does (defined with the other filters' plans). */
ANISO__PRIVATE void aniso__plan_finish(const aniso_texture *t, const aniso__params *p, aniso__plan *pl, int level,
                                       float frac);

/* ANISOTROPIC's and EWA_FAST's plans of a chunk's pixels, an array a quantity (what
   aniso__probe_chunk's lanes load), as aniso__plan's fields; probes 0 where a pixel has
   no footprint or one trilinear probe, and in the lanes past the chunk's last group of
   ANISO__VF pixels. */
typedef struct aniso__probe_lines {
  double mu[ANISO__CHUNK_VF], mv[ANISO__CHUNK_VF];
  float probes[ANISO__CHUNK_VF], step2[ANISO__CHUNK_VF];
} aniso__probe_lines;

/* aniso__major_direction of lanes k.. of a chunk's footprints, its operations in its order:
   the unit vector (*ds, *dt) of the major axis. */
ANISO__INLINE void aniso__lane_major_direction(const aniso__chunk_arrays *B, int k, aniso__vd *ds, aniso__vd *dt) {
  const aniso__vd zero = aniso__vd_set1(0.0), one = aniso__vd_set1(1.0), half = aniso__vd_set1(0.5);
  aniso__vd lmin = aniso__vd_load(B->lmin + k), hb = aniso__vd_mul(half, aniso__vd_load(B->bt + k));
  aniso__vd vt = aniso__vd_sub(lmin, aniso__vd_load(B->at + k)), ws = aniso__vd_sub(lmin, aniso__vd_load(B->ct + k));
  aniso__vd vs, len;
  aniso__md swap = aniso__vd_gt(aniso__vd_add(aniso__vd_mul(ws, ws), aniso__vd_mul(hb, hb)),
                                aniso__vd_add(aniso__vd_mul(hb, hb), aniso__vd_mul(vt, vt)));
  vs = aniso__vd_select(swap, ws, hb);
  vt = aniso__vd_select(swap, hb, vt);
  len = aniso__vd_sqrt(aniso__vd_add(aniso__vd_mul(vs, vs), aniso__vd_mul(vt, vt)));
  *ds = aniso__vd_select(aniso__vd_gt(len, zero), aniso__vd_div(vs, len), one);
  *dt = aniso__vd_select(aniso__vd_gt(len, zero), aniso__vd_div(vt, len), zero);
}

/* Pixel k's line: none (no probes). */
ANISO__INLINE void aniso__probe_line_clear(aniso__probe_lines *line, int k) {
  line->probes[k] = 0.0f;
  line->mu[k] = line->mv[k] = 0.0;
  line->step2[k] = 0.0f;
}

/* aniso__plan_anisotropic or aniso__plan_ewa_fast for a chunk's pixels, ANISO__VD at
   a time (the same operations, so the same plans), with aniso__major_direction in
   lanes; radius2 as aniso__plan_start's, 0 where a pixel has no footprint. */
ANISO__PRIVATE void aniso__plan_probes_simd(const aniso_texture *t, const aniso__params *p,
                                            const aniso__chunk_arrays *B, int pad, aniso__probe_lines *line,
                                            double *radius2) {
  const aniso__vd zero = aniso__vd_set1(0.0), one = aniso__vd_set1(1.0);
  const aniso__vd two = aniso__vd_set1(2.0), iw = aniso__vd_set1(t->inv_w), ih = aniso__vd_set1(t->inv_h);
  const aniso__vd most = aniso__vd_set1(floor(p->anisotropy)), a2 = aniso__vd_set1(p->anisotropy * p->anisotropy);
  const aniso__vd cap = aniso__vd_set1(ANISO_MAX_ANISOTROPY / 2);
  /* x / a2 as x times 1 / a2 where that is exact (a2 a power of two: anisotropy 2, 4, 8, 16 ...) */
  const double inv_a2 = 1.0 / (p->anisotropy * p->anisotropy);
  int fast = p->filter == ANISO_FILTER_EWA_FAST, power, exact = frexp(p->anisotropy * p->anisotropy, &power) == 0.5, k;
  aniso__pixels clear;
  for (k = 0; k < pad; k += ANISO__VD) {
    aniso__vd major2 = aniso__vd_load(B->major2 + k), minor2 = aniso__vd_load(B->minor2 + k), ds, dt;
    aniso__lane_major_direction(B, k, &ds, &dt);
    if (!fast) {
      aniso__vd ratio = aniso__vd_sqrt(aniso__vd_div(major2, minor2)), major = aniso__vd_sqrt(major2), count;
      count = aniso__vd_sub(zero, aniso__vd_floor(aniso__vd_sub(zero, ratio))); /* ceil */
      count = aniso__vd_select(aniso__vd_gt(most, ratio), count, most);
      count = aniso__vd_select(aniso__vd_gt(one, count), one, count);
      aniso__vd_store_float(line->probes + k, count);
      aniso__vd_store(line->mu + k, aniso__vd_mul(aniso__vd_mul(major, ds), iw));
      aniso__vd_store(line->mv + k, aniso__vd_mul(aniso__vd_mul(major, dt), ih));
      aniso__vd_store(radius2 + k, aniso__vd_div(major2, aniso__vd_mul(count, count)));
    } else {
      aniso__md beyond = aniso__vd_gt(major2, aniso__vd_mul(a2, minor2)), far;
      aniso__vd kept = minor2, spacing, reach, h, wide;
      if (aniso__md_bits(beyond)) /* the minor radius kept at the major's 1 / anisotropy */
        kept = aniso__vd_select(
            beyond, exact ? aniso__vd_mul(major2, aniso__vd_set1(inv_a2)) : aniso__vd_div(major2, a2), minor2);
      spacing = aniso__vd_sqrt(kept);
      reach = aniso__vd_div(aniso__vd_sqrt(major2), spacing);
      far = aniso__vd_gt(reach, cap);
      if (aniso__md_bits(far)) { /* rare: a division fewer for the others */
        spacing = aniso__vd_select(far, aniso__vd_mul(spacing, aniso__vd_div(reach, cap)), spacing);
        reach = aniso__vd_select(far, cap, reach);
      }
      h = aniso__vd_floor(reach);
      h = aniso__vd_select(aniso__md_and(aniso__vd_ge(h, reach), aniso__vd_gt(h, zero)), aniso__vd_sub(h, one), h);
      wide = aniso__vd_mul(aniso__vd_add(aniso__vd_mul(two, h), two), spacing);
      aniso__vd_store_float(line->probes + k, aniso__vd_add(aniso__vd_mul(two, h), one));
      aniso__vd_store_float(line->step2 + k, aniso__vd_div(one, aniso__vd_mul(reach, reach)));
      aniso__vd_store(line->mu + k, aniso__vd_mul(aniso__vd_mul(wide, ds), iw));
      aniso__vd_store(line->mv + k, aniso__vd_mul(aniso__vd_mul(wide, dt), ih));
      aniso__vd_store(radius2 + k, aniso__vd_mul(kept, aniso__vd_set1(ANISO__FAST_LEVEL)));
    }
  }
  /* no footprint, or one trilinear probe, as the scalar plans: a loop to the last such pixel (none in most chunks) */
  for (k = 0, clear = ~(B->done & ~B->unbounded) & (((aniso__pixels)2 << (pad - 1)) - 1u); clear; k++, clear >>= 1)
    if (clear & 1u) {
      aniso__probe_line_clear(line, k);
      radius2[k] = (B->done >> k) & 1u ? ANISO__HUGE : 0.0;
    }
  for (k = pad; k < ANISO__CHUNK_VF; k++) aniso__probe_line_clear(line, k);
}

/* ANISOTROPIC and EWA_FAST in SIMD builds, ANISO__VF pixels at a time, a lane a pixel:
   first every probe's taps in float lanes, then each pixel's reads, four loads and
   multiply-adds a probe. A probe's position is its line's centre texel (exact, from
   the double coordinates) plus a float offset of at most ANISO__PROBE_OFFSET texels,
   so within 2^-16 texel of the double path's; texel numbers are integer-valued floats,
   exact on levels of at most 2^24 texels. Each tap's weight carries its level's blend
   weight and EWA_FAST's Gaussian, so a pixel's sum needs one scale at the end. A pixel
   beyond those bounds, whose probes cross a border edge, or that has a trilinear probe
   or a 1 x 1 level, takes aniso__filter itself. */
#define ANISO__PROBE_OFFSET 256.0
#define ANISO__PROBE_SLOTS (192 / ANISO__VF) /* two levels of half as many probes a batch: 6 KB of taps */

/* A group's pixels in lanes; [0] of a pair is a pixel's finer level, [1] its coarser
   (the finer again where it blends none); lanes without probes have n 0. */
typedef struct aniso__probe_group {
  float n[ANISO__VF], step[ANISO__VF], half[ANISO__VF], step2[ANISO__VF]; /* probes, 1 / (n + 1), EWA_FAST's */
  float blend[2][ANISO__VF];                                              /* 1 - frac, frac */
  float w[2][ANISO__VF], h[2][ANISO__VF];
  float i[2][ANISO__VF], j[2][ANISO__VF]; /* the texel of the line's centre */
  float s[2][ANISO__VF], r[2][ANISO__VF]; /* the centre's offset from that texel */
  float ms[2][ANISO__VF], mt[2][ANISO__VF]; /* the line, in the level's texels */
  int level[2][ANISO__VF];
  int lanes;  /* the lanes that have probes (bit j for lane j) */
  int inside; /* every probe's four taps inside its level, on every lane with probes: no wrap */
  int direct; /* the group's pixels left to aniso__filter */
  int most;   /* the most probes of a lane */
  int levels; /* 2 where a lane blends two levels, else 1 */
} aniso__probe_group;

/* A chunk's probe plans, as aniso__probe_chunk takes them: each pixel's line, level and
   frac, its coordinates u and v, and the pixels with a footprint. */
typedef struct aniso__probe_plans {
  const aniso__probe_lines *line;
  const int *level;
  const float *frac;
  const double *u, *v;
  aniso__pixels done;
} aniso__probe_plans;

/* Pixels first .. first + count - 1 of a chunk into a group's lanes: which have probes,
   their levels, probe counts and blend weights. */
ANISO__INLINE void aniso__probe_group_lanes(const aniso__params *p, const aniso__probe_plans *P, int first, int count,
                                            aniso__probe_group *G) {
  const aniso__probe_lines *line = P->line;
  const aniso__vf unit = aniso__vf_set1(1.0f), f = aniso__vf_load(P->frac + first);
  const aniso__vf n = aniso__vf_load(line->probes + first);
  int mine = (int)((P->done >> first) & (((aniso__pixels)1 << count) - 1u)), longest = 0, blends = 0, j;
  int lanes = aniso__mf_bits(aniso__vf_gt(n, aniso__vf_set1(0.0f))) & mine;
  G->lanes = lanes;
  G->direct = mine; /* less the lanes with probes, once they are known */
  ANISO__UNROLL(16) for (j = 0; j < ANISO__VF; j++) { /* each lane's levels (the lanes of no probes: level 0) */
    int in = (lanes >> j) & 1, blend = in && P->frac[first + j] > 0.0f;
    G->level[0][j] = in ? P->level[first + j] : 0;
    G->level[1][j] = G->level[0][j] + blend;
    blends |= blend;
    longest = in && line->probes[first + j] > (float)longest ? (int)line->probes[first + j] : longest;
  }
  G->levels = 1 + blends;
  G->most = longest;
  aniso__vf_store(G->n, n);
  aniso__vf_store(G->step, aniso__vf_div(unit, aniso__vf_add(n, unit)));
  aniso__vf_store(G->half, aniso__vf_floor(aniso__vf_mul(aniso__vf_sub(n, unit), aniso__vf_set1(0.5f)))); /* (n-1)/2 */
  aniso__vf_store(G->step2, p->filter == ANISO_FILTER_EWA_FAST ? aniso__vf_load(line->step2 + first)
                                                                 : aniso__vf_set1(0.0f));
  aniso__vf_store(G->blend[0], aniso__vf_sub(unit, f));
  aniso__vf_store(G->blend[1], f);
}

/* The centres (s, r) of the lanes in outside (pixels k .. k + ANISO__VD - 1 of the chunk, on
   levels level[]) from the scalar code, far outside, where clamp and border move them. */
ANISO__INLINE void aniso__probe_centres_far(const aniso_texture *t, const aniso__params *p, const aniso__probe_plans *P,
                                            int k, const int *level, int outside, aniso__vd *s, aniso__vd *r) {
  double cs[ANISO__VD], cr[ANISO__VD];
  int i;
  aniso__vd_store(cs, *s);
  aniso__vd_store(cr, *r);
  for (i = 0; i < ANISO__VD; i++) {
    const aniso__level *L = &t->level[level[i]];
    if (!((outside >> i) & 1)) continue;
    cs[i] = aniso__texel_centre(P->u[k + i], L->w, p->wrap_u, 0.5 * fabs(P->line->mu[k + i] * L->w) + 1.0);
    cr[i] = aniso__texel_centre(P->v[k + i], L->h, p->wrap_v, 0.5 * fabs(P->line->mv[k + i] * L->h) + 1.0);
  }
  *s = aniso__vd_load(cs);
  *r = aniso__vd_load(cr);
}

/* The lanes beyond the bounds, beyond (a bit each), lose their probes (aniso__filter's, and
   none here); returns the lanes left of lanes. */
ANISO__INLINE int aniso__probe_group_drop(aniso__probe_group *G, int beyond, int lanes) {
  int j;
  for (j = 0; beyond && j < ANISO__VF; j++)
    if ((beyond >> j) & 1) {
      G->n[j] = 0.0f;
      G->ms[0][j] = G->mt[0][j] = G->ms[1][j] = G->mt[1][j] = 0.0f;
      beyond &= ~(1 << j);
      lanes &= ~(1 << j);
    }
  return lanes;
}

/* Lanes k .. k + ANISO__VD - 1 of a group (pixels first + k ..) on their levels level[]: the line in the
   level's texels, the texel of its centre and the centre's offset from it (as aniso__texel_centre finds it),
   in o's doubles (i, j, s, r, ms, mt, w, h: aniso__probe_group's fields of a level); returns the lanes within
   the bounds (an offset within float's reach, texel numbers exact in float, not the 1 x 1 level, not NaN). */
ANISO__INLINE int aniso__probe_centre_lanes(const aniso_texture *t, const aniso__params *p, const aniso__probe_plans *P,
                                            int first, int k, const int *level, int lanes, aniso__vd *o) {
  const double *gu = P->u + first, *gv = P->v + first, *mu = P->line->mu + first, *mv = P->line->mv + first;
  const aniso__vd one = aniso__vd_set1(1.0), half = aniso__vd_set1(0.5);
  const aniso__vd far = aniso__vd_set1(1073741824.0), near = aniso__vd_set1(-1073741824.0), edge = aniso__vd_set1(-2.0);
  const aniso__vd reach = aniso__vd_set1(2.0 * ANISO__PROBE_OFFSET), back = aniso__vd_set1(-2.0 * ANISO__PROBE_OFFSET);
  const aniso__vd exact = aniso__vd_set1(16777216.0);
  int clamp_u = p->wrap_u == ANISO_WRAP_CLAMP || p->wrap_u == ANISO_WRAP_BORDER;
  int clamp_v = p->wrap_v == ANISO_WRAP_CLAMP || p->wrap_v == ANISO_WRAP_BORDER;
  aniso__vd s = aniso__vd_load(gu + k), r = aniso__vd_load(gv + k), ms, mt, area, fs, fr;
  aniso__lane_sides sd;
  aniso__md in, ok;
  int outside;
  aniso__level_sides(t, level, &sd);
  ms = aniso__vd_mul(aniso__vd_load(mu + k), sd.w);
  mt = aniso__vd_mul(aniso__vd_load(mv + k), sd.h);
  area = aniso__vd_mul(sd.w, sd.h);
  /* offsets within float's reach, texel numbers exact, not the 1 x 1 level (and not NaN) */
  ok = aniso__md_and(aniso__md_and(aniso__vd_ge(reach, ms), aniso__vd_ge(ms, back)),
                     aniso__md_and(aniso__vd_ge(reach, mt), aniso__vd_ge(mt, back)));
  ok = aniso__md_and(ok, aniso__md_and(aniso__vd_ge(exact, area), aniso__vd_gt(area, one)));
  /* the centre, as aniso__texel_centre finds it inside */
  s = aniso__vd_period(s, p->wrap_u);
  r = aniso__vd_period(r, p->wrap_v);
  s = aniso__vd_sub(aniso__vd_mul(s, sd.w), half);
  r = aniso__vd_sub(aniso__vd_mul(r, sd.h), half);
  /* clamp and border move a centre only beyond reach (at least 1) + 2 outside */
  in = aniso__md_and(aniso__md_and(aniso__vd_gt(s, clamp_u ? edge : near),
                                   aniso__vd_gt(clamp_u ? aniso__vd_add(sd.w, one) : far, s)),
                     aniso__md_and(aniso__vd_gt(r, clamp_v ? edge : near),
                                   aniso__vd_gt(clamp_v ? aniso__vd_add(sd.h, one) : far, r)));
  outside = ~aniso__md_bits(in) & (lanes >> k) & ((1 << ANISO__VD) - 1);
  if (outside) aniso__probe_centres_far(t, p, P, first + k, level, outside, &s, &r);
  fs = aniso__vd_floor(s); /* split into the texel and the offset */
  fr = aniso__vd_floor(r);
  o[0] = fs;
  o[1] = fr;
  o[2] = aniso__vd_sub(s, fs);
  o[3] = aniso__vd_sub(r, fr);
  o[4] = ms;
  o[5] = mt;
  o[6] = sd.w;
  o[7] = sd.h;
  return aniso__md_bits(ok) << k;
}

/* Whether every probe of the lanes with probes (n > 0) has its four taps inside level m, so that aniso__probe_slots
   finds no wrap: a probe's tap 0 lies within half the line (|offset| <= 1/2) plus 1 of its centre texel, so within
   half the line plus 2 once rounded (texel numbers below 2^24). */
ANISO__INLINE int aniso__probe_group_inside(const aniso__probe_group *G, int m) {
  const aniso__vf zero = aniso__vf_set1(0.0f), one = aniso__vf_set1(1.0f), half = aniso__vf_set1(0.5f),
                  two = aniso__vf_set1(2.0f);
  aniso__vf i = aniso__vf_load(G->i[m]), j = aniso__vf_load(G->j[m]);
  aniso__vf hs = aniso__vf_madd(aniso__vf_abs(aniso__vf_load(G->ms[m])), half, two);
  aniso__vf ht = aniso__vf_madd(aniso__vf_abs(aniso__vf_load(G->mt[m])), half, two);
  aniso__mf in_s = aniso__mf_and(aniso__vf_ge(aniso__vf_sub(i, hs), zero),
                                 aniso__vf_gt(aniso__vf_sub(aniso__vf_load(G->w[m]), one), aniso__vf_add(i, hs)));
  aniso__mf in_t = aniso__mf_and(aniso__vf_ge(aniso__vf_sub(j, ht), zero),
                                 aniso__vf_gt(aniso__vf_sub(aniso__vf_load(G->h[m]), one), aniso__vf_add(j, ht)));
  int live = aniso__mf_bits(aniso__vf_gt(aniso__vf_load(G->n), zero));
  return (aniso__mf_bits(aniso__mf_and(in_s, in_t)) & live) == live;
}

/* Pixels first .. first + count - 1 of a chunk into a group's lanes (their plans and
   coordinates P; G's lanes, inside, direct, most and levels say what it found), then on each
   level their lines (aniso__probe_centre_lanes: two halves of double lanes, rounded into
   float lanes and stored whole, as the taps load them); the lanes beyond the bounds lose
   their probes, left to aniso__filter. */
ANISO__PRIVATE void aniso__probe_group_of(const aniso_texture *t, const aniso__params *p, const aniso__probe_plans *P,
                                          int first, int count, aniso__probe_group *G) {
  int mine, lanes, levels, most, m;
  aniso__probe_group_lanes(p, P, first, count, G);
  lanes = G->lanes; /* locals, stored again below: the lanes' stores may alias G */
  mine = G->direct;
  most = G->most;
  levels = G->levels;
  for (m = 0; m < levels; m++) {
    aniso__vd lo[8], hi[8];
    float *field[8];
    int bounded = aniso__probe_centre_lanes(t, p, P, first, 0, G->level[m], lanes, lo) |
                  aniso__probe_centre_lanes(t, p, P, first, ANISO__VD, G->level[m] + ANISO__VD, lanes, hi), f;
    field[0] = G->i[m];
    field[1] = G->j[m];
    field[2] = G->s[m];
    field[3] = G->r[m];
    field[4] = G->ms[m];
    field[5] = G->mt[m];
    field[6] = G->w[m];
    field[7] = G->h[m];
    ANISO__UNROLL(8) for (f = 0; f < 8; f++) aniso__vf_store(field[f], aniso__vf_of_vd(lo[f], hi[f]));
    lanes = aniso__probe_group_drop(G, ~bounded & lanes, lanes);
  }
  G->inside = 1;
  for (m = 0; m < levels; m++) G->inside &= aniso__probe_group_inside(G, m);
  G->direct = mine & ~lanes;
  G->lanes = lanes;
  G->most = most;
  G->levels = levels;
}

/* A batch of a group's probes, from probe first, on its levels levels: probe i's taps on
   level m in slot (i - first) levels + m, texel numbers at[slot][tap][lane], weights
   wt[slot][4 lane + tap] (taps i0 j0, i1 j0, i0 j1, i1 j1). */
typedef struct aniso__probe_batch {
  int first, levels;
  int (*at)[4][ANISO__VF];
  float (*wt)[4 * ANISO__VF];
} aniso__probe_batch;

/* The taps of a batch's count probes. *spread: set where a lane wrapped (else taps 1-3 lie
   beside tap 0 for every lane, and in a group inside its levels only tap 0 is stored);
   *gauss: EWA_FAST's weights summed per lane. Returns the lanes whose taps cross a border edge. */
ANISO__PRIVATE int aniso__probe_slots(const aniso__params *p, const aniso__probe_group *G, const aniso__probe_batch *B,
                                      int count, int *spread, aniso__vf *gauss) {
  const int first = B->first, levels = B->levels;
  int (*at)[4][ANISO__VF] = B->at;
  float (*wt)[4 * ANISO__VF] = B->wt;
  const aniso__vf zero = aniso__vf_set1(0.0f), one = aniso__vf_set1(1.0f), half = aniso__vf_set1(0.5f);
  int fast = p->filter == ANISO_FILTER_EWA_FAST, inside = G->inside, crossed = 0, q, m;
  for (q = 0; q < count; q++) {
    aniso__vf i = aniso__vf_set1((float)(first + q)), c = one;
    aniso__vf o = aniso__vf_sub(aniso__vf_mul(aniso__vf_add(i, one), aniso__vf_load(G->step)), half);
    aniso__mf active = aniso__vf_gt(aniso__vf_load(G->n), i);
    int live = aniso__mf_bits(active);
    if (fast) {
      aniso__vf d = aniso__vf_sub(i, aniso__vf_load(G->half));
      c = aniso__vf_keep(active, aniso__vf_fast_weight(aniso__vf_mul(aniso__vf_mul(d, d), aniso__vf_load(G->step2))));
      *gauss = aniso__vf_add(*gauss, c);
    }
    for (m = 0; m < levels; m++) {
      int (*tap)[ANISO__VF] = at[q * levels + m];
      aniso__vf w = aniso__vf_load(G->w[m]), h = aniso__vf_load(G->h[m]),
                cb = aniso__vf_mul(aniso__vf_load(G->blend[m]), c);
      aniso__vf s = aniso__vf_madd(o, aniso__vf_load(G->ms[m]), aniso__vf_load(G->s[m]));
      aniso__vf r = aniso__vf_madd(o, aniso__vf_load(G->mt[m]), aniso__vf_load(G->r[m]));
      aniso__vf fs = aniso__vf_floor(s), fr = aniso__vf_floor(r), a = aniso__vf_sub(s, fs), b = aniso__vf_sub(r, fr);
      aniso__vf x = aniso__vf_add(fs, aniso__vf_load(G->i[m])), y = aniso__vf_add(fr, aniso__vf_load(G->j[m]));
      aniso__vf x1 = aniso__vf_add(x, one), y1 = aniso__vf_add(y, one), ga, gb, fb, row0, row1;
      aniso__mf off0, off1;
      if (!inside) { /* the lanes whose taps leave the level wrap */
        if (~aniso__mf_bits(aniso__mf_and(aniso__vf_ge(x, zero), aniso__vf_gt(aniso__vf_sub(w, one), x))) & live) {
          aniso__vf_wrap2(x, w, aniso__vf_div(one, w), p->wrap_u, 0, &x, &x1, &off0, &off1);
          if (p->wrap_u == ANISO_WRAP_BORDER) crossed |= aniso__mf_bits(aniso__mf_or(off0, off1)) & live;
          *spread = 1;
        }
        if (~aniso__mf_bits(aniso__mf_and(aniso__vf_ge(y, zero), aniso__vf_gt(aniso__vf_sub(h, one), y))) & live) {
          aniso__vf_wrap2(y, h, aniso__vf_div(one, h), p->wrap_v, 0, &y, &y1, &off0, &off1);
          if (p->wrap_v == ANISO_WRAP_BORDER) crossed |= aniso__mf_bits(aniso__mf_or(off0, off1)) & live;
          *spread = 1;
        }
      }
      row0 = aniso__vf_mul(y, w);
      aniso__vf_store_int(tap[0], aniso__vf_add(row0, x));
      if (!inside) { /* taps 1-3, which aniso__probe_read takes only where a lane wrapped */
        row1 = aniso__vf_mul(y1, w);
        aniso__vf_store_int(tap[1], aniso__vf_add(row0, x1));
        aniso__vf_store_int(tap[2], aniso__vf_add(row1, x));
        aniso__vf_store_int(tap[3], aniso__vf_add(row1, x1));
      }
      ga = aniso__vf_sub(one, a);
      gb = aniso__vf_mul(aniso__vf_sub(one, b), cb);
      fb = aniso__vf_mul(b, cb);
      aniso__vf_store4(wt[q * levels + m], aniso__vf_mul(ga, gb), aniso__vf_mul(a, gb), aniso__vf_mul(ga, fb),
                       aniso__vf_mul(a, fb));
    }
  }
  return crossed;
}

/* One probe's taps on level L (tap: its texel numbers, a lane's, ANISO__VF apart; w:
   their weights): 16-bit storage into quad (16 / ANISO__VF vectors of the four, texels4_16's), the
   others a texel at a time into part, a sum a tap so that the multiply-adds do not wait on
   each other. */
ANISO__INLINE void aniso__probe_read(const aniso__level *L, aniso__texels_as as, int spread, const int *tap,
                                     const float *w, aniso__vf *quad, aniso__v4 *part) {
  size_t k0 = 4 * (size_t)tap[0], k1 = k0 + 4, k2 = k0 + 4 * (size_t)L->w, k3 = k2 + 4;
  if (spread) {
    k1 = 4 * (size_t)tap[ANISO__VF];
    k2 = 4 * (size_t)tap[2 * ANISO__VF];
    k3 = 4 * (size_t)tap[3 * ANISO__VF];
  }
  if (as == ANISO__TEXELS_16) {
    const unsigned short *x = L->texels16, *at[4];
    aniso__vf each = aniso__vf_load_quad(w), taps[4];
    at[0] = x + k0;
    at[1] = x + k1;
    at[2] = x + k2;
    at[3] = x + k3;
    aniso__vf_texels4_16(at, !spread, taps);
    quad[0] = aniso__vf_madd(taps[0], aniso__vf_spread4(each, 0), quad[0]);
    if (ANISO__VF < 16) quad[1] = aniso__vf_madd(taps[1], aniso__vf_spread4(each, 1), quad[1]);
    if (ANISO__VF < 8) {
      quad[2] = aniso__vf_madd(taps[2], aniso__vf_spread4(each, 2), quad[2]);
      quad[3] = aniso__vf_madd(taps[3], aniso__vf_spread4(each, 3), quad[3]);
    }
    return;
  }
  part[0] = aniso__v4_madd(aniso__texel_at(L, k0), aniso__v4_set1(w[0]), part[0]);
  part[1] = aniso__v4_madd(aniso__texel_at(L, k1), aniso__v4_set1(w[1]), part[1]);
  part[2] = aniso__v4_madd(aniso__texel_at(L, k2), aniso__v4_set1(w[2]), part[2]);
  part[3] = aniso__v4_madd(aniso__texel_at(L, k3), aniso__v4_set1(w[3]), part[3]);
}

/* The four taps' sum of aniso__probe_read's quad: (tap 0 + tap 2) + (tap 1 + tap 3), the
   vectors folded in halves, then their lanes (fold4). */
ANISO__INLINE aniso__v4 aniso__probe_quad_sum(const aniso__vf *quad) {
  if (ANISO__VF < 8)
    return aniso__vf_fold4(aniso__vf_add(aniso__vf_add(quad[0], quad[2]), aniso__vf_add(quad[1], quad[3])));
  return aniso__vf_fold4(ANISO__VF < 16 ? aniso__vf_add(quad[0], quad[1]) : quad[0]);
}

/* One lane's reads of a batch's probes up to end - 1, added to *sum; both levels of a
   probe in one loop (a loop's end is a branch mispredicted about once a pixel, so one loop
   rather than one a level). as and spread are constants at each call. */
ANISO__INLINE void aniso__probe_reads(const aniso_texture *t, aniso__texels_as as, int spread,
                                      const aniso__probe_group *G, const aniso__probe_batch *B, int lane, int end,
                                      aniso__v4 *sum) {
  const int first = B->first, levels = B->levels;
  int (*at)[4][ANISO__VF] = B->at;
  float (*wt)[4 * ANISO__VF] = B->wt;
  const aniso__level *L0 = &t->level[G->level[0][lane]], *L1 = &t->level[G->level[1][lane]];
  aniso__vf quad[2][4];
  aniso__v4 part[2][4];
  int i, k;
  ANISO__UNROLL(2) for (k = 0; k < 2; k++) {
    quad[k][0] = quad[k][1] = quad[k][2] = quad[k][3] = aniso__vf_set1(0.0f);
    part[k][0] = part[k][1] = part[k][2] = part[k][3] = aniso__v4_set1(0.0f);
  }
  if (L1 != L0) { /* two levels, so levels is 2 */
    for (i = first; i < end; i++) {
      int q = 2 * (i - first);
      aniso__probe_read(L0, as, spread, at[q][0] + lane, wt[q] + 4 * lane, quad[0], part[0]);
      aniso__probe_read(L1, as, spread, at[q + 1][0] + lane, wt[q + 1] + 4 * lane, quad[1], part[1]);
    }
  } else {
    for (i = first; i < end; i++)
      aniso__probe_read(L0, as, spread, at[levels * (i - first)][0] + lane, wt[levels * (i - first)] + 4 * lane,
                        quad[0], part[0]);
  }
  if (as == ANISO__TEXELS_16) {
    *sum = aniso__v4_add(*sum, aniso__v4_add(aniso__probe_quad_sum(quad[0]), aniso__probe_quad_sum(quad[1])));
    return;
  }
  for (k = 0; k < 2; k++)
    *sum = aniso__v4_add(*sum,
                         aniso__v4_add(aniso__v4_add(part[k][0], part[k][2]), aniso__v4_add(part[k][1], part[k][3])));
}

/* The chunk's pixels with probes, group by group; returns those left to aniso__filter,
   their plans made (the caller filters them, so that its frame is not under this one). */
ANISO__OUT_OF_LINE aniso__pixels aniso__probe_chunk(const aniso_texture *t, const aniso__params *p,
                                                    const aniso__probe_plans *P, int n, aniso__plan *plan, float *out) {
  const aniso__probe_lines *line = P->line;
  aniso__pixels left = 0u;
  int at[ANISO__PROBE_SLOTS][4][ANISO__VF];
  float wt[ANISO__PROBE_SLOTS][4 * ANISO__VF], scale[ANISO__VF];
  aniso__probe_group G;
  aniso__probe_batch B;
  aniso__v4 sum[ANISO__VF];
  int sixteen = t->level[0].texels16 != NULL, group, j; /* every level has the same storage */
  for (group = 0; group < n; group += ANISO__VF) {
    int count = n - group < ANISO__VF ? n - group : ANISO__VF, direct, most, levels, lanes, first, batch;
    aniso__vf gauss = aniso__vf_set1(0.0f);
    aniso__probe_group_of(t, p, P, group, count, &G);
    lanes = G.lanes;
    direct = G.direct;
    most = G.most;
    levels = G.levels;
    /* as many probes a batch whatever the group's levels: a pixel's sums, cut by batch,
       do not depend on its neighbours (test_determinism: rows shaded in pieces) */
    batch = ANISO__PROBE_SLOTS / 2;
    ANISO__UNROLL(16) for (j = 0; j < ANISO__VF; j++) sum[j] = aniso__v4_set1(0.0f);
    B.levels = levels;
    B.at = at;
    B.wt = wt;
    for (first = 0; lanes && first < most; first += batch) {
      int end = most - first < batch ? most : first + batch, spread = 0, crossed;
      B.first = first;
      crossed = aniso__probe_slots(p, &G, &B, end - first, &spread, &gauss);
      direct |= crossed;
      lanes &= ~crossed;
      for (j = 0; j < ANISO__VF; j++) {
        int last = (int)G.n[j] < end ? (int)G.n[j] : end;
        if (!((lanes >> j) & 1) || last <= first) continue;
        if (sixteen && !spread) aniso__probe_reads(t, ANISO__TEXELS_16, 0, &G, &B, j, last, &sum[j]);
        else if (sixteen) aniso__probe_reads(t, ANISO__TEXELS_16, 1, &G, &B, j, last, &sum[j]);
        else aniso__probe_reads(t, ANISO__TEXELS_ANY, spread, &G, &B, j, last, &sum[j]);
      }
    }
    if (p->filter == ANISO_FILTER_EWA_FAST) aniso__vf_store(scale, gauss);
    else aniso__vf_store(scale, aniso__vf_load(G.n));
    for (j = 0; j < count; j++) {
      int k = group + j;
      aniso__plan *pl = &plan[k];
      if ((lanes >> j) & 1) {
        aniso__store_linear(t, p, aniso__v4_mul(sum[j], aniso__v4_set1(1.0f / scale[j])), out + 4 * k);
      } else if ((direct >> j) & 1) { /* the plan aniso__plan_of would have made */
        pl->probes = (int)line->probes[k];
        pl->mu = line->mu[k];
        pl->mv = line->mv[k];
        pl->step2 = line->step2[k];
        aniso__plan_finish(t, p, pl, P->level[k], P->frac[k]);
        left |= (aniso__pixels)1 << k;
      }
    }
  }
  return left;
}

#endif

/* ---- EWA ------------------------------------------------------------------------------------- */

/* Level 0 texels: above this an EWA level gives way to the next coarser. It never acts
   on a square texture (at most about 20 * ANISO_MAX_ANISOTROPY texels there); it bounds
   the strongly non-square levels of odd-sized textures. */
#define ANISO__EWA_MAX_TEXELS 2048.0

/* The kept ellipse in texels of level l, plus Heckbert's reconstruction term: a unit
   circle, 1 on both diagonal entries of the covariance. For the library's ellipses
   (F = AC - B^2/4) the covariance is [C -B/2; -B/2 A]: this is Heckbert's 1 added to A
   and C with F recomputed as AC - B^2/4. */
ANISO__PRIVATE void aniso__ewa_shape_at(const aniso_texture *t, const aniso__ewa_axes *k, int l,
                                        aniso__ewa_shape *e) {
  aniso__real sx = (aniso__real)t->level[l].w * ANISO__INV_W(t), sy = (aniso__real)t->level[l].h * ANISO__INV_H(t);
  aniso__real big = k->major2, small = k->minor2, cs = k->cs, ct = k->ct, across, inv;
  e->a = (big * cs * cs + small * ct * ct) * sx * sx + 1;
  e->b = (big - small) * cs * ct * sx * sy;
  e->c = (big * ct * ct + small * cs * cs) * sy * sy + 1;
  e->det = e->a * e->c - e->b * e->b;
  e->rs = ANISO__SQRT(e->a);
  e->rt = ANISO__SQRT(e->c);
  e->root = ANISO__SQRT(e->det);
  e->by_column = e->a < e->c;
  across = e->by_column ? e->a : e->c;
  inv = 1 / across;
  e->across = (float)across;
  e->A = (float)(across / e->det);
  e->slope = (float)(e->b * inv);
  e->width = (float)(e->root * inv);
  e->inv_across = (float)inv;
}

/* A line's walk so far: Q and its steps dQ and ddQ (Q += dQ, dQ += ddQ = 2A: Heckbert
   1989, as in Mesa's softpipe), each times ANISO__EWA_TABLE (exact: a power of two), so
   that Q's whole part is its bin of the weights' table; the weighted texels' sum acc and
   the weights' sum. */
typedef struct aniso__ewa_line_state {
  float q, dq, ddq;
  const float *table;
  aniso__v4 acc;
  float weights;
} aniso__ewa_line_state;

/* The storage a walk is compiled for (a constant at each call: no run or texel tests it),
   and its texel at element at (aniso__texel_at's offsets). */
#if !defined(ANISO__PASS)
typedef enum aniso__ewa_storage { ANISO__EWA_FLOAT, ANISO__EWA_16, ANISO__EWA_565, ANISO__EWA_8 } aniso__ewa_storage;
#endif
ANISO__INLINE aniso__v4 aniso__ewa_texel(const aniso__level *L, aniso__ewa_storage as, ptrdiff_t at) {
  if (as == ANISO__EWA_FLOAT) return aniso__v4_load(L->texels + at);
  if (as == ANISO__EWA_16) return aniso__v4_load16(L->texels16 + at);
  return as == ANISO__EWA_565 ? aniso__texel565(L, (size_t)at) : aniso__texel8(L, (size_t)at);
}

/* n texels of level L added to a line's walk, texel k (from 0) at element first + stride ((i +
   k) & mask): mask -1 (a constant at the calls that do not wrap: the element then steps by
   stride) or a power-of-two repeat's. Each weight is read from the table at Q. Q stays within
   [0, 1] up to rounding; the bin is clamped all the same. Inlined, so that the sums stay in
   registers from one run to the next. */
ANISO__INLINE void aniso__ewa_run(const aniso__level *L, aniso__ewa_storage as, ptrdiff_t first, ptrdiff_t stride,
                                  int i, int mask, int n, aniso__ewa_line_state *walk) {
  float Q = walk->q, dQ = walk->dq, w = walk->weights;
  const float ddq = walk->ddq, *table = walk->table;
  aniso__v4 a = walk->acc;
  int k;
  for (k = 0; k < n; k++) {
    int bin = (int)Q;
    float wgt = table[(unsigned)bin > ANISO__EWA_TABLE ? ANISO__EWA_TABLE : bin];
    a = aniso__v4_madd(aniso__ewa_texel(L, as, first + stride * ((i + k) & mask)), aniso__v4_set1(wgt), a);
    w += wgt;
    Q += dQ;
    dQ += ddq;
  }
  walk->q = Q;
  walk->dq = dQ;
  walk->acc = a;
  walk->weights = w;
}

/* The lines of a walk, set up a batch at a time before any texel is read: the texel
   loop's exit mispredicts at the end of almost every line, and the next line's set-up
   (a square root, roundings) then waits in memory rather than starting from scratch. */
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
#define ANISO__EWA_BATCH 8 /* 160 bytes of stack, not 640 */
#else
#define ANISO__EWA_BATCH 32
#endif
typedef struct aniso__ewa_lines {
  int count;
  int j[ANISO__EWA_BATCH], i[ANISO__EWA_BATCH], i1[ANISO__EWA_BATCH]; /* the line, its first and last texel */
  float q[ANISO__EWA_BATCH], dq[ANISO__EWA_BATCH];                     /* Q and its step at the first, in bins */
} aniso__ewa_lines;

/* Lines k0..k1 (k0 + ANISO__EWA_BATCH - 1 at most) of the walk: lines across axis o at
   offsets d = k - of from the centre, which lies at nf along them. */
ANISO__PRIVATE void aniso__ewa_setup(const aniso__ewa_shape *e, int k0, int k1, float of, float nf, int io, int in,
                                     aniso__ewa_lines *b) {
  float A = e->A * (float)ANISO__EWA_TABLE, inv_across = e->inv_across * (float)ANISO__EWA_TABLE; /* Q in bins */
  int k, m = 0;
  for (k = k0; k <= k1; k++) {
    float d = (float)k - of, room = e->across - d * d, mid, half, x;
    int i;
    if (room < 0.0f) continue;
    mid = nf + e->slope * d;
    half = e->width * sqrtf(fabsf(room)); /* room >= 0: the fabsf lets the compiler drop sqrtf's errno test */
    i = aniso__iceilf(mid - half);
    x = (float)i - mid;
    b->j[m] = io + k;
    b->i[m] = i + in;
    b->i1[m] = aniso__ifloorf(mid + half) + in;
    b->q[m] = A * x * x + d * d * inv_across;
    b->dq[m] = A * (2.0f * x + 1.0f);
    m++;
  }
  b->count = m;
}

/* Where a walk of level l goes: lines across axis o (columns where the shape walks by
   column), at offsets d = k - of from the centre for k in k0..k1, each a run along
   axis n whose middle lies at nf + slope d; texel (i, k) of the walk is line io + k,
   texel in + i of it, element so (io + k) + sn (in + i) once wrapped. */
typedef struct aniso__ewa_frame {
  int no, nn;             /* the level's texels across o and along n */
  aniso_wrap wo, wn;
  ptrdiff_t so, sn;       /* element steps between lines and along a line */
  int io, in, k0, k1;
  float of, nf;           /* the centre's offsets from texel (in, io) */
} aniso__ewa_frame;
/* The frame from the centre's texel coordinates (s, r) on level L and their floors. */
ANISO__INLINE void aniso__ewa_frame_from(const aniso__level *L, const aniso__params *p, const aniso__ewa_shape *e,
                                         aniso__real s, aniso__real r, aniso__real fs, aniso__real fr,
                                         aniso__ewa_frame *f) {
  int col = e->by_column;
  aniso__real co = col ? s : r, cn = col ? r : s, fo = col ? fs : fr, fn = col ? fr : fs;
  float reach = (float)(col ? e->rs : e->rt);
  f->no = col ? L->w : L->h;
  f->nn = col ? L->h : L->w;
  f->wo = col ? p->wrap_u : p->wrap_v;
  f->wn = col ? p->wrap_v : p->wrap_u;
  f->so = col ? 4 : 4 * (ptrdiff_t)L->w;
  f->sn = col ? 4 * (ptrdiff_t)L->w : 4;
  f->io = (int)fo;
  f->in = (int)fn;
  f->of = (float)(co - fo);
  f->nf = (float)(cn - fn);
  f->k0 = aniso__iceilf(f->of - reach);
  f->k1 = aniso__ifloorf(f->of + reach);
}
ANISO__PRIVATE void aniso__ewa_frame_of(const aniso_texture *t, const aniso__params *p, int l,
                                        const aniso__ewa_shape *e, aniso__real u, aniso__real v, aniso__ewa_frame *f) {
  const aniso__level *L = &t->level[l];
  aniso__real s = aniso__texel_centre_inline(u, L->w, p->wrap_u, e->rs);
  aniso__real r = aniso__texel_centre_inline(v, L->h, p->wrap_v, e->rt);
  aniso__ewa_frame_from(L, p, e, s, r, aniso__floor(s), aniso__floor(r), f);
}

/* A walk's weighted texels' and weights' sums: lines are summed in float, the level in
   aniso__real (double but in float-only builds). */
typedef struct aniso__ewa_sums {
  aniso__real r, g, b, a, w;
} aniso__ewa_sums;

/* The lines of frame f on level L, stored as as, added to *s. */
ANISO__INLINE void aniso__ewa_lines_of(const aniso_texture *t, const aniso__params *p, const aniso__level *L,
                                       aniso__ewa_storage as, const aniso__ewa_shape *e, const aniso__ewa_frame *f,
                                       aniso__ewa_sums *s) {
  int k, m;
  float ddq = 2.0f * e->A * (float)ANISO__EWA_TABLE, line_sum[4], fill[4]; /* in bins, as Q */
  aniso__level border = {1, 1, 1.0, 1.0, NULL, NULL, NULL, NULL, 0}; /* a level of one texel, the border colour */
  aniso__ewa_lines b;
  /* each axis's wrap by a mask where it repeats a power of two (aniso__lean_mask), else -1 */
  int mask_o = aniso__lean_mask(f->no, f->wo), mask_n = aniso__lean_mask(f->nn, f->wn);
  memcpy(fill, p->border_stored, sizeof fill);
  border.texels = fill;
  for (k = f->k0; k <= f->k1; k += ANISO__EWA_BATCH) {
    aniso__ewa_setup(e, k, f->k1 - k < ANISO__EWA_BATCH ? f->k1 : k + ANISO__EWA_BATCH - 1, f->of, f->nf, f->io,
                     f->in, &b);
    for (m = 0; m < b.count; m++) {
      aniso__ewa_line_state walk;
      int i = b.i[m], i1 = b.i1[m], j = b.j[m], at;
      ptrdiff_t line;
      if (j >= 0 && j < f->no) at = j;
      else at = mask_o >= 0 ? (int)((unsigned)j & (unsigned)mask_o) : aniso__wrap_index(j, f->no, f->wo);
      line = f->so * at;
      walk.q = b.q[m];
      walk.dq = b.dq[m];
      walk.ddq = ddq;
      walk.table = t->ewa_weight;
      walk.acc = aniso__v4_set1(0.0f);
      walk.weights = 0.0f;
      if (at < 0) aniso__ewa_run(&border, ANISO__EWA_FLOAT, 0, 0, 0, -1, i1 - i + 1, &walk);
      else if (i >= 0 && i1 < f->nn) aniso__ewa_run(L, as, line, f->sn, i, -1, i1 - i + 1, &walk);
      else if (mask_n >= 0) aniso__ewa_run(L, as, line, f->sn, i, mask_n, i1 - i + 1, &walk); /* wrap_run's repeat */
      else
        while (i <= i1) { /* one run per edge the line crosses */
          int first, step, n = aniso__wrap_run(i, i1, f->nn, f->wn, &first, &step);
          if (first < 0) aniso__ewa_run(&border, ANISO__EWA_FLOAT, 0, 0, 0, -1, n, &walk);
          else aniso__ewa_run(L, as, line + f->sn * first, f->sn * step, 0, -1, n, &walk);
          i += n;
        }
      aniso__v4_store(line_sum, walk.acc);
      s->r += (aniso__real)line_sum[0];
      s->g += (aniso__real)line_sum[1];
      s->b += (aniso__real)line_sum[2];
      s->a += (aniso__real)line_sum[3];
      s->w += (aniso__real)walk.weights;
    }
  }
}

/* One level (not 1 x 1), line by line over each line's exact extent. Positions are
   kept relative to the texel that holds the centre, so the per-line work is in small
   floats. */
ANISO__PRIVATE aniso__v4 aniso__ewa_walk(const aniso_texture *t, const aniso__params *p, int l,
                                         const aniso__ewa_shape *e, const aniso__ewa_frame *found, aniso__real u,
                                         aniso__real v) {
  const aniso__level *L = &t->level[l];
  aniso__ewa_sums s = {0, 0, 0, 0, 0};
  aniso__ewa_frame f;
  float out[4];
  aniso__real inv;
  if (found) f = *found;
  else aniso__ewa_frame_of(t, p, l, e, u, v, &f);
  if (L->texels) aniso__ewa_lines_of(t, p, L, ANISO__EWA_FLOAT, e, &f, &s);
  else if (L->texels16) aniso__ewa_lines_of(t, p, L, ANISO__EWA_16, e, &f, &s);
  else if (L->rgb565) aniso__ewa_lines_of(t, p, L, ANISO__EWA_565, e, &f, &s);
  else aniso__ewa_lines_of(t, p, L, ANISO__EWA_8, e, &f, &s);
  if (!(s.w > 0)) return aniso__bilinear(L, p, u, v); /* cannot happen: the unit term puts a texel centre inside */
  inv = 1 / s.w;
  out[0] = (float)(s.r * inv);
  out[1] = (float)(s.g * inv);
  out[2] = (float)(s.b * inv);
  out[3] = (float)(s.a * inv);
  return aniso__v4_load(out);
}

/* The walk in two phases per level at 8 or 16 lanes (ANISO__EWA_LISTS). First its texels
   are listed: the lines ANISO__VF at a time in lanes (aniso__ewa_setup's operations, so the
   same extents), every texel's position wrapped in lanes by the lane wrap (by a mask where a
   power-of-two side repeats), then each line's
   texels in the walk's order, ANISO__VF at a time from the list's end (the spare lanes of a
   line's last vector are overwritten by the next line's: no mask to pack). Then the list
   ANISO__VF texels at a time: Q from each texel's position, A x^2 + d^2 / across (not
   stepped from the last texel), the weights by a polynomial (aniso__ewa_weights), the
   texels read by their offsets, four accumulators. The scalar walk's loop ends at every
   line (about 5 texels on the bench scene) with a mispredicted exit and sums one texel
   after another; here every lane of the sums holds a texel. The sums differ from the
   scalar walk's in rounding, and a texel whose Q lies within rounding of a bin's edge may
   take the next bin's weight. A level that reads the border, is stored packed, has 2^29
   texels or more, a side of more than 2^22, or more texels than the list holds, is walked
   by the scalar code. At 4 lanes (SSE2, NEON) the scalar walk is kept: a listed walk there
   (SSE2 packing the list lane by lane) took longer. */
#if defined(ANISO__SIMD) && ANISO__VF >= 8
#define ANISO__EWA_LISTS 1
#endif
#if defined(ANISO__EWA_LISTS)
#define ANISO__EWA_LISTED 512 /* texels a walk lists at most: 4 KB of stack */
typedef struct aniso__ewa_list {
  int at[ANISO__EWA_LISTED + ANISO__VF];  /* the texel's element in the level */
  float q[ANISO__EWA_LISTED + ANISO__VF]; /* its Q */
} aniso__ewa_list;

/* Integer texel positions p of an axis of n texels wrapped by the lane wrap (inv: 1 / n, read
   by repeat and mirror only); *off: the lanes beyond a border edge (none but under a border wrap). */
ANISO__INLINE aniso__vi aniso__ewa_wrap(aniso__vi p, int n, float inv, aniso_wrap mode, aniso__mf *off) {
  aniso__vf x, next;
  aniso__mf off_next;
  aniso__vf_wrap2(aniso__vi_float(p), aniso__vf_set1((float)n), aniso__vf_set1(inv), mode, 0, &x, &next, off,
                  &off_next);
  return aniso__vf_int(x);
}

/* The texels of a level's walk listed, line by line, into at and q (ANISO__EWA_LISTED +
   ANISO__VF of each, the spare lanes of the last vector included); their count, or 0 where the
   scalar walk must take the level (it reads the border, or the list is full). Each line's
   extent and wrap come from lanes, ANISO__VF lines at a time; then each line's texels fill
   whole vectors from the list's end (a line's spare lanes are overwritten by the next), with
   no mask to pack. */
ANISO__PRIVATE int aniso__ewa_list_of(const aniso__ewa_shape *e, const aniso__ewa_frame *f, int *list_at,
                                      float *list_q) {
  const aniso__vi iota = aniso__vi_iota(), one = aniso__vi_set1(1), none = aniso__vi_set1(0);
  const aniso__vi sn = aniso__vi_set1((int)f->sn), so = aniso__vi_set1((int)f->so), last = aniso__vi_set1(f->nn - 1);
  const aniso__vi steps = aniso__vi_mul(iota, sn), stride = aniso__vi_mul(aniso__vi_set1(ANISO__VF), sn);
  const aniso__vf zero = aniso__vf_set1(0.0f), A = aniso__vf_set1(e->A), texel = aniso__vi_float(iota);
  const int far = 1 << 22, mask_n = aniso__lean_mask(f->nn, f->wn); /* a repeat by a mask, or -1 */
  int k, t, m, count = 0, lines = f->k1 - f->k0 + 1;
  int first[ANISO__VF], texels[ANISO__VF], start[ANISO__VF], row[ANISO__VF];
  float x0[ANISO__VF], q0[ANISO__VF];
  float inv_no = 0.0f, inv_nn = 0.0f;
  if (f->io < -far || f->io > far || f->in < -far || f->in > far || f->no > far || f->nn > far) return 0;
  if (f->wo == ANISO_WRAP_REPEAT || f->wo == ANISO_WRAP_MIRROR) inv_no = 1.0f / (float)f->no;
  if (f->wn == ANISO_WRAP_REPEAT || f->wn == ANISO_WRAP_MIRROR) inv_nn = 1.0f / (float)f->nn;
  for (k = 0; k < lines; k += ANISO__VF) {
    aniso__vi kk = aniso__vi_add(aniso__vi_set1(f->k0 + k), iota), line;
    aniso__vf d = aniso__vf_sub(aniso__vi_float(kk), aniso__vf_set1(f->of));
    aniso__vf room = aniso__vf_sub(aniso__vf_set1(e->across), aniso__vf_mul(d, d));
    aniso__vf mid = aniso__vf_add(aniso__vf_set1(f->nf), aniso__vf_mul(aniso__vf_set1(e->slope), d));
    aniso__vf half = aniso__vf_mul(aniso__vf_set1(e->width), aniso__vf_sqrt(aniso__vf_max(room, zero)));
    aniso__vf lo = aniso__vf_sub(zero, aniso__vf_floor(aniso__vf_sub(half, mid)));
    aniso__vf hi = aniso__vf_floor(aniso__vf_add(mid, half));
    aniso__vi i = aniso__vi_add(aniso__vf_int(lo), aniso__vi_set1(f->in));
    aniso__vi i1 = aniso__vi_add(aniso__vf_int(hi), aniso__vi_set1(f->in));
    aniso__vi n = aniso__vi_add(aniso__vi_sub(i1, i), one);
    aniso__mf lanes, off;
    int across;
    line = aniso__ewa_wrap(aniso__vi_add(kk, aniso__vi_set1(f->io)), f->no, inv_no, f->wo, &off);
    lanes = aniso__mf_and(aniso__mf_and(aniso__vi_gt(aniso__vi_set1(f->k1 + 1), kk), aniso__vf_ge(room, zero)),
                          aniso__vi_gt(n, none));
    across = aniso__mf_bits(aniso__mf_and(lanes, aniso__mf_or(aniso__vi_gt(none, i), aniso__vi_gt(i1, last))));
    if (aniso__mf_bits(aniso__mf_and(lanes, off)) || (across && f->wn == ANISO_WRAP_BORDER))
      return 0; /* a line or a run beyond a border edge */
    line = aniso__vi_mul(line, so);
    aniso__vi_store(first, i);
    aniso__vi_store(texels, aniso__vi_select(lanes, n, none));
    aniso__vi_store(row, line);
    aniso__vi_store(start, aniso__vi_add(line, aniso__vi_mul(i, sn)));
    aniso__vf_store(x0, aniso__vf_sub(lo, mid));
    aniso__vf_store(q0, aniso__vf_mul(aniso__vf_mul(d, d), aniso__vf_set1(e->inv_across)));
    for (m = 0; m < ANISO__VF && m < lines - k; m++) { /* line m: its first ANISO__VF texels whatever its length */
      const aniso__vf x = aniso__vf_set1(x0[m]), c = aniso__vf_set1(q0[m]);
      aniso__vf xt = aniso__vf_add(x, texel);
      aniso__vi at = aniso__vi_add(aniso__vi_set1(start[m]), steps);
      aniso__vi pos = aniso__vi_add(aniso__vi_set1(first[m]), iota);
      if (count + texels[m] > ANISO__EWA_LISTED) return 0;
      for (t = 0;;) {
        if (across)
          at = aniso__vi_add(aniso__vi_set1(row[m]),
                             aniso__vi_mul(mask_n >= 0 ? aniso__vi_and(pos, aniso__vi_set1(mask_n))
                                                       : aniso__ewa_wrap(pos, f->nn, inv_nn, f->wn, &off),
                                           sn));
        aniso__vi_store(list_at + count + t, at);
        aniso__vf_store(list_q + count + t, aniso__vf_madd(aniso__vf_mul(A, xt), xt, c));
        if ((t += ANISO__VF) >= texels[m]) break; /* lines of more than ANISO__VF texels: few */
        at = aniso__vi_add(at, stride);
        pos = aniso__vi_add(pos, aniso__vi_set1(ANISO__VF));
        xt = aniso__vf_add(x, aniso__vf_add(texel, aniso__vf_set1((float)t)));
      }
      count += texels[m];
    }
  }
  aniso__vi_store(list_at + count, none); /* the last vector's spare lanes: texel 0, weight 0 */
  aniso__vf_store(list_q + count, aniso__vf_set1(2.0f));
  return count;
}

/* The table's weights (aniso__build_tables) at the middles of the bins of Q, from a
   polynomial rather than a gather: (exp(-2 q) - e^-2) / (1 - e^-2) is K e^z - E with
   z = 1 - 2 q, K = e^-1 / (1 - e^-2), E = e^-2 / (1 - e^-2), and e^z by its Taylor
   series to z^8 (|z| <= 1: within 1.3e-6 of the table). Beyond the last bin (Q >= 1)
   it is negative, so 0. */
ANISO__INLINE aniso__vf aniso__ewa_weights(aniso__vf Q) {
  const float K = 0.42545906411980800f, E = 0.15651764274966565f, size = (float)ANISO__EWA_TABLE;
  aniso__vf bin = aniso__vf_min(aniso__vf_floor(aniso__vf_mul(Q, aniso__vf_set1(size))), aniso__vf_set1(size));
  aniso__vf z = aniso__vf_madd(bin, aniso__vf_set1(-2.0f / size), aniso__vf_set1(1.0f - 1.0f / size));
  aniso__vf w = aniso__vf_set1(K / 40320.0f);
  w = aniso__vf_madd(w, z, aniso__vf_set1(K / 5040.0f));
  w = aniso__vf_madd(w, z, aniso__vf_set1(K / 720.0f));
  w = aniso__vf_madd(w, z, aniso__vf_set1(K / 120.0f));
  w = aniso__vf_madd(w, z, aniso__vf_set1(K / 24.0f));
  w = aniso__vf_madd(w, z, aniso__vf_set1(K / 6.0f));
  w = aniso__vf_madd(w, z, aniso__vf_set1(K / 2.0f));
  w = aniso__vf_madd(w, z, aniso__vf_set1(K));
  w = aniso__vf_madd(w, z, aniso__vf_set1(K - E));
  return aniso__vf_max(w, aniso__vf_set1(0.0f));
}

/* The sum of n listed texels (at, q: whole vectors, the spare lanes weighing 0) of level L,
   their weights' total in *weights. */
ANISO__INLINE aniso__v4 aniso__ewa_listed_sum(const aniso__level *L, const int *list_at, const float *list_q, int n,
                                              float *weights) {
  aniso__vf a0 = aniso__vf_set1(0.0f), a1 = a0, a2 = a0, a3 = a0, ws = a0;
  aniso__v4 group[ANISO__VF / 4];
  float sum[ANISO__VF];
  int k, m;
  for (k = 0; k < n; k += ANISO__VF) { /* four vectors of ANISO__VF / 4 texels; plain loads (gathers: slower) */
    const int *at = list_at + k;
    aniso__vf w = aniso__ewa_weights(aniso__vf_load(list_q + k)), t0, t1, t2, t3;
    if (L->texels16) {
      t0 = aniso__vf_texels16(L->texels16, at);
      t1 = aniso__vf_texels16(L->texels16, at + ANISO__VF / 4);
      t2 = aniso__vf_texels16(L->texels16, at + ANISO__VF / 2);
      t3 = aniso__vf_texels16(L->texels16, at + 3 * ANISO__VF / 4);
    } else {
      t0 = aniso__vf_texels(L->texels, at);
      t1 = aniso__vf_texels(L->texels, at + ANISO__VF / 4);
      t2 = aniso__vf_texels(L->texels, at + ANISO__VF / 2);
      t3 = aniso__vf_texels(L->texels, at + 3 * ANISO__VF / 4);
    }
    a0 = aniso__vf_madd(t0, aniso__vf_spread4(w, 0), a0);
    a1 = aniso__vf_madd(t1, aniso__vf_spread4(w, 1), a1);
    a2 = aniso__vf_madd(t2, aniso__vf_spread4(w, 2), a2);
    a3 = aniso__vf_madd(t3, aniso__vf_spread4(w, 3), a3);
    ws = aniso__vf_add(ws, w);
  }
  *weights = aniso__vf_total(ws);
  aniso__vf_store(sum, aniso__vf_add(aniso__vf_add(a0, a1), aniso__vf_add(a2, a3)));
  for (k = 0; k < ANISO__VF / 4; k++) group[k] = aniso__v4_load(sum + 4 * k);
  for (m = ANISO__VF / 4; m > 1; m /= 2) /* neighbours first */
    for (k = 0; k < m / 2; k++) group[k] = aniso__v4_add(group[2 * k], group[2 * k + 1]);
  return group[0];
}

/* Whether level L's walk may be listed (by its storage and size). */
ANISO__INLINE int aniso__ewa_listable(const aniso__level *L) {
  return (L->texels || L->texels16) && (double)L->w * L->h < 536870912.0;
}

ANISO__PRIVATE aniso__v4 aniso__ewa_walk_listed(const aniso_texture *t, const aniso__params *p, int l,
                                                const aniso__ewa_shape *e, const aniso__ewa_frame *found,
                                                aniso__real u, aniso__real v) {
  const aniso__level *L = &t->level[l];
  aniso__ewa_list g;
  aniso__ewa_frame f;
  aniso__v4 sum;
  float weights;
  int n;
  if (!aniso__ewa_listable(L)) return aniso__ewa_walk(t, p, l, e, found, u, v);
  if (found) f = *found;
  else aniso__ewa_frame_of(t, p, l, e, u, v, &f);
  if (!(n = aniso__ewa_list_of(e, &f, g.at, g.q))) return aniso__ewa_walk(t, p, l, e, &f, u, v);
  sum = aniso__ewa_listed_sum(L, g.at, g.q, n, &weights);
  if (!(weights > 0.0f)) return aniso__bilinear(L, p, u, v); /* as the scalar walk */
  return aniso__v4_mul(sum, aniso__v4_set1(1.0f / weights));
}
#define ANISO__EWA_WALK aniso__ewa_walk_listed
#else
#define ANISO__EWA_WALK aniso__ewa_walk
#endif

/* The last level is the mean whatever the ellipse; the walk must not even start there,
   as the reach of a huge footprint (kept only by the level bound) overflows an int. */
ANISO__PRIVATE aniso__v4 aniso__ewa_level(const aniso_texture *t, const aniso__params *p, int l,
                                          const aniso__ewa_shape *e, const aniso__ewa_frame *f, aniso__real u,
                                          aniso__real v) {
  if (t->level[l].w == 1 && t->level[l].h == 1) return aniso__texel(&t->level[l], 0, 0);
  return ANISO__EWA_WALK(t, p, l, e, f, u, v);
}

/* Heckbert's EWA with the eccentricity clamped on the true axes (the minor widened to
   major / max_anisotropy), on level l where that minor radius is 2^(1/4) to 2^(5/4)
   texels, blended with level l + 1 only over the top quarter of that range. Heckbert's
   unit reconstruction term, added on whichever level is read, widens a one-texel minor
   axis to sqrt(2): the usual pair (minor 1 to 2 texels, then 0.5 to 1 on the coarser,
   blended all the way) is blurrier than EWA on level 0 (tests/test_quality.c's scene;
   docs/PERFORMANCE.md); this pair is about as sharp as level l alone, for as many
   texels as before, and still continuous. Magnified footprints need nothing special:
   the unit term makes them a one-texel Gaussian, as sharp as bilinear, so no seam. */
#define ANISO__EWA_FINER 0.70710678118654752 /* radius^2 times this: a quarter of a level finer */
ANISO__PRIVATE aniso__real aniso__plan_ewa(const aniso__params *p, const aniso__footprint *fp, aniso__plan *pl) {
  aniso__ewa_axes *k = &pl->axes;
  pl->probes = 0;
  pl->unbounded = fp->unbounded;
  if (fp->unbounded) { /* the last level (1 x 1): its texel */
    k->major2 = k->minor2 = k->ct = 0;
    k->cs = 1;
    return ANISO__HUGE;
  }
  k->major2 = fp->major2;
  k->minor2 = fp->minor2;
  if (k->major2 > p->anisotropy * p->anisotropy * k->minor2) k->minor2 = k->major2 / (p->anisotropy * p->anisotropy);
  aniso__major_direction(fp, &k->cs, &k->ct);
  return k->minor2 * ANISO__R(ANISO__EWA_FINER);
}

/* EWA's plan on its picked levels: the blend over the top quarter only, then as many
   levels coarser as its texel bound asks. On the coarsest level of a short chain (a
   view's) the kept ellipse shrinks instead, to what a full chain's pixel reads at most
   (about 32 max_anisotropy texels: a coarser level would have held it there). */
ANISO__PRIVATE void aniso__plan_ewa_bound(const aniso_texture *t, const aniso__params *p, aniso__plan *pl, int l);
ANISO__PRIVATE void aniso__plan_ewa_levels(const aniso_texture *t, const aniso__params *p, aniso__plan *pl) {
  int l = pl->unbounded ? t->levels - 1 : pl->level;
  aniso__ewa_shape_at(t, &pl->axes, l, &pl->shape);
  aniso__plan_ewa_bound(t, p, pl, l);
}

/* The rest of EWA's plan, its shape on level l (its picked level, or the last where
   unbounded) found. */
ANISO__PRIVATE void aniso__plan_ewa_bound(const aniso_texture *t, const aniso__params *p, aniso__plan *pl, int l) {
  aniso__ewa_shape *e = &pl->shape;
  aniso__real texels, most;
  pl->frac = pl->frac > 0.75f ? 4.0f * (pl->frac - 0.75f) : 0.0f; /* exact in float */
  while (l < t->levels - 1 && ANISO__R(3.14159265) * e->root + 2 * e->rt > ANISO__R(ANISO__EWA_MAX_TEXELS))
    aniso__ewa_shape_at(t, &pl->axes, ++l, e);
  if (l == t->levels - 1) pl->frac = 0.0f;
  pl->level = l;
  most = ANISO__R(32) * p->anisotropy;
  while ((t->level[l].w > 1 || t->level[l].h > 1) && (texels = ANISO__R(3.14159265) * e->root + 2 * e->rt) > most) {
    aniso__real f = ANISO__R(0.9) * most / texels; /* the area's share, about (the unit term aside) */
    pl->axes.major2 *= f;
    pl->axes.minor2 *= f;
    aniso__ewa_shape_at(t, &pl->axes, l, e);
  }
}

/* EWA by its plan; f, where not NULL, the walk's frame on the plan's level (found with the
   chunk's: aniso__ewa_frames_simd). */
ANISO__PRIVATE aniso__v4 aniso__filter_ewa(const aniso_texture *t, const aniso__params *p, const aniso__plan *pl,
                                           const aniso__ewa_frame *f, aniso__real u, aniso__real v) {
  aniso__ewa_shape e;
  aniso__v4 out;
  int l = pl->level;
  out = aniso__ewa_level(t, p, l, &pl->shape, f, u, v);
  if (pl->frac > 0.0f) {
    aniso__ewa_shape_at(t, &pl->axes, l + 1, &e);
    out = aniso__v4_lerp(out, aniso__ewa_level(t, p, l + 1, &e, NULL, u, v), pl->frac);
  }
  return out;
}

#if defined(ANISO__SIMD)
/* EWA's kept ellipses of ANISO__VD pixels (aniso__ewa_axes), an array per term. */
typedef struct aniso__ewa_lane_axes {
  double major2[ANISO__VD], minor2[ANISO__VD], cs[ANISO__VD], ct[ANISO__VD];
} aniso__ewa_lane_axes;

/* aniso__plan_ewa for the first n pixels of a chunk (n a multiple of ANISO__VD) in double
   lanes, with aniso__major_direction's operations in its order: the same plans. Each
   pixel's radius2 to pick its levels by (those without a footprint keep theirs). */
ANISO__INLINE void aniso__plan_ewa_simd(const aniso__params *p, const aniso__chunk_arrays *B, int n,
                                        aniso__plan *plan, double *radius2) {
  const aniso__vd most = aniso__vd_set1(p->anisotropy * p->anisotropy);
  aniso__ewa_lane_axes X;
  int k, j;
  for (k = 0; k < n; k += ANISO__VD) {
    aniso__vd big = aniso__vd_load(B->major2 + k), small = aniso__vd_load(B->minor2 + k), cs, ct;
    small = aniso__vd_select(aniso__vd_gt(big, aniso__vd_mul(most, small)), aniso__vd_div(big, most), small);
    aniso__lane_major_direction(B, k, &cs, &ct);
    aniso__vd_store(X.major2, big);
    aniso__vd_store(X.minor2, small);
    aniso__vd_store(X.cs, cs);
    aniso__vd_store(X.ct, ct);
    ANISO__UNROLL(8) for (j = 0; j < ANISO__VD; j++) {
      aniso__plan *pl = &plan[k + j];
      aniso__ewa_axes *x = &pl->axes;
      if (!((B->done >> (k + j)) & 1u)) continue;
      pl->probes = 0;
      pl->unbounded = (int)((B->unbounded >> (k + j)) & 1u);
      if (pl->unbounded) { /* the last level (1 x 1): its texel */
        x->major2 = x->minor2 = x->ct = 0;
        x->cs = 1;
        radius2[k + j] = ANISO__HUGE;
        continue;
      }
      x->major2 = X.major2[j];
      x->minor2 = X.minor2[j];
      x->cs = X.cs[j];
      x->ct = X.ct[j];
      radius2[k + j] = x->minor2 * ANISO__R(ANISO__EWA_FINER);
    }
  }
}

/* The shapes of ANISO__VD pixels' kept ellipses on their levels (of sides), with
   aniso__ewa_shape_at's operations in its order; an array per term. */
typedef struct aniso__ewa_lane_shapes {
  double a[ANISO__VD], b[ANISO__VD], c[ANISO__VD], det[ANISO__VD], rs[ANISO__VD], rt[ANISO__VD], root[ANISO__VD];
  float across[ANISO__VD], A[ANISO__VD], slope[ANISO__VD], width[ANISO__VD], inv_across[ANISO__VD];
  int by_column;
} aniso__ewa_lane_shapes;
ANISO__INLINE void aniso__ewa_shapes_at(const aniso_texture *t, const aniso__lane_sides *sides,
                                        const aniso__ewa_lane_axes *X, aniso__ewa_lane_shapes *S) {
  const aniso__vd one = aniso__vd_set1(1.0), big = aniso__vd_load(X->major2), small = aniso__vd_load(X->minor2);
  const aniso__vd cs = aniso__vd_load(X->cs), ct = aniso__vd_load(X->ct);
  const aniso__vd sx = aniso__vd_mul(sides->w, aniso__vd_set1(t->inv_w));
  const aniso__vd sy = aniso__vd_mul(sides->h, aniso__vd_set1(t->inv_h));
  aniso__vd a = aniso__vd_add(aniso__vd_mul(aniso__vd_mul(aniso__vd_add(aniso__vd_mul(aniso__vd_mul(big, cs), cs),
                                                                        aniso__vd_mul(aniso__vd_mul(small, ct), ct)),
                                                         sx),
                                           sx),
                              one);
  aniso__vd b = aniso__vd_mul(aniso__vd_mul(aniso__vd_mul(aniso__vd_mul(aniso__vd_sub(big, small), cs), ct), sx), sy);
  aniso__vd c = aniso__vd_add(aniso__vd_mul(aniso__vd_mul(aniso__vd_add(aniso__vd_mul(aniso__vd_mul(big, ct), ct),
                                                                        aniso__vd_mul(aniso__vd_mul(small, cs), cs)),
                                                         sy),
                                           sy),
                              one);
  aniso__vd det = aniso__vd_sub(aniso__vd_mul(a, c), aniso__vd_mul(b, b)), root = aniso__vd_sqrt(det), across, inv;
  aniso__md column = aniso__vd_gt(c, a);
  across = aniso__vd_select(column, a, c);
  inv = aniso__vd_div(one, across);
  S->by_column = aniso__md_bits(column);
  aniso__vd_store(S->a, a);
  aniso__vd_store(S->b, b);
  aniso__vd_store(S->c, c);
  aniso__vd_store(S->det, det);
  aniso__vd_store(S->rs, aniso__vd_sqrt(a));
  aniso__vd_store(S->rt, aniso__vd_sqrt(c));
  aniso__vd_store(S->root, root);
  aniso__vd_store_float(S->across, across);
  aniso__vd_store_float(S->A, aniso__vd_div(across, det));
  aniso__vd_store_float(S->slope, aniso__vd_mul(b, inv));
  aniso__vd_store_float(S->width, aniso__vd_mul(root, inv));
  aniso__vd_store_float(S->inv_across, inv);
}

/* aniso__plan_finish for EWA on the first n pixels of a chunk (n a multiple of ANISO__VD),
   their levels picked: the shapes on those levels in lanes, then aniso__plan_ewa_bound a
   pixel each. */
ANISO__INLINE void aniso__plan_ewa_shapes_simd(const aniso_texture *t, const aniso__params *p, const int *level,
                                               const float *frac, int n, aniso__pixels done, aniso__plan *plan) {
  aniso__ewa_lane_axes X;
  int on[ANISO__VD], k, j;
  for (k = 0; k < n; k += ANISO__VD) {
    aniso__lane_sides sides;
    aniso__ewa_lane_shapes S;
    ANISO__UNROLL(8) for (j = 0; j < ANISO__VD; j++) {
      const aniso__ewa_axes *x = &plan[k + j].axes;
      int mine = (done >> (k + j)) & 1u;
      on[j] = mine && plan[k + j].unbounded ? t->levels - 1 : level[k + j];
      X.major2[j] = mine ? x->major2 : 0.0; /* the others' plans are not set */
      X.minor2[j] = mine ? x->minor2 : 0.0;
      X.cs[j] = mine ? x->cs : 1.0;
      X.ct[j] = mine ? x->ct : 0.0;
    }
    aniso__level_sides(t, on, &sides);
    aniso__ewa_shapes_at(t, &sides, &X, &S);
    for (j = 0; j < ANISO__VD; j++) {
      aniso__plan *pl = &plan[k + j];
      aniso__ewa_shape *e = &pl->shape;
      if (!((done >> (k + j)) & 1u)) continue;
      pl->level = level[k + j];
      pl->frac = frac[k + j];
      e->a = S.a[j];
      e->b = S.b[j];
      e->c = S.c[j];
      e->det = S.det[j];
      e->rs = S.rs[j];
      e->rt = S.rt[j];
      e->root = S.root[j];
      e->by_column = (S.by_column >> j) & 1;
      e->across = S.across[j];
      e->A = S.A[j];
      e->slope = S.slope[j];
      e->width = S.width[j];
      e->inv_across = S.inv_across[j];
      aniso__plan_ewa_bound(t, p, pl, on[j]);
    }
  }
}

/* The walks' frames of ANISO__VD pixels (bits mine) on their plans' levels: the centres'
   texel coordinates and their floors in double lanes (aniso__texel_centre's operations;
   under clamp and border the coordinates that it would move are left to it), then
   aniso__ewa_frame_from a pixel each. The bits of the pixels whose frame was found. */
ANISO__INLINE int aniso__ewa_frames_simd(const aniso_texture *t, const aniso__params *p, const aniso__plan *plan,
                                         const double *u, const double *v, int mine, aniso__ewa_frame *frame) {
  const aniso__vd half = aniso__vd_set1(0.5);
  double s[ANISO__VD], r[ANISO__VD], fs[ANISO__VD], fr[ANISO__VD];
  int level[ANISO__VD], found = 0, j;
  aniso__lane_sides sides;
  aniso__vd x, y;
  ANISO__UNROLL(8) for (j = 0; j < ANISO__VD; j++) level[j] = (mine >> j) & 1 ? plan[j].level : 0;
  aniso__level_sides(t, level, &sides);
  x = aniso__vd_sub(aniso__vd_mul(aniso__vd_period(aniso__vd_load(u), p->wrap_u), sides.w), half);
  y = aniso__vd_sub(aniso__vd_mul(aniso__vd_period(aniso__vd_load(v), p->wrap_v), sides.h), half);
  aniso__vd_store(s, x);
  aniso__vd_store(r, y);
  aniso__vd_store(fs, aniso__vd_floor(x));
  aniso__vd_store(fr, aniso__vd_floor(y));
  for (j = 0; j < ANISO__VD; j++) {
    const aniso__level *L = &t->level[level[j]];
    const aniso__ewa_shape *e = &plan[j].shape;
    if (!((mine >> j) & 1) || (L->w == 1 && L->h == 1)) continue; /* the last level: no walk (aniso__ewa_level) */
    if (!aniso__centre_kept(s[j], L->w, p->wrap_u, e->rs) || !aniso__centre_kept(r[j], L->h, p->wrap_v, e->rt))
      continue;
    aniso__ewa_frame_from(L, p, e, s[j], r[j], fs[j], fr[j], &frame[j]);
    found |= 1 << j;
  }
  return found;
}

/* The box of the texels that the walks of a block of count pixels (those found:
   aniso__ewa_frames_simd) read on the first one's level, around their centres (half extents
   rs and rt), asked for before any walk. */
ANISO__INLINE void aniso__ewa_prefetch(const aniso_texture *t, const aniso__plan *plan, const aniso__ewa_frame *frame,
                                       int found, int count) {
  float s0 = FLT_MAX, s1 = -FLT_MAX, t0 = FLT_MAX, t1 = -FLT_MAX;
  int level = -1, j;
  for (j = 0; j < count; j++) { /* a pixel not found has no frame, and no shape unless it has a footprint */
    const aniso__ewa_shape *e = &plan[j].shape;
    const aniso__ewa_frame *f = &frame[j];
    float o, n, cs, ct;
    if (!((found >> j) & 1) || (level >= 0 && plan[j].level != level) || !(e->rs <= 64 && e->rt <= 64)) continue;
    o = (float)f->io + f->of;
    n = (float)f->in + f->nf;
    cs = e->by_column ? o : n;
    ct = e->by_column ? n : o;
    level = plan[j].level;
    s0 = cs - (float)e->rs < s0 ? cs - (float)e->rs : s0;
    s1 = cs + (float)e->rs > s1 ? cs + (float)e->rs : s1;
    t0 = ct - (float)e->rt < t0 ? ct - (float)e->rt : t0;
    t1 = ct + (float)e->rt > t1 ? ct + (float)e->rt : t1;
  }
  if (level >= 0) aniso__prefetch_box(&t->level[level], s0, s1, t0, t1);
}

#if defined(ANISO__EWA_LISTS)
/* The walks of a block of pixels (both levels of a blended one), listed one after another
   (each list from a whole vector) before any is summed: the sums of a walk summed right
   after its listing waited for the list's stores, which their loads span. */
#define ANISO__EWA_POOL (2 * ANISO__EWA_LISTED + 2 * ANISO__VF) /* 8 KB of stack */
typedef struct aniso__ewa_listed_walk {
  int level, slot, first, count; /* slot: the walk's value in the block's */
  aniso__real u, v;
} aniso__ewa_listed_walk;
typedef struct aniso__ewa_walks {
  int count, used; /* the walks listed and not yet summed; the slots of the pool they take */
  aniso__ewa_listed_walk walk[2 * ANISO__PREFETCH_BLOCK];
  int at[ANISO__EWA_POOL];
  float q[ANISO__EWA_POOL];
} aniso__ewa_walks;

/* The walks listed so far summed into their values. */
ANISO__INLINE void aniso__ewa_sum_walks(const aniso_texture *t, const aniso__params *p, aniso__ewa_walks *w,
                                        aniso__v4 *value) {
  int k;
  for (k = 0; k < w->count; k++) {
    const aniso__ewa_listed_walk *x = &w->walk[k];
    const aniso__level *L = &t->level[x->level];
    float weights;
    aniso__v4 sum = aniso__ewa_listed_sum(L, w->at + x->first, w->q + x->first, x->count, &weights);
    value[x->slot] = weights > 0.0f ? aniso__v4_mul(sum, aniso__v4_set1(1.0f / weights))
                                    : aniso__bilinear(L, p, x->u, x->v); /* as the scalar walk */
  }
  w->count = w->used = 0;
}

/* Level l's walk (shape e; frame f, or NULL) into the block's lists, its value (value[slot])
   left to aniso__ewa_sum_walks; where it is not listed, its value at once. */
ANISO__INLINE void aniso__ewa_list_walk(const aniso_texture *t, const aniso__params *p, int l,
                                        const aniso__ewa_shape *e, const aniso__ewa_frame *f, aniso__real u,
                                        aniso__real v, aniso__ewa_walks *w, int slot, aniso__v4 *value) {
  const aniso__level *L = &t->level[l];
  aniso__ewa_listed_walk *x;
  aniso__ewa_frame own;
  int n;
  if (L->w == 1 && L->h == 1) { /* the last level (aniso__ewa_level) */
    value[slot] = aniso__texel(L, 0, 0);
    return;
  }
  if (!aniso__ewa_listable(L)) {
    value[slot] = aniso__ewa_walk(t, p, l, e, f, u, v);
    return;
  }
  if (!f) {
    aniso__ewa_frame_of(t, p, l, e, u, v, &own);
    f = &own;
  }
  if (w->used + ANISO__EWA_LISTED + ANISO__VF > ANISO__EWA_POOL) aniso__ewa_sum_walks(t, p, w, value);
  if (!(n = aniso__ewa_list_of(e, f, w->at + w->used, w->q + w->used))) {
    value[slot] = aniso__ewa_walk(t, p, l, e, f, u, v);
    return;
  }
  x = &w->walk[w->count++];
  x->level = l;
  x->slot = slot;
  x->first = w->used;
  x->count = n;
  x->u = u;
  x->v = v;
  w->used += (n + ANISO__VF - 1) / ANISO__VF * ANISO__VF;
}

/* aniso__filter_ewa for the pixels of a block (bits done; found: those whose frame is
   found), every walk listed before any is summed; into out. Out of line: its lists are on
   the stack under EWA alone. */
ANISO__OUT_OF_LINE void aniso__ewa_block(const aniso_texture *t, const aniso__params *p, const aniso__plan *plan,
                                         const aniso__ewa_frame *frame, int done, int found, const double *u,
                                         const double *v, int count, float *out) {
  aniso__ewa_walks w;
  aniso__v4 value[2 * ANISO__PREFETCH_BLOCK];
  int j;
  w.count = w.used = 0;
  for (j = 0; j < count; j++) {
    const aniso__plan *pl = &plan[j];
    if (!((done >> j) & 1)) continue;
    aniso__ewa_list_walk(t, p, pl->level, &pl->shape, (found >> j) & 1 ? &frame[j] : NULL, u[j], v[j], &w, j,
                         value);
    if (pl->frac > 0.0f) {
      aniso__ewa_shape e;
      aniso__ewa_shape_at(t, &pl->axes, pl->level + 1, &e);
      aniso__ewa_list_walk(t, p, pl->level + 1, &e, NULL, u[j], v[j], &w, ANISO__PREFETCH_BLOCK + j, value);
    }
  }
  aniso__ewa_sum_walks(t, p, &w, value);
  for (j = 0; j < count; j++)
    if ((done >> j) & 1)
      aniso__store_linear(t, p,
                          plan[j].frac > 0.0f ? aniso__v4_lerp(value[j], value[ANISO__PREFETCH_BLOCK + j], plan[j].frac)
                                              : value[j],
                          out + 4 * j);
}
#endif
#endif

/* ---- a pixel's plan and filter: every filter's entry ----------------------------------------- */

/* The footprint of a pixel at (u, v) with ellipse e, or 0 for no footprint (non-finite
   input, no ellipse). */
ANISO__PRIVATE int aniso__prepare(const aniso_texture *t, const aniso__params *p, aniso__real u, aniso__real v,
                                  const aniso_ellipse *e, aniso__footprint *fp) {
  aniso__real A = (aniso__real)e->A, B = (aniso__real)e->B, C = (aniso__real)e->C, F = (aniso__real)e->F;
  /* all six finite: x - x is 0 for each finite x, NaN for an infinite one or NaN (one test, not six) */
  if (!((u - u) + (v - v) + (A - A) + (B - B) + (C - C) + (F - F) == 0)) return 0;
  return aniso__footprint_of(t, A, B, C, F, p->filter, fp);
}

/* A prepared footprint's plan up to its level choice: the squared radius to pick its
   levels from (aniso__pick_level), then aniso__plan_finish; the plan of every pixel,
   NEAREST and BILINEAR level 0 without either, is aniso__plan_of. */
ANISO__PRIVATE aniso__real aniso__plan_start(const aniso_texture *t, const aniso__params *p, const aniso__footprint *fp,
                                        aniso__plan *pl) {
  switch (p->filter) {
  case ANISO_FILTER_TRILINEAR: if (ANISO__KEPT(ANISO_FILTER_TRILINEAR)) return aniso__plan_trilinear(fp, pl); break;
  case ANISO_FILTER_ANISOTROPIC:
    if (ANISO__KEPT(ANISO_FILTER_ANISOTROPIC)) return aniso__plan_anisotropic(t, p, fp, pl);
    break;
  case ANISO_FILTER_EWA: if (ANISO__KEPT(ANISO_FILTER_EWA)) return aniso__plan_ewa(p, fp, pl); break;
  case ANISO_FILTER_EWA_FAST: if (ANISO__KEPT(ANISO_FILTER_EWA_FAST)) return aniso__plan_ewa_fast(t, p, fp, pl); break;
  default: break;
  }
  pl->probes = 0;
  return 0;
}

/* The rest of a plan on the levels picked (NEAREST and BILINEAR: level 0). Only TRILINEAR
   and the filters after it come here; the test keeps gcc -O3's layout of the SIMD spans
   good for NEAREST to TRILINEAR. */
ANISO__PRIVATE void aniso__plan_finish(const aniso_texture *t, const aniso__params *p, aniso__plan *pl, int level,
                                       float frac) {
  pl->level = p->filter <= ANISO_FILTER_BILINEAR ? 0 : level;
  pl->frac = p->filter <= ANISO_FILTER_BILINEAR ? 0.0f : frac;
  if (p->filter == ANISO_FILTER_EWA && ANISO__KEPT(ANISO_FILTER_EWA)) aniso__plan_ewa_levels(t, p, pl);
  else if (pl->probes > 0 && (ANISO__KEPT(ANISO_FILTER_ANISOTROPIC) || ANISO__KEPT(ANISO_FILTER_EWA_FAST)))
    aniso__bound_probe_line(t, pl);
}

ANISO__PRIVATE void aniso__plan_of(const aniso_texture *t, const aniso__params *p, const aniso__footprint *fp,
                                   aniso__plan *pl) {
  float frac;
  int level;
  if (p->filter <= ANISO_FILTER_BILINEAR || !ANISO__KEPT_AFTER(ANISO_FILTER_BILINEAR)) { /* level 0, nothing to pick */
    pl->level = pl->probes = 0;
    pl->frac = 0.0f;
    return;
  }
  level = aniso__pick_level(t, p, aniso__plan_start(t, p, fp, pl), &frac);
  aniso__plan_finish(t, p, pl, level, frac);
}

/* The filter on a plan: out in linear units. */
ANISO__PRIVATE void aniso__filter(const aniso_texture *t, const aniso__params *p, const aniso__plan *pl, aniso__real u,
                                  aniso__real v, float out[4]) {
  aniso__v4 r;
  switch (p->filter) {
  case ANISO_FILTER_NEAREST: aniso__nearest_out(t, p, aniso__nearest_at(&t->level[0], p, u, v), out); return;
  case ANISO_FILTER_BILINEAR: r = aniso__bilinear(&t->level[0], p, u, v); break;
  case ANISO_FILTER_TRILINEAR:
    r = ANISO__KEPT(ANISO_FILTER_TRILINEAR) ? aniso__trilinear(t, p, pl->level, pl->frac, u, v) : aniso__v4_set1(0.0f);
    break;
  case ANISO_FILTER_ANISOTROPIC:
    r = ANISO__KEPT(ANISO_FILTER_ANISOTROPIC) ? aniso__filter_anisotropic(t, p, pl, u, v) : aniso__v4_set1(0.0f);
    break;
  case ANISO_FILTER_EWA_FAST:
    r = ANISO__KEPT(ANISO_FILTER_EWA_FAST) ? aniso__filter_ewa_fast(t, p, pl, u, v) : aniso__v4_set1(0.0f);
    break;
  default: r = ANISO__KEPT(ANISO_FILTER_EWA) ? aniso__filter_ewa(t, p, pl, NULL, u, v) : aniso__v4_set1(0.0f); break;
  } /* (a filter left out is never p->filter: aniso__params_from) */
  aniso__store_linear(t, p, r, out);
}

/* Every filter's entry: 1 and out written, or 0 and nothing written for no footprint. */
ANISO__PRIVATE int aniso__sample_d(const aniso_texture *t, const aniso__params *p, aniso__real u, aniso__real v,
                                   const aniso_ellipse *e, float out[4]) {
  aniso__footprint fp;
  aniso__plan pl;
  aniso__params q;
  /* the mag filter: NEAREST or BILINEAR */
  if (p->mag != p->filter &&
      aniso__magnified(t, p, (aniso__real)e->A, (aniso__real)e->B, (aniso__real)e->C, (aniso__real)e->F)) {
    q = *p;
    q.filter = q.mag; /* and no mag filter */
    p = &q;
  }
  if (!aniso__prepare(t, p, u, v, e, &fp)) return 0;
  aniso__plan_of(t, p, &fp, &pl);
  aniso__filter(t, p, &pl, u, v, out);
  if (p->huge_border) aniso__huge_border_linear(t, p, out);
  return 1;
}

ANISO__PRIVATE void aniso__sample(const aniso_texture *t, const aniso_sampler *s, float u, float v,
                                  const aniso_ellipse *e, float out[4]) {
  aniso__params p;
  if (!out) return;
  if (s && e && aniso__texture_ok(t)) {
    aniso__params_from(t, s, &p);
    if (aniso__sample_d(t, &p, (aniso__real)u, (aniso__real)v, e, out))
      return;
  }
  out[0] = out[1] = out[2] = out[3] = 0.0f;
}
#if !defined(ANISO__PASS)
ANISODEF void aniso_sample(const aniso_texture *t, const aniso_sampler *s, float u, float v,
                           const aniso_ellipse *e, float out[4]) {
  ANISO__DISPATCHED(sample)(t, s, u, v, e, out);
}
#endif

/* ---- outputs: float, sRGB bytes, RGB565 ------------------------------------------------------ */

/* The sRGB byte of linear x, exactly rounded: how many thresholds lie at or below x.
   Scalar builds: aniso__srgb_byte_of takes the byte at the start of x's bucket from a
   table, then two comparisons, in integers and for the colour only (cheaper than a guess
   in float on a Cortex-M4F).
   SIMD builds encode in lanes (aniso__encode_rgba8 below): 255 s(x) from a polynomial in
   sqrt(x) to within 0.008 (s: the sRGB encoding) gives the byte, but within 0.008 of a
   half, where one comparison with the threshold of the byte or one less settles it.
   Every float agrees with the binary search. */
ANISO__INLINE unsigned char aniso__linear_byte(float x) {
  return (unsigned char)(x >= 1.0f ? 255 : x > 0.0f ? (int)(x * 255.0f + 0.5f) : 0);
}

/* RGB565 out: the linear values where round(n enc(x)) changes (n = 31 for red and blue,
   63 for green; enc the sRGB encoding, or none), each the least float x with
   n enc(x) >= k + 1/2 in double (tests/test_storage.c checks every flag against that
   reference). One comparison with them settles a code: after the buckets below (sRGB),
   or after floor(n x + 0.4) (linear, aniso__level565). */
static const float aniso__srgb_level5[31] = {
    0.00124837714f, 0.00379239302f, 0.00727720233f, 0.0121432748f, 0.0185142588f, 0.0265001059f, 0.0362005085f,
    0.0477071144f, 0.0611050725f, 0.0764741227f, 0.0938894376f, 0.113422237f, 0.135140345f, 0.159108534f,
    0.185388908f, 0.214041144f, 0.24512279f, 0.278689355f, 0.31479463f, 0.353490651f, 0.394827962f,
    0.438855767f, 0.485621899f, 0.535172939f, 0.587554336f, 0.642810583f, 0.700984955f, 0.762120008f,
    0.826257229f, 0.893437326f, 0.963700235f};
static const float aniso__srgb_level6[63] = {
    0.000614280812f, 0.00184284244f, 0.00307140406f, 0.00445438223f, 0.00614642631f, 0.00816389639f, 0.0105225826f,
    0.0132372426f, 0.0163217708f, 0.0197893195f, 0.0236523915f, 0.0279229265f, 0.032612361f, 0.0377316736f,
    0.0432914495f, 0.0493018962f, 0.0557728894f, 0.0627139956f, 0.0701344982f, 0.0780434161f, 0.0864495337f,
    0.0953613892f, 0.104787327f, 0.114735499f, 0.125213847f, 0.136230171f, 0.147792056f, 0.159906968f,
    0.172582239f, 0.18582502f, 0.19964236f, 0.214041144f, 0.229028195f, 0.244610161f, 0.260793626f,
    0.27758503f, 0.294990718f, 0.313016981f, 0.331669956f, 0.350955755f, 0.370880306f, 0.391449571f,
    0.412669361f, 0.434545428f, 0.457083434f, 0.480288982f, 0.504167616f, 0.52872479f, 0.553965926f,
    0.579896331f, 0.606521249f, 0.633845985f, 0.661875665f, 0.690615356f, 0.720070183f, 0.750245035f,
    0.781144917f, 0.812774718f, 0.845139265f, 0.878243387f, 0.912091851f, 0.946689248f, 0.982040405f};
static const float aniso__linear_level5[31] = {
    0.0161290336f, 0.0483870991f, 0.0806451663f, 0.11290323f, 0.145161301f, 0.177419364f, 0.209677428f,
    0.241935492f, 0.274193555f, 0.306451619f, 0.338709682f, 0.370967746f, 0.403225809f, 0.435483873f,
    0.467741936f, 0.5f, 0.532258093f, 0.564516187f, 0.59677422f, 0.629032314f, 0.661290348f,
    0.693548441f, 0.725806475f, 0.758064568f, 0.790322602f, 0.822580695f, 0.854838729f, 0.887096822f,
    0.919354856f, 0.951612949f, 0.983870983f};
static const float aniso__linear_level6[63] = {
    0.00793650839f, 0.0238095243f, 0.039682541f, 0.055555556f, 0.0714285746f, 0.0873015895f, 0.103174604f,
    0.119047619f, 0.134920642f, 0.150793657f, 0.166666672f, 0.182539687f, 0.198412701f, 0.214285716f,
    0.230158731f, 0.246031746f, 0.261904776f, 0.277777791f, 0.293650806f, 0.309523821f, 0.325396836f,
    0.341269851f, 0.357142866f, 0.373015881f, 0.388888896f, 0.40476191f, 0.420634925f, 0.43650794f,
    0.452380955f, 0.46825397f, 0.484126985f, 0.5f, 0.515873075f, 0.531746089f, 0.547619104f,
    0.563492119f, 0.579365134f, 0.595238149f, 0.611111164f, 0.626984179f, 0.642857194f, 0.658730209f,
    0.674603224f, 0.690476239f, 0.706349254f, 0.722222269f, 0.738095284f, 0.753968298f, 0.769841313f,
    0.785714328f, 0.801587343f, 0.817460358f, 0.833333373f, 0.849206388f, 0.865079403f, 0.880952418f,
    0.896825433f, 0.912698448f, 0.928571463f, 0.944444478f, 0.960317492f, 0.976190507f, 0.992063522f};

/* The scalar builds' table, integers only (no FPU needed): bucket i of [2^-13, 1) holds
   the floats whose bits, less 2^-13's, are i in bits 17 and up (the exponent and the
   top 6 mantissa bits); its entry is the byte at its start. A bucket holds at most two
   thresholds (1.31 bytes wide at most, just above 0.5), so two comparisons settle the
   byte; below 2^-13 < threshold[0] it is 0. tests/test_simd.c rebuilds the table from
   the thresholds and checks both. 7 bits would save a comparison for 832 more bytes of
   flash. */
static const unsigned char aniso__srgb_bucket[13 << 6] = {
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2,
    2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3,
    3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5,
    5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7,
    7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 11, 11,
    11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 13, 13, 13, 13, 13, 13, 14, 14,
    14, 14, 14, 14, 14, 15, 15, 15, 15, 15, 15, 16, 16, 16, 16, 16, 16, 16, 17, 17, 17, 17, 17, 17, 17, 18, 18, 18,
    18, 18, 18, 18, 19, 19, 19, 19, 19, 19, 19, 19, 20, 20, 20, 20, 20, 20, 20, 20, 21, 21, 21, 21, 21, 21, 21, 21,
    21, 22, 22, 22, 22, 23, 23, 23, 23, 23, 24, 24, 24, 24, 24, 25, 25, 25, 25, 25, 26, 26, 26, 26, 26, 27, 27, 27,
    27, 27, 28, 28, 28, 28, 28, 29, 29, 29, 29, 29, 29, 30, 30, 30, 30, 30, 30, 31, 31, 31, 31, 31, 31, 32, 32, 32,
    32, 32, 32, 33, 33, 33, 33, 33, 33, 34, 34, 34, 34, 35, 35, 35, 36, 36, 36, 36, 37, 37, 37, 38, 38, 38, 38, 39,
    39, 39, 40, 40, 40, 40, 41, 41, 41, 41, 42, 42, 42, 42, 43, 43, 43, 43, 43, 44, 44, 44, 44, 45, 45, 45, 45, 46,
    46, 46, 46, 46, 47, 47, 47, 47, 48, 48, 48, 48, 48, 49, 49, 49, 49, 49, 50, 50, 51, 51, 51, 52, 52, 53, 53, 53,
    54, 54, 55, 55, 55, 56, 56, 56, 57, 57, 57, 58, 58, 58, 59, 59, 59, 60, 60, 60, 61, 61, 61, 62, 62, 62, 63, 63,
    63, 64, 64, 64, 65, 65, 65, 66, 66, 66, 66, 67, 67, 67, 68, 68, 68, 68, 69, 69, 69, 70, 70, 70, 70, 71, 71, 72,
    72, 73, 73, 74, 74, 75, 75, 76, 77, 77, 77, 78, 78, 79, 79, 80, 80, 81, 81, 82, 82, 83, 83, 84, 84, 85, 85, 85,
    86, 86, 87, 87, 88, 88, 88, 89, 89, 90, 90, 91, 91, 91, 92, 92, 93, 93, 93, 94, 94, 95, 95, 95, 96, 96, 96, 97,
    97, 98, 98, 98, 99, 99, 100, 101, 101, 102, 103, 103, 104, 105, 105, 106, 107, 107, 108, 109, 109, 110, 111, 111,
    112, 113, 113, 114, 115, 115, 116, 116, 117, 118, 118, 119, 119, 120, 120, 121, 122, 122, 123, 123, 124, 124,
    125, 126, 126, 127, 127, 128, 128, 129, 129, 130, 130, 131, 131, 132, 132, 133, 133, 134, 134, 135, 135, 136,
    136, 137, 138, 139, 140, 141, 142, 143, 144, 145, 145, 146, 147, 148, 149, 150, 151, 152, 153, 153, 154, 155,
    156, 157, 158, 158, 159, 160, 161, 162, 162, 163, 164, 165, 166, 166, 167, 168, 169, 169, 170, 171, 172, 172,
    173, 174, 174, 175, 176, 177, 177, 178, 179, 179, 180, 181, 181, 182, 183, 184, 184, 185, 186, 186, 187, 188,
    189, 190, 191, 193, 194, 195, 196, 198, 199, 200, 201, 202, 204, 205, 206, 207, 208, 209, 211, 212, 213, 214,
    215, 216, 217, 218, 219, 220, 221, 223, 224, 225, 226, 227, 228, 229, 230, 231, 232, 233, 234, 235, 236, 237,
    238, 239, 239, 240, 241, 242, 243, 244, 245, 246, 247, 248, 249, 250, 251, 251, 252, 253, 254};
ANISO__INLINE unsigned char aniso__srgb_byte_of(float x, const float *threshold) {
  uint32_t bits, at0, at1;
  unsigned b;
  memcpy(&bits, &x, sizeof bits);
  if (bits - 0x39000000u >= 0x06800000u) /* outside [2^-13, 1): 255 from 1 to infinity, else 0 (NaN too) */
    return (unsigned char)(bits >= 0x3f800000u && bits <= 0x7f800000u ? 255 : 0);
  b = aniso__srgb_bucket[(bits - 0x39000000u) >> 17];
  memcpy(&at0, threshold + b, sizeof at0); /* positive floats order as their bits do */
  memcpy(&at1, threshold + b + 1, sizeof at1);
  return (unsigned char)(b + (at0 <= bits) + (at1 <= bits));
}

/* The code round(n x) of x (n = 31 or 63; linear), from k, the code or one less. */
ANISO__INLINE unsigned aniso__level565(float x, int k, const float *threshold, int n) {
  if (!(x > 0.0f)) return 0; /* NaN too */
  if (x >= 1.0f) return (unsigned)n;
  k = k < 0 ? 0 : k > n - 1 ? n - 1 : k;
  return (unsigned)(k + (threshold[k] <= x));
}
/* The sRGB codes by the buckets of the scalar sRGB bytes (aniso__srgb_bucket): the code at
   the start of x's bucket, then one comparison, a bucket holding at most one of the 31 or 63
   thresholds (tests/test_storage.c rebuilds both tables from the thresholds and checks
   that). Integers only, in every build, and no more work than the bytes. */
static const unsigned char aniso__srgb_bucket5[13 << 6] = {
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2,
    2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3,
    3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3,
    3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4,
    4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 6,
    6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7,
    7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8,
    8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10,
    10, 10, 10, 10, 10, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12,
    12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 14, 14,
    14, 14, 14, 14, 14, 14, 14, 14, 14, 14, 14, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 16, 16,
    16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 17, 17, 17, 17, 17, 17, 17, 17, 17, 17, 18, 18, 18, 18,
    18, 18, 18, 18, 18, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 21, 21,
    21, 21, 21, 21, 21, 21, 21, 21, 21, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 23, 23, 23, 23, 23, 23, 23,
    23, 24, 24, 24, 24, 24, 24, 24, 25, 25, 25, 25, 25, 25, 25, 26, 26, 26, 26, 26, 26, 26, 27, 27, 27, 27, 27, 27,
    27, 27, 28, 28, 28, 28, 28, 28, 28, 28, 29, 29, 29, 29, 29, 29, 29, 29, 29, 30, 30, 30, 30, 30, 30, 30, 30, 30,
    31, 31, 31, 31};
static const unsigned char aniso__srgb_bucket6[13 << 6] = {
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1,
    1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2,
    2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3,
    3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4,
    4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5,
    5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7,
    7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9,
    9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 11, 11, 11, 11, 11, 11,
    11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12,
    13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 14, 14, 14, 14, 14, 14, 14, 14, 14, 14, 14, 15, 15, 15, 15, 15, 15,
    15, 15, 15, 15, 15, 15, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 17, 17, 17, 17, 17, 17, 17, 17,
    17, 17, 17, 17, 17, 17, 18, 18, 18, 18, 18, 18, 18, 19, 19, 19, 19, 19, 19, 19, 19, 20, 20, 20, 20, 20, 20, 20,
    20, 20, 21, 21, 21, 21, 21, 21, 21, 21, 21, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 23, 23, 23, 23, 23, 23, 23,
    23, 23, 23, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 25, 25, 25, 25, 25, 26, 26, 26, 26, 26, 26, 27, 27, 27,
    27, 27, 27, 28, 28, 28, 28, 28, 28, 28, 29, 29, 29, 29, 29, 29, 29, 30, 30, 30, 30, 30, 30, 30, 31, 31, 31, 31,
    31, 31, 31, 32, 32, 32, 32, 32, 32, 32, 32, 33, 33, 33, 33, 33, 33, 33, 33, 34, 34, 34, 34, 34, 35, 35, 35, 35,
    35, 36, 36, 36, 36, 37, 37, 37, 37, 37, 38, 38, 38, 38, 39, 39, 39, 39, 39, 40, 40, 40, 40, 40, 41, 41, 41, 41,
    41, 41, 42, 42, 42, 42, 42, 43, 43, 43, 43, 43, 43, 44, 44, 44, 44, 44, 44, 45, 45, 45, 45, 45, 46, 46, 46, 46,
    46, 46, 47, 47, 47, 48, 48, 48, 49, 49, 49, 49, 50, 50, 50, 51, 51, 51, 51, 52, 52, 52, 53, 53, 53, 53, 54, 54,
    54, 54, 55, 55, 55, 55, 56, 56, 56, 57, 57, 57, 57, 57, 58, 58, 58, 58, 59, 59, 59, 59, 60, 60, 60, 60, 61, 61,
    61, 61, 61, 62, 62, 62, 62, 63, 63};
ANISO__INLINE unsigned aniso__srgb_code(float x, const unsigned char *bucket, const float *threshold, int n) {
  uint32_t bits, at;
  unsigned k;
  memcpy(&bits, &x, sizeof bits);
  if (bits - 0x39000000u >= 0x06800000u) /* outside [2^-13, 1): n from 1 to infinity, else 0 (NaN too) */
    return bits >= 0x3f800000u && bits <= 0x7f800000u ? (unsigned)n : 0u;
  k = bucket[(bits - 0x39000000u) >> 17];
  if (k >= (unsigned)n) return (unsigned)n;
  memcpy(&at, threshold + k, sizeof at); /* positive floats order as their bits do */
  return k + (at <= bits);
}
/* One channel's code: sRGB by the buckets; linear from floor(n x + 0.4), the code or one
   less (n x is within float rounding of itself). */
ANISO__INLINE unsigned aniso__code565(float x, int srgb, int n) {
  int k;
  if (srgb)
    return n == 31 ? aniso__srgb_code(x, aniso__srgb_bucket5, aniso__srgb_level5, 31)
                   : aniso__srgb_code(x, aniso__srgb_bucket6, aniso__srgb_level6, 63);
  k = x > 0.0f && x < 1.0f ? (int)(x * (float)n + 0.4f) : 0;
  return aniso__level565(x, k, n == 31 ? aniso__linear_level5 : aniso__linear_level6, n);
}
/* An RGB565 value of its codes, its bytes swapped where flags ask. */
ANISO__INLINE unsigned short aniso__pack565(unsigned r, unsigned g, unsigned b, int flags) {
  unsigned v = r << 11 | g << 5 | b;
  if (flags & ANISO_RGB565_SWAP) v = (v >> 8 | v << 8) & 0xffffu;
  return (unsigned short)v;
}

/* One pixel's RGB565 value from linear r. */
ANISO__INLINE unsigned short aniso__rgb565(const float *r, int flags) {
  int srgb = flags & ANISO_RGB565_SRGB;
  return aniso__pack565(aniso__code565(r[0], srgb, 31), aniso__code565(r[1], srgb, 63), aniso__code565(r[2], srgb, 31),
                        flags);
}

/* The span's encoders, ANISO__ENCODE_GROUP pixels of linear floats at a time (rgba: four
   floats a pixel) into RGBA8 bytes (sRGB colour where threshold, else linear; alpha
   linear) or RGB565 values (flags as aniso_shade_span_rgb565's). Scalar builds: a
   pixel, by the functions above. SIMD builds: ANISO__VF pixels in lanes, each channel
   clamped to [0, 1] (NaN to 0); its code n enc(x) rounded, from a value within err of it
   (sRGB: a polynomial in sqrt(x), on AVX-512 and AVX2 one a piece of the range; linear
   RGB565: n x in float), where that decides it in every lane; else one comparison a lane with
   the threshold of the code or one less, looked up (the tables of the scalar code).
   Linear bytes round x * 255 + 0.5 down, as the scalar code. */
#if defined(ANISO__SIMD)
#define ANISO__ENCODE_GROUP ANISO__VF
#if defined(ANISO__AVX512) || defined(ANISO__AVX2)
/* 255 s(x) by pieces of x from 2^-8 (the first from 0.0031308, the last to 1 included): a polynomial each in
   t = x - x0, the piece's start (exact: x within a factor 2 of x0), read from registers; AVX-512 a cubic each quarter
   octave, AVX2 a quintic each octave, within 0.00038 of 255 s(x) with float's rounding, fused or not (every float of
   [0.0031308, 1] checked), where the polynomial in sqrt(x) takes ten multiply-adds and a square root. Rows: x0, then
   the coefficients of t^0, t^1, ... */
#undef ANISO__SRGB_DEGREE
#if defined(ANISO__AVX512)
#define ANISO__SRGB_DEGREE 3
static const float aniso__srgb_pieces[5][ANISO__SRGB_PIECES] = {
    {0.00390625f, 0.0048828125f, 0.005859375f, 0.0068359375f, 0.0078125f, 0.009765625f, 0.01171875f, 0.013671875f,
     0.015625f, 0.01953125f, 0.0234375f, 0.02734375f, 0.03125f, 0.0390625f, 0.046875f, 0.0546875f, 0.0625f, 0.078125f,
     0.09375f, 0.109375f, 0.125f, 0.15625f, 0.1875f, 0.21875f, 0.25f, 0.3125f, 0.375f, 0.4375f, 0.5f, 0.625f, 0.75f,
     0.875f},
    {12.6659498f, 15.2663012f, 17.5781784f, 19.6746368f, 21.6027889f, 25.0741959f, 28.160183f, 30.9586182f, 33.5323944f,
     38.1661644f, 42.2854614f, 46.0209274f, 49.4565048f, 55.6418457f, 61.1404495f, 66.1266937f, 70.7126389f,
     78.9690857f, 86.3088379f, 92.9646759f, 99.0861816f, 110.107208f, 119.904602f, 128.789093f, 136.960312f,
     151.671616f, 164.749573f, 176.608932f, 187.516205f, 207.153458f, 224.610428f, 240.440781f},
    {2847.63037f, 2499.14209f, 2247.12988f, 2053.9502f, 1899.61462f, 1667.97717f, 1499.77917f, 1370.84729f, 1267.84058f,
     1113.24121f, 1000.98254f, 914.930786f, 846.182068f, 742.99939f, 668.075684f, 610.643005f, 564.758789f, 495.892578f,
     445.887024f, 407.555328f, 376.931274f, 330.968597f, 297.593872f, 272.010529f, 251.571442f, 220.895035f,
     198.620087f, 181.545258f, 167.903793f, 147.429749f, 132.563004f, 121.166924f},
    {-215894.453f, -147305.969f, -110786.984f, -87001.0938f, -69535.2891f, -49157.4688f, -36970.7188f, -29033.1309f,
     -23204.6191f, -16404.3379f, -12337.498f, -9688.64551f, -7743.61279f, -5474.29053f, -4117.146f, -3233.19751f,
     -2584.12061f, -1826.82532f, -1373.93262f, -1078.9502f, -862.346802f, -609.629822f, -458.494995f, -360.056427f,
     -287.773712f, -203.439545f, -153.004349f, -120.154419f, -96.032959f, -67.889801f, -51.0590744f, -40.0967255f},
    {27506804.0f, 12664537.0f, 8216614.0f, 5673449.5f, 3555428.5f, 2113141.0f, 1370983.0f, 946643.25f, 593241.0f,
     352588.125f, 228755.344f, 157952.141f, 98985.2109f, 58831.0859f, 38168.9688f, 26355.1016f, 16516.1758f,
     9816.25977f, 6368.68262f, 4397.47998f, 2755.80615f, 1637.89185f, 1062.64648f, 733.741455f, 459.820007f,
     273.290405f, 177.307846f, 122.428421f, 76.723259f, 45.599865f, 29.5846977f, 20.4277916f}};
#else
#define ANISO__SRGB_DEGREE 5
static const float aniso__srgb_pieces[7][ANISO__SRGB_PIECES] = {
    {0.00390625f, 0.0078125f, 0.015625f, 0.03125f, 0.0625f, 0.125f, 0.25f, 0.5f},
    {12.6657181f, 21.6028194f, 33.5324326f, 49.4565582f, 70.7127151f, 99.0862732f, 136.960434f, 187.516373f},
    {2847.68091f, 1899.56067f, 1267.80469f, 846.158081f, 564.742798f, 376.920593f, 251.564316f, 167.899033f},
    {-213277.719f, -70015.8516f, -23364.9863f, -7797.12891f, -2601.97949f, -868.306519f, -289.762543f, -96.6966476f},
    {27824938.0f, 4230038.5f, 705803.0f, 117766.75f, 19649.9688f, 3278.69531f, 547.06665f, 91.2807922f},
    {-3.40506726e+09f, -224845280.0f, -18758278.0f, -1564956.0f, -130560.352f, -10892.3232f, -908.719177f,
     -75.8121567f},
    {2.22173921e+11f, 6.29645466e+09f, 262648704.0f, 10956061.0f, 457018.344f, 19063.9473f, 795.228638f, 33.1719627f}};
#endif
#undef ANISO__SRGB_GUESS_ERR
#define ANISO__SRGB_GUESS_ERR 0.0005f /* |aniso__vf_srgb_guess - 255 s(x)| at most */
#else
static const float aniso__srgb_poly[11] = { /* 255 s(x) in powers of sqrt(x) from 0.0031308, within 0.0056 */
    -11.7416641f, 436.518771f, -947.368665f, 4109.10518f,  -13490.9038f, 31034.1357f,
    -48951.9224f, 51683.4849f, -34833.8513f, 13529.5891f, -2302.04641f};
#undef ANISO__SRGB_GUESS_ERR
#define ANISO__SRGB_GUESS_ERR 0.006f /* |aniso__vf_srgb_guess - 255 s(x)| at most (0.0059, every float checked) */
#endif
ANISO__INLINE aniso__vf aniso__vf_unit(aniso__vf x) { /* clamped to [0, 1], NaN to 0 */
  return aniso__vf_min(aniso__vf_greater(x, aniso__vf_set1(0.0f)), aniso__vf_set1(1.0f));
}
ANISO__INLINE aniso__vf aniso__vf_srgb_guess(aniso__vf x) { /* 255 s(x), x in [0, 1] */
#if defined(ANISO__AVX512) || defined(ANISO__AVX2)
  const aniso__vi piece = aniso__vf_srgb_piece(x);
  const aniso__vf t = aniso__vf_sub(x, aniso__vf_piece_entry(aniso__srgb_pieces[0], piece));
  aniso__vf line = aniso__vf_mul(x, aniso__vf_set1(12.92f * 255.0f)); /* below the knee */
  aniso__vf g = aniso__vf_piece_entry(aniso__srgb_pieces[ANISO__SRGB_DEGREE + 1], piece); /* Horner's steps: */
#if ANISO__SRGB_DEGREE == 5
  g = aniso__vf_madd(g, t, aniso__vf_piece_entry(aniso__srgb_pieces[5], piece));
  g = aniso__vf_madd(g, t, aniso__vf_piece_entry(aniso__srgb_pieces[4], piece));
#endif
  g = aniso__vf_madd(g, t, aniso__vf_piece_entry(aniso__srgb_pieces[3], piece));
  g = aniso__vf_madd(g, t, aniso__vf_piece_entry(aniso__srgb_pieces[2], piece));
  g = aniso__vf_madd(g, t, aniso__vf_piece_entry(aniso__srgb_pieces[1], piece));
#else
  const float *c = aniso__srgb_poly; /* Horner's steps written out: constants, no loop, in every build */
  aniso__vf y = aniso__vf_sqrt(x), g = aniso__vf_madd(y, aniso__vf_set1(c[10]), aniso__vf_set1(c[9]));
  aniso__vf line = aniso__vf_mul(x, aniso__vf_set1(12.92f * 255.0f)); /* below the knee */
  g = aniso__vf_madd(y, g, aniso__vf_set1(c[8]));
  g = aniso__vf_madd(y, g, aniso__vf_set1(c[7]));
  g = aniso__vf_madd(y, g, aniso__vf_set1(c[6]));
  g = aniso__vf_madd(y, g, aniso__vf_set1(c[5]));
  g = aniso__vf_madd(y, g, aniso__vf_set1(c[4]));
  g = aniso__vf_madd(y, g, aniso__vf_set1(c[3]));
  g = aniso__vf_madd(y, g, aniso__vf_set1(c[2]));
  g = aniso__vf_madd(y, g, aniso__vf_set1(c[1]));
  g = aniso__vf_madd(y, g, aniso__vf_set1(c[0]));
#endif
  return aniso__vf_select(aniso__vf_gt(aniso__vf_set1(0.0031308f), x), line, g);
}
/* The code of x in [0, 1], from h, n enc(x) to within err (< 1/4; n enc(x): the code before
   rounding): h rounded where it lies more than err from a half (h - round(h), exact, within
   1/2 - err of 0) in every lane; else in each lane k = floor(h + 1/2 - err), the code or one
   less (clamped to [0, top]), and k + (threshold[k] <= x). */
ANISO__INLINE aniso__vf aniso__vf_code(aniso__vf x, aniso__vf h, float err, const float *threshold, float top) {
  aniso__vf k = aniso__vf_round(h);
  if (!aniso__mf_bits(aniso__vf_ge(aniso__vf_abs(aniso__vf_sub(h, k)), aniso__vf_set1(0.5f - err)))) return k;
  k = aniso__vf_floor(aniso__vf_add(h, aniso__vf_set1(0.5f - err)));
  k = aniso__vf_min(aniso__vf_max(k, aniso__vf_set1(0.0f)), aniso__vf_set1(top));
  return aniso__vf_add(k, aniso__vf_select(aniso__vf_ge(x, aniso__vf_lookup(threshold, k)), aniso__vf_set1(1.0f),
                                           aniso__vf_set1(0.0f)));
}
ANISO__INLINE aniso__vf aniso__vf_srgb_byte(aniso__vf x, const float *threshold) {
  x = aniso__vf_unit(x);
  return aniso__vf_code(x, aniso__vf_srgb_guess(x), ANISO__SRGB_GUESS_ERR, threshold, 254.0f);
}
ANISO__INLINE aniso__vf aniso__vf_linear_byte(aniso__vf x) { /* truncated when stored */
  return aniso__vf_add(aniso__vf_mul(aniso__vf_unit(x), aniso__vf_set1(255.0f)), aniso__vf_set1(0.5f));
}
ANISO__INLINE aniso__vf aniso__vf_code565(aniso__vf x, int srgb, int n) { /* n = 31 or 63 */
  x = aniso__vf_unit(x);
  if (srgb)
    return aniso__vf_code(x, aniso__vf_mul(aniso__vf_srgb_guess(x), aniso__vf_set1((float)n / 255.0f)),
                          ANISO__SRGB_GUESS_ERR * (float)n / 255.0f, n == 63 ? aniso__srgb_level6 : aniso__srgb_level5,
                          (float)(n - 1));
  return aniso__vf_code(x, aniso__vf_mul(x, aniso__vf_set1((float)n)), 1e-4f,
                        n == 63 ? aniso__linear_level6 : aniso__linear_level5, (float)(n - 1));
}
ANISO__INLINE void aniso__encode_rgba8(const float *rgba, const float *threshold, unsigned char *o) {
  aniso__vf r, g, b, a;
  aniso__vf_load4(rgba, &r, &g, &b, &a);
  if (threshold) {
    r = aniso__vf_srgb_byte(r, threshold);
    g = aniso__vf_srgb_byte(g, threshold);
    b = aniso__vf_srgb_byte(b, threshold);
  } else {
    r = aniso__vf_linear_byte(r);
    g = aniso__vf_linear_byte(g);
    b = aniso__vf_linear_byte(b);
  }
  aniso__vf_store_rgba8(o, r, g, b, aniso__vf_linear_byte(a));
}
ANISO__INLINE void aniso__encode_rgb565(const float *rgba, int flags, unsigned short *o) {
  aniso__vf r, g, b, a, v;
  int srgb = flags & ANISO_RGB565_SRGB;
  aniso__vf_load4(rgba, &r, &g, &b, &a);
  v = aniso__vf_madd(aniso__vf_code565(g, srgb, 63), aniso__vf_set1(32.0f), aniso__vf_code565(b, srgb, 31));
  v = aniso__vf_madd(aniso__vf_code565(r, srgb, 31), aniso__vf_set1(2048.0f), v); /* exact: integers below 2^16 */
  if (flags & ANISO_RGB565_SWAP) { /* the bytes swapped, exactly in floats */
    aniso__vf high = aniso__vf_floor(aniso__vf_mul(v, aniso__vf_set1(1.0f / 256.0f)));
    v = aniso__vf_madd(aniso__vf_sub(v, aniso__vf_mul(high, aniso__vf_set1(256.0f))), aniso__vf_set1(256.0f), high);
  }
  aniso__vf_store_u16(o, v);
}
#else
#define ANISO__ENCODE_GROUP 1
ANISO__INLINE void aniso__encode_rgba8(const float *rgba, const float *threshold, unsigned char *o) {
  unsigned char r, g, b; /* read all before the first store, which might alias them for the compiler */
  if (threshold) {
    r = aniso__srgb_byte_of(rgba[0], threshold);
    g = aniso__srgb_byte_of(rgba[1], threshold);
    b = aniso__srgb_byte_of(rgba[2], threshold);
  } else {
    r = aniso__linear_byte(rgba[0]);
    g = aniso__linear_byte(rgba[1]);
    b = aniso__linear_byte(rgba[2]);
  }
  o[0] = r;
  o[1] = g;
  o[2] = b;
  o[3] = aniso__linear_byte(rgba[3]);
}
ANISO__INLINE void aniso__encode_rgb565(const float *rgba, int flags, unsigned short *o) {
  *o = aniso__rgb565(rgba, flags);
}

/* The scalar builds' codes of 16-bit linear values x (0..65535, RGBA16's stored units), integers only, each the
   code of x times the 16-bit unit by the encoders above (tests/test_lean.c checks every x): sRGB bytes in one add and
   shift, (x + step[x >> 4]) >> 4 modulo 256 (a bucket of 16 values holds at most one of the 255 edges: they lie 19
   or more apart; step = 16 (byte - bucket) + 16 - the edge's place in the bucket, or 0 without one, modulo 2^16; 8,192
   bytes of table); linear bytes and RGB565 codes round(n x / 65535), never a tie (bytes as (255 x + 32895) >> 16,
   the same for every x). */
static const unsigned short aniso__srgb16_step[4096] = {
    6, 2, 0, 65534, 65530, 65526, 65522, 65520, 65518, 65514, 65510, 65507, 65504, 65503, 65498, 65491, 65488, 65484,
    65475, 65472, 65465, 65456, 65454, 65442, 65440, 65428, 65424, 65413, 65408, 65397, 65392, 65379, 65376, 65360,
    65360, 65344, 65340, 65328, 65318, 65312, 65296, 65295, 65280, 65270, 65264, 65248, 65244, 65232, 65217, 65216,
    65200, 65188, 65184, 65168, 65157, 65152, 65136, 65125, 65120, 65104, 65092, 65088, 65072, 65057, 65056, 65040,
    65024, 65021, 65008, 64992, 64983, 64976, 64960, 64944, 64943, 64928, 64912, 64902, 64896, 64880, 64864, 64860,
    64848, 64832, 64816, 64816, 64800, 64784, 64770, 64768, 64752, 64736, 64722, 64720, 64704, 64688, 64673, 64672,
    64656, 64640, 64624, 64623, 64608, 64592, 64576, 64571, 64560, 64544, 64528, 64517, 64512, 64496, 64480, 64464,
    64461, 64448, 64432, 64416, 64404, 64400, 64384, 64368, 64352, 64345, 64336, 64320, 64304, 64288, 64284, 64272,
    64256, 64240, 64224, 64222, 64208, 64192, 64176, 64160, 64158, 64144, 64128, 64112, 64096, 64092, 64080, 64064,
    64048, 64032, 64024, 64016, 64000, 63984, 63968, 63955, 63952, 63936, 63920, 63904, 63888, 63884, 63872, 63856,
    63840, 63824, 63811, 63808, 63792, 63776, 63760, 63744, 63737, 63728, 63712, 63696, 63680, 63664, 63660, 63648,
    63632, 63616, 63600, 63584, 63582, 63568, 63552, 63536, 63520, 63504, 63502, 63488, 63472, 63456, 63440, 63424,
    63420, 63408, 63392, 63376, 63360, 63344, 63336, 63328, 63312, 63296, 63280, 63264, 63251, 63248, 63232, 63216,
    63200, 63184, 63168, 63164, 63152, 63136, 63120, 63104, 63088, 63074, 63072, 63056, 63040, 63024, 63008, 62992,
    62983, 62976, 62960, 62944, 62928, 62912, 62896, 62890, 62880, 62864, 62848, 62832, 62816, 62800, 62796, 62784,
    62768, 62752, 62736, 62720, 62704, 62699, 62688, 62672, 62656, 62640, 62624, 62608, 62600, 62592, 62576, 62560,
    62544, 62528, 62512, 62500, 62496, 62480, 62464, 62448, 62432, 62416, 62400, 62397, 62384, 62368, 62352, 62336,
    62320, 62304, 62293, 62288, 62272, 62256, 62240, 62224, 62208, 62192, 62186, 62176, 62160, 62144, 62128, 62112,
    62096, 62080, 62078, 62064, 62048, 62032, 62016, 62000, 61984, 61968, 61968, 61952, 61936, 61920, 61904, 61888,
    61872, 61856, 61856, 61840, 61824, 61808, 61792, 61776, 61760, 61744, 61741, 61728, 61712, 61696, 61680, 61664,
    61648, 61632, 61625, 61616, 61600, 61584, 61568, 61552, 61536, 61520, 61507, 61504, 61488, 61472, 61456, 61440,
    61424, 61408, 61392, 61387, 61376, 61360, 61344, 61328, 61312, 61296, 61280, 61265, 61264, 61248, 61232, 61216,
    61200, 61184, 61168, 61152, 61140, 61136, 61120, 61104, 61088, 61072, 61056, 61040, 61024, 61014, 61008, 60992,
    60976, 60960, 60944, 60928, 60912, 60896, 60886, 60880, 60864, 60848, 60832, 60816, 60800, 60784, 60768, 60755,
    60752, 60736, 60720, 60704, 60688, 60672, 60656, 60640, 60624, 60623, 60608, 60592, 60576, 60560, 60544, 60528,
    60512, 60496, 60489, 60480, 60464, 60448, 60432, 60416, 60400, 60384, 60368, 60352, 60352, 60336, 60320, 60304,
    60288, 60272, 60256, 60240, 60224, 60214, 60208, 60192, 60176, 60160, 60144, 60128, 60112, 60096, 60080, 60073,
    60064, 60048, 60032, 60016, 60000, 59984, 59968, 59952, 59936, 59930, 59920, 59904, 59888, 59872, 59856, 59840,
    59824, 59808, 59792, 59785, 59776, 59760, 59744, 59728, 59712, 59696, 59680, 59664, 59648, 59638, 59632, 59616,
    59600, 59584, 59568, 59552, 59536, 59520, 59504, 59489, 59488, 59472, 59456, 59440, 59424, 59408, 59392, 59376,
    59360, 59344, 59338, 59328, 59312, 59296, 59280, 59264, 59248, 59232, 59216, 59200, 59185, 59184, 59168, 59152,
    59136, 59120, 59104, 59088, 59072, 59056, 59040, 59029, 59024, 59008, 58992, 58976, 58960, 58944, 58928, 58912,
    58896, 58880, 58871, 58864, 58848, 58832, 58816, 58800, 58784, 58768, 58752, 58736, 58720, 58712, 58704, 58688,
    58672, 58656, 58640, 58624, 58608, 58592, 58576, 58560, 58550, 58544, 58528, 58512, 58496, 58480, 58464, 58448,
    58432, 58416, 58400, 58386, 58384, 58368, 58352, 58336, 58320, 58304, 58288, 58272, 58256, 58240, 58224, 58219,
    58208, 58192, 58176, 58160, 58144, 58128, 58112, 58096, 58080, 58064, 58051, 58048, 58032, 58016, 58000, 57984,
    57968, 57952, 57936, 57920, 57904, 57888, 57880, 57872, 57856, 57840, 57824, 57808, 57792, 57776, 57760, 57744,
    57728, 57712, 57707, 57696, 57680, 57664, 57648, 57632, 57616, 57600, 57584, 57568, 57552, 57536, 57532, 57520,
    57504, 57488, 57472, 57456, 57440, 57424, 57408, 57392, 57376, 57360, 57355, 57344, 57328, 57312, 57296, 57280,
    57264, 57248, 57232, 57216, 57200, 57184, 57175, 57168, 57152, 57136, 57120, 57104, 57088, 57072, 57056, 57040,
    57024, 57008, 56994, 56992, 56976, 56960, 56944, 56928, 56912, 56896, 56880, 56864, 56848, 56832, 56816, 56810,
    56800, 56784, 56768, 56752, 56736, 56720, 56704, 56688, 56672, 56656, 56640, 56624, 56624, 56608, 56592, 56576,
    56560, 56544, 56528, 56512, 56496, 56480, 56464, 56448, 56435, 56432, 56416, 56400, 56384, 56368, 56352, 56336,
    56320, 56304, 56288, 56272, 56256, 56244, 56240, 56224, 56208, 56192, 56176, 56160, 56144, 56128, 56112, 56096,
    56080, 56064, 56051, 56048, 56032, 56016, 56000, 55984, 55968, 55952, 55936, 55920, 55904, 55888, 55872, 55856,
    55856, 55840, 55824, 55808, 55792, 55776, 55760, 55744, 55728, 55712, 55696, 55680, 55664, 55659, 55648, 55632,
    55616, 55600, 55584, 55568, 55552, 55536, 55520, 55504, 55488, 55472, 55459, 55456, 55440, 55424, 55408, 55392,
    55376, 55360, 55344, 55328, 55312, 55296, 55280, 55264, 55257, 55248, 55232, 55216, 55200, 55184, 55168, 55152,
    55136, 55120, 55104, 55088, 55072, 55056, 55052, 55040, 55024, 55008, 54992, 54976, 54960, 54944, 54928, 54912,
    54896, 54880, 54864, 54848, 54845, 54832, 54816, 54800, 54784, 54768, 54752, 54736, 54720, 54704, 54688, 54672,
    54656, 54640, 54636, 54624, 54608, 54592, 54576, 54560, 54544, 54528, 54512, 54496, 54480, 54464, 54448, 54432,
    54425, 54416, 54400, 54384, 54368, 54352, 54336, 54320, 54304, 54288, 54272, 54256, 54240, 54224, 54211, 54208,
    54192, 54176, 54160, 54144, 54128, 54112, 54096, 54080, 54064, 54048, 54032, 54016, 54000, 53995, 53984, 53968,
    53952, 53936, 53920, 53904, 53888, 53872, 53856, 53840, 53824, 53808, 53792, 53777, 53776, 53760, 53744, 53728,
    53712, 53696, 53680, 53664, 53648, 53632, 53616, 53600, 53584, 53568, 53556, 53552, 53536, 53520, 53504, 53488,
    53472, 53456, 53440, 53424, 53408, 53392, 53376, 53360, 53344, 53333, 53328, 53312, 53296, 53280, 53264, 53248,
    53232, 53216, 53200, 53184, 53168, 53152, 53136, 53120, 53108, 53104, 53088, 53072, 53056, 53040, 53024, 53008,
    52992, 52976, 52960, 52944, 52928, 52912, 52896, 52880, 52880, 52864, 52848, 52832, 52816, 52800, 52784, 52768,
    52752, 52736, 52720, 52704, 52688, 52672, 52656, 52650, 52640, 52624, 52608, 52592, 52576, 52560, 52544, 52528,
    52512, 52496, 52480, 52464, 52448, 52432, 52417, 52416, 52400, 52384, 52368, 52352, 52336, 52320, 52304, 52288,
    52272, 52256, 52240, 52224, 52208, 52192, 52182, 52176, 52160, 52144, 52128, 52112, 52096, 52080, 52064, 52048,
    52032, 52016, 52000, 51984, 51968, 51952, 51945, 51936, 51920, 51904, 51888, 51872, 51856, 51840, 51824, 51808,
    51792, 51776, 51760, 51744, 51728, 51712, 51705, 51696, 51680, 51664, 51648, 51632, 51616, 51600, 51584, 51568,
    51552, 51536, 51520, 51504, 51488, 51472, 51463, 51456, 51440, 51424, 51408, 51392, 51376, 51360, 51344, 51328,
    51312, 51296, 51280, 51264, 51248, 51232, 51219, 51216, 51200, 51184, 51168, 51152, 51136, 51120, 51104, 51088,
    51072, 51056, 51040, 51024, 51008, 50992, 50976, 50972, 50960, 50944, 50928, 50912, 50896, 50880, 50864, 50848,
    50832, 50816, 50800, 50784, 50768, 50752, 50736, 50722, 50720, 50704, 50688, 50672, 50656, 50640, 50624, 50608,
    50592, 50576, 50560, 50544, 50528, 50512, 50496, 50480, 50471, 50464, 50448, 50432, 50416, 50400, 50384, 50368,
    50352, 50336, 50320, 50304, 50288, 50272, 50256, 50240, 50224, 50216, 50208, 50192, 50176, 50160, 50144, 50128,
    50112, 50096, 50080, 50064, 50048, 50032, 50016, 50000, 49984, 49968, 49960, 49952, 49936, 49920, 49904, 49888,
    49872, 49856, 49840, 49824, 49808, 49792, 49776, 49760, 49744, 49728, 49712, 49701, 49696, 49680, 49664, 49648,
    49632, 49616, 49600, 49584, 49568, 49552, 49536, 49520, 49504, 49488, 49472, 49456, 49440, 49439, 49424, 49408,
    49392, 49376, 49360, 49344, 49328, 49312, 49296, 49280, 49264, 49248, 49232, 49216, 49200, 49184, 49175, 49168,
    49152, 49136, 49120, 49104, 49088, 49072, 49056, 49040, 49024, 49008, 48992, 48976, 48960, 48944, 48928, 48912,
    48908, 48896, 48880, 48864, 48848, 48832, 48816, 48800, 48784, 48768, 48752, 48736, 48720, 48704, 48688, 48672,
    48656, 48640, 48640, 48624, 48608, 48592, 48576, 48560, 48544, 48528, 48512, 48496, 48480, 48464, 48448, 48432,
    48416, 48400, 48384, 48368, 48368, 48352, 48336, 48320, 48304, 48288, 48272, 48256, 48240, 48224, 48208, 48192,
    48176, 48160, 48144, 48128, 48112, 48096, 48094, 48080, 48064, 48048, 48032, 48016, 48000, 47984, 47968, 47952,
    47936, 47920, 47904, 47888, 47872, 47856, 47840, 47824, 47818, 47808, 47792, 47776, 47760, 47744, 47728, 47712,
    47696, 47680, 47664, 47648, 47632, 47616, 47600, 47584, 47568, 47552, 47539, 47536, 47520, 47504, 47488, 47472,
    47456, 47440, 47424, 47408, 47392, 47376, 47360, 47344, 47328, 47312, 47296, 47280, 47264, 47257, 47248, 47232,
    47216, 47200, 47184, 47168, 47152, 47136, 47120, 47104, 47088, 47072, 47056, 47040, 47024, 47008, 46992, 46976,
    46973, 46960, 46944, 46928, 46912, 46896, 46880, 46864, 46848, 46832, 46816, 46800, 46784, 46768, 46752, 46736,
    46720, 46704, 46688, 46687, 46672, 46656, 46640, 46624, 46608, 46592, 46576, 46560, 46544, 46528, 46512, 46496,
    46480, 46464, 46448, 46432, 46416, 46400, 46398, 46384, 46368, 46352, 46336, 46320, 46304, 46288, 46272, 46256,
    46240, 46224, 46208, 46192, 46176, 46160, 46144, 46128, 46112, 46106, 46096, 46080, 46064, 46048, 46032, 46016,
    46000, 45984, 45968, 45952, 45936, 45920, 45904, 45888, 45872, 45856, 45840, 45824, 45812, 45808, 45792, 45776,
    45760, 45744, 45728, 45712, 45696, 45680, 45664, 45648, 45632, 45616, 45600, 45584, 45568, 45552, 45536, 45520,
    45516, 45504, 45488, 45472, 45456, 45440, 45424, 45408, 45392, 45376, 45360, 45344, 45328, 45312, 45296, 45280,
    45264, 45248, 45232, 45216, 45216, 45200, 45184, 45168, 45152, 45136, 45120, 45104, 45088, 45072, 45056, 45040,
    45024, 45008, 44992, 44976, 44960, 44944, 44928, 44915, 44912, 44896, 44880, 44864, 44848, 44832, 44816, 44800,
    44784, 44768, 44752, 44736, 44720, 44704, 44688, 44672, 44656, 44640, 44624, 44610, 44608, 44592, 44576, 44560,
    44544, 44528, 44512, 44496, 44480, 44464, 44448, 44432, 44416, 44400, 44384, 44368, 44352, 44336, 44320, 44304,
    44304, 44288, 44272, 44256, 44240, 44224, 44208, 44192, 44176, 44160, 44144, 44128, 44112, 44096, 44080, 44064,
    44048, 44032, 44016, 44000, 43994, 43984, 43968, 43952, 43936, 43920, 43904, 43888, 43872, 43856, 43840, 43824,
    43808, 43792, 43776, 43760, 43744, 43728, 43712, 43696, 43682, 43680, 43664, 43648, 43632, 43616, 43600, 43584,
    43568, 43552, 43536, 43520, 43504, 43488, 43472, 43456, 43440, 43424, 43408, 43392, 43376, 43368, 43360, 43344,
    43328, 43312, 43296, 43280, 43264, 43248, 43232, 43216, 43200, 43184, 43168, 43152, 43136, 43120, 43104, 43088,
    43072, 43056, 43050, 43040, 43024, 43008, 42992, 42976, 42960, 42944, 42928, 42912, 42896, 42880, 42864, 42848,
    42832, 42816, 42800, 42784, 42768, 42752, 42736, 42731, 42720, 42704, 42688, 42672, 42656, 42640, 42624, 42608,
    42592, 42576, 42560, 42544, 42528, 42512, 42496, 42480, 42464, 42448, 42432, 42416, 42408, 42400, 42384, 42368,
    42352, 42336, 42320, 42304, 42288, 42272, 42256, 42240, 42224, 42208, 42192, 42176, 42160, 42144, 42128, 42112,
    42096, 42083, 42080, 42064, 42048, 42032, 42016, 42000, 41984, 41968, 41952, 41936, 41920, 41904, 41888, 41872,
    41856, 41840, 41824, 41808, 41792, 41776, 41760, 41756, 41744, 41728, 41712, 41696, 41680, 41664, 41648, 41632,
    41616, 41600, 41584, 41568, 41552, 41536, 41520, 41504, 41488, 41472, 41456, 41440, 41426, 41424, 41408, 41392,
    41376, 41360, 41344, 41328, 41312, 41296, 41280, 41264, 41248, 41232, 41216, 41200, 41184, 41168, 41152, 41136,
    41120, 41104, 41093, 41088, 41072, 41056, 41040, 41024, 41008, 40992, 40976, 40960, 40944, 40928, 40912, 40896,
    40880, 40864, 40848, 40832, 40816, 40800, 40784, 40768, 40757, 40752, 40736, 40720, 40704, 40688, 40672, 40656,
    40640, 40624, 40608, 40592, 40576, 40560, 40544, 40528, 40512, 40496, 40480, 40464, 40448, 40432, 40419, 40416,
    40400, 40384, 40368, 40352, 40336, 40320, 40304, 40288, 40272, 40256, 40240, 40224, 40208, 40192, 40176, 40160,
    40144, 40128, 40112, 40096, 40080, 40079, 40064, 40048, 40032, 40016, 40000, 39984, 39968, 39952, 39936, 39920,
    39904, 39888, 39872, 39856, 39840, 39824, 39808, 39792, 39776, 39760, 39744, 39735, 39728, 39712, 39696, 39680,
    39664, 39648, 39632, 39616, 39600, 39584, 39568, 39552, 39536, 39520, 39504, 39488, 39472, 39456, 39440, 39424,
    39408, 39392, 39389, 39376, 39360, 39344, 39328, 39312, 39296, 39280, 39264, 39248, 39232, 39216, 39200, 39184,
    39168, 39152, 39136, 39120, 39104, 39088, 39072, 39056, 39041, 39040, 39024, 39008, 38992, 38976, 38960, 38944,
    38928, 38912, 38896, 38880, 38864, 38848, 38832, 38816, 38800, 38784, 38768, 38752, 38736, 38720, 38704, 38689,
    38688, 38672, 38656, 38640, 38624, 38608, 38592, 38576, 38560, 38544, 38528, 38512, 38496, 38480, 38464, 38448,
    38432, 38416, 38400, 38384, 38368, 38352, 38336, 38335, 38320, 38304, 38288, 38272, 38256, 38240, 38224, 38208,
    38192, 38176, 38160, 38144, 38128, 38112, 38096, 38080, 38064, 38048, 38032, 38016, 38000, 37984, 37979, 37968,
    37952, 37936, 37920, 37904, 37888, 37872, 37856, 37840, 37824, 37808, 37792, 37776, 37760, 37744, 37728, 37712,
    37696, 37680, 37664, 37648, 37632, 37619, 37616, 37600, 37584, 37568, 37552, 37536, 37520, 37504, 37488, 37472,
    37456, 37440, 37424, 37408, 37392, 37376, 37360, 37344, 37328, 37312, 37296, 37280, 37264, 37257, 37248, 37232,
    37216, 37200, 37184, 37168, 37152, 37136, 37120, 37104, 37088, 37072, 37056, 37040, 37024, 37008, 36992, 36976,
    36960, 36944, 36928, 36912, 36896, 36893, 36880, 36864, 36848, 36832, 36816, 36800, 36784, 36768, 36752, 36736,
    36720, 36704, 36688, 36672, 36656, 36640, 36624, 36608, 36592, 36576, 36560, 36544, 36528, 36525, 36512, 36496,
    36480, 36464, 36448, 36432, 36416, 36400, 36384, 36368, 36352, 36336, 36320, 36304, 36288, 36272, 36256, 36240,
    36224, 36208, 36192, 36176, 36160, 36155, 36144, 36128, 36112, 36096, 36080, 36064, 36048, 36032, 36016, 36000,
    35984, 35968, 35952, 35936, 35920, 35904, 35888, 35872, 35856, 35840, 35824, 35808, 35792, 35782, 35776, 35760,
    35744, 35728, 35712, 35696, 35680, 35664, 35648, 35632, 35616, 35600, 35584, 35568, 35552, 35536, 35520, 35504,
    35488, 35472, 35456, 35440, 35424, 35408, 35407, 35392, 35376, 35360, 35344, 35328, 35312, 35296, 35280, 35264,
    35248, 35232, 35216, 35200, 35184, 35168, 35152, 35136, 35120, 35104, 35088, 35072, 35056, 35040, 35029, 35024,
    35008, 34992, 34976, 34960, 34944, 34928, 34912, 34896, 34880, 34864, 34848, 34832, 34816, 34800, 34784, 34768,
    34752, 34736, 34720, 34704, 34688, 34672, 34656, 34648, 34640, 34624, 34608, 34592, 34576, 34560, 34544, 34528,
    34512, 34496, 34480, 34464, 34448, 34432, 34416, 34400, 34384, 34368, 34352, 34336, 34320, 34304, 34288, 34272,
    34264, 34256, 34240, 34224, 34208, 34192, 34176, 34160, 34144, 34128, 34112, 34096, 34080, 34064, 34048, 34032,
    34016, 34000, 33984, 33968, 33952, 33936, 33920, 33904, 33888, 33877, 33872, 33856, 33840, 33824, 33808, 33792,
    33776, 33760, 33744, 33728, 33712, 33696, 33680, 33664, 33648, 33632, 33616, 33600, 33584, 33568, 33552, 33536,
    33520, 33504, 33488, 33488, 33472, 33456, 33440, 33424, 33408, 33392, 33376, 33360, 33344, 33328, 33312, 33296,
    33280, 33264, 33248, 33232, 33216, 33200, 33184, 33168, 33152, 33136, 33120, 33104, 33096, 33088, 33072, 33056,
    33040, 33024, 33008, 32992, 32976, 32960, 32944, 32928, 32912, 32896, 32880, 32864, 32848, 32832, 32816, 32800,
    32784, 32768, 32752, 32736, 32720, 32704, 32702, 32688, 32672, 32656, 32640, 32624, 32608, 32592, 32576, 32560,
    32544, 32528, 32512, 32496, 32480, 32464, 32448, 32432, 32416, 32400, 32384, 32368, 32352, 32336, 32320, 32304,
    32304, 32288, 32272, 32256, 32240, 32224, 32208, 32192, 32176, 32160, 32144, 32128, 32112, 32096, 32080, 32064,
    32048, 32032, 32016, 32000, 31984, 31968, 31952, 31936, 31920, 31904, 31904, 31888, 31872, 31856, 31840, 31824,
    31808, 31792, 31776, 31760, 31744, 31728, 31712, 31696, 31680, 31664, 31648, 31632, 31616, 31600, 31584, 31568,
    31552, 31536, 31520, 31504, 31501, 31488, 31472, 31456, 31440, 31424, 31408, 31392, 31376, 31360, 31344, 31328,
    31312, 31296, 31280, 31264, 31248, 31232, 31216, 31200, 31184, 31168, 31152, 31136, 31120, 31104, 31096, 31088,
    31072, 31056, 31040, 31024, 31008, 30992, 30976, 30960, 30944, 30928, 30912, 30896, 30880, 30864, 30848, 30832,
    30816, 30800, 30784, 30768, 30752, 30736, 30720, 30704, 30688, 30687, 30672, 30656, 30640, 30624, 30608, 30592,
    30576, 30560, 30544, 30528, 30512, 30496, 30480, 30464, 30448, 30432, 30416, 30400, 30384, 30368, 30352, 30336,
    30320, 30304, 30288, 30276, 30272, 30256, 30240, 30224, 30208, 30192, 30176, 30160, 30144, 30128, 30112, 30096,
    30080, 30064, 30048, 30032, 30016, 30000, 29984, 29968, 29952, 29936, 29920, 29904, 29888, 29872, 29862, 29856,
    29840, 29824, 29808, 29792, 29776, 29760, 29744, 29728, 29712, 29696, 29680, 29664, 29648, 29632, 29616, 29600,
    29584, 29568, 29552, 29536, 29520, 29504, 29488, 29472, 29456, 29445, 29440, 29424, 29408, 29392, 29376, 29360,
    29344, 29328, 29312, 29296, 29280, 29264, 29248, 29232, 29216, 29200, 29184, 29168, 29152, 29136, 29120, 29104,
    29088, 29072, 29056, 29040, 29026, 29024, 29008, 28992, 28976, 28960, 28944, 28928, 28912, 28896, 28880, 28864,
    28848, 28832, 28816, 28800, 28784, 28768, 28752, 28736, 28720, 28704, 28688, 28672, 28656, 28640, 28624, 28608,
    28603, 28592, 28576, 28560, 28544, 28528, 28512, 28496, 28480, 28464, 28448, 28432, 28416, 28400, 28384, 28368,
    28352, 28336, 28320, 28304, 28288, 28272, 28256, 28240, 28224, 28208, 28192, 28178, 28176, 28160, 28144, 28128,
    28112, 28096, 28080, 28064, 28048, 28032, 28016, 28000, 27984, 27968, 27952, 27936, 27920, 27904, 27888, 27872,
    27856, 27840, 27824, 27808, 27792, 27776, 27760, 27750, 27744, 27728, 27712, 27696, 27680, 27664, 27648, 27632,
    27616, 27600, 27584, 27568, 27552, 27536, 27520, 27504, 27488, 27472, 27456, 27440, 27424, 27408, 27392, 27376,
    27360, 27344, 27328, 27319, 27312, 27296, 27280, 27264, 27248, 27232, 27216, 27200, 27184, 27168, 27152, 27136,
    27120, 27104, 27088, 27072, 27056, 27040, 27024, 27008, 26992, 26976, 26960, 26944, 26928, 26912, 26896, 26885,
    26880, 26864, 26848, 26832, 26816, 26800, 26784, 26768, 26752, 26736, 26720, 26704, 26688, 26672, 26656, 26640,
    26624, 26608, 26592, 26576, 26560, 26544, 26528, 26512, 26496, 26480, 26464, 26449, 26448, 26432, 26416, 26400,
    26384, 26368, 26352, 26336, 26320, 26304, 26288, 26272, 26256, 26240, 26224, 26208, 26192, 26176, 26160, 26144,
    26128, 26112, 26096, 26080, 26064, 26048, 26032, 26016, 26010, 26000, 25984, 25968, 25952, 25936, 25920, 25904,
    25888, 25872, 25856, 25840, 25824, 25808, 25792, 25776, 25760, 25744, 25728, 25712, 25696, 25680, 25664, 25648,
    25632, 25616, 25600, 25584, 25568, 25567, 25552, 25536, 25520, 25504, 25488, 25472, 25456, 25440, 25424, 25408,
    25392, 25376, 25360, 25344, 25328, 25312, 25296, 25280, 25264, 25248, 25232, 25216, 25200, 25184, 25168, 25152,
    25136, 25122, 25120, 25104, 25088, 25072, 25056, 25040, 25024, 25008, 24992, 24976, 24960, 24944, 24928, 24912,
    24896, 24880, 24864, 24848, 24832, 24816, 24800, 24784, 24768, 24752, 24736, 24720, 24704, 24688, 24675, 24672,
    24656, 24640, 24624, 24608, 24592, 24576, 24560, 24544, 24528, 24512, 24496, 24480, 24464, 24448, 24432, 24416,
    24400, 24384, 24368, 24352, 24336, 24320, 24304, 24288, 24272, 24256, 24240, 24224, 24224, 24208, 24192, 24176,
    24160, 24144, 24128, 24112, 24096, 24080, 24064, 24048, 24032, 24016, 24000, 23984, 23968, 23952, 23936, 23920,
    23904, 23888, 23872, 23856, 23840, 23824, 23808, 23792, 23776, 23770, 23760, 23744, 23728, 23712, 23696, 23680,
    23664, 23648, 23632, 23616, 23600, 23584, 23568, 23552, 23536, 23520, 23504, 23488, 23472, 23456, 23440, 23424,
    23408, 23392, 23376, 23360, 23344, 23328, 23314, 23312, 23296, 23280, 23264, 23248, 23232, 23216, 23200, 23184,
    23168, 23152, 23136, 23120, 23104, 23088, 23072, 23056, 23040, 23024, 23008, 22992, 22976, 22960, 22944, 22928,
    22912, 22896, 22880, 22864, 22855, 22848, 22832, 22816, 22800, 22784, 22768, 22752, 22736, 22720, 22704, 22688,
    22672, 22656, 22640, 22624, 22608, 22592, 22576, 22560, 22544, 22528, 22512, 22496, 22480, 22464, 22448, 22432,
    22416, 22400, 22393, 22384, 22368, 22352, 22336, 22320, 22304, 22288, 22272, 22256, 22240, 22224, 22208, 22192,
    22176, 22160, 22144, 22128, 22112, 22096, 22080, 22064, 22048, 22032, 22016, 22000, 21984, 21968, 21952, 21936,
    21928, 21920, 21904, 21888, 21872, 21856, 21840, 21824, 21808, 21792, 21776, 21760, 21744, 21728, 21712, 21696,
    21680, 21664, 21648, 21632, 21616, 21600, 21584, 21568, 21552, 21536, 21520, 21504, 21488, 21472, 21460, 21456,
    21440, 21424, 21408, 21392, 21376, 21360, 21344, 21328, 21312, 21296, 21280, 21264, 21248, 21232, 21216, 21200,
    21184, 21168, 21152, 21136, 21120, 21104, 21088, 21072, 21056, 21040, 21024, 21008, 20992, 20989, 20976, 20960,
    20944, 20928, 20912, 20896, 20880, 20864, 20848, 20832, 20816, 20800, 20784, 20768, 20752, 20736, 20720, 20704,
    20688, 20672, 20656, 20640, 20624, 20608, 20592, 20576, 20560, 20544, 20528, 20515, 20512, 20496, 20480, 20464,
    20448, 20432, 20416, 20400, 20384, 20368, 20352, 20336, 20320, 20304, 20288, 20272, 20256, 20240, 20224, 20208,
    20192, 20176, 20160, 20144, 20128, 20112, 20096, 20080, 20064, 20048, 20039, 20032, 20016, 20000, 19984, 19968,
    19952, 19936, 19920, 19904, 19888, 19872, 19856, 19840, 19824, 19808, 19792, 19776, 19760, 19744, 19728, 19712,
    19696, 19680, 19664, 19648, 19632, 19616, 19600, 19584, 19568, 19559, 19552, 19536, 19520, 19504, 19488, 19472,
    19456, 19440, 19424, 19408, 19392, 19376, 19360, 19344, 19328, 19312, 19296, 19280, 19264, 19248, 19232, 19216,
    19200, 19184, 19168, 19152, 19136, 19120, 19104, 19088, 19077, 19072, 19056, 19040, 19024, 19008, 18992, 18976,
    18960, 18944, 18928, 18912, 18896, 18880, 18864, 18848, 18832, 18816, 18800, 18784, 18768, 18752, 18736, 18720,
    18704, 18688, 18672, 18656, 18640, 18624, 18608, 18592, 18592, 18576, 18560, 18544, 18528, 18512, 18496, 18480,
    18464, 18448, 18432, 18416, 18400, 18384, 18368, 18352, 18336, 18320, 18304, 18288, 18272, 18256, 18240, 18224,
    18208, 18192, 18176, 18160, 18144, 18128, 18112, 18104, 18096, 18080, 18064, 18048, 18032, 18016, 18000, 17984,
    17968, 17952, 17936, 17920, 17904, 17888, 17872, 17856, 17840, 17824, 17808, 17792, 17776, 17760, 17744, 17728,
    17712, 17696, 17680, 17664, 17648, 17632, 17616, 17612, 17600, 17584, 17568, 17552, 17536, 17520, 17504, 17488,
    17472, 17456, 17440, 17424, 17408, 17392, 17376, 17360, 17344, 17328, 17312, 17296, 17280, 17264, 17248, 17232,
    17216, 17200, 17184, 17168, 17152, 17136, 17120, 17118, 17104, 17088, 17072, 17056, 17040, 17024, 17008, 16992,
    16976, 16960, 16944, 16928, 16912, 16896, 16880, 16864, 16848, 16832, 16816, 16800, 16784, 16768, 16752, 16736,
    16720, 16704, 16688, 16672, 16656, 16640, 16624, 16621, 16608, 16592, 16576, 16560, 16544, 16528, 16512, 16496,
    16480, 16464, 16448, 16432, 16416, 16400, 16384, 16368, 16352, 16336, 16320, 16304, 16288, 16272, 16256, 16240,
    16224, 16208, 16192, 16176, 16160, 16144, 16128, 16122, 16112, 16096, 16080, 16064, 16048, 16032, 16016, 16000,
    15984, 15968, 15952, 15936, 15920, 15904, 15888, 15872, 15856, 15840, 15824, 15808, 15792, 15776, 15760, 15744,
    15728, 15712, 15696, 15680, 15664, 15648, 15632, 15619, 15616, 15600, 15584, 15568, 15552, 15536, 15520, 15504,
    15488, 15472, 15456, 15440, 15424, 15408, 15392, 15376, 15360, 15344, 15328, 15312, 15296, 15280, 15264, 15248,
    15232, 15216, 15200, 15184, 15168, 15152, 15136, 15120, 15113, 15104, 15088, 15072, 15056, 15040, 15024, 15008,
    14992, 14976, 14960, 14944, 14928, 14912, 14896, 14880, 14864, 14848, 14832, 14816, 14800, 14784, 14768, 14752,
    14736, 14720, 14704, 14688, 14672, 14656, 14640, 14624, 14608, 14604, 14592, 14576, 14560, 14544, 14528, 14512,
    14496, 14480, 14464, 14448, 14432, 14416, 14400, 14384, 14368, 14352, 14336, 14320, 14304, 14288, 14272, 14256,
    14240, 14224, 14208, 14192, 14176, 14160, 14144, 14128, 14112, 14096, 14093, 14080, 14064, 14048, 14032, 14016,
    14000, 13984, 13968, 13952, 13936, 13920, 13904, 13888, 13872, 13856, 13840, 13824, 13808, 13792, 13776, 13760,
    13744, 13728, 13712, 13696, 13680, 13664, 13648, 13632, 13616, 13600, 13584, 13578, 13568, 13552, 13536, 13520,
    13504, 13488, 13472, 13456, 13440, 13424, 13408, 13392, 13376, 13360, 13344, 13328, 13312, 13296, 13280, 13264,
    13248, 13232, 13216, 13200, 13184, 13168, 13152, 13136, 13120, 13104, 13088, 13072, 13060, 13056, 13040, 13024,
    13008, 12992, 12976, 12960, 12944, 12928, 12912, 12896, 12880, 12864, 12848, 12832, 12816, 12800, 12784, 12768,
    12752, 12736, 12720, 12704, 12688, 12672, 12656, 12640, 12624, 12608, 12592, 12576, 12560, 12544, 12540, 12528,
    12512, 12496, 12480, 12464, 12448, 12432, 12416, 12400, 12384, 12368, 12352, 12336, 12320, 12304, 12288, 12272,
    12256, 12240, 12224, 12208, 12192, 12176, 12160, 12144, 12128, 12112, 12096, 12080, 12064, 12048, 12032, 12016,
    12016, 12000, 11984, 11968, 11952, 11936, 11920, 11904, 11888, 11872, 11856, 11840, 11824, 11808, 11792, 11776,
    11760, 11744, 11728, 11712, 11696, 11680, 11664, 11648, 11632, 11616, 11600, 11584, 11568, 11552, 11536, 11520,
    11504, 11490, 11488, 11472, 11456, 11440, 11424, 11408, 11392, 11376, 11360, 11344, 11328, 11312, 11296, 11280,
    11264, 11248, 11232, 11216, 11200, 11184, 11168, 11152, 11136, 11120, 11104, 11088, 11072, 11056, 11040, 11024,
    11008, 10992, 10976, 10960, 10960, 10944, 10928, 10912, 10896, 10880, 10864, 10848, 10832, 10816, 10800, 10784,
    10768, 10752, 10736, 10720, 10704, 10688, 10672, 10656, 10640, 10624, 10608, 10592, 10576, 10560, 10544, 10528,
    10512, 10496, 10480, 10464, 10448, 10432, 10428, 10416, 10400, 10384, 10368, 10352, 10336, 10320, 10304, 10288,
    10272, 10256, 10240, 10224, 10208, 10192, 10176, 10160, 10144, 10128, 10112, 10096, 10080, 10064, 10048, 10032,
    10016, 10000, 9984, 9968, 9952, 9936, 9920, 9904, 9892, 9888, 9872, 9856, 9840, 9824, 9808, 9792, 9776, 9760, 9744,
    9728, 9712, 9696, 9680, 9664, 9648, 9632, 9616, 9600, 9584, 9568, 9552, 9536, 9520, 9504, 9488, 9472, 9456, 9440,
    9424, 9408, 9392, 9376, 9360, 9354, 9344, 9328, 9312, 9296, 9280, 9264, 9248, 9232, 9216, 9200, 9184, 9168, 9152,
    9136, 9120, 9104, 9088, 9072, 9056, 9040, 9024, 9008, 8992, 8976, 8960, 8944, 8928, 8912, 8896, 8880, 8864, 8848,
    8832, 8816, 8813, 8800, 8784, 8768, 8752, 8736, 8720, 8704, 8688, 8672, 8656, 8640, 8624, 8608, 8592, 8576, 8560,
    8544, 8528, 8512, 8496, 8480, 8464, 8448, 8432, 8416, 8400, 8384, 8368, 8352, 8336, 8320, 8304, 8288, 8272, 8268,
    8256, 8240, 8224, 8208, 8192, 8176, 8160, 8144, 8128, 8112, 8096, 8080, 8064, 8048, 8032, 8016, 8000, 7984, 7968,
    7952, 7936, 7920, 7904, 7888, 7872, 7856, 7840, 7824, 7808, 7792, 7776, 7760, 7744, 7728, 7721, 7712, 7696, 7680,
    7664, 7648, 7632, 7616, 7600, 7584, 7568, 7552, 7536, 7520, 7504, 7488, 7472, 7456, 7440, 7424, 7408, 7392, 7376,
    7360, 7344, 7328, 7312, 7296, 7280, 7264, 7248, 7232, 7216, 7200, 7184, 7170, 7168, 7152, 7136, 7120, 7104, 7088,
    7072, 7056, 7040, 7024, 7008, 6992, 6976, 6960, 6944, 6928, 6912, 6896, 6880, 6864, 6848, 6832, 6816, 6800, 6784,
    6768, 6752, 6736, 6720, 6704, 6688, 6672, 6656, 6640, 6624, 6617, 6608, 6592, 6576, 6560, 6544, 6528, 6512, 6496,
    6480, 6464, 6448, 6432, 6416, 6400, 6384, 6368, 6352, 6336, 6320, 6304, 6288, 6272, 6256, 6240, 6224, 6208, 6192,
    6176, 6160, 6144, 6128, 6112, 6096, 6080, 6064, 6060, 6048, 6032, 6016, 6000, 5984, 5968, 5952, 5936, 5920, 5904,
    5888, 5872, 5856, 5840, 5824, 5808, 5792, 5776, 5760, 5744, 5728, 5712, 5696, 5680, 5664, 5648, 5632, 5616, 5600,
    5584, 5568, 5552, 5536, 5520, 5504, 5501, 5488, 5472, 5456, 5440, 5424, 5408, 5392, 5376, 5360, 5344, 5328, 5312,
    5296, 5280, 5264, 5248, 5232, 5216, 5200, 5184, 5168, 5152, 5136, 5120, 5104, 5088, 5072, 5056, 5040, 5024, 5008,
    4992, 4976, 4960, 4944, 4938, 4928, 4912, 4896, 4880, 4864, 4848, 4832, 4816, 4800, 4784, 4768, 4752, 4736, 4720,
    4704, 4688, 4672, 4656, 4640, 4624, 4608, 4592, 4576, 4560, 4544, 4528, 4512, 4496, 4480, 4464, 4448, 4432, 4416,
    4400, 4384, 4372, 4368, 4352, 4336, 4320, 4304, 4288, 4272, 4256, 4240, 4224, 4208, 4192, 4176, 4160, 4144, 4128,
    4112, 4096};
ANISO__INLINE unsigned aniso__srgb_byte16(unsigned x) { return ((x + aniso__srgb16_step[x >> 4]) >> 4) & 255u; }
/* sRGB RGB565 codes (n = 31 or 63) of 16-bit values x: the code at the start of x's 128 values (x >> 7) for 5 bits,
   of its 64 (x >> 6) for 6, then one comparison with the last value of that code (so many values hold at most one
   edge; 512 + 1024 + 192 bytes of tables). */
static const unsigned char aniso__srgb16_code5[512] = {
    0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9,
    9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12,
    12, 12, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 14, 14, 14, 14, 14, 14, 14, 14, 14, 14, 14, 14, 14, 15, 15,
    15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 15, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16, 16,
    17, 17, 17, 17, 17, 17, 17, 17, 17, 17, 17, 17, 17, 17, 17, 17, 17, 18, 18, 18, 18, 18, 18, 18, 18, 18, 18, 18, 18,
    18, 18, 18, 18, 18, 18, 18, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 19, 20, 20, 20,
    20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 20, 21, 21, 21, 21, 21, 21, 21, 21, 21, 21,
    21, 21, 21, 21, 21, 21, 21, 21, 21, 21, 21, 21, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22,
    22, 22, 22, 22, 22, 22, 22, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23,
    23, 23, 23, 23, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24, 24,
    24, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25,
    25, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26,
    26, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27,
    27, 27, 27, 27, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28,
    28, 28, 28, 28, 28, 28, 28, 28, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29,
    29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30,
    30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 31, 31, 31, 31, 31, 31, 31, 31, 31,
    31, 31, 31, 31, 31, 31, 31, 31, 31};
static const unsigned short aniso__srgb16_last5[32] = {
    81, 248, 476, 795, 1213, 1736, 2372, 3126, 4004, 5011, 6153, 7433, 8856, 10427, 12149, 14027, 16064, 18263, 20630,
    23166, 25875, 28760, 31825, 35072, 38505, 42126, 45939, 49945, 54148, 58551, 63156, 65535};
static const unsigned char aniso__srgb16_code6[1024] = {
    0, 1, 2, 2, 3, 4, 4, 5, 5, 6, 6, 7, 7, 7, 8, 8, 8, 9, 9, 9, 9, 10, 10, 10, 10, 11, 11, 11, 11, 12, 12, 12, 12, 12,
    13, 13, 13, 13, 13, 14, 14, 14, 14, 14, 14, 15, 15, 15, 15, 15, 15, 16, 16, 16, 16, 16, 16, 16, 17, 17, 17, 17, 17,
    17, 17, 18, 18, 18, 18, 18, 18, 18, 19, 19, 19, 19, 19, 19, 19, 19, 20, 20, 20, 20, 20, 20, 20, 20, 20, 21, 21, 21,
    21, 21, 21, 21, 21, 21, 22, 22, 22, 22, 22, 22, 22, 22, 22, 22, 23, 23, 23, 23, 23, 23, 23, 23, 23, 23, 24, 24, 24,
    24, 24, 24, 24, 24, 24, 24, 24, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 25, 26, 26, 26, 26, 26, 26, 26, 26, 26, 26,
    26, 26, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 27, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 28, 29, 29,
    29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 29, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 30, 31, 31, 31,
    31, 31, 31, 31, 31, 31, 31, 31, 31, 31, 31, 31, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 32, 33, 33,
    33, 33, 33, 33, 33, 33, 33, 33, 33, 33, 33, 33, 33, 33, 34, 34, 34, 34, 34, 34, 34, 34, 34, 34, 34, 34, 34, 34, 34,
    34, 34, 35, 35, 35, 35, 35, 35, 35, 35, 35, 35, 35, 35, 35, 35, 35, 35, 35, 36, 36, 36, 36, 36, 36, 36, 36, 36, 36,
    36, 36, 36, 36, 36, 36, 36, 36, 37, 37, 37, 37, 37, 37, 37, 37, 37, 37, 37, 37, 37, 37, 37, 37, 37, 37, 38, 38, 38,
    38, 38, 38, 38, 38, 38, 38, 38, 38, 38, 38, 38, 38, 38, 38, 38, 39, 39, 39, 39, 39, 39, 39, 39, 39, 39, 39, 39, 39,
    39, 39, 39, 39, 39, 39, 39, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 40, 41, 41,
    41, 41, 41, 41, 41, 41, 41, 41, 41, 41, 41, 41, 41, 41, 41, 41, 41, 41, 41, 42, 42, 42, 42, 42, 42, 42, 42, 42, 42,
    42, 42, 42, 42, 42, 42, 42, 42, 42, 42, 42, 42, 43, 43, 43, 43, 43, 43, 43, 43, 43, 43, 43, 43, 43, 43, 43, 43, 43,
    43, 43, 43, 43, 43, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44, 44,
    45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 45, 46, 46, 46, 46, 46, 46,
    46, 46, 46, 46, 46, 46, 46, 46, 46, 46, 46, 46, 46, 46, 46, 46, 46, 46, 46, 47, 47, 47, 47, 47, 47, 47, 47, 47, 47,
    47, 47, 47, 47, 47, 47, 47, 47, 47, 47, 47, 47, 47, 47, 47, 48, 48, 48, 48, 48, 48, 48, 48, 48, 48, 48, 48, 48, 48,
    48, 48, 48, 48, 48, 48, 48, 48, 48, 48, 48, 48, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49, 49,
    49, 49, 49, 49, 49, 49, 49, 49, 49, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50, 50,
    50, 50, 50, 50, 50, 50, 50, 50, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51, 51,
    51, 51, 51, 51, 51, 51, 51, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52, 52,
    52, 52, 52, 52, 52, 52, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53, 53,
    53, 53, 53, 53, 53, 53, 53, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54, 54,
    54, 54, 54, 54, 54, 54, 54, 54, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 55,
    55, 55, 55, 55, 55, 55, 55, 55, 55, 55, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56,
    56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 56, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57,
    57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 57, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58,
    58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 58, 59, 59, 59, 59, 59, 59, 59, 59, 59,
    59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 59, 60, 60, 60, 60,
    60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60, 60,
    60, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61, 61,
    61, 61, 61, 61, 61, 61, 61, 61, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62,
    62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 62, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63, 63,
    63, 63, 63, 63};
static const unsigned short aniso__srgb16_last6[64] = {
    40, 120, 201, 291, 402, 535, 689, 867, 1069, 1296, 1550, 1829, 2137, 2472, 2837, 3230, 3655, 4109, 4596, 5114, 5665,
    6249, 6867, 7519, 8205, 8927, 9685, 10479, 11310, 12178, 13083, 14027, 15009, 16030, 17091, 18191, 19332, 20513,
    21735, 22999, 24305, 25653, 27044, 28477, 29954, 31475, 33040, 34649, 36304, 38003, 39748, 41539, 43376, 45259,
    47189, 49167, 51192, 53265, 55386, 57555, 59773, 62041, 64358, 65535};
ANISO__INLINE unsigned aniso__srgb_code16(unsigned x, unsigned n) {
  unsigned k = n == 31u ? aniso__srgb16_code5[x >> 7] : aniso__srgb16_code6[x >> 6];
  return k + (((unsigned)(n == 31u ? aniso__srgb16_last5 : aniso__srgb16_last6)[k] - x) >> 31);
}
ANISO__INLINE unsigned aniso__linear_code16(unsigned x, unsigned n) {
  return n == 255u ? (255u * x + 32895u) >> 16 : (n * x + 32767u) / 65535u;
}
#endif

/* ---- the lean path: NEAREST, BILINEAR and TRILINEAR from the coordinates (scalar builds) ----- */

/* Where the lean path's coordinates of a chunk's pixels go: u and v, and TRILINEAR's
   levels and their weights where level is not NULL. */
typedef struct aniso__lean_at {
  aniso__real *u, *v;
  int *level;
  float *frac;
} aniso__lean_at;

/* x is a positive normal float (in double builds too: where the float-only build's
   footprint takes no rescaled route). */
ANISO__INLINE int aniso__float_normal(aniso__real x) {
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
  return !aniso__not_normal(x);
#else
  return x >= (aniso__real)FLT_MIN && x <= (aniso__real)FLT_MAX;
#endif
}

/* TRILINEAR's level of a pixel at (u, v) with ellipse e (*frac: the next one's weight), or
   -1 for no footprint: aniso__prepare's judgement and aniso__pick_level on the major radius
   F lmax / det, the same level and weight, without the footprint's other terms, tests and
   stores. Where lmax or det leaves float's normal range (there the footprint rescales or
   degenerates), A or C is negative, F is not a normal float or u + v is not finite: the
   footprint's way. plain: aniso__lod_plain's, for aniso__pick_level_of. */
ANISO__INLINE int aniso__trilinear_level(const aniso_texture *t, const aniso__params *p, aniso__real u, aniso__real v,
                                         const aniso_ellipse *e, int plain, float *frac) {
  aniso__real F = (aniso__real)e->F, major2;
  aniso__texel_terms m;
  aniso__footprint fp;
  aniso__texel_terms_of(t, (aniso__real)e->A, (aniso__real)e->B, (aniso__real)e->C, &m);
  if (isfinite(u + v) && e->A >= 0.0f && e->C >= 0.0f && aniso__float_normal(F) && aniso__float_normal(m.lmax) &&
      aniso__float_normal(m.det)) { /* A, B and C finite too, or lmax would not be */
    major2 = F * m.lmax / m.det;
    return aniso__pick_level_of(t, p, major2 < ANISO__UNBOUNDED2 ? major2 : ANISO__HUGE, plain, frac);
  }
  if (!aniso__prepare(t, p, u, v, e, &fp)) return -1;
  return aniso__pick_level(t, p, fp.unbounded ? ANISO__HUGE : fp.major2, frac);
}

#if defined(ANISO_FLOAT_ONLY_ACTIVE)
/* TRILINEAR's major radius along a row of the quick walk, stepped from the row's numerators (aniso__row_of_f: n1 and
   n2 the row's, n3 and n4 linear in the column) and the walk's 1 / Dm (Dn = lambda Dm, lambda a power of two),
   without the ellipse: A Dn^4 = n2^2 + n4^2, B Dn^4 = -2 (n1 n2 + n3 n4), C Dn^4 = n1^2 + n3^2, and F = det^2 / Dn^6
   is the determinant of [A B/2; B/2 C] (both (Ux Vy - Uy Vx)^2), so the footprint's F lmax / det is lmax in
   texel units times w^2 h^2: Dn^-4 / 2 (a h^2 + c w^2 + sqrt((a h^2 - c w^2)^2 + b^2 w^2 h^2)) of those a, b, c, no
   determinant and none of its cancellation. Where the minor radius^2 is under about 1 / (2 ANISO__QUICK_ROUND) of
   the major's (the radii about 45 to 1 apart), the footprint's determinant loses more than 2^-10 of itself: there
   aniso__trilinear_level, from the cache's ellipse. Elsewhere the level of detail is within 1e-3 of
   aniso__trilinear_level's (tests/test_lean.c). */
#define ANISO__QUICK_ROUND 1024.0f
typedef struct aniso__row_lod {
  float n11, n12, n22;          /* the row's n1^2 w^2, 2 n1 n2 w h and n2^2 h^2 */
  float n3_0, n3_x, n4_0, n4_x; /* n3 w and n4 h at the cache's column 0 and their steps */
  float n3, n4;                 /* n3 w and n4 h at a group's column 0 (aniso__row_lod_serves) */
  float half_l4, inv_l, det, inv_wh2; /* lambda^-4 / 2, 1 / lambda, the map's determinant, 1 / (w h)^2 */
} aniso__row_lod;
/* r for row y of cache c; whether it serves (a cache whose lambda and constants are in range). */
ANISO__INLINE int aniso__row_lod_start(const aniso_cache *c, int y, const aniso_texture *t, aniso__row_lod *r) {
  const aniso__affine *dn = &c->live.at[ANISO__DN], *dm = &c->live.at[ANISO__DM];
  const float w = (float)t->level[0].w, h = (float)t->level[0].h;
  float n = dn->c_hi, m = dm->c_hi, l2;
  aniso__row_f row;
  uint32_t bits;
  aniso__row_of_f(c, y - c->y0, 0, &row);
  if (fabsf(dn->x_hi) > fabsf(n)) n = dn->x_hi, m = dm->x_hi; /* the largest of Dn's three: exact ratios */
  if (fabsf(dn->y_hi) > fabsf(n)) n = dn->y_hi, m = dm->y_hi;
  r->inv_l = m / n;
  l2 = r->inv_l * r->inv_l;
  r->half_l4 = 0.5f * l2 * l2;
  r->n11 = row.n1 * w * (row.n1 * w);
  r->n12 = 2.0f * (row.n1 * w) * (row.n2 * h);
  r->n22 = row.n2 * h * (row.n2 * h);
  r->n3_0 = row.n3_0 * w;
  r->n3_x = row.n3_x * w;
  r->n4_0 = row.n4_0 * h;
  r->n4_x = row.n4_x * h;
  r->n3 = r->n4 = 0.0f;
  r->inv_wh2 = 1.0f / (w * h * (w * h));
  r->det = row.det;
  memcpy(&bits, &r->inv_l, sizeof bits);
  return !(bits & 0x007fffffu) && !aniso__not_normal(r->inv_l) && !aniso__not_normal(r->half_l4) &&
         !aniso__not_normal(r->inv_wh2) && isfinite(r->n11 + r->n22 + r->n12) && isfinite(r->n3_0 + r->n4_0) &&
         isfinite(r->n3_x + r->n4_x); /* (lambda a power of two) */
}
/* Whether each pixel of a group of the quick walk on r's row, cache columns j0 to j0 + last (Dm linear from d0 at
   the first to d1 at the last), has an ellipse of which aniso__trilinear_level takes the quick way, every product
   there well inside float's range: F (monotonic in Dn) and the determinant in texel units F / (w h)^2 within 2^-100
   to 2^100 at the ends; A + C and the major radius^2 under 2^59 (below ANISO__UNBOUNDED2), F (A + C) under
   2^120: both below the numerators' sum of squares, n3 and n4 scaled by w and h (convex in the column: the ends'
   larger), times the larger Dn^-4. The whole group's, so that no pixel's way depends on how its row is split into
   spans. Sets r's n3 and n4 at j0. */
ANISO__INLINE int aniso__row_lod_serves(aniso__row_lod *r, float j0, float last, float d0, float d1) {
  const float lo = 7.8886091e-31f, hi = 1.2676506e30f, sum_hi = 5.7646075e17f, product_hi = 1.3292280e36f;
  const float t_lo = r->inv_l / (d0 > d1 ? d0 : d1), t_hi = r->inv_l / (d0 > d1 ? d1 : d0);
  const float q_lo = r->det * t_lo * t_lo * t_lo, q_hi = r->det * t_hi * t_hi * t_hi, f_lo = q_lo * q_lo;
  const float f_hi = q_hi * q_hi, n3_1 = r->n3_0 + r->n3_x * (j0 + last), n4_1 = r->n4_0 + r->n4_x * (j0 + last);
  const float t2 = t_hi * t_hi, s1 = n3_1 * n3_1 + n4_1 * n4_1;
  float s0, sum;
  r->n3 = r->n3_0 + r->n3_x * j0;
  r->n4 = r->n4_0 + r->n4_x * j0;
  s0 = r->n3 * r->n3 + r->n4 * r->n4;
  sum = ((s0 > s1 ? s0 : s1) + r->n11 + r->n22) * (t2 * t2); /* (w, h >= 1) */
  return d0 > 0.0f && d1 > 0.0f && f_lo >= lo && f_hi <= hi && f_lo * r->inv_wh2 >= lo && f_hi * r->inv_wh2 <= hi &&
         sum <= sum_hi && f_hi * sum <= product_hi;
}
/* The major radius^2 at column f of r's group (1 / Dm there: inv) in *major2, or 0 where the ellipse is too thin. */
ANISO__INLINE int aniso__row_major2(const aniso__row_lod *r, float f, float inv, float *major2) {
  const float n3 = r->n3 + r->n3_x * f, n4 = r->n4 + r->n4_x * f, a = r->n22 + n4 * n4, c = r->n11 + n3 * n3;
  const float b = r->n12 + (n3 + n3) * n4, d = a - c, s = a + c, root = sqrtf(d * d + b * b);
  const float i2 = inv * inv;
  *major2 = r->half_l4 * (i2 * i2) * (s + root);
  return (s - root) * ANISO__QUICK_ROUND >= s;
}
/* The level of a radius^2 r2 in level-0 texels for a sampler whose level of detail is plain (aniso__lod_plain), as
   aniso__pick_level_of's without its float level: r2 = 2^e m (m in [1, 2)), so the level of detail (e + log2 m) / 2
   has level e >> 1 and the next level's weight ((e & 1) + log2 m) / 2, in *w in units of 2^-16 (truncated, at most
   2^16); log2 m from aniso__real_log2's table and two terms of its series, within 1.4e-5 (the level of detail within
   7e-6 of aniso__pick_level_of's, the weight within 2^-16 more). last: the pyramid's last level; r2 not NaN. */
ANISO__INLINE int aniso__quick_level(float r2, int last, unsigned *w) {
  uint32_t x;
  float m, r;
  int e, i;
  *w = 0u;
  memcpy(&x, &r2, sizeof x);
  if (x <= 0x3f800000u) return 0; /* r2 at most 1 (positive): magnified, level 0 */
  e = (int)(x >> 23) - 127;       /* 0 to 128 (infinity) */
  if (e >> 1 >= last) return last;
  i = (int)(x >> 19) & 15;
  x = (x & 0x007fffffu) | 0x3f800000u;
  memcpy(&m, &x, sizeof m);
  r = m * aniso__log2_inv[i] - 1.0f; /* |r| < 1/33: log2(1 + r) = (r - r^2 / 2) / ln 2 within r^3 / (3 ln 2) */
  *w = (unsigned)(int)((aniso__log2_step[i] + r * (1.44269504f - 0.721347520f * r)) * 32768.0f) +
       ((unsigned)(e & 1) << 15); /* (the int: above -0.5 where log2 m errs below 0) */
  return e >> 1;
}
#endif

/* The lean path's coordinates of a chunk's pixels (and TRILINEAR's levels), and which
   pixels have a footprint, as in aniso__filter_chunk: with e NULL (a span of NEAREST or
   BILINEAR without a mag filter) every pixel whose Dn lies inside the cache's valid range
   has one, and the others are judged as there, from their ellipses (the chunk's, found
   once); with e given, every pixel from e. */
ANISO__INLINE aniso__pixels aniso__lean_coords(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                               int n, const aniso_ellipse *e, const aniso__lean_at *to) {
  aniso__real *const u = to->u, *const v = to->v;
  int *const level = to->level;
  float *const frac = to->frac;
  aniso_ellipse own[ANISO__CHUNK];
  const aniso_ellipse *found = NULL;
  aniso__real lo = 0, hi = 0;
  aniso__pixels done = 0u, mapped, inside;
  int k;
  if (!e) {
    lo = (aniso__real)ANISO__FLOAT_ONLY_OR(src->cache->live.valid_dm[0], src->cache->live.valid_dn[0]);
    hi = (aniso__real)ANISO__FLOAT_ONLY_OR(src->cache->live.valid_dm[1], src->cache->live.valid_dn[1]);
  }
  mapped = aniso__uv_chunk(src, p, n, lo, hi, u, v, &inside);
  if (!e && mapped == inside) return mapped; /* no pixel to judge by its ellipse */
  for (k = 0; k < n; k++) {
    const aniso_ellipse *q = e ? e + k : NULL;
    aniso__footprint fp;
    if ((q && !(q->F > 0.0f)) || !((mapped >> k) & 1u)) continue;
    if (!q && !((inside >> k) & 1u)) {
      if (!found) aniso__chunk_ellipses(src->cache, src->y, src->x, n, own);
      found = own;
      q = own + k;
      if (!(q->F > 0.0f)) continue;
    }
    if (q) { /* TRILINEAR's judged with its levels */
      if (level && ANISO__KEPT(ANISO_FILTER_TRILINEAR)
              ? (level[k] = aniso__trilinear_level(t, p, u[k], v[k], q, 0, &frac[k])) < 0
              : !aniso__prepare(t, p, u[k], v[k], q, &fp))
        continue;
    }
    done |= (aniso__pixels)1 << k;
  }
  return done;
}

/* NEAREST, BILINEAR and TRILINEAR over a chunk, the lean path (aniso__lean_filter): the
   coordinates of its pixels (and TRILINEAR's levels), then the wraps and the reads. */
ANISO__PRIVATE aniso__pixels aniso__lean_chunk(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                               int n, const aniso_ellipse *e, float *out) {
  aniso__real u[ANISO__CHUNK], v[ANISO__CHUNK];
  float frac[ANISO__CHUNK];
  int level[ANISO__CHUNK], mask_w = aniso__lean_mask(t->level[0].w, p->wrap_u), k;
  int mask_h = aniso__lean_mask(t->level[0].h, p->wrap_v);
  int trilinear = p->filter == ANISO_FILTER_TRILINEAR && ANISO__KEPT(ANISO_FILTER_TRILINEAR);
  aniso__lean_at to;
  aniso__lean_read read;
  aniso__pixels done;
  to.u = u;
  to.v = v;
  to.level = trilinear ? level : NULL;
  to.frac = frac;
  done = aniso__lean_coords(t, p, src, n, e, &to);
  read.mask_w = mask_w;
  read.mask_h = mask_h;
  read.l = 0;
  read.frac = 0.0f;
  if (p->filter == ANISO_FILTER_NEAREST) { /* a loop each: the filter a constant in it */
    read.filter = ANISO_FILTER_NEAREST;
    for (k = 0; k < n; k++)
      if ((done >> k) & 1u) aniso__lean_filter(t, p, &read, u[k], v[k], out + 4 * k);
  } else if (p->filter == ANISO_FILTER_BILINEAR) {
    read.filter = ANISO_FILTER_BILINEAR;
    for (k = 0; k < n; k++)
      if ((done >> k) & 1u) aniso__lean_filter(t, p, &read, u[k], v[k], out + 4 * k);
  } else if (ANISO__KEPT(ANISO_FILTER_TRILINEAR)) { /* a constant test: TRILINEAR's loop compiles out with it */
    read.filter = ANISO_FILTER_TRILINEAR;
    read.mask_w = read.mask_h = -1;
    for (k = 0; k < n; k++)
      if ((done >> k) & 1u) {
        read.l = level[k];
        read.frac = frac[k];
        aniso__lean_filter(t, p, &read, u[k], v[k], out + 4 * k);
      }
  }
  return done;
}

#if ANISO__ENCODE_GROUP == 1
/* Whether the output codes of a packed texture's texels are their stored values: RGBA8
   into bytes, RGB565 into RGB565 unswapped, each with its own encoding (sRGB or linear);
   decoded to 16 bits and encoded again each comes back (tests/test_lean.c checks every
   value), so NEAREST copies them. */
ANISO__INLINE int aniso__copies_texels(const aniso_texture *t, const float *threshold, int flags, int to_565) {
  if (to_565) return t->storage == ANISO_STORAGE_RGB565 && !(flags & ANISO_RGB565_SWAP) &&
                     !(flags & ANISO_RGB565_SRGB) == !t->srgb;
  return t->storage == ANISO_STORAGE_RGBA8 && !threshold == !t->srgb;
}

/* Whether NEAREST encodes a texture's 16-bit linear values in integers (aniso__codes16_out) into bytes or RGB565:
   RGBA16 texels, and packed ones (through their tables) but linear into a linear output (copied or, for BILINEAR and
   TRILINEAR, aniso__sum_codes' codes). */
ANISO__INLINE int aniso__encodes16(const aniso_texture *t, const float *threshold) {
  return t->storage == ANISO_STORAGE_RGBA16 ||
         ((t->storage == ANISO_STORAGE_RGBA8 || t->storage == ANISO_STORAGE_RGB565) && (t->srgb || threshold));
}

/* Whether BILINEAR and TRILINEAR blend in integers: a packed texture's codes (aniso__sum_codes), linear RGBA8 or
   RGB565 texels into a linear output, bytes or RGB565; or RGBA16's 16-bit values (aniso__blend16) where
   aniso__encodes16 but into sRGB RGB565 (a packed level's through its float tables would cost more than the float
   blend on a Cortex-M4F). */
ANISO__INLINE int aniso__blends16(const aniso_texture *t, const float *threshold, int to_565) {
  return t->storage == ANISO_STORAGE_RGBA16 && !(threshold && to_565) && aniso__encodes16(t, threshold);
}
ANISO__INLINE int aniso__blends_codes(const aniso_texture *t, const float *threshold, int to_565) {
  return (!threshold && !t->srgb && (t->storage == ANISO_STORAGE_RGBA8 || t->storage == ANISO_STORAGE_RGB565)) ||
         aniso__blends16(t, threshold, to_565);
}

/* BILINEAR's weights in fixed point, ANISO__SUBTEXEL_BITS bits (9 to 12: see
   aniso__code_of_sum; THE LEAN PATH at the top). */
#define ANISO__SUBTEXEL_BITS 12
#define ANISO__SUBTEXEL_ONE (1u << ANISO__SUBTEXEL_BITS)
ANISO__INLINE unsigned aniso__subtexel(float f) { /* f in [0, 1], rounded; NaN to 0 */
  return f > 0.0f ? f < 1.0f ? (unsigned)(f * (float)ANISO__SUBTEXEL_ONE + 0.5f) : ANISO__SUBTEXEL_ONE : 0u;
}

/* The code of n_out levels of sum, codes of n_in levels weighed in units of 2^-2B (B the
   sub-texel bits; 255 2^2B + 2^(2B-1) fits 32 bits): round(n_out sum / (n_in 2^2B)); where
   the levels differ, through sum in units of 2^-16 (n_out times it below 2^30). */
ANISO__INLINE unsigned aniso__code_of_sum(unsigned sum, unsigned n_in, unsigned n_out) {
  const int bits = 2 * ANISO__SUBTEXEL_BITS;
  if (n_in == n_out) return (sum + (1u << (bits - 1))) >> bits;
  sum = (sum + (1u << (bits - 17))) >> (bits - 16);
  return ((n_out * sum + (n_in << 15)) >> 16) / n_in;
}

/* round(x) (ties to even) in *r where |x| < 2^22 (unsigned: 2^32 more where negative); 0 elsewhere and for NaN. By
   the sum's own rounding: x + 1.5 2^23 (a double's 1.5 2^52) holds round(x) in its low bits (volatile where the
   compiler may keep the sum wider than its type, FLT_EVAL_METHOD). */
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
#define ANISO__ROUNDER 12582912.0f
#define ANISO__ROUNDER_BITS 0x4B400000u
typedef uint32_t aniso__real_bits;
#else
#define ANISO__ROUNDER 6755399441055744.0
#define ANISO__ROUNDER_BITS UINT64_C(0x4338000000000000)
typedef uint64_t aniso__real_bits;
#endif
ANISO__INLINE int aniso__round_small(aniso__real x, unsigned *r) {
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
  aniso__real y = x + ANISO__ROUNDER;
#else
  volatile aniso__real y = x + ANISO__ROUNDER;
#endif
  aniso__real_bits bits;
  aniso__real sum = y;
  memcpy(&bits, &sum, sizeof bits);
  *r = (unsigned)(bits - ANISO__ROUNDER_BITS);
  return bits - (ANISO__ROUNDER_BITS - 4194304u) < 8388608u;
}

/* The integer blends' taps of bilinear on a level in fixed point: s and r rounded to ANISO__SUBTEXEL_BITS bits of a
   texel (where u w and v h are within 2^22 of them, aniso__round_small: else 0, for the float taps), the texel
   numbers at (i0 j0, i1 j0, i0 j1, i1 j1) and the weights of the second column and row, a and b. Each side's texels
   wrapped in integers (aniso__fixed_pair): by its mask where a power of two repeats (the texel numbers through
   unsigned, 2^(32 - bits) more where negative: a multiple of the period for sides up to 2^(32 - bits)), else lifted
   by bias, a multiple of the wrap's period (n repeating, 2n mirrored) above the taps' reach of 1,025 texels,
   reduced to the period (a division) or less bias (clamp), and wrapped by aniso__wrap_near. */
typedef struct aniso__fixed_side {
  int n, mask;            /* texels; aniso__lean_mask's */
  unsigned period, bias;  /* bias in sub-texel units */
  aniso_wrap mode;
} aniso__fixed_side;
typedef struct aniso__fixed_level {
  aniso__real w, h;          /* the sides times ANISO__SUBTEXEL_ONE */
  size_t row;                /* texels a row */
  aniso__fixed_side side[2]; /* across, down */
} aniso__fixed_level;
/* The wrapped texels i0 and i1 (the next) of side d, S the first one's place in sub-texel units; masks: both sides
   have masks (a constant where inlined). */
ANISO__INLINE void aniso__fixed_pair(const aniso__fixed_side *d, unsigned S, int masks, unsigned *i0, unsigned *i1) {
  unsigned T;
  int i;
  if (masks || d->mask >= 0) {
    T = S >> ANISO__SUBTEXEL_BITS;
    *i0 = T & (unsigned)d->mask;
    *i1 = (T + 1u) & (unsigned)d->mask;
    return;
  }
  T = (S + d->bias) >> ANISO__SUBTEXEL_BITS;
  i = d->mode == ANISO_WRAP_CLAMP ? (int)(T - (d->bias >> ANISO__SUBTEXEL_BITS)) : (int)(T % d->period);
  *i0 = (unsigned)aniso__wrap_near(i, d->n, d->mode);
  *i1 = (unsigned)aniso__wrap_near(i + 1, d->n, d->mode);
}
ANISO__INLINE void aniso__fixed_taps_of(const aniso__fixed_level *F, unsigned S, unsigned R, int masks, size_t at[4],
                                        unsigned *a, unsigned *b) { /* S and R: round(u w one) and round(v h one) */
  const unsigned half = ANISO__SUBTEXEL_ONE / 2u;
  unsigned i0, j0, i1, j1;
  S -= half; /* (u w - 1/2) one rounded */
  R -= half;
  *a = S & (ANISO__SUBTEXEL_ONE - 1u);
  *b = R & (ANISO__SUBTEXEL_ONE - 1u);
  aniso__fixed_pair(&F->side[0], S, masks, &i0, &i1);
  aniso__fixed_pair(&F->side[1], R, masks, &j0, &j1);
  at[0] = (size_t)j0 * F->row + (size_t)i0;
  at[1] = (size_t)j0 * F->row + (size_t)i1;
  at[2] = (size_t)j1 * F->row + (size_t)i0;
  at[3] = (size_t)j1 * F->row + (size_t)i1;
}
ANISO__INLINE int aniso__fixed_taps(const aniso__fixed_level *F, aniso__real u, aniso__real v, int masks,
                                    size_t at[4], unsigned *a, unsigned *b) { /* masks: aniso__fixed_pair's */
  unsigned S, R;
  if (!aniso__round_small(u * F->w, &S) || !aniso__round_small(v * F->h, &R)) return 0;
  aniso__fixed_taps_of(F, S, R, masks, at, a, b);
  return 1;
}

/* aniso__fixed_taps from s = u w one and r = v h one (F's w and h times the coordinates) known within 2^21: the bits
   of the sums with the rounder, no range test; masks as aniso__fixed_pair's. A float's bits carry ANISO__ROUNDER_BITS
   (a double's low 32 bits none of it), taken out with the half texel's offset: a multiple of 2^22 that a mask wider
   than 2^10 texels would see (masks 2: both sides masks of at most 2^10 texels, which leave it in). */
ANISO__INLINE void aniso__near_taps(const aniso__fixed_level *F, aniso__real s, aniso__real r, int masks,
                                    size_t at[4], unsigned *a, unsigned *b) {
  const aniso__real rounder = ANISO__ROUNDER - (aniso__real)(ANISO__SUBTEXEL_ONE / 2u);
  const unsigned half = ANISO__SUBTEXEL_ONE / 2u - (masks == 2 ? 0u : (unsigned)ANISO__ROUNDER_BITS);
  aniso__real_bits S, R;
  s += rounder; /* round(s - one / 2) in the low bits */
  r += rounder;
  memcpy(&S, &s, sizeof S);
  memcpy(&R, &r, sizeof R);
  aniso__fixed_taps_of(F, (unsigned)S + half, (unsigned)R + half, masks, at, a, b);
}

/* Side d of n texels wrapped by mode for aniso__fixed_pair; whether it serves (not a border, within its sides). */
ANISO__INLINE int aniso__fixed_side_of(aniso__fixed_side *d, int n, aniso_wrap mode) {
  d->n = n;
  d->mode = mode;
  d->mask = aniso__lean_mask(n, mode);
  d->period = mode == ANISO_WRAP_MIRROR ? 2u * (unsigned)n : mode == ANISO_WRAP_REPEAT ? (unsigned)n : 1u;
  d->bias = d->mask >= 0 ? 0u : (1025u / d->period + 1u) * d->period << ANISO__SUBTEXEL_BITS;
  return d->mask >= 0 ? d->mask < 1 << (32 - ANISO__SUBTEXEL_BITS) : mode != ANISO_WRAP_BORDER && n <= 1 << 18;
}
/* Level L's aniso__fixed_level for the sampler's wraps; returns whether its taps are found in fixed point (every
   wrap but border, within aniso__fixed_side_of's sides). */
ANISO__INLINE int aniso__fixed_level_of(const aniso__level *L, const aniso__params *p, aniso__fixed_level *F) {
  F->w = (aniso__real)L->w * (aniso__real)ANISO__SUBTEXEL_ONE;
  F->h = (aniso__real)L->h * (aniso__real)ANISO__SUBTEXEL_ONE;
  F->row = (size_t)L->w;
  return aniso__fixed_side_of(&F->side[0], L->w, p->wrap_u) & aniso__fixed_side_of(&F->side[1], L->h, p->wrap_v);
}

/* Texel number at of an RGB565 or RGBA8 level weighed w into each channel's sum. */
ANISO__INLINE void aniso__weigh565(const unsigned short *q, size_t at, unsigned w, unsigned sum[4]) {
  unsigned v = q[at];
  sum[0] += w * (v >> 11);
  sum[1] += w * (v >> 5 & 63u);
  sum[2] += w * (v & 31u);
}
ANISO__INLINE void aniso__weigh8(const unsigned char *q, size_t at, unsigned w, unsigned sum[4]) {
  q += 4 * at;
  sum[0] += w * q[0];
  sum[1] += w * q[1];
  sum[2] += w * q[2];
  sum[3] += w * q[3];
}

/* The output codes of the channels' sums (aniso__code_of_sum; colour codes of n_rb, n_g and
   n_rb levels, alpha's of 255, or none where alpha is 0: alpha 1), into pixel x of out_565 (an
   RGB565 value, flags' swap) where not NULL, else of out_8. */
ANISO__INLINE void aniso__sums_out(const unsigned sum[4], unsigned n_rb, unsigned n_g, int alpha, int flags,
                                   unsigned char *out_8, unsigned short *out_565, int x) {
  if (out_565) {
    out_565[x] = aniso__pack565(aniso__code_of_sum(sum[0], n_rb, 31u), aniso__code_of_sum(sum[1], n_g, 63u),
                                aniso__code_of_sum(sum[2], n_rb, 31u), flags);
    return;
  }
  out_8 += 4 * x;
  out_8[0] = (unsigned char)aniso__code_of_sum(sum[0], n_rb, 255u);
  out_8[1] = (unsigned char)aniso__code_of_sum(sum[1], n_g, 255u);
  out_8[2] = (unsigned char)aniso__code_of_sum(sum[2], n_rb, 255u);
  out_8[3] = (unsigned char)(alpha ? aniso__code_of_sum(sum[3], 255u, 255u) : 255u);
}

/* A linear packed level's codes at the texel numbers at (none beyond a border edge) weighed with weights a and b of
   the second column and row in sub-texel units: each channel's sum, in units of 2^-2B of a code (alpha's 0 for
   RGB565 texels, rgb565). */
ANISO__INLINE void aniso__sum_codes(const aniso__level *L, int rgb565, const size_t at[4], unsigned a, unsigned b,
                                    unsigned sum[4]) {
  const unsigned one = ANISO__SUBTEXEL_ONE, w0 = (one - a) * (one - b), w1 = a * (one - b), w2 = (one - a) * b;
  const unsigned w3 = a * b;
  sum[0] = sum[1] = sum[2] = sum[3] = 0u;
  if (rgb565) {
    const unsigned short *q = (const unsigned short *)L->packed;
    aniso__weigh565(q, at[0], w0, sum);
    aniso__weigh565(q, at[1], w1, sum);
    aniso__weigh565(q, at[2], w2, sum);
    aniso__weigh565(q, at[3], w3, sum);
  } else {
    const unsigned char *q = (const unsigned char *)L->packed;
    aniso__weigh8(q, at[0], w0, sum);
    aniso__weigh8(q, at[1], w1, sum);
    aniso__weigh8(q, at[2], w2, sum);
    aniso__weigh8(q, at[3], w3, sum);
  }
}
/* The output codes of aniso__sum_codes' sums of RGB565 texels (rgb565) or RGBA8 ones into pixel x (aniso__sums_out). */
ANISO__INLINE void aniso__sum_codes_out(const unsigned sum[4], int rgb565, int flags, unsigned char *out_8,
                                        unsigned short *out_565, int x) {
  if (rgb565) aniso__sums_out(sum, 31u, 63u, 0, flags, out_8, out_565, x);
  else aniso__sums_out(sum, 255u, 255u, 1, flags, out_8, out_565, x);
}

/* BILINEAR of one channel of 16-bit linear texels (RGBA16) in integers: its values at the taps (i0 j0, i1 j0, i0 j1,
   i1 j1) with weights a and b of the second column and row in sub-texel units; along the rows to 2^-4 of a unit
   (below 2^20 of them, so that the column's sum fits 32 bits), then down the column, rounded to a unit. */
ANISO__INLINE unsigned aniso__blend16(unsigned x00, unsigned x10, unsigned x01, unsigned x11, unsigned a, unsigned b) {
  const unsigned one = ANISO__SUBTEXEL_ONE, bits = ANISO__SUBTEXEL_BITS;
  unsigned top = (x00 * (one - a) + x10 * a + (1u << (bits - 5))) >> (bits - 4);
  unsigned bottom = (x01 * (one - a) + x11 * a + (1u << (bits - 5))) >> (bits - 4);
  return (top * (one - b) + bottom * b + (1u << (bits + 3))) >> (bits + 4);
}

/* The output codes of a pixel's 16-bit linear values r, g, b and alpha (THE LEAN PATH's integer encoding; alpha
   linear), into pixel k of out_565 (RGB565, flags' swap) where not NULL, else of out_8 (sRGB colour where srgb). */
ANISO__INLINE unsigned aniso__code16(unsigned x, int srgb, unsigned n) { /* one colour channel's, n = 255, 63, 31 */
  if (!srgb) return aniso__linear_code16(x, n);
  return n == 255u ? aniso__srgb_byte16(x) : aniso__srgb_code16(x, n);
}
ANISO__INLINE void aniso__codes16_out(unsigned r, unsigned g, unsigned b, unsigned alpha, int srgb, int flags,
                                      unsigned char *out_8, unsigned short *out_565, int k) {
  if (out_565) {
    out_565[k] = aniso__pack565(aniso__code16(r, srgb, 31u), aniso__code16(g, srgb, 63u), aniso__code16(b, srgb, 31u),
                                flags);
    return;
  }
  r = aniso__code16(r, srgb, 255u);
  g = aniso__code16(g, srgb, 255u);
  b = aniso__code16(b, srgb, 255u);
  out_8 += 4 * k;
  out_8[0] = (unsigned char)r;
  out_8[1] = (unsigned char)g;
  out_8[2] = (unsigned char)b;
  out_8[3] = (unsigned char)aniso__linear_code16(alpha, 255u);
}

/* A packed level's texel k (aniso__texel_at's offsets) as 16-bit linear values, through its tables (whose values
   are integers, as aniso__texel_packed's). */
ANISO__INLINE void aniso__packed16(const aniso__level *L, size_t k, unsigned short x[4]) {
  if (L->rgb565) {
    unsigned v = ((const unsigned short *)L->packed)[k >> 2];
    x[0] = (unsigned short)L->decode[v >> 11], x[1] = (unsigned short)L->decode[32 + ((v >> 5) & 63u)];
    x[2] = (unsigned short)L->decode[v & 31u], x[3] = 65535u;
  } else {
    const unsigned char *q = (const unsigned char *)L->packed + k;
    x[0] = (unsigned short)L->decode[q[0]], x[1] = (unsigned short)L->decode[q[1]];
    x[2] = (unsigned short)L->decode[q[2]], x[3] = (unsigned short)(257u * q[3]);
  }
}

/* How the integer blends take a texture's texels: RGBA16's 16-bit values, or a linear packed level's codes. */
typedef enum aniso__blend_as { ANISO__BLEND_16, ANISO__BLEND_565, ANISO__BLEND_8 } aniso__blend_as;
ANISO__INLINE aniso__blend_as aniso__blend_as_of(const aniso_texture *t) {
  return t->storage == ANISO_STORAGE_RGBA16 ? ANISO__BLEND_16
         : t->storage == ANISO_STORAGE_RGB565 ? ANISO__BLEND_565
                                              : ANISO__BLEND_8;
}

/* RGBA16's alpha where every texel has the same (0 to 65535: the blends of any level give it exactly), else -1. */
ANISO__INLINE int aniso__alpha16_of(const aniso_texture *t) {
  return t->storage == ANISO_STORAGE_RGBA16 && t->least[3] == t->most[3] ? (int)t->least[3] : -1;
}

/* RGBA16's 16-bit values of bilinear at the taps at (weights a and b) into x, alpha16 aniso__alpha16_of's. */
ANISO__INLINE void aniso__blend16_at(const unsigned short *texels16, const size_t at[4], unsigned a, unsigned b,
                                     int alpha16, unsigned x[4]) {
  const unsigned short *q0 = texels16 + 4 * at[0], *q1 = texels16 + 4 * at[1], *q2 = texels16 + 4 * at[2];
  const unsigned short *q3 = texels16 + 4 * at[3];
  x[0] = aniso__blend16(q0[0], q1[0], q2[0], q3[0], a, b); /* written out: compilers at -O2 keep a loop */
  x[1] = aniso__blend16(q0[1], q1[1], q2[1], q3[1], a, b);
  x[2] = aniso__blend16(q0[2], q1[2], q2[2], q3[2], a, b);
  x[3] = alpha16 >= 0 ? (unsigned)alpha16 : aniso__blend16(q0[3], q1[3], q2[3], q3[3], a, b);
}

/* Whether a span into bytes or RGB565 reads the probe filters' probes in integers: RGBA16 or linear packed texels,
   both sides of level 0 (and so of every level) masks, within the fixed-point taps' reach (aniso__fixed_side_of's). */
ANISO__INLINE int aniso__probes_fixed(const aniso_texture *t, const aniso__params *p) {
  const int masks = aniso__lean_mask(t->level[0].w, p->wrap_u) | aniso__lean_mask(t->level[0].h, p->wrap_v);
  return (t->storage == ANISO_STORAGE_RGBA16 || (!t->srgb && t->level[0].packed)) && masks >= 0 &&
         masks < 1 << (32 - ANISO__SUBTEXEL_BITS);
}

/* A line's probes i = 1..n at (at0[0], at0[1]) + i (at0[2], at0[3]) (u w one, v h one) on level L (F: its masks;
   masks: aniso__near_taps', 1 or 2), each texel kind a loop (as, a constant in it): their 16-bit values' (RGBA16),
   else their codes' sum, weighted (weight NULL: weights of 1, summed in integers, the codes' in units of 2^(8 - 2B),
   B the sub-texel bits, so that 64 probes of 255 fit 32 bits). */
ANISO__INLINE aniso__v4 aniso__probe_sum_fixed(const aniso__level *L, const aniso__fixed_level *F, aniso__blend_as as,
                                               int alpha16, int n, const aniso__real at0[4], const float *weight,
                                               int masks) {
  aniso__v4 acc = aniso__v4_set1(0.0f);
  float value[4];
  unsigned whole[4] = {0u, 0u, 0u, 0u};
  aniso__real probe = 0; /* i, counted in floats: exact, and no conversion a probe */
  int i, k;
  for (i = 1; i <= n; i++) {
    size_t at[4];
    unsigned a, b, x[4];
    probe += 1;
    aniso__near_taps(F, at0[0] + probe * at0[2], at0[1] + probe * at0[3], masks, at, &a, &b);
    if (as == ANISO__BLEND_16) {
      aniso__blend16_at(L->texels16, at, a, b, alpha16, x);
    } else {
      aniso__sum_codes(L, as == ANISO__BLEND_565, at, a, b, x);
      if (as == ANISO__BLEND_565) x[3] = ANISO__SUBTEXEL_ONE * ANISO__SUBTEXEL_ONE; /* opaque: a whole code */
    }
    if (!weight) {
      ANISO__UNROLL4 for (k = 0; k < 4; k++) whole[k] += as == ANISO__BLEND_16 ? x[k] : x[k] >> 8;
      continue;
    }
    ANISO__UNROLL4 for (k = 0; k < 4; k++) value[k] = (float)x[k];
    acc = aniso__v4_madd(aniso__v4_load(value), aniso__v4_set1(weight[i - 1]), acc);
  }
  if (weight) return acc;
  ANISO__UNROLL4 for (k = 0; k < 4; k++) value[k] = (float)whole[k];
  return aniso__v4_load(value);
}

/* aniso__probe_sum_fixed with each kind of texels and weights a loop of its own (as, weight NULL and masks constants
   in it). */
ANISO__INLINE aniso__v4 aniso__probe_sums(const aniso__level *L, const aniso__fixed_level *F, aniso__blend_as as,
                                          int alpha16, int n, const aniso__real at0[4], const float *weight,
                                          int masks) {
  if (as == ANISO__BLEND_16)
    return weight ? aniso__probe_sum_fixed(L, F, ANISO__BLEND_16, alpha16, n, at0, weight, masks)
                  : aniso__probe_sum_fixed(L, F, ANISO__BLEND_16, alpha16, n, at0, NULL, masks);
  if (as == ANISO__BLEND_565)
    return weight ? aniso__probe_sum_fixed(L, F, ANISO__BLEND_565, -1, n, at0, weight, masks)
                  : aniso__probe_sum_fixed(L, F, ANISO__BLEND_565, -1, n, at0, NULL, masks);
  return weight ? aniso__probe_sum_fixed(L, F, ANISO__BLEND_8, -1, n, at0, weight, masks)
                : aniso__probe_sum_fixed(L, F, ANISO__BLEND_8, -1, n, at0, NULL, masks);
}

/* What one stored unit is of aniso__probe_sum_fixed's sums, weighted (0) or of weights of 1 (1), by aniso__blend_as:
   1 (16-bit values), or 65535 / (n 2^2B) of a code of n levels (the tables' values are the codes' in 16-bit units,
   rounded), 2^8 times that where summed in integers. */
#define ANISO__CODE_UNIT(n, shift)                                                                                   \
  (float)(ANISO__UNORM16 / ((n) * (double)(1u << (2 * ANISO__SUBTEXEL_BITS - (shift)))))
static const float aniso__probe_unit[2][3][4] = {
    {{1.0f, 1.0f, 1.0f, 1.0f},
     {ANISO__CODE_UNIT(31, 0), ANISO__CODE_UNIT(63, 0), ANISO__CODE_UNIT(31, 0), ANISO__CODE_UNIT(1, 0)},
     {ANISO__CODE_UNIT(255, 0), ANISO__CODE_UNIT(255, 0), ANISO__CODE_UNIT(255, 0), ANISO__CODE_UNIT(255, 0)}},
    {{1.0f, 1.0f, 1.0f, 1.0f},
     {ANISO__CODE_UNIT(31, 8), ANISO__CODE_UNIT(63, 8), ANISO__CODE_UNIT(31, 8), ANISO__CODE_UNIT(1, 8)},
     {ANISO__CODE_UNIT(255, 8), ANISO__CODE_UNIT(255, 8), ANISO__CODE_UNIT(255, 8), ANISO__CODE_UNIT(255, 8)}}};
#undef ANISO__CODE_UNIT

/* aniso__probes_fixed_of (declared with the probe filters), where aniso__probes_fixed: on each level each probe's
   taps by aniso__near_taps where the line lies within 2^9 texels of 0 on the finer level (u reduced to its period;
   the coarser lies within it), the levels' sides masks as level 0's; RGBA16's 16-bit values by aniso__blend16_at,
   a linear packed level's codes by aniso__sum_codes, each level's sum scaled once, by the unit and its share of the
   levels' blend, into one float sum (the last level of a full chain: its one texel). */
ANISO__PRIVATE int aniso__probes_fixed_of(const aniso_texture *t, const aniso__plan *pl, aniso__real u, aniso__real v,
                                          const float *weight, float scale, aniso__v4 *out) {
  const aniso__level *L = &t->level[pl->level];
  const aniso__real one = (aniso__real)ANISO__SUBTEXEL_ONE, reach = ANISO__R(510.0), fu = u - aniso__floor(u);
  const aniso__real fv = v - aniso__floor(v), step = 1 / (aniso__real)(pl->probes + 1);
  const aniso__blend_as as = aniso__blend_as_of(t);
  const int alpha16 = aniso__alpha16_of(t), n = pl->probes;
  const aniso__v4 unit = aniso__v4_mul(aniso__v4_load(aniso__probe_unit[!weight][as]), aniso__v4_set1(scale));
  aniso__v4 sum = aniso__v4_set1(0.0f);
  int m;
  if (!(ANISO__FABS(fu * (aniso__real)L->w) + ANISO__FABS(pl->mu * (aniso__real)L->w) < reach &&
        ANISO__FABS(fv * (aniso__real)L->h) + ANISO__FABS(pl->mv * (aniso__real)L->h) < reach))
    return 0; /* (and not NaN) */
  for (m = 0; m < 1 + (pl->frac > 0.0f); m++, L++) {
    const aniso__real ms = pl->mu * (aniso__real)L->w, mt = pl->mv * (aniso__real)L->h;
    const float share = pl->frac > 0.0f ? (m ? pl->frac : 1.0f - pl->frac) : 1.0f; /* the level's in the blend */
    aniso__real at0[4];
    aniso__fixed_level F;
    aniso__v4 level;
    if (L->w == 1 && L->h == 1) { /* the last level: its one texel, however long the line */
      sum = aniso__v4_madd(aniso__texel(L, 0, 0), aniso__v4_set1(share), sum);
      continue;
    }
    F.row = (size_t)L->w; /* what aniso__near_taps reads with masks */
    F.side[0].mask = L->w - 1;
    F.side[1].mask = L->h - 1;
    at0[0] = (fu * (aniso__real)L->w - ANISO__R(0.5) * ms) * one; /* probe i at (u w + (i / (n + 1) - 1/2) ms) one */
    at0[1] = (fv * (aniso__real)L->h - ANISO__R(0.5) * mt) * one;
    at0[2] = ms * one * step;
    at0[3] = mt * one * step;
    level = L->w <= 1024 && L->h <= 1024 ? aniso__probe_sums(L, &F, as, alpha16, n, at0, weight, 2)
                                         : aniso__probe_sums(L, &F, as, alpha16, n, at0, weight, 1);
    sum = aniso__v4_madd(level, aniso__v4_mul(unit, aniso__v4_set1(share)), sum);
  }
  *out = sum;
  return 1;
}

/* The output codes of r, a filter's value in 16-bit units (within 0 to 65535 but for rounding), each channel rounded
   to 16 bits and encoded as aniso__codes16_out's (srgb, flags), into pixel k of out_565 where not NULL, else of
   out_8. */
ANISO__INLINE void aniso__stored16_out(aniso__v4 r, int srgb, int flags, unsigned char *out_8,
                                       unsigned short *out_565, int k) {
  float x[4];
  unsigned c[4];
  int i;
  aniso__v4_store(x, r);
  ANISO__UNROLL4 for (i = 0; i < 4; i++) {
    int whole = (int)(x[i] + 0.5f); /* x >= 0 (|x| < 2^31): rounded half up */
    c[i] = whole < 0 ? 0u : whole > 65535 ? 65535u : (unsigned)whole;
  }
  aniso__codes16_out(c[0], c[1], c[2], c[3], srgb, flags, out_8, out_565, k);
}

/* BILINEAR's integer blend of the taps at (weights a and b) into pixel k's codes, the texels taken as as says: each
   channel's 16-bit values by aniso__blend16 (RGBA16; alpha16: aniso__alpha16_of's), else the codes'
   (aniso__sum_codes). */
ANISO__INLINE void aniso__blend_out(const aniso__level *L, aniso__blend_as as, int alpha16, const size_t at[4],
                                    unsigned a, unsigned b, int srgb, int flags, unsigned char *out_8,
                                    unsigned short *out_565, int k) {
  unsigned x[4];
  if (as != ANISO__BLEND_16) {
    aniso__sum_codes(L, as == ANISO__BLEND_565, at, a, b, x);
    aniso__sum_codes_out(x, as == ANISO__BLEND_565, flags, out_8, out_565, k);
    return;
  }
  aniso__blend16_at(L->texels16, at, a, b, alpha16, x);
  aniso__codes16_out(x[0], x[1], x[2], x[3], srgb, flags, out_8, out_565, k);
}

/* The taps of bilinear at (u, v) on level L, every wrap (a call: the wraps' code once). */
ANISO__PRIVATE void aniso__wrapped_taps(const aniso__level *L, const aniso__params *p, aniso__real u, aniso__real v,
                                        aniso__texel_quad *k) {
  aniso__bilinear_taps(L, p, aniso__texel_centre_inline(u, L->w, p->wrap_u, 1.0),
                       aniso__texel_centre_inline(v, L->h, p->wrap_v, 1.0), k);
}

/* The integer blends' taps of bilinear on level L at (u, v): the texel numbers at and the weights a and b of the
   second column and row in sub-texel units, in fixed point where fixed (aniso__fixed_level_of, F; masks:
   aniso__fixed_pair's, a constant where inlined), else from the float taps q (aniso__lean_taps, or every wrap's); 0
   where a tap lies beyond a border edge (q then holds the taps for the float blend). */
ANISO__INLINE int aniso__integer_taps(const aniso__level *L, const aniso__params *p, const aniso__fixed_level *F,
                                      int fixed, int masks, aniso__real u, aniso__real v, size_t at[4], unsigned *a,
                                      unsigned *b, aniso__texel_quad *q) {
  int i;
  if (fixed && aniso__fixed_taps(F, u, v, masks, at, a, b)) return 1;
  if (!aniso__lean_taps(L, F->side[0].mask, F->side[1].mask, u, v, q)) aniso__wrapped_taps(L, p, u, v, q);
  if (q->border) return 0;
  for (i = 0; i < 4; i++) at[i] = q->at[i] / 4;
  *a = aniso__subtexel(q->a);
  *b = aniso__subtexel(q->b);
  return 1;
}

/* Where the lean path's codes of a chunk go: bytes (RGBA8) or RGB565 values from the chunk's
   first pixel, with the span's flags and, for sRGB bytes, the texture's thresholds (NULL:
   linear bytes). */
typedef struct aniso__codes_out {
  unsigned char *rgba8;
  unsigned short *rgb565;
  int flags;
  const float *threshold;
} aniso__codes_out;

/* BILINEAR's part of aniso__lean_encoded, at the coordinates to of the pixels done: the
   integer blends (aniso__blend_out), the taps in fixed point where both sides are masks;
   where a tap lies beyond a border edge, blended in floats and encoded. A loop for each kind
   of texels (as, a constant in it). Out of line, so that NEAREST's loop keeps the registers
   of its own. */
ANISO__INLINE void aniso__bilinear_pixels(const aniso_texture *t, const aniso__params *p, const aniso__lean_at *to,
                                          aniso__pixels done, int n, const aniso__codes_out *out,
                                          aniso__blend_as as) {
  unsigned char *const out_8 = out->rgba8; /* (copied: the byte stores could alias out) */
  unsigned short *const out_565 = out->rgb565;
  const float *const threshold = out->threshold;
  const int flags = out->flags;
  const aniso__level *L = &t->level[0];
  aniso__fixed_level F;
  const int fixed = aniso__fixed_level_of(L, p, &F), alpha16 = aniso__alpha16_of(t);
  int k;
  for (k = 0; k < n; k++) {
    aniso__texel_quad q;
    size_t at[4];
    unsigned a, b;
    float c[4];
    if (!((done >> k) & 1u)) continue;
    if (aniso__integer_taps(L, p, &F, fixed, 0, to->u[k], to->v[k], at, &a, &b, &q)) {
      aniso__blend_out(L, as, alpha16, at, a, b, threshold != NULL, flags, out_8, out_565, k);
      continue;
    }
    aniso__store_linear(t, p, aniso__bilinear_value(L, &q), c);
    if (out_565) aniso__encode_rgb565(c, flags, out_565 + k);
    else aniso__encode_rgba8(c, threshold, out_8 + 4 * k);
  }
}
ANISO__OUT_OF_LINE void aniso__bilinear_encoded(const aniso_texture *t, const aniso__params *p,
                                                const aniso__lean_at *to, aniso__pixels done, int n,
                                                const aniso__codes_out *out) {
  const aniso__blend_as as = aniso__blend_as_of(t);
  if (as == ANISO__BLEND_16) aniso__bilinear_pixels(t, p, to, done, n, out, ANISO__BLEND_16);
  else if (as == ANISO__BLEND_565) aniso__bilinear_pixels(t, p, to, done, n, out, ANISO__BLEND_565);
  else aniso__bilinear_pixels(t, p, to, done, n, out, ANISO__BLEND_8);
}

/* NEAREST's part of aniso__lean_encoded where aniso__encodes16, at the coordinates to of the pixels done: each texel's
   16-bit values encoded in integers (aniso__codes16_out), a loop for each output kind (the kind a constant in it);
   the border colour in floats. Out of line, as aniso__bilinear_encoded. */
ANISO__INLINE void aniso__nearest16_out(const aniso_texture *t, const aniso__params *p, size_t at, int srgb,
                                        const aniso__codes_out *out, unsigned char *out_8, unsigned short *out_565,
                                        int k) {
  const unsigned short *q = t->level[0].texels16;
  unsigned short x[4];
  float c[4];
  if (at != ANISO__BORDER && q) {
    q += at;
    aniso__codes16_out(q[0], q[1], q[2], q[3], srgb, out->flags, out_8, out_565, k);
    return;
  }
  if (at != ANISO__BORDER) {
    aniso__packed16(&t->level[0], at, x);
    aniso__codes16_out(x[0], x[1], x[2], x[3], srgb, out->flags, out_8, out_565, k);
    return;
  }
  aniso__nearest_out(t, p, at, c);
  if (out_565) aniso__encode_rgb565(c, out->flags, out_565 + k);
  else aniso__encode_rgba8(c, out->threshold, out_8 + 4 * k);
}
ANISO__OUT_OF_LINE void aniso__nearest16_encoded(const aniso_texture *t, const aniso__params *p,
                                                 const aniso__lean_at *to, aniso__pixels done, int n,
                                                 const aniso__codes_out *out) {
  unsigned char *const out_8 = out->rgba8; /* (copied: the byte stores could alias out) */
  unsigned short *const out_565 = out->rgb565;
  const aniso__real *const u = to->u, *const v = to->v;
  const aniso__level *L = &t->level[0];
  int mask_w = aniso__lean_mask(L->w, p->wrap_u), mask_h = aniso__lean_mask(L->h, p->wrap_v), k;
  if (out_565 && out->threshold) {
    for (k = 0; k < n; k++)
      if ((done >> k) & 1u)
        aniso__nearest16_out(t, p, aniso__lean_nearest_at(L, p, mask_w, mask_h, u[k], v[k]), 1, out, NULL, out_565, k);
  } else if (out_565) {
    for (k = 0; k < n; k++)
      if ((done >> k) & 1u)
        aniso__nearest16_out(t, p, aniso__lean_nearest_at(L, p, mask_w, mask_h, u[k], v[k]), 0, out, NULL, out_565, k);
  } else if (out->threshold) {
    for (k = 0; k < n; k++)
      if ((done >> k) & 1u)
        aniso__nearest16_out(t, p, aniso__lean_nearest_at(L, p, mask_w, mask_h, u[k], v[k]), 1, out, out_8, NULL, k);
  } else {
    for (k = 0; k < n; k++)
      if ((done >> k) & 1u)
        aniso__nearest16_out(t, p, aniso__lean_nearest_at(L, p, mask_w, mask_h, u[k], v[k]), 0, out, out_8, NULL, k);
  }
}

/* The weight of TRILINEAR's second level in its integer blends (aniso__trilinear_weigh): frac in units of 2^-16,
   rounded. */
ANISO__INLINE unsigned aniso__level_weight(float frac) { return (unsigned)(frac * 65536.0f + 0.5f); }

/* Level L's RGBA16 values at the taps at (weights a and b of the second column and row in sub-texel units), weighed
   lw (units of 2^-16, at most 2^16), added to the sums of their first channels (3, or 4), in units of 2^-(2B + 16)
   of a value (B the sub-texel bits: below 2^56): exactly, each row's two taps in 2^-B (below 2^28), then times the
   rows' weights with lw in them (below 2^28). */
ANISO__INLINE void aniso__weigh16(const unsigned short *texels16, const size_t at[4], unsigned a, unsigned b,
                                  unsigned lw, int channels, uint64_t sum[4]) {
  const unsigned short *q0 = texels16 + 4 * at[0], *q1 = texels16 + 4 * at[1], *q2 = texels16 + 4 * at[2];
  const unsigned short *q3 = texels16 + 4 * at[3];
  const unsigned oa = ANISO__SUBTEXEL_ONE - a, b1 = b * lw, b0 = (lw << ANISO__SUBTEXEL_BITS) - b1;
  sum[0] += (uint64_t)(q0[0] * oa + q1[0] * a) * b0 + (uint64_t)(q2[0] * oa + q3[0] * a) * b1; /* written out, as */
  sum[1] += (uint64_t)(q0[1] * oa + q1[1] * a) * b0 + (uint64_t)(q2[1] * oa + q3[1] * a) * b1; /* aniso__blend16_at */
  sum[2] += (uint64_t)(q0[2] * oa + q1[2] * a) * b0 + (uint64_t)(q2[2] * oa + q3[2] * a) * b1;
  if (channels > 3) sum[3] += (uint64_t)(q0[3] * oa + q1[3] * a) * b0 + (uint64_t)(q2[3] * oa + q3[3] * a) * b1;
}

/* What TRILINEAR's integer blends keep from pixel to pixel: the aniso__fixed_level of the last pixel's two levels,
   and whether both find their taps in fixed point (the second where there is one). */
typedef struct aniso__level_pair {
  int at_level, fixed[2], both;
  aniso__fixed_level F[2];
} aniso__level_pair;
ANISO__INLINE void aniso__level_pair_start(aniso__level_pair *pair) {
  memset(pair, 0, sizeof *pair); /* set before their first use: gcc cannot see that */
  pair->at_level = -1;
}
/* pair at levels l and l + 1 of t. */
ANISO__INLINE void aniso__level_pair_at(const aniso_texture *t, const aniso__params *p, aniso__level_pair *pair,
                                        int l) {
  if (l == pair->at_level) return;
  pair->at_level = l;
  pair->fixed[0] = aniso__fixed_level_of(&t->level[l], p, &pair->F[0]);
  pair->fixed[1] = l + 1 < t->levels && aniso__fixed_level_of(&t->level[l + 1], p, &pair->F[1]);
  pair->both = pair->fixed[0] && (l + 1 >= t->levels || pair->fixed[1]);
}

/* TRILINEAR's integer blend, exactly: level L's taps at (weights a and b of the second column and row in sub-texel
   units) weighed lw (units of 2^-16), the texels taken as as says (channels: RGBA16's summed, 3 where alpha16, its
   aniso__alpha16_of, gives alpha): RGBA16's values into the sums (aniso__weigh16), or the codes' sums
   (aniso__sum_codes) of level l (first), or of level l + 1 blended with x, level l's, in 64 bits, the floor in the
   sums' units (so the codes' rounding is the exact sum's, aniso__code_of_sum). */
ANISO__INLINE void aniso__trilinear_weigh(const aniso__level *L, aniso__blend_as as, int alpha16, const size_t at[4],
                                          unsigned a, unsigned b, unsigned lw, int first, unsigned x[4],
                                          uint64_t sum[4]) {
  unsigned y[4];
  int c;
  if (as == ANISO__BLEND_16) {
    aniso__weigh16(L->texels16, at, a, b, lw, alpha16 >= 0 ? 3 : 4, sum);
    return;
  }
  aniso__sum_codes(L, as == ANISO__BLEND_565, at, a, b, first ? x : y);
  if (!first)
    ANISO__UNROLL4 for (c = 0; c < 4; c++) /* (RGB565's alpha 0) */
      x[c] = (unsigned)(((uint64_t)x[c] * (65536u - lw) + (uint64_t)y[c] * lw) >> 16);
}
/* The codes of TRILINEAR's blend (aniso__trilinear_weigh's x or sum) into pixel k: RGBA16's values rounded to 16
   bits, encoded as NEAREST's; the codes' sums as BILINEAR's. */
ANISO__INLINE void aniso__trilinear_codes(unsigned x[4], const uint64_t sum[4], aniso__blend_as as, int alpha16,
                                          int srgb, int flags, unsigned char *out_8, unsigned short *out_565, int k) {
  int c;
  if (as != ANISO__BLEND_16) {
    aniso__sum_codes_out(x, as == ANISO__BLEND_565, flags, out_8, out_565, k);
    return;
  }
  ANISO__UNROLL4 for (c = 0; c < 4; c++) x[c] = ((unsigned)(sum[c] >> 32) + 128u) >> 8; /* round(sum / 2^40) */
  aniso__codes16_out(x[0], x[1], x[2], alpha16 >= 0 ? (unsigned)alpha16 : x[3], srgb, flags, out_8, out_565, k);
}

/* The float path's TRILINEAR (aniso__lean_filter) of level l and, with weight frac, l + 1 at (u, v) encoded into
   pixel k of out_8 or out_565 (out's): where a tap lies beyond a border edge (a call: its code once). */
ANISO__OUT_OF_LINE void aniso__trilinear_float_out(const aniso_texture *t, const aniso__params *p, int l, float frac,
                                                   aniso__real u, aniso__real v, const aniso__codes_out *out,
                                                   unsigned char *out_8, unsigned short *out_565, int k) {
  aniso__lean_read read;
  float f[4];
  read.filter = ANISO_FILTER_TRILINEAR;
  read.mask_w = read.mask_h = -1;
  read.l = l;
  read.frac = frac;
  aniso__lean_filter(t, p, &read, u, v, f);
  if (out_565) aniso__encode_rgb565(f, out->flags, out_565 + k);
  else aniso__encode_rgba8(f, out->threshold, out_8 + 4 * k);
}

/* TRILINEAR of level l and, with weight frac (w: aniso__level_weight's), l + 1 at (u, v) into pixel k's codes
   (out's), the texels taken as as says: the taps in integers (aniso__integer_taps; masks: every level's sides are
   masks, aniso__fixed_pair's, a constant where inlined), blended by aniso__trilinear_weigh; where a tap lies beyond
   a border edge, the float path's value (aniso__lean_filter) encoded. */
ANISO__INLINE void aniso__trilinear_out(const aniso_texture *t, const aniso__params *p, aniso__level_pair *pair, int l,
                                        float frac, unsigned w, aniso__real u, aniso__real v, aniso__blend_as as,
                                        int masks, int alpha16, const aniso__codes_out *out, unsigned char *out_8,
                                        unsigned short *out_565, int k) {
  aniso__texel_quad q;
  uint64_t sum[4] = {0u, 0u, 0u, 0u};
  size_t at[4];
  unsigned a, b, x[4] = {0u, 0u, 0u, 0u}; /* (set where read: gcc cannot see that where as is not a constant) */
  aniso__level_pair_at(t, p, pair, l);
  if (!aniso__integer_taps(&t->level[l], p, &pair->F[0], pair->fixed[0], masks, u, v, at, &a, &b, &q)) {
    aniso__trilinear_float_out(t, p, l, frac, u, v, out, out_8, out_565, k);
    return;
  }
  aniso__trilinear_weigh(&t->level[l], as, alpha16, at, a, b, 65536u - w, 1, x, sum);
  if (frac > 0.0f) { /* the next level read where frac > 0 (w may round to 0) */
    if (!aniso__integer_taps(&t->level[l + 1], p, &pair->F[1], pair->fixed[1], masks, u, v, at, &a, &b, &q)) {
      aniso__trilinear_float_out(t, p, l, frac, u, v, out, out_8, out_565, k);
      return;
    }
    aniso__trilinear_weigh(&t->level[l + 1], as, alpha16, at, a, b, w, 0, x, sum);
  }
  aniso__trilinear_codes(x, sum, as, alpha16, out->threshold != NULL, out->flags, out_8, out_565, k);
}

/* TRILINEAR's pixels done of a chunk at the coordinates and levels to, into out (aniso__trilinear_encoded), the
   texels taken as as says (a constant where inlined). */
ANISO__INLINE void aniso__trilinear_pixels(const aniso_texture *t, const aniso__params *p, const aniso__lean_at *to,
                                           aniso__pixels done, int n, const aniso__codes_out *out, aniso__blend_as as) {
  unsigned char *const out_8 = out->rgba8; /* (copied: the byte stores could alias out) */
  unsigned short *const out_565 = out->rgb565;
  const aniso__real *const u = to->u, *const v = to->v;
  const int *const level = to->level;
  const float *const frac = to->frac;
  const int alpha16 = aniso__alpha16_of(t);
  int k;
  aniso__level_pair pair;
  aniso__level_pair_start(&pair);
  for (k = 0; k < n; k++)
    if ((done >> k) & 1u)
      aniso__trilinear_out(t, p, &pair, level[k], frac[k], aniso__level_weight(frac[k]), u[k], v[k], as, 0,
                           alpha16, out, out_8, out_565, k);
}

/* TRILINEAR straight to bytes or RGB565 where aniso__blends_codes (the scalar and float-only builds' spans without a
   huge border or a mag filter): the chunk's ellipses, the lean coordinates and levels, then each pixel's two levels
   in integers (aniso__trilinear_out, the levels' aniso__fixed_level found where a pixel's level changes); where a
   tap lies beyond a border edge, the float path's value (aniso__lean_filter) encoded. A loop for each kind of
   texels. */
ANISO__OUT_OF_LINE void aniso__trilinear_encoded(const aniso_texture *t, const aniso__params *p,
                                                 const aniso__coords *src, int n, const aniso__codes_out *out) {
  aniso__real u[ANISO__CHUNK], v[ANISO__CHUNK];
  float frac[ANISO__CHUNK];
  int level[ANISO__CHUNK];
  aniso_ellipse e[ANISO__CHUNK];
  aniso__lean_at to;
  aniso__pixels done;
  aniso__blend_as as;
  if (!ANISO__KEPT(ANISO_FILTER_TRILINEAR)) return; /* (its levels left unset: compiled out) */
  to.u = u;
  to.v = v;
  to.level = level;
  to.frac = frac;
  aniso__chunk_ellipses(src->cache, src->y, src->x, n, e);
  done = aniso__lean_coords(t, p, src, n, e, &to);
  as = aniso__blend_as_of(t);
  if (as == ANISO__BLEND_16) aniso__trilinear_pixels(t, p, &to, done, n, out, ANISO__BLEND_16);
  else if (as == ANISO__BLEND_565) aniso__trilinear_pixels(t, p, &to, done, n, out, ANISO__BLEND_565);
  else aniso__trilinear_pixels(t, p, &to, done, n, out, ANISO__BLEND_8);
}

/* Texel number at of a packed level's texels copied into pixel k of out_565 where not NULL, else of out_8. */
ANISO__INLINE void aniso__copy_texel(const void *packed, size_t at, unsigned char *out_8, unsigned short *out_565,
                                     int k) {
  if (out_565) out_565[k] = ((const unsigned short *)packed)[at];
  else memcpy(out_8 + 4 * k, (const unsigned char *)packed + 4 * at, 4);
}

#if defined(ANISO_FLOAT_ONLY_ACTIVE)
/* Whether a part of a group g of the quick walk, columns ft to ft + last, lies inside Dn's valid range (lo_in, hi_in:
   aniso__quick_range's) and under near texels out along both sides of w x h texels at its ends (so everywhere: u
   and Dn are monotonic there). */
ANISO__INLINE int aniso__quick_part(const aniso__uv_group *g, float ft, float last, float lo_in, float hi_in, float w,
                                    float h, float near) {
  float u0, v0, u1, v1, d0 = aniso__group_uv(g, ft, &u0, &v0), d1 = aniso__group_uv(g, ft + last, &u1, &v1);
  return d0 > lo_in && d0 < hi_in && d1 > lo_in && d1 < hi_in && fabsf(u0 * w) < near && fabsf(u1 * w) < near &&
         fabsf(v0 * h) < near && fabsf(v1 * h) < near;
}

/* floor(x) for x of one sign, in one rounding: trunc(x) where x >= 0 (m = 1, f = 0); where x < 0 (m = -c, f = -1,
   c = 1 - 2^-24), ~trunc(-c x), as ceil(y) - 1 = trunc(y c) for y > 0 (y c rounds to the float below y), so the
   floor -ceil(-x) (x not -0). aniso__quick_signs finds m and f. */
typedef struct aniso__signed_floor {
  float m[2];
  int f[2];
} aniso__signed_floor;
ANISO__INLINE int aniso__floor_signed(float x, float m, int f) { return (int)(x * m) ^ f; }
/* The texel number of the floors of u and v (aniso__floor_signed's, m_u and m_v q's terms) under the masks, the level
   mask_w + 1 texels wide: the xors after the masks, both in one (flip, aniso__signed_flip's: q's f under them). */
ANISO__INLINE size_t aniso__signed_flip(const aniso__signed_floor *q, int mask_w, int mask_h) {
  return (size_t)(q->f[1] & mask_h) * ((size_t)mask_w + 1u) + (size_t)(q->f[0] & mask_w);
}
ANISO__INLINE size_t aniso__signed_texel(float u, float v, float m_u, float m_v, int mask_w, int mask_h, size_t flip) {
  return ((size_t)((int)(v * m_v) & mask_h) * ((size_t)mask_w + 1u) + (size_t)((int)(u * m_u) & mask_w)) ^ flip;
}

/* The first pixel from column ft (of at most len, 1 to len - 1) where a numerator of a group of the quick walk,
   n0 + s ft (monotonic in the column, negative at ft where negative, not at the last), changes sign: from where the
   line crosses 0, a step or two to where the floats do. */
ANISO__INLINE int aniso__sign_change(float n0, float s, float ft, int len, int negative) {
  const float e = -(n0 + s * ft) / s; /* s is not 0: the numerator moves */
  int x = e >= 1.0f ? e <= (float)(len - 1) ? (int)e : len - 1 : 1; /* 1 to len - 1, not NaN */
  if ((n0 + s * (ft + (float)x) < 0.0f) == negative) /* on to the first of the other sign, at most len - 1 (should
                                                        a contracted product round otherwise than last's) */
    while (x < len - 1 && (n0 + s * (ft + (float)++x) < 0.0f) == negative) {}
  else
    while (x > 1 && (n0 + s * (ft + (float)(x - 1)) < 0.0f) != negative) x--;
  return x;
}
/* The pixels from column ft of a group g of the quick walk (at most len) over which both numerators (n0 + s ft, as
   aniso__group_uv's: monotonic in the column; last: theirs at the len-th pixel) keep their sign, and its
   aniso__signed_floor terms in *q; 0 where a negative numerator could give -0 for u (tiny: 2^-100 of the largest Dn
   there). */
ANISO__INLINE int aniso__quick_signs(const aniso__uv_group *g, float ft, int len, const float last[2], float tiny,
                                     aniso__signed_floor *q) {
  int c, run = len;
  for (c = 0; c < 2; c++) {
    const float first = g->n0[c] + g->s[c] * ft;
    const float at_last = run == len ? last[c] : g->n0[c] + g->s[c] * (ft + (float)(run - 1)); /* the run's last */
    if (first < 0.0f) {
      if (!(at_last < 0.0f)) run = aniso__sign_change(g->n0[c], g->s[c], ft, run, 1);
      if (!(-first > tiny && -(g->n0[c] + g->s[c] * (ft + (float)(run - 1))) > tiny)) return 0;
      q->m[c] = -0.99999994f;
      q->f[c] = -1;
    } else {
      if (at_last < 0.0f) run = aniso__sign_change(g->n0[c], g->s[c], ft, run, 0);
      q->m[c] = 1.0f;
      q->f[c] = 0;
    }
  }
  return run;
}

/* How aniso__quick_nearest writes a texel: copied (aniso__copies_texels), or its 16-bit values encoded
   (aniso__codes16_out) from RGBA16 (WIDE; WIDE_RGB into bytes where every texel has one alpha, aniso__alpha16_of:
   its code found once) or from a packed level through its tables (PACKED), or an RGB565 level's channels through a
   table of their output codes (CODES565: aniso__quick_to's). */
enum { ANISO__QUICK_COPY, ANISO__QUICK_WIDE, ANISO__QUICK_WIDE_RGB, ANISO__QUICK_PACKED, ANISO__QUICK_CODES565 };

/* What aniso__quick_nearest's loop writes: the texture's level 0 (copied, with the outputs, to the stack: the byte
   stores could alias the caller's), its sides in float and its masks (aniso__lean_mask's), the output's flags, the
   texels' one alpha (WIDE_RGB), the wraps and the output's pointers. */
typedef struct aniso__quick_to {
  aniso__level level;
  unsigned char code[96]; /* CODES565: each red or blue code's output code, then each green code's */
  float w, h;
  int mask_w, mask_h, flags, alpha16;
  aniso_wrap wrap_u, wrap_v;
  unsigned char *out_8;
  unsigned short *out_565;
} aniso__quick_to;

/* NEAREST of pixels k to end - 1 of a span in a group g of the quick walk (ft: pixel k's column in it) into to's
   codes: the coordinates, texel numbers and codes in one loop, with aniso__uv_chunk's values; by the masks where masks
   (g's numerators then times w and h, its signs q's: aniso__signed_texel; masks 2: both floors of non-negative
   values, q's terms then constants), aniso__masked_texel's texels, else
   aniso__nearest_index_near's (no border: the caller's test); masks, how, srgb and to_565 (the output: RGB565 or
   bytes) constants where inlined. The terms copied: the byte stores could alias them. */
ANISO__INLINE void aniso__quick_run(const aniso__quick_to *to, const aniso__uv_group *group,
                                    const aniso__signed_floor *q, float ft, int k, int end, int masks, int how,
                                    int srgb, int to_565) {
  unsigned char *const out_8 = to_565 ? NULL : to->out_8;
  unsigned short *const out_565 = to_565 ? to->out_565 : NULL;
  const aniso__uv_group g = *group;
  const aniso__level level = to->level;
  const unsigned char *const code = to->code;
  const int mask_w = to->mask_w, mask_h = to->mask_h, flags = to->flags;
  const unsigned alpha16 = (unsigned)to->alpha16;
  const float m_u = masks == 2 ? 1.0f : q->m[0], m_v = masks == 2 ? 1.0f : q->m[1];
  const size_t flip = masks == 2 ? 0u : aniso__signed_flip(q, mask_w, mask_h);
  const aniso_wrap wrap_u = to->wrap_u, wrap_v = to->wrap_v;
  if (to_565 ? !out_565 : !out_8) return; /* (never: the compiler then knows which output each store goes to) */
  for (; k < end; k++, ft += 1.0f) {
    float u, v;
    size_t at;
    unsigned short x[4];
    const unsigned short *c = x;
    aniso__group_uv(&g, ft, &u, &v);
    if (masks)
      at = aniso__signed_texel(u, v, m_u, m_v, mask_w, mask_h, flip);
    else
      at = (size_t)aniso__nearest_index_near(v, level.h, wrap_v) * (size_t)level.w +
           (size_t)aniso__nearest_index_near(u, level.w, wrap_u);
    if (how == ANISO__QUICK_COPY) {
      aniso__copy_texel(level.packed, at, out_8, out_565, k);
      continue;
    }
    if (how == ANISO__QUICK_CODES565) {
      const unsigned texel = ((const unsigned short *)level.packed)[at];
      const unsigned r = code[texel >> 11], gr = code[32 + ((texel >> 5) & 63u)], b = code[texel & 31u];
      if (to_565) {
        out_565[k] = aniso__pack565(r, gr, b, flags);
      } else {
        out_8[4 * k] = (unsigned char)r;
        out_8[4 * k + 1] = (unsigned char)gr;
        out_8[4 * k + 2] = (unsigned char)b;
        out_8[4 * k + 3] = 255u;
      }
      continue;
    }
    if (how == ANISO__QUICK_WIDE || how == ANISO__QUICK_WIDE_RGB) c = level.texels16 + 4 * at;
    else aniso__packed16(&level, 4 * at, x);
    aniso__codes16_out(c[0], c[1], c[2], how == ANISO__QUICK_WIDE_RGB ? alpha16 : c[3], srgb, flags, out_8, out_565, k);
  }
}
/* aniso__quick_run's loops out of line (their registers their own): the commonest ways of aniso__quick_nearest (way,
   its terms constants in each; by the masks, the runs of non-negative u and v apart), one loop for the others. */
#define ANISO__QUICK_SIGNED(how, srgb, to_565)                                           \
  if (positive) aniso__quick_run(to, g, q, ft, k, end, 2, how, srgb, to_565);           \
  else aniso__quick_run(to, g, q, ft, k, end, 1, how, srgb, to_565);                    \
  return
ANISO__OUT_OF_LINE void aniso__quick_runs(const aniso__quick_to *to, const aniso__uv_group *g,
                                          const aniso__signed_floor *q, float ft, int k, int end, int masks, int way,
                                          int how, int srgb, int to_565) {
  const int positive = !(q->f[0] | q->f[1]);
  if (masks) switch (way) {
    case 1: ANISO__QUICK_SIGNED(ANISO__QUICK_COPY, 0, 0);
    case 2: ANISO__QUICK_SIGNED(ANISO__QUICK_COPY, 0, 1);
    case 4: ANISO__QUICK_SIGNED(ANISO__QUICK_WIDE, 1, 0);
    case 6: ANISO__QUICK_SIGNED(ANISO__QUICK_WIDE, 1, 1);
    case 10: ANISO__QUICK_SIGNED(ANISO__QUICK_WIDE_RGB, 1, 0);
    case 7: aniso__quick_run(to, g, q, ft, k, end, 1, ANISO__QUICK_CODES565, srgb, 0); return;
    case 8: aniso__quick_run(to, g, q, ft, k, end, 1, ANISO__QUICK_CODES565, srgb, 1); return;
    default: aniso__quick_run(to, g, q, ft, k, end, 1, how, srgb, to_565); return;
    }
  switch (way) {
  case 3: aniso__quick_run(to, g, q, ft, k, end, 0, ANISO__QUICK_WIDE, 1, 0); return;
  case 5: aniso__quick_run(to, g, q, ft, k, end, 0, ANISO__QUICK_WIDE, 1, 1); return;
  case 9: aniso__quick_run(to, g, q, ft, k, end, 0, ANISO__QUICK_WIDE_RGB, 1, 0); return;
  case 7: aniso__quick_run(to, g, q, ft, k, end, 0, ANISO__QUICK_CODES565, srgb, 0); return;
  case 8: aniso__quick_run(to, g, q, ft, k, end, 0, ANISO__QUICK_CODES565, srgb, 1); return;
  default: aniso__quick_run(to, g, q, ft, k, end, 0, how, srgb, to_565); return;
  }
}
#undef ANISO__QUICK_SIGNED

/* NEAREST (aniso__lean_encoded's, with aniso__encodes16's codes) of n pixels of a span from src's into out, a part at
   a time while the part lies in a group of the quick walk, inside Dn's valid range and under 2^21 texels out at its
   ends (so everywhere: u and Dn are monotonic there), by aniso__quick_run, no chunk between: a loop of its own for
   the commonest ways (their terms constants in it), one for the others; by the masks a run of the numerators' signs
   at a time (aniso__quick_signs); an RGB565 level's output codes in a table first where 96 pixels or more are asked
   for. Returns the pixels it wrote, or went over where they have no coordinates (aniso__uv_unmapped). Out of line:
   its terms and table off the other filters' 4 KB of stack. */
ANISO__OUT_OF_LINE int aniso__quick_nearest(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                        int n, int mask_w, int mask_h, const aniso__codes_out *out) {
  const float near = 2097152.0f;
  const int srgb = out->threshold != NULL, to_565 = out->rgb565 != NULL, masks = (mask_w | mask_h) >= 0;
  const int alpha16 = aniso__alpha16_of(t);
  const int how = aniso__copies_texels(t, out->threshold, out->flags, to_565) ? ANISO__QUICK_COPY
                  : t->level[0].texels16 && alpha16 >= 0 && !to_565            ? ANISO__QUICK_WIDE_RGB
                  : t->level[0].texels16                                       ? ANISO__QUICK_WIDE
                  : t->level[0].rgb565 && n >= 96                              ? ANISO__QUICK_CODES565
                                                                               : ANISO__QUICK_PACKED;
  const int wide_srgb = (how == ANISO__QUICK_WIDE || how == ANISO__QUICK_WIDE_RGB) && srgb;
  const int way = how == ANISO__QUICK_COPY && masks ? 1 + to_565
                  : wide_srgb                       ? 3 + masks + 2 * to_565 + 6 * (how == ANISO__QUICK_WIDE_RGB)
                  : how == ANISO__QUICK_CODES565    ? 7 + to_565
                                                    : 0;
  aniso__quick_to to;
  aniso__signed_floor q = {{1.0f, 1.0f}, {0, 0}}; /* (set where used) */
  float lo_in, hi_in;
  int k = 0, t0, end, run;
  to.level = t->level[0];
  if (how == ANISO__QUICK_CODES565) /* the codes of aniso__packed16's values, as aniso__codes16_out's */
    for (k = 0; k < 96; k++)
      to.code[k] = (unsigned char)aniso__code16((unsigned short)to.level.decode[k], srgb,
                                                to_565 ? k < 32 ? 31u : 63u : 255u);
  k = 0;
  to.w = (float)to.level.w;
  to.h = (float)to.level.h;
  to.mask_w = mask_w;
  to.mask_h = mask_h;
  to.flags = out->flags;
  to.alpha16 = alpha16;
  to.wrap_u = p->wrap_u;
  to.wrap_v = p->wrap_v;
  to.out_8 = out->rgba8;
  to.out_565 = out->rgb565;
  aniso__quick_range(src->cache->live.valid_dm[0], src->cache->live.valid_dm[1], &lo_in, &hi_in);
  while (k < n) {
    aniso__uv_group g;
    float ft;
    if (!aniso__uv_part_of(src, p, k, n, &t0, &end)) { /* pixels without coordinates (beyond the horizon) skipped */
      if (!aniso__uv_unmapped(src, k, n, &end)) break;
      k = end;
      continue;
    }
    g = src->walk->group;
    ft = (float)t0;
    if (!aniso__quick_part(&g, ft, (float)(end - k - 1), lo_in, hi_in, to.w, to.h, near)) break;
    if (masks) { /* u w and v h straight from the group (by powers of two: the same values), a run of signs at a time */
      const float d_first = g.d0 + g.dd * ft, d_last = g.d0 + g.dd * (ft + (float)(end - k - 1));
      const float tiny = 7.8886091e-31f * (d_first > d_last ? d_first : d_last);
      const float at_end = ft + (float)(end - k - 1);
      float last[2];
      g.n0[0] *= to.w, g.s[0] *= to.w, g.n0[1] *= to.h, g.s[1] *= to.h;
      last[0] = g.n0[0] + g.s[0] * at_end;
      last[1] = g.n0[1] + g.s[1] * at_end;
      for (; k < end; k += run, ft += (float)run) {
        if (!(run = aniso__quick_signs(&g, ft, end - k, last, tiny, &q))) return k;
        aniso__quick_runs(&to, &g, &q, ft, k, k + run, 1, way, how, srgb, to_565);
      }
      continue;
    }
    aniso__quick_runs(&to, &g, &q, ft, k, end, 0, way, how, srgb, to_565);
    k = end;
  }
  return k;
}

/* BILINEAR's integer blends (aniso__bilinear_encoded's) of n pixels of a span from src's where level 0's taps are
   found in fixed point (F), as aniso__quick_nearest goes (a part of a group at a time, its ends under 2^9 texels out:
   aniso__round_small's range everywhere): the coordinates, taps, blend and codes in one loop, the texels taken as as
   says and masks (both sides masks) a constant in it. Where masks, the group's numerators scaled to the fixed
   point's units (by powers of two: u w one as aniso__fixed_taps finds it), else u and v times them, for
   aniso__near_taps. Returns the pixels it wrote. */
ANISO__INLINE int aniso__quick_bilinear_of(const aniso__level *L, const aniso__params *p, const aniso__coords *src,
                                           int n, const aniso__fixed_level *F, int masks, aniso__blend_as as,
                                           int alpha16, int to_565, const aniso__codes_out *out) {
  unsigned char *const out_8 = to_565 ? NULL : out->rgba8;
  unsigned short *const out_565 = to_565 ? out->rgb565 : NULL;
  const int srgb = out->threshold != NULL, flags = out->flags;
  const aniso__fixed_level f = *F; /* (copied, and the level: the stores could alias them) */
  const aniso__level level = *L;
  const float near = 512.0f * (float)ANISO__SUBTEXEL_ONE, w = masks ? 1.0f : f.w, h = masks ? 1.0f : f.h;
  float lo_in, hi_in;
  int k = 0, t, end;
  if (!(to_565 ? (void *)out_565 : (void *)out_8)) return 0; /* (never: the compiler's proof that it is not NULL) */
  aniso__quick_range(src->cache->live.valid_dm[0], src->cache->live.valid_dm[1], &lo_in, &hi_in);
  while (k < n && aniso__uv_part(src, p, k, n, &t, &end)) {
    aniso__uv_group g = src->walk->group;
    float ft = (float)t;
    if (masks) g.n0[0] *= f.w, g.s[0] *= f.w, g.n0[1] *= f.h, g.s[1] *= f.h;
    if (!aniso__quick_part(&g, ft, (float)(end - k - 1), lo_in, hi_in, w, h, near)) break;
    for (; k < end; k++, ft += 1.0f) {
      size_t at[4];
      unsigned a, b;
      float s, r;
      aniso__group_uv(&g, ft, &s, &r);
      if (!masks) s *= w, r *= h;
      aniso__near_taps(&f, s, r, masks, at, &a, &b);
      aniso__blend_out(&level, as, alpha16, at, a, b, srgb, flags, out_8, out_565, k);
    }
  }
  return k;
}
/* aniso__quick_bilinear's loops, a function for masks (1) and one for the other wraps (0), each with a loop for each
   kind of texels and output (in one function the masks' loops took more instructions a pixel on a Cortex-M4F). */
#define ANISO__QUICK_BILINEAR_OF(masks, to_565)                                                                     \
  (as == ANISO__BLEND_16    ? aniso__quick_bilinear_of(L, p, src, n, F, masks, ANISO__BLEND_16, alpha16, to_565, out)  \
   : as == ANISO__BLEND_565 ? aniso__quick_bilinear_of(L, p, src, n, F, masks, ANISO__BLEND_565, alpha16, to_565, out) \
                            : aniso__quick_bilinear_of(L, p, src, n, F, masks, ANISO__BLEND_8, alpha16, to_565, out))
#define ANISO__QUICK_BILINEAR_FOR(name, masks)                                                                         \
  ANISO__OUT_OF_LINE int name(const aniso__level *L, const aniso__params *p, const aniso__coords *src, int n,         \
                              const aniso__fixed_level *F, aniso__blend_as as, int alpha16,                         \
                              const aniso__codes_out *out) {                                                        \
    return out->rgb565 ? ANISO__QUICK_BILINEAR_OF(masks, 1) : ANISO__QUICK_BILINEAR_OF(masks, 0);                     \
  }
ANISO__QUICK_BILINEAR_FOR(aniso__quick_bilinear_masked, 1)
ANISO__QUICK_BILINEAR_FOR(aniso__quick_bilinear_wrapped, 0)
ANISO__OUT_OF_LINE int aniso__quick_bilinear(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                             int n, const aniso__codes_out *out) {
  const aniso__blend_as as = aniso__blend_as_of(t);
  const int alpha16 = aniso__alpha16_of(t);
  const aniso__level *L = &t->level[0];
  aniso__fixed_level F;
  if (!aniso__fixed_level_of(L, p, &F)) return 0;
  if ((F.side[0].mask | F.side[1].mask) < 0) return aniso__quick_bilinear_wrapped(L, p, src, n, &F, as, alpha16, out);
  return aniso__quick_bilinear_masked(L, p, src, n, &F, as, alpha16, out);
}
#undef ANISO__QUICK_BILINEAR_FOR
#undef ANISO__QUICK_BILINEAR_OF

/* The first level on which a part of a group g of the quick walk, columns ft to ft + last, lies under 2^9 texels
   out along both sides (aniso__near_taps' range: at its ends, so everywhere where Dn keeps its sign), level 0 w x h
   texels and the level l's sides at most 2^-l of them; levels where none (NaN too). */
ANISO__INLINE int aniso__near_level(const aniso__uv_group *g, float ft, float last, float w, float h, int levels) {
  float u0, v0, u1, v1, d0 = aniso__group_uv(g, ft, &u0, &v0), d1 = aniso__group_uv(g, ft + last, &u1, &v1), most;
  int l;
  u0 = fabsf(u0 * w), u1 = fabsf(u1 * w), v0 = fabsf(v0 * h), v1 = fabsf(v1 * h);
  most = u0 > u1 ? u0 : u1;
  most = most > v0 ? most : v0;
  most = most > v1 ? most : v1;
  for (l = 0; l < levels && !(most < 512.0f); l++) most *= 0.5f;
  return d0 > 0.0f && d1 > 0.0f ? l : levels;
}

/* The quick loops' TRILINEAR of a pixel whose taps they do not find near (aniso__trilinear_out, out of line: its
   code once), at level l and weight w (aniso__level_weight's units, so also the float path's frac). */
ANISO__OUT_OF_LINE void aniso__trilinear_far(const aniso_texture *t, const aniso__params *p, aniso__level_pair *pair,
                                             int l, unsigned w, float u, float v, aniso__blend_as as, int masks,
                                             int alpha16, const aniso__codes_out *out, int k) {
  const float frac = (float)w / 65536.0f;
  aniso__trilinear_out(t, p, pair, l, frac, w, u, v, as, masks, alpha16, out, out->rgba8, out->rgb565, k);
}

/* TRILINEAR's integer blends (aniso__trilinear_encoded's) of n pixels of a span from src's, a part of a group of the
   quick walk at a time while the group serves (every pixel there has coordinates): each pixel's coordinates, level
   and codes in one loop, the texels taken as as says (a constant in it). The level stepped along the row
   (aniso__row_major2, aniso__quick_level where the sampler's level of detail is plain) where the part's group serves
   (aniso__row_lod_serves: every pixel there has a footprint), else, and for a thin ellipse, from the pixel's
   ellipse (aniso__trilinear_level, judged by it as aniso__lean_coords does). Where the part lies under 2^9 texels
   out on the pixel's level (aniso__near_level) and both levels find their taps in fixed point, the taps by
   aniso__near_taps and the blend (aniso__trilinear_weigh) here; else by aniso__trilinear_far, the same values.
   Returns the pixels it went over. */
ANISO__INLINE int aniso__quick_trilinear_of(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                            int n, aniso__blend_as as, int masks, const aniso__codes_out *out) {
  unsigned char *const out_8 = out->rgba8;
  unsigned short *const out_565 = out->rgb565;
  const int alpha16 = aniso__alpha16_of(t), plain = aniso__lod_plain(t, p), last_level = t->levels - 1;
  const int srgb = out->threshold != NULL, flags = out->flags;
  const float w0 = (float)t->level[0].w, h0 = (float)t->level[0].h;
  aniso_ellipse e[ANISO__UV_GROUP];
  aniso__level_pair pair;
  aniso__row_lod lod;
  const int stepped = aniso__row_lod_start(src->cache, src->y, t, &lod);
  int k = 0, at, end;
  aniso__level_pair_start(&pair);
  while (k < n && aniso__uv_part(src, p, k, n, &at, &end)) {
    const aniso__uv_group g = src->walk->group;
    const float last = (float)(src->walk->group_len - 1);
    float ft = (float)at;
    const int rows =
        stepped && aniso__row_lod_serves(&lod, (float)src->walk->group_at, last, g.d0, g.d0 + g.dd * last);
    const int near_level = aniso__near_level(&g, ft, (float)(end - k - 1), w0, h0, t->levels);
    const int quick = rows && plain;
    int i, found = !rows; /* e[i] pixel k's ellipse from the pixel where found */
    if (!rows) aniso__chunk_ellipses(src->cache, src->y, src->x + k, end - k, e);
    for (i = 0; k < end; k++, i++, ft += 1.0f) {
      float u, v, frac, major2;
      unsigned w;
      int l;
      const float inv = 1.0f / aniso__group_uv(&g, ft, &u, &v);
      if (quick && aniso__row_major2(&lod, ft, inv, &major2)) {
        l = aniso__quick_level(major2, last_level, &w);
      } else if (rows && !plain && aniso__row_major2(&lod, ft, inv, &major2)) {
        l = aniso__pick_level_of(t, p, major2, 0, &frac);
        w = aniso__level_weight(frac);
      } else {
        if (!found) { /* the first thin one: the part's ellipses from it on, in one call */
          aniso__chunk_ellipses(src->cache, src->y, src->x + k, end - k, e + i);
          found = 1;
        }
        if (!(e[i].F > 0.0f) || (l = aniso__trilinear_level(t, p, u, v, &e[i], plain, &frac)) < 0) continue;
        w = aniso__level_weight(frac);
      }
      aniso__level_pair_at(t, p, &pair, l);
      if (l >= near_level && (masks || pair.both)) { /* (masks: every level's taps in fixed point) */
        uint64_t sum[4] = {0u, 0u, 0u, 0u};
        size_t taps[4];
        unsigned a, b, x[4];
        aniso__near_taps(&pair.F[0], u * pair.F[0].w, v * pair.F[0].h, masks, taps, &a, &b);
        aniso__trilinear_weigh(&t->level[l], as, alpha16, taps, a, b, 65536u - w, 1, x, sum);
        if (w) {
          aniso__near_taps(&pair.F[1], u * pair.F[1].w, v * pair.F[1].h, masks, taps, &a, &b);
          aniso__trilinear_weigh(&t->level[l + 1], as, alpha16, taps, a, b, w, 0, x, sum);
        }
        aniso__trilinear_codes(x, sum, as, alpha16, srgb, flags, out_8, out_565, k);
      } else {
        aniso__trilinear_far(t, p, &pair, l, w, u, v, as, masks, alpha16, out, k);
      }
    }
  }
  return k;
}
/* aniso__quick_trilinear's loops, a function where every level's sides are masks (masks 1) and one for the others,
   each with a loop for each kind of texels. */
#define ANISO__QUICK_TRILINEAR_FOR(name, masks)                                                                       \
  ANISO__OUT_OF_LINE int name(const aniso_texture *t, const aniso__params *p, const aniso__coords *src, int n,       \
                              aniso__blend_as as, const aniso__codes_out *out) {                                    \
    return as == ANISO__BLEND_16    ? aniso__quick_trilinear_of(t, p, src, n, ANISO__BLEND_16, masks, out)           \
           : as == ANISO__BLEND_565 ? aniso__quick_trilinear_of(t, p, src, n, ANISO__BLEND_565, masks, out)          \
                                    : aniso__quick_trilinear_of(t, p, src, n, ANISO__BLEND_8, masks, out);           \
  }
ANISO__QUICK_TRILINEAR_FOR(aniso__quick_trilinear_masked, 1)
ANISO__QUICK_TRILINEAR_FOR(aniso__quick_trilinear_wrapped, 0)
#undef ANISO__QUICK_TRILINEAR_FOR
ANISO__OUT_OF_LINE int aniso__quick_trilinear(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                              int n, const aniso__codes_out *out) {
  const aniso__blend_as as = aniso__blend_as_of(t);
  int l, masks = 1;
  if (!ANISO__KEPT(ANISO_FILTER_TRILINEAR)) return 0;
  for (l = 0; l < t->levels; l++) { /* aniso__fixed_level_of's masks on every level */
    const int mask_w = aniso__lean_mask(t->level[l].w, p->wrap_u), mask_h = aniso__lean_mask(t->level[l].h, p->wrap_v);
    masks &= (mask_w | mask_h) >= 0 && (mask_w | mask_h) < 1 << (32 - ANISO__SUBTEXEL_BITS);
  }
  return masks ? aniso__quick_trilinear_masked(t, p, src, n, as, out)
               : aniso__quick_trilinear_wrapped(t, p, src, n, as, out);
}

/* The quick loops of a span's n pixels from src's, NEAREST's (aniso__quick_nearest; mask_w and mask_h: level 0's
   masks, or -1), BILINEAR's or TRILINEAR's blends (where aniso__blends_codes; out of line, its registers its
   own): the pixels written or gone over. */
ANISO__OUT_OF_LINE int aniso__quick_span(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                         int n, int mask_w, int mask_h, const aniso__codes_out *out) {
  if (p->filter == ANISO_FILTER_NEAREST) return aniso__quick_nearest(t, p, src, n, mask_w, mask_h, out);
  if (p->filter == ANISO_FILTER_TRILINEAR) return aniso__quick_trilinear(t, p, src, n, out);
  return aniso__quick_bilinear(t, p, src, n, out);
}
#endif

/* NEAREST and BILINEAR straight to bytes or RGB565 (the scalar and float-only builds' spans
   without a mag filter or a huge border; BILINEAR where aniso__blends_codes), with no chunk
   of floats between: NEAREST encodes each texel as it is read, or copies it where
   aniso__copies_texels (the same values as through the floats); BILINEAR through
   aniso__bilinear_encoded. */
#if defined(ANISO_FLOAT_ONLY_ACTIVE) /* out of line there: its arrays off the other filters' 4 KB of stack */
#define ANISO__LEAN_ENCODED ANISO__OUT_OF_LINE
#else
#define ANISO__LEAN_ENCODED ANISO__PRIVATE
#endif
ANISO__LEAN_ENCODED void aniso__lean_encoded(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                             int n, const aniso__codes_out *out) {
  unsigned char *const out_8 = out->rgba8; /* (copied: the byte stores could alias out) */
  unsigned short *const out_565 = out->rgb565;
  const float *const threshold = out->threshold;
  const int flags = out->flags;
  aniso__real u[ANISO__CHUNK], v[ANISO__CHUNK];
  const aniso__level *L = &t->level[0];
  int mask_w = aniso__lean_mask(L->w, p->wrap_u), mask_h = aniso__lean_mask(L->h, p->wrap_v), k;
  int copy = aniso__copies_texels(t, threshold, flags, out_565 != NULL), masks = (mask_w | mask_h) >= 0;
  const aniso__real w = (aniso__real)L->w, h = (aniso__real)L->h;
  aniso__lean_at to;
  aniso__pixels done;
  to.u = u;
  to.v = v;
  to.level = NULL;
  to.frac = NULL;
  done = aniso__lean_coords(t, p, src, n, NULL, &to);
  if (p->filter == ANISO_FILTER_BILINEAR) {
    aniso__bilinear_encoded(t, p, &to, done, n, out);
    return;
  }
  if (!copy && aniso__encodes16(t, threshold)) {
    aniso__nearest16_encoded(t, p, &to, done, n, out);
    return;
  }
  k = 0;
  if (copy && masks) /* copies by the masks: no call in the loop */
    for (; k < n; k++) {
      size_t at;
      if (!((done >> k) & 1u)) continue;
      if (!aniso__masked_texel(u[k], v[k], w, h, mask_w, mask_h, &at)) break; /* far out: the loop below */
      aniso__copy_texel(L->packed, at, out_8, out_565, k);
    }
  for (; k < n; k++) {
    size_t at;
    float c[4];
    if (!((done >> k) & 1u)) continue;
    if (masks && aniso__masked_texel(u[k], v[k], w, h, mask_w, mask_h, &at)) /* aniso__lean_nearest_at, */
      at *= 4;                                                                 /* the level's terms in registers */
    else
      at = aniso__nearest_at(L, p, u[k], v[k]);
    if (copy && at != ANISO__BORDER) {
      aniso__copy_texel(L->packed, at >> 2, out_8, out_565, k);
      continue;
    }
    aniso__nearest_out(t, p, at, c);
    if (out_565) aniso__encode_rgb565(c, flags, out_565 + k);
    else aniso__encode_rgba8(c, threshold, out_8 + 4 * k);
  }
}
#endif

/* ---- spans ----------------------------------------------------------------------------------- */

#if defined(ANISO__SIMD)
/* aniso__filter_chunk in SIMD builds, two ways, each out of line with its own arrays, so
   that the plans of the filters after TRILINEAR (10 KB of stack) are never under NEAREST
   to TRILINEAR's chunk code: NEAREST to TRILINEAR straight from the footprints, */
ANISO__OUT_OF_LINE aniso__pixels aniso__isotropic_filter(const aniso_texture *t, const aniso__params *p,
                                                         const aniso__coords *src, int n, const aniso_ellipse *e,
                                                         float *out) {
  aniso__chunk_arrays B;
  aniso_ellipse own[ANISO__CHUNK];
  if (!aniso__footprints_simd(src, t, n, e, p->filter, &B)) { /* lean, a pixel outside the valid range */
    aniso__chunk_ellipses(src->cache, src->y, src->x, n, own);
    aniso__footprints_simd(src, t, n, own, p->filter, &B);
  }
  if (!B.done) return 0u;
  if (p->filter == ANISO_FILTER_TRILINEAR && ANISO__KEPT(ANISO_FILTER_TRILINEAR) && aniso__trilinear_in_float(t))
    aniso__trilinear_chunk(t, p, &B, n, out);
  else aniso__isotropic_chunk(t, p, &B, n, out);
  return (aniso__pixels)B.done;
}

/* the later filters through the plans of every pixel, their levels picked together,
   then the texel reads. */
ANISO__OUT_OF_LINE aniso__pixels aniso__planned_filter(const aniso_texture *t, const aniso__params *p,
                                                       const aniso__coords *src, int n, const aniso_ellipse *e,
                                                       float *out) {
  aniso__chunk_arrays B;
  aniso__plan plan[ANISO__CHUNK];
  aniso__probe_lines line;
  double *radius2 = B.radius2;
  float frac[ANISO__CHUNK_VF];
  int level[ANISO__CHUNK], pad = (n + ANISO__VD - 1) / ANISO__VD * ANISO__VD, k;
  aniso__pixels done;
  aniso__footprints_simd(src, t, n, e, p->filter, &B);
  done = B.done;
  if (!done) return 0u;
  if (p->filter == ANISO_FILTER_EWA && ANISO__KEPT(ANISO_FILTER_EWA)) {
    memset(radius2, 0, sizeof B.radius2); /* the pixels without a footprint pick level 0 */
    aniso__plan_ewa_simd(p, &B, pad, plan, radius2);
  } else {
    aniso__plan_probes_simd(t, p, &B, pad, &line, radius2);
  }
  aniso__pick_levels(t, p, radius2, pad, level, frac);
  for (k = pad; k < ANISO__CHUNK_VF; k++) { /* the lanes past the chunk that the probes' groups load */
    frac[k] = 0.0f;
    B.u[k] = B.v[k] = 0.0;
  }
  if (p->filter != ANISO_FILTER_EWA || !ANISO__KEPT(ANISO_FILTER_EWA)) { /* ANISOTROPIC, EWA_FAST: EWA below */
    aniso__probe_plans plans;
    aniso__pixels left;
    plans.line = &line;
    plans.level = level;
    plans.frac = frac;
    plans.u = B.u;
    plans.v = B.v;
    plans.done = done;
    left = aniso__probe_chunk(t, p, &plans, n, plan, out);
    for (k = 0; k < n; k++)
      if ((left >> k) & 1u) aniso__filter(t, p, &plan[k], B.u[k], B.v[k], out + 4 * k);
    return done;
  }
  aniso__plan_ewa_shapes_simd(t, p, level, frac, pad, done, plan);
  for (k = 0; k < n; k += ANISO__PREFETCH_BLOCK) { /* a block's frames, its texels asked for, then its walks */
    aniso__ewa_frame frame[ANISO__PREFETCH_BLOCK];
    int m = n - k < ANISO__PREFETCH_BLOCK ? n - k : ANISO__PREFETCH_BLOCK, found = 0, j;
    for (j = 0; j < m; j += ANISO__VD)
      found |= aniso__ewa_frames_simd(t, p, plan + k + j, B.u + k + j, B.v + k + j,
                                      (int)((done >> (k + j)) & ((1u << ANISO__VD) - 1)), frame + j)
               << j;
    aniso__ewa_prefetch(t, plan + k, frame, found, m);
#if defined(ANISO__EWA_LISTS)
    aniso__ewa_block(t, p, plan + k, frame, (int)((done >> k) & ((1u << m) - 1)), found, B.u + k, B.v + k, m,
                     out + 4 * k);
#else
    for (j = 0; j < m; j++)
      if ((done >> (k + j)) & 1u)
        aniso__store_linear(t, p,
                            aniso__filter_ewa(t, p, &plan[k + j], (found >> j) & 1 ? &frame[j] : NULL, B.u[k + j],
                                              B.v[k + j]),
                            out + 4 * (k + j));
#endif
  }
  return (aniso__pixels)done;
}
#endif

/* n <= ANISO__CHUNK pixels with ellipses e and coordinates from src: the ones with a
   footprint written to out; returns which, bit k for pixel k. In passes over the chunk (the
   coordinates and footprints of all its pixels, then the filtering), not pixel by
   pixel: each pass is a short loop of independent iterations whose divisions and
   square roots overlap, where one pixel's whole chain was too long for the processor
   to overlap two pixels. */
#if defined(ANISO__SIMD)
ANISO__PRIVATE aniso__pixels aniso__filter_chunk(const aniso_texture *t, const aniso__params *p,
                                                 const aniso__coords *src, int n, const aniso_ellipse *e, float *out) {
  int k;
  for (k = 0; e && k < n && !(e[k].F > 0.0f); k++) {}
  if (k == n) return 0u; /* no ellipse (a chunk of sky): no footprint either */
  return p->filter <= ANISO_FILTER_TRILINEAR || !ANISO__KEPT_AFTER(ANISO_FILTER_TRILINEAR)
             ? aniso__isotropic_filter(t, p, src, n, e, out)
             : aniso__planned_filter(t, p, src, n, e, out);
}
#else
/* The scalar chunk's pixels after TRILINEAR up to their filter: their coordinates u and v and plans; returns the
   pixels with a footprint, bit k for pixel k. */
ANISO__INLINE aniso__pixels aniso__plan_chunk(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                              int n, const aniso_ellipse *e, aniso__real *u, aniso__real *v,
                                              aniso__plan *plan) {
  const int plan_as_found = ANISO__FLOAT_ONLY_OR(1, 0); /* a chunk's footprints are 512 bytes of a 4 KB stack there */
  aniso__pixels done = 0u;
  aniso__footprint fp[ANISO__FLOAT_ONLY_OR(1, ANISO__CHUNK)];
  aniso__real dn;
  int k;
  for (k = 0; k < n; k++) {
    int mapped = (!src->map || e[k].F > 0.0f) && aniso__uv_walk_at(src, p, k, &u[k], &v[k], &dn);
    done |= (aniso__pixels)mapped << k;
  }
  /* the footprints of every pixel, then their plans (float-only builds: each footprint's
     plan as it is found), then the texel reads: the divisions of a pass overlap */
  for (k = 0; k < n; k++) {
    aniso__footprint *f = &fp[ANISO__FLOAT_ONLY_OR(0, k)];
    if (!((done >> k) & 1u)) continue;
    if (!aniso__prepare(t, p, u[k], v[k], e + k, f))
      done &= ~((aniso__pixels)1 << k);
    else if (plan_as_found)
      aniso__plan_of(t, p, f, &plan[k]);
  }
  for (k = 0; !plan_as_found && k < n; k++)
    if ((done >> k) & 1u) aniso__plan_of(t, p, &fp[k], &plan[k]);
  return done;
}

ANISO__PRIVATE aniso__pixels aniso__filter_chunk(const aniso_texture *t, const aniso__params *p,
                                                 const aniso__coords *src, int n, const aniso_ellipse *e, float *out) {
  aniso__plan plan[ANISO__CHUNK];
  aniso__real u[ANISO__CHUNK], v[ANISO__CHUNK];
  aniso__pixels done;
  int k;
  if (p->filter <= ANISO_FILTER_TRILINEAR || !ANISO__KEPT_AFTER(ANISO_FILTER_TRILINEAR))
    return aniso__lean_chunk(t, p, src, n, e, out);
  done = aniso__plan_chunk(t, p, src, n, e, u, v, plan);
  for (k = 0; k < n; k++)
    if ((done >> k) & 1u) aniso__filter(t, p, &plan[k], u[k], v[k], out + 4 * k);
  return done;
}

/* ANISOTROPIC and EWA_FAST straight to bytes or RGB565 where p->integer_reads (the scalar and float-only builds'
   spans without a huge border or a mag filter): the chunk's ellipses and plans, then each pixel's probes in
   integers (aniso__probes_fixed_of) rounded to 16 bits and encoded as NEAREST's; the pixels those do not serve
   (one trilinear probe, a line far from 0) through the float filter, encoded. */
ANISO__OUT_OF_LINE void aniso__probes_encoded_of(const aniso_texture *t, const aniso__params *p,
                                                 const aniso__coords *src, int n, const aniso_ellipse *e,
                                                 const aniso__codes_out *out) {
  unsigned char *const out_8 = out->rgba8; /* (copied: the byte stores could alias out) */
  unsigned short *const out_565 = out->rgb565;
  const int srgb = out->threshold != NULL, fast = p->filter == ANISO_FILTER_EWA_FAST;
  aniso__plan plan[ANISO__CHUNK];
  aniso__real u[ANISO__CHUNK], v[ANISO__CHUNK];
  aniso__pixels done;
  int k;
  done = aniso__plan_chunk(t, p, src, n, e, u, v, plan);
  for (k = 0; k < n; k++) {
    const aniso__plan *pl = &plan[k];
    float weight[ANISO_MAX_ANISOTROPY], c[4];
    aniso__v4 r;
    if (!((done >> k) & 1u)) continue;
    if (pl->probes > 0 &&
        aniso__probes_fixed_of(t, pl, u[k], v[k], fast ? weight : NULL,
                               fast ? aniso__ewa_fast_weights(pl, weight) : 1.0f / (float)pl->probes, &r)) {
      aniso__stored16_out(r, srgb, out->flags, out_8, out_565, k);
      continue;
    }
    aniso__filter(t, p, pl, u[k], v[k], c);
    if (out_565) aniso__encode_rgb565(c, out->flags, out_565 + k);
    else aniso__encode_rgba8(c, out->threshold, out_8 + 4 * k);
  }
}
/* The chunk's ellipses beside, not under, the plans' frame (a double cache's span calls are deep). */
ANISO__OUT_OF_LINE void aniso__probes_encoded(const aniso_texture *t, const aniso__params *p,
                                              const aniso__coords *src, int n, const aniso__codes_out *out) {
  aniso_ellipse e[ANISO__CHUNK];
  aniso__chunk_ellipses(src->cache, src->y, src->x, n, e);
  aniso__probes_encoded_of(t, p, src, n, e, out);
}
#endif

/* aniso__filter_chunk with the sampler's mag filter, which the callers take once a
   chunk where there is one (nothing per pixel without): the magnified pixels through
   the chunk code as the mag filter, the others as the filter, each pass with the
   other's ellipses made invalid (F = 0: no footprint, nothing written), so that each
   pixel's value is that filter's own, bit for bit. The test is scalar, per pixel; the
   stack grows by a chunk of ellipses and the params (about 400 bytes in float-only
   builds), not by a second chunk's frame. */
ANISO__PRIVATE aniso__pixels aniso__mag_chunk(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                              int n, const aniso_ellipse *e, float *out) {
  aniso_ellipse part[ANISO__CHUNK];
  aniso__params q = *p;
  aniso__pixels mag = 0u, done;
  int k;
  for (k = 0; k < n; k++)
    if (aniso__magnified(t, p, (aniso__real)e[k].A, (aniso__real)e[k].B, (aniso__real)e[k].C, (aniso__real)e[k].F))
      mag |= (aniso__pixels)1 << k;
  q.mag = q.filter; /* none: each pass is one filter */
  if (mag == 0u) return aniso__filter_chunk(t, &q, src, n, e, out);
  for (k = 0; k < n; k++) {
    part[k] = e[k];
    if ((mag >> k) & 1u) part[k].F = 0.0f;
  }
  done = mag == (((aniso__pixels)2 << (n - 1)) - 1u) ? 0u : aniso__filter_chunk(t, &q, src, n, part, out);
  for (k = 0; k < n; k++) {
    part[k] = e[k];
    if (!((mag >> k) & 1u)) part[k].F = 0.0f;
  }
  q.filter = q.mag = p->mag;
  return done | aniso__filter_chunk(t, &q, src, n, part, out);
}

/* Every chunk of pixels: the filter, or with a mag filter aniso__mag_chunk; then the
   channels of a huge border mapped back (a pass of their own, off the pixels' path). */
ANISO__PRIVATE aniso__pixels aniso__chunk(const aniso_texture *t, const aniso__params *p, const aniso__coords *src,
                                          int n, const aniso_ellipse *e, float *out) {
  aniso__pixels done =
      p->mag != p->filter ? aniso__mag_chunk(t, p, src, n, e, out) : aniso__filter_chunk(t, p, src, n, e, out);
  int k;
  if (p->huge_border)
    for (k = 0; k < n; k++)
      if ((done >> k) & 1u) aniso__huge_border_linear(t, p, out + 4 * k);
  return done;
}

/* n <= ANISO__CHUNK pixels of a span's row from src->x, inside the cache: their ellipses
   from the cache (none on the lean path), then aniso__chunk's bits. */
ANISO__PRIVATE aniso__pixels aniso__shade_chunk(const aniso_texture *t, const aniso__params *p,
                                                const aniso__coords *src, int n, float *out) {
  aniso_ellipse e[ANISO__CHUNK];
  if (p->filter <= ANISO_FILTER_BILINEAR && p->mag == p->filter)
    return aniso__chunk(t, p, src, n, NULL, out); /* lean */
  aniso__chunk_ellipses(src->cache, src->y, src->x, n, e);
  return aniso__chunk(t, p, src, n, e, out);
}

/* A chunk's floats out as bytes or RGB565 values from out[at], a group at a time: a group
   straight out where all its pixels are done, else through part, then only the pixels done. */
#define ANISO__ENCODE_CHUNK ((ANISO__CHUNK + ANISO__ENCODE_GROUP - 1) / ANISO__ENCODE_GROUP * ANISO__ENCODE_GROUP)
ANISO__INLINE void aniso__encode_chunk(const float *rgba, aniso__pixels done, int n, const float *threshold,
                                       const aniso__span_out *out, size_t at) {
  unsigned char *const out_8 = out->rgba8;
  unsigned short *const out_565 = out->rgb565;
  const aniso__pixels group = ((aniso__pixels)2 << (ANISO__ENCODE_GROUP - 1)) - 1u; /* a group's bits */
#if ANISO__ENCODE_GROUP > 1
  unsigned short part[2 * ANISO__ENCODE_GROUP];   /* a group's values where only some pixels are written */
  const size_t size = out_565 ? sizeof *out_565 : 4; /* bytes a pixel out */
  int i;
#endif
  int k;
  done &= ((aniso__pixels)2 << (n - 1)) - 1u; /* pixels of the chunk only: a group's bits all set, it is whole */
  for (k = 0; k < n; k += ANISO__ENCODE_GROUP, at += ANISO__ENCODE_GROUP) {
    aniso__pixels mine = (done >> k) & group;
    if (!mine) continue;
#if ANISO__ENCODE_GROUP > 1
    if (mine != group) {
      if (out_565)
        aniso__encode_rgb565(rgba + 4 * k, out->flags, part);
      else
        aniso__encode_rgba8(rgba + 4 * k, threshold, (unsigned char *)part);
      for (i = 0; i < ANISO__ENCODE_GROUP; i++)
        if ((mine >> i) & 1u)
          memcpy(out_565 ? (unsigned char *)(out_565 + at + (size_t)i) : out_8 + 4 * (at + (size_t)i),
                 (unsigned char *)part + size * (size_t)i, size);
      continue;
    }
#endif
    if (out_565)
      aniso__encode_rgb565(rgba + 4 * k, out->flags, out_565 + at);
    else
      aniso__encode_rgba8(rgba + 4 * k, threshold, out_8 + 4 * at);
  }
}

/* Every span function: the part of the row inside the cache, a chunk at a time, into
   floats (straight into out->f), or bytes or RGB565 values through a float chunk on the
   stack. Pixels without a footprint keep the caller's values. */
ANISO__PRIVATE void aniso__shade_span(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s, int y,
                                      int x0, int count, const aniso__span_out *out) {
#if ANISO__ENCODE_GROUP > 1
  float rgba[ANISO__ENCODE_CHUNK * 4] = {0.0f}; /* all set: the lanes read whole groups */
#else
  float rgba[ANISO__ENCODE_CHUNK * 4]; /* read where written */
#endif
  const float *threshold = out->flags & ANISO_RGB565_SRGB ? t->srgb_threshold : NULL;
  long long in0 = 0, in1 = 0, x;
  int n;
  aniso__params p;
  aniso__coords src;
  aniso__uv_walk walk;
#if defined(ANISO_FLOAT_ONLY_ACTIVE) && ANISO__ENCODE_GROUP == 1
  int mask_w, mask_h, quick; /* NEAREST, BILINEAR (wraps but border), TRILINEAR: aniso__quick_span */
#endif
  if (!aniso__clip_span(c, y, x0, count, &in0, &in1)) return;
  aniso__params_from(t, s, &p);
#if ANISO__ENCODE_GROUP == 1
  p.integer_reads = (ANISO__KEPT(ANISO_FILTER_ANISOTROPIC) || ANISO__KEPT(ANISO_FILTER_EWA_FAST)) && !out->f &&
                    (p.filter == ANISO_FILTER_ANISOTROPIC || p.filter == ANISO_FILTER_EWA_FAST) &&
                    aniso__probes_fixed(t, &p);
#endif
#if defined(ANISO_FLOAT_ONLY_ACTIVE) && ANISO__ENCODE_GROUP == 1
  mask_w = aniso__lean_mask(t->level[0].w, p.wrap_u);
  mask_h = aniso__lean_mask(t->level[0].h, p.wrap_v);
  quick = p.filter == ANISO_FILTER_TRILINEAR ||
          (p.wrap_u != ANISO_WRAP_BORDER && p.wrap_v != ANISO_WRAP_BORDER &&
           (p.filter == ANISO_FILTER_BILINEAR ||
            (p.filter == ANISO_FILTER_NEAREST &&
             (aniso__copies_texels(t, threshold, out->flags, out->rgb565 != NULL) || aniso__encodes16(t, threshold)))));
#endif
  src.map = &c->map;
  src.cache = c;
  src.y = y;
  src.u = src.v = NULL;
  src.walk = &walk;
  aniso__uv_walk_start(&walk, c, y);
  for (x = in0; x < in1; x += n) {
    n = in1 - x < ANISO__CHUNK ? (int)(in1 - x) : ANISO__CHUNK;
    src.x = (int)x;
#if ANISO__ENCODE_GROUP == 1
    if ((p.filter == ANISO_FILTER_NEAREST || p.integer_reads ||
         ((p.filter == ANISO_FILTER_BILINEAR ||
           (p.filter == ANISO_FILTER_TRILINEAR && ANISO__KEPT(ANISO_FILTER_TRILINEAR))) &&
          aniso__blends_codes(t, threshold, out->rgb565 != NULL))) &&
        !out->f && p.mag == p.filter && !p.huge_border) { /* the filter first: the others' one test */
      aniso__codes_out codes;
      codes.rgba8 = out->rgba8 ? out->rgba8 + 4 * (x - x0) : NULL;
      codes.rgb565 = out->rgb565 ? out->rgb565 + (x - x0) : NULL;
      codes.flags = out->flags;
      codes.threshold = threshold;
#if defined(ANISO_FLOAT_ONLY_ACTIVE)
      if (quick && (n = aniso__quick_span(t, &p, &src, (int)(in1 - x), mask_w, mask_h, &codes)) > 0)
        continue; /* the rest of the span while it serves */
      n = in1 - x < ANISO__CHUNK ? (int)(in1 - x) : ANISO__CHUNK;
#endif
      if ((ANISO__KEPT(ANISO_FILTER_ANISOTROPIC) || ANISO__KEPT(ANISO_FILTER_EWA_FAST)) && p.integer_reads)
        aniso__probes_encoded(t, &p, &src, n, &codes); /* (the test's constant leaves it out with them) */
      else if (p.filter == ANISO_FILTER_TRILINEAR) aniso__trilinear_encoded(t, &p, &src, n, &codes);
      else aniso__lean_encoded(t, &p, &src, n, &codes);
      continue;
    }
#endif
    if (out->f)
      aniso__shade_chunk(t, &p, &src, n, out->f + (x - x0) * 4);
    else
      aniso__encode_chunk(rgba, aniso__shade_chunk(t, &p, &src, n, rgba), n, threshold, out, (size_t)(x - x0));
  }
}

ANISO__PRIVATE void aniso__sample_n(const aniso_texture *t, const aniso_sampler *s, int n, const float *u,
                                    const float *v, const aniso_ellipse *e, float *out_rgba) {
  aniso__coords src;
  aniso__params p;
  int k;
  if (!s || n <= 0 || !u || !v || !e || !out_rgba || !aniso__texture_ok(t)) return;
  aniso__params_from(t, s, &p);
  src.map = NULL;
  src.cache = NULL;
  src.y = src.x = 0;
  src.walk = NULL;
  for (k = 0; k < n; k += ANISO__CHUNK) {
    src.u = u + k;
    src.v = v + k;
    aniso__chunk(t, &p, &src, n - k < ANISO__CHUNK ? n - k : ANISO__CHUNK, e + k, out_rgba + 4 * (size_t)k);
  }
}

#if !defined(ANISO__PASS)
ANISODEF void aniso_shade_span(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s, int y,
                               int x0, int count, float *out_rgba) {
  if (s && out_rgba && count > 0 && aniso__texture_ok(t)) {
    aniso__span_out out = {NULL, NULL, NULL, 0};
    out.f = out_rgba;
    ANISO__DISPATCHED(shade_span)(c, t, s, y, x0, count, &out);
  }
}

ANISODEF void aniso_shade_span_rgba8(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s, int y,
                                     int x0, int count, unsigned char *out_rgba8, int srgb) {
  if (s && out_rgba8 && count > 0 && aniso__texture_ok(t)) {
    aniso__span_out out = {NULL, NULL, NULL, 0};
    out.rgba8 = out_rgba8;
    out.flags = srgb ? ANISO_RGB565_SRGB : 0;
    ANISO__DISPATCHED(shade_span)(c, t, s, y, x0, count, &out);
  }
}

ANISODEF void aniso_shade_span_rgb565(const aniso_cache *c, const aniso_texture *t, const aniso_sampler *s, int y,
                                      int x0, int count, unsigned short *out_rgb565, int flags) {
  if (s && out_rgb565 && count > 0 && aniso__texture_ok(t)) {
    aniso__span_out out = {NULL, NULL, NULL, 0};
    out.rgb565 = out_rgb565;
    out.flags = flags;
    ANISO__DISPATCHED(shade_span)(c, t, s, y, x0, count, &out);
  }
}

ANISODEF void aniso_sample_n(const aniso_texture *t, const aniso_sampler *s, int n, const float *u, const float *v,
                             const aniso_ellipse *e, float *out_rgba) {
  ANISO__DISPATCHED(sample_n)(t, s, n, u, v, e, out_rgba);
}
#endif

/* The end of a pass (RUNTIME DISPATCH): the baseline's compile options and macros again. */
#if defined(ANISO__PASS) && defined(__clang__)
#pragma clang attribute pop
#elif defined(ANISO__PASS) && defined(__GNUC__)
#pragma GCC pop_options
#endif
#if defined(ANISO__AVX512) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#if defined(ANISO__PASS) /* the names of the push list at the top of the "SIMD" section */
#pragma pop_macro("ANISO__AVX512")
#pragma pop_macro("ANISO__AVX2")
#pragma pop_macro("ANISO__FMA")
#pragma pop_macro("ANISO__ISA_SUFFIX")
#pragma pop_macro("ANISO__VD")
#pragma pop_macro("ANISO__VF")
#pragma pop_macro("ANISO__EWA_WALK")
#pragma pop_macro("ANISO__EWA_LISTED")
#pragma pop_macro("ANISO__EWA_LISTS")
#endif

/* ==== end of filters implementation ==== */

#if !defined(ANISO__PASS)

/* ==== CHOOSING A METHOD: implementation (benchmarks section) ==== */

#if !defined(ANISO_NO_CLOCK)
#include <time.h>
#endif

/* The fixed model of ESTIMATE: nanoseconds per pixel of a span query on a built
   cache (float, double) with what the method keeps hot in the processor's caches;
   then aniso__choose_traffic_ns: what reading the per-pixel array of methods 1 and 3
   adds once the whole array is larger than a desktop's last-level cache (8 MB; on a
   small core without one the model picks method 1 anyway). MEASURE times the
   first part on the machine it runs on and adds the second. The figures are the
   portable -O2 build of `make bench` (gcc 12 on a 2-core AMD EPYC, 1920x1080, used
   64 pixels at a time; README); only their order matters much. */
static const float aniso__choose_ns[ANISO_METHOD_COUNT][2] = {
  {7.2f, 8.4f},   /* ANISO_CLASSIC */
  {5.4f, 5.0f},   /* ANISO_ACCELERATED */
  {0.2f, 0.2f},   /* ANISO_CACHE_ELLIPSE: a copy, when hot */
  {4.9f, 4.7f},   /* ANISO_CACHE_NUMERATORS */
  {3.5f, 3.4f},   /* ANISO_CACHE_NUMERATORS_DENOMINATORS, when hot */
  {3.2f, 3.0f}    /* ANISO_CACHE_SEPARABLE */
};
static const float aniso__choose_pixel_bytes[ANISO_METHOD_COUNT] = {0, 0, 16, 0, 4, 0}; /* float; x2 double */
#define ANISO__CHOOSE_HOT_BYTES (8.0f * 1024.0f * 1024.0f) /* a desktop's last-level cache */
#define ANISO__CHOOSE_COLD_NS_PER_BYTE 0.06f       /* streaming from memory, about 16 GB/s */

/* What reading a per-pixel cache from memory adds per pixel, in ns. */
ANISO__PRIVATE float aniso__choose_traffic_ns(aniso_method method, aniso_precision precision, int w, int h) {
  float per_pixel = aniso__choose_pixel_bytes[method] * (precision == ANISO_DOUBLE ? 2.0f : 1.0f);
  return per_pixel * (float)w * (float)h > ANISO__CHOOSE_HOT_BYTES ? per_pixel * ANISO__CHOOSE_COLD_NS_PER_BYTE : 0.0f;
}

/* Whether `method` fits the budget; the two methods without a cache always do. A
   cached method whose size is invalid or overflows (aniso_cache_bytes 0) does not. */
ANISO__PRIVATE int aniso__choose_fits(aniso_method method, aniso_precision precision, int w, int h,
                                      size_t budget) {
  size_t bytes;
  if (method == ANISO_CLASSIC || method == ANISO_ACCELERATED) return 1;
  bytes = aniso_cache_bytes(method, precision, w, h);
  return bytes != 0 && bytes <= budget;
}

ANISO__PRIVATE float aniso__choose_model_ns(aniso_method method, aniso_precision precision, int w, int h) {
  return aniso__choose_ns[method][precision == ANISO_DOUBLE] + aniso__choose_traffic_ns(method, precision, w, h);
}

ANISO__PRIVATE aniso_method aniso__choose_estimate(const aniso_method *cand, int n, aniso_precision precision,
                                                   int w, int h) {
  int k, best = 0;
  float best_ns = aniso__choose_model_ns(cand[0], precision, w, h);
  for (k = 1; k < n; k++) {
    float ns = aniso__choose_model_ns(cand[k], precision, w, h);
    if (ns < best_ns) {
      best = k;
      best_ns = ns;
    }
  }
  return cand[best];
}

#if !defined(ANISO_NO_CLOCK) /* MEASURE: timing on this machine */
/* Processor seconds by C's clock(); negative where the clock is unavailable. */
ANISO__PRIVATE double aniso__choose_seconds(void) {
  clock_t t = clock();
  if (t == (clock_t)-1) return -1.0;
  return (double)t / (double)CLOCKS_PER_SEC;
}

/* The clock's step in seconds (waits for two changes, at most a bounded number of
   reads); negative where it does not move. */
ANISO__PRIVATE double aniso__choose_clock_step(void) {
  double t0 = aniso__choose_seconds(), t1 = t0, t2;
  long k;
  if (t0 < 0.0) return -1.0;
  for (k = 0; k < 20000 && t1 == t0; k++) t1 = aniso__choose_seconds();
  t2 = t1;
  for (k = 0; k < 20000 && t2 == t1; k++) t2 = aniso__choose_seconds();
  return t2 > t1 ? t2 - t1 : -1.0;
}

/* One pass over the strip as a rasterizer does it, 64 pixels at a time; returns a
   value of the results so the work cannot be optimized away. */
ANISO__PRIVATE float aniso__choose_pass(const aniso_cache *c, aniso_precision precision, int y0, int w, int h) {
  aniso_ellipse buf[64];
  aniso_ellipse_d bufd[64];
  float sink = 0.0f;
  int y, x, n;
  for (y = y0; y < y0 + h; y++) {
    for (x = 0; x < w; x += 64) {
      n = w - x < 64 ? w - x : 64;
      if (precision == ANISO_DOUBLE) {
        aniso_cache_ellipse_span_d(c, y, x, n, bufd);
        sink += (float)bufd[(x + y) & (n - 1)].A;
      } else {
        aniso_cache_ellipse_span(c, y, x, n, buf);
        sink += buf[(x + y) & (n - 1)].A;
      }
    }
  }
  return sink;
}

ANISO__PRIVATE aniso_method aniso__choose_measure(const aniso_method *cand, int n, aniso_precision precision,
                                                  int w, int h) {
  aniso_cache caches[ANISO_METHOD_COUNT];
  aniso_method built[ANISO_METHOD_COUNT];
  double spent[ANISO_METHOD_COUNT];
  double bound = (double)ANISO_CHOOSE_MEASURE_MS / 1000.0, step, start, t0, t1, total = 0.0;
  volatile float sink = 0.0f;
  aniso_map map;
  int k, m = 0, best = 0, rounds = 0, sw = w < 1024 ? w : 1024, sh = h < 4 ? h : 4, sy = h / 2 - sh / 2;
  step = aniso__choose_clock_step();
  if (step <= 0.0 || step > bound / 64.0) return aniso__choose_estimate(cand, n, precision, w, h);
  start = aniso__choose_seconds();
  /* A ground plane seen by a camera tilted down, horizon a little above the screen,
     the texture turned against the screen: every pixel valid, no ellipse axis-aligned. */
  map.a = 0.8; map.b = 0.3; map.c = 0.1 * w;  map.d = -0.3; map.e = 0.8; map.f = 0.2 * h;
  map.g = 0.0; map.h = 1.0 / h; map.i = 0.25;
  for (k = 0; k < n; k++) {
    if (aniso_cache_init_rect(&caches[m], cand[k], precision, &map, 0, sy, sw, sh) == ANISO_OK) {
      sink = sink + aniso__choose_pass(&caches[m], precision, sy, sw, sh); /* warm-up */
      built[m] = cand[k];
      spent[m++] = 0.0;
    }
  }
  if (m == 0) return aniso__choose_estimate(cand, n, precision, w, h);
  /* Rounds of one pass per candidate in turn, so that a change of machine load hits
     them all alike, until the bound. */
  while (aniso__choose_seconds() - start < bound) {
    for (k = 0; k < m; k++) {
      t0 = aniso__choose_seconds();
      sink = sink + aniso__choose_pass(&caches[k], precision, sy, sw, sh);
      t1 = aniso__choose_seconds();
      spent[k] += t1 - t0;
      total += t1 - t0;
    }
    rounds++;
  }
  /* Per pixel: the time measured on the hot strip, plus the memory traffic of a
     full-size per-pixel cache, which the strip cannot show. */
  for (k = 0; k < m && rounds > 0; k++)
    spent[k] =
        spent[k] / ((double)rounds * sw * sh) + 1e-9 * (double)aniso__choose_traffic_ns(built[k], precision, w, h);
  for (k = 1; k < m; k++)
    if (spent[k] < spent[best]) best = k;
  for (k = 0; k < m; k++) aniso_cache_free(&caches[k]);
  (void)sink;
  /* Too few clock steps to tell the candidates apart: use the model. */
  if (total < 32.0 * step) return aniso__choose_estimate(cand, n, precision, w, h);
  return built[best];
}
#endif

ANISODEF aniso_method aniso_choose_method(int w, int h, aniso_precision precision, size_t memory_budget,
                                          aniso_choose how) {
  static const aniso_method all[ANISO_METHOD_COUNT] = {
    ANISO_CLASSIC, ANISO_ACCELERATED, ANISO_CACHE_ELLIPSE, ANISO_CACHE_NUMERATORS,
    ANISO_CACHE_NUMERATORS_DENOMINATORS, ANISO_CACHE_SEPARABLE};
  aniso_method cand[ANISO_METHOD_COUNT];
  int k, n = 0;
  int valid = w > 0 && h > 0 && w <= ANISO_MAX_DIMENSION && h <= ANISO_MAX_DIMENSION &&
              aniso__precision_ok(precision) && (!ANISO__NO_DOUBLE_CACHE || precision != ANISO_DOUBLE);
  if (!valid) /* ANISO_ACCELERATED keeps no memory, and is the faster of the two */
    return ANISO__METHOD_IN(ANISO_ACCELERATED) ? ANISO_ACCELERATED : (aniso_method)ANISO_METHOD_COUNT;
  for (k = 0; k < ANISO_METHOD_COUNT; k++)
    if (ANISO__METHOD_IN(all[k]) && aniso__choose_fits(all[k], precision, w, h, memory_budget)) cand[n++] = all[k];
  if (n == 0) return (aniso_method)ANISO_METHOD_COUNT; /* methods left out, and none of the others fits */
#if !defined(ANISO_NO_CLOCK)
  if (how == ANISO_CHOOSE_MEASURE) return aniso__choose_measure(cand, n, precision, w, h);
#else
  (void)how; /* no clock: MEASURE acts as ESTIMATE */
#endif
  return aniso__choose_estimate(cand, n, precision, w, h);
}

/* ==== end of choosing implementation ==== */

/* ==== RUNTIME DISPATCH ==== */

/* A dispatched build (ANISO__DISPATCH: x86-64 without AVX2 in the compiler's flags) includes this file again,
   once per pass: AVX2 with FMA, then AVX-512 (F, BW, DQ, VL; not under ANISO_NO_AVX512). Each compiles the lane
   region for its instruction set under its own names (ANISO__ISA_NAME); the table aniso__isas holds each
   pass's entries, the baseline (SSE2) first. The first call that reaches the lanes picks the best entry the
   processor and the operating system run (cpuid; xgetbv for the saved register state), at most the one the
   environment's ANISO_SIMD names; aniso_simd_cap changes it. ANISO_CACHE_HEADER_FILE: this file's name, as
   the file that includes it would name it (a quoted include looks beside this file first). */
#ifndef ANISO_CACHE_HEADER_FILE
#define ANISO_CACHE_HEADER_FILE "aniso_cache.h"
#endif
#if defined(ANISO__DISPATCH)
#define ANISO__PASS ANISO__PASS_AVX2
#include ANISO_CACHE_HEADER_FILE
#undef ANISO__PASS
#if !defined(ANISO_NO_AVX512)
#define ANISO__PASS ANISO__PASS_AVX512
#include ANISO_CACHE_HEADER_FILE
#undef ANISO__PASS
#endif

#if defined(_MSC_VER) && !defined(__clang__)
#include <intrin.h>
#else
#include <cpuid.h>
#endif
#include <stdlib.h> /* getenv */

static const aniso__isa aniso__isas[] = {
  {aniso__isa_name, aniso__span_f, aniso__span_d, aniso__shade_span, aniso__sample, aniso__sample_n},
  {aniso__isa_name_avx2, aniso__span_f_avx2, aniso__span_d_avx2, aniso__shade_span_avx2, aniso__sample_avx2,
   aniso__sample_n_avx2},
#if !defined(ANISO_NO_AVX512)
  {aniso__isa_name_avx512, aniso__span_f_avx512, aniso__span_d_avx512,
   aniso__shade_span_avx512, aniso__sample_avx512, aniso__sample_n_avx512},
#endif
};
#define ANISO__ISAS ((int)(sizeof aniso__isas / sizeof aniso__isas[0]))

/* The entry of the best pass this processor and its operating system run: AVX2 needs AVX2, FMA and the
   YMM state saved (XCR0 bits 1 and 2), AVX-512 also F, BW, DQ, VL and the ZMM state (bits 5 to 7). */
ANISO__PRIVATE int aniso__isa_best(void) {
  unsigned r1[4] = {0, 0, 0, 0}, r7[4] = {0, 0, 0, 0};
  unsigned long long xcr0;
  int best = 0;
#if defined(_MSC_VER) && !defined(__clang__)
  int q[4];
  __cpuid(q, 0);
  if (q[0] < 7) return 0;
  __cpuidex(q, 1, 0);
  r1[2] = (unsigned)q[2];
  __cpuidex(q, 7, 0);
  r7[1] = (unsigned)q[1];
  if (!((r1[2] >> 27) & 1u)) return 0; /* no OSXSAVE: no xgetbv */
  xcr0 = (unsigned long long)_xgetbv(0);
#else
  unsigned lo, hi;
  if (__get_cpuid_max(0, NULL) < 7 || !__get_cpuid_count(1, 0, &r1[0], &r1[1], &r1[2], &r1[3]) ||
      !__get_cpuid_count(7, 0, &r7[0], &r7[1], &r7[2], &r7[3]) || !((r1[2] >> 27) & 1u))
    return 0;
  __asm__ __volatile__("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0)); /* the OS's saved state, XCR0 */
  xcr0 = ((unsigned long long)hi << 32) | lo;
#endif
  if ((xcr0 & 6u) == 6u && ((r1[2] >> 28) & 1u) && ((r1[2] >> 12) & 1u) && ((r7[1] >> 5) & 1u)) {
    best = 1; /* AVX, FMA, AVX2, and the YMM state */
    if (ANISO__ISAS > 2 && (xcr0 & 0xe0u) == 0xe0u && ((r7[1] >> 16) & 1u) && ((r7[1] >> 17) & 1u) &&
        ((r7[1] >> 30) & 1u) && ((r7[1] >> 31) & 1u))
      best = 2; /* AVX-512 F, DQ, BW, VL, and the ZMM state */
  }
  return best;
}

/* Which entry a name picks: -1 for a name none of the passes has. */
ANISO__PRIVATE int aniso__isa_of(const char *name) {
  int k;
  for (k = 0; name && k < ANISO__ISAS; k++)
    if (strcmp(name, aniso__isas[k].isa_name()) == 0) return k;
  return -1;
}

/* The entry chosen (-1: not yet), read and written whole from any thread. */
static long aniso__isa_current = -1;
#if defined(_MSC_VER) && !defined(__clang__)
#define ANISO__ISA_LOAD() _InterlockedCompareExchange(&aniso__isa_current, -1, -1)
#define ANISO__ISA_FIRST(k) _InterlockedCompareExchange(&aniso__isa_current, (k), -1)
#define ANISO__ISA_STORE(k) _InterlockedExchange(&aniso__isa_current, (k))
#else
#define ANISO__ISA_LOAD() __atomic_load_n(&aniso__isa_current, __ATOMIC_RELAXED)
#define ANISO__ISA_FIRST(k) aniso__isa_first(k)
#define ANISO__ISA_STORE(k) __atomic_store_n(&aniso__isa_current, (k), __ATOMIC_RELAXED)
/* k where nothing was chosen yet, else what was: the value now chosen. */
ANISO__PRIVATE long aniso__isa_first(long k) {
  long none = -1;
  return __atomic_compare_exchange_n(&aniso__isa_current, &none, k, 0, __ATOMIC_RELAXED, __ATOMIC_RELAXED) ? k : none;
}
#endif

ANISO__PRIVATE const aniso__isa *aniso__isa_chosen(void) {
  long k = ANISO__ISA_LOAD();
  if (k < 0) {
    const char *cap = getenv("ANISO_SIMD");
    int best = aniso__isa_best(), named = aniso__isa_of(cap);
    k = ANISO__ISA_FIRST(named >= 0 && named < best ? named : best);
    if (k < 0) k = ANISO__ISA_LOAD(); /* MSVC's exchange returns the value before */
  }
  return &aniso__isas[k];
}

ANISODEF aniso_result aniso_simd_cap(const char *name) {
  int k = aniso__isa_of(name);
  if (!name) return ANISO_ERROR_NULL_POINTER;
  if (k < 0) return ANISO_ERROR_BAD_ENUM;
  if (k > aniso__isa_best()) return ANISO_ERROR_UNSUPPORTED;
  ANISO__ISA_STORE(k);
  return ANISO_OK;
}
#else
ANISODEF aniso_result aniso_simd_cap(const char *name) { /* one path: its name or nothing */
  if (!name) return ANISO_ERROR_NULL_POINTER;
  return strcmp(name, aniso__isa_name()) == 0 ? ANISO_OK : ANISO_ERROR_BAD_ENUM;
}
#endif
/* ==== end of runtime dispatch ==== */
#endif /* !ANISO__PASS */

#endif /* ANISO_CACHE_IMPLEMENTATION_DONE */
#endif /* ANISO_CACHE_IMPLEMENTATION */

/*
   VERSION HISTORY
     0.1.0  first release: map, six coefficient methods in float and double.

   LICENSE
   This software is available under either of two licenses; choose the one you like.
   ---------------------------------------------------------------------------------
   A - MIT License. Copyright (c) 2026 the aniso_cache authors.
   Permission is hereby granted, free of charge, to any person obtaining a copy of
   this software and associated documentation files (the "Software"), to deal in the
   Software without restriction, including without limitation the rights to use,
   copy, modify, merge, publish, distribute, sublicense, and/or sell copies of the
   Software, and to permit persons to whom the Software is furnished to do so,
   subject to the following conditions: The above copyright notice and this
   permission notice shall be included in all copies or substantial portions of the
   Software. THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS
   OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
   FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
   AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY,
   WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN
   CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.
   ---------------------------------------------------------------------------------
   B - Public Domain (www.unlicense.org). Anyone is free to copy, modify, publish,
   use, compile, sell, or distribute this software, either in source code form or as
   a compiled binary, for any purpose, commercial or non-commercial, and by any
   means. In jurisdictions that recognize copyright laws, the author or authors of
   this software dedicate any and all copyright interest in the software to the
   public domain.
*/
