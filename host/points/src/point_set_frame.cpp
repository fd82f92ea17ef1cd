#include "vservo/points/point_set_frame.hpp"

#include <algorithm>

namespace vservo::points {

std::size_t PointSetFrame::count(PointOrigin origin) const {
  return static_cast<std::size_t>(std::count(origins.begin(), origins.end(), origin));
}

bool PointSetFrame::all_measured() const {
  return state == PointSetState::tracking && count(PointOrigin::predicted) == 0 && count(PointOrigin::lost) == 0;
}

}  // namespace vservo::points
