// Counts every heap allocation of the test binary: operator new in all its forms and, on glibc
// without AddressSanitizer or ThreadSanitizer (which own malloc), malloc/calloc/realloc too. Include this header in
// exactly ONE source file of a test executable; wrap the code under test in a NoAllocationScope.
#pragma once

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "define EIGEN_RUNTIME_NO_MALLOC before including Eigen (and this header) so Eigen's guard is on"
#endif

#include <Eigen/Core>
#include <atomic>
#include <cstdlib>
#include <new>

// A matched pair by construction (every new is malloc, every delete free); GCC cannot see that
// once they are inlined into each other.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 11
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace pamor::test {
inline std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++pamor::test::g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++pamor::test::g_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) {
  ++pamor::test::g_allocations;
  const std::size_t align = std::size_t(a);
  if (void* p = std::aligned_alloc(align, (n + align - 1) / align * align)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* malloc(std::size_t n) {
  ++pamor::test::g_allocations;
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t m) {
  ++pamor::test::g_allocations;
  return __libc_calloc(n, m);
}
extern "C" void* realloc(void* p, std::size_t n) {
  ++pamor::test::g_allocations;
  return __libc_realloc(p, n);
}
#define PAMOR_COUNTS_MALLOC 1
#endif

namespace pamor::test {

/// Allocations made while it lives, with Eigen's malloc guard on.
class NoAllocationScope {
 public:
  NoAllocationScope() : start_(g_allocations.load()) { Eigen::internal::set_is_malloc_allowed(false); }
  ~NoAllocationScope() { Eigen::internal::set_is_malloc_allowed(true); }
  long count() const { return g_allocations.load() - start_; }

 private:
  long start_;
};

}  // namespace pamor::test
