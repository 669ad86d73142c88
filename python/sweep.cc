#include "python/sweep.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "python/robot.h"
#include "python/simulate.h"
#include "runtime/sweep/outputs.h"
#include "runtime/sweep/runner.h"
#include "runtime/sweep/sweep_file.h"

namespace underact::python {

namespace {

/// A column of cases.csv: float64 when every cell is a number, a bool or empty (NaN), else a
/// list of the cells as Python values (str, None, numbers).
py::object column(const sweep::CaseTable& table, std::size_t c) {
  bool numeric = true;
  for (const auto& row : table.rows)
    numeric = numeric && (row[c].is_number() || row[c].is_boolean() || row[c].is_null());
  if (numeric) {
    py::array_t<double> a(static_cast<py::ssize_t>(table.rows.size()));
    for (std::size_t r = 0; r < table.rows.size(); ++r)
      a.mutable_at(static_cast<py::ssize_t>(r)) = sweep::cell_number(table.rows[r][c]);
    return a;
  }
  py::list l;
  for (const auto& row : table.rows) l.append(to_python(row[c]));
  return l;
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def(
      "_sweep",
      [](const py::object& path, int threads) {
        if (threads < 0)
          throw py::value_error(
              fmt::format("threads: expected 0 (every core) or more, got {}", threads));
        const sweep::Sweep sw = sweep::load_sweep(fs_path(path));
        sweep::SweepRun run;
        {
          py::gil_scoped_release release;
          sweep::check_cases(sw, threads);  // every case's scenario before any runs
          sweep::RunOptions ro;
          ro.threads = threads;
          run = sweep::run_sweep(sw, ro);
        }
        const sweep::CaseTable table = sweep::case_table(sw, run.results);
        py::dict cases;
        for (std::size_t c = 0; c < table.columns.size(); ++c)
          cases[py::str(table.columns[c])] = column(table, c);
        py::list summaries;
        for (const sweep::CaseResult& r : run.results)
          summaries.append(r.ok ? to_python(r.summary) : py::object(py::none()));
        return py::make_tuple(py::cast(table.columns), cases, summaries,
                              to_python(sweep::sweep_summary(sw, run.results)));
      },
      py::arg("path"), py::arg("threads") = 0,
      "Runs a sweep file; returns (columns, cases, case summaries, summary). underact.sweep "
      "wraps it.");
}

}  // namespace underact::python
