// Writing an output file so that it is either whole or absent: the text goes to `PATH.tmp`,
// which is renamed to PATH once it is complete. And the output folder: checked before any work,
// and created so that a failure leaves nothing behind.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace underact::io {

/// Writes `path` through `path.tmp` and a rename; throws std::runtime_error naming the file
/// when it cannot be written (and leaves neither file behind).
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(std::ostream&)>& write);

/// Why `out` cannot be an output folder, as the text after the flag in a message: `'OUT' exists
/// and is not a folder`, `'OUT' cannot be created: 'P' is not a folder` (or `is not
/// writable`: P its nearest existing ancestor), `'OUT' cannot be written: 'OUT' is not writable`,
/// `empty path`; empty if it is a folder or can be created as one. Creates nothing.
std::string out_dir_problem(const std::filesystem::path& out);

/// Creates the folder `out` and its missing parents. If one cannot be made, removes the folders
/// it made and returns `'OUT' cannot be created: REASON`; empty on success.
std::string create_out_dir(const std::filesystem::path& out);

}  // namespace underact::io
