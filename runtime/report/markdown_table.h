// A GitHub-flavoured Markdown table for the reproduction report: a header row, then rows of
// already formatted cells. A '|' inside a cell is escaped, so a cell cannot split a row.
#pragma once

#include <string>
#include <vector>

namespace underact::report {

class MarkdownTable {
 public:
  /// `header`: the column titles (at least one). `align`: one of 'l', 'r', 'c' per column, or
  /// empty (all left).
  explicit MarkdownTable(std::vector<std::string> header, std::string align = "");

  /// Appends a row; throws std::invalid_argument unless it has one cell per column.
  void add_row(std::vector<std::string> cells);

  int columns() const { return static_cast<int>(header_.size()); }
  int rows() const { return static_cast<int>(rows_.size()); }
  /// The table, one line per row, ending with a newline.
  std::string render() const;

 private:
  std::vector<std::string> header_;
  std::string align_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace underact::report
