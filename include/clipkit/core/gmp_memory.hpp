// GMP's memory functions, routed through clipkit so that an allocation
// failure inside GMP never aborts the process (GMP's own functions print
// "GNU MP: Cannot allocate memory" and call abort()).
//
// GMP cannot report a failed allocation: its functions assume the memory
// functions return usable memory, and unwinding (an exception, a longjmp)
// through its C frames is undefined. So clipkit's functions never fail and
// never throw. When the system allocator (std::malloc / std::realloc) cannot
// satisfy a request, the request is served from an emergency reserve (a
// block of kReserveBytes set aside when the functions are installed, handed
// out front to back), and the calling thread's failure flag is set; GMP
// returns normally with a correct result. clipkit then reports the failure
// at its next safe point: check() throws std::bad_alloc (and re-arms the
// reserve) when the flag is set. The library checks after parsing each
// number (parse_rational), after each exact-kernel construction and before
// writing an image; the CLI checks before it writes anything, and turns
// std::bad_alloc into "clipkit: error: memory: out of memory", exit 2.
//
// Last resort: if the reserve cannot hold a request either (more than
// kReserveBytes requested by GMP between a failure and the next check
// point, e.g. a std::vector of rationals growing by copying its elements,
// since mpq_class's move constructor is not noexcept), nothing can be
// returned to GMP, and the last-resort handler runs: by default it writes
// "clipkit: error: memory: out of memory (GMP)" to stderr and aborts; a
// host sets its own with set_last_resort (it must not return: exit,
// terminate the work unit, longjmp out of its own code). The clipkit CLI
// sets one that writes its usual "clipkit: error: memory: out of memory"
// and exits with status 2 (its stdout is only written after a command
// succeeded, so it stays empty).
//
// Installation. libclipkit installs the functions from a static
// initializer (and install() may be called again; it is idempotent), but
// only over GMP's default functions: a program that has installed its own
// (with mp_set_memory_functions, before or after clipkit's initializer)
// keeps them, and then clipkit's failure flag simply never rises; those
// functions decide what a failure does. The rule for such programs: their
// free and realloc functions must accept blocks from std::malloc (what
// clipkit's functions return outside a failure), or they must install theirs
// before any GMP value exists. Blocks from the reserve are only ever handed
// out after a failure and are recognized by clipkit's free function.
#pragma once

#include <cstddef>

namespace clipkit::gmp_memory {

inline constexpr std::size_t kReserveBytes = std::size_t(32) << 20;  // 32 MiB

// Installs clipkit's functions if GMP's current ones are its defaults (or
// clipkit's already). Returns whether clipkit's functions are installed.
bool install() noexcept;
// Whether GMP's current memory functions are clipkit's.
bool installed() noexcept;

// Called with the size of the request the reserve could not hold; must not
// return (if it does, the process aborts). nullptr restores the default.
using LastResort = void (*)(std::size_t request) noexcept;
void set_last_resort(LastResort handler) noexcept;

namespace detail {
extern thread_local bool t_failed;
[[noreturn]] void report_failure();
// Test hook: the next `count` system allocations made by allocate and
// reallocate on this thread are treated as failed.
void fail_next_system_allocations(int count) noexcept;
}  // namespace detail

// Whether GMP ran out of system memory on this thread since the last check.
inline bool failed() noexcept {
  return detail::t_failed;
}
// Throws std::bad_alloc if failed(), after clearing the flag and re-arming
// the reserve. Cheap (one thread-local load) when nothing failed.
inline void check() {
  if (detail::t_failed) detail::report_failure();
}

// The three functions (GMP's signatures), for hosts that wrap or chain them
// and for tests. allocate and reallocate never return null.
void* allocate(std::size_t size) noexcept;
void* reallocate(void* ptr, std::size_t old_size, std::size_t new_size) noexcept;
void release(void* ptr, std::size_t size) noexcept;

// Bytes of the armed reserve still free (kReserveBytes when nothing of it is
// in use; 0 when no reserve could be set aside).
std::size_t reserve_available() noexcept;

}  // namespace clipkit::gmp_memory
