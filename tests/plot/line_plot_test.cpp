// render(LinePlot): the series go where plot_frame says, NaN and Inf break the line, the legend
// keeps off the data, errors name the plot and the series.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "pixel_probe.hpp"
#include "vservo/plot/line_plot.hpp"

using namespace vservo::plot;
using vservo::plot::test::blueness;
using vservo::plot::test::kBlue;
using vservo::plot::test::nearest_pixel;

namespace {

// A pixel at the centre of a line at least 2 px wide is fully covered when the line passes through
// its centre and still more than half covered when it passes at most half a pixel off (the rounding
// of nearest_pixel); area averaging of the supersampled image keeps that. A pixel 10 px or more
// from every line and marker has none of its colour (anti-aliasing spreads about 1 px).
constexpr double kOnLine = 0.5;
constexpr double kOffLine = 0.02;

std::vector<double> range(int n, double step) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(i * step);
  return v;
}

LinePlot one_series(std::vector<double> x, std::vector<double> y, const std::string& name = "") {
  LinePlot plot{"Test", "x", "y", {}};
  plot.series.push_back({name, std::move(x), std::move(y)});
  plot.series.back().colour = kBlue;
  plot.series.back().width_px = 2.0;
  return plot;
}

}  // namespace

TEST_CASE("plot_frame_maps_the_axis_limits_to_the_area_corners") {
  const LinePlot plot = one_series({0.0, 9.3}, {-0.42, 0.77});
  const PlotFrame f = plot_frame(plot);
  // Free ranges extend to the nice ticks around the data: [0, 10] and [−0.6, 0.8] (max 8 ticks).
  CHECK(f.x_lo <= 0.0);
  CHECK(f.x_hi >= 9.3);
  CHECK(f.y_lo <= -0.42);
  CHECK(f.y_hi >= 0.77);
  const cv::Point2d bottom_left = f.to_pixel(f.x_lo, f.y_lo), top_right = f.to_pixel(f.x_hi, f.y_hi);
  CHECK(bottom_left.x == Approx(f.area.x).margin(1e-9));
  CHECK(bottom_left.y == Approx(f.area.y + f.area.height).margin(1e-9));
  CHECK(top_right.x == Approx(f.area.x + f.area.width).margin(1e-9));
  CHECK(top_right.y == Approx(f.area.y).margin(1e-9));
  CHECK(f.area.x > 0.0);
  CHECK(f.area.x + f.area.width < 900.0);  // the default size, with margins for the labels
  CHECK(f.area.y + f.area.height < 420.0);
}

TEST_CASE("render_draws_the_series_through_the_pixel_plot_frame_gives") {
  // A polyline through known vertices and a point halfway along one of its segments, all inside
  // the plot area (x ticks 0…10): on its edges the frame is drawn over the data.
  const std::vector<double> x{0.5, 2.0, 5.0, 7.5, 9.5}, y{0.3, -0.7, 0.55, 0.1, -0.2};
  LinePlot plot = one_series(x, y);
  plot.zero_line = false;
  for (const cv::Size size : {cv::Size(900, 420), cv::Size(500, 300)}) {
    const cv::Mat3b image = render(plot, size);
    REQUIRE(image.size() == size);
    const PlotFrame f = plot_frame(plot, size);
    for (std::size_t i = 0; i < x.size(); ++i) {
      INFO("vertex " << i << " at " << f.to_pixel(x[i], y[i]));
      CHECK(blueness(image, nearest_pixel(f.to_pixel(x[i], y[i]))) >= kOnLine);
    }
    const cv::Point2d mid = f.to_pixel(3.5, -0.075);  // halfway from (2, −0.7) to (5, 0.55)
    CHECK(blueness(image, nearest_pixel(mid)) >= kOnLine);
    // Control: 12 px above a vertex the segments around it (slopes below 45° here) are ≥ 10 px away.
    const cv::Point2d above = f.to_pixel(7.5, 0.1) + cv::Point2d(0, -12);
    CHECK(blueness(image, nearest_pixel(above)) <= kOffLine);
  }
}

TEST_CASE("render_keeps_a_fixed_y_range_and_clips_the_data_to_it") {
  LinePlot plot = one_series({0.0, 1.0, 2.0}, {0.0, 5.0, 0.0});
  plot.y_range = std::make_pair(-1.0, 1.0);
  const PlotFrame f = plot_frame(plot);
  CHECK(f.y_lo == -1.0);
  CHECK(f.y_hi == 1.0);
  const cv::Mat3b image = render(plot);
  // The peak at y = 5 is cut at the area's top: nothing blue above the area.
  for (int y = 0; y < static_cast<int>(f.area.y) - 2; ++y) {
    for (int x = 0; x < image.cols; ++x) REQUIRE(blueness(image, {x, y}) <= kOffLine);
  }
  CHECK(blueness(image, nearest_pixel(f.to_pixel(0.1, 0.5))) >= kOnLine);  // on the rising segment
}

