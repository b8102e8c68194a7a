// Counts every heap call of the current thread inside a HeapCount scope: the C allocation functions (malloc,
// calloc, realloc, reallocarray, free, posix_memalign, aligned_alloc, memalign, valloc) and every global operator
// new / delete overload. "Allocation-free" is checked against this, not against operator new alone: Eigen's
// dynamic matrices and Bullet's btAlignedAlloc call malloc directly.
//
// Include this header in exactly ONE .cpp of a test executable. It defines those functions in the executable,
// which replaces glibc's and libstdc++'s for the whole process (the shared Bullet libraries included; glibc
// documents this interposition), and forwards them to glibc's own __libc_malloc / __libc_calloc / __libc_realloc /
// __libc_free / __libc_memalign. Under AddressSanitizer the sanitizer owns these functions, so nothing is defined
// and heapCountingAvailable() is false (tests then skip).
#pragma once

#include <cerrno>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define GAITTUNE_HEAP_COUNTER 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GAITTUNE_HEAP_COUNTER 0
#endif
#endif
#ifndef GAITTUNE_HEAP_COUNTER
#define GAITTUNE_HEAP_COUNTER 1
#endif

namespace gaittune::testing {

struct HeapCalls {
  long malloc = 0, calloc = 0, realloc = 0, free = 0, memalign = 0;  // C functions (memalign: every aligned one)
  long opNew = 0, opDelete = 0;                                      // operator new / delete, all overloads
  std::size_t firstSize = 0;                                         // size of the first allocation seen
  long allocations() const { return malloc + calloc + realloc + memalign + opNew; }
  long total() const { return allocations() + free + opDelete; }
  std::string str() const {
    return "malloc " + std::to_string(malloc) + ", calloc " + std::to_string(calloc) + ", realloc " +
           std::to_string(realloc) + ", free " + std::to_string(free) + ", aligned " + std::to_string(memalign) +
           ", new " + std::to_string(opNew) + ", delete " + std::to_string(opDelete) + " (first size " +
           std::to_string(firstSize) + ")";
  }
};

namespace heap_detail {
// Internal linkage and constant-initialised: local-exec TLS in the executable, safe to touch from malloc.
static thread_local HeapCalls* active = nullptr;
// GAITTUNE_HEAP_TRAP set in the environment: SIGTRAP at every counted call, to see its caller in a debugger.
static const bool trap = std::getenv("GAITTUNE_HEAP_TRAP") != nullptr;
inline void note(long HeapCalls::*which, std::size_t size = 0) {
  if (HeapCalls* c = active) {
    if (size && c->allocations() == 0) c->firstSize = size;
    ++(c->*which);
    if (trap) std::raise(SIGTRAP);
  }
}
}  // namespace heap_detail

constexpr bool heapCountingAvailable() { return GAITTUNE_HEAP_COUNTER != 0; }

// Counts the heap calls this thread makes between start and stop: from construction (unless started = false) or
// resume() until stop() or the end of the scope, summed over every such interval. Intervals nest: an inner
// counter counts alone, and its stop() hands counting back to whatever counted before its start.
class HeapCount {
 public:
  explicit HeapCount(bool started = true) {
    if (started) resume();
  }
  ~HeapCount() { stop(); }
  HeapCount(const HeapCount&) = delete;
  HeapCount& operator=(const HeapCount&) = delete;
  const HeapCalls& calls() const { return calls_; }
  void resume() {
    if (heap_detail::active == &calls_) return;
    outer_ = heap_detail::active;
    heap_detail::active = &calls_;
  }
  void stop() {
    if (heap_detail::active == &calls_) heap_detail::active = outer_;
  }

 private:
  HeapCalls calls_;
  HeapCalls* outer_ = nullptr;
};

}  // namespace gaittune::testing

