// Writing an output file so that it is either whole or absent: the text goes to `PATH.tmp`,
// which is renamed to PATH once it is complete.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace underact::io {

/// Writes `path` through `path.tmp` and a rename; throws std::runtime_error naming the file
/// when it cannot be written (and leaves neither file behind).
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(std::ostream&)>& write);

}  // namespace underact::io
