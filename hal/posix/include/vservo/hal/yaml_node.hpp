// One node of a parsed YAML-subset document (yaml_document.hpp): a scalar kept as its text (the
// reader that asks for a number, an integer or a boolean converts and checks it, so that its error
// can name the field), a sequence, or a mapping whose keys keep their order; each node knows the
// line it starts on, for error messages.
#pragma once

#include <string>
#include <vector>

namespace vservo::hal {

class YamlNode {
 public:
  enum class Kind { null, scalar, sequence, mapping };

  YamlNode() = default;
  static YamlNode null_at(int line);
  static YamlNode scalar_at(int line, std::string text, bool quoted);
  static YamlNode sequence_at(int line);
  static YamlNode mapping_at(int line);

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::null; }
  bool is_scalar() const { return kind_ == Kind::scalar; }
  bool is_sequence() const { return kind_ == Kind::sequence; }
  bool is_mapping() const { return kind_ == Kind::mapping; }
  int line() const { return line_; }

  // A scalar's text, without its quotes and with its escapes resolved; quoted says it had quotes
  // (a quoted scalar is a string, never a number).
  const std::string& text() const { return text_; }
  bool quoted() const { return quoted_; }

  // A sequence's items, or a mapping's values in the order of keys().
  const std::vector<YamlNode>& children() const { return children_; }
  const std::vector<std::string>& keys() const { return keys_; }
  std::size_t size() const { return children_.size(); }

  // A mapping's value for `key`, nullptr when there is none (or this is no mapping).
  const YamlNode* find(const std::string& key) const;
  // The line a mapping's key is on (its value may start below it), 0 when there is no such key.
  int key_line(const std::string& key) const;

  void append(YamlNode item);  // to a sequence
  // To a mapping; false (and nothing added) when the key is already there.
  bool insert(std::string key, int key_line, YamlNode value);

 private:
  Kind kind_ = Kind::null;
  int line_ = 0;
  bool quoted_ = false;
  std::string text_;
  std::vector<std::string> keys_;
  std::vector<int> key_lines_;
  std::vector<YamlNode> children_;
};

}  // namespace vservo::hal