#if GAITTUNE_HEAP_COUNTER
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) noexcept {
  gaittune::testing::heap_detail::note(&gaittune::testing::HeapCalls::malloc, n);
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) noexcept {
  gaittune::testing::heap_detail::note(&gaittune::testing::HeapCalls::calloc, k * n);
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  gaittune::testing::heap_detail::note(&gaittune::testing::HeapCalls::realloc, n);
  return __libc_realloc(p, n);
}
void* reallocarray(void* p, std::size_t k, std::size_t n) noexcept {
  gaittune::testing::heap_detail::note(&gaittune::testing::HeapCalls::realloc, k * n);
  if (n && k > SIZE_MAX / n) {
    errno = ENOMEM;
    return nullptr;
  }
  return __libc_realloc(p, k * n);
}
void free(void* p) noexcept {
  if (p) gaittune::testing::heap_detail::note(&gaittune::testing::HeapCalls::free);
  __libc_free(p);
}
void* memalign(std::size_t align, std::size_t n) noexcept {
  gaittune::testing::heap_detail::note(&gaittune::testing::HeapCalls::memalign, n);
  return __libc_memalign(align, n);
}
void* aligned_alloc(std::size_t align, std::size_t n) noexcept {
  gaittune::testing::heap_detail::note(&gaittune::testing::HeapCalls::memalign, n);
  return __libc_memalign(align, n);
}
void* valloc(std::size_t n) noexcept {
  gaittune::testing::heap_detail::note(&gaittune::testing::HeapCalls::memalign, n);
  return __libc_memalign(4096, n);
}
int posix_memalign(void** out, std::size_t align, std::size_t n) noexcept {
  gaittune::testing::heap_detail::note(&gaittune::testing::HeapCalls::memalign, n);
  if (align < sizeof(void*) || (align & (align - 1))) return EINVAL;
  void* p = __libc_memalign(align, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}

namespace gaittune::testing::heap_detail {
inline void* newBlock(std::size_t n, std::size_t align) {
  note(&HeapCalls::opNew, n ? n : 1);
  void* p = align > alignof(std::max_align_t) ? __libc_memalign(align, n ? n : 1) : __libc_malloc(n ? n : 1);
  return p;
}
inline void deleteBlock(void* p) {
  if (p) note(&HeapCalls::opDelete);
  __libc_free(p);
}
}  // namespace gaittune::testing::heap_detail

void* operator new(std::size_t n) {
  if (void* p = gaittune::testing::heap_detail::newBlock(n, 0)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = gaittune::testing::heap_detail::newBlock(n, 0)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = gaittune::testing::heap_detail::newBlock(n, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  if (void* p = gaittune::testing::heap_detail::newBlock(n, static_cast<std::size_t>(a))) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return gaittune::testing::heap_detail::newBlock(n, 0);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return gaittune::testing::heap_detail::newBlock(n, 0);
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return gaittune::testing::heap_detail::newBlock(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return gaittune::testing::heap_detail::newBlock(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { gaittune::testing::heap_detail::deleteBlock(p); }
void operator delete[](void* p) noexcept { gaittune::testing::heap_detail::deleteBlock(p); }
void operator delete(void* p, std::size_t) noexcept { gaittune::testing::heap_detail::deleteBlock(p); }
void operator delete[](void* p, std::size_t) noexcept { gaittune::testing::heap_detail::deleteBlock(p); }
void operator delete(void* p, std::align_val_t) noexcept { gaittune::testing::heap_detail::deleteBlock(p); }
void operator delete[](void* p, std::align_val_t) noexcept { gaittune::testing::heap_detail::deleteBlock(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  gaittune::testing::heap_detail::deleteBlock(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  gaittune::testing::heap_detail::deleteBlock(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept { gaittune::testing::heap_detail::deleteBlock(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { gaittune::testing::heap_detail::deleteBlock(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  gaittune::testing::heap_detail::deleteBlock(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  gaittune::testing::heap_detail::deleteBlock(p);
}
#endif
