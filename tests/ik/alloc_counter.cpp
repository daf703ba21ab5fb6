// The replacement global operator new / delete that count into allocation_counter() (alloc_counter.hpp).
#include "alloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace predik_test {
AllocationCounter& allocation_counter() {
  static AllocationCounter counter;
  return counter;
}
}  // namespace predik_test

void* operator new(std::size_t size) {
  auto& c = predik_test::allocation_counter();
  if (c.counting) ++c.allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
