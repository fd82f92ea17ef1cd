#include "vservo/hal/yaml_node.hpp"

#include <algorithm>
#include <utility>

namespace vservo::hal {

YamlNode YamlNode::null_at(int line) {
  YamlNode n;
  n.line_ = line;
  return n;
}

YamlNode YamlNode::scalar_at(int line, std::string text, bool quoted) {
  YamlNode n;
  n.kind_ = Kind::scalar;
  n.line_ = line;
  n.text_ = std::move(text);
  n.quoted_ = quoted;
  return n;
}

YamlNode YamlNode::sequence_at(int line) {
  YamlNode n;
  n.kind_ = Kind::sequence;
  n.line_ = line;
  return n;
}

YamlNode YamlNode::mapping_at(int line) {
  YamlNode n;
  n.kind_ = Kind::mapping;
  n.line_ = line;
  return n;
}

const YamlNode* YamlNode::find(const std::string& key) const {
  if (kind_ != Kind::mapping) return nullptr;
  const auto it = std::find(keys_.begin(), keys_.end(), key);
  if (it == keys_.end()) return nullptr;
  return &children_[static_cast<std::size_t>(it - keys_.begin())];
}

int YamlNode::key_line(const std::string& key) const {
  const auto it = std::find(keys_.begin(), keys_.end(), key);
  if (kind_ != Kind::mapping || it == keys_.end()) return 0;
  return key_lines_[static_cast<std::size_t>(it - keys_.begin())];
}

void YamlNode::append(YamlNode item) { children_.push_back(std::move(item)); }

bool YamlNode::insert(std::string key, int key_line, YamlNode value) {
  if (find(key) != nullptr) return false;
  keys_.push_back(std::move(key));
  key_lines_.push_back(key_line);
  children_.push_back(std::move(value));
  return true;
}

}  // namespace vservo::hal
