/* This tree's library against another commit's: both built with the same flags from
   bench_build_unit.c (the other commit's header put in build/bench/ref/ by `make
   bench-ab`), the bench scene at 1280x720 (bench.h: the ground plane, the 1024 x 1024
   RGBA8 texture, max anisotropy 8, float separable cache), then the rolled scene (the
   same, the camera rolled: rows not at one depth), every filter on one thread.
   The rounds alternate (ref, now, now, ref, ...), so that the machine's changes of
   speed fall on both alike; the answer is the ratio of the medians, with each side's
   range, and the largest difference of the frames.
   Each timed frame runs in a process of its own (after a warm-up frame there): with
   both sides in one process, where their textures happened to land favoured one side
   by up to 7 % for EWA, the same header against itself included. The frames are
   compared in this process. POSIX (fork).

   AB_OUTPUT picks what the frames are shaded into (bench_units.h): float (the default),
   srgb8, linear8, rgb565-srgb, or all (each filter into each in turn, with now's time over its float
   frame of the same filter); a ref before 0.3.0 has no RGB565 output, shown as n/a.

   make bench-ab REF=<commit> [AB_FLAGS="-O2 -mavx2 -mfma"] [AB_ROUNDS=7] [AB_OUTPUT=all]
   (it runs under taskset -c 1 where taskset exists) */
#include "bench.h"
#include "bench_units.h"
#include <sys/wait.h>
#include <unistd.h>

BENCH_UNIT_DECLARE(ref)
BENCH_UNIT_DECLARE(now)

#define MAX_ROUNDS 64

static double frame_ms(const bench_unit *u, int filter, int output) {
  double t0 = bench_now_ms();
  u->rows(filter, 8.0f, 0, 1, output);
  return bench_now_ms() - t0;
}

/* The time of one frame of unit u in a child process that sets it up anew; -1 if the
   child could not run. */
static double fresh_frame_ms(const bench_unit *u, const unsigned char *px, const aniso_map *map, int w, int h,
                             int filter, int output) {
  double ms = -1.0;
  int fd[2];
  pid_t pid;
  if (pipe(fd) != 0) return -1.0;
  fflush(stdout); /* or a child that fails would print this process's lines again */
  pid = fork();
  if (pid == 0) {
    close(fd[0]);
    u->setup(px, BENCH_TEX, map, w, h);
    frame_ms(u, filter, output); /* warm-up */
    ms = frame_ms(u, filter, output);
    _exit(write(fd[1], &ms, sizeof ms) == (ssize_t)sizeof ms ? 0 : 1);
  }
  close(fd[1]);
  if (pid > 0) {
    if (read(fd[0], &ms, sizeof ms) != (ssize_t)sizeof ms) ms = -1.0;
    waitpid(pid, NULL, 0);
  }
  close(fd[0]);
  return ms;
}

/* The largest difference of the two units' frames of that output: of the floats, of the
   bytes, or of the RGB565 channels (in codes). */
static double frames_differ(int output, size_t pixels) {
  double worst = 0.0;
  size_t k;
  for (k = 0; k < pixels * (output == BENCH_OUT_RGB565 ? 3 : 4); k++) {
    double d;
    if (output == BENCH_OUT_FLOAT) {
      d = fabs((double)bench_unit_ref.frame()[k] - (double)bench_unit_now.frame()[k]);
    } else if (output == BENCH_OUT_RGB565) { /* channel k % 3 of pixel k / 3 */
      static const int shift[3] = {11, 5, 0}, mask[3] = {31, 63, 31};
      int a = bench_unit_ref.frame_rgb565()[k / 3] >> shift[k % 3] & mask[k % 3];
      int b = bench_unit_now.frame_rgb565()[k / 3] >> shift[k % 3] & mask[k % 3];
      d = fabs((double)(a - b));
    } else {
      d = fabs((double)bench_unit_ref.frame_rgba8()[k] - (double)bench_unit_now.frame_rgba8()[k]);
    }
    if (d > worst) worst = d;
  }
  return worst;
}

/* Every filter on one scene (its map) into each output of the mode (BENCH_OUTPUTS: all),
   ref against now: a line each. 0, or 1 if a child process failed. */
