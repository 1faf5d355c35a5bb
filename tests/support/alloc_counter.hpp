#pragma once
// Counts heap allocations (malloc, calloc, realloc, and operator new through them) while a
// scope is open: the hot paths must make none (Drake's LimitMalloc, Pinocchio's
// set_is_malloc_allowed). The test binaries link with -Wl,--wrap=malloc,calloc,realloc.

namespace sepdyn::test {

/// Counts allocations made between construction and count().
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  long count() const;

 private:
  long start_;
};

}  // namespace sepdyn::test
