// Parameters of the edge tracker (Moving Edges and visibility), with their defaults, and their
// YAML file (cv::FileStorage). Defaults are ViSP's vpMe / vpMbEdgeTracker defaults where ViSP has
// one (mask 5, 180 masks, range 4, μ1 = μ2 = 0.5, sample step 10), see docs/tracker.md.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace vservo::tracker {

// What the pose is estimated from, decided again at every frame: the model's edges alone, or the
// edges and KLT points tracked on the visible faces (hybrid; ViSP's vpMbGenericTracker EDGE|KLT).
enum class FeatureSet { edge, hybrid };
const char* to_string(FeatureSet features);
std::optional<FeatureSet> parse_feature_set(const std::string& text);  // "edge" or "hybrid"

struct TrackerParameters {
  int mask_size = 5;        // side of the oriented step masks, odd, pixels
  int mask_count = 180;     // number of mask orientations over [0, π) (one per degree)
  int range = 4;            // search ±range pixels along the edge normal
  double threshold = 10.0;  // minimum normalised contrast (grey levels across the edge, 0–255)
  double mu1 = 0.5;         // contrast may fall to (1 − μ1) of the previous frame's
  double mu2 = 0.5;         // contrast may rise to (1 + μ2) of the previous frame's
  int sample_step = 10;     // pixels between two sites along a projected edge
  double angle_appear_deg = 90.0;     // a hidden face appears when its view angle drops below this
  double angle_disappear_deg = 90.0;  // a visible face disappears when its view angle exceeds this
  double near_clip = 0.001;  // metres, in front of the camera
  double far_clip = 100.0;   // metres
  FeatureSet features = FeatureSet::edge;
  double edge_weight = 1.0;    // multiplies the edge distances and their rows in the robust fit
  double point_weight = 1.0;   // multiplies the point reprojection errors and their rows
  int min_face_points = 12;    // a visible face with fewer tracked points gets new ones detected
  int max_face_points = 30;    // points detected on a face, at most
  double point_spacing_px = 10.0;  // minimum distance between two points of a face, pixels
  // A point is kept only where the image's gradient along its window's weaker direction has at
  // least this RMS (grey levels per pixel; √λ_min of the structure tensor): Gaussian noise of σ
  // alone gives σ/√2 (1.4 for σ = 2), and KLT slides along weaker texture.
  double point_min_gradient = 3.0;
};

// A parameter file that cannot be used; what() names the file and the key.
class TrackerParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws TrackerParameterError when a value is out of its domain (named in the message).
void validate(const TrackerParameters& parameters);

// Reads the keys of TrackerParameters from a YAML (or XML/JSON) file; every key is optional and
// keeps its default when absent; an unknown key, a non-numeric value or an invalid value is an error.
TrackerParameters load_tracker_parameters(const std::string& path);

}  // namespace vservo::tracker
