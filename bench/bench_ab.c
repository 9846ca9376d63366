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

   make bench-ab REF=<commit> [AB_FLAGS="-O2 -mavx2 -mfma"] [AB_ROUNDS=7]
   (it runs under taskset -c 1 where taskset exists) */
#include "bench.h"
#include "bench_units.h"
#include <sys/wait.h>
#include <unistd.h>

BENCH_UNIT_DECLARE(ref)
BENCH_UNIT_DECLARE(now)

#define MAX_ROUNDS 64

static double frame_ms(const bench_unit *u, int filter) {
  double t0 = bench_now_ms();
  u->rows(filter, 8.0f, 0, 1, 0);
  return bench_now_ms() - t0;
}

/* The time of one frame of unit u in a child process that sets it up anew; -1 if the
   child could not run. */
static double fresh_frame_ms(const bench_unit *u, const unsigned char *px, const aniso_map *map, int w, int h,
                             int filter) {
  double ms = -1.0;
  int fd[2];
  pid_t pid;
  if (pipe(fd) != 0) return -1.0;
  fflush(stdout); /* or a child that fails would print this process's lines again */
  pid = fork();
  if (pid == 0) {
    close(fd[0]);
    u->setup(px, BENCH_TEX, map, w, h);
    frame_ms(u, filter); /* warm-up */
    ms = frame_ms(u, filter);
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

/* Every filter on one scene (its map), ref against now: a line each. 0, or 1 if a child
   process failed. */
static int compare(const unsigned char *px, const aniso_map *map, int w, int h, int rounds, const char *scene) {
  int f, r;
  bench_unit_ref.setup(px, BENCH_TEX, map, w, h);
  bench_unit_now.setup(px, BENCH_TEX, map, w, h);
  for (f = 0; f < BENCH_FILTERS; f++) {
    double ms[2][MAX_ROUNDS], worst = 0.0;
    bench_stats a, b;
    size_t k;
    for (r = 0; r < rounds; r++) {
      int first = r % 2; /* ref first, then now first */
      ms[first][r] = fresh_frame_ms(first ? &bench_unit_now : &bench_unit_ref, px, map, w, h, f);
      ms[!first][r] = fresh_frame_ms(first ? &bench_unit_ref : &bench_unit_now, px, map, w, h, f);
      if (ms[0][r] < 0.0 || ms[1][r] < 0.0) {
        fprintf(stderr, "bench_ab: a child process failed\n");
        return 1;
      }
    }
    bench_unit_ref.rows(f, 8.0f, 0, 1, 0); /* the frames, here */
    bench_unit_now.rows(f, 8.0f, 0, 1, 0);
    for (k = 0; k < (size_t)w * (size_t)h * 4; k++) {
      double d = fabs((double)bench_unit_ref.frame()[k] - (double)bench_unit_now.frame()[k]);
      if (d > worst) worst = d;
    }
    a = bench_summarize(ms[0], rounds);
    b = bench_summarize(ms[1], rounds);
    printf("%-7s %-12s %8.1f [%6.1f-%6.1f] %8.1f [%6.1f-%6.1f] %8.3f %10.3g\n", scene, bench_filter_names[f], a.median,
           ms[0][0], ms[0][rounds - 1], b.median, ms[1][0], ms[1][rounds - 1], b.median / a.median, worst);
  }
  bench_unit_ref.release();
  bench_unit_now.release();
  return 0;
}

int main(int argc, char **argv) {
  const int w = 1280, h = 720;
  int rounds = argc > 1 ? atoi(argv[1]) : 7, failed;
  unsigned char *px = (unsigned char *)malloc((size_t)BENCH_TEX * BENCH_TEX * 4);
  aniso_map level, rolled;
  if (!px) return 1;
  if (rounds < 1) rounds = 1;
  if (rounds > MAX_ROUNDS) rounds = MAX_ROUNDS;
  bench_texture_pixels(px);
  bench_scene_map(&level, w, h, 0.0);
  bench_scene_map(&rolled, w, h, BENCH_ROLL);
  printf("%dx%d, %d rounds a side, alternating, a process a frame; ms: median [fastest-slowest]\n", w, h, rounds);
  printf("%-7s %-12s %24s %24s %8s %10s\n", "scene", "filter", "ref", "now", "now/ref", "max diff");
  failed = compare(px, &level, w, h, rounds, "bench") || compare(px, &rolled, w, h, rounds, "rolled");
  free(px);
  return failed;
}
