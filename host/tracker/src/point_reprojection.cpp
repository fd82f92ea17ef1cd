#include "vservo/tracker/point_reprojection.hpp"

namespace vservo::tracker {

PointReprojection point_reprojection(const PointObservation& observation, const Pose<double>& cMo) {
  PointReprojection r;
  const Eigen::Vector3d p = cMo * observation.point_o;
  if (!(p.z() > 0.0)) return r;
  const double inverse_z = 1.0 / p.z();
  const double x = p.x() * inverse_z;
  const double y = p.y() * inverse_z;
  r.valid = true;
  r.error = Eigen::Vector2d(x - observation.x, y - observation.y);
  r.rows << -inverse_z, 0.0, x * inverse_z, x * y, -(1.0 + x * x), y,  //
      0.0, -inverse_z, y * inverse_z, 1.0 + y * y, -x * y, -x;
  return r;
}

}  // namespace vservo::tracker
