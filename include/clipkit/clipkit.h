/* clipkit's C API (C99; no C++ types): line clipping, polygon clipping,
 * Boolean operations with fill rules, tessellation and scan conversion, in
 * any of the three kernels, on flat arrays. Built into libclipkit.so (SONAME
 * libclipkit.so.<CLIPKIT_C_ABI_VERSION>, only the ck_ symbols exported;
 * pkg-config: clipkit-c). See docs/C_API.md.
 *
 * ERRORS. Every function returns a ck_status. On anything but CK_OK the
 * outputs are untouched (caller buffers) or empty (ck_geometry), and when
 * `err` is not NULL its message says what, where and why (the library's
 * InvalidInput text). No exception, abort or exit crosses this boundary; out
 * of memory is CK_OUT_OF_MEMORY.
 *
 * INPUT GEOMETRY (ck_polygons). Points as 2 * num_points doubles (x0, y0,
 * x1, y1, ...); rings as ranges of points (ring_offsets: num_rings + 1
 * nondecreasing entries, the first 0, the last num_points; a ring is not
 * closed: its last point is not the first again, or if it is, the repeat is
 * dropped); polygons as ranges of rings (polygon_offsets: num_polygons + 1
 * entries, the first 0, the last num_rings; the first ring of a polygon is
 * its outer ring, the others its holes). polygon_offsets may be NULL: one
 * polygon per ring. Each double is converted to the kernel exactly as the
 * C++ API does (float: itself, within [2^-200, 2^200] or 0; fixed: rounded to
 * the grid 2^-frac_bits, within the kernel's range; exact: its exact value).
 *
 * OUTPUT GEOMETRY (ck_geometry, freed by ck_geometry_free). The same layout,
 * plus `grid` (fixed kernel: 2 * num_points grid integers, value = grid /
 * 2^frac_bits, exact) and `text` (when ck_config.text asks for it, any
 * kernel: 2 * num_points NUL-terminated strings, the exact value as "p/q" or
 * as clipkit's decimal form); `xy` always holds the nearest doubles.
 */
#ifndef CLIPKIT_CLIPKIT_H
#define CLIPKIT_CLIPKIT_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#define CK_API
#elif defined(__GNUC__)
#define CK_API __attribute__((visibility("default")))
#else
#define CK_API
#endif

#define CLIPKIT_VERSION_MAJOR 0
#define CLIPKIT_VERSION_MINOR 1
#define CLIPKIT_VERSION_PATCH 0
#define CLIPKIT_VERSION_STRING "0.1.0"
/* Incremented when a change breaks binary compatibility of this API. */
#define CLIPKIT_C_ABI_VERSION 0

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ck_status {
  CK_OK = 0,
  CK_INVALID_INPUT = 1,  /* a value, offset, window or option is not valid */
  CK_LIMIT_EXCEEDED = 2, /* valid, but past a documented work limit */
  CK_OUT_OF_MEMORY = 3,
  CK_INTERNAL_ERROR = 4 /* a bug: please report the input */
} ck_status;

typedef enum ck_kernel { CK_KERNEL_FLOAT = 0, CK_KERNEL_FIXED = 1, CK_KERNEL_EXACT = 2 } ck_kernel;

typedef enum ck_fill_rule {
  CK_FILL_EVEN_ODD = 0,
  CK_FILL_NONZERO = 1,
  CK_FILL_POSITIVE = 2,
  CK_FILL_NEGATIVE = 3,
  CK_FILL_ABS_GEQ_TWO = 4
} ck_fill_rule;

typedef enum ck_boolean_op {
  CK_OP_INTERSECTION = 0,
  CK_OP_UNION = 1,
  CK_OP_DIFFERENCE = 2,
  CK_OP_XOR = 3
} ck_boolean_op;

typedef enum ck_text { CK_TEXT_NONE = 0, CK_TEXT_RATIONAL = 1, CK_TEXT_DECIMAL = 2 } ck_text;

/* Enumerated values travel as int (fields and parameters), so that any value
 * a caller passes is defined behaviour on both sides and an unknown one is
 * CK_INVALID_INPUT. */

/* The kernel and its parameters. NULL where a function takes one: the float
 * kernel. */
