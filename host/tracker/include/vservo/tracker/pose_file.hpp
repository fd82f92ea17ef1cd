// The pose cMo of the object in the camera frame as text, the way ViSP writes a vpPoseVector: six
// numbers "tx ty tz θux θuy θuz" (metres, then the rotation's θu in radians), separated by blanks
// or newlines, '#' starting a comment to the end of its line.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "vservo/common/se3.hpp"

namespace vservo::tracker {

// Either a pose or why there is none ("line 3: expected a number, got 'x'").
struct PoseFileResult {
  std::optional<Pose<double>> pose;
  std::string error;
};

PoseFileResult parse_pose_text(std::string_view text);
// Reads the file, then parse_pose_text; the error names the file.
PoseFileResult load_pose_file(const std::string& path);

// One number a line, in shortest round-trip form, after a comment naming them.
std::string to_pose_text(const Pose<double>& cMo);
// Empty on success, else why the file could not be written.
std::string save_pose_file(const Pose<double>& cMo, const std::string& path);

}  // namespace vservo::tracker
