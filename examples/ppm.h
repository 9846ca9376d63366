/* ppm.h - a small, defensive Netpbm reader and writer for the aniso_cache examples.
   Not part of the library: the examples need some image format, and PPM is the one a
   newcomer can open in any viewer without a dependency.

   Reads P6 and P3 (colour), P5 and P2 (grey), maxval 1..65535 (16-bit samples are
   big-endian, as the format says), comments anywhere in the header. Every image comes
   back as 8-bit RGBA (alpha 255), samples rescaled from 0..maxval to 0..255.
   Writes P6 with maxval 255.

   Robust by design, because a fuzz target feeds it arbitrary bytes: every failure is a
   ppm_result (never a crash, never a read past the buffer), nothing stays allocated on
   failure, and what it allocates is bounded by the input's size (the raster must be
   present before the pixels are allocated) and by PPM_MAX_DIMENSION / PPM_MAX_PIXELS.
   ppm_read_file reads no further than the header's declared raster (binary formats),
   and judges the header as soon as it is in: a device of endless zeros fails at once.
   Where it returns PPM_ERROR_OPEN or PPM_ERROR_READ, errno says why.

       ppm_image img;
       ppm_result r = ppm_read_file("in.ppm", &img);       // or ppm_parse(bytes, size, &img)
       if (r != PPM_OK) fprintf(stderr, "in.ppm: %s\n", ppm_result_string(r));
       ...img.w, img.h, img.rgba (w * h * 4 bytes)...
       ppm_free(&img);
       ppm_write_file("out.ppm", w, h, pixels, 4, 0);       // RGBA or RGB bytes in, P6 out

   Every function is static: include this file in as many translation units as you like. */
#ifndef ANISO_EXAMPLES_PPM_H
#define ANISO_EXAMPLES_PPM_H

#include <errno.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#ifndef PPM_MAX_DIMENSION
#define PPM_MAX_DIMENSION 16384          /* the library's own ANISO_MAX_DIMENSION */
#endif
#ifndef PPM_MAX_PIXELS
#define PPM_MAX_PIXELS (64u * 1024u * 1024u)  /* 256 MiB of RGBA at most */
#endif
#ifndef PPM_MAX_FILE_BYTES
#define PPM_MAX_FILE_BYTES ((size_t)1 << 30) /* ppm_read_file stops reading beyond this */
#endif

#if defined(__GNUC__) || defined(__clang__)
#define PPM__API static __attribute__((unused))
#else
#define PPM__API static
#endif

typedef enum ppm_result {
  PPM_OK = 0,
  PPM_ERROR_NULL_POINTER,   /* a required argument is NULL */
  PPM_ERROR_OPEN,           /* the file could not be opened */
  PPM_ERROR_READ,           /* reading the file failed, or it is larger than PPM_MAX_FILE_BYTES */
  PPM_ERROR_MAGIC,          /* the data does not start with P2, P3, P5 or P6 */
  PPM_ERROR_HEADER,         /* a malformed or missing number in the header */
  PPM_ERROR_SIZE,           /* width or height zero, or above PPM_MAX_DIMENSION */
  PPM_ERROR_MAXVAL,         /* maxval outside 1..65535 */
  PPM_ERROR_TRUNCATED,      /* the raster ends before every sample was read (see also the header's) */
  PPM_ERROR_SAMPLE,         /* a sample above maxval, or a malformed number in a plain (P2/P3) raster */
  PPM_ERROR_OUT_OF_MEMORY,
  PPM_ERROR_WRITE,          /* writing the output file failed */
  PPM_ERROR_ARGUMENT,       /* ppm_write_file: channels other than 3 or 4 */
  PPM_ERROR_TRUNCATED_HEADER, /* the data ends inside the header (before the raster starts) */
  PPM_ERROR_PIXELS          /* width times height above PPM_MAX_PIXELS */
} ppm_result;

typedef struct ppm_image {
  int w, h;
  int channels;             /* of the file: 3 (P3, P6) or 1 (P2, P5); rgba always has 4 */
  int maxval;               /* of the file */
  unsigned char *rgba;      /* w * h * 4 bytes, row 0 first; owned: release with ppm_free */
} ppm_image;

