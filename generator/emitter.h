// The emitter: optimised kernels → the text of NAME.h and NAME.c through the templates in
// templates/ (layout only; every expression is printed by CPrinter).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "generator/ir.h"
#include "generator/optimiser.h"
#include "generator/symbols.h"
#include "runtime/model/kernel_registry.h"

namespace underact::gen {

struct GeneratedFile {
  std::string name;  ///< file name, e.g. "uarm2.h"
  std::string text;
};

/// The C text of each statement's value (assignments; "" for a guard), printed once and shared
/// by a kernel's scalar and batched bodies.
std::vector<std::string> statement_values(const Kernel& k, const ModelSymbols& sym);

/// A scalar kernel's sines and cosines taken in one call of `NAME_sincosW` (NAME.c; with
/// libmvec, glibc's vector sin and cos), as the optimiser's sin/cos pass (sincos_pass.h) plans
/// it, written as C: where it has four or more distinct angles, the angles,
/// padded with zeros to `width` (a multiple of 4; 0: no call, fewer angles), the
/// statements they read (sums of q, computed first, in their order), and each sin/cos
/// statement's value in the call's results ("sine[j]", "cosine[j]").
struct TrigBlock {
  int width = 0;
  std::vector<std::string> angles;  ///< C text of each distinct angle
  std::vector<std::size_t> hoisted;
  std::map<std::size_t, std::string> replaced;
};
TrigBlock trig_block(const Kernel& k, const ModelSymbols& sym);

/// The C statements of one optimised kernel's body (without the braces); `values` from
/// statement_values, `trig` from trig_block. `robot`: the name its NAME_sincosW call carries.
std::vector<std::string> kernel_body(const std::string& robot, const Kernel& k,
                                     const ModelSymbols& sym,
                                     const std::vector<std::string>& values, const TrigBlock& trig);

/// The batched form's body: one loop over `count` states in structure-of-arrays layout
/// (element i of state k at [i * count + k]); guards become per-state flags that zero that
/// state's outputs and set status[k]; the kernel returns how many states failed.
/// `values`: statement_values, reused where a statement reads no input (and needs no loop form).
std::vector<std::string> kernel_batch_body(const Kernel& k, const ModelSymbols& sym,
                                           const std::vector<std::string>& values);

/// The registry's entry of the kernel called `name` (runtime/model/kernel_registry.h), or null.
const model::KernelInfo* registry_entry(const std::string& name);

/// The kernels that also get a batched form NAME_KERNEL_batch (the registry's BATCH).
bool has_batch_form(const Kernel& k);

/// NAME_table.c's parts made from the registry for robot `robot`: the wrappers of the kernels
/// the arm has (kernel_available: each a definition, one after the other), and the table's
/// function pointers in the order of underact_kernel_table, one "    w_KERNEL," line each
/// ("    NULL," for a kernel the arm does not have, the derivatives' without `derivatives`).
struct TableEntries {
  std::string wrappers, pointers;
};
TableEntries table_entries(const std::string& robot, bool spatial, bool has_cartesian,
                           bool derivatives = false, bool regressor = false);

/// `int NAME_kernel(args)` + suffix, wrapped at 100 columns as clang-format would; `batch`: the
/// batched form's `[UNDERACT_BATCH] int NAME_kernel_batch(p, count, args, [status])`.
std::string kernel_declaration(const std::string& robot, const Kernel& k, const std::string& suffix,
                               bool batch = false, bool definition = false);

/// `ops`: count_ops of each kernel of `optimised` (for the comments), as generate() has them.
/// `derivatives`: the derivative kernels are among `optimised` (the table points to them);
/// `regressor`: the regressor kernel is.
std::vector<GeneratedFile> emit(const description::RobotSpec& spec, const ModelSymbols& sym,
                                const std::vector<Kernel>& optimised,
                                const std::vector<OpCount>& ops, bool derivatives = false,
                                bool regressor = false);

/// The generator's version, written into every banner.
extern const char* const kGeneratorVersion;

}  // namespace underact::gen
