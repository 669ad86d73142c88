#include "runtime/model/kernel_cache.h"

#include <dlfcn.h>
#include <elf.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

#include "description/structure_hash.h"
#include "runtime/io/process.h"
#include "runtime/model/generated_model.h"

namespace underact::model {

namespace fs = std::filesystem;

namespace {

std::mutex g_mutex;  // guards the options and the loaded objects
KernelOptions g_options;
std::map<std::string, std::shared_ptr<const LoadedKernels>> g_loaded;  // by path

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

/// Why `path` cannot be a whole shared object, or empty. dlopen maps a truncated object and
/// the process dies of SIGBUS when it touches the missing pages, so the ELF headers are checked
/// first: every program header, loaded segment and section header must lie inside the file.
std::string elf_problem(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return "cannot read it";
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  std::fseek(f, 0, SEEK_SET);
  Elf64_Ehdr eh{};
  const bool read = size > 0 && std::fread(&eh, sizeof eh, 1, f) == 1;
  std::string why;
  const auto inside = [&](std::uint64_t offset, std::uint64_t length) {
    return offset <= static_cast<std::uint64_t>(size) &&
           length <= static_cast<std::uint64_t>(size) - offset;
  };
  if (!read || std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) {
    why = "not an ELF file";
  } else if (eh.e_ident[EI_CLASS] != ELFCLASS64 || eh.e_type != ET_DYN) {
    why = "not a 64-bit shared object";
  } else if (eh.e_phentsize != sizeof(Elf64_Phdr) ||
             !inside(eh.e_phoff, std::uint64_t{eh.e_phnum} * sizeof(Elf64_Phdr)) ||
             !inside(eh.e_shoff, std::uint64_t{eh.e_shnum} * eh.e_shentsize)) {
    why = "truncated (its headers reach past the end of the file)";
  } else {
    for (int i = 0; i < eh.e_phnum && why.empty(); ++i) {
      Elf64_Phdr ph{};
      if (std::fseek(f, static_cast<long>(eh.e_phoff + i * sizeof ph), SEEK_SET) != 0 ||
          std::fread(&ph, sizeof ph, 1, f) != 1)
        why = "truncated";
      else if (ph.p_type == PT_LOAD && !inside(ph.p_offset, ph.p_filesz))
        why = "truncated (a loaded segment reaches past the end of the file)";
    }
  }
  std::fclose(f);
  return why;
}

/// Everything that can be wrong with a table before a kernel is called; empty if nothing is.
std::string table_problem(const KernelTable& t, const description::RobotSpec& spec) {
  if (t.abi_version != UNDERACT_KERNEL_ABI)
    return fmt::format("it has kernel ABI {}, this underact reads {}", t.abi_version,
                       UNDERACT_KERNEL_ABI);
  if (t.table_size != static_cast<int>(sizeof(KernelTable)))
    return fmt::format("its kernel table has {} bytes, this underact's {}", t.table_size,
                       sizeof(KernelTable));
  if (!t.name || spec.name != t.name)
    return fmt::format("it holds the kernels of '{}', not '{}'", t.name ? t.name : "?", spec.name);
  const std::string hash = description::structure_hash(spec);
  if (!t.structure_hash || hash != t.structure_hash)
    return fmt::format(
        "it was generated for another structure of '{}' or another underact "
        "(structure hash {} {}, the spec's {})",
        spec.name, t.structure_hash ? t.structure_hash : "?",
        t.generator_version ? t.generator_version : "?", hash);
  if (const std::string why = kernel_mismatch(t, spec); !why.empty()) return why;
  if (t.baked) return "its kernels are baked (--bake) and would ignore the parameters";
  return {};
}

std::shared_ptr<const LoadedKernels> load_locked(const std::string& path,
                                                 const description::RobotSpec& spec) {
  if (auto it = g_loaded.find(path); it != g_loaded.end()) {
    if (const std::string why = table_problem(it->second->table(), spec); !why.empty())
      throw KernelError(fmt::format("{}: not usable for the spec {}: {}", path, spec.file, why),
                        true);
    return it->second;
  }
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw KernelError(
        fmt::format("{}: no such kernel object (a file from underact-gen --shared)", path), true);
  if (const std::string why = elf_problem(path); !why.empty())
    throw KernelError(fmt::format("{}: not a loadable kernel object: {}", path, why), true);
  // A fresh, local load: RTLD_LOCAL keeps its symbols out of everything else.
  void* handle = ::dlopen(fs::absolute(path).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    throw KernelError(fmt::format("{}: not a loadable kernel object: {}", path, why ? why : "?"),
                      true);
  }
  const std::string symbol = spec.name + "_kernel_table";
  const auto* table = static_cast<const KernelTable*>(::dlsym(handle, symbol.c_str()));
  if (!table) {
    ::dlclose(handle);
    throw KernelError(
        fmt::format("{}: has no '{}': not the kernels of '{}'", path, symbol, spec.name), true);
  }
  if (const std::string why = table_problem(*table, spec); !why.empty()) {
    ::dlclose(handle);
    throw KernelError(fmt::format("{}: not usable for the spec {}: {}", path, spec.file, why),
                      true);
  }
  auto loaded = std::make_shared<const LoadedKernels>(handle, table, path);
  g_loaded[path] = loaded;
  return loaded;
}

/// Runs underact-gen --shared on the spec into a private folder of `dir`, then renames the
/// object to `target`.
void build_into_cache(const description::RobotSpec& spec, const fs::path& dir,
                      const fs::path& target, bool derivatives) {
  const std::string gen = find_underact_gen();
  if (gen.empty())
    throw KernelError(
        "cannot generate kernels: underact-gen was not found (beside this "
        "program, or on PATH; or set UNDERACT_GEN)",
        false);
  if (spec.file.empty() || !fs::is_regular_file(spec.file))
    throw KernelError(
        fmt::format("cannot generate the kernels of '{}': its spec file is gone", spec.name),
        false);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir) || ::access(dir.c_str(), W_OK) != 0)
    throw KernelError(fmt::format("cannot write the kernel cache folder '{}'{}{} (set "
                                  "UNDERACT_CACHE_DIR to another)",
                                  dir.string(), ec ? ": " : "", ec ? ec.message() : ""),
                      false);
  std::string tmpl = (dir / ".build-XXXXXX").string();
  if (!::mkdtemp(tmpl.data()))
    throw KernelError(fmt::format("cannot write the kernel cache folder '{}'", dir.string()),
                      false);
  const fs::path work(tmpl);
  std::vector<std::string> argv{gen, spec.file, "-o", work.string(), "--shared"};
  if (derivatives) argv.push_back("--derivatives");
  if (kernel_options().regressor) argv.push_back("--regressor");
  const io::ProcessResult r = io::run_process(argv);
  const fs::path built = work / (spec.name + ".so");
  if (!r.started || r.exit_code != 0 || !fs::is_regular_file(built)) {
    fs::remove_all(work, ec);
    throw KernelError(fmt::format("generating the kernels of {} failed ({} exit {}):\n{}",
                                  spec.file, gen, r.exit_code, r.output),
                      false);
  }
  fs::rename(built, target, ec);  // atomic: a concurrent build of the same spec is identical
  fs::remove_all(work, ec);
  if (!fs::is_regular_file(target))
    throw KernelError(fmt::format("cannot write '{}'", target.string()), false);
}

}  // namespace

