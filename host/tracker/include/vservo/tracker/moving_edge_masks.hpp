// Oriented step masks of the Moving Edges (Bouthemy 1989): for a normal direction φ, the
// coefficient at offset (dx, dy) from the centre is the signed distance d = dx cos φ + dy sin φ of
// that pixel centre to the edge through the centre, clamped to [−1, 1] (an anti-aliased step), on
// the disc of radius size/2 + ½. The response to an ideal step edge is largest where the mask
// centre is on the edge; it is positive when the image is brighter on the +normal side.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace vservo::tracker {

class MovingEdgeMasks {
 public:
  MovingEdgeMasks(int size, int count);

  int size() const { return size_; }
  int count() const { return count_; }
  int half() const { return size_ / 2; }

  // Mask index for a normal angle φ (radians, any value) and the sign to apply to its response:
  // masks cover φ in [0, π); φ + π is the same mask negated.
  int index_of(double normal_angle, double& sign) const;

  // Normalised contrast at pixel (u, v): Σ c·I / Σ_{c>0} c, in grey levels (the mean intensity step
  // across the edge for an ideal step). (u, v) must be at least half() pixels inside the image.
  double response(const cv::Mat& gray, int mask, int u, int v) const;

  const float* coefficients(int mask) const { return &coefficients_[static_cast<std::size_t>(mask * size_ * size_)]; }

 private:
  int size_;
  int count_;
  std::vector<float> coefficients_;  // count × size × size, row-major per mask
  std::vector<float> normalisers_;   // 1 / Σ_{c>0} c per mask
};

}  // namespace vservo::tracker
