// The emitter: optimised kernels → the text of NAME.h and NAME.c through the templates in
// templates/ (layout only; every expression is printed by CPrinter).
#pragma once

#include <string>
#include <vector>

#include "generator/ir.h"
#include "generator/optimiser.h"
#include "generator/symbols.h"
#include "spec/robot_spec.h"

namespace underact::gen {

struct GeneratedFile {
  std::string name;  ///< file name, e.g. "uarm2.h"
  std::string text;
};

/// The C statements of one optimised kernel's body (without the braces).
std::vector<std::string> kernel_body(const Kernel& k, const ModelSymbols& sym);

/// `int NAME_kernel(args)` + suffix, wrapped at 100 columns as clang-format would.
std::string kernel_declaration(const std::string& robot, const Kernel& k,
                               const std::string& suffix);

std::vector<GeneratedFile> emit(const spec::RobotSpec& spec, const ModelSymbols& sym,
                                const std::vector<Kernel>& optimised);

/// The generator's version, written into every banner.
extern const char* const kGeneratorVersion;

}  // namespace underact::gen
