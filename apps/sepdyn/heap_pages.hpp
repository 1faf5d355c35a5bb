#pragma once

namespace cli {

// Asks for the process's heap in transparent huge pages (2 MB), where the kernel offers them.
// A short run touches a few megabytes once; on a virtual machine each first touch of a 4 kB
// page is a fault costing microseconds, which made up a fifth of a whole run. Call first in
// main, before any thread starts. Does nothing where the kernel or the C library cannot.
void prefer_huge_heap_pages();

}  // namespace cli
