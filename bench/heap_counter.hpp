// The heap counter of the bench binaries (clipkit_bench and
// clipkit_bench_boolean_memory): linking heap_counter.cpp into a binary
// replaces its global operator new / delete family and installs GMP's memory
// functions (mp_set_memory_functions, before the binary's other static
// initializers), so that every C++ allocation and every GMP limb allocation
// (clipkit's rationals, CGAL's Epeck) of every library in the process goes
// through it. Blocks are counted by malloc_usable_size (what the allocator
// hands out: the request rounded up to glibc's 16-byte granule, at least 24
// bytes), only while counting is on, and only on the thread that turned it
// on (a thread_local flag: when nothing is measured, an allocation costs one
// thread-local load more than plain malloc / free). Not counted: direct
// malloc calls (clipkit makes none; GLU's tessellator allocates only that
// way), the allocator's own per-block overhead, and allocations that other
// threads make.
//
// measure_heap(stack, call, inspect) runs one call on a fresh thread (so
// clipkit's per-thread workspaces start empty) and reports the peak of the
// bytes allocated and not yet freed during it, above the level before it,
// with the result, which is still alive at the end, included.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <type_traits>
#include <utility>

namespace clipkit_bench {

// Counting on the calling thread (heap_counter.cpp).
namespace heap {
// live := 0, peak := 0, counting on.
void start() noexcept;
// Counting off; live() and peak() keep their values.
void stop() noexcept;
// Off / on again without resetting live() and peak().
void pause() noexcept;
void resume() noexcept;
// Bytes allocated and not yet freed on this thread since start() (a block
// allocated before start() and freed while counting lowers it).
std::int64_t live() noexcept;
// The largest live() since start().
std::int64_t peak() noexcept;
}  // namespace heap

// One measured call.
struct HeapUse {
  std::int64_t peak = 0;    // the peak heap during the call, result included
  std::int64_t result = 0;  // live at the end of the call, minus `kept`
  std::int64_t kept = 0;    // still live once the result is destroyed (per-thread caches)
  double seconds = 0;       // wall time of the call
};

// Runs f on a new thread with a `stack_bytes` stack (0: the default) and
// waits for it; an exception from f is rethrown here.
void run_on_thread(std::size_t stack_bytes, const std::function<void()>& f);

// On a fresh thread (stack as in run_on_thread): counting from zero, one
// call() (its result R is kept alive), the peak and the live bytes read; then,
// with counting paused, inspect(const R&) (untimed, not counted: counts,
// areas); then the result is destroyed and what stays live is `kept`.
template <class Call, class Inspect>
HeapUse measure_heap(std::size_t stack_bytes, Call&& call, Inspect&& inspect) {
  HeapUse u;
  run_on_thread(stack_bytes, [&] {
    using R = std::invoke_result_t<Call&>;
    std::optional<R> r;
    struct Counting {
      Counting() noexcept { heap::start(); }
      ~Counting() { heap::stop(); }
      Counting(const Counting&) = delete;
      Counting& operator=(const Counting&) = delete;
    } counting;
    const auto start = std::chrono::steady_clock::now();
    r.emplace(call());
    u.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    u.peak = heap::peak();
    const std::int64_t live_at_end = heap::live();
    heap::pause();
    inspect(std::as_const(*r));
    heap::resume();
    r.reset();
    u.kept = heap::live();
    u.result = live_at_end - u.kept;
  });
  return u;
}

}  // namespace clipkit_bench
