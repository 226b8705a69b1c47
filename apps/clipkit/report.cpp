#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "clipkit/io/image.hpp"

namespace clipkit::cli {
namespace {

constexpr const char* kStyle = R"(
:root { --ink: #1f2933; --muted: #52606d; --rule: #d9e2ec; --accent: #2b6cb0; --bad: #c53030; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.55 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
       color: var(--ink); background: #fbfcfd; }
main { max-width: 1120px; margin: 0 auto; padding: 24px 32px 64px; }
h1 { font-size: 28px; margin: 8px 0 4px; }
h2 { font-size: 22px; margin: 40px 0 8px; padding-bottom: 4px; border-bottom: 2px solid var(--rule); }
h3 { font-size: 17px; margin: 28px 0 6px; }
p { max-width: 820px; margin: 8px 0; }
.sub { color: var(--muted); margin-top: 0; }
nav ol { margin: 4px 0; padding-left: 22px; }
a { color: var(--accent); }
code, .mono { font-family: ui-monospace, "SFMono-Regular", Menlo, Consolas, monospace; font-size: 13px; }
.grid { display: grid; gap: 14px; margin: 12px 0; }
.grid3 { grid-template-columns: repeat(3, 1fr); }
.grid2 { grid-template-columns: repeat(2, 1fr); }
.rowlabel { writing-mode: vertical-rl; transform: rotate(180deg); text-align: center;
            font-weight: 600; color: var(--muted); }
.grid3l { grid-template-columns: 28px repeat(3, 1fr); align-items: center; }
.colhead { text-align: center; font-weight: 600; color: var(--muted); }
figure { margin: 0; background: #fff; border: 1px solid var(--rule); border-radius: 6px; padding: 6px; }
figure svg { display: block; width: 100%; height: auto; }
figcaption { font-size: 13px; color: var(--muted); padding: 4px 4px 2px; }
table { border-collapse: collapse; margin: 10px 0 6px; font-size: 13px; background: #fff; }
th, td { border: 1px solid var(--rule); padding: 4px 8px; text-align: left; vertical-align: top; }
th { background: #f0f4f8; font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.ok { color: #276749; }
td.bad { color: var(--bad); font-weight: 700; }
.examples { font-size: 12px; color: var(--bad); }
.note { font-size: 13px; color: var(--muted); }
svg .win { fill: #ebf4ff; stroke: #2b6cb0; stroke-width: 1.6; }
svg .ext { stroke: #9fb3c8; stroke-width: 1; stroke-dasharray: 4 3; fill: none; }
svg .in { stroke: #7b8794; stroke-width: 1.4; stroke-dasharray: 5 4; fill: none; }
svg .out { stroke: #c53030; stroke-width: 3.2; stroke-linecap: round; fill: none; }
svg .end { fill: #3e4c59; }
svg .cut { fill: #c53030; }
svg .par { fill: #fff; stroke: #2b6cb0; stroke-width: 1.5; }
svg .lbl { font: 12px system-ui, sans-serif; fill: #1f2933; }
svg .code { font: 11px ui-monospace, Menlo, Consolas, monospace; fill: #829ab1; }
svg .plab { font: 11px system-ui, sans-serif; fill: #2b6cb0; }
svg .title { font: 600 12px system-ui, sans-serif; fill: #52606d; }
svg .pin { fill: none; stroke: #7b8794; stroke-width: 1.2; stroke-dasharray: 5 4; }
svg .raw { fill: rgba(197, 48, 48, 0.15); fill-rule: evenodd; stroke: #c53030; stroke-width: 2; }
svg .piece0 { fill: rgba(197, 48, 48, 0.25); stroke: #c53030; stroke-width: 2; }
svg .piece1 { fill: rgba(47, 133, 90, 0.25); stroke: #2f855a; stroke-width: 2; }
svg .piece2 { fill: rgba(107, 70, 193, 0.25); stroke: #6b46c1; stroke-width: 2; }
svg .hole { fill: #fff; stroke: #c53030; stroke-width: 1.5; }
svg .pxg { fill: #fff; stroke: #d9e2ec; stroke-width: 0.6; }
svg .px0 { fill: rgba(197, 48, 48, 0.55); stroke: #d9e2ec; stroke-width: 0.6; }
svg .px1 { fill: rgba(47, 133, 90, 0.55); stroke: #d9e2ec; stroke-width: 0.6; }
svg .px2 { fill: rgba(43, 108, 176, 0.55); stroke: #d9e2ec; stroke-width: 0.6; }
svg .pxbad { fill: #1f2933; }
svg .pxmiss { fill: #fff; stroke: #c53030; stroke-width: 2; }
svg .ctr { fill: #9fb3c8; }
)";

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

}  // namespace

std::string html_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void Report::begin_chapter(std::string_view id, std::string_view title) {
  toc_.push_back({std::string(id), std::string(title)});
  body_ += "<section id=\"" + html_escape(id) + "\">\n<h2>" + std::to_string(toc_.size()) + ". " +
           html_escape(title) + "</h2>\n";
}

void Report::end_chapter() {
  body_ += "</section>\n";
}

long Report::total_mismatches() const {
  long n = 0;
  for (const auto& r : rows_) n += r.mismatches() + (r.max_ulps > 4 ? 1 : 0);
  return n;
}

long Report::total_checked() const {
  long n = 0;
  for (const auto& r : rows_) n += r.checked;
  return n;
}

std::string Report::page(const DemoOptions& opt) const {
  std::string p = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  p += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  p += "<title>clipkit demo: the pipeline, kernel by kernel</title>\n<style>";
  p += kStyle;
  p += "</style>\n</head>\n<body>\n<main>\n";
  p += "<h1>clipkit: the pipeline, kernel by kernel</h1>\n";
  p += "<p class=\"sub\">Generated by <code>clipkit demo --cases " + std::to_string(opt.cases) +
       " --seed " + std::to_string(opt.seed) +
       "</code>. Every figure is computed by the library in three number kernels: "
       "<b>float</b> (doubles, exact predicates, rounded constructions), <b>fixed</b> (int32 grid "
       "units of 2<sup>&minus;" +
       std::to_string(opt.frac_bits) +
       "</sup>, exact integer predicates, constructions rounded to the nearest grid point) and "
       "<b>exact</b> (GMP rationals), and checked against an independent exact oracle built "
       "on CGAL.</p>\n";
  p += "<nav><b>Contents</b><ol>\n";
  for (const auto& e : toc_)
    p += "<li><a href=\"#" + html_escape(e.id) + "\">" + html_escape(e.title) + "</a></li>\n";
  p += "</ol></nav>\n";
  p += body_;
  p += "</main>\n</body>\n</html>\n";
  return p;
}

void append_agreement_table(Report& r, const std::vector<AgreementRow>& rows) {
  std::string& h = r.html();
  h += "<table>\n<tr><th>check</th><th>kernel</th><th>algorithm</th><th>cases checked</th>"
       "<th>skipped</th><th>status mismatches</th><th>endpoint mismatches</th>"
       "<th>t mismatches</th><th>max float error (ulp of M)</th></tr>\n";
  auto cnt = [](long v) {
    return std::string("<td class=\"num ") + (v == 0 ? "ok" : "bad") + "\">" + std::to_string(v) +
           "</td>";
  };
  for (const auto& row : rows) {
    h += "<tr><td>" + html_escape(row.check) + "</td><td>" + html_escape(row.kernel) + "</td><td>" +
         html_escape(row.algorithm) + "</td><td class=\"num\">" + std::to_string(row.checked) +
         "</td><td class=\"num\">" + std::to_string(row.skipped) + "</td>" +
         cnt(row.status_mismatches) + cnt(row.endpoint_mismatches);
    h += row.param_mismatches < 0 ? "<td class=\"num\">&mdash;</td>" : cnt(row.param_mismatches);
    if (row.max_ulps < 0) {
      h += "<td class=\"num\">&mdash;</td>";
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3g", row.max_ulps);
      h += std::string("<td class=\"num ") + (row.max_ulps <= 4 ? "ok" : "bad") + "\">" + buf +
           "</td>";
    }
    h += "</tr>\n";
    if (!row.examples.empty()) {
      h += "<tr><td colspan=\"9\" class=\"examples\">";
      for (const auto& e : row.examples) h += "<div class=\"mono\">" + html_escape(e) + "</div>";
      h += "</td></tr>\n";
    }
  }
  h += "</table>\n";
}

Svg::Svg(double x0, double y0, double x1, double y1, double width_px)
    : x0_(x0), y0_(y0), x1_(x1), y1_(y1), scale_((width_px - 2 * 8) / (x1 - x0)) {}

double Svg::sx(double x) const {
  return pad_ + (x - x0_) * scale_;
}
double Svg::sy(double y) const {
  return pad_ + (y1_ - y) * scale_;
}

void Svg::line(Pt a, Pt b, std::string_view cls) {
  body_ += "<line class=\"" + std::string(cls) + "\" x1=\"" + num(sx(a.x)) + "\" y1=\"" +
           num(sy(a.y)) + "\" x2=\"" + num(sx(b.x)) + "\" y2=\"" + num(sy(b.y)) + "\"/>";
}

void Svg::rect(double x0, double y0, double x1, double y1, std::string_view cls) {
  body_ += "<rect class=\"" + std::string(cls) + "\" x=\"" + num(sx(x0)) + "\" y=\"" + num(sy(y1)) +
           "\" width=\"" + num((x1 - x0) * scale_) + "\" height=\"" + num((y1 - y0) * scale_) +
           "\"/>";
}

void Svg::polygon(const std::vector<Pt>& pts, std::string_view cls) {
  body_ += "<polygon class=\"" + std::string(cls) + "\" points=\"";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i) body_ += ' ';
    body_ += num(sx(pts[i].x)) + "," + num(sy(pts[i].y));
  }
  body_ += "\"/>";
}

void Svg::dot(Pt p, double r_px, std::string_view cls) {
  body_ += "<circle class=\"" + std::string(cls) + "\" cx=\"" + num(sx(p.x)) + "\" cy=\"" +
           num(sy(p.y)) + "\" r=\"" + num(r_px) + "\"/>";
}

void Svg::text(Pt p, std::string_view s, std::string_view cls, double dx, double dy,
               std::string_view anchor) {
  body_ += "<text class=\"" + std::string(cls) + "\" x=\"" + num(sx(p.x) + dx) + "\" y=\"" +
           num(sy(p.y) + dy) + "\" text-anchor=\"" + std::string(anchor) + "\">" + html_escape(s) +
           "</text>";
}

std::string Svg::str(std::string_view label) const {
  const double w = 2 * pad_ + (x1_ - x0_) * scale_, h = 2 * pad_ + (y1_ - y0_) * scale_;
  return "<svg viewBox=\"0 0 " + num(w) + " " + num(h) + "\" width=\"" + num(w) + "\" height=\"" +
         num(h) + "\" role=\"img\" aria-label=\"" + html_escape(label) + "\">" + body_ + "</svg>";
}

std::string figure(const std::string& svg, std::string_view caption_html, std::string_view cls) {
  std::string f = "<figure";
  if (!cls.empty()) f += " class=\"" + std::string(cls) + "\"";
  f += ">" + svg;
  if (!caption_html.empty()) f += "<figcaption>" + std::string(caption_html) + "</figcaption>";
  return f + "</figure>\n";
}

std::string kernel_label(KernelId k, int F) {
  return k == KernelId::fixed_kernel ? "fixed (F = " + std::to_string(F) + ")"
                                     : std::string(kernel_name(k));
}

namespace {

std::string base64(const std::vector<char>& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = static_cast<unsigned char>(bytes[i]);
    const std::uint32_t b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const std::uint32_t b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

}  // namespace

std::string png_svg(const DemoOptions& opt, const std::string& name, const raster::Framebuffer& fb,
                    int w, int h) {
  const std::filesystem::path path = std::filesystem::path(opt.out_dir) / name;
  try {
    io::write_image(path.string(), fb, io::ImageOptions{.png_alpha = false});
  } catch (const InvalidInput& e) {
    throw CliError{path.string(), e.what()};
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CliError{path.string(), "cannot read back the image just written"};
  const std::vector<char> bytes{std::istreambuf_iterator<char>(f),
                                std::istreambuf_iterator<char>()};
  return "<svg viewBox=\"0 0 " + std::to_string(fb.width()) + " " + std::to_string(fb.height()) +
         "\" width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) +
         "\" role=\"img\" aria-label=\"" + html_escape(name) + "\"><image width=\"" +
         std::to_string(fb.width()) + "\" height=\"" + std::to_string(fb.height()) +
         "\" href=\"data:image/png;base64," + base64(bytes) +
         "\" style=\"image-rendering: pixelated\"/></svg>";
}

}  // namespace clipkit::cli
