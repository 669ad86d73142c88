// The output folder of a command, checked before any work is done (exit 2, not a failure after
// a long run).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace underact::cli {

/// `out` must be a folder or creatable as one: its nearest existing ancestor a writable folder.
/// Throws UsageError `WHAT: 'OUT' REASON` otherwise (`what`: the flag, or "output folder" for a
/// default). Returns the folder as an absolute, normal path. Creates nothing.
std::filesystem::path check_out_dir(const std::string& out, std::string_view what);

/// `path` must be a file (or nothing yet) in an existing, writable folder. Throws UsageError
/// `WHAT: 'PATH' REASON` otherwise (`what`: the flag). Creates nothing.
void check_out_file(const std::string& path, std::string_view what);

}  // namespace underact::cli
