// Generated kernels for any spec at run time, without rebuilding underact: on first use of a spec
// that is not compiled in, `underact-gen --shared` generates its code and compiles it with the C
// compiler into a shared object, which is cached (keyed by the spec's structure hash, which
// includes underact's version, and by how the object is built: the compiler command and its
// flags, io::shared_object_commands) and loaded with dlopen. Before anything is called the object's
// kernel table is checked: ABI version, table size, name, structure hash, and the partition
// (generated_model.h's kernel_mismatch).
//
// The cache folder is $UNDERACT_CACHE_DIR, else $XDG_CACHE_HOME/underact, else
// ~/.cache/underact. An object is built in a private temporary folder there and renamed into
// place, so processes building the same spec at once never see a partial file.
//
// Off by default in the library (make_model then uses compiled-in kernels or the numeric model);
// the command line turns it on (set_kernel_options).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "description/robot_spec.h"
#include "runtime/model/kernel_table.h"

namespace underact::model {

struct KernelOptions {
  bool generate = false;     ///< build and cache kernels for specs that are not compiled in
  std::string kernels_file;  ///< a shared object to use (underact-gen --shared), or empty
  std::string
      cache_dir;  ///< empty: $UNDERACT_CACHE_DIR, $XDG_CACHE_HOME/underact, ~/.cache/underact
  /// generate the derivative kernels too (underact-gen --derivatives; off: their pointers are
  /// null, and a 7-joint arm compiles in a quarter of the time)
  bool derivatives = false;
  /// generate the regressor kernel too (underact-gen --regressor; off: its pointer is null)
  bool regressor = false;
};

/// Process-wide; set once before models are made.
void set_kernel_options(KernelOptions options);
const KernelOptions& kernel_options();

/// A kernel object that cannot be used. bad_input(): the file is not kernels for the spec (a
/// stale or foreign object, a corrupt or truncated file): exit code 2. Otherwise the tools failed
/// (no underact-gen or C compiler, a failed compile, an unwritable cache): exit code 1.
class KernelError : public std::runtime_error {
 public:
  KernelError(const std::string& message, bool bad_input)
      : std::runtime_error(message), bad_input_(bad_input) {}
  bool bad_input() const noexcept { return bad_input_; }

 private:
  bool bad_input_;
};

/// A loaded kernel object; it stays loaded while this lives.
class LoadedKernels {
 public:
  LoadedKernels(void* handle, const KernelTable* table, std::string path)
      : handle_(handle), table_(table), path_(std::move(path)) {}
  ~LoadedKernels();
  LoadedKernels(const LoadedKernels&) = delete;
  LoadedKernels& operator=(const LoadedKernels&) = delete;
  const KernelTable& table() const { return *table_; }
  const std::string& path() const { return path_; }

 private:
  void* handle_;
  const KernelTable* table_;
  std::string path_;
};

/// Loads and checks the kernels of `spec` from `path` (the same object is loaded once per
/// process). Throws KernelError (bad input) naming the file if it is not kernels for the spec.
std::shared_ptr<const LoadedKernels> load_kernels(const std::string& path,
                                                  const description::RobotSpec& spec);
/// The kernels of `spec` from the cache, generated and compiled first if they are not there;
/// with the derivative kernels where `derivatives` or KernelOptions::derivatives asks for them.
/// Throws KernelError.
std::shared_ptr<const LoadedKernels> cached_kernels(const description::RobotSpec& spec,
                                                    bool derivatives = false);

/// The cache folder in use.
std::string kernel_cache_dir();
/// 16 hex digits of how this process's underact-gen --shared would build an object: the
/// kernel ABI (UNDERACT_KERNEL_ABI), the compiler command ($CC, else cc), its flags and libmvec
/// (io::shared_object_commands), and whether with the derivative kernels (`derivatives` or
/// KernelOptions::derivatives). An object
/// built another way (an older underact-gen without libmvec, another $CC) is not taken.
std::string kernel_build_hash(bool derivatives = false);
/// The cache's file for `spec`: kernel_cache_dir()/NAME-STRUCTURE-BUILD.so, STRUCTURE its
/// structure hash (description/structure_hash.h) and BUILD kernel_build_hash(derivatives).
std::string cached_kernel_path(const description::RobotSpec& spec, bool derivatives = false);
/// underact-gen: $UNDERACT_GEN, else beside this program, else the build tree's, else on PATH;
/// empty if none is found.
std::string find_underact_gen();

}  // namespace underact::model
