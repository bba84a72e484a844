#pragma once
// Counts heap allocations of the test binary, so tests can prove that hot paths do not allocate.
// Include in exactly one translation unit of a test executable.
#include <atomic>
#include <cstdlib>
#include <new>

// GCC flags free() of operator new memory; here operator new itself is malloc.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace lego::testing {
inline std::atomic<long> allocation_count{0};
}

void* operator new(std::size_t size) {
  ++lego::testing::allocation_count;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
