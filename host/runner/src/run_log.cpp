#include "vservo/runner/run_log.hpp"

#include <cmath>
#include <iomanip>
#include <limits>

#include "vservo/core/invariant.hpp"

namespace vservo::runner {

namespace {

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

}  // namespace

FeatureNames feature_names(const FeatureConfig& config) {
  return {"xn", "yn", "an", invariant_name(config.first), invariant_name(config.second), "alpha"};
}

FeatureNames moment_feature_names() { return {"xn", "yn", "an", "i1", "i2", "alpha"}; }

FeatureNames pose_feature_names() { return {"x", "y", "log_z", "tux", "tuy", "tuz"}; }

void write_run_csv(const std::vector<IterationRecord>& records, const FeatureNames& names, std::ostream& out) {
  out << "iteration,time_s,state,fault";
  for (const std::string& n : names) out << ",e_" << n;
  out << ",error_norm,vx,vy,vz,wx,wy,wz"
         ",camera_x,camera_y,camera_z,camera_tux,camera_tuy,camera_tuz"
         ",q1,q2,q3,q4,q5,q6,translation_error_mm,rotation_error_deg,visible_fraction,threshold"
         ",image_time_s,measure_ms,measured,sites,inlier_ratio,residual_px\n";
  out << std::setprecision(9);
  for (const IterationRecord& r : records) {
    // The camera pose in the object frame (oMc): where the camera is, as the trajectory plot shows.
    const Pose<double> oMc = r.cMo.inverse();
    const Eigen::Vector3d tu = theta_u(Eigen::Matrix3d(oMc.linear()));
    out << r.iteration << ',' << r.time_s << ',' << protocol::to_string(r.state) << ','
        << protocol::to_string(r.fault);
    for (int k = 0; k < 6; ++k) out << ',' << (r.error_known ? r.error(k) : kUnknown);
    out << ',' << r.error_norm;
    for (int k = 0; k < 6; ++k) out << ',' << r.velocity(k);
    for (int k = 0; k < 3; ++k) out << ',' << (r.truth_known ? oMc.translation()(k) : kUnknown);
    for (int k = 0; k < 3; ++k) out << ',' << (r.truth_known ? tu(k) : kUnknown);
    for (int k = 0; k < 6; ++k) out << ',' << r.joints(k);
    out << ',' << (r.truth_known ? r.translation_error_m * 1e3 : kUnknown) << ','
        << (r.truth_known ? r.rotation_error_rad * 180.0 / M_PI : kUnknown) << ',' << r.visible_fraction << ','
        << r.threshold << ',' << std::setprecision(16) << r.image_time_s << std::setprecision(9) << ','
        << r.measure_ms << ',' << (r.measured ? 1 : 0) << ',' << r.sites << ',' << r.inlier_ratio << ','
        << r.residual_px << '\n';
  }
}

}  // namespace vservo::runner