PPM__API const char *ppm_result_string(ppm_result r) {
  switch (r) {
    case PPM_OK: return "ok";
    case PPM_ERROR_NULL_POINTER: return "NULL argument";
    case PPM_ERROR_OPEN: return "cannot open the file";
    case PPM_ERROR_READ: return "cannot read the file (or it is too large)";
    case PPM_ERROR_MAGIC: return "not a PPM or PGM file (expected P2, P3, P5 or P6)";
    case PPM_ERROR_HEADER: return "malformed header";
    case PPM_ERROR_SIZE: return "width or height is zero or above PPM_MAX_DIMENSION";
    case PPM_ERROR_MAXVAL: return "maxval is outside 1..65535";
    case PPM_ERROR_TRUNCATED: return "the pixel data is truncated";
    case PPM_ERROR_SAMPLE: return "a sample is malformed or above maxval";
    case PPM_ERROR_OUT_OF_MEMORY: return "out of memory";
    case PPM_ERROR_WRITE: return "cannot write the file";
    case PPM_ERROR_ARGUMENT: return "bad argument";
    case PPM_ERROR_TRUNCATED_HEADER: return "truncated header (the data ends before the raster)";
    case PPM_ERROR_PIXELS: return "more pixels (width times height) than the reader's limit, PPM_MAX_PIXELS";
  }
  return "unknown error";
}

/* A cursor over the input; every read checks pos < size. */
typedef struct ppm__reader { const unsigned char *p; size_t size, pos; } ppm__reader;

