// Pyramidal Lucas–Kanade (Bouguet 2000, cv::calcOpticalFlowPyrLK): each point's window is moved
// to sub-pixel precision by Gauss–Newton steps on the window's grey-level difference, from the
// coarsest pyramid level down, with a forward-backward check (Kalal, Mikolajczyk & Matas 2010):
// the tracked point is tracked back into the first image and must return within
// max_forward_backward_px of where it started. Both images are first smoothed by a Gaussian of
// presmooth_sigma_px: Lucas–Kanade interpolates the image bilinearly between pixels, which is
// exact only for content well below the pixel grid's Nyquist frequency; sharp texture otherwise
// biases the sub-pixel result by a few hundredths of a pixel, differently for each fraction of a
// pixel (on the plate of tests/points: worst 0.060 px without, 0.036 px with σ = 1 px).
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "vservo/points/parameter_error.hpp"
#include "vservo/points/point_track.hpp"

namespace vservo::points {

struct KltParameters {
  int window_size = 21;     // side of the window at every pyramid level, odd
  int pyramid_levels = 3;   // levels above the image: motions up to about window · 2^levels / 2 px
  int max_iterations = 30;  // per level
  double epsilon_px = 0.01;  // a step smaller than this ends a level's iterations
  double min_eigen_threshold = 1e-4;  // OpenCV's: smaller normalised λ_min of the gradients is lost
  double max_forward_backward_px = 0.5;
  double presmooth_sigma_px = 1.0;  // 0: the images as they are
  // Mean absolute grey-level difference of the windows beyond which the point is lost: matched
  // windows differ by the sensor noise (about 0.8 σ √2) and resampling, a few levels; part of the
  // window hidden by an occluder adds its contrast times the hidden fraction.
  double max_mean_residual = 10.0;
};

std::optional<ParameterError> validate(const KltParameters& parameters);

// Tracks `points` (pixels of `previous`) into `next` (same size). Parameters must be valid; an
// invalid set, or images of different sizes, lose every point.
std::vector<PointTrack> track_klt(const cv::Mat1b& previous, const cv::Mat1b& next,
                                  const std::vector<cv::Point2f>& points, const KltParameters& parameters);

}  // namespace vservo::points
