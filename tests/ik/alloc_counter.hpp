#pragma once
// A count of every global operator new while `counting` is set, for the tests that prove a path
// allocates nothing. The replacement operators are defined in alloc_counter.cpp: link that file
// into the test executable (once per program).
#include <atomic>

namespace predik_test {

struct AllocationCounter {
  std::atomic<long> allocations{0};
  bool counting = false;

  /// Runs `f` with counting on and returns how many allocations it made.
  template <class F>
  long during(F&& f) {
    allocations = 0;
    counting = true;
    f();
    counting = false;
    return allocations.load();
  }
};

/// The program's one counter (alloc_counter.cpp).
AllocationCounter& allocation_counter();

}  // namespace predik_test