static int compare(const unsigned char *px, const aniso_map *map, int w, int h, int rounds, const char *scene,
                   int mode) {
  int f, r, o;
  double now_float = 0.0; /* now's float frame of the filter, where the mode times it (first) */
  bench_unit_ref.setup(px, BENCH_TEX, map, w, h);
  bench_unit_now.setup(px, BENCH_TEX, map, w, h);
  for (f = 0; f < BENCH_FILTERS; f++)
    for (o = 0; o < BENCH_OUTPUTS; o++) {
      double ms[2][MAX_ROUNDS], worst;
      bench_stats a, b;
      if (mode != BENCH_OUTPUTS && o != mode) continue;
      if (!bench_unit_ref.has_output(o) || !bench_unit_now.has_output(o)) {
        printf("%-7s %-12s %-12s %24s\n", scene, bench_filter_names[f], bench_output_names[o], "n/a (not in the ref)");
        continue;
      }
      for (r = 0; r < rounds; r++) {
        int first = r % 2; /* ref first, then now first */
        ms[first][r] = fresh_frame_ms(first ? &bench_unit_now : &bench_unit_ref, px, map, w, h, f, o);
        ms[!first][r] = fresh_frame_ms(first ? &bench_unit_ref : &bench_unit_now, px, map, w, h, f, o);
        if (ms[0][r] < 0.0 || ms[1][r] < 0.0) {
          fprintf(stderr, "bench_ab: a child process failed\n");
          return 1;
        }
      }
      bench_unit_ref.rows(f, 8.0f, 0, 1, o); /* the frames, here */
      bench_unit_now.rows(f, 8.0f, 0, 1, o);
      worst = frames_differ(o, (size_t)w * (size_t)h);
      a = bench_summarize(ms[0], rounds);
      b = bench_summarize(ms[1], rounds);
      if (o == BENCH_OUT_FLOAT) now_float = b.median;
      printf("%-7s %-12s %-12s %8.1f [%6.1f-%6.1f] %8.1f [%6.1f-%6.1f] %8.3f %10.3g", scene, bench_filter_names[f],
             bench_output_names[o], a.median, ms[0][0], ms[0][rounds - 1], b.median, ms[1][0], ms[1][rounds - 1],
             b.median / a.median, worst);
      if (now_float > 0.0) printf(" %9.2f", b.median / now_float);
      printf("\n");
    }
  bench_unit_ref.release();
  bench_unit_now.release();
  return 0;
}

int main(int argc, char **argv) {
  const int w = 1280, h = 720;
  const char *output = argc > 2 ? argv[2] : "float";
  int rounds = argc > 1 ? atoi(argv[1]) : 7, failed, mode = strcmp(output, "all") == 0 ? BENCH_OUTPUTS : -1, k;
  unsigned char *px = (unsigned char *)malloc((size_t)BENCH_TEX * BENCH_TEX * 4);
  aniso_map level, rolled;
  for (k = 0; k < BENCH_OUTPUTS; k++)
    if (strcmp(output, bench_output_names[k]) == 0) mode = k;
  if (mode < 0 || !px) {
    if (mode < 0) fprintf(stderr, "bench_ab: output %s: float, srgb8, linear8, rgb565-srgb or all\n", output);
    free(px);
    return 1;
  }
  if (rounds < 1) rounds = 1;
  if (rounds > MAX_ROUNDS) rounds = MAX_ROUNDS;
  bench_texture_pixels(px);
  bench_scene_map(&level, w, h, 0.0);
  bench_scene_map(&rolled, w, h, BENCH_ROLL);
  printf("%dx%d, %d rounds a side, alternating, a process a frame; ms: median [fastest-slowest]\n", w, h, rounds);
  printf("%-7s %-12s %-12s %24s %24s %8s %10s%s\n", "scene", "filter", "output", "ref", "now", "now/ref", "max diff",
         mode == BENCH_OUTPUTS ? " now/float" : "");
  failed = compare(px, &level, w, h, rounds, "bench", mode) || compare(px, &rolled, w, h, rounds, "rolled", mode);
  free(px);
  return failed;
}
