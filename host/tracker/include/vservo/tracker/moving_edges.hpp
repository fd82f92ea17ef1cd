// The Moving Edges search at one site (Bouthemy 1989; Comport et al. 2006, §3.1): scan ±range
// one-pixel steps (along the dominant axis) along the normal of the projected model edge, convolve the oriented mask at each
// candidate pixel, keep the candidate whose normalised contrast passes the threshold and, when the
// site had a contrast in the previous frame, stays within [1 − μ1, 1 + μ2] of it. Among those the
// strongest wins (ViSP prefers the contrast closest to the previous one, which moves the match
// off the peak by a pixel when the lighting raises the contrast); a parabola through the
// responses of its two neighbours gives the sub-pixel position along the normal.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vservo/tracker/moving_edge_masks.hpp"
#include "vservo/tracker/tracker_parameters.hpp"

namespace vservo::tracker {

struct MovingEdgeSite {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();      // on the projected model edge
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();    // unit normal of the projected edge, pixels
  double previous_contrast = 0.0;  // signed contrast found in the previous frame; 0 when none
};

struct MovingEdgeMatch {
  bool found = false;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // sub-pixel edge point on the site's normal
  double contrast = 0.0;                            // signed normalised contrast of the match
  double offset = 0.0;                              // along the normal from the site, pixels
  // The runner-up peak, a second hypothesis for the pose estimate to choose from (Vacchetti,
  // Lepetit, Fua 2004: multiple hypotheses per site in clutter).
  bool has_second = false;
  Eigen::Vector2d second_pixel = Eigen::Vector2d::Zero();
  double second_contrast = 0.0;
};

MovingEdgeMatch search_moving_edge(const cv::Mat& gray, const MovingEdgeMasks& masks,
                                   const TrackerParameters& parameters, const MovingEdgeSite& site);

}  // namespace vservo::tracker
