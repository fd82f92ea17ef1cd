#include "vservo/host/yaml_file_check.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <system_error>

#include <opencv2/core/persistence.hpp>

namespace vservo {

namespace {

YamlFileCheck refused(std::string why) { return {false, std::move(why)}; }

constexpr long long kIntMagnitudeLimit = 2147483648LL;  // |INT_MIN|

struct Problem {
  int line = 0;  // 0: none
  std::string what;
};

bool ends_token(char c) { return c == ' ' || c == '\t' || c == '\r' || c == ',' || c == ']' || c == '}' || c == '#'; }
bool starts_token(char c) { return c == ' ' || c == '\t' || c == ':' || c == ',' || c == '[' || c == '{' || c == '\n'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// An integer literal at text[i] (a sign or a digit after a token boundary): its end, and whether
// it fits an int. cv::FileStorage reads a larger one wrapped (4294967326 as 30), silently.
bool integer_fits(const std::string& text, std::size_t& i) {
  std::size_t j = i + ((text[i] == '-' || text[i] == '+') ? 1 : 0);
  const std::size_t first_digit = j;
  long long magnitude = 0;
  bool fits = true;
  for (; j < text.size() && is_digit(text[j]); ++j) {
    magnitude = magnitude * 10 + (text[j] - '0');
    if (magnitude > kIntMagnitudeLimit) {  // held there: no overflow however many digits follow
      fits = false;
      magnitude = kIntMagnitudeLimit;
    }
  }
  const bool integer = j > first_digit && (j == text.size() || text[j] == '\n' || ends_token(text[j]));
  if (!integer) return true;  // a real, a date, a word: not an integer literal
  if (text[i] != '-' && magnitude == kIntMagnitudeLimit) fits = false;
  i = j - 1;
  return fits;
}

std::string line_text(const std::string& text, std::size_t at) {
  const std::size_t newline = text.rfind('\n', at);
  const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
  const std::size_t end = text.find('\n', at);
  std::string line = text.substr(begin, (end == std::string::npos ? text.size() : end) - begin);
  const std::size_t first = line.find_first_not_of(" \t");
  line = first == std::string::npos ? "" : line.substr(first);
  return line.size() > 60 ? line.substr(0, 60) + "…" : line;
}

// The first problem `check(line_text, line_number)` finds, line by line (no line feed in the text
// it is given).
template <typename LineCheck>
Problem first_line_problem(const std::string& text, LineCheck check) {
  int line = 1;
  for (std::size_t begin = 0; begin < text.size(); ++line) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view content(text.data() + begin, end - begin);
    begin = end + 1;
    if (Problem problem = check(content, line); problem.line != 0) return problem;
  }
  return {};
}

// A document whose first line of content (past the %YAML directive, "---" and comments) is
// indented, or starts with a tag: every settings file starts with a key at column 0, and OpenCV
// 4.6's parser loops forever on some indented starts (" -x\na\n-\n": a plain scalar at column 1,
// one at column 0, a sequence item), a hang where an error was due; a tag first ("!, -}\n,\n")
// leaves the rest of its line as such a start (tests/fuzz/regressions/scenario/
// opencv_hang_document_starting_with_a_tag.yaml). Values may carry tags (OpenCV's
// "!!opencv-matrix").
Problem indented_start(const std::string& text) {
  bool decided = false;  // the first line of content was seen
  return first_line_problem(text, [&decided](std::string_view content, int line) -> Problem {
    const std::size_t first = content.find_first_not_of(" \t\r");
    if (decided || first == std::string_view::npos || content[first] == '#' || content[0] == '%' ||
        content.substr(0, 3) == "---") {
      return {};
    }
    decided = true;
    if (first != 0) return {line, "the document starts indented; settings files start their keys at column 0"};
    if (content[0] == '!') return {line, "the document starts with a tag (!); settings files start with a key"};
    return {};
  });
}

// A control character other than tab, line feed and carriage return: a settings file is text, and
// OpenCV 4.6's parser reads its buffer as C strings, so a NUL ends a line early; after "%" lines it
// then loops forever (tests/fuzz/regressions/scenario/opencv_hang_after_directives.yaml).
Problem control_character(const std::string& text) {
  int line = 1;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == '\n') {
      ++line;
    } else if ((byte < 0x20 && byte != '\t' && byte != '\r') || byte == 0x7F) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02X", static_cast<unsigned>(byte));
      return {line, std::string("a control character (") + code + "); a settings file is text"};
    }
  }
  return {};
}

