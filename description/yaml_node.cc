#include "description/yaml_node.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace underact::description {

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
template <class Keys>
bool contains(const Keys& keys, std::string_view key) {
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
  expect_map(required, std::vector<std::string_view>(optional));
}

void Node::expect_map(std::initializer_list<std::string_view> required,
                      const std::vector<std::string_view>& optional) const {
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

std::optional<double> parse_number(std::string_view text) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || first == last) return std::nullopt;
  return v;
}

double Node::as_double() const {
  // A plain (unquoted) scalar that is a number in full, and finite.
  const std::optional<double> v =
      node_.IsScalar() && node_.Tag() != "!" ? parse_number(node_.Scalar()) : std::nullopt;
  if (!v) fail(fmt::format("expected a number, got {}", describe()));
  if (!std::isfinite(*v)) fail(fmt::format("expected a finite number, got {}", describe()));
  return *v;
}

double Node::as_positive(double max) const {
  const double v = as_double();
  if (!(v > 0.0)) fail(fmt::format("must be positive, got {}", describe()));
  if (v > max) fail(fmt::format("must be at most {:g}, got {}", max, describe()));
  return v;
}

double Node::as_non_negative(double max) const {
  const double v = as_double();
  if (v < 0.0) fail(fmt::format("must not be negative, got {}", describe()));
  if (v > max) fail(fmt::format("must be at most {:g}, got {}", max, describe()));
  return v;
}

double Node::as_bounded(double max) const {
  const double v = as_double();
  if (std::abs(v) > max) fail(fmt::format("must be within ±{:g}, got {}", max, describe()));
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

std::string Node::as_folder_name() const {
  const std::string s = as_string();
  if (s.empty()) fail("must not be empty");
  if (s.find('/') != std::string::npos || s.find('\\') != std::string::npos)
    fail(fmt::format("must not contain a path separator (it names a folder), got {}", describe()));
  if (s.find("..") != std::string::npos)
    fail(fmt::format("must not contain '..' (it names a folder), got {}", describe()));
  if (s.find('\0') != std::string::npos) fail("must not contain a NUL character");
  return s;
}

std::string Node::as_path() const {
  namespace fs = std::filesystem;
  const fs::path p(as_string());
  if (p.is_absolute()) return p.string();
  return (fs::path(file()).parent_path() / p).lexically_normal().string();
}

std::string Node::read_named_file(std::string_view what, std::string& text) const {
  const std::string rel = as_string();
  if (rel.empty()) fail(fmt::format("must name a {} file", what));
  const std::string path = as_path();
  try {
    text = read_text_file(path);
  } catch (const SpecError& e) {
    fail(fmt::format("cannot read the {} '{}' ({}): {}", what, rel, path, e.message()));
  }
  return path;
}

std::string read_text_file(const std::string& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is rejected below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw SpecError(path, 0, 0, "cannot open file");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw SpecError(path, 0, 0, "cannot read file");
  if (S_ISDIR(st.st_mode)) throw SpecError(path, 0, 0, "is a folder, not a file");
  if (!S_ISREG(st.st_mode))
    throw SpecError(
        path, 0, 0,
        fmt::format("is not a regular file (it is a {})", S_ISFIFO(st.st_mode)  ? "FIFO"
                                                          : S_ISCHR(st.st_mode) ? "character device"
                                                          : S_ISBLK(st.st_mode) ? "block device"
                                                          : S_ISSOCK(st.st_mode) ? "socket"
                                                                                 : "special file"));
  auto too_big = [&] {
    return SpecError(
        path, 0, 0,
        fmt::format("larger than the limit of {} bytes on an input file", kMaxInputFileBytes));
  };
  if (st.st_size > static_cast<off_t>(kMaxInputFileBytes)) throw too_big();
  std::string text;
  char buf[65536];
  for (;;) {  // read to the end, in case the file grew since fstat
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw SpecError(path, 0, 0, "cannot read file");
    if (got == 0) break;
    if (text.size() + static_cast<std::size_t>(got) > kMaxInputFileBytes) throw too_big();
    text.append(buf, static_cast<std::size_t>(got));
  }
  return text;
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
  // No document at all (nothing, or only blanks and comments): an explicit `~` has a mark.
  if (root.IsNull() && root.Mark().line < 0)
    throw SpecError(file, 1, 1, "the file is empty (expected a YAML map)");
  YAML::Mark start;  // line 0, column 0
  start.line = 0;
  start.column = 0;
  return Node(root, name, "", start);
}

Node load_yaml_file(const std::string& path) { return parse_yaml(read_text_file(path), path); }

}  // namespace underact::description
