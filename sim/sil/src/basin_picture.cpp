#include "vservo/sil/basin_picture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "vservo/plot/line_plot.hpp"

namespace vservo::sil {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

cv::Scalar success_colour() { return {40, 160, 40}; }

// Failures are red; shades and marker shapes tell the causes apart (in order of first appearance).
cv::Scalar failure_colour(std::size_t k) {
  static const std::vector<cv::Scalar> shades = {{40, 40, 215}, {0, 0, 140}, {110, 90, 240}, {0, 70, 190}, {90, 0, 170}};
  return shades[k % shades.size()];
}

cv::MarkerTypes failure_marker(std::size_t k) {
  static const std::vector<cv::MarkerTypes> markers = {cv::MARKER_TILTED_CROSS, cv::MARKER_TRIANGLE_UP, cv::MARKER_SQUARE,
                                                       cv::MARKER_DIAMOND, cv::MARKER_STAR, cv::MARKER_CROSS,
                                                       cv::MARKER_TRIANGLE_DOWN};
  return markers[k % markers.size()];
}

struct CauseStyle {
  std::string cause;
  cv::Scalar colour;
  cv::MarkerTypes marker;
};

std::vector<CauseStyle> cause_styles(const std::vector<BasinPoint>& points) {
  std::vector<CauseStyle> styles = {{"none", success_colour(), cv::MARKER_SQUARE}};
  for (const BasinPoint& p : points) {
    const bool known = std::any_of(styles.begin(), styles.end(), [&](const CauseStyle& s) { return s.cause == p.cause; });
    if (known) continue;
    const std::size_t k = styles.size() - 1;
    styles.push_back({p.cause, failure_colour(k), failure_marker(k)});
  }
  return styles;
}

// One series per cause: its points separated by NaN, so that each is drawn as a dot.
plot::Series cause_series(const std::vector<BasinPoint>& points, const CauseStyle& style, std::size_t count) {
  plot::Series s;
  s.name = (style.cause == "none" ? std::string("success") : style.cause) + " (" + std::to_string(count) + ")";
  s.colour = style.colour;
  s.width_px = 3.0;
  for (const BasinPoint& p : points) {
    if (p.cause != style.cause) continue;
    s.x.insert(s.x.end(), {p.x, kNaN});
    s.y.insert(s.y.end(), {p.y, kNaN});
  }
  return s;
}

}  // namespace

cv::Mat3b basin_picture(const std::vector<BasinPoint>& points, const BasinAxes& axes, cv::Size size) {
  const std::vector<CauseStyle> styles = cause_styles(points);
  plot::LinePlot plot{axes.title, axes.x_label, axes.y_label, {}};
  plot.x_range = axes.x_range;
  plot.y_range = axes.y_range;
  plot.zero_line = false;
  plot.legend = plot::LegendPlace::best;
  for (const CauseStyle& style : styles) {
    const auto count = static_cast<std::size_t>(
        std::count_if(points.begin(), points.end(), [&](const BasinPoint& p) { return p.cause == style.cause; }));
    if (count > 0) plot.series.push_back(cause_series(points, style, count));
  }
  cv::Mat3b image = plot::render(plot, size);
  const plot::PlotFrame frame = plot::plot_frame(plot, size);
  for (const BasinPoint& p : points) {
    const auto style = std::find_if(styles.begin(), styles.end(), [&](const CauseStyle& s) { return s.cause == p.cause; });
    const cv::Point2d at = frame.to_pixel(p.x, p.y);
    cv::drawMarker(image, cv::Point(static_cast<int>(std::lround(at.x)), static_cast<int>(std::lround(at.y))),
                   style->colour, style->marker, 13, 2, cv::LINE_AA);
  }
  return image;
}

}  // namespace vservo::sil
