#include "vservo/measurement/tracked_point_settings.hpp"

#include <algorithm>
#include <iomanip>
#include <string>

#include "vservo/points/corner_detection_parameters.hpp"

namespace vservo::measurement {

namespace {

// The scenario field a host/points validation error is about ("SsdParameters.half_window" is
// the file's half_window), so that the message names what the user wrote.
std::string field_of(const std::string& parameter) {
  const std::size_t dot = parameter.rfind('.');
  std::string name = dot == std::string::npos ? parameter : parameter.substr(dot + 1);
  if (name == "max_corners") return "count";
  return name;
}

}  // namespace

TrackedPointSettings tracked_point_defaults() {
  TrackedPointSettings s;
  s.detection.max_corners = 30;
  s.tracker = points::point_set_defaults(points::TrackingMethod::klt);
  return s;
}

TrackedPointSettings read_tracked_point_settings(FieldReader r) {
  TrackedPointSettings s = tracked_point_defaults();
  const auto method = static_cast<points::TrackingMethod>(r.choice("tracker", 1, {"ssd", "klt"}));
  s.tracker = points::point_set_defaults(method);
  s.detection.response = static_cast<points::CornerResponse>(r.choice("detector", 0, {"harris", "shi_tomasi"}));
  s.detection.max_corners = r.integer("count", s.detection.max_corners, 4, 500);
  s.min_points = r.integer("min_points", std::min(s.min_points, s.detection.max_corners), 4, 500);
  if (s.min_points > s.detection.max_corners) {
    r.fail("min_points", "must not exceed count (" + std::to_string(s.detection.max_corners) + "), got " +
                             std::to_string(s.min_points));
  }
  s.detection.quality_level = r.number("quality_level", s.detection.quality_level, 1e-6, 1.0);
  s.detection.min_distance_px = r.number("min_distance_px", s.detection.min_distance_px, 1.0, 500.0);
  s.detection.block_size = r.integer("block_size", s.detection.block_size, 3, 31);
  s.detection.subpixel = r.boolean("subpixel", s.detection.subpixel);
  s.tracker.tracking.ssd.half_window = r.integer("half_window", s.tracker.tracking.ssd.half_window, 1, 50);
  s.tracker.tracking.ssd.search_radius = r.integer("search_radius", s.tracker.tracking.ssd.search_radius, 1, 100);
  s.tracker.tracking.klt.window_size = r.integer("window_size", s.tracker.tracking.klt.window_size, 3, 101);
  s.tracker.tracking.klt.pyramid_levels = r.integer("pyramid_levels", s.tracker.tracking.klt.pyramid_levels, 0, 8);
  s.tracker.ransac_threshold_px = r.number("ransac_threshold_px", s.tracker.ransac_threshold_px, 0.01, 50.0);
  s.tracker.templates =
      static_cast<points::TemplateSource>(r.choice("templates", 0, {"predicted_view", "previous_image"}));
  // Which fields a method does not use is worth saying: a KLT window given to SSD is a mistake.
  if (method == points::TrackingMethod::ssd && (r.has("window_size") || r.has("pyramid_levels"))) {
    r.fail(r.has("window_size") ? "window_size" : "pyramid_levels", "is a KLT parameter; tracker is ssd");
  }
  if (method == points::TrackingMethod::klt && (r.has("half_window") || r.has("search_radius"))) {
    r.fail(r.has("half_window") ? "half_window" : "search_radius", "is an SSD parameter; tracker is klt");
  }
  r.finish();
  if (const auto invalid = points::validate(s.detection)) r.fail(field_of(invalid->field), invalid->message);
  if (const auto invalid = points::validate(s.tracker)) r.fail(field_of(invalid->field), invalid->message);
  return s;
}

void write_tracked_point_settings(const TrackedPointSettings& s, std::ostream& out) {
  const bool ssd = s.tracker.tracking.method == points::TrackingMethod::ssd;
  const points::CornerDetectionParameters& d = s.detection;
  out << std::setprecision(17) << std::boolalpha << "{ tracker: " << (ssd ? "ssd" : "klt")
      << ", detector: " << (d.response == points::CornerResponse::harris ? "harris" : "shi_tomasi")
      << ", count: " << d.max_corners << ", min_points: " << s.min_points << ", quality_level: " << d.quality_level
      << ", min_distance_px: " << d.min_distance_px << ", block_size: " << d.block_size << ", subpixel: " << d.subpixel;
  if (ssd) {
    out << ", half_window: " << s.tracker.tracking.ssd.half_window
        << ", search_radius: " << s.tracker.tracking.ssd.search_radius;
  } else {
    out << ", window_size: " << s.tracker.tracking.klt.window_size
        << ", pyramid_levels: " << s.tracker.tracking.klt.pyramid_levels;
  }
  out << ", ransac_threshold_px: " << s.tracker.ransac_threshold_px << ", templates: "
      << (s.tracker.templates == points::TemplateSource::predicted_view ? "predicted_view" : "previous_image") << " }";
}

}  // namespace vservo::measurement
