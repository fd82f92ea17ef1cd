// A camera's intrinsics as a section of a settings file (docs/scenarios.md, "camera"): px, py, u0,
// v0, width, height, distortion, and deliberate calibration errors relative to them (focal_scale,
// principal_point_shift: paper §2.2.2) — every field optional, range-checked.
#pragma once

#include "vservo/host/camera_intrinsics.hpp"
#include "vservo/host/field_reader.hpp"

namespace vservo {

// The fields absent from the section keep `fallback`'s values.
CameraIntrinsics read_camera_section(FieldReader reader, const CameraIntrinsics& fallback);

}  // namespace vservo
