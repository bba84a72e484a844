#pragma once
// Counts heap allocations of a test binary, so tests can prove that hot paths do not allocate:
// operator new is replaced by a counting one, and Eigen's own heap use (it calls malloc, which the
// counter cannot see) is caught by Eigen's "no malloc" mode, whose assertions are redirected to a
// counter (Release builds would otherwise compile them out).
//
// Include this first (before anything that includes Eigen) in exactly one translation unit of a test
// executable, and measure with:   lego::testing::AllocationCounter counter;  ...;  counter.count()
#define EIGEN_RUNTIME_NO_MALLOC
#include <atomic>
#include <cstdlib>
#include <new>

namespace lego::testing {
inline std::atomic<long> allocation_count{0};
inline std::atomic<long> eigen_assert_failures{0};
}  // namespace lego::testing

#define eigen_assert(x)                                             \
  do {                                                              \
    if (!(x)) ++lego::testing::eigen_assert_failures;               \
  } while (false)

#include <Eigen/Core>

namespace lego::testing {
// Allocations (operator new and Eigen heap use) from construction to the first count(), which ends
// the measurement (Eigen may allocate again afterwards).
class AllocationCounter {
 public:
  AllocationCounter() : new_(allocation_count), eigen_(eigen_assert_failures) {
    Eigen::internal::set_is_malloc_allowed(false);
  }
  ~AllocationCounter() { Eigen::internal::set_is_malloc_allowed(true); }
  long count() {
    Eigen::internal::set_is_malloc_allowed(true);
    if (result_ < 0) result_ = (allocation_count - new_) + (eigen_assert_failures - eigen_);
    return result_;
  }

 private:
  long new_, eigen_, result_ = -1;
};
}  // namespace lego::testing

// GCC flags free() of operator new memory; here operator new itself is malloc.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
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
// Every other replaceable form too, so that no memory from the runtime's own operator new is freed by
// the ones above (std::stable_sort's buffer comes from the nothrow form: ASan flags the mismatch).
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++lego::testing::allocation_count;
  return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
// Over-aligned types (C++17 aligned new): aligned_alloc wants a size that is a multiple of the alignment.
void* operator new(std::size_t size, std::align_val_t al) {
  ++lego::testing::allocation_count;
  const std::size_t a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a + (size ? 0 : a))) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t al) { return operator new(size, al); }
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  try {
    return operator new(size, al);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t& tag) noexcept {
  return operator new(size, al, tag);
}
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
