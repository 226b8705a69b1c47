/* Which pixel-centre tie rule does Mesa's llvmpipe apply in OpenGL window
 * coordinates? Renders a square [1.5, 5.5]^2 (two triangles whose edges run
 * through pixel centres) into an 8x8 OSMesa buffer and prints the covered
 * pixels, top row first. docs/ALGORITHMS.md section 18 reads the answer.
 * Not part of the build (needs libosmesa6-dev):
 *   gcc bench/llvmpipe_tie_probe.c -o /tmp/probe $(pkg-config --cflags --libs osmesa) -lGL
 *   LP_NUM_THREADS=0 /tmp/probe
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
enum { W = 8, H = 8 };
static unsigned char buf[W * H * 4];
static void show(const char* what) {
  unsigned char px[W * H * 4];
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
  printf("%s (row 7 at top, pixel (i,j) centre (i+.5,j+.5))\n", what);
  for (int j = H - 1; j >= 0; --j) {
    printf("  %d ", j);
    for (int i = 0; i < W; ++i) putchar(px[(j * W + i) * 4] ? '#' : '.');
    putchar('\n');
  }
}
static void tri(float ax, float ay, float bx, float by, float cx, float cy) {
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glVertex2f(ax, ay);
  glVertex2f(bx, by);
  glVertex2f(cx, cy);
  glEnd();
  glFinish();
}
int main(void) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
    puts("no ctx");
    return 1;
  }
  printf("renderer: %s\n", (const char*)glGetString(GL_RENDERER));
  glViewport(0, 0, W, H);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glClearColor(0, 0, 0, 0);
  glColor3f(1, 1, 1);
  /* axis-aligned rectangle with all four edges through pixel centres: 1.5..5.5 */
  tri(1.5f, 1.5f, 5.5f, 1.5f, 5.5f, 5.5f);
  show("lower-right triangle, edges x=5.5 (right), y=1.5 (bottom), diagonal");
  tri(1.5f, 1.5f, 5.5f, 5.5f, 1.5f, 5.5f);
  show("upper-left triangle, edges x=1.5 (left), y=5.5 (top), diagonal");
  tri(1.5f, 1.5f, 5.5f, 1.5f, 5.5f, 5.5f);
  glBegin(GL_TRIANGLES);
  glVertex2f(1.5f, 1.5f);
  glVertex2f(5.5f, 5.5f);
  glVertex2f(1.5f, 5.5f);
  glEnd();
  glFinish();
  show("both (the square 1.5..5.5)");
  OSMesaDestroyContext(ctx);
  return 0;
}
