// The bench binaries' replaced allocation functions (see heap_counter.hpp).
#include "heap_counter.hpp"

#include <gmp.h>
#include <malloc.h>
#include <pthread.h>

#include <cstdlib>
#include <exception>
#include <new>
#include <stdexcept>

namespace {

// Trivial and constant-initialized: thread-local access needs no
// initialization guard.
struct Counter {
  bool on;
  std::int64_t live;
  std::int64_t peak;
};
constinit thread_local Counter t_counter{false, 0, 0};

inline void note_alloc(void* p) noexcept {
  Counter& c = t_counter;
  if (c.on && p != nullptr) [[unlikely]] {
    c.live += static_cast<std::int64_t>(malloc_usable_size(p));
    if (c.live > c.peak) c.peak = c.live;
  }
}

inline void note_free(void* p) noexcept {
  Counter& c = t_counter;
  if (c.on && p != nullptr) [[unlikely]]
    c.live -= static_cast<std::int64_t>(malloc_usable_size(p));
}

// operator new's loop: malloc, else the new-handler, else bad_alloc.
void* allocate(std::size_t n, std::size_t align) {
  if (n == 0) n = 1;
  for (;;) {
    void* p = nullptr;
    if (align <= alignof(std::max_align_t))
      p = std::malloc(n);
    else if (posix_memalign(&p, align, n) != 0)
      p = nullptr;
    if (p != nullptr) {
      note_alloc(p);
      return p;
    }
    const std::new_handler h = std::get_new_handler();
    if (h == nullptr) throw std::bad_alloc();
    h();
  }
}

void* allocate_nothrow(std::size_t n, std::size_t align) noexcept {
  try {
    return allocate(n, align);
  } catch (...) {
    return nullptr;
  }
}

void deallocate(void* p) noexcept {
  note_free(p);
  std::free(p);
}

// GMP's functions get the sizes, but blocks are counted like the others.
void* gmp_alloc(std::size_t n) {
  void* p = std::malloc(n);
  if (p == nullptr) std::abort();
  note_alloc(p);
  return p;
}
void* gmp_realloc(void* p, std::size_t, std::size_t n) {
  note_free(p);
  void* q = std::realloc(p, n);
  if (q == nullptr) std::abort();
  note_alloc(q);
  return q;
}
void gmp_free(void* p, std::size_t) {
  deallocate(p);
}

// Before the binary's other static initializers (priority 101, the first
// one not reserved), so that GMP numbers made at static initialization are
// counted the same way. (Every function here is malloc / free underneath, so a
// block allocated by GMP's defaults would be freed correctly all the same.)
[[gnu::constructor(101)]] void install_gmp_functions() {
  mp_set_memory_functions(gmp_alloc, gmp_realloc, gmp_free);
}

}  // namespace

namespace clipkit_bench {

namespace heap {
void start() noexcept {
  t_counter = {true, 0, 0};
}
void stop() noexcept {
  t_counter.on = false;
}
void pause() noexcept {
  t_counter.on = false;
}
void resume() noexcept {
  t_counter.on = true;
}
std::int64_t live() noexcept {
  return t_counter.live;
}
std::int64_t peak() noexcept {
  return t_counter.peak;
}
}  // namespace heap

void run_on_thread(std::size_t stack_bytes, const std::function<void()>& f) {
  struct Job {
    const std::function<void()>* f;
    std::exception_ptr error;
  } job{&f, nullptr};
  pthread_attr_t attr;
  if (pthread_attr_init(&attr) != 0) throw std::runtime_error("pthread_attr_init failed");
  if (stack_bytes != 0 && pthread_attr_setstacksize(&attr, stack_bytes) != 0) {
    pthread_attr_destroy(&attr);
    throw std::runtime_error("pthread_attr_setstacksize failed");
  }
  pthread_t t;
  const int rc = pthread_create(
      &t, &attr,
      [](void* p) -> void* {
        auto* j = static_cast<Job*>(p);
        try {
          (*j->f)();
        } catch (...) {
          j->error = std::current_exception();
        }
        return nullptr;
      },
      &job);
  pthread_attr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("pthread_create failed");
  pthread_join(t, nullptr);
  if (job.error) std::rethrow_exception(job.error);
}

}  // namespace clipkit_bench

// The replaceable global allocation functions ([new.delete]): all of them,
// so that no pair mixes the library's and these.
void* operator new(std::size_t n) {
  return allocate(n, 0);
}
void* operator new[](std::size_t n) {
  return allocate(n, 0);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return allocate_nothrow(n, 0);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return allocate_nothrow(n, 0);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return allocate(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return allocate(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate_nothrow(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocate_nothrow(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept {
  deallocate(p);
}
void operator delete[](void* p) noexcept {
  deallocate(p);
}
void operator delete(void* p, std::size_t) noexcept {
  deallocate(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  deallocate(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  deallocate(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  deallocate(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  deallocate(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  deallocate(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  deallocate(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  deallocate(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  deallocate(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  deallocate(p);
}
