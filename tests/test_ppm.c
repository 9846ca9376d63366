/* The examples' PPM reader and writer (examples/ppm.h): round trips, every format it
   accepts, and every kind of bad input it must refuse without a crash or a leak (the
   sanitizer configuration of make test checks the latter). */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include "tests/test.h"
#define PPM_MAX_FILE_BYTES ((size_t)1 << 18) /* small, so that reading past the raster would show */
#include "examples/ppm.h"

/* Parses a C string (its length without the final NUL) and frees what came back. */
static ppm_result parse_text(const char *text) {
  ppm_image img;
  ppm_result r = ppm_parse((const unsigned char *)text, strlen(text), &img);
  if (r != PPM_OK) CHECK_MSG(img.rgba == NULL && img.w == 0 && img.h == 0, "failure left an image: %s", text);
  ppm_free(&img);
  return r;
}

static void test_good_inputs(void) {
  ppm_image img;
  /* Plain colour with comments in every gap of the header. */
  const char *p3 = "P3 # comment\n2 # w\n1\n#h\n255\n255 0 0   0 128 255\n";
  CHECK(ppm_parse((const unsigned char *)p3, strlen(p3), &img) == PPM_OK);
  CHECK(img.w == 2 && img.h == 1 && img.channels == 3 && img.maxval == 255);
  if (img.rgba) {
    CHECK(img.rgba[0] == 255 && img.rgba[1] == 0 && img.rgba[2] == 0 && img.rgba[3] == 255);
    CHECK(img.rgba[4] == 0 && img.rgba[5] == 128 && img.rgba[6] == 255 && img.rgba[7] == 255);
  }
  ppm_free(&img);
  CHECK(img.rgba == NULL);

  /* Plain grey with maxval 1: 0 and 1 become 0 and 255, on every colour channel. */
  CHECK(ppm_parse((const unsigned char *)"P2 2 1 1 0 1", 12, &img) == PPM_OK);
  if (img.rgba) CHECK(img.rgba[0] == 0 && img.rgba[4] == 255 && img.rgba[5] == 255 && img.rgba[6] == 255);
  ppm_free(&img);

  {
    /* Binary grey, and binary colour with 16-bit big-endian samples. */
    static const unsigned char p5[] = {'P', '5', ' ', '2', ' ', '1', ' ', '1', '0', '\n', 0, 10};
    static const unsigned char p6_16[] = {'P', '6', '\n', '1', ' ', '1', '\n', '6', '5', '5', '3', '5', '\n',
                                          0xff, 0xff, 0x80, 0x00, 0x00, 0x00};
    static const unsigned char p6_1000[] = {'P', '6', ' ', '1', ' ', '1', ' ', '1', '0', '0', '0', '\t',
                                            0x03, 0xe8, 0x01, 0xf4, 0x00, 0x00};
    CHECK(ppm_parse(p5, sizeof p5, &img) == PPM_OK);
    if (img.rgba) CHECK(img.channels == 1 && img.rgba[0] == 0 && img.rgba[4] == 255);
    ppm_free(&img);
    CHECK(ppm_parse(p6_16, sizeof p6_16, &img) == PPM_OK);
    if (img.rgba) CHECK(img.rgba[0] == 255 && img.rgba[1] == 128 && img.rgba[2] == 0);
    ppm_free(&img);
    CHECK(ppm_parse(p6_1000, sizeof p6_1000, &img) == PPM_OK);
    if (img.rgba) CHECK(img.maxval == 1000 && img.rgba[0] == 255 && img.rgba[1] == 128 && img.rgba[2] == 0);
    ppm_free(&img);
  }
  /* Data after the raster (a second image in the same stream) is ignored. */
  CHECK(parse_text("P3 1 1 255 1 2 3 P3 1 1 255 1 2 3") == PPM_OK);
}