TEST_CASE("plot_frame_keeps_every_sample_whole_inside_the_area") {
  // A velocity saturated at 20 cm/s lies exactly on a nice tick; one peaking at 22.8 just past one
  // (ticks of 5 or 10); the same mirrored below 0, and a series starting on 0 at the bottom. Each
  // sample's centre must be at least the series' reach (half stroke and cap, or an isolated
  // sample's dot, plus anti-aliasing: width + 1 px) inside the area, which clips the drawing.
  const std::vector<std::vector<double>> cases = {
      {20.0, 12.0, 5.0, 1.0, 0.0}, {22.8, 14.0, 6.0, 2.0, 0.5}, {-20.0, -12.0, -5.0, 0.0, 3.0},
      {0.0, 4.0, 8.0, 10.0, 10.0}, {-10.86, 0.0, 20.0, 7.0, 0.0}};
  for (const std::vector<double>& y : cases) {
    for (const cv::Size size : {cv::Size{900, 420}, cv::Size{900, 320}, cv::Size{300, 150}}) {
      const LinePlot plot = one_series(range(static_cast<int>(y.size()), 1.0), y);
      const PlotFrame f = plot_frame(plot, size);
      const double reach = plot.series[0].width_px + 1.0;
      for (std::size_t i = 0; i < y.size(); ++i) {
        const cv::Point2d p = f.to_pixel(static_cast<double>(i), y[i]);
        INFO("size " << size << ", sample " << i << " = " << y[i] << ", y range [" << f.y_lo << ", " << f.y_hi
                     << "], pixel row " << p.y << " in [" << f.area.y << ", " << f.area.y + f.area.height << "]");
        CHECK(p.y >= f.area.y + reach);
        CHECK(p.y <= f.area.y + f.area.height - reach);
      }
    }
  }
}

TEST_CASE("plot_frame_ends_a_free_range_on_its_ticks_when_the_data_keep_off_them") {
  // 22.8 is well below the next tick, 25: no gutter, the limits are the end ticks.
  const PlotFrame f = plot_frame(one_series({0.0, 1.0, 2.0}, {-8.0, 22.8, 3.0}));
  CHECK(std::abs(f.y_hi / 5.0 - std::round(f.y_hi / 5.0)) < 1e-12);
  CHECK(std::abs(f.y_lo / 5.0 - std::round(f.y_lo / 5.0)) < 1e-12);
}

TEST_CASE("render_breaks_the_line_at_nan_and_inf_samples") {
  // y = 0.5 at x = 0…10 but sample 5 missing: nothing is drawn between x = 4 and x = 6 (the ends'
  // round caps and anti-aliasing reach at most 2 px past the vertices; 3 px are left out).
  const std::vector<double> x = range(11, 1.0);
  for (double missing : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    std::vector<double> y(11, 0.5);
    y[5] = missing;
    LinePlot plot = one_series(x, y);
    plot.y_range = std::make_pair(0.0, 1.0);
    const PlotFrame f = plot_frame(plot);
    const cv::Mat3b broken = render(plot);
    const cv::Mat3b whole = render(one_series(x, std::vector<double>(11, 0.5)));
    const int row = nearest_pixel(f.to_pixel(5.0, 0.5)).y;
    const int from = static_cast<int>(std::ceil(f.to_pixel(4.0, 0.5).x + 3)),
              to = static_cast<int>(std::floor(f.to_pixel(6.0, 0.5).x - 3));
    REQUIRE(to - from > 50);
    for (int c = from; c <= to; ++c) {
      for (int r = row - 4; r <= row + 4; ++r) REQUIRE(blueness(broken, {c, r}) <= kOffLine);
      REQUIRE(blueness(whole, {c, row}) >= kOnLine);  // control: the unbroken line is there
    }
    CHECK(blueness(broken, nearest_pixel(f.to_pixel(3.0, 0.5))) >= kOnLine);  // and the rest of it too
    CHECK(blueness(broken, nearest_pixel(f.to_pixel(7.0, 0.5))) >= kOnLine);
  }
}

TEST_CASE("render_places_the_legend_off_the_data") {
  // A line rising to the top-right corner: the best legend corner is not top-right, and every
  // vertex stays visible (but those under the frame, within 2 px of the area's edges). Forcing
  // top-right hides part of the line (the control).
  std::vector<double> x = range(41, 0.25), y;
  for (double v : x) y.push_back(v * v / 100.0);
  LinePlot plot = one_series(x, y, "rising");
  plot.legend = LegendPlace::best;
  const PlotFrame f = plot_frame(plot);
  const auto hidden_vertices = [&](const cv::Mat3b& image) {
    int hidden = 0;
    const cv::Rect2d inner(f.area.x + 2, f.area.y + 2, f.area.width - 4, f.area.height - 4);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const cv::Point2d p = f.to_pixel(x[i], y[i]);
      if (inner.contains(p)) hidden += blueness(image, nearest_pixel(p)) < kOnLine;
    }
    return hidden;
  };
  CHECK(hidden_vertices(render(plot)) == 0);
  plot.legend = LegendPlace::top_right;
  CHECK(hidden_vertices(render(plot)) > 0);
}

