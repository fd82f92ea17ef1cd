#include "vservo/host/opencv_log.hpp"

#include <opencv2/core/utils/logger.hpp>

namespace vservo {

void silence_opencv_log() { cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT); }

}  // namespace vservo
