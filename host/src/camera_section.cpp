#include "vservo/host/camera_section.hpp"

namespace vservo {

namespace {

constexpr double kHuge = 1e9;

}  // namespace

CameraIntrinsics read_camera_section(FieldReader r, const CameraIntrinsics& fallback) {
  CameraIntrinsics c = fallback;
  c.width = r.integer("width", c.width, 16, 8192);
  c.height = r.integer("height", c.height, 16, 8192);
  c.px = r.number("px", c.px, 1.0, kHuge);
  c.py = r.number("py", c.py, 1.0, kHuge);
  c.u0 = r.number("u0", c.u0, -kHuge, kHuge);
  c.v0 = r.number("v0", c.v0, -kHuge, kHuge);
  const std::vector<double> d = r.number_list("distortion", 4, 5);
  if (!d.empty()) c.distortion = d;
  // Deliberate calibration errors relative to the values above (paper §2.2.2).
  const double focal_scale = r.number("focal_scale", 1.0, 0.1, 10.0);
  c.px *= focal_scale;
  c.py *= focal_scale;
  const std::array<double, 2> shift = r.numbers<2>("principal_point_shift", {0.0, 0.0});
  c.u0 += shift[0];
  c.v0 += shift[1];
  // The camera as used, after the deliberate errors, blamed on the field that made it implausible.
  if (const CameraProblem problem = camera_problem(c); !problem.field.empty()) {
    std::string field = problem.field;
    if (field == "principal_point") field = shift[0] != 0.0 || shift[1] != 0.0 ? "principal_point_shift" : "u0";
    if ((field == "px" || field == "py") && focal_scale != 1.0) field = "focal_scale";
    r.fail(field, problem.what);
  }
  r.finish();
  return c;
}

}  // namespace vservo
