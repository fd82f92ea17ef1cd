// How the points of a `tracked_points` measurement are chosen and tracked (docs/scenarios.md,
// "tracked_points"; paper §2.3: "points extracted using Harris detector and tracked using a SSD
// algorithm"): the corner detector that picks them in the desired image and the point-set tracker
// (host/points) that follows them, SSD at integer pixels or KLT at sub-pixel precision.
#pragma once

#include <ostream>

#include "vservo/host/field_reader.hpp"
#include "vservo/points/corner_detection_parameters.hpp"
#include "vservo/points/point_set_tracker_parameters.hpp"

namespace vservo::measurement {

struct TrackedPointSettings {
  points::CornerDetectionParameters detection;
  points::PointSetTrackerParameters tracker;
  // At least this many corners must be found in the desired image (a set of fewer points would
  // be a different object than the one the scenario asks for); read as at most `count`.
  int min_points = 8;
};

// The defaults: 30 Harris corners, 10 px apart, sub-pixel; the KLT point-set tracker.
TrackedPointSettings tracked_point_defaults();

// Reads tracker (ssd | klt), detector (harris | shi_tomasi), count, min_points, quality_level,
// min_distance_px, block_size, subpixel, half_window and search_radius (SSD), window_size and
// pyramid_levels (KLT), ransac_threshold_px (the method's default when absent) and templates
// (predicted_view | previous_image); range-checks each and then the host/points validation of the
// whole, reporting its error against the field it names. Throws SettingsError.
TrackedPointSettings read_tracked_point_settings(FieldReader reader);

// The fields read_tracked_point_settings reads back into the same settings, as one flow mapping
// (`{ tracker: ssd, … }`, numbers in round-trip form), for a settings file's tracked_points entry.
void write_tracked_point_settings(const TrackedPointSettings& settings, std::ostream& out);

}  // namespace vservo::measurement
