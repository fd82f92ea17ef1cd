// libFuzzer target of the .cao loader: any input either fails with an error at a line of the text
// or gives a model whose every index is in range and whose numbers are finite. Built with clang
// by scripts/fuzz.sh (the CTest test cao_fuzz runs it for a bounded time).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "check.hpp"
#include "vservo/tracker/cao_model.hpp"

namespace {

using vservo::fuzz::check;

bool in_range(int index, std::size_t size) { return index >= 0 && static_cast<std::size_t>(index) < size; }

void check_model(const vservo::tracker::CaoModel& m) {
  const std::size_t points = m.points.size();
  check(points > 0);
  for (const auto& p : m.points) check(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()));
  for (const auto& l : m.lines) check(in_range(l.first, points) && in_range(l.second, points) && l.first != l.second);
  for (const auto& f : m.faces) {
    check(f.points.size() >= 3);
    for (int i : f.points) check(in_range(i, points));
    if (!f.lines.empty()) {
      check(f.lines.size() == f.points.size());
      for (int i : f.lines) check(in_range(i, m.lines.size()));
    }
  }
  for (const auto& c : m.cylinders) {
    check(in_range(c.axis_first, points) && in_range(c.axis_second, points));
    check(std::isfinite(c.radius) && c.radius > 0.0);
  }
  for (const auto& c : m.circles) {
    check(in_range(c.centre, points) && in_range(c.on_plane_first, points) && in_range(c.on_plane_second, points));
    check(std::isfinite(c.radius) && c.radius > 0.0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const vservo::tracker::CaoLoadResult result = vservo::tracker::load_cao(text);
  if (result.model) {
    check(result.error.line == 0 && result.error.message.empty());
    check_model(*result.model);
    // What the writer emits reads back to a model with the same counts.
    const vservo::tracker::CaoLoadResult again = vservo::tracker::load_cao(vservo::tracker::to_cao_text(*result.model));
    check(again.model.has_value());
    check(again.model->points.size() == result.model->points.size());
    check(again.model->faces.size() == result.model->faces.size());
  } else {
    check(result.error.line >= 1 && !result.error.message.empty());
    // The error points at a line of the text (or one past the last, for a missing final newline).
    std::size_t lines = 1;
    for (char c : text) lines += c == '\n' ? 1u : 0u;
    check(static_cast<std::size_t>(result.error.line) <= lines);
  }
  return 0;
}
