// Shared pieces of the clipkit command-line tool: the error contract, option
// parsing, input reading and the per-kernel number conversions.
#pragma once

#include <exception>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "clipkit/core/kernel.hpp"
#include "clipkit/io/convert.hpp"
#include "clipkit/io/wkt.hpp"

namespace clipkit::cli {

// A failure reported as "clipkit: error: <where>: <what>" with exit status 2.
struct CliError {
  std::string where;
  std::string what;
};

// `e` reported at `where`, without repeating a "<where>: " prefix the message
// already starts with.
CliError error_at(std::string where, const std::exception& e);
// An io::write_image error ("image 'PATH': why") for output `path`, as
// CliError{path, why}: the path is named once.
CliError image_error(const std::string& path, const std::exception& e);

// One verb's options: `--name value`, `--name=value`, or a flag `--name`.
struct OptionSpec {
  std::string_view name;  // without the leading "--"
  bool takes_value;
};

struct ParsedArgs {
  bool help = false;
  std::map<std::string, std::string, std::less<>> values;  // options with values
  std::vector<std::string> flags;                          // flags given
  std::vector<std::string> positional;

  bool has(std::string_view name) const { return values.find(name) != values.end(); }
  bool flag(std::string_view name) const;
  std::string get(std::string_view name, std::string_view fallback) const;
};

// Throws CliError{verb, ...} for unknown options, missing values or repeats.
ParsedArgs parse_args(std::string_view verb, const std::vector<std::string>& args,
                      const std::vector<OptionSpec>& spec);

// At most one positional argument: the input file ("-" or none: stdin).
std::string input_path(std::string_view verb, const ParsedArgs& a);
// The whole input, from a file or stdin. Throws CliError{path, ...}.
std::string read_input(const std::string& path);

// Splits into lines (without "\n" or a trailing "\r"); a final line without a
// newline counts, a trailing newline does not start another line.
std::vector<std::string_view> split_lines(std::string_view text);
// Empty, whitespace-only, or first non-blank character '#'.
bool skip_line(std::string_view line);

enum class KernelId { float_kernel, fixed_kernel, exact_kernel };
KernelId parse_kernel(std::string_view name);  // throws CliError{"--kernel", ...}
std::string_view kernel_name(KernelId k);
int parse_frac_bits(std::string_view text);  // throws CliError{"--frac-bits", ...}
// --jobs N (0: every hardware thread, the default when absent): the threads
// of a batch; throws CliError{"--jobs", ...}.
unsigned parse_jobs(const ParsedArgs& a);
long parse_count(std::string_view option, std::string_view text, long min, long max);

// The options every geometry verb shares: --kernel, --frac-bits, --decimal.
struct Settings {
  KernelId kernel = KernelId::float_kernel;
  int frac_bits = FixedKernel::kDefaultFracBits;
  io::NumberStyle style = io::NumberStyle::exact;
};
Settings common_settings(const ParsedArgs& a);
// "line N" (1-based), the <where> of an error in input line N.
std::string input_line_where(std::size_t n);

// " peak_rss_kib=N": the process's peak resident set so far (getrusage), the
// last field of the --stats lines of boolean and tessellate.
std::string peak_memory_field();

template <class F>
decltype(auto) with_kernel(KernelId k, F&& f) {
  switch (k) {
    case KernelId::fixed_kernel:
      return f.template operator()<FixedKernel>();
    case KernelId::exact_kernel:
      return f.template operator()<ExactKernel>();
    case KernelId::float_kernel:
      break;
  }
  return f.template operator()<FloatKernel>();
}
// The same with the kernel value (the fixed kernel on the grid of
// `frac_bits`): f(const K& k) for the kernel `id` names.
template <class F>
decltype(auto) with_kernel(KernelId id, int frac_bits, F&& f) {
  return with_kernel(id, [&]<Kernel K>() { return f(K::with_grid(frac_bits)); });
}
// The kernel value of a verb's settings.
template <class F>
decltype(auto) with_kernel(const Settings& s, F&& f) {
  return with_kernel(s.kernel, s.frac_bits, std::forward<F>(f));
}

// A parsed point as a kernel point (io::to_kernel: exact readings rounded to
// k's grid; the float kernel's fast reading, doubles already in its domain,
// checked). `where()` names the point in a conversion error ("<where()>:
// coordinate ... exceeds ..."); it is called only on error.
template <Kernel K, class T, class Where>
Point2<typename K::FT> kernel_point(const K& k, const Point2<T>& p, Where&& where) {
  try {
    return io::to_kernel(k, p);
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string(where()) + ": " + e.what());
  }
}

}  // namespace clipkit::cli
