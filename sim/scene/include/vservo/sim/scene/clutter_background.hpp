// The cluttered background behind the object: a texture of random rectangles, blobs and lines of
// many grey levels over smooth noise — strong edges everywhere, including right next to the
// object, which is what makes edge tracking hard. It drifts slowly across the image (a camera pan
// over a far wall), by sub-pixel warping.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace vservo::sim::scene {

class ClutterBackground {
 public:
  // A background for images of `image_size`, with `margin` pixels of extra texture on every side
  // so it can drift by up to that much.
  ClutterBackground(cv::Size image_size, std::uint64_t seed, int margin = 64);

  // The image_size view of the wall, shifted by (dx, dy) pixels (|dx|, |dy| ≤ margin).
  cv::Mat1f view(double dx, double dy) const;

 private:
  cv::Mat1f wall_;
  cv::Size image_size_;
  int margin_;
};

}  // namespace vservo::sim::scene