// A settings file is one document: directives ("%YAML:1.0") only before it, one "---" at most,
// alone on its line, and no "...". OpenCV 4.6's parser loops forever on some files that break
// this ("%YAML:1.0\n--- %YAML:1.0\n--P-\n": a directive after the document start).
Problem document_markers(const std::string& text) {
  bool started = false;  // past the document start or the first line of content
  return first_line_problem(text, [&started](std::string_view content, int line) -> Problem {
    if (content.substr(0, 1) == "%") {
      if (started) return {line, "a directive (%) after the document started"};
    } else if (content.substr(0, 3) == "---") {
      const std::size_t rest = content.find_first_not_of(" \t\r", 3);
      if (started) return {line, "a second document (---); a settings file is one"};
      if (rest != std::string_view::npos && content[rest] != '#') {
        return {line, "content after the document start (---) on its line"};
      }
      started = true;
    } else if (content.substr(0, 3) == "...") {
      return {line, "an end of document (...); a settings file is one document"};
    } else {
      const std::size_t first = content.find_first_not_of(" \t\r");
      if (first != std::string_view::npos && content[first] != '#') started = true;
    }
    return {};
  });
}

// The first line nested too deep or holding an integer that does not fit an int. Brackets and
// digits in quoted scalars and in comments do not count.
Problem first_problem(const std::string& text) {
  if (Problem control = control_character(text); control.line != 0) return control;
  if (Problem markers = document_markers(text); markers.line != 0) return markers;
  if (Problem start = indented_start(text); start.line != 0) return start;
  int depth = 0;
  int line = 1;
  char quote = 0;  // ' or " while inside a quoted scalar
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      comment = false;
      continue;
    }
    if (comment) continue;
    if (quote != 0) {
      if (quote == '"' && c == '\\')
        ++i;  // an escaped character
      else if (c == quote)
        quote = 0;
      continue;
    }
    const bool boundary = i == 0 || starts_token(text[i - 1]);
    if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      comment = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxYamlFlowDepth) {
        return {line, "collections nested deeper than " + std::to_string(kMaxYamlFlowDepth) + " levels"};
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    } else if (boundary && (is_digit(c) || ((c == '-' || c == '+') && i + 1 < text.size() && is_digit(text[i + 1])))) {
      const std::size_t start = i;
      if (!integer_fits(text, i)) {
        return {line, "an integer beyond 32 bits, which the reader would wrap (" + line_text(text, start) + ")"};
      }
    }
  }
  return {};
}

// What the readers do with the file: cv::FileStorage parses it (a parse error is theirs to report).
void opencv_parse(const std::string& path) {
  try {
    const cv::FileStorage storage(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_YAML);
  } catch (...) {  // NOLINT(bugprone-empty-catch): the reader reports it, with its own error type
  }
}

}  // namespace

std::string bounded_parse_problem(const std::string& path, void (*parse)(const std::string&), unsigned seconds) {
  const pid_t child = fork();
  if (child < 0) return "";
  if (child == 0) {
    // A handler of the parent's (libFuzzer's timeout) is inherited; without the default action
    // the bound cannot hold: the child leaves the parse to the parent.
    if (std::signal(SIGALRM, SIG_DFL) == SIG_ERR) _exit(0);
    alarm(seconds);
    parse(path);
    _exit(0);  // no exit handlers: they are the parent's
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0) {
    if (errno != EINTR) return "";
  }
  if (!WIFSIGNALED(status)) return "";
  if (WTERMSIG(status) == SIGALRM) return "the YAML parser did not finish within " + std::to_string(seconds) + " s";
  return "the YAML parser crashed on it (signal " + std::to_string(WTERMSIG(status)) + ")";
}

YamlFileCheck check_yaml_file(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) return refused(path + ": no such file");
  if (!std::filesystem::is_regular_file(status)) return refused(path + ": not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return refused(path + ": cannot read its size");
  if (size > kMaxYamlFileBytes) {
    return refused(path + ": " + std::to_string(size) + " bytes, more than a settings file's " +
                   std::to_string(kMaxYamlFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return refused(path + ": cannot open");
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(size))) return refused(path + ": cannot read");
  if (const Problem problem = first_problem(text); problem.line != 0) {
    return refused(path + ":" + std::to_string(problem.line) + ": " + problem.what);
  }
#ifndef VSERVO_YAML_CHECK_RULES_ONLY
  if (const std::string problem = bounded_parse_problem(path, opencv_parse, kYamlParseSeconds); !problem.empty()) {
    return refused(path + ": " + problem);
  }
#endif
  return {true, ""};
}

}  // namespace vservo
