// The file names of an image sequence: a pattern with exactly one integer conversion — %d, %Nd
// or %0Nd, N ≤ 9 — and %% for a literal percent sign, e.g. seq/image%04d.png. Parsed, never
// handed to printf: a user's pattern is data, not a format (another conversion there would read
// arguments that do not exist), and a pattern without a conversion names one file, which a
// sequence reader would read forever.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace vservo::source {

struct ImageSequencePatternResult;

class ImageSequencePattern {
 public:
  static ImageSequencePatternResult parse(const std::string& text);

  // The file name of frame `index`.
  std::string path(std::size_t index) const;
  // Where the sequence starts: 0, or 1 when there is no file 0; empty when neither file exists.
  std::optional<std::size_t> first_index() const;
  const std::string& text() const { return text_; }

 private:
  ImageSequencePattern() = default;

  std::string text_;
  std::string prefix_;  // before the conversion, %% already made %
  std::string suffix_;  // after it
  int width_ = 0;
  bool zero_padded_ = false;
};

struct ImageSequencePatternResult {
  std::optional<ImageSequencePattern> pattern;
  std::string error;  // why the text is not a pattern, when `pattern` is empty
};

}  // namespace vservo::source
