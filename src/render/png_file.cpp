//! PNG pictures of rendered maps with Cairo (image surface, toy text API,
//! cairo_surface_write_to_png): the map 1:1 in pixels, ticks and labels on
//! both image axes, a colour bar with its ticks and label, and a title.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/errors.hpp"
#include "io/file_util.hpp"
#include "render/colormap_data.hpp"
#include "render/picture_file.hpp"

namespace virial::render {
namespace {

using Table = std::array<std::array<float, 3>, 256>;

const Table& colour_table(const std::string& name) {
  if (name == "viridis") return detail::kViridis;
  if (name == "magma") return detail::kMagma;
  if (name == "inferno") return detail::kInferno;
  throw InputError("render: --cmap '" + name +
                   "' is not a colour map; valid: " + std::string(kColourMaps));
}

//! Position in [0, 1] of value v on the colour bar (0 for non-positive values in log).
double bar_position(double v, const ColourScale& s) {
  double t;
  if (s.log) {
    if (!(v > 0)) return 0.0;
    t = (std::log10(v) - std::log10(s.min)) / (std::log10(s.max) - std::log10(s.min));
  } else {
    t = (v - s.min) / (s.max - s.min);
  }
  if (!(t > 0)) return 0.0;  // also NaN
  return std::min(t, 1.0);
}

//! Round tick values 1, 2, 5 x 10^k covering [a, b] with about `want` steps.
std::vector<double> nice_ticks(double a, double b, int want) {
  std::vector<double> t;
  const double range = b - a;
  if (!(range > 0) || !std::isfinite(range)) return t;
  double step = std::pow(10.0, std::floor(std::log10(range / want)));
  const double r = range / want / step;
  step *= r > 5 ? 10 : r > 2 ? 5 : r > 1 ? 2 : 1;
  const double k0 = std::ceil(a / step - 1e-9), k1 = std::floor(b / step + 1e-9);
  if (!(k1 - k0 < 100)) return t;  // a range too narrow for its magnitude
  for (double k = k0; k <= k1; k += 1) {
    double v = k * step;
    if (std::abs(v) < 1e-9 * step) v = 0.0;
    t.push_back(v);
  }
  return t;
}

std::string tick_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

//! Draws `text` with its anchor at (x, y): ax, ay in {0, 0.5, 1} = left/centre/right,
//! top/middle/bottom.
void text_at(cairo_t* cr, const std::string& text, double x, double y, double ax, double ay,
             bool vertical = false) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  if (vertical) cairo_rotate(cr, -M_PI / 2);
  cairo_move_to(cr, -e.x_bearing - ax * e.width, -e.y_bearing - ay * e.height);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

//! Sinks and stars on the map whose top-left corner is (left, top), clipped to it.
void draw_marks(cairo_t* cr, const std::vector<Marker>& marks, int left, int top, int n) {
  if (marks.empty()) return;
  cairo_save(cr);
  cairo_rectangle(cr, left, top, n, n);
  cairo_clip(cr);
  for (const Marker& m : marks) {
    const double x = left + m.u, y = top + n - m.v;  // image rows grow downwards
    if (m.star) {
      cairo_arc(cr, x, y, 2.5, 0, 2 * M_PI);
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_fill_preserve(cr);
      cairo_set_line_width(cr, 1.0);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_stroke(cr);
      continue;
    }
    const double r = std::max(m.radius, kMinMarkRadius);
    cairo_new_path(cr);
    cairo_arc(cr, x, y, r, 0, 2 * M_PI);
    cairo_set_line_width(cr, 3.5);  // a black rim keeps the white ring visible on light colours
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_stroke_preserve(cr);
    cairo_set_line_width(cr, 1.5);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_stroke(cr);
    cairo_arc(cr, x, y, 1.5, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

}  // namespace

ColourScale auto_range(const Picture& pic, bool log, const std::string& what) {
  ColourScale s;
  s.log = log;
  double lo = INFINITY, hi = -INFINITY, lo_pos = INFINITY;
  for (double v : pic.values) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    if (v > 0) lo_pos = std::min(lo_pos, v);
  }
  if (log) {
    if (!(hi > 0))
      throw InputError("render: " + what + " has no positive pixel, so --log cannot scale it; " +
                       "drop --log or give --range");
    s.min = std::max(lo_pos, hi * 1e-4);
    s.max = hi;
  } else {
    s.min = lo;
    s.max = hi;
  }
  if (!(s.max - s.min > 1e-9 * std::abs(s.max))) {  // a constant map: a bar of +-1 % (or +-1)
    const double d = s.max != 0 ? 0.01 * std::abs(s.max) : 1.0;
    s.min = log ? s.max / 1.1 : s.max - d;
    s.max = log ? s.max * 1.1 : s.max + d;
  }
  return s;
}

void write_png(const std::string& path, const Picture& pic, const ColourScale& scale,
               const std::string& length_label, const std::string& title,
               const std::vector<Marker>& marks) {
  const Table& table = colour_table(scale.cmap);
  io::check_output_folder(path, "image");
  const int n = pic.n;
  const double fs = std::clamp(n / 40.0, 12.0, 28.0);
  const int left = static_cast<int>(5.5 * fs), top = static_cast<int>(2.6 * fs);
  const int bottom = static_cast<int>(3.8 * fs), gap = static_cast<int>(1.2 * fs);
  const int barw = static_cast<int>(1.4 * fs), right = static_cast<int>(7.5 * fs);
  const int W = left + n + gap + barw + right, H = top + n + bottom;

  SurfacePtr img(cairo_image_surface_create(CAIRO_FORMAT_RGB24, n, n), cairo_surface_destroy);
  SurfacePtr surf(cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H), cairo_surface_destroy);
  if (cairo_surface_status(img.get()) != CAIRO_STATUS_SUCCESS ||
      cairo_surface_status(surf.get()) != CAIRO_STATUS_SUCCESS)
    throw RuntimeFailure("render: cannot allocate a " + std::to_string(W) + " x " +
                         std::to_string(H) + " image for '" + path + "'");
  auto colour = [&](double t) -> std::uint32_t {
    const auto& c = table[static_cast<int>(std::lround(t * 255.0))];
    auto b = [](float x) { return static_cast<std::uint32_t>(std::lround(x * 255.0f)); };
    return (b(c[0]) << 16) | (b(c[1]) << 8) | b(c[2]);
  };
  cairo_surface_flush(img.get());
  unsigned char* data = cairo_image_surface_get_data(img.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  for (int r = 0; r < n; ++r) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(r) * stride);
    const int j = n - 1 - r;  // image row 0 is the top: the largest second coordinate
    for (int i = 0; i < n; ++i)
      row[i] = colour(bar_position(pic.values[static_cast<std::size_t>(j) * n + i], scale));
  }
  cairo_surface_mark_dirty(img.get());

