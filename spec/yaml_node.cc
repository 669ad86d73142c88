#include "spec/yaml_node.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace underact::spec {

SpecError::SpecError(std::string file, int line, int column, const std::string& message)
    : std::runtime_error(line > 0 ? fmt::format("{}:{}:{}: error: {}", file, line, column, message)
                                  : fmt::format("{}: error: {}", file, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message) {}

Node::Node(YAML::Node node, std::shared_ptr<const std::string> file, std::string path,
           YAML::Mark key_mark)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), key_mark_(key_mark) {}

namespace {
std::string with_path(const std::string& path, const std::string& message) {
  return path.empty() ? message : fmt::format("{}: {}", path, message);
}
std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}
bool contains(std::initializer_list<std::string_view> keys, std::string_view key) {
  for (auto k : keys)
    if (k == key) return true;
  return false;
}
}  // namespace

void Node::fail(const std::string& message) const {
  const YAML::Mark m = node_.Mark();
  const bool known = m.line >= 0;
  throw SpecError(*file_, known ? m.line + 1 : key_mark_.line + 1,
                  known ? m.column + 1 : key_mark_.column + 1, with_path(path_, message));
}

void Node::fail_at_key(const std::string& message) const {
  throw SpecError(*file_, key_mark_.line + 1, key_mark_.column + 1, with_path(path_, message));
}

std::string Node::describe() const {
  if (node_.IsScalar()) return fmt::format("'{}'", node_.Scalar());
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a sequence";
  return "nothing";
}

void Node::expect_map(std::initializer_list<std::string_view> required,
                      std::initializer_list<std::string_view> optional) const {
  if (!node_.IsMap()) fail(fmt::format("expected a map, got {}", describe()));
  std::vector<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    // A copy: the iterator hands out a temporary proxy, and a reference to it would dangle.
    const YAML::Node k = it->first;
    const std::string key = k.IsScalar() ? k.Scalar() : std::string("<complex key>");
    Node key_node(k, file_, child_path(path_, key), k.Mark());
    if (!contains(required, key) && !contains(optional, key)) {
      std::string allowed;
      for (auto r : required) allowed += fmt::format("{}{}", allowed.empty() ? "" : ", ", r);
      for (auto o : optional) allowed += fmt::format("{}{}", allowed.empty() ? "" : ", ", o);
      key_node.fail_at_key(fmt::format("unknown key '{}' (allowed: {})", key, allowed));
    }
    for (const auto& s : seen)
      if (s == key) key_node.fail_at_key(fmt::format("key '{}' appears twice", key));
    seen.push_back(key);
  }
  for (auto r : required) {
    bool found = false;
    for (const auto& s : seen) found = found || s == r;
    if (!found) fail(fmt::format("missing key '{}'", r));
  }
}

bool Node::has(std::string_view key) const {
  if (!node_.IsMap()) return false;
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key) return true;
  return false;
}

Node Node::operator[](std::string_view key) const {
  if (node_.IsMap())
    for (auto it = node_.begin(); it != node_.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == key)
        return Node(it->second, file_, child_path(path_, key), it->first.Mark());
  fail(fmt::format("missing key '{}'", key));
}

void Node::expect_sequence(int size) const {
  if (!node_.IsSequence()) fail(fmt::format("expected a sequence, got {}", describe()));
  if (size >= 0 && this->size() != size)
    fail(fmt::format("expected {} values, got {}", size, this->size()));
}

Node Node::at(int i) const {
  YAML::Node child = node_[static_cast<std::size_t>(i)];
  YAML::Mark mark = child.Mark();
  return Node(child, file_, fmt::format("{}[{}]", path_, i), mark);
}

double Node::as_double() const {
  // A plain (unquoted) scalar that is a number in full, and finite.
  if (!node_.IsScalar() || node_.Tag() == "!")
    fail(fmt::format("expected a number, got {}", describe()));
  const std::string& s = node_.Scalar();
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || first == last)
    fail(fmt::format("expected a number, got {}", describe()));
  if (!std::isfinite(v)) fail(fmt::format("expected a finite number, got {}", describe()));
  return v;
}

double Node::as_positive() const {
  const double v = as_double();
  if (!(v > 0.0)) fail(fmt::format("must be positive, got {}", describe()));
  return v;
}

double Node::as_non_negative() const {
  const double v = as_double();
  if (v < 0.0) fail(fmt::format("must not be negative, got {}", describe()));
  return v;
}

bool Node::as_bool() const {
  if (node_.IsScalar() && node_.Tag() != "!") {
    if (node_.Scalar() == "true") return true;
    if (node_.Scalar() == "false") return false;
  }
  fail(fmt::format("expected true or false, got {}", describe()));
}

std::string Node::as_string() const {
  if (!node_.IsScalar()) fail(fmt::format("expected a string, got {}", describe()));
  return node_.Scalar();
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError(path, 0, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw SpecError(path, 0, 0, "cannot read file");
  return ss.str();
}

Node parse_yaml(const std::string& text, const std::string& file) {
  auto name = std::make_shared<const std::string>(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SpecError(file, e.mark.line + 1, e.mark.column + 1,
                    fmt::format("invalid YAML: {}", e.msg));
  }
  YAML::Mark start;  // line 0, column 0
  start.line = 0;
  start.column = 0;
  return Node(root, name, "", start);
}

Node load_yaml_file(const std::string& path) { return parse_yaml(read_text_file(path), path); }

}  // namespace underact::spec
