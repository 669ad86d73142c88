// Writing an output file so that it is either whole or absent: the text goes to `PATH.tmp`,
// which is renamed to PATH once it is complete. And the output folder: checked before any work,
// and created so that a failure leaves nothing behind.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace underact::io {

/// Writes `path` through `path.tmp` and a rename; throws std::runtime_error naming the file and
/// the reason when it cannot be written (and leaves neither file behind).
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(std::ostream&)>& write);

/// One file of write_all_atomically: its path and what writes its text.
struct OutputFile {
  std::filesystem::path path;
  std::function<void(std::ostream&)> write;
};

/// Writes every file or none: each to `PATH.tmp`, then, once all are complete, each renamed in
/// the order given (so the last one's presence says the others are there). Throws
/// std::runtime_error `cannot write 'FILE': REASON` if one cannot be written, having removed
/// every temporary and every file it had already renamed into place (an older file of that
/// name, replaced by the rename, is gone too: the set is absent, not mixed).
void write_all_atomically(const std::vector<OutputFile>& files);

/// Fills the folder `dir` whole or not at all: `fill` writes into a fresh sibling folder
/// `.NAME.tmp-PID`, which then takes `dir`'s place (an older `dir` is moved aside and removed
/// only once the new one is in). If `fill` throws, the sibling is removed and `dir` is as it was;
/// the exception propagates. Nothing is left beside `dir` either way. `dir`'s parent is created
/// if missing.
void replace_folder(const std::filesystem::path& dir,
                    const std::function<void(const std::filesystem::path&)>& fill);

/// Why `out` cannot be an output folder, as the text after the flag in a message: `'OUT' exists
/// and is not a folder`, `'OUT' cannot be created: 'P' is not a folder` (or `is not
/// writable`: P its nearest existing ancestor), `'OUT' cannot be written: 'OUT' is not writable`,
/// `empty path`; empty if it is a folder or can be created as one. Creates nothing.
std::string out_dir_problem(const std::filesystem::path& out);

/// Creates the folder `out` and its missing parents. If one cannot be made, removes the folders
/// it made and returns `'OUT' cannot be created: REASON`; empty on success.
std::string create_out_dir(const std::filesystem::path& out);

}  // namespace underact::io
