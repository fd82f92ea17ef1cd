// Points tracked with KLT on the visible faces of the model (the point half of the hybrid tracker;
// ViSP's vpMbKltTracker). Each point is detected (Shi–Tomasi) inside the image of a visible face,
// a few pixels clear of its border, and given its model point by back-projecting the pixel onto
// the face's plane at the current pose: the ray x = (x, y, 1) meets n · X = n · c at
// X = (n · c / n · x) x (camera frame, n and c the face's normal and centroid), stored in the
// object frame. It is then tracked from image to image by pyramidal Lucas–Kanade with a
// forward–backward check (points::track_klt); its reprojection error enters the robust pose
// (point_reprojection). A face with fewer than `min_face_points` gets new points, away from its
// others; points whose face is hidden, that are lost by KLT, or that the robust fit rejects are
// dropped.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/points/klt_tracking.hpp"
#include "vservo/tracker/model_edges.hpp"
#include "vservo/tracker/point_reprojection.hpp"
#include "vservo/tracker/tracker_parameters.hpp"

namespace vservo::tracker {

struct FacePoint {
  Eigen::Vector3d point_o = Eigen::Vector3d::Zero();  // on the face's plane, object frame
  int face = 0;
  cv::Point2f pixel;  // where it is in the current image
};

// The KLT settings of the face points: a 15 px window on 2 levels reaches about 7 · 2² = 28 px of
// motion; at most 10 iterations a level; the images are smoothed before (σ = 1 px) with their local
// mean removed; the rest are points::KltParameters' defaults (forward–backward 0.5 px, residual 10).
points::KltParameters face_point_klt_parameters();

// The model point under `pixel` on face `face` at pose cMo; false when the ray misses the face's
// plane in front of the camera (the face seen edge-on or behind).
bool back_project_to_face(const ModelFace& face, const Pose<double>& cMo, const CameraIntrinsics& camera,
                          const cv::Point2f& pixel, Eigen::Vector3d& point_o);

class FacePoints {
 public:
  FacePoints(const ModelGeometry& geometry, const CameraIntrinsics& camera, const TrackerParameters& parameters);

  void clear() {
    points_.clear();
    retry_at_.clear();
  }
  // Moves every point from `previous` to `next` (same size); KLT's lost points are dropped.
  void track(const cv::Mat1b& previous, const cv::Mat1b& next);
  // Drops the points of faces that are not visible and those another face hides at cMo.
  void drop_hidden(const std::vector<bool>& face_visible, const Pose<double>& cMo);
  // Drops the points either of whose coordinates the robust fit gave weight 0 (two per point, in
  // the order of observations()).
  void drop_rejected(const std::vector<double>& point_weights);
  // Gives every point the model point under its pixel at pose cMo (back-projection onto its face).
  void reanchor(const Pose<double>& cMo);
  // Detects new points on the visible faces that have fewer than min_face_points, at pose cMo.
  void refresh(const cv::Mat1b& image, const std::vector<bool>& face_visible, const Pose<double>& cMo);

  std::vector<PointObservation> observations() const;
  const std::vector<FacePoint>& points() const { return points_; }

 private:
  void detect_on_face(const cv::Mat1b& image, int face, const Pose<double>& cMo, int have);
  bool image_of_face(int face, const Pose<double>& cMo, std::vector<cv::Point>& polygon) const;
  int points_of(int face) const;

  ModelGeometry geometry_;  // a copy: the tracker that owns these points may be moved
  CameraIntrinsics camera_;
  TrackerParameters parameters_;
  points::KltParameters klt_;
  std::vector<FacePoint> points_;
  long frame_ = 0;              // refreshes so far
  std::vector<long> retry_at_;  // per face: the refresh from which a short face is searched again
};

}  // namespace vservo::tracker
