// Sub-pixel dense moments from the grey levels of the object's boundary. A binarised image keeps
// only which pixel centres are inside, so its moments move in steps as the boundary crosses pixel
// centres (a staircase error that bounds how precisely the features — third- to fifth-order
// invariants above all — can be servoed). A camera pixel on the boundary integrates the light of
// both sides, so its grey level says how much of it the object covers. Graded moments weight
// each pixel by
//
//   w(I) = clamp((I − low) / (high − low), 0, 1)          (bright object; 1 − w for a dark one)
//
// between a level `low` above the background and `high` below the object, so the interior counts
// fully, the background not at all, and boundary pixels by their coverage. For integer grey
// levels the layer-cake identity w(I) = 1/(high − low) · Σ_{t = low}^{high − 1} [I > t] makes them
// the mean of the binary moments over the thresholds low … high − 1; DenseMomentEngine's
// compute_graded gets that mean in one pass (dense_moments.hpp).
#pragma once

#include <opencv2/core.hpp>

#include "vservo/common/moment_set.hpp"
#include "vservo/host/dense_moments.hpp"

namespace vservo {

// Levels from the image itself: Otsu's threshold splits the histogram into background and object;
// each class's level is its median and its noise the spread of the pixels near it; `low` and
// `high` sit `noise_sigmas` noise widths inside the two levels, so that sensor noise on the flat
// parts does not leak into the weights. The default of 5 is what an image needs: a background
// pixel exceeds its level by kσ with probability Q(k), so a 640 × 480 background leaks
// 3·10⁵ · Q(3) ≈ 400 pixels at k = 3 — scattered over the whole image, where the x⁵ weights of
// the fifth-order invariants make them count — and 3·10⁵ · Q(5) ≈ 0.1 at k = 5. When the classes are too close for that (fewer than
// `min_span` levels between low and high), returns the binary split at Otsu's threshold
// (high = low + 1, i.e. plain binarisation). Throws std::invalid_argument as otsu_threshold does.
GradedBinarization graded_binarization(const cv::Mat& gray, ObjectPolarity polarity, double noise_sigmas = 5.0,
                                       int min_span = 8);

// engine.compute_graded, which throws std::invalid_argument on an invalid binarization or image.
MomentSet<double> graded_dense_moments(const DenseMomentEngine& engine, const cv::Mat& gray,
                                       const GradedBinarization& binarization);

}  // namespace vservo
