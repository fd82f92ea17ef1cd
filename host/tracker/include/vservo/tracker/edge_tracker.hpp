// The per-frame loop of the model-based edge tracker (Comport et al. 2006): from the previous pose,
// find the visible model edges, sample sites along them, search each site's Moving Edge, estimate
// the pose by robust VVS, grade the frame and, when it fails, report it and start the next frame
// again from the last good pose. With FeatureSet::hybrid, KLT points on the visible faces
// (face_points) are tracked first, predict the pose from which the edges are searched, and enter
// the robust fit with the edges.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "vservo/common/se3.hpp"
#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/tracker/cao_model.hpp"
#include "vservo/tracker/edge_consistency.hpp"
#include "vservo/tracker/face_points.hpp"
#include "vservo/tracker/model_edges.hpp"
#include "vservo/tracker/moving_edge_masks.hpp"
#include "vservo/tracker/pose_estimator.hpp"
#include "vservo/tracker/tracker_parameters.hpp"
#include "vservo/tracker/visible_edges.hpp"

namespace vservo::tracker {

enum class TrackingStatus { ok, lost };
const char* to_string(TrackingStatus status);

// Thresholds of failure detection: a frame is lost when fewer than `min_sites` edge points were
// found, when fewer than `min_inlier_ratio` of them are inliers of the robust fit, when the fit's
// weighted RMS residual exceeds `max_residual_px`, or when the pose is not finite or behind the camera.
struct FailureCriteria {
  int min_sites = 12;
  double min_inlier_ratio = 0.4;
  double max_residual_px = 2.0;
};

struct FrameQuality {
  TrackingStatus status = TrackingStatus::ok;
  int sites_sampled = 0;  // sites searched
  int sites = 0;          // sites with a Moving Edge match, used by the pose estimate
  int inliers = 0;        // of those, weight > 0.5
  int points = 0;         // hybrid: KLT points in the fit
  int point_inliers = 0;  // of those, both coordinates of weight > 0.5
  double residual_px = 0.0;  // weighted RMS over the sites and the points' coordinates
  int iterations = 0;
  double points_ms = 0.0;  // hybrid: KLT and the pose they predict
  double moving_edges_ms = 0.0;
  double pose_ms = 0.0;
  double refresh_ms = 0.0;  // hybrid: dropping rejected points, detecting new ones
};

// A site of the current frame, for drawing and for the next frame's contrast test.
struct TrackedSite {
  int edge = 0;  // model edge, or edges + 2 c + side for a limb of cylinder c
  double t = 0.0;  // parameter along the edge, 0 at its first point
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // measured edge point
  double contrast = 0.0;
  double weight = 0.0;
};

class EdgeTracker {
 public:
  // Throws TrackerParameterError for invalid parameters.
  EdgeTracker(const CaoModel& model, const CameraIntrinsics& camera, const TrackerParameters& parameters);

  void initialise(const Pose<double>& cMo);
  // gray: 8-bit single channel of the camera's size.
  FrameQuality track(const cv::Mat& gray);

  const Pose<double>& pose() const { return cMo_; }
  const std::vector<TrackedSite>& sites() const { return sites_; }
  const ModelGeometry& geometry() const { return geometry_; }
  const std::vector<bool>& face_visibility() const { return face_visible_; }
  // The limb `side` of cylinder `c` at the current pose, clipped; false when it is not seen.
  bool visible_limb(std::size_t c, int side, double margin, Eigen::Vector3d& a_c, Eigen::Vector3d& b_c) const;
  std::size_t cylinder_count() const { return cylinders_.size(); }
  // Points of circle k's rim seen at the current pose (not behind a face, not behind its
  // cylinder), camera frame, about `step_px` apart in the image.
  // `faces`: faces_in_camera at the current pose.
  std::vector<Eigen::Vector3d> visible_rim(std::size_t k, double margin, double step_px,
                                           const std::vector<CameraFace>& faces) const;
  std::size_t circle_count() const { return circles_.size(); }
  const TrackerParameters& parameters() const { return parameters_; }
  // Edge-only or hybrid from the next frame on (switching to edges drops the points).
  void set_features(FeatureSet features);
  const std::vector<FacePoint>& face_points() const { return face_points_.points(); }
  const CameraIntrinsics& camera() const { return camera_; }
  FailureCriteria& failure_criteria() { return failure_; }
  PoseEstimatorSettings& estimator_settings() { return estimator_; }

