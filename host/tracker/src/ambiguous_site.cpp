#include "vservo/tracker/ambiguous_site.hpp"

#include <cmath>

namespace vservo::tracker {

bool site_is_ambiguous(const Eigen::Vector2d& pixel, const Eigen::Vector2d& direction, const Eigen::Vector2d& normal,
                       const std::vector<Eigen::Vector2d>& hidden_points, double distance_px) {
  for (const Eigen::Vector2d& h : hidden_points) {
    const Eigen::Vector2d d = h - pixel;
    if (std::abs(d.dot(normal)) < distance_px && std::abs(d.dot(direction)) < distance_px) return true;
  }
  return false;
}

}  // namespace vservo::tracker
