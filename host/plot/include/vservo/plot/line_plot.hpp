// 2D line plots — time series such as the feature errors s − s* and the camera velocity of the
// paper's Figure 1 c–d — drawn with OpenCV: axes with nice ticks and labels, a light grid, the
// zero line, a legend, a title and axis labels.
//
//   LinePlot plot{"Feature errors", "time (s)", "s - s*", {{"xn", t, e_xn}, {"yn", t, e_yn}}};
//   save_png(render(plot), "features.png");
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "vservo/plot/plot_frame.hpp"
#include "vservo/plot/png_file.hpp"

namespace vservo::plot {

struct Series {
  std::string name;  // in the legend; a series without a name has no legend entry
  // Same length. A NaN or ±Inf sample is skipped and breaks the line; a finite sample with no
  // finite neighbour is drawn as a dot.
  std::vector<double> x, y;
  std::optional<cv::Scalar> colour{};  // BGR; unset: palette_colour(index of the series in the plot)
  double width_px = 2.0;
  bool dashed = false;
};

enum class LegendPlace { best, top_right, top_left, bottom_right, bottom_left, none };

struct LinePlot {
  std::string title, x_label, y_label;  // ASCII (Hershey fonts)
  std::vector<Series> series;
  // Unset: nice ticks around the finite data, the limits a few pixels past the end tick on a side
  // where a sample lies on it, so that every sample is drawn whole inside the plot area. Set: these
  // limits, the data outside clipped.
  std::optional<std::pair<double, double>> y_range{};
  bool zero_line = true;                               // a darker line at y = 0 when 0 is inside
  std::optional<std::pair<double, double>> x_range{};  // unset: nice ticks around the finite data
  // best: the corner (top-right first) whose box covers the fewest data points.
  LegendPlace legend = LegendPlace::best;
};

// Where the data of `plot` go in an image of `size`: what render() draws with.
// min_left_margin_px widens the left margin, so that stacked panels share their plot area's left edge.
// Throws std::invalid_argument naming the plot (its title) and the series if a series' x and y
// differ in length, if there is no finite sample at all, or if a given range is empty or not finite.
PlotFrame plot_frame(const LinePlot& plot, cv::Size size = {900, 420}, double min_left_margin_px = 0.0);

// The plot as an 8-bit BGR image of `size` (white background). Throws as plot_frame does, and
// std::invalid_argument if size is too small to hold the axes (below 200 × 120).
cv::Mat3b render(const LinePlot& plot, cv::Size size = {900, 420});
cv::Mat3b render(const LinePlot& plot, cv::Size size, double min_left_margin_px);

}  // namespace vservo::plot
