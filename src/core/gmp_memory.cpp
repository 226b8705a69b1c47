// GMP's memory functions with an emergency reserve (include/clipkit/core/gmp_memory.hpp).
#include "clipkit/core/gmp_memory.hpp"

#include <gmp.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>

namespace clipkit::gmp_memory {
namespace detail {
thread_local bool t_failed = false;
}  // namespace detail

namespace {

thread_local int t_inject_failures = 0;

// A reserve: one std::malloc block, this header first, then kReserveBytes
// handed out front to back. Its pages are untouched (so not resident) until
// a failure uses them.
struct Arena {
  Arena* next = nullptr;  // the list of retired arenas
  std::size_t used = 0;   // bytes handed out
  std::size_t live = 0;   // blocks handed out and not released
  unsigned char* data() { return reinterpret_cast<unsigned char*>(this) + kHeader; }
  bool contains(const void* p) {
    const auto* c = static_cast<const unsigned char*>(p);
    return c >= data() && c < data() + kReserveBytes;
  }
  static constexpr std::size_t kHeader = 64;
};

std::mutex g_mutex;
Arena* g_armed = nullptr;                   // the reserve the next failure uses
Arena* g_retired = nullptr;                 // replaced reserves that still have live blocks
std::atomic<std::size_t> g_live_blocks{0};  // over all arenas: release's fast path

Arena* new_arena() noexcept {
  void* m = std::malloc(Arena::kHeader + kReserveBytes);
  return m ? new (m) Arena : nullptr;
}

void* system_malloc(std::size_t n) noexcept {
  if (t_inject_failures > 0) {
    --t_inject_failures;
    return nullptr;
  }
  return std::malloc(n);
}

void* system_realloc(void* p, std::size_t n) noexcept {
  if (t_inject_failures > 0) {
    --t_inject_failures;
    return nullptr;
  }
  return std::realloc(p, n);
}

std::atomic<LastResort> g_last_resort{nullptr};

[[noreturn]] void reserve_exhausted(std::size_t n) noexcept {
  if (const LastResort h = g_last_resort.load(std::memory_order_acquire)) h(n);
  static constexpr char kMsg[] = "clipkit: error: memory: out of memory (GMP)\n";
  const ssize_t ignored = ::write(2, kMsg, sizeof kMsg - 1);
  (void)ignored;
  std::abort();
}

// The system could not give n bytes: flag the failure and serve the request
// from the reserve.
void* from_reserve(std::size_t n) noexcept {
  detail::t_failed = true;
  const std::size_t need = (n + 15) / 16 * 16;
  {
    const std::lock_guard<std::mutex> lock(g_mutex);
    if (g_armed != nullptr && need >= n && kReserveBytes - g_armed->used >= need) {
      void* p = g_armed->data() + g_armed->used;
      g_armed->used += need;
      ++g_armed->live;
      g_live_blocks.fetch_add(1, std::memory_order_release);
      return p;
    }
  }
  if (void* p = system_malloc(n)) return p;  // memory may have been freed meanwhile
  reserve_exhausted(n);
}

// The arena holding p, or null (g_mutex held).
Arena* arena_of(const void* p) {
  if (g_armed != nullptr && g_armed->contains(p)) return g_armed;
  for (Arena* a = g_retired; a != nullptr; a = a->next)
    if (a->contains(p)) return a;
  return nullptr;
}

// Releases p if it is a reserve block; false if it is not one.
bool release_reserve_block(void* p) noexcept {
  if (g_live_blocks.load(std::memory_order_acquire) == 0) return false;
  const std::lock_guard<std::mutex> lock(g_mutex);
  Arena* a = arena_of(p);
  if (a == nullptr) return false;
  --a->live;
  g_live_blocks.fetch_sub(1, std::memory_order_release);
  if (a->live != 0) return true;
  if (a == g_armed) {
    a->used = 0;  // wholly free again
    return true;
  }
  for (Arena** link = &g_retired; *link != nullptr; link = &(*link)->next)
    if (*link == a) {
      *link = a->next;
      break;
    }
  a->~Arena();
  std::free(a);
  return true;
}

bool is_reserve_block(const void* p) noexcept {
  if (g_live_blocks.load(std::memory_order_acquire) == 0) return false;
  const std::lock_guard<std::mutex> lock(g_mutex);
  return arena_of(p) != nullptr;
}

// After a reported failure: the reserve is whole again, or replaced by a
// fresh one when some of its blocks are still alive (kept until released).
void rearm() noexcept {
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (g_armed != nullptr && g_armed->live == 0) {
    g_armed->used = 0;
    return;
  }
  Arena* fresh = new_arena();
  if (fresh == nullptr) return;  // keep what is left; the next check tries again
  if (g_armed != nullptr) {
    g_armed->next = g_retired;
    g_retired = g_armed;
  }
  g_armed = fresh;
}

using AllocFn = void* (*)(std::size_t);
using ReallocFn = void* (*)(void*, std::size_t, std::size_t);
using FreeFn = void (*)(void*, std::size_t);

bool ours(AllocFn a, ReallocFn r, FreeFn f) {
  return a == AllocFn(&allocate) && r == ReallocFn(&reallocate) && f == FreeFn(&release);
}

// Installed before main, over GMP's defaults only (see the header).
[[maybe_unused]] const bool g_installed_at_startup = install();

}  // namespace

void* allocate(std::size_t size) noexcept {
  if (size == 0) size = 1;
  if (void* p = system_malloc(size)) return p;
  return from_reserve(size);
}

void* reallocate(void* ptr, std::size_t old_size, std::size_t new_size) noexcept {
  if (ptr == nullptr) return allocate(new_size);
  if (new_size == 0) new_size = 1;
  if (!is_reserve_block(ptr)) {
    if (void* q = system_realloc(ptr, new_size)) return q;
    void* q = from_reserve(new_size);  // ptr is still valid
    std::memcpy(q, ptr, std::min(old_size, new_size));
    std::free(ptr);
    return q;
  }
  void* q = allocate(new_size);
  std::memcpy(q, ptr, std::min(old_size, new_size));
  release(ptr, old_size);
  return q;
}

void release(void* ptr, std::size_t /*size*/) noexcept {
  if (ptr == nullptr) return;
  if (release_reserve_block(ptr)) return;
  std::free(ptr);
}

bool install() noexcept {
  static std::mutex install_mutex;
  const std::lock_guard<std::mutex> lock(install_mutex);
  AllocFn a = nullptr;
  ReallocFn r = nullptr;
  FreeFn f = nullptr;
  mp_get_memory_functions(&a, &r, &f);
  if (ours(a, r, f)) return true;
  // GMP's defaults are what a null argument selects: compare with them.
  mp_set_memory_functions(nullptr, nullptr, nullptr);
  AllocFn da = nullptr;
  ReallocFn dr = nullptr;
  FreeFn df = nullptr;
  mp_get_memory_functions(&da, &dr, &df);
  if (a != da || r != dr || f != df) {
    mp_set_memory_functions(a, r, f);  // the host's own functions stay
    return false;
  }
  {
    const std::lock_guard<std::mutex> arena_lock(g_mutex);
    if (g_armed == nullptr) g_armed = new_arena();
  }
  mp_set_memory_functions(&allocate, &reallocate, &release);
  return true;
}

bool installed() noexcept {
  AllocFn a = nullptr;
  ReallocFn r = nullptr;
  FreeFn f = nullptr;
  mp_get_memory_functions(&a, &r, &f);
  return ours(a, r, f);
}

void set_last_resort(LastResort handler) noexcept {
  g_last_resort.store(handler, std::memory_order_release);
}

std::size_t reserve_available() noexcept {
  const std::lock_guard<std::mutex> lock(g_mutex);
  return g_armed == nullptr ? 0 : kReserveBytes - g_armed->used;
}

namespace detail {

void report_failure() {
  t_failed = false;
  rearm();
  throw std::bad_alloc();
}

void fail_next_system_allocations(int count) noexcept {
  t_inject_failures = count;
}

}  // namespace detail
}  // namespace clipkit::gmp_memory
