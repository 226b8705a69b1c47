// Chapter 3 of the demo report: the seed's bitmap program (glRasterPos2f,
// glBitmap, GL_XOR), reproduced on clipkit's framebuffer; writes
// DIR/bitmap-0.png, bitmap-1.png and bitmap-2.png.
#include "clipkit/raster/bitmap.hpp"
#include "report.hpp"

namespace clipkit::cli {
void chapter_bitmaps(Report& r, const DemoOptions& opt) {
  r.begin_chapter("bitmaps", "Bitmaps and logic operations: the seed's program");
  std::string& h = r.html();
  h += "<p>The seed's OpenGL program, run on clipkit's RGBA8 framebuffer "
       "(<code>raster/bitmap.hpp</code>): a 500&times;500 window cleared to yellow, "
       "<code>gluOrtho2D(0, 500, 0, 500)</code>, logic op <code>GL_XOR</code>, and a "
       "64&times;64 bitmap built by <code>check[i*8+j] = wb[(i/8+j)%2]</code> with "
       "<code>wb = {0x00, 0xff}</code>: 64 rows of 8 bytes, row <i>i</i> counted from the "
       "bottom, bits most-significant first, so bit (<i>r</i>, <i>c</i>) is set when "
       "&lfloor;<i>r</i>/8&rfloor; + &lfloor;<i>c</i>/8&rfloor; is odd &mdash; a checkerboard of "
       "8&times;8 squares whose lower-left square is clear.</p>\n"
       "<p><b>How glRasterPos2f(0.0, 0.0) and glBitmap(64, 64, 0, 0, 0, 0, check) produce "
       "it.</b> <code>glRasterPos2f</code> sends the point (0, 0) through the modelview and "
       "projection matrices and the viewport like a vertex: with gluOrtho2D(0, 500, 0, 500) "
       "and a 500&times;500 viewport it lands at window position (0, 0), the lower-left "
       "corner; it is inside the view volume, so the raster position is valid, and the "
       "current colour (red, from glColor3f(1, 0, 0)) is latched as the raster colour. "
       "<code>glBitmap(w, h, xorig, yorig, xmove, ymove, bits)</code> then puts the bitmap's "
       "lower-left corner at (&lfloor;x<sub>r</sub> &minus; xorig&rfloor;, "
       "&lfloor;y<sub>r</sub> &minus; yorig&rfloor;) = (0, 0) and produces a fragment for "
       "every 1-bit, in the raster colour; 0-bits leave their pixels alone. Each fragment "
       "goes through the logic op: XOR of red (255, 0, 0, 255) into yellow (255, 255, 0, 255) "
       "gives (0, 255, 0, 0), green (with alpha 0, which an RGB window does not show). "
       "Afterwards the raster position moves by (xmove, ymove) = (0, 0): it stays put.</p>\n"
       "<p><b>The mouse.</b> A click at window (x, y) draws the bitmap again at the current "
       "raster position &mdash; XOR twice restores every pixel, so the board is erased &mdash; "
       "then <code>glRasterPos2i(x, ww &minus; y)</code> (GLUT counts y from the top, OpenGL "
       "from the bottom) and draws it there. The seed declares <code>int ww;</code> without "
       "setting it; with ww = 0 every click with y &gt; 0 gives an invalid raster position "
       "and the draws are ignored. Here ww = 500, the window height, as intended.</p>\n";
  const std::vector<raster::Framebuffer> states = raster::seed_bitmap_states();
  static constexpr const char* kCaption[] = {
      "bitmap-0.png: after the first display (board at (0, 0))",
      "bitmap-1.png: after a click at (100, 100): board at (100, 400)",
      "bitmap-2.png: then a click at (130, 120): board at (130, 380)"};
  h += "<div class=\"grid grid3\">";
  for (std::size_t i = 0; i < states.size(); ++i) {
    const std::string name = "bitmap-" + std::to_string(i) + ".png";
    const std::string svg = png_svg(opt, name, states[i], 250, 250);
    h += figure(svg, kCaption[i]);
  }
  h += "</div>\n<p class=\"note\">The images are written next to this page as PNG (RGB) and "
       "embedded here. Tests: tests/unit/test_raster_bitmap.cpp checks the three states "
       "pixel by pixel.</p>\n";
  r.end_chapter();
}

}  // namespace clipkit::cli
