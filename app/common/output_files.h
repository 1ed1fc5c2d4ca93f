// Writing results so that a crash never leaves a file that looks finished: each file is
// written under a temporary name in its directory and renamed into place when complete.
#pragma once

#include <string>

namespace ankle {

// Creates the directory (and parents) if needed; throws std::runtime_error on failure.
void makeDirectories(const std::string& dir);

// Writes `content` to `path` atomically (temporary file, fsync, rename).
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace ankle
