/* The C API (include/clipkit/clipkit.h), compiled as C99 and linked against
 * libclipkit.so: every operation in every kernel on small cases with known
 * answers, the exact text output, and the error contract (status, message,
 * outputs untouched or empty). */
#define _POSIX_C_SOURCE 200809L /* fork, waitpid, setrlimit */
#include <clipkit/clipkit.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define CK_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CK_TEST_UNDER_ASAN 1
#endif
#endif

static int failures = 0, checks = 0;
#define CHECK(cond)                                                            \
  do {                                                                         \
    ++checks;                                                                  \
    if (!(cond)) {                                                             \
      ++failures;                                                              \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                          \
  } while (0)

static ck_config kernel(ck_kernel k) {
  ck_config c = ck_config_default();
  c.kernel = k;
  return c;
}

/* Signed area of every ring of g (shoelace, in doubles). */
static double area(const ck_geometry* g) {
  double a = 0;
  size_t r, i;
  for (r = 0; r < g->num_rings; ++r) {
    size_t b = g->ring_offsets[r], e = g->ring_offsets[r + 1];
    for (i = b; i < e; ++i) {
      size_t j = i + 1 == e ? b : i + 1;
      a += g->xy[2 * i] * g->xy[2 * j + 1] - g->xy[2 * j] * g->xy[2 * i + 1];
    }
  }
  return a / 2;
}

static double triangle_area(const ck_geometry* g) {
  double a = 0;
  size_t t;
  for (t = 0; t < g->num_triangles; ++t) {
    const double* p = g->xy + 2 * g->triangles[3 * t];
    const double* q = g->xy + 2 * g->triangles[3 * t + 1];
    const double* r = g->xy + 2 * g->triangles[3 * t + 2];
    a += ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])) / 2;
  }
  return a;
}

static void test_version(void) {
  CHECK(strcmp(ck_version(), CLIPKIT_VERSION_STRING) == 0);
  CHECK(ck_abi_version() == CLIPKIT_C_ABI_VERSION);
}

static void test_segments(void) {
  const double seg[12] = {-1, 0.5, 2, 0.5, 0.25, 0.25, 0.75, 0.5, 2, 2, 3, 3};
  const double window[4] = {0, 0, 1, 1};
  ck_kernel k;
  for (k = CK_KERNEL_FLOAT; k <= CK_KERNEL_EXACT; ++k) {
    ck_config c = kernel(k);
    double out[12];
    uint8_t status[3] = {9, 9, 9};
    ck_error err;
    CHECK(ck_clip_segments(&c, seg, 3, window, out, status, &err) == CK_OK);
    CHECK(status[0] == 2 && status[1] == 1 && status[2] == 0);
    CHECK(out[0] == 0 && out[1] == 0.5 && out[2] == 1 && out[3] == 0.5);
    CHECK(out[4] == 0.25 && out[5] == 0.25 && out[6] == 0.75 && out[7] == 0.5);
    CHECK(err.message[0] == '\0');
  }
  {
    /* In place, float kernel by default (NULL config). */
    double io[4] = {0.5, -1, 0.5, 3};
    uint8_t st = 9;
    CHECK(ck_clip_segments(NULL, io, 1, window, io, &st, NULL) == CK_OK);
    CHECK(st == 2 && io[0] == 0.5 && io[1] == 0 && io[2] == 0.5 && io[3] == 1);
  }
}

/* A U (concave) whose prongs the window cuts into two pieces. */
static const double u_xy[16] = {0, 0, 3, 0, 3, 3, 2, 3, 2, 1, 1, 1, 1, 3, 0, 3};
static const size_t u_rings[2] = {0, 8};

