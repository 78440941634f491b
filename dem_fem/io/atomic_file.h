// Write-then-rename, so that a reader (ParaView polling a .pvd, a user tailing the
// output directory) never sees a half-written file, and a crash keeps the old one.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace voidspan::dem::io {

/// Calls `fill` on a stream to `path + ".tmp"`, then renames it over `path`.
/// Throws std::runtime_error naming the file when it cannot be written.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill);

}  // namespace voidspan::dem::io
