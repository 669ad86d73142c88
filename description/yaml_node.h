// Checked access to a YAML document: every error names the file, line and column, the key
// path and the offending value, as `FILE:LINE:COL: error: KEY: MESSAGE`.
//
// The robot spec loader and the runtime's scenario loader both read their files through this,
// so that every input file of underact reports mistakes the same way.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace underact::description {

/// An error in an input file. what() is the full `FILE:LINE:COL: error: MESSAGE` line.
class SpecError : public std::runtime_error {
 public:
  SpecError(std::string file, int line, int column, const std::string& message);
  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }      ///< 1-based; 0 when the file could not be read
  int column() const noexcept { return column_; }  ///< 1-based; 0 when the file could not be read
  const std::string& message() const noexcept { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

/// A node of a loaded YAML document together with where it came from.
class Node {
 public:
  Node(YAML::Node node, std::shared_ptr<const std::string> file, std::string path,
       YAML::Mark key_mark);

  /// The dotted key path of this node from the document root, e.g. `joints[1].link.mass`.
  const std::string& path() const noexcept { return path_; }
  const std::string& file() const noexcept { return *file_; }
  int line() const noexcept { return node_.Mark().line + 1; }
  int column() const noexcept { return node_.Mark().column + 1; }

  /// Throws a SpecError at this node's value: `FILE:L:C: error: PATH: MESSAGE`.
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws a SpecError at this node's key (where the key itself is wrong).
  [[noreturn]] void fail_at_key(const std::string& message) const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return node_.IsNull(); }

  /// Demands a map whose keys are all in `required` or `optional`, each at most once, and
  /// every key of `required` present. Unknown and repeated keys are errors at the key.
  void expect_map(std::initializer_list<std::string_view> required,
                  std::initializer_list<std::string_view> optional) const;
  /// The same with optional keys known only at run time (a robot's joint names, say).
  void expect_map(std::initializer_list<std::string_view> required,
                  const std::vector<std::string_view>& optional) const;
  bool has(std::string_view key) const;
  /// The value under `key` of a map (the key must exist: call expect_map first).
  Node operator[](std::string_view key) const;

  /// Demands a sequence; with `size` >= 0 exactly that many elements.
  void expect_sequence(int size = -1) const;
  int size() const { return static_cast<int>(node_.size()); }
  Node at(int i) const;

  /// A finite number written as a plain scalar.
  double as_double() const;
  /// A finite number > 0 and <= max; the message names the value (and the limit) otherwise.
  double as_positive(double max = std::numeric_limits<double>::infinity()) const;
  /// A finite number >= 0 and <= max; the message names the value (and the limit) otherwise.
  double as_non_negative(double max = std::numeric_limits<double>::infinity()) const;
  /// A finite number within ±max; the message names the value and the limit otherwise.
  double as_bounded(double max) const;
  /// `true` or `false`.
  bool as_bool() const;
  /// Any scalar's text.
  std::string as_string() const;
  /// A name that serves as one folder name (`runs/NAME`): not empty, no path separator, no `..`.
  std::string as_folder_name() const;
  /// The path this scalar names: relative to the folder of the file it is written in, or
  /// absolute as it is.
  std::string as_path() const;
  /// Reads the file this scalar names (as_path()) into `text`; an error at this node names
  /// `what`, the path and the reason. Returns the path.
  std::string read_named_file(std::string_view what, std::string& text) const;
  /// The value as the user wrote it, for messages: the scalar text, or `a map`/`a sequence`.
  std::string describe() const;

 private:
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  YAML::Mark key_mark_;
};

/// Reads and parses a YAML file. Throws SpecError if it cannot be read or does not parse.
Node load_yaml_file(const std::string& path);
/// Parses YAML text; `file` is the name used in messages. Text with no YAML document (empty, or
/// only blanks and comments) is an error of its own.
Node parse_yaml(const std::string& text, const std::string& file);

/// The number the whole of `text` spells: an optional leading '+', then what std::from_chars
/// reads in full (a decimal or exponent form; also inf and nan, so check std::isfinite); nullopt
/// for an empty text, trailing characters or out of range. The one rule by which every input
/// (YAML scalars, sweep values, command-line lists) reads a number.
std::optional<double> parse_number(std::string_view text);

/// The largest input file (spec, scenario, experiment) read: 1 MiB. The shipped ones are < 4 kB.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 20;

/// Reads a whole regular file into a string; throws SpecError (line 0) if it cannot be opened or
/// read, is a folder, a FIFO, a device or a socket, or is larger than kMaxInputFileBytes.
std::string read_text_file(const std::string& path);

}  // namespace underact::description
