#include "vservo/hal/yaml_document.hpp"

#include <fstream>
#include <utility>
#include <vector>

namespace vservo::hal {
namespace {

constexpr std::size_t kNone = std::string::npos;

// One line with content (blank lines, comment lines, the directive and "---" are dropped).
struct Line {
  std::size_t start = 0;  // offset of the line's first character
  std::size_t begin = 0;  // offset of its first non-blank character
  std::size_t end = 0;    // offset of its end ('\n', "\r\n" or the end of the text)
  int number = 0;
  int indent = 0;  // begin − start
};

// A position in the text while a flow collection is read. It may span lines, each indented deeper
// than the block that holds it (YAML 1.2, 7.4): a line that is not was meant to follow it, so the
// collection opened at open_line lacks its closing bracket.
struct Cursor {
  std::size_t pos = 0;
  int line = 0;
  int block_indent = -1;
  char open = '[';
  int open_line = 0;
};

bool is_space_or_end(const std::string& t, std::size_t pos, std::size_t end) { return pos >= end || t[pos] == ' '; }

std::string trim_right(const std::string& t, std::size_t begin, std::size_t end) {
  while (end > begin && t[end - 1] == ' ') --end;
  return t.substr(begin, end - begin);
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

class Parser {
 public:
  Parser(const std::string& text, const std::string& source) : t_(text), source_(source) {}

  YamlNode parse() {
    split_lines();
    if (lines_.empty()) return YamlNode::null_at(0);
    YamlNode root = block(lines_[0].indent, 1);
    if (i_ < lines_.size() && root.is_sequence() && lines_[i_].indent == lines_[0].indent) {
      fail(lines_[i_].number, "expected a sequence item ('- ') like the lines above");
    }
    if (i_ < lines_.size()) bad_indentation(lines_[i_]);
    return root;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem) const { throw YamlError(source_, line, "", problem); }

  [[noreturn]] void bad_indentation(const Line& line) const {
    fail(line.number, "bad indentation (column " + std::to_string(line.indent + 1) +
                          " matches no enclosing mapping or sequence)");
  }

  void enter(int depth, int line) const {
    if (depth > kMaxYamlDepth) fail(line, "nesting deeper than " + std::to_string(kMaxYamlDepth) + " levels");
  }

  // --- lines --------------------------------------------------------------------------------

  void split_lines() {
    bool document_started = false;  // "---" seen
    bool content_seen = false;
    int number = 0;
    for (std::size_t start = 0; start < t_.size();) {
      ++number;
      std::size_t end = t_.find('\n', start);
      const std::size_t next = end == kNone ? t_.size() : end + 1;
      if (end == kNone) end = t_.size();
      if (end > start && t_[end - 1] == '\r') --end;
      Line line;
      line.start = start;
      line.end = end;
      line.number = number;
      line.begin = start;
      while (line.begin < end && t_[line.begin] == ' ') ++line.begin;
      line.indent = static_cast<int>(line.begin - start);
      start = next;
      if (line.begin == end || t_[line.begin] == '#') continue;
      if (t_.find('\t', line.begin) < end) fail(number, "tab character (YAML indents and separates with spaces)");
      // A value with a NUL would end early wherever it is used as a C string (a path, a message).
      for (std::size_t k = line.begin; k < end; ++k) {
        const auto byte = static_cast<unsigned char>(t_[k]);
        if ((byte < 0x20 && byte != '\r') || byte == 0x7F) fail(number, "a control character (a settings file is text)");
      }
      if (line.indent == 0 && t_.compare(line.begin, 1, "%") == 0) {
        if (document_started || content_seen) fail(number, "a directive after the document's start");
        if (t_.compare(line.begin, 5, "%YAML") != 0) fail(number, "unsupported directive (only %YAML)");
        continue;
      }
      if (line.indent == 0 && t_.compare(line.begin, 3, "---") == 0 && is_space_or_end(t_, line.begin + 3, end)) {
        if (document_started || content_seen) fail(number, "a second document (only one is read)");
        const std::size_t rest = skip_spaces(line.begin + 3, end);
        if (rest != end && t_[rest] != '#') fail(number, "content on the '---' line");
        document_started = true;
        continue;
      }
      if (line.indent == 0 && t_.compare(line.begin, 3, "...") == 0 && is_space_or_end(t_, line.begin + 3, end)) {
        fail(number, "document end marker '...' (not supported)");
      }
      content_seen = true;
      lines_.push_back(line);
    }
  }

  std::size_t skip_spaces(std::size_t pos, std::size_t end) const {
    while (pos < end && t_[pos] == ' ') ++pos;
    return pos;
  }

  // Nothing but blanks and a comment from pos to the line's end.
  void expect_line_end(std::size_t pos, std::size_t end, int line, const char* after) const {
    pos = skip_spaces(pos, end);
    if (pos < end && t_[pos] != '#') fail(line, std::string("unexpected text after ") + after);
  }

  std::size_t line_end(std::size_t pos) const {
    std::size_t end = t_.find('\n', pos);
    if (end == kNone) end = t_.size();
    if (end > pos && t_[end - 1] == '\r') --end;
    return end;
  }

  bool is_sequence_item(const Line& line) const {
    return t_[line.begin] == '-' && is_space_or_end(t_, line.begin + 1, line.end);
  }

  // The ':' that ends a mapping key starting at pos on a line ending at end, or kNone.
  std::size_t key_colon(std::size_t pos, std::size_t end) const {
    const char c = t_[pos];
    if (c == '[' || c == '{') return kNone;
    if (c == '"' || c == '\'') {
      std::size_t k = pos + 1;
      for (; k < end; ++k) {
        if (c == '"' && t_[k] == '\\') {
          ++k;
        } else if (t_[k] == c) {
          if (c == '\'' && k + 1 < end && t_[k + 1] == '\'') {
            ++k;
          } else {
            break;
          }
        }
      }
      if (k >= end) return kNone;
      k = skip_spaces(k + 1, end);
      return k < end && t_[k] == ':' && is_space_or_end(t_, k + 1, end) ? k : kNone;
    }
    for (std::size_t k = pos; k < end; ++k) {
      if (t_[k] == '#' && k > pos && t_[k - 1] == ' ') return kNone;
      if (t_[k] == ':' && is_space_or_end(t_, k + 1, end)) return k;
    }
    return kNone;
  }

  // --- block structure ----------------------------------------------------------------------

  // The node whose first line is lines_[i_], at column `indent`.
  YamlNode block(int indent, int depth) {
    const Line& line = lines_[i_];
    if (is_sequence_item(line)) return block_sequence(indent, depth);
    if (key_colon(line.begin, line.end) != kNone) return block_mapping(indent, depth);
    return inline_value(line.begin, depth, indent - 1);
  }

  YamlNode block_mapping(int indent, int depth) {
    enter(depth, lines_[i_].number);
    YamlNode map = YamlNode::mapping_at(lines_[i_].number);
    while (i_ < lines_.size() && lines_[i_].indent == indent) {
      const Line line = lines_[i_];
      if (is_sequence_item(line)) fail(line.number, "a sequence item where a mapping key was expected");
      const std::size_t colon = key_colon(line.begin, line.end);
      if (colon == kNone) {
        const char c = t_[line.begin];
        if (c == '"' || c == '\'') {
          Cursor at{line.begin, line.number, -1, '[', line.number};
          quoted(at);  // throws when unterminated
        }
        fail(line.number, "expected 'key: value' in the mapping of line " + std::to_string(map.line()));
      }
      std::string key;
      if (t_[line.begin] == '"' || t_[line.begin] == '\'') {
        Cursor at{line.begin, line.number, -1, '[', line.number};
        key = quoted(at).text();
      } else {
        key = trim_right(t_, line.begin, colon);
      }
      if (key.empty()) fail(line.number, "empty key");
      const YamlNode* first = map.find(key);
      if (first != nullptr) {
        fail(line.number, "duplicate key " + quote(key) + " (first at line " + std::to_string(first->line()) + ")");
      }
      map.insert(key, line.number, value_after_key(colon + 1, line, indent, depth + 1));
    }
    if (i_ < lines_.size() && lines_[i_].indent > indent) bad_indentation(lines_[i_]);
    return map;
  }

  // The value of "key:" on `line`: on the same line, or the block below (more indented, or a
  // sequence at the key's own indentation), or null.
  YamlNode value_after_key(std::size_t pos, const Line& line, int indent, int depth) {
    pos = skip_spaces(pos, line.end);
    if (pos < line.end && t_[pos] != '#') {
      if (t_[pos] == '-' && is_space_or_end(t_, pos + 1, line.end)) {
        fail(line.number, "a sequence item on a key's line (start it on the next line)");
      }
      return inline_value(pos, depth, indent);
    }
    ++i_;
    if (i_ < lines_.size() && lines_[i_].indent > indent) return block(lines_[i_].indent, depth);
    if (i_ < lines_.size() && lines_[i_].indent == indent && is_sequence_item(lines_[i_])) {
      return block_sequence(indent, depth);
    }
    return YamlNode::null_at(line.number);
  }

  YamlNode block_sequence(int indent, int depth) {
    enter(depth, lines_[i_].number);
    YamlNode seq = YamlNode::sequence_at(lines_[i_].number);
    while (i_ < lines_.size() && lines_[i_].indent == indent && is_sequence_item(lines_[i_])) {
      Line& line = lines_[i_];
      const std::size_t pos = skip_spaces(line.begin + 1, line.end);
      if (pos == line.end || t_[pos] == '#') {
        const int number = line.number;
        ++i_;
        seq.append(i_ < lines_.size() && lines_[i_].indent > indent ? block(lines_[i_].indent, depth + 1)
                                                                   : YamlNode::null_at(number));
      } else if ((t_[pos] == '-' && is_space_or_end(t_, pos + 1, line.end)) || key_colon(pos, line.end) != kNone) {
        // A sequence or mapping that starts on the item's line: its indentation is its column.
        line.begin = pos;
        line.indent = static_cast<int>(pos - line.start);
        seq.append(block(line.indent, depth + 1));
      } else {
        seq.append(inline_value(pos, depth + 1, indent));
      }
    }
    if (i_ < lines_.size() && lines_[i_].indent > indent) bad_indentation(lines_[i_]);
    return seq;
  }

  // A scalar or flow collection starting at pos on lines_[i_], in a block at column block_indent;
  // moves i_ past the lines it took.
  YamlNode inline_value(std::size_t pos, int depth, int block_indent) {
    const Line line = lines_[i_];
    const char c = t_[pos];
    check_not_unsupported(c, line.number);
    if (c == '[' || c == '{') {
      Cursor at{pos, line.number, block_indent, c, line.number};
      YamlNode node = flow_node(at, depth);
      expect_line_end(at.pos, line_end(at.pos), at.line, c == '[' ? "']'" : "'}'");
      while (i_ < lines_.size() && lines_[i_].begin < at.pos) ++i_;
      return node;
    }
    ++i_;
    if (c == '"' || c == '\'') {
      Cursor at{pos, line.number, -1, '[', line.number};
      YamlNode node = quoted(at);
      expect_line_end(at.pos, line.end, line.number, "the closing quote");
      return node;
    }
    std::size_t end = line.end;
    for (std::size_t k = pos; k < line.end; ++k) {
      if (t_[k] == '#' && k > pos && t_[k - 1] == ' ') {
        end = k;
        break;
      }
      if (t_[k] == ':' && is_space_or_end(t_, k + 1, line.end)) {
        fail(line.number, "': ' inside a plain value (quote the value, or nest the mapping on its own lines)");
      }
    }
    return YamlNode::scalar_at(line.number, trim_right(t_, pos, end), false);
  }

  void check_not_unsupported(char c, int line) const {
    switch (c) {
      case '&': fail(line, "anchors (&) are not supported");
      case '*': fail(line, "aliases (*) are not supported");
      case '!': fail(line, "tags (!) are not supported");
      case '|':
      case '>': fail(line, "block scalars (| and >) are not supported");
      case '@':
      case '`': fail(line, std::string("a plain value cannot start with '") + c + "'");
      case ']':
      case '}': fail(line, std::string("'") + c + "' without its opening bracket");
      default: break;
    }
  }

  // --- scalars ------------------------------------------------------------------------------

  // A quoted scalar at cur.pos, on one line; cur moves past the closing quote.
  YamlNode quoted(Cursor& cur) const {
    const char q = t_[cur.pos];
    const int line = cur.line;
    std::string out;
    std::size_t pos = cur.pos + 1;
    for (;;) {
      if (pos >= t_.size() || t_[pos] == '\n' || t_[pos] == '\r') {
        fail(line, std::string("unterminated quoted string (no closing ") + q + " on its line)");
      }
      const char c = t_[pos];
      if (q == '\'') {
        if (c == '\'') {
          if (pos + 1 < t_.size() && t_[pos + 1] == '\'') {
            out += '\'';
            pos += 2;
            continue;
          }
          ++pos;
          break;
        }
        out += c;
        ++pos;
        continue;
      }
      if (c == '"') {
        ++pos;
        break;
      }
      if (c != '\\') {
        out += c;
        ++pos;
        continue;
      }
      const char e = pos + 1 < t_.size() ? t_[pos + 1] : '\0';
      switch (e) {
        case '\\': out += '\\'; break;
        case '"': out += '"'; break;
        case '/': out += '/'; break;
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case '0': out += '\0'; break;
        default: fail(line, std::string("unknown escape \\") + (e == '\0' || e == '\n' ? ' ' : e) + " in a quoted string");
      }
      pos += 2;
    }
    cur.pos = pos;
    return YamlNode::scalar_at(line, out, true);
  }

  // --- flow collections ---------------------------------------------------------------------

  // Blanks, line breaks and comments inside a flow collection.
  void skip_flow_space(Cursor& cur) const {
    while (cur.pos < t_.size()) {
      const char c = t_[cur.pos];
      if (c == ' ' || c == '\r') {
        ++cur.pos;
      } else if (c == '\n') {
        ++cur.pos;
        ++cur.line;
        std::size_t k = cur.pos;
        while (k < t_.size() && t_[k] == ' ') ++k;
        const bool content = k < t_.size() && t_[k] != '\n' && t_[k] != '\r' && t_[k] != '#';
        if (content && static_cast<int>(k - cur.pos) <= cur.block_indent) unterminated(cur.open, cur.open_line);
      } else if (c == '#' && (cur.pos == 0 || t_[cur.pos - 1] == ' ' || t_[cur.pos - 1] == '\n')) {
        cur.pos = line_end(cur.pos);
      } else {
        break;
      }
    }
  }

  YamlNode flow_node(Cursor& cur, int depth) {
    const char c = t_[cur.pos];
    if (c == '[') return flow_sequence(cur, depth);
    if (c == '{') return flow_mapping(cur, depth);
    if (c == '"' || c == '\'') return quoted(cur);
    check_not_unsupported(c, cur.line);
    return flow_plain(cur);
  }

  // A plain scalar in a flow collection: up to , [ ] { }, a line's end, " #" or ": ".
  YamlNode flow_plain(Cursor& cur) const {
    const std::size_t begin = cur.pos;
    std::size_t pos = begin;
    while (pos < t_.size()) {
      const char c = t_[pos];
      if (c == ',' || c == '[' || c == ']' || c == '{' || c == '}' || c == '\n' || c == '\r') break;
      if (c == '#' && pos > begin && t_[pos - 1] == ' ') break;
      if (c == ':' && (pos + 1 >= t_.size() || std::string(" ,]}\r\n").find(t_[pos + 1]) != kNone)) break;
      ++pos;
    }
    cur.pos = pos;
    return YamlNode::scalar_at(cur.line, trim_right(t_, begin, pos), false);
  }

  [[noreturn]] void unterminated(char open, int line) const {
    fail(line, std::string("unterminated '") + open + "' (no closing '" + (open == '[' ? ']' : '}') + "')");
  }

  YamlNode flow_sequence(Cursor& cur, int depth) {
    const int open_line = cur.line;
    enter(depth, open_line);
    ++cur.pos;
    YamlNode seq = YamlNode::sequence_at(open_line);
    for (;;) {
      skip_flow_space(cur);
      if (cur.pos >= t_.size()) unterminated('[', open_line);
      if (t_[cur.pos] == ']') {
        ++cur.pos;
        return seq;
      }
      if (t_[cur.pos] == ',') fail(cur.line, "empty item in the sequence opened at line " + std::to_string(open_line));
      YamlNode item = flow_node(cur, depth + 1);
      if (item.is_scalar() && !item.quoted() && item.text().empty()) {
        fail(cur.line, std::string("unexpected '") + t_[cur.pos] + "' in the sequence opened at line " +
                           std::to_string(open_line));
      }
      seq.append(std::move(item));
      skip_flow_space(cur);
      if (cur.pos >= t_.size()) unterminated('[', open_line);
      const char c = t_[cur.pos];
      ++cur.pos;
      if (c == ']') return seq;
      if (c != ',') {
        fail(cur.line, std::string("expected ',' or ']' in the sequence opened at line ") + std::to_string(open_line) +
                           ", got '" + c + "'");
      }
    }
  }

  YamlNode flow_mapping(Cursor& cur, int depth) {
    const int open_line = cur.line;
    enter(depth, open_line);
    ++cur.pos;
    YamlNode map = YamlNode::mapping_at(open_line);
    for (;;) {
      skip_flow_space(cur);
      if (cur.pos >= t_.size()) unterminated('{', open_line);
      if (t_[cur.pos] == '}') {
        ++cur.pos;
        return map;
      }
      const char first = t_[cur.pos];
      if (first == '[' || first == '{') fail(cur.line, "a collection as a mapping key (not supported)");
      check_not_unsupported(first, cur.line);
      const int key_line = cur.line;
      const YamlNode key = first == '"' || first == '\'' ? quoted(cur) : flow_plain(cur);
      if (key.text().empty()) fail(cur.line, "empty key in the mapping opened at line " + std::to_string(open_line));
      skip_flow_space(cur);
      if (cur.pos >= t_.size()) unterminated('{', open_line);
      if (t_[cur.pos] != ':') fail(cur.line, "expected ':' after the key " + quote(key.text()));
      ++cur.pos;
      skip_flow_space(cur);
      if (cur.pos >= t_.size()) unterminated('{', open_line);
      YamlNode value = t_[cur.pos] == ',' || t_[cur.pos] == '}' ? YamlNode::null_at(cur.line) : flow_node(cur, depth + 1);
      const YamlNode* previous = map.find(key.text());
      if (previous != nullptr) {
        fail(key_line, "duplicate key " + quote(key.text()) + " in the mapping opened at line " +
                           std::to_string(open_line));
      }
      map.insert(key.text(), key_line, std::move(value));
      skip_flow_space(cur);
      if (cur.pos >= t_.size()) unterminated('{', open_line);
      const char c = t_[cur.pos];
      ++cur.pos;
      if (c == '}') return map;
      if (c != ',') {
        fail(cur.line, std::string("expected ',' or '}' in the mapping opened at line ") + std::to_string(open_line) +
                           ", got '" + c + "'");
      }
    }
  }

  const std::string& t_;
  const std::string& source_;
  std::vector<Line> lines_;
  std::size_t i_ = 0;
};

}  // namespace

YamlNode parse_yaml(const std::string& text, const std::string& source) {
  if (text.size() > kMaxYamlBytes) {
    throw YamlError(source, 0, "", "larger than " + std::to_string(kMaxYamlBytes) + " bytes");
  }
  // A UTF-8 byte order mark, which some editors write, is not part of the first key.
  constexpr const char* kBom = "\xEF\xBB\xBF";
  if (text.compare(0, 3, kBom) == 0) return Parser(text.substr(3), source).parse();
  return Parser(text, source).parse();
}

YamlNode read_yaml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw YamlError(path, 0, "", "cannot open the file");
  // At most one byte more than the limit is read: enough to refuse a larger file.
  std::string text(kMaxYamlBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw YamlError(path, 0, "", "cannot read the file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  return parse_yaml(text, path);
}

}  // namespace vservo::hal
