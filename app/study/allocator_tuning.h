// Process-wide malloc settings for long solver runs.
//
// Ipopt allocates and frees its vectors on every iteration. With glibc's defaults the
// freed top of the heap is handed back to the kernel and faulted in again on the next
// solve, which cost about a third of a study's time in brk, page faults and page-table
// updates (measured with perf on the default study). Keeping the heap instead costs a
// few tens of MiB of address space.
#pragma once

namespace ankle {

void keepHeapBetweenSolves();

}  // namespace ankle