static int ppm__is_space(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

/* Skips whitespace and '#' comments (which run to the end of the line). Returns how
   many bytes it skipped, so callers can insist on a separator between tokens. */
static size_t ppm__skip_space(ppm__reader *r) {
  size_t start = r->pos;
  while (r->pos < r->size) {
    int c = r->p[r->pos];
    if (ppm__is_space(c)) {
      r->pos++;
    } else if (c == '#') {
      while (r->pos < r->size && r->p[r->pos] != '\n' && r->p[r->pos] != '\r') r->pos++;
    } else {
      break;
    }
  }
  return r->pos - start;
}

/* An unsigned decimal number; values above 'limit' are reported as limit + 1 (the
   digits are still consumed) so that huge numbers cannot overflow. 0: no digits. */
static int ppm__number(ppm__reader *r, unsigned long limit, unsigned long *value) {
  unsigned long v = 0;
  size_t start = r->pos;
  while (r->pos < r->size && r->p[r->pos] >= '0' && r->p[r->pos] <= '9') {
    unsigned long digit = (unsigned long)(r->p[r->pos] - '0');
    if (v <= limit) v = v * 10u + digit;  /* limit < ULONG_MAX / 10 is the caller's promise */
    if (v > limit) v = limit + 1u;
    r->pos++;
  }
  *value = v;
  return r->pos > start;
}

/* One header number: separated from what came before by whitespace or a comment, and
   from what follows (data that ends with its digits may hold more of them). */
static ppm_result ppm__header_number(ppm__reader *r, unsigned long limit, unsigned long *value) {
  if (ppm__skip_space(r) == 0) return r->pos >= r->size ? PPM_ERROR_TRUNCATED_HEADER : PPM_ERROR_HEADER;
  if (r->pos >= r->size) return PPM_ERROR_TRUNCATED_HEADER;
  if (!ppm__number(r, limit, value)) return PPM_ERROR_HEADER;
  return r->pos >= r->size ? PPM_ERROR_TRUNCATED_HEADER : PPM_OK;
}

/* Rescales 0..maxval to 0..255 with rounding (v <= maxval <= 65535: no overflow). */
static unsigned char ppm__to8(unsigned long v, unsigned long maxval) {
  return (unsigned char)((v * 255u + maxval / 2u) / maxval);
}

/* What a header says; raster_end is where a binary raster ends (0 for a plain one). */
typedef struct ppm__header { unsigned long w, h, maxval; int channels, binary; size_t raster_end; } ppm__header;

/* Reads the header, through the one whitespace byte after a binary maxval: PPM_OK with
   r->pos at the raster, or the first thing wrong with it. */
static ppm_result ppm__read_header(ppm__reader *r, ppm__header *hd) {
  ppm_result res;
  hd->w = hd->h = hd->maxval = 0;
  hd->raster_end = 0;
  if (r->size < 2 || r->p[0] != 'P') return PPM_ERROR_MAGIC;
  switch (r->p[1]) {
    case '2': hd->channels = 1; hd->binary = 0; break;
    case '3': hd->channels = 3; hd->binary = 0; break;
    case '5': hd->channels = 1; hd->binary = 1; break;
    case '6': hd->channels = 3; hd->binary = 1; break;
    default: return PPM_ERROR_MAGIC;
  }
  r->pos = 2;
  if ((res = ppm__header_number(r, PPM_MAX_DIMENSION, &hd->w)) != PPM_OK) return res;
  if ((res = ppm__header_number(r, PPM_MAX_DIMENSION, &hd->h)) != PPM_OK) return res;
  if ((res = ppm__header_number(r, 65535u, &hd->maxval)) != PPM_OK) return res;
  if (hd->w == 0 || hd->h == 0 || hd->w > PPM_MAX_DIMENSION || hd->h > PPM_MAX_DIMENSION) return PPM_ERROR_SIZE;
  if ((size_t)hd->w * (size_t)hd->h > PPM_MAX_PIXELS) return PPM_ERROR_PIXELS; /* at most 2^28: no overflow */
  if (hd->maxval == 0 || hd->maxval > 65535u) return PPM_ERROR_MAXVAL;
  if (hd->binary) { /* exactly one whitespace byte separates maxval from the raster */
    if (!ppm__is_space(r->p[r->pos])) return PPM_ERROR_HEADER; /* pos < size: the number above says so */
    r->pos++;
    hd->raster_end = r->pos + (size_t)hd->w * (size_t)hd->h * (size_t)hd->channels * (hd->maxval > 255u ? 2u : 1u);
  }
  return PPM_OK;
}

/* Parses a whole image from memory. On success *out owns a new RGBA buffer; on
   failure *out is zeroed and nothing is allocated. */
PPM__API ppm_result ppm_parse(const unsigned char *data, size_t size, ppm_image *out) {
  ppm__reader r;
  ppm__header hd;
  unsigned long maxval;
  int channels, binary;
  size_t pixels, samples, i;
  unsigned char *rgba;
  ppm_result res;

  if (!out) return PPM_ERROR_NULL_POINTER;
  out->w = out->h = out->channels = out->maxval = 0;
  out->rgba = NULL;
  if (!data && size > 0) return PPM_ERROR_NULL_POINTER;
  r.p = data; r.size = size; r.pos = 0;
  if ((res = ppm__read_header(&r, &hd)) != PPM_OK) return res;
  channels = hd.channels;
  binary = hd.binary;
  maxval = hd.maxval;
  pixels = (size_t)hd.w * (size_t)hd.h;
  samples = pixels * (size_t)channels;

  if (binary) {
    if (r.size < hd.raster_end) return PPM_ERROR_TRUNCATED;
  } else {
    /* Each plain sample takes a digit and, but for the last, a separator: refuse to
       allocate for a raster that cannot be there. */
    if (r.size - r.pos < 2u * samples) return PPM_ERROR_TRUNCATED;
  }

  rgba = (unsigned char *)malloc(pixels * 4u);
  if (!rgba) return PPM_ERROR_OUT_OF_MEMORY;
  for (i = 0; i < samples; i++) {
    unsigned long v;
    size_t px = i / (size_t)channels;
    if (binary) {
      if (maxval > 255u) {
        v = ((unsigned long)r.p[r.pos] << 8) | r.p[r.pos + 1];
        r.pos += 2;
      } else {
        v = r.p[r.pos++];
      }
    } else {
      if (ppm__skip_space(&r) == 0 || r.pos >= r.size) {
        free(rgba);
        return r.pos >= r.size ? PPM_ERROR_TRUNCATED : PPM_ERROR_SAMPLE;
      }
      if (!ppm__number(&r, 65535u, &v)) {
        free(rgba);
        return PPM_ERROR_SAMPLE;
      }
    }
    if (v > maxval) {
      free(rgba);
      return PPM_ERROR_SAMPLE;
    }
    if (channels == 1) {
      rgba[px * 4u] = rgba[px * 4u + 1u] = rgba[px * 4u + 2u] = ppm__to8(v, maxval);
    } else {
      rgba[px * 4u + i % 3u] = ppm__to8(v, maxval);
    }
    rgba[px * 4u + 3u] = 255;
  }
  out->w = (int)hd.w;
  out->h = (int)hd.h;
  out->channels = channels;
  out->maxval = (int)maxval;
  out->rgba = rgba;
  return PPM_OK;
}

/* Reads a file (at most PPM_MAX_FILE_BYTES; a binary one up to its raster's end) and
   parses it. The header is judged as soon as it has arrived: a bad one fails at once. */
PPM__API ppm_result ppm_read_file(const char *path, ppm_image *out) {
  FILE *f;
  unsigned char *buf = NULL;
  size_t size = 0, cap = 0, end = 0; /* end: where the raster ends, once known */
  int judged = 0, saved_errno;
  ppm_result res;

  if (!out) return PPM_ERROR_NULL_POINTER;
  out->w = out->h = out->channels = out->maxval = 0;
  out->rgba = NULL;
  if (!path) return PPM_ERROR_NULL_POINTER;
  f = fopen(path, "rb");
  if (!f) return PPM_ERROR_OPEN;
  for (;;) {
    size_t got, room;
    if (size == cap) {
      /* Grow by doubling; a reader of pipes and devices cannot trust a file size. */
      size_t next = cap ? cap * 2u : 65536u;
      unsigned char *grown;
      if (cap >= PPM_MAX_FILE_BYTES) { errno = EFBIG; res = PPM_ERROR_READ; goto fail; }
      if (next > PPM_MAX_FILE_BYTES) next = PPM_MAX_FILE_BYTES;
      grown = (unsigned char *)realloc(buf, next);
      if (!grown) { res = PPM_ERROR_OUT_OF_MEMORY; goto fail; }
      buf = grown;
      cap = next;
    }
    room = end && end - size < cap - size ? end - size : cap - size;
    got = fread(buf + size, 1, room, f);
    size += got;
    if (got == 0 || (end && size >= end)) break;
    if (!judged) {
      ppm__reader r;
      ppm__header hd;
      r.p = buf; r.size = size; r.pos = 0;
      res = ppm__read_header(&r, &hd);
      if (res == PPM_ERROR_TRUNCATED_HEADER) continue; /* more of it to come */
      if (res != PPM_OK) goto fail;
      judged = 1;
      end = hd.raster_end;
      if (end && size >= end) break;
    }
  }
  if (ferror(f)) { res = PPM_ERROR_READ; goto fail; }
  fclose(f);
  res = ppm_parse(buf, size, out);
  free(buf);
  return res;
fail:
  saved_errno = errno;
  fclose(f);
  free(buf);
  errno = saved_errno;
  return res;
}

/* Writes a P6 file, maxval 255, from 8-bit RGB (channels 3) or RGBA (channels 4,
   alpha dropped) pixels; stride_bytes 0 means tightly packed rows. */
PPM__API ppm_result ppm_write_file(const char *path, int w, int h, const unsigned char *pixels,
                                   int channels, size_t stride_bytes) {
  FILE *f;
  unsigned char *row;
  int x, y, ok;
  if (!path || !pixels) return PPM_ERROR_NULL_POINTER;
  if (w <= 0 || h <= 0 || w > PPM_MAX_DIMENSION || h > PPM_MAX_DIMENSION) return PPM_ERROR_SIZE;
  if (channels != 3 && channels != 4) return PPM_ERROR_ARGUMENT;
  if (stride_bytes == 0) stride_bytes = (size_t)w * (size_t)channels;
  row = (unsigned char *)malloc((size_t)w * 3u);
  if (!row) return PPM_ERROR_OUT_OF_MEMORY;
  f = fopen(path, "wb");
  if (!f) {
    free(row);
    return PPM_ERROR_OPEN;
  }
  ok = fprintf(f, "P6\n%d %d\n255\n", w, h) > 0;
  for (y = 0; y < h && ok; y++) {
    const unsigned char *src = pixels + (size_t)y * stride_bytes;
    for (x = 0; x < w; x++) {
      row[x * 3 + 0] = src[x * channels + 0];
      row[x * 3 + 1] = src[x * channels + 1];
      row[x * 3 + 2] = src[x * channels + 2];
    }
    ok = fwrite(row, 3, (size_t)w, f) == (size_t)w;
  }
  free(row);
  if (fclose(f) != 0) ok = 0;
  return ok ? PPM_OK : PPM_ERROR_WRITE;
}

/* Releases what ppm_parse or ppm_read_file allocated; safe on a zeroed image. */
PPM__API void ppm_free(ppm_image *img) {
  if (!img) return;
  free(img->rgba);
  img->rgba = NULL;
  img->w = img->h = 0;
}

#endif /* ANISO_EXAMPLES_PPM_H */
