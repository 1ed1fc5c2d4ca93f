#include "app/study/mumps_lock.h"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace {

using DmumpsEntry = void (*)(void*);

std::mutex& mumpsMutex() {
    static std::mutex m;
    return m;
}

DmumpsEntry realDmumps() {
    static const DmumpsEntry real = [] {
        auto* f = reinterpret_cast<DmumpsEntry>(dlsym(RTLD_NEXT, "dmumps_c"));
        if (!f) {
            std::fprintf(stderr, "fatal: cannot find MUMPS's dmumps_c: %s\n", dlerror());
            std::abort();
        }
        return f;
    }();
    return real;
}

}  // namespace

// MUMPS's C interface takes a DMUMPS_STRUC_C*; only the pointer passes through here.
extern "C" void dmumps_c(void* id) {
    const DmumpsEntry real = realDmumps();
    std::lock_guard<std::mutex> lock(mumpsMutex());
    real(id);
}

namespace ankle {

bool mumpsCallsSerialized() { return realDmumps() != nullptr; }

}  // namespace ankle
