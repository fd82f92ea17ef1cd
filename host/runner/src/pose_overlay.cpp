#include "vservo/runner/pose_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vservo::runner {
namespace {

// BGR (functions: a cv::Scalar constant's constructor could throw before main).
cv::Scalar measured_colour() { return {0, 255, 0}; }
cv::Scalar desired_colour() { return {255, 0, 0}; }
cv::Scalar lost_colour() { return {0, 0, 255}; }
constexpr int kLineWidthPx = 2;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// A pose already within these of the desired one at the start counts as no displacement.
constexpr double kNoTranslationM = 1e-3;
constexpr double kNoRotationRad = 0.5 * M_PI / 180.0;

// Text on a dark band, legible over any image.
void label(cv::Mat& image, const std::string& text, cv::Point origin, double scale, const cv::Scalar& colour) {
  int baseline = 0;
  const int thickness = std::max(1, static_cast<int>(std::lround(2 * scale)));
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  cv::rectangle(image, cv::Rect(origin.x - 3, origin.y - size.height - 3, size.width + 6, size.height + baseline + 6),
                cv::Scalar(30, 30, 30), cv::FILLED);
  cv::putText(image, text, origin, kFont, scale, colour, thickness, cv::LINE_AA);
}

}  // namespace

PoseOverlay::PoseOverlay(const tracker::CaoModel& model, const CameraIntrinsics& camera,
                         const Pose<double>& desired_cMo, const std::string& dir, double fps)
    : drawing_(model, camera),
      desired_cMo_(desired_cMo),
      video_path_((std::filesystem::path(dir) / "overlay.avi").string()),
      strip_path_((std::filesystem::path(dir) / "overlay_strip.png").string()),
      fps_(fps) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the output folder: " + ec.message());
  if (!(fps > 0.0) || !std::isfinite(fps)) throw std::invalid_argument(video_path_ + ": the frame rate must be > 0");
  // Opened now, at the camera's size, so that a run cannot start without its video. OpenCV's own
  // MJPG writer: no codec library needed, in every OpenCV 4 build.
  video_size_ = cv::Size(camera.width, camera.height);
  video_.open(video_path_, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps_, video_size_);
  if (!video_.isOpened()) throw std::runtime_error(video_path_ + ": cannot write the video (OpenCV MJPG writer)");
}

cv::Mat3b PoseOverlay::picture(const cv::Mat1b& image, const measurement::Observation& observation) {
  cv::Mat3b colour;
  cv::cvtColor(image, colour, cv::COLOR_GRAY2BGR);
  cv::Mat canvas = colour;
  drawing_.draw(canvas, desired_cMo_, desired_colour(), kLineWidthPx);
  if (observation.valid) {
    drawing_.draw(canvas, observation.cMo, measured_colour(), kLineWidthPx);
  } else {
    label(canvas, "lost", {10, 30}, 0.8, lost_colour());
  }
  return colour;
}

double PoseOverlay::remaining(const Pose<double>& cMo) const {
  // c*Mc: the camera's displacement from the desired pose.
  const auto displacement = [this](const Pose<double>& c) {
    const Pose<double> e = desired_cMo_ * c.inverse();
    return std::make_pair(e.translation().norm(), Eigen::AngleAxisd(e.linear()).angle());
  };
  const auto [t0, r0] = displacement(*first_cMo_);
  const auto [t, r] = displacement(cMo);
  double ratio = 0.0;
  if (t0 > kNoTranslationM) ratio = std::max(ratio, t / t0);
  if (r0 > kNoRotationRad) ratio = std::max(ratio, r / r0);
  return ratio;
}

PoseOverlay::Thumbnail PoseOverlay::thumbnail(const cv::Mat3b& picture, int image) {
  Thumbnail t{image, {}};
  const int height = std::max(1, static_cast<int>(std::lround(static_cast<double>(kThumbnailWidth) * picture.rows / picture.cols)));
  cv::resize(picture, t.pixels, cv::Size(kThumbnailWidth, height), 0.0, 0.0, cv::INTER_AREA);
  label(t.pixels, "image " + std::to_string(image), {8, 22}, 0.55, cv::Scalar(255, 255, 255));
  return t;
}

void PoseOverlay::observe(const source::Frame& frame, const measurement::Observation& observation,
                          const IterationRecord& record) {
  if (frame.image.empty() || finished_) return;
  const cv::Mat3b shown = picture(frame.image, observation);
  if (shown.size() != video_size_) {
    // The writer would drop the frame without a word.
    throw std::runtime_error(video_path_ + ": image " + std::to_string(record.iteration) + " is " +
                             std::to_string(shown.cols) + " x " + std::to_string(shown.rows) + ", the camera " +
                             std::to_string(video_size_.width) + " x " + std::to_string(video_size_.height));
  }
  video_.write(shown);
  const Thumbnail now = thumbnail(shown, record.iteration);
  if (!first_) first_ = now;
  if (observation.valid) {
    if (!first_cMo_) {
      first_cMo_ = observation.cMo;
    } else if (milestones_.size() < static_cast<std::size_t>(kMilestones)) {
      const double threshold = std::ldexp(1.0, -static_cast<int>(milestones_.size()) - 1);  // ½, ¼, …
      if (remaining(observation.cMo) <= threshold) milestones_.push_back(now);
    }
  }
  last_ = now;
}

std::vector<std::string> PoseOverlay::finish() {
  std::vector<std::string> written;
  if (finished_) return written;
  finished_ = true;
  video_.release();
  if (!first_) {  // no image: no video either
    std::error_code ignored;
    std::filesystem::remove(video_path_, ignored);
    return written;
  }
  written.push_back(video_path_);
  std::vector<const Thumbnail*> shown{&*first_};
  for (const Thumbnail& m : milestones_) {
    if (m.image != shown.back()->image) shown.push_back(&m);
  }
  if (last_->image != shown.back()->image) shown.push_back(&*last_);
  const int height = first_->pixels.rows;
  const int width = static_cast<int>(shown.size()) * kThumbnailWidth + (static_cast<int>(shown.size()) - 1) * kStripGap;
  cv::Mat3b strip(height, width, cv::Vec3b(255, 255, 255));
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const int x = static_cast<int>(k) * (kThumbnailWidth + kStripGap);
    shown[k]->pixels.copyTo(strip(cv::Rect(x, 0, kThumbnailWidth, std::min(height, shown[k]->pixels.rows))));
  }
  if (!cv::imwrite(strip_path_, strip)) throw std::runtime_error(strip_path_ + ": cannot write the strip");
  written.push_back(strip_path_);
  return written;
}

}  // namespace vservo::runner
