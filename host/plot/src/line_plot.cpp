#include "vservo/plot/line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "legend.hpp"
#include "plot_style.hpp"
#include "series_pixels.hpp"
#include "vservo/plot/canvas.hpp"
#include "vservo/plot/nice_ticks.hpp"
#include "vservo/plot/palette.hpp"

namespace vservo::plot {
namespace {

using style::kLabelGap;
using style::kOuterPad;
using style::kTickGap;
using style::kTickLength;

struct Axis {
  double lo = 0.0;
  double hi = 0.0;
  std::vector<double> ticks;
  std::vector<std::string> labels;
  int exponent = 0;  // labels are ticks / 10^exponent
};

struct Layout {
  PlotFrame frame;
  Axis x, y;
};

std::string plot_name(const LinePlot& plot) {
  return plot.title.empty() ? std::string("LinePlot (untitled)") : "LinePlot '" + plot.title + "'";
}

// Finite samples' range along x (or y); throws if there is none.
std::pair<double, double> data_range(const LinePlot& plot, bool along_x) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Series& s : plot.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double v = along_x ? s.x[i] : s.y[i];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) throw std::invalid_argument(plot_name(plot) + ": no finite sample to plot");
  return {lo, hi};
}

void validate(const LinePlot& plot) {
  if (plot.series.empty()) throw std::invalid_argument(plot_name(plot) + ": no series");
  for (const Series& s : plot.series) {
    if (s.x.size() != s.y.size()) {
      throw std::invalid_argument(plot_name(plot) + ": series '" + s.name + "' has " + std::to_string(s.x.size()) +
                                  " x and " + std::to_string(s.y.size()) + " y samples");
    }
  }
  for (const auto* range : {&plot.x_range, &plot.y_range}) {
    if (!*range) continue;
    const auto [lo, hi] = **range;
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
      throw std::invalid_argument(plot_name(plot) + ": " + (range == &plot.x_range ? "x_range" : "y_range") +
                                  " must be finite with lo < hi");
    }
  }
}

// Pixels a drawn sample reaches beyond its centre: the widest series' half stroke and round cap,
// or an isolated sample's dot (radius max(2, width)), plus a pixel of anti-aliasing.
double sample_reach_px(const LinePlot& plot) {
  double reach = 0.0;
  for (const Series& s : plot.series) reach = std::max(reach, std::max(2.0, s.width_px) + 1.0);
  return reach;
}

// A fixed range keeps its limits and the nice ticks inside it. A free one extends to its ticks and,
// on a side where a sample lies within `reach_px` of the end tick (a saturated velocity sits
// exactly on a nice value), past it by a gutter g: the plot area clips the drawing, and a sample on
// the limit would be drawn half outside it, as if cut there.
//   With ticks spanning S over an area of A px, g = reach·S / (A − 2·reach): even with a gutter on
//   both sides (span S + 2g = S·A / (A − 2·reach)) a side's gutter is ≥ reach px, and a side
//   without one has its end tick ≥ g, so ≥ reach px, beyond the data.
Axis make_axis(const std::optional<std::pair<double, double>>& fixed, std::pair<double, double> data, int max_ticks,
               double area_px = 0.0, double reach_px = 0.0) {
  Axis axis;
  if (fixed) {
    std::tie(axis.lo, axis.hi) = *fixed;
    // The covering ticks that fall inside; more of them if fewer than two do (a range just
    // wider than one step).
    const double slack = 1e-9 * (axis.hi - axis.lo);
    for (int n = max_ticks; axis.ticks.size() < 2 && n <= max_ticks + 4; ++n) {
      axis.ticks.clear();
      for (double t : nice_ticks(axis.lo, axis.hi, n)) {
        if (t >= axis.lo - slack && t <= axis.hi + slack) axis.ticks.push_back(t);
      }
    }
  } else {
    axis.ticks = nice_ticks(data.first, data.second, max_ticks);
    axis.lo = axis.ticks.front();
    axis.hi = axis.ticks.back();
    if (reach_px > 0.0 && area_px > 2.0 * reach_px) {
      const double gutter = reach_px * (axis.hi - axis.lo) / (area_px - 2.0 * reach_px);
      if (data.first - axis.lo < gutter) axis.lo -= gutter;
      if (axis.hi - data.second < gutter) axis.hi += gutter;
    }
  }
  if (axis.ticks.size() < 2) {  // a fixed range narrower than its ticks' spacing
    for (double t : axis.ticks) axis.labels.push_back(format_tick(t, axis.hi - axis.lo));
    return axis;
  }
  TickLabels labels = format_ticks(axis.ticks);
  axis.labels = std::move(labels.labels);
  axis.exponent = labels.exponent;
  return axis;
}