typedef struct ck_config {
  int kernel;    /* ck_kernel */
  int frac_bits; /* fixed kernel: grid 2^-frac_bits, 0..24 (default 8 with ck_config_default) */
  int text;      /* ck_text: also fill ck_geometry.text (exact values as text) */
} ck_config;

typedef struct ck_error {
  char message[512]; /* NUL-terminated; cut at 511 bytes */
} ck_error;

typedef struct ck_polygons {
  const double* xy;
  size_t num_points;
  const size_t* ring_offsets; /* num_rings + 1 */
  size_t num_rings;
  const size_t* polygon_offsets; /* num_polygons + 1, or NULL: one polygon per ring */
  size_t num_polygons;
} ck_polygons;

typedef struct ck_geometry {
  double* xy;    /* 2 * num_points, nearest doubles */
  int64_t* grid; /* fixed kernel: 2 * num_points grid integers; else NULL */
  char** text;   /* with ck_config.text: 2 * num_points strings; else NULL */
  size_t num_points;
  size_t* ring_offsets; /* num_rings + 1 */
  size_t num_rings;
  size_t* polygon_offsets; /* num_polygons + 1 */
  size_t num_polygons;
  uint32_t* triangles; /* ck_triangulate: 3 * num_triangles point indices, counter-clockwise */
  size_t num_triangles;
  int frac_bits;
} ck_geometry;

/* "0.1.0": the library's version (compare with CLIPKIT_VERSION_STRING). */
CK_API const char* ck_version(void);
/* CLIPKIT_C_ABI_VERSION of the library. */
CK_API int ck_abi_version(void);
/* { CK_KERNEL_FLOAT, 8, CK_TEXT_NONE } */
CK_API ck_config ck_config_default(void);
/* Frees what a function put into g (safe on a zeroed or freed geometry) and zeroes it. */
CK_API void ck_geometry_free(ck_geometry* g);

/* Liang-Barsky clipping of n segments (4 doubles each: x0 y0 x1 y1) against
 * the closed window {xmin, ymin, xmax, ymax}. out (4n doubles; may be seg)
 * receives each kept segment (rounded to doubles for the fixed and exact
 * kernels), status[i] 0 rejected, 1 accepted whole, 2 clipped. */
CK_API ck_status ck_clip_segments(const ck_config* config, const double* seg, size_t n,
                                  const double window[4], double* out, uint8_t* status,
                                  ck_error* err);

/* Each polygon clipped against the window {xmin, ymin, xmax, ymax}: valid
 * polygons (holes included), concave ones split into their pieces (see
 * docs/ALGORITHMS.md, polygon clipping); out receives the pieces of all
 * polygons in canonical order, always a valid polygon set: polygons that
 * overlap or touch inside the window are merged (their union). */
CK_API ck_status ck_clip_polygons(const ck_config* config, const ck_polygons* in,
                                  const double window[4], ck_geometry* out, ck_error* err);

/* The Boolean operation op (ck_boolean_op) of a's region under fill_a and
 * b's under fill_b (ck_fill_rule):
 * valid polygons (outer rings counter-clockwise, holes clockwise). */
CK_API ck_status ck_boolean(const ck_config* config, int op, const ck_polygons* a, int fill_a,
                            const ck_polygons* b, int fill_b, ck_geometry* out, ck_error* err);

/* The region of the rings under fill, triangulated: out gets the points and
 * the triangles (no rings or polygons). */
CK_API ck_status ck_triangulate(const ck_config* config, const ck_polygons* in, int fill,
                                ck_geometry* out, ck_error* err);

/* Scan conversion of the rings under fill into a width x height coverage
 * mask supplied by the caller (width * height bytes, row-major from the
 * bottom row: pixel (i, j) at j * width + i; 1 covered, 0 not), pixel centres
 * at half-integers, the bottom-left tie rule. Fixed kernel: coordinates in
 * pixels, rounded to 2^-frac_bits (the subpixel grid). */
CK_API ck_status ck_scan_convert(const ck_config* config, const ck_polygons* in, int fill,
                                 int width, int height, uint8_t* mask, ck_error* err);

#ifdef __cplusplus
}
#endif

#endif /* CLIPKIT_CLIPKIT_H */
