// 2D–3D correspondences as text, one "X Y Z u v" a line (model point in metres, object frame; its
// pixel), '#' starting a comment to the end of its line, blank lines skipped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "vservo/tracker/point_correspondence.hpp"

namespace vservo::tracker {

// The correspondences, or (with none) why not: "line 4: expected 5 numbers 'X Y Z u v', got 4".
struct CorrespondenceFileResult {
  std::vector<PointCorrespondence> correspondences;
  std::string error;
  bool ok() const { return error.empty(); }
};

CorrespondenceFileResult parse_correspondences(std::string_view text);
// Reads the file, then parse_correspondences; the error names the file.
CorrespondenceFileResult load_correspondence_file(const std::string& path);

}  // namespace vservo::tracker