double widest(const Canvas& measure, const std::vector<std::string>& labels) {
  double w = 0.0;
  for (const auto& label : labels) w = std::max(w, measure.text_size(label, style::kTick()).width);
  return w;
}

int y_tick_count(double area_h) { return std::clamp(static_cast<int>(area_h / 40.0) + 1, 3, 10); }

// The y labels' exponent for a plot area about as high as the image: the tick count, and so the
// exponent, barely depend on the few pixels an exponent line takes.
int y_exponent(const LinePlot& plot, cv::Size size) {
  return make_axis(plot.y_range, plot.y_range ? *plot.y_range : data_range(plot, false),
                   y_tick_count(size.height - 60.0))
      .exponent;
}

Layout make_layout(const LinePlot& plot, cv::Size size, double min_left) {
  validate(plot);
  const Canvas measure({1, 1});
  // Without a title, an exponent above the y axis ("1e-5") needs a line of its own.
  const bool needs_exponent_line = plot.title.empty() && y_exponent(plot, size) != 0;
  const double top = !plot.title.empty()   ? kOuterPad + style::kTitle().cap_height_px + 2 * kOuterPad / 1.5
                     : needs_exponent_line ? kOuterPad + style::kTick().cap_height_px + 8.0
                                           : kOuterPad + style::kTick().cap_height_px / 2;
  const double bottom = kTickLength + kTickGap + style::kTick().cap_height_px +
                        (plot.x_label.empty() ? kOuterPad : kLabelGap + style::kLabel().cap_height_px + kOuterPad);
  const double area_h = std::round(size.height - top - bottom);
  Layout layout;
  layout.y = make_axis(plot.y_range, plot.y_range ? *plot.y_range : data_range(plot, false), y_tick_count(area_h),
                       area_h, sample_reach_px(plot));
  const double left =
      std::round(std::max(min_left, kOuterPad + (plot.y_label.empty() ? 0.0 : style::kLabel().cap_height_px + kLabelGap) +
                                        widest(measure, layout.y.labels) + kTickGap + kTickLength));
  // Fewer x ticks until their labels are at least 14 px apart.
  const auto x_data = plot.x_range ? *plot.x_range : data_range(plot, true);
  double area_w = size.width - left - 2 * kOuterPad;
  for (int max_ticks = std::clamp(static_cast<int>(area_w / 90.0) + 1, 3, 12);; --max_ticks) {
    layout.x = make_axis(plot.x_range, x_data, max_ticks);
    const double spacing = area_w / static_cast<double>(std::max<std::size_t>(1, layout.x.ticks.size() - 1));
    if (max_ticks == 3 || widest(measure, layout.x.labels) + 14.0 <= spacing) break;
  }
  const double right = std::max(kOuterPad + 6.0, measure.text_size(layout.x.labels.back(), style::kTick()).width / 2 + 6.0);
  area_w = std::round(size.width - left - right);
  layout.frame.area = cv::Rect2d(left, std::round(top), area_w, area_h);
  layout.frame.x_lo = layout.x.lo, layout.frame.x_hi = layout.x.hi;
  layout.frame.y_lo = layout.y.lo, layout.frame.y_hi = layout.y.hi;
  return layout;
}

// A finite sample without a finite neighbour makes no segment: a dot, so that it is not lost.
void draw_isolated_samples(Canvas& canvas, const std::vector<cv::Point2d>& points, const cv::Scalar& colour,
                           double width_px) {
  const auto finite = [&](std::size_t i) { return std::isfinite(points[i].x); };
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool alone = finite(i) && (i == 0 || !finite(i - 1)) && (i + 1 == points.size() || !finite(i + 1));
    if (alone) canvas.fill_circle(points[i], std::max(2.0, width_px), colour);
  }
}

