#pragma once
// A 3D object model in ViSP's .cao format, version V1 (the de facto format of model-based edge
// tracking, see docs/tracker.md). Coordinates are in the object frame, metres. Indices refer to
// `points`; every index in a model returned by load_cao has been range-checked.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vservo::tracker {

// A straight edge between two model points ("3D lines" section).
struct CaoLine {
  int first = 0;
  int second = 0;
  std::string name;  // optional name=... attribute, empty when absent
};

// A planar face, as a closed loop of model points in order. Faces given by their lines ("faces
// from 3D lines") are converted to this loop; `lines` then keeps the line indices they came from.
// The outward normal follows the right-hand rule of the loop (ViSP's convention: counter-clockwise
// seen from outside).
struct CaoFace {
  std::vector<int> points;
  std::vector<int> lines;  // empty for faces given by points
  std::string name;
};

// A cylinder of `radius` whose axis runs from point `axis_first` to `axis_second`; tracked by its
// two limb lines.
struct CaoCylinder {
  int axis_first = 0;
  int axis_second = 0;
  double radius = 0.0;
  std::string name;
};

// A circle of `radius` centred on point `centre`, lying in the plane through `centre`,
// `on_plane_first` and `on_plane_second`; tracked as an ellipse.
struct CaoCircle {
  double radius = 0.0;
  int centre = 0;
  int on_plane_first = 0;
  int on_plane_second = 0;
  std::string name;
};

struct CaoModel {
  std::vector<Eigen::Vector3d> points;
  std::vector<CaoLine> lines;
  std::vector<CaoFace> faces;
  std::vector<CaoCylinder> cylinders;
  std::vector<CaoCircle> circles;
};

// Why a text is not a valid model: the 1-based line of the text where it went wrong.
struct CaoError {
  int line = 0;
  std::string message;
};

// Either a model or an error, never both (errors as values: the loader is fuzzed and never throws).
struct CaoLoadResult {
  std::optional<CaoModel> model;
  CaoError error;
};

CaoLoadResult load_cao(std::string_view text);
// Reads the file, then load_cao; an unreadable file is an error at line 0.
CaoLoadResult load_cao_file(const std::string& path);

// Bounds that keep a hostile file from costing gigabytes or recursing forever: no section may
// declare more entries than kCaoMaxCount (ViSP stops at 100 000), no face more vertices, and
// load("...") includes (load_cao_file only) nest at most kCaoMaxIncludeDepth files deep.
inline constexpr long long kCaoMaxCount = 1'000'000;
inline constexpr int kCaoMaxIncludeDepth = 8;

// "line 7: expected 3 coordinates for point 2, got 2" (or the bare message at line 0).
std::string describe(const CaoError& error);

// The model as V1 text that load_cao reads back to an equal model: coordinates in shortest
// round-trip form, faces with `lines` in the faces-from-lines section, the others (in their order)
// in the faces-from-points section, names quoted when they hold blanks or '#'. Names must not hold
// '"' or control characters (load_cao never produces such names). Includes come out flattened.
std::string to_cao_text(const CaoModel& model);

}  // namespace vservo::tracker
