#include "app/study/allocator_tuning.h"

#include <malloc.h>

namespace ankle {

void keepHeapBetweenSolves() {
    constexpr int kMiB = 1024 * 1024;
    mallopt(M_TRIM_THRESHOLD, 256 * kMiB);  // do not give the heap's top back
    mallopt(M_TOP_PAD, 64 * kMiB);          // grow it in large steps
    mallopt(M_MMAP_THRESHOLD, 64 * kMiB);   // keep mid-sized blocks on the heap, not in mmap
}

}  // namespace ankle
