// Which parts of which model edges the camera sees at a pose (Comport et al. 2006, §4; ViSP's
// vpMbtPolygon): back-face test with appear/disappear hysteresis, near/far clipping of each edge in
// 3D, clipping of its projection to the image, and a depth test of points on it against the
// model's faces (hidden edges of non-convex objects).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/tracker/model_edges.hpp"
#include "vservo/tracker/tracker_parameters.hpp"

namespace vservo::tracker {

// Angle (radians) between a face's outward normal and the ray from the face centroid to the camera.
double face_view_angle(const ModelFace& face, const Pose<double>& cMo);

// Updates face visibility with hysteresis: a hidden face appears below angle_appear, a visible one
// disappears above angle_disappear (both in degrees in `parameters`). `visible` holds the previous
// state (resized to the face count, new entries hidden).
void update_face_visibility(const ModelGeometry& geometry, const Pose<double>& cMo,
                            const TrackerParameters& parameters, std::vector<bool>& visible);

// The visible part of an edge: its 3D parameters t0 < t1 on first + t (second − first), after
// near/far clipping and clipping of the projection to the image shrunk by `margin` pixels.
struct VisibleSegment {
  int edge = 0;
  double t0 = 0.0;
  double t1 = 1.0;
};

// Clips a + t (b − a) (camera frame), t in [t0, t1], to depths in [near_clip, far_clip] and its
// projection to the image shrunk by `margin` pixels; false when nothing is left.
bool clip_segment(const Eigen::Vector3d& a_c, const Eigen::Vector3d& b_c, const CameraIntrinsics& camera,
                  const TrackerParameters& parameters, double margin, double& t0, double& t1);

// Edges with at least one visible adjacent face (or none: free lines), clipped. Does not test
// occlusion by other faces: see point_is_hidden.
std::vector<VisibleSegment> visible_segments(const ModelGeometry& geometry, const std::vector<bool>& face_visible,
                                             const Pose<double>& cMo, const CameraIntrinsics& camera,
                                             const TrackerParameters& parameters, double margin);

// Faces in the camera frame, computed once per frame for the depth test.
struct CameraFace {
  std::vector<Eigen::Vector3d> vertices;
  Eigen::Vector3d normal;
  double offset = 0.0;  // normal · X = offset on the plane
  int axis_u = 0;       // the two coordinates used for the point-in-polygon test
  int axis_v = 1;
};
std::vector<CameraFace> faces_in_camera(const ModelGeometry& geometry, const Pose<double>& cMo);

// True when a face other than the edge's own lies strictly between the camera and `point_c`
// (camera frame): the ray from the optical centre meets it at a depth below (1 − 1e-4) of the
// point's.
bool point_is_hidden(const std::vector<CameraFace>& faces, const ModelEdge& edge, const Eigen::Vector3d& point_c);

}  // namespace vservo::tracker
