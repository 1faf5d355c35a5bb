#pragma once

namespace cli {

// Asks for the process's heap in transparent huge pages (2 MB), where the kernel offers them.
// A short run touches a few megabytes once; on a virtual machine each first touch of a 4 kB
// page is a fault costing microseconds, which made up a fifth of a whole run. With `one_heap`
// every thread allocates from that heap too (a run's CSV and report threads), instead of from
// one of its own; a command whose worker threads allocate concurrently keeps theirs. Call
// before any thread starts. Does nothing where the kernel or the C library cannot.
void prefer_huge_heap_pages(bool one_heap);

}  // namespace cli
