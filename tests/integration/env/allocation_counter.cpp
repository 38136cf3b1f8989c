// Interposes glibc's malloc family in the test binary to count allocations; every C++ and Eigen
// allocation goes through malloc, so this sees them all.
#include "allocation_counter.h"

#include <atomic>
#include <cstdlib>

// Off under ASan, which owns malloc: GCC says so with __SANITIZE_ADDRESS__, clang with __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define DOJO_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DOJO_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef DOJO_COUNT_ALLOCATIONS
#if defined(__GLIBC__)
#define DOJO_COUNT_ALLOCATIONS 1
#else
#define DOJO_COUNT_ALLOCATIONS 0
#endif
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<std::size_t> g_count{0};
[[maybe_unused]] void noteAllocation() {  // unused when counting is off
  if (g_counting.load(std::memory_order_relaxed)) g_count.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

namespace dojo::core::testing {
bool canCountAllocations() { return DOJO_COUNT_ALLOCATIONS != 0; }
std::size_t allocationCount() { return g_count.load(); }
void setCountingAllocations(bool on) {
  g_count = 0;
  g_counting = on;
}
}  // namespace dojo::core::testing

#if DOJO_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) {
  noteAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  noteAllocation();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  noteAllocation();
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}
#endif