void draw_axes(Canvas& canvas, const LinePlot& plot, const Layout& layout) {
  const PlotFrame& f = layout.frame;
  const cv::Rect2d& a = f.area;
  // Grid and frame on whole pixels, so that 1-px lines stay crisp.
  for (double t : layout.x.ticks) {
    const double px = std::round(f.to_pixel(t, 0).x);
    canvas.line({px, a.y}, {px, a.y + a.height}, kGrid(), 1.0);
    canvas.line({px, a.y + a.height}, {px, a.y + a.height + kTickLength}, kAxis(), 1.0);
  }
  for (double t : layout.y.ticks) {
    const double py = std::round(f.to_pixel(0, t).y);
    canvas.line({a.x, py}, {a.x + a.width, py}, kGrid(), 1.0);
    canvas.line({a.x - kTickLength, py}, {a.x, py}, kAxis(), 1.0);
  }
  if (plot.zero_line && f.y_lo < 0.0 && f.y_hi > 0.0) {
    const double py = std::round(f.to_pixel(0, 0).y);
    canvas.line({a.x, py}, {a.x + a.width, py}, kZeroLine(), 1.0);
  }
}

void draw_text(Canvas& canvas, const LinePlot& plot, const Layout& layout, cv::Size size) {
  const PlotFrame& f = layout.frame;
  const cv::Rect2d& a = f.area;
  for (std::size_t i = 0; i < layout.x.ticks.size(); ++i) {
    const cv::Point2d p(std::round(f.to_pixel(layout.x.ticks[i], 0).x), a.y + a.height + kTickLength + kTickGap);
    canvas.text(layout.x.labels[i], p, HAlign::centre, VAlign::top, style::kTick());
  }
  for (std::size_t i = 0; i < layout.y.ticks.size(); ++i) {
    const cv::Point2d p(a.x - kTickLength - kTickGap, std::round(f.to_pixel(0, layout.y.ticks[i]).y));
    canvas.text(layout.y.labels[i], p, HAlign::right, VAlign::middle, style::kTick());
  }
  const auto power = [](int e) { return "1e" + std::to_string(e); };
  if (layout.y.exponent != 0) {
    canvas.text(power(layout.y.exponent), {a.x, a.y - 6.0}, HAlign::left, VAlign::baseline, style::kTick());
  }
  if (layout.x.exponent != 0) {
    const double y = a.y + a.height + kTickLength + 2 * kTickGap + style::kTick().cap_height_px;
    canvas.text(power(layout.x.exponent), {a.x + a.width, y}, HAlign::right, VAlign::top, style::kTick());
  }
  if (!plot.x_label.empty()) {
    canvas.text(plot.x_label, {a.x + a.width / 2, size.height - kOuterPad}, HAlign::centre, VAlign::baseline,
                style::kLabel());
  }
  if (!plot.y_label.empty()) {
    // At the image's left edge, where the margin left room for it: panels stacked with a common
    // left margin get their y labels aligned too.
    canvas.vertical_text(plot.y_label, {kOuterPad + style::kLabel().cap_height_px / 2, a.y + a.height / 2}, style::kLabel());
  }
  if (!plot.title.empty()) {
    canvas.text(plot.title, {a.x + a.width / 2, kOuterPad}, HAlign::centre, VAlign::top, style::kTitle());
  }
}

}  // namespace

PlotFrame plot_frame(const LinePlot& plot, cv::Size size, double min_left_margin_px) {
  return make_layout(plot, size, min_left_margin_px).frame;
}

cv::Mat3b render(const LinePlot& plot, cv::Size size) { return render(plot, size, 0.0); }

cv::Mat3b render(const LinePlot& plot, cv::Size size, double min_left_margin_px) {
  if (size.width < 200 || size.height < 120) {
    throw std::invalid_argument(plot_name(plot) + ": image size below 200 x 120 pixels");
  }
  const Layout layout = make_layout(plot, size, min_left_margin_px);
  Canvas canvas(size);
  draw_axes(canvas, plot, layout);
  Canvas inside = canvas.clipped(layout.frame.area);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    const auto points = series_pixels(layout.frame, s);
    inside.polyline(points, series_colour(plot, i), s.width_px, s.dashed ? 7.0 : 0.0);
    draw_isolated_samples(inside, points, series_colour(plot, i), s.width_px);
  }
  canvas.rectangle(layout.frame.area, kAxis(), 1.0);
  draw_text(canvas, plot, layout, size);
  draw_legend(canvas, plot, layout.frame);
  return canvas.finish();
}

}  // namespace vservo::plot
