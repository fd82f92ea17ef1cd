// OpenCV's own log silenced, so that a host tool's error is the one line run_tool prints.
#pragma once

namespace vservo {

void silence_opencv_log();

}  // namespace vservo