static void test_bad_inputs(void) {
  ppm_image img;
  CHECK(ppm_parse(NULL, 0, &img) == PPM_ERROR_MAGIC);
  CHECK(ppm_parse(NULL, 5, &img) == PPM_ERROR_NULL_POINTER);
  CHECK(ppm_parse((const unsigned char *)"P6", 2, NULL) == PPM_ERROR_NULL_POINTER);
  CHECK(parse_text("") == PPM_ERROR_MAGIC);
  CHECK(parse_text("P") == PPM_ERROR_MAGIC);
  CHECK(parse_text("P7 1 1 255\n") == PPM_ERROR_MAGIC);
  CHECK(parse_text("P1 1 1\n0") == PPM_ERROR_MAGIC);
  CHECK(parse_text("GIF89a") == PPM_ERROR_MAGIC);
  CHECK(parse_text("p6 1 1 255\n") == PPM_ERROR_MAGIC);
  CHECK(parse_text("P6") == PPM_ERROR_TRUNCATED_HEADER);
  CHECK(parse_text("P6 1") == PPM_ERROR_TRUNCATED_HEADER);
  CHECK(parse_text("P6 1 1") == PPM_ERROR_TRUNCATED_HEADER);
  CHECK(parse_text("P6 1 1 ") == PPM_ERROR_TRUNCATED_HEADER);
  CHECK(parse_text("P6 1 1 255") == PPM_ERROR_TRUNCATED_HEADER);
  CHECK(parse_text("P3 1 1 25") == PPM_ERROR_TRUNCATED_HEADER);
  CHECK(parse_text("P6 1 1 # a comment") == PPM_ERROR_TRUNCATED_HEADER);
  CHECK(parse_text("P6 1 1 255\n") == PPM_ERROR_TRUNCATED);
  CHECK(parse_text("P6 1 1 255\n\x01\x02") == PPM_ERROR_TRUNCATED);
  CHECK(parse_text("P6 2 2 65535\n\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c") == PPM_ERROR_TRUNCATED);
  CHECK(parse_text("P3 2 1 255 1 2 3 4 5") == PPM_ERROR_TRUNCATED);
  CHECK(parse_text("P61 1 255\n\x01\x02\x03") == PPM_ERROR_HEADER);
  CHECK(parse_text("P6 -1 1 255\n\x01\x02\x03") == PPM_ERROR_HEADER);
  CHECK(parse_text("P6 1 1 255x\x01\x02\x03") == PPM_ERROR_HEADER);
  CHECK(parse_text("P6 one 1 255\n") == PPM_ERROR_HEADER);
  CHECK(parse_text("P6 1 1 2.5\n\x01\x02\x03") == PPM_ERROR_HEADER);
  CHECK(parse_text("P6 0 1 255\n") == PPM_ERROR_SIZE);
  CHECK(parse_text("P6 1 0 255\n") == PPM_ERROR_SIZE);
  CHECK(parse_text("P6 16385 1 255\n") == PPM_ERROR_SIZE);
  CHECK(parse_text("P6 99999999999999999999999999 1 255\n") == PPM_ERROR_SIZE);
  CHECK(parse_text("P6 16384 16384 255\n") == PPM_ERROR_PIXELS); /* each side fine, over PPM_MAX_PIXELS */
  CHECK(strstr(ppm_result_string(PPM_ERROR_PIXELS), "PPM_MAX_PIXELS") != NULL);
  CHECK(strstr(ppm_result_string(PPM_ERROR_TRUNCATED_HEADER), "truncated header") != NULL);
  /* Huge but allowed dimensions with no raster: refused before any allocation. */
  CHECK(parse_text("P6 8192 8192 255\n") == PPM_ERROR_TRUNCATED);
  CHECK(parse_text("P3 8192 8192 255\n1 2 3") == PPM_ERROR_TRUNCATED);
  CHECK(parse_text("P6 1 1 0\n\x01\x02\x03") == PPM_ERROR_MAXVAL);
  CHECK(parse_text("P6 1 1 65536\n\x01\x02\x03\x04\x05\x06") == PPM_ERROR_MAXVAL);
  CHECK(parse_text("P6 1 1 4294967297\n\x01\x02\x03\x04\x05\x06") == PPM_ERROR_MAXVAL);
  CHECK(parse_text("P5 1 1 10\n\x0b") == PPM_ERROR_SAMPLE);
  CHECK(parse_text("P3 1 1 255 1 2 256") == PPM_ERROR_SAMPLE);
  CHECK(parse_text("P3 2 1 255 1 2 3 x 5 6") == PPM_ERROR_SAMPLE);
  CHECK(parse_text("P3 2 1 255 1 2 3,4 5 6") == PPM_ERROR_SAMPLE);
  errno = 0;
  CHECK(ppm_read_file("this/file/does/not/exist.ppm", &img) == PPM_ERROR_OPEN && img.rgba == NULL);
  CHECK_MSG(errno == ENOENT, "a missing file: errno %d, not ENOENT", errno);
  errno = 0;
  CHECK(ppm_read_file(".", &img) == PPM_ERROR_READ && img.rgba == NULL); /* a directory */
  CHECK_MSG(errno == EISDIR, "a directory: errno %d, not EISDIR", errno);
  /* endless zeros: judged by the first bytes, not read to PPM_MAX_FILE_BYTES */
  CHECK(ppm_read_file("/dev/zero", &img) == PPM_ERROR_MAGIC && img.rgba == NULL);
  CHECK(ppm_read_file(NULL, &img) == PPM_ERROR_NULL_POINTER);
  CHECK(ppm_read_file("x.ppm", NULL) == PPM_ERROR_NULL_POINTER);
  ppm_free(NULL);
}

/* Writes a random image, reads it back; then every proper prefix of the file must be
   refused and every single-byte corruption must fail cleanly or parse. */