static void test_clip_polygons(void) {
  const ck_polygons in = {u_xy, 8, u_rings, 1, NULL, 0};
  const double window[4] = {0, 2, 3, 4};
  ck_kernel k;
  for (k = CK_KERNEL_FLOAT; k <= CK_KERNEL_EXACT; ++k) {
    ck_config c = kernel(k);
    ck_geometry g;
    memset(&g, 0, sizeof g);
    c.text = CK_TEXT_RATIONAL;
    CHECK(ck_clip_polygons(&c, &in, window, &g, NULL) == CK_OK);
    CHECK(g.num_polygons == 2);
    CHECK(g.num_rings == 2);
    CHECK(g.polygon_offsets != NULL && g.polygon_offsets[2] == 2);
    CHECK(fabs(area(&g) - 2) == 0);
    CHECK(g.text != NULL);
    if (g.text != NULL) CHECK(strcmp(g.text[1], "2") == 0 || strcmp(g.text[1], "3") == 0);
    CHECK((k == CK_KERNEL_FIXED) == (g.grid != NULL));
    if (g.grid != NULL) CHECK(g.grid[0] == (int64_t)(g.xy[0] * 256) && g.frac_bits == 8);
    ck_geometry_free(&g);
    CHECK(g.xy == NULL && g.num_points == 0);
  }
}

/* Two polygons that overlap inside the window: merged into their union (one
 * polygon of area 7), never two overlapping pieces. */
static void test_clip_polygons_merges_overlaps(void) {
  const double sq[16] = {0, 0, 2, 0, 2, 2, 0, 2, 1, 1, 3, 1, 3, 3, 1, 3};
  const size_t r[3] = {0, 4, 8};
  const ck_polygons in = {sq, 8, r, 2, NULL, 0};
  const double window[4] = {0, 0, 4, 4};
  ck_kernel k;
  for (k = CK_KERNEL_FLOAT; k <= CK_KERNEL_EXACT; ++k) {
    ck_config c = kernel(k);
    ck_geometry g;
    memset(&g, 0, sizeof g);
    CHECK(ck_clip_polygons(&c, &in, window, &g, NULL) == CK_OK);
    CHECK(g.num_polygons == 1);
    CHECK(g.num_rings == 1);
    CHECK(g.num_points == 8);
    CHECK(fabs(area(&g) - 7) == 0);
    ck_geometry_free(&g);
  }
}

static void test_boolean(void) {
  const double sq[16] = {0, 0, 2, 0, 2, 2, 0, 2, 1, 1, 3, 1, 3, 3, 1, 3};
  const size_t r[2] = {0, 4};
  const ck_polygons a = {sq, 4, r, 1, NULL, 0}, b = {sq + 8, 4, r, 1, NULL, 0};
  const double want[4] = {1, 7, 3, 6};
  ck_kernel k;
  int op;
  for (k = CK_KERNEL_FLOAT; k <= CK_KERNEL_EXACT; ++k) {
    for (op = CK_OP_INTERSECTION; op <= CK_OP_XOR; ++op) {
      ck_config c = kernel(k);
      ck_geometry g;
      memset(&g, 0, sizeof g);
      CHECK(ck_boolean(&c, (ck_boolean_op)op, &a, CK_FILL_EVEN_ODD, &b, CK_FILL_NONZERO, &g,
                       NULL) == CK_OK);
      CHECK(area(&g) == want[op]);
      ck_geometry_free(&g);
    }
  }
}

static void test_triangulate(void) {
  /* A square with a square hole: n + 2h - 2 = 8 triangles. */
  const double xy[16] = {0, 0, 4, 0, 4, 4, 0, 4, 1, 1, 1, 3, 3, 3, 3, 1};
  const size_t rings[3] = {0, 4, 8};
  const ck_polygons in = {xy, 8, rings, 2, NULL, 0};
  ck_kernel k;
  for (k = CK_KERNEL_FLOAT; k <= CK_KERNEL_EXACT; ++k) {
    ck_config c = kernel(k);
    ck_geometry g;
    memset(&g, 0, sizeof g);
    CHECK(ck_triangulate(&c, &in, CK_FILL_EVEN_ODD, &g, NULL) == CK_OK);
    CHECK(g.num_triangles == 8);
    CHECK(g.num_points == 8);
    CHECK(triangle_area(&g) == 12);
    ck_geometry_free(&g);
  }
}

