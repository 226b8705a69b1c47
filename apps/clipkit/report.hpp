// The HTML report written by `clipkit demo`: one self-contained page (inline
// CSS and SVG, no external resources). Each chapter is a function that
// appends its section to a Report and records its oracle-agreement rows;
// cmd_demo.cpp lists the chapters in order.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "clipkit/raster/framebuffer.hpp"

namespace clipkit::cli {

struct DemoOptions {
  std::string out_dir;
  long cases = 2000;       // random cases per checked family
  std::uint64_t seed = 1;  // generator seed (deterministic output)
  int frac_bits = 8;       // fixed kernel grid: 2^-8
};

// One row of an "agreement with the exact oracle" table.
struct AgreementRow {
  std::string check;      // e.g. "segment / rectangle"
  std::string kernel;     // float, fixed, exact
  std::string algorithm;  // e.g. liang-barsky
  long checked = 0;       // cases run and compared
  long skipped = 0;       // inputs outside this kernel's domain after conversion
  long status_mismatches = 0;
  long endpoint_mismatches = 0;
  long param_mismatches = -1;         // exact kernel only (-1: not checked)
  double max_ulps = -1;               // float kernel only: max endpoint error in ulps of M
  std::vector<std::string> examples;  // the first disagreements, with a reproducer

  long mismatches() const {
    return status_mismatches + endpoint_mismatches + (param_mismatches > 0 ? param_mismatches : 0);
  }
};

class Report {
 public:
  // Starts a numbered chapter: <section id=...><h2>N. title</h2>.
  void begin_chapter(std::string_view id, std::string_view title);
  void end_chapter();
  // The current chapter's number (1-based), for numbering subsections.
  int chapter_number() const { return static_cast<int>(toc_.size()); }
  std::string& html() { return body_; }
  void add_agreement(AgreementRow row) { rows_.push_back(std::move(row)); }
  const std::vector<AgreementRow>& agreement() const { return rows_; }
  long total_mismatches() const;
  long total_checked() const;
  // The whole page.
  std::string page(const DemoOptions& opt) const;

 private:
  struct Entry {
    std::string id, title;
  };
  std::vector<Entry> toc_;
  std::string body_;
  std::vector<AgreementRow> rows_;
};

std::string html_escape(std::string_view s);

// Appends an agreement table (the rows given) to the report.
void append_agreement_table(Report& r, const std::vector<AgreementRow>& rows);

// An SVG figure in world coordinates (y up), scaled to a pixel width.
class Svg {
 public:
  struct Pt {
    double x, y;
  };
  Svg(double x0, double y0, double x1, double y1, double width_px);
  void line(Pt a, Pt b, std::string_view cls);
  void rect(double x0, double y0, double x1, double y1, std::string_view cls);
  void polygon(const std::vector<Pt>& pts, std::string_view cls);
  void dot(Pt p, double r_px, std::string_view cls);
  // Text at p offset by (dx, dy) pixels (dy > 0 is down).
  void text(Pt p, std::string_view s, std::string_view cls, double dx = 0, double dy = 0,
            std::string_view anchor = "start");
  // An extra SVG element verbatim (already escaped).
  void raw(std::string_view s) { body_ += s; }
  std::string str(std::string_view label) const;  // <svg ...> with role/aria-label
  double sx(double x) const;
  double sy(double y) const;

 private:
  double x0_, y0_, x1_, y1_, scale_, pad_ = 8;
  std::string body_;
};

// A figure: <figure> with the SVG and a caption (caption HTML, not escaped).
std::string figure(const std::string& svg, std::string_view caption_html,
                   std::string_view cls = "");

// Writes fb to DIR/name (PNG, RGB: no alpha) and returns an SVG element that
// embeds it (base64), shown at w x h CSS pixels without smoothing.
// CliError naming the path when writing or reading back fails.
std::string png_svg(const DemoOptions& opt, const std::string& name, const raster::Framebuffer& fb,
                    int w, int h);

// "float", "fixed (F = 8)", "exact".
std::string kernel_label(KernelId k, int F);

// Chapters.
void chapter_line_clipping(Report& r, const DemoOptions& opt);
void chapter_polygon_clipping(Report& r, const DemoOptions& opt);
void chapter_tessellation(Report& r, const DemoOptions& opt);
void chapter_boolean(Report& r, const DemoOptions& opt);
void chapter_bitmaps(Report& r, const DemoOptions& opt);
void chapter_rasterization(Report& r, const DemoOptions& opt);
void chapter_pipeline(Report& r, const DemoOptions& opt);

}  // namespace clipkit::cli