  ContextPtr ctx(cairo_create(surf.get()), cairo_destroy);
  cairo_t* cr = ctx.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_surface(cr, img.get(), left, top);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, left, top, n, n);
  cairo_fill(cr);
  draw_marks(cr, marks, left, top, n);
  const int bx = left + n + gap;
  for (int r = 0; r < n; ++r) {
    const std::uint32_t c = colour(1.0 - (r + 0.5) / n);
    cairo_set_source_rgb(cr, ((c >> 16) & 255) / 255.0, ((c >> 8) & 255) / 255.0,
                         (c & 255) / 255.0);
    cairo_rectangle(cr, bx, top + r, barw, 1);
    cairo_fill(cr);
  }

  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, left - 0.5, top - 0.5, n + 1, n + 1);
  cairo_rectangle(cr, bx - 0.5, top - 0.5, barw + 1, n + 1);
  cairo_stroke(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 0.85 * fs);
  const double tick = 0.4 * fs;
  const auto& e = pic.extent;
  for (double x : nice_ticks(e[0], e[1], 5)) {
    const double px = left + (x - e[0]) / (e[1] - e[0]) * n;
    cairo_move_to(cr, px, top + n);
    cairo_line_to(cr, px, top + n - tick);
    cairo_stroke(cr);
    text_at(cr, tick_text(x), px, top + n + 0.4 * fs, 0.5, 0.0);
  }
  for (double y : nice_ticks(e[2], e[3], 5)) {
    const double py = top + n - (y - e[2]) / (e[3] - e[2]) * n;
    cairo_move_to(cr, left, py);
    cairo_line_to(cr, left + tick, py);
    cairo_stroke(cr);
    text_at(cr, tick_text(y), left - 0.4 * fs, py, 1.0, 0.5);
  }
  // Colour bar ticks: decades when the log range spans one, else round values.
  std::vector<double> bt;
  if (scale.log) {
    for (double k = std::ceil(std::log10(scale.min)); k <= std::floor(std::log10(scale.max)); ++k)
      bt.push_back(std::pow(10.0, k));
    if (bt.size() < 2) bt = nice_ticks(scale.min, scale.max, 4);
  } else {
    bt = nice_ticks(scale.min, scale.max, 5);
  }
  double tick_w = 0;  // widest colour-bar tick label, to place the bar's label after it
  for (double v : bt) {
    if (v < scale.min || v > scale.max || (scale.log && !(v > 0))) continue;
    cairo_text_extents_t te;
    cairo_text_extents(cr, tick_text(v).c_str(), &te);
    tick_w = std::max(tick_w, te.width);
    const double py = top + n - bar_position(v, scale) * n;
    cairo_move_to(cr, bx + barw, py);
    cairo_line_to(cr, bx + barw - tick, py);
    cairo_stroke(cr);
    text_at(cr, tick_text(v), bx + barw + 0.4 * fs, py, 0.0, 0.5);
  }
  cairo_set_font_size(cr, fs);
  const char* names[3] = {"x", "y", "z"};
  auto axis_label = [&](int a) { return std::string(names[a]) + " [" + length_label + "]"; };
  text_at(cr, axis_label(pic.axes[0]), left + 0.5 * n, H - 0.4 * fs, 0.5, 1.0);
  text_at(cr, axis_label(pic.axes[1]), 0.5 * fs, top + 0.5 * n, 0.5, 0.0, true);
  const double label_x = std::min(W - 0.3 * fs, bx + barw + 1.0 * fs + tick_w + 1.1 * fs);
  text_at(cr, pic.label + (scale.log ? " (log scale)" : ""), label_x, top + 0.5 * n, 0.5, 1.0,
          true);
  text_at(cr, title, left + 0.5 * n, 0.5 * fs, 0.5, 0.0);
  cairo_surface_flush(surf.get());
  if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
    throw RuntimeFailure("render: drawing '" + path +
                         "' failed: " + cairo_status_to_string(cairo_status(cr)));

  io::TmpFile tmp(path + ".tmp");
  const cairo_status_t st = cairo_surface_write_to_png(surf.get(), tmp.path().c_str());
  if (st != CAIRO_STATUS_SUCCESS)
    throw RuntimeFailure("render: cannot write '" + path + "': " + cairo_status_to_string(st) +
                         "; nothing was written");
  io::commit_file(tmp.path(), path);
  tmp.commit();
}

}  // namespace virial::render