TEST_CASE("render_rejects_plots_without_finite_data") {
  LinePlot empty{"Empty", "", "", {}};
  CHECK_THROWS_WITH(render(empty), Catch::Contains("'Empty'") && Catch::Contains("no series"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(render(one_series({nan, 1.0}, {0.0, nan})), Catch::Contains("no finite sample"));
}

TEST_CASE("render_names_the_series_whose_lengths_differ") {
  LinePlot plot = one_series({0.0, 1.0, 2.0}, {0.0, 1.0}, "vx");
  CHECK_THROWS_WITH(render(plot),
                    Catch::Contains("'Test'") && Catch::Contains("'vx'") && Catch::Contains("3 x and 2 y"));
}

TEST_CASE("render_rejects_empty_ranges_and_tiny_images") {
  LinePlot plot = one_series({0.0, 1.0}, {0.0, 1.0});
  plot.y_range = std::make_pair(1.0, 1.0);
  CHECK_THROWS_WITH(render(plot), Catch::Contains("y_range"));
  plot.y_range.reset();
  plot.x_range = std::make_pair(0.0, std::numeric_limits<double>::infinity());
  CHECK_THROWS_WITH(render(plot), Catch::Contains("x_range"));
  plot.x_range.reset();
  CHECK_THROWS_AS(render(plot, {100, 100}), std::invalid_argument);
}

TEST_CASE("render_survives_huge_values_outside_a_fixed_range") {
  // Pixel coordinates of 1e300 would overflow OpenCV's fixed-point ints: the canvas clips first.
  LinePlot plot = one_series({0.0, 1.0, 2.0, 3.0}, {0.0, 0.5, 1e300, -1e300});
  plot.y_range = std::make_pair(-1.0, 1.0);
  const cv::Mat3b image = render(plot);
  CHECK(blueness(image, nearest_pixel(plot_frame(plot).to_pixel(0.5, 0.25))) >= kOnLine);  // the finite segment
}

TEST_CASE("render_draws_dashed_series_with_gaps") {
  // Dashes that look 7 px long with 3.5 px gaps along y = 0.5: 2/3 of the row is blue, in runs;
  // solid, all of it is (the control). Anti-aliasing moves each of the two ends of a dash by up to
  // ½ px in or out of the "≥ 0.5 blue" count: ±1 px per 10.5 px period, ±0.1 on the fraction.
  const std::vector<double> x = range(11, 1.0);
  LinePlot plot = one_series(x, std::vector<double>(11, 0.5));
  plot.y_range = std::make_pair(0.0, 1.0);
  const PlotFrame f = plot_frame(plot);
  const int row = nearest_pixel(f.to_pixel(0.0, 0.5)).y;
  const int from = static_cast<int>(f.to_pixel(1.0, 0.5).x), to = static_cast<int>(f.to_pixel(9.0, 0.5).x);
  const auto covered_fraction = [&](const cv::Mat3b& image, int& runs) {
    int covered = 0;
    runs = 0;
    bool previous = false;
    for (int c = from; c <= to; ++c) {
      const bool on = blueness(image, {c, row}) >= kOnLine;
      covered += on;
      runs += on && !previous;
      previous = on;
    }
    return covered / static_cast<double>(to - from + 1);
  };
  int runs = 0;
  CHECK(covered_fraction(render(plot), runs) == Approx(1.0));
  CHECK(runs == 1);
  plot.series[0].dashed = true;
  const double dashed = covered_fraction(render(plot), runs);
  CHECK(dashed == Approx(2.0 / 3.0).margin(0.1));
  CHECK(runs >= static_cast<int>((to - from) / 10.5) - 1);  // one run per dash period
}

TEST_CASE("render_draws_a_sample_between_gaps_as_a_dot") {
  // Sample 5 alone between NaNs: a dot of radius 2 px at its pixel, nothing 5 px to either side.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> y(11, nan);
  y[5] = 0.5;
  LinePlot plot = one_series(range(11, 1.0), y);
  plot.y_range = std::make_pair(0.0, 1.0);
  const cv::Mat3b image = render(plot);
  const cv::Point2d p = plot_frame(plot).to_pixel(5.0, 0.5);
  CHECK(blueness(image, nearest_pixel(p)) >= kOnLine);
  CHECK(blueness(image, nearest_pixel(p + cv::Point2d(5, 0))) <= kOffLine);
  CHECK(blueness(image, nearest_pixel(p - cv::Point2d(5, 0))) <= kOffLine);
}
