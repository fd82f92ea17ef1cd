#pragma once
// Faces seen so nearly edge-on that their image is thinner than a pixel. The back-face test
// (visible_edges) decides on the estimated pose, and at a view angle of 90° its answer is within
// the pose's uncertainty: a face the estimate shows 0.1 px wide may in truth be turned away by a
// few pixels (the nonconvex block's inner wall at frame 113, docs/tracker.md). Its edges then
// all fall on one image step, and the edges it alone makes visible — its far side, against a face
// turned away — may not be in the image at all; their sites pull the pose until the face is
// exactly edge-on. Such a face is treated as hidden: the edges it shares with a visible face stay
// tracked through that face, the others are not tracked.
#include <vector>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/tracker/model_edges.hpp"

namespace vservo::tracker {

// Below this image width (pixels) a face's two sides are within one pixel of each other.
inline constexpr double kMinFaceWidthPx = 1.0;

// Width in pixels of the narrowest band holding the face's projected vertices, measured across
// each of the projected sides (exact for a convex face: its narrowest band rests on a side; for a
// non-convex one, at least the true width). Infinite when a vertex is not in front of the camera
// (z ≤ 0): such a face is not seen edge-on.
double face_image_width(const ModelFace& face, const Pose<double>& cMo, const CameraIntrinsics& camera);

// Sets visible[f] to false for every face narrower than `min_width_px` at cMo (visible: one entry
// per face, as update_face_visibility leaves it).
void hide_thin_faces(const ModelGeometry& geometry, const Pose<double>& cMo, const CameraIntrinsics& camera,
                     double min_width_px, std::vector<bool>& visible);

}  // namespace vservo::tracker