static void test_scan_convert(void) {
  const double xy[8] = {1, 1, 3, 1, 3, 3, 1, 3};
  const size_t rings[2] = {0, 4};
  const ck_polygons in = {xy, 4, rings, 1, NULL, 0};
  ck_kernel k;
  for (k = CK_KERNEL_FLOAT; k <= CK_KERNEL_EXACT; ++k) {
    ck_config c = kernel(k);
    uint8_t mask[16];
    int i, j, covered = 0, right = 1;
    memset(mask, 7, sizeof mask);
    CHECK(ck_scan_convert(&c, &in, CK_FILL_NONZERO, 4, 4, mask, NULL) == CK_OK);
    for (j = 0; j < 4; ++j)
      for (i = 0; i < 4; ++i) {
        const int inside = i >= 1 && i <= 2 && j >= 1 && j <= 2;
        covered += mask[j * 4 + i];
        if (mask[j * 4 + i] != inside) right = 0;
      }
    CHECK(covered == 4 && right);
  }
}

static void test_errors(void) {
  const double window[4] = {0, 0, 1, 1};
  ck_error err;
  ck_geometry g;
  uint8_t mask[4] = {5, 5, 5, 5};
  double bad_xy[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  size_t rings[2] = {0, 4};
  ck_polygons in = {bad_xy, 4, rings, 1, NULL, 0};
  ck_config c = ck_config_default();
  memset(&g, 0, sizeof g);
  bad_xy[2] = NAN;
  CHECK(ck_clip_polygons(NULL, &in, window, &g, &err) == CK_INVALID_INPUT);
  CHECK(strstr(err.message, "point 1 x") != NULL);
  CHECK(g.xy == NULL && g.num_polygons == 0);
  bad_xy[2] = 1;
  rings[1] = 5; /* past num_points */
  CHECK(ck_triangulate(NULL, &in, CK_FILL_EVEN_ODD, &g, &err) == CK_INVALID_INPUT);
  CHECK(strstr(err.message, "ring_offsets") != NULL);
  rings[1] = 4;
  c.kernel = (ck_kernel)7;
  CHECK(ck_triangulate(&c, &in, CK_FILL_EVEN_ODD, &g, &err) == CK_INVALID_INPUT);
  CHECK(strstr(err.message, "kernel 7") != NULL);
  c.kernel = CK_KERNEL_FIXED;
  c.frac_bits = 99;
  CHECK(ck_triangulate(&c, &in, CK_FILL_EVEN_ODD, &g, &err) == CK_INVALID_INPUT);
  CHECK(strstr(err.message, "frac_bits 99") != NULL);
  CHECK(ck_triangulate(NULL, &in, (ck_fill_rule)9, &g, &err) == CK_INVALID_INPUT);
  CHECK(ck_scan_convert(NULL, &in, CK_FILL_NONZERO, 0, 2, mask, &err) == CK_INVALID_INPUT);
  CHECK(mask[0] == 5 && mask[3] == 5);
  CHECK(ck_boolean(NULL, (ck_boolean_op)4, &in, CK_FILL_EVEN_ODD, &in, CK_FILL_EVEN_ODD, &g,
                   &err) == CK_INVALID_INPUT);
  CHECK(ck_clip_polygons(NULL, NULL, window, &g, &err) == CK_INVALID_INPUT);
  CHECK(ck_clip_polygons(NULL, &in, window, NULL, NULL) == CK_INVALID_INPUT);
  {
    const double inverted[4] = {1, 0, 0, 1};
    double seg[4] = {0, 0, 1, 1};
    uint8_t st = 9;
    CHECK(ck_clip_segments(NULL, seg, 1, inverted, seg, &st, &err) == CK_INVALID_INPUT);
    CHECK(st == 9 && seg[2] == 1);
  }
  CHECK(g.xy == NULL && g.triangles == NULL);
  ck_geometry_free(&g);
  ck_geometry_free(NULL);
}

/* Out of memory is a status: in a child process whose address space is
 * limited to what it uses plus 64 MiB, the union of two combs of 1,500 teeth
 * (2.25 million crossings, gigabytes of work) returns CK_OUT_OF_MEMORY with
 * a message, and the process goes on (frees the empty result, exits 0).
 * Not under ASan, whose shadow memory needs terabytes of address space. */
#ifndef CK_TEST_UNDER_ASAN
static int oom_child(void) {
  enum { teeth = 1500 };
  const size_t n = 2 * teeth + 2;
  double* xy = malloc(2 * 2 * n * sizeof(double));
  size_t t, k = 0;
  unsigned long pages = 0;
  FILE* statm;
  struct rlimit lim;
  ck_geometry g;
  ck_error err;
  ck_status st;
  size_t ring_a[2], ring_b[2];
  ck_polygons a, b;
  if (!xy) return 2;
  /* Comb A: teeth pointing up, spaced 2 apart in x; comb B: the same comb
   * turned by 90 degrees, so every tooth of A crosses every tooth of B. */
  for (t = 0; t < teeth; ++t) {
    xy[k++] = 2.0 * t;
    xy[k++] = 0;
    xy[k++] = 2.0 * t + 1;
    xy[k++] = 4.0 * teeth;
  }
  xy[k++] = 2.0 * teeth;
  xy[k++] = -1;
  xy[k++] = 0;
  xy[k++] = -1;
  for (t = 0; t < teeth; ++t) {
    xy[k++] = 0;
    xy[k++] = 2.0 * t + 0.5;
    xy[k++] = 4.0 * teeth;
    xy[k++] = 2.0 * t + 1.5;
  }
  xy[k++] = -1;
  xy[k++] = 2.0 * teeth;
  xy[k++] = -1;
  xy[k++] = 0;
  ring_a[0] = 0;
  ring_a[1] = n;
  ring_b[0] = 0;
  ring_b[1] = n;
  a.xy = xy;
  a.num_points = n;
  a.ring_offsets = ring_a;
  a.num_rings = 1;
  a.polygon_offsets = NULL;
  a.num_polygons = 0;
  b = a;
  b.xy = xy + 2 * n;
  b.ring_offsets = ring_b;
  statm = fopen("/proc/self/statm", "r");
  if (!statm || fscanf(statm, "%lu", &pages) != 1) return 2;
  fclose(statm);
  lim.rlim_cur = lim.rlim_max = (rlim_t)pages * (rlim_t)sysconf(_SC_PAGESIZE) + (64u << 20);
  if (setrlimit(RLIMIT_AS, &lim) != 0) return 2;
  memset(&g, 0, sizeof g);
  st = ck_boolean(NULL, CK_OP_UNION, &a, CK_FILL_NONZERO, &b, CK_FILL_NONZERO, &g, &err);
  ck_geometry_free(&g);
  if (st != CK_OUT_OF_MEMORY || strstr(err.message, "memory") == NULL) {
    fprintf(stderr, "oom child: status %d, message '%s'\n", (int)st, err.message);
    return 1;
  }
  return 0;
}

static void test_out_of_memory(void) {
  int wstatus = 0;
  const pid_t pid = fork();
  CHECK(pid >= 0);
  if (pid == 0) _exit(oom_child());
  CHECK(waitpid(pid, &wstatus, 0) == pid);
  CHECK(WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0);
}
#else
static void test_out_of_memory(void) {}
#endif

int main(void) {
  test_version();
  test_segments();
  test_clip_polygons();
  test_clip_polygons_merges_overlaps();
  test_boolean();
  test_triangulate();
  test_scan_convert();
  test_errors();
  test_out_of_memory();
  if (failures != 0) {
    fprintf(stderr, "test_capi: %d of %d checks failed\n", failures, checks);
    return 1;
  }
  printf("test_capi: all %d checks passed\n", checks);
  return 0;
}
