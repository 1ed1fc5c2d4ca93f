// Holding an output directory for one process at a time.
#pragma once

#include <stdexcept>
#include <string>

namespace ankle {

// Thrown when another study holds the directory's lock.
class DirectoryInUse : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// An exclusive flock(2) on DIR/.lock (created if absent), held while the object lives; the
// kernel releases it when the process dies, so a killed run leaves no stale lock. Throws
// DirectoryInUse at once, without waiting, when another process holds it.
class DirectoryLock {
public:
    explicit DirectoryLock(const std::string& dir);
    ~DirectoryLock();
    DirectoryLock(const DirectoryLock&) = delete;
    DirectoryLock& operator=(const DirectoryLock&) = delete;

private:
    int fd_ = -1;
};

}  // namespace ankle
