// ImageSequencePattern and the image-sequence VideoSource: a pattern is parsed, never used as a
// printf format; exactly one integer conversion names the frames, anything else is refused with
// the reason, and the sequence ends at its first missing file.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "vservo/source/image_sequence_pattern.hpp"
#include "vservo/source/video_source.hpp"

using namespace vservo::source;

namespace {

std::string refusal(const std::string& text) {
  const ImageSequencePatternResult r = ImageSequencePattern::parse(text);
  REQUIRE_FALSE(r.pattern);
  return r.error;
}

std::string path_of(const std::string& text, std::size_t index) {
  const ImageSequencePatternResult r = ImageSequencePattern::parse(text);
  REQUIRE(r.pattern);
  return r.pattern->path(index);
}

}  // namespace

TEST_CASE("pattern_names_frames_as_printf_would_for_its_one_integer_conversion", "[image_pattern]") {
  CHECK(path_of("seq/image%04d.png", 7) == "seq/image0007.png");
  CHECK(path_of("seq/image%04d.png", 123456) == "seq/image123456.png");
  CHECK(path_of("f%d.pgm", 0) == "f0.pgm");
  CHECK(path_of("f%3d.pgm", 5) == "f  5.pgm");
  CHECK(path_of("100%%/f%02d_%%.png", 3) == "100%/f03_%.png");
}

TEST_CASE("pattern_without_exactly_one_integer_conversion_is_refused_with_the_reason", "[image_pattern]") {
  CHECK(refusal("seq/image.png").find("no conversion") != std::string::npos);
  CHECK(refusal("100%%.png").find("no conversion") != std::string::npos);
  CHECK(refusal("a%d_%d.png").find("more than one conversion") != std::string::npos);
  // Conversions printf would take an argument for that is not there (or write through %n).
  for (const char* text : {"%s.png", "%n%d", "%x.png", "%ld.png", "%-4d.png", "%.3d.png", "%*d.png", "f%"}) {
    INFO(text);
    CHECK(refusal(text).find("other than %d") != std::string::npos);
  }
  CHECK(refusal("%0123456789d.png").find("width above 9") != std::string::npos);
  CHECK(refusal("x.png").find("'x.png'") != std::string::npos);  // the pattern is named
}

TEST_CASE("image_sequence_reads_from_index_one_until_the_first_missing_file", "[image_pattern]") {
  const std::string dir = VSERVO_TEST_TMP;
  for (int i = 1; i <= 3; ++i) {
    cv::imwrite(dir + "/seq_" + std::to_string(i) + ".png", cv::Mat(4, 6, CV_8UC1, cv::Scalar(40 * i)));
  }
  // No frame 0 (the sequence starts at 1) and none after 3, whatever an earlier run left.
  static_cast<void>(std::remove((dir + "/seq_0.png").c_str()));
  static_cast<void>(std::remove((dir + "/seq_4.png").c_str()));
  VideoSource images(VideoKind::images, dir + "/seq_%d.png");
  Frame frame;
  for (int i = 1; i <= 3; ++i) {
    REQUIRE(images.next(frame));
    CHECK(frame.image.cols == 6);
    CHECK(frame.image.at<unsigned char>(0, 0) == 40 * i);
  }
  CHECK_FALSE(images.next(frame));
}

TEST_CASE("image_sequence_refuses_a_bad_pattern_a_missing_sequence_and_a_file_that_is_no_image", "[image_pattern]") {
  const std::string dir = VSERVO_TEST_TMP;
  CHECK_THROWS_WITH(VideoSource(VideoKind::images, dir + "/seq_%s.png"), Catch::Contains("other than %d"));
  CHECK_THROWS_WITH(VideoSource(VideoKind::images, dir + "/none_%d.png"), Catch::Contains("no file"));
  cv::imwrite(dir + "/bad_0.png", cv::Mat(4, 6, CV_8UC1, cv::Scalar(9)));
  std::ofstream(dir + "/bad_1.png") << "not a PNG";
  VideoSource images(VideoKind::images, dir + "/bad_%d.png");
  Frame frame;
  REQUIRE(images.next(frame));
  CHECK_THROWS_WITH(images.next(frame), Catch::Contains("bad_1.png: cannot read the image"));
}