LoadedKernels::~LoadedKernels() {
  if (handle_) ::dlclose(handle_);
}

void set_kernel_options(KernelOptions options) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_options = std::move(options);
}

const KernelOptions& kernel_options() { return g_options; }

std::string kernel_cache_dir() {
  if (!g_options.cache_dir.empty()) return g_options.cache_dir;
  if (const std::string d = env("UNDERACT_CACHE_DIR"); !d.empty()) return d;
  if (const std::string d = env("XDG_CACHE_HOME"); !d.empty())
    return (fs::path(d) / "underact").string();
  if (const std::string h = env("HOME"); !h.empty())
    return (fs::path(h) / ".cache/underact").string();
  return (fs::temp_directory_path() / "underact-cache").string();
}

std::string find_underact_gen() {
  if (const std::string g = env("UNDERACT_GEN"); !g.empty()) return io::find_program(g);
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = self.parent_path() / "underact-gen";
    if (::access(beside.c_str(), X_OK) == 0) return beside.string();
  }
#ifdef UNDERACT_GEN_BUILD_PATH
  if (::access(UNDERACT_GEN_BUILD_PATH, X_OK) == 0) return UNDERACT_GEN_BUILD_PATH;
#endif
  return io::find_program("underact-gen");
}

std::shared_ptr<const LoadedKernels> load_kernels(const std::string& path,
                                                  const description::RobotSpec& spec) {
  std::lock_guard<std::mutex> lock(g_mutex);
  return load_locked(path, spec);
}

std::string kernel_build_hash(bool derivatives) {
  // The kernel ABI too: an object of another ABI gets another name, and is not loaded, refused
  // and rebuilt in place.
  std::string text = fmt::format("kernel ABI {}\n", UNDERACT_KERNEL_ABI);
  for (const auto& argv : io::shared_object_commands("NAME.so", {"NAME.c", "NAME_table.c"}))
    text += fmt::format("{}\n", fmt::join(argv, " "));
  if (derivatives || g_options.derivatives) text += "--derivatives\n";
  if (g_options.regressor) text += "--regressor\n";
  return fmt::format("{:016x}", description::fnv1a(text));
}

std::string cached_kernel_path(const description::RobotSpec& spec, bool derivatives) {
  return (fs::path(kernel_cache_dir()) / fmt::format("{}-{}-{}.so", spec.name,
                                                     description::structure_hash(spec),
                                                     kernel_build_hash(derivatives)))
      .string();
}

std::shared_ptr<const LoadedKernels> cached_kernels(const description::RobotSpec& spec,
                                                    bool derivatives) {
  derivatives = derivatives || g_options.derivatives;
  std::lock_guard<std::mutex> lock(g_mutex);
  const fs::path dir = kernel_cache_dir();
  const fs::path target = cached_kernel_path(spec, derivatives);
  std::error_code ec;
  if (fs::is_regular_file(target, ec)) {
    try {
      return load_locked(target.string(), spec);
    } catch (const KernelError& e) {
      // Not what its name promises (truncated, or written by hand): rebuild it.
      fmt::print(stderr, "underact: warning: rebuilding a bad cached kernel object: {}\n",
                 e.what());
      fs::remove(target, ec);
    }
  }
  build_into_cache(spec, dir, target, derivatives);
  return load_locked(target.string(), spec);
}

}  // namespace underact::model
