// `underact export SPEC --mjcf FILE`: writes the arm as a MuJoCo model (MJCF,
// description/mjcf.h), to look at in MuJoCo's viewer or to simulate there. docs/cli.md, "MJCF
// export", says what maps to what.
#pragma once

#include <ostream>
#include <string>

namespace underact::cli {

struct ExportOptions {
  std::string spec_path;
  std::string mjcf_path;  ///< the MJCF file to write
};

/// Checks the spec and the output file, then writes FILE whole (through FILE.tmp) and prints one
/// line. Throws description::SpecError or UsageError on bad input, having written nothing.
void run_export(const ExportOptions& options, std::ostream& out);

}  // namespace underact::cli
