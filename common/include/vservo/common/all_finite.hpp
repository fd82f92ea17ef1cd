// Whether every coefficient of a matrix is finite. Eigen's allFinite() tests x − x == x − x on every
// coefficient, which for an exact (fixed-point) scalar, without infinity or NaN, is true by
// construction but costs a subtraction and a comparison each: 72 calls for a 6 × 6 at -Os. An exact
// scalar's overflows are counted instead (fixed_point.hpp), and the callers check the count.
#pragma once

#include <limits>

#include <Eigen/Core>

namespace vservo {

template <typename Derived>
bool all_finite(const Eigen::DenseBase<Derived>& m) {
  if constexpr (std::numeric_limits<typename Derived::Scalar>::is_exact) {
    return true;
  } else {
    return m.allFinite();
  }
}

}  // namespace vservo