 private:
  // The contrast last measured at a point of an edge, kept for up to kContrastMemoryFrames frames
  // while the point finds no inlier match, so that a weak edge whose match failed is not taken over
  // by a strong neighbour (a silhouette, an occluder's border) as soon as it has no history.
  struct ContrastMemory {
    double t;
    double contrast;
    int age;
  };
  struct Sample {
    int edge;
    double t;
    ContrastMemory memory;  // contrast 0 when none
    Eigen::Vector2d pixel;
    Eigen::Vector2d normal;
  };
  // One search from the pose cMo_: sites, their Moving Edges, the robust pose.
  struct Pass {
    std::vector<Sample> samples;
    std::vector<int> match_of_sample;  // index in `sites`, −1 when no edge was found
    std::vector<TrackedSite> sites;
    std::vector<std::pair<Eigen::Vector2d, double>> second_matches;  // per site: runner-up pixel, contrast
    PoseEstimate estimate;
    double moving_edges_ms = 0.0;
    double pose_ms = 0.0;
  };
  Pass run_pass(const cv::Mat& gray, const std::vector<PointObservation>& points) const;
  PoseEstimate consistent_pose(const std::vector<EdgeObservation>& observations,
                               const std::vector<PointObservation>& points,
                               const std::vector<TrackedSite>& sites) const;
  std::vector<PointObservation> track_points(const cv::Mat& gray);
  void update_points(const cv::Mat& gray, const PoseEstimate& estimate, bool ok);
  void sample_sites(std::vector<Sample>& samples) const;
  void sample_segment(int feature, const Eigen::Vector3d& a_c, const Eigen::Vector3d& b_c, double t0, double t1,
                      const ModelEdge& owner, const std::vector<CameraFace>& faces,
                      const std::vector<Eigen::Vector2d>& hidden_points, std::vector<Sample>& samples) const;
  std::vector<Eigen::Vector2d> hidden_edge_points(const std::vector<VisibleSegment>& segments,
                                                  const std::vector<CameraFace>& faces) const;
  EdgeObservation observation_of(int feature, const Eigen::Vector2d& pixel) const;
  ContrastMemory remembered_contrast(int edge, double t, double tolerance) const;
  void remember_contrasts(const std::vector<Sample>& samples, const std::vector<int>& match_of_sample,
                          const PoseEstimate& estimate, bool ok);
  FrameQuality grade(const PoseEstimate& estimate, int sampled) const;
  bool hybrid() const { return parameters_.features == FeatureSet::hybrid; }

  ModelGeometry geometry_;
  std::vector<CaoCylinder> cylinders_;  // their features follow the edges': edges + 2 c + side
  // A model circle in the object frame; a cylinder's cap is tracked only when seen from outside
  // the cylinder (from inside, the body hides the far half of the rim). Features: edges +
  // 2 cylinders + k.
  struct ModelCircle {
    Eigen::Vector3d centre;
    Eigen::Vector3d normal;
    double radius;
    bool is_cap;
    Eigen::Vector3d outward;  // for a cap: along the axis, away from the cylinder's body
  };
  std::vector<ModelCircle> circles_;
  void add_circle(const CaoCircle& circle);
  void sample_circle(std::size_t k, double margin, const std::vector<CameraFace>& faces,
                     std::vector<Sample>& samples) const;
  std::vector<Eigen::Vector3d> points_;
  CameraIntrinsics camera_;
  TrackerParameters parameters_;
  MovingEdgeMasks masks_;
  FailureCriteria failure_;
  PoseEstimatorSettings estimator_;
  EdgeConsistencySettings consistency_;
  Pose<double> cMo_ = Pose<double>::Identity();
  Pose<double> last_good_ = Pose<double>::Identity();
  std::vector<bool> face_visible_;
  std::vector<TrackedSite> sites_;
  std::vector<std::vector<ContrastMemory>> memory_by_edge_;  // per edge, sorted by t
  FacePoints face_points_;
  cv::Mat1b previous_;  // the last image, which the face points are tracked from
};

}  // namespace vservo::tracker
