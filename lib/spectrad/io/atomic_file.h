#pragma once
// Writing output files so that nothing is lost: the content goes to a temporary file in
// the target's folder, which is renamed over the target only when complete. An
// interrupted or failed write leaves the previous file (or none), never a truncated one.
#include <functional>
#include <ostream>
#include <string>

namespace spectrad::io {

/// Calls `write(stream)` on a temporary file next to `path`, then renames it to `path`.
/// With `overwrite` false an existing `path` is an InputError naming it (field "-o").
/// Throws InputError if the folder is missing or not writable, Error if writing fails.
/// The same for writers that need a file name (e.g. OpenEXR): `write(tmp)` creates the
/// temporary file `tmp` (in the target's folder, ending in `suffix`), which is renamed to
/// `path` when `write` returns and removed if it throws.
void write_path_atomically(const std::string& path, const std::function<void(const std::string& tmp)>& write,
                           bool overwrite = true, const std::string& suffix = "");

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool overwrite = true);

}  // namespace spectrad::io
