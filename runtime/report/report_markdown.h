// report.md of `underact reproduce`: Tables 3 and 4 laid out as in the paper with our values
// beside the paper's, the PID comparisons, the claims checked, the choices the paper leaves
// open, the sensitivity grid and links to the figures.
#pragma once

#include <string>

#include "runtime/report/reproduction.h"

namespace underact::report {

/// The Markdown text; `figures` is the figures' folder relative to report.md.
std::string reproduction_report(const Reproduction& rep, const std::string& figures = "figures");

}  // namespace underact::report
