#include "vservo/source/image_sequence_pattern.hpp"

#include <cstddef>
#include <fstream>

namespace vservo::source {

namespace {

constexpr int kMaxWidth = 9;

ImageSequencePatternResult refused(const std::string& text, const std::string& why) {
  return {std::nullopt, "image pattern '" + text + "': " + why +
                            " (expected one integer conversion such as %04d, and %% for a percent sign)"};
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

ImageSequencePatternResult ImageSequencePattern::parse(const std::string& text) {
  ImageSequencePattern p;
  p.text_ = text;
  bool converted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    std::string& out = converted ? p.suffix_ : p.prefix_;
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    if (i + 1 < text.size() && text[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    if (converted) return refused(text, "more than one conversion");
    std::size_t j = i + 1;
    const bool zero = j < text.size() && text[j] == '0';
    if (zero) ++j;
    int width = 0;
    while (j < text.size() && is_digit(text[j])) {
      width = width * 10 + (text[j] - '0');
      if (width > kMaxWidth) return refused(text, "a field width above 9");
      ++j;
    }
    if (j >= text.size() || text[j] != 'd') return refused(text, "a conversion other than %d at position " + std::to_string(i));
    p.zero_padded_ = zero;
    p.width_ = width;
    converted = true;
    i = j;
  }
  if (!converted) return refused(text, "no conversion: it names one file, not a sequence");
  return {p, ""};
}

std::string ImageSequencePattern::path(std::size_t index) const {
  std::string digits = std::to_string(index);
  if (digits.size() < static_cast<std::size_t>(width_)) {
    digits.insert(0, static_cast<std::size_t>(width_) - digits.size(), zero_padded_ ? '0' : ' ');
  }
  return prefix_ + digits + suffix_;
}

std::optional<std::size_t> ImageSequencePattern::first_index() const {
  for (const std::size_t i : {std::size_t{0}, std::size_t{1}}) {
    if (std::ifstream(path(i))) return i;
  }
  return std::nullopt;
}

}  // namespace vservo::source
