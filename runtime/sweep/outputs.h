// What a sweep writes (docs/sweep.md): cases.csv (one row per case: its inputs, then every field
// of its summary.json flattened into columns) and summary.json (counts, the success rate per
// axis value and scenario, the worst cases). Both are functions of the results in case order
// only, so any thread count, rank count or resumption gives the same bytes.
#pragma once

#include <string>
#include <vector>

#include "runtime/io/json.h"
#include "runtime/sweep/runner.h"

namespace underact::sweep {

/// A table: column names and rows of cells, each the JSON value of the cell (null: empty).
struct CaseTable {
  std::vector<std::string> columns;
  std::vector<std::vector<io::Json>> rows;
  int column(const std::string& name) const;  ///< -1 if there is none
};

/// The table of cases.csv: `case`, `scenario`, each axis label, `sample` (with random axes),
/// `status` (ok or failed), `error`, then the summary's fields: a scalar is one column, an array
/// one column per entry (`brake_times_s[0]`), an object one per field (`a.b`), in the summary's
/// key order; a field that repeats an input column (the scenario's name, an axis labelled
/// `delta`) is left out.
CaseTable case_table(const Sweep& sweep, const std::vector<CaseResult>& results);

/// The CSV text of the table: a header, then one line per case; a cell is its JSON text (numbers
/// as summary.json prints them, true/false), strings bare unless they need CSV quotes, null empty.
std::string csv_text(const CaseTable& table);

/// summary.json of a sweep.
io::Json sweep_summary(const Sweep& sweep, const std::vector<CaseResult>& results);

/// The cell of an input or summary field as a number: numbers as they are, true 1, false 0,
/// NaN otherwise (null, strings).
double cell_number(const io::Json& cell);

}  // namespace underact::sweep