static void test_round_trip(void) {
  enum { W = 7, H = 5 };
  unsigned char rgba[W * H * 4];
  const char *dir = getenv("ANISO_TEST_OUT");
  char path[512];
  ppm_image img;
  FILE *f;
  unsigned char file[4096];
  size_t size, n, i;
  unsigned seed = 12345u;

  for (i = 0; i < sizeof rgba; i++) {
    seed = seed * 1103515245u + 12345u;
    rgba[i] = (unsigned char)(seed >> 16);
  }
  snprintf(path, sizeof path, "%s/test_ppm_round_trip.ppm", dir ? dir : ".");
  CHECK(ppm_write_file(path, W, H, rgba, 4, 0) == PPM_OK);
  CHECK(ppm_read_file(path, &img) == PPM_OK);
  CHECK(img.w == W && img.h == H);
  if (img.rgba) {
    int same = 1;
    for (i = 0; i < (size_t)(W * H); i++) {
      same &= img.rgba[i * 4] == rgba[i * 4] && img.rgba[i * 4 + 1] == rgba[i * 4 + 1] &&
              img.rgba[i * 4 + 2] == rgba[i * 4 + 2] && img.rgba[i * 4 + 3] == 255;
    }
    CHECK_MSG(same, "round trip changed a pixel");
  }
  ppm_free(&img);

  /* The same image written from RGB with a padded stride reads back the same. */
  {
    unsigned char rgb[H][W * 3 + 5];
    int x, y, same = 1;
    for (y = 0; y < H; y++)
      for (x = 0; x < W * 3; x++) rgb[y][x] = rgba[(y * W + x / 3) * 4 + x % 3];
    CHECK(ppm_write_file(path, W, H, &rgb[0][0], 3, sizeof rgb[0]) == PPM_OK);
    CHECK(ppm_read_file(path, &img) == PPM_OK);
    for (i = 0; img.rgba && i < (size_t)(W * H * 4); i++) same &= img.rgba[i] == (i % 4 == 3 ? 255 : rgba[i]);
    CHECK_MSG(same, "strided RGB round trip changed a pixel");
    ppm_free(&img);
  }

  f = fopen(path, "rb");
  CHECK(f != NULL);
  if (!f) return;
  size = fread(file, 1, sizeof file, f);
  fclose(f);
  CHECK(size == 11 + W * H * 3); /* "P6\n7 5\n255\n" and the raster */
  for (n = 0; n < size; n++) {
    ppm_result r = ppm_parse(file, n, &img);
    CHECK_MSG(r != PPM_OK, "prefix of %d bytes accepted", (int)n);
    ppm_free(&img);
  }
  for (i = 0; i < size; i++) {
    unsigned char saved = file[i];
    int b;
    for (b = 0; b < 8; b++) {
      file[i] = (unsigned char)(saved ^ (1u << b));
      if (ppm_parse(file, size, &img) == PPM_OK) CHECK(img.rgba != NULL && img.w > 0 && img.h > 0);
      ppm_free(&img);
    }
    file[i] = saved;
  }

  CHECK(ppm_write_file(NULL, W, H, rgba, 4, 0) == PPM_ERROR_NULL_POINTER);
  CHECK(ppm_write_file(path, W, H, NULL, 4, 0) == PPM_ERROR_NULL_POINTER);
  CHECK(ppm_write_file(path, 0, H, rgba, 4, 0) == PPM_ERROR_SIZE);
  CHECK(ppm_write_file(path, W, -1, rgba, 4, 0) == PPM_ERROR_SIZE);
  CHECK(ppm_write_file(path, W, H, rgba, 2, 0) == PPM_ERROR_ARGUMENT);
  CHECK(ppm_write_file("no/such/dir/x.ppm", W, H, rgba, 4, 0) == PPM_ERROR_OPEN);

  /* Reading stops at the declared raster: an image followed by more than
     PPM_MAX_FILE_BYTES of other bytes reads (they are never read). */
  CHECK(ppm_write_file(path, W, H, rgba, 4, 0) == PPM_OK);
  f = fopen(path, "ab");
  CHECK(f != NULL);
  if (f) {
    static unsigned char tail[4096];
    for (n = 0; n < 2 * PPM_MAX_FILE_BYTES / sizeof tail; n++) fwrite(tail, 1, sizeof tail, f);
    fclose(f);
    CHECK(ppm_read_file(path, &img) == PPM_OK && img.w == W && img.h == H);
    ppm_free(&img);
  }
  remove(path);
}

int main(void) {
  int r;
  test_good_inputs();
  test_bad_inputs();
  test_round_trip();
  for (r = PPM_OK; r <= PPM_ERROR_PIXELS; r++) CHECK(strcmp(ppm_result_string((ppm_result)r), "unknown error") != 0);
  return test_summary("test_ppm");
}
