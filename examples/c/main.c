/* clipkit from C: clip a segment and intersect two squares with the exact
 * kernel, through the installed libclipkit.so (pkg-config clipkit-c):
 *   cc main.c $(pkg-config --cflags --libs clipkit-c) -o clip_c */
#include <clipkit/clipkit.h>

#include <stdio.h>

int main(void) {
  const double window[4] = {0, 0, 2, 2};
  double seg[4] = {-1, 1, 3, 1};
  uint8_t status;
  ck_error err;
  if (ck_clip_segments(NULL, seg, 1, window, seg, &status, &err) != CK_OK) {
    fprintf(stderr, "clip: %s\n", err.message);
    return 1;
  }
  printf("clipped (%g, %g) -> (%g, %g)\n", seg[0], seg[1], seg[2], seg[3]);

  const double xy[16] = {0, 0, 3, 0, 3, 3, 0, 3, 1, 1, 4, 1, 4, 4, 1, 4};
  const size_t rings[2] = {0, 4};
  const ck_polygons a = {xy, 4, rings, 1, NULL, 0}, b = {xy + 8, 4, rings, 1, NULL, 0};
  ck_config exact = ck_config_default();
  exact.kernel = CK_KERNEL_EXACT;
  exact.text = CK_TEXT_RATIONAL;
  ck_geometry g = {0};
  if (ck_boolean(&exact, CK_OP_INTERSECTION, &a, CK_FILL_EVEN_ODD, &b, CK_FILL_EVEN_ODD, &g,
                 &err) != CK_OK) {
    fprintf(stderr, "boolean: %s\n", err.message);
    return 1;
  }
  printf("intersection: %zu polygon(s), first point (%s, %s)\n", g.num_polygons, g.text[0],
         g.text[1]);
  ck_geometry_free(&g);
  return 0;
}
