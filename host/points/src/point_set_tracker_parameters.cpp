#include "vservo/points/point_set_tracker_parameters.hpp"

#include <cmath>
#include <string>

namespace vservo::points {

std::optional<ParameterError> validate(const PointSetTrackerParameters& p) {
  if (auto invalid = validate(p.tracking)) return invalid;
  const auto error = [](const std::string& field, const std::string& rule, double value) {
    const std::string name = "PointSetTrackerParameters." + field;
    return ParameterError{name, name + " " + rule + ", got " + std::to_string(value)};
  };
  if (p.templates != TemplateSource::predicted_view && p.templates != TemplateSource::previous_image) {
    return error("templates", "must be predicted_view or previous_image", static_cast<double>(p.templates));
  }
  if (!(std::isfinite(p.ransac_threshold_px) && p.ransac_threshold_px > 0.0)) {
    return error("ransac_threshold_px", "must be positive and finite", p.ransac_threshold_px);
  }
  if (!(std::isfinite(p.residual_outlier_ratio) && p.residual_outlier_ratio >= 1.0)) {
    return error("residual_outlier_ratio", "must be finite and at least 1", p.residual_outlier_ratio);
  }
  if (p.min_inliers < 4) return error("min_inliers", "must be at least 4 (a homography needs 4 points)", p.min_inliers);
  if (!(p.min_inlier_fraction >= 0.0 && p.min_inlier_fraction <= 1.0)) {
    return error("min_inlier_fraction", "must be within [0, 1]", p.min_inlier_fraction);
  }
  if (p.orb_features < 8) return error("orb_features", "must be at least 8", p.orb_features);
  if (!(p.orb_ratio > 0.0 && p.orb_ratio <= 1.0)) return error("orb_ratio", "must be in (0, 1]", p.orb_ratio);
  if (!(std::isfinite(p.orb_ransac_threshold_px) && p.orb_ransac_threshold_px > 0.0)) {
    return error("orb_ransac_threshold_px", "must be positive and finite", p.orb_ransac_threshold_px);
  }
  if (p.min_orb_inliers < 4) return error("min_orb_inliers", "must be at least 4", p.min_orb_inliers);
  return std::nullopt;
}

PointSetTrackerParameters point_set_defaults(TrackingMethod method) {
  PointSetTrackerParameters parameters;
  parameters.tracking.method = method;
  parameters.ransac_threshold_px = method == TrackingMethod::ssd ? 1.5 : 0.3;
  return parameters;
}

}  // namespace vservo::points
