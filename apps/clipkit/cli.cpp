#include "cli.hpp"

#include "clipkit/core/parallel.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <iterator>

#include <sys/stat.h>

#include "clipkit/core/error.hpp"

namespace clipkit::cli {

CliError error_at(std::string where, const std::exception& e) {
  std::string what = e.what();
  const std::string prefix = where + ": ";
  if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
  return CliError{std::move(where), std::move(what)};
}

CliError image_error(const std::string& path, const std::exception& e) {
  std::string what = e.what();
  const std::string prefix = "image '" + path + "': ";
  if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
  return CliError{path, std::move(what)};
}

bool ParsedArgs::flag(std::string_view name) const {
  return std::find(flags.begin(), flags.end(), name) != flags.end();
}

std::string ParsedArgs::get(std::string_view name, std::string_view fallback) const {
  const auto it = values.find(name);
  return it == values.end() ? std::string(fallback) : it->second;
}

ParsedArgs parse_args(std::string_view verb, const std::vector<std::string>& args,
                      const std::vector<OptionSpec>& spec) {
  const std::string v(verb);
  const std::string see = " (see 'clipkit " + v + " --help')";
  ParsedArgs out;
  bool options_done = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (options_done || arg == "-" || arg.size() < 2 || arg[0] != '-') {
      out.positional.push_back(arg);
      continue;
    }
    if (arg == "--") {
      options_done = true;
      continue;
    }
    if (arg == "--help" || arg == "-h") {
      out.help = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0) throw CliError{v, "unknown option '" + excerpt(arg) + "'" + see};
    std::string name = arg.substr(2), value;
    bool inline_value = false;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
      inline_value = true;
    }
    const auto it =
        std::find_if(spec.begin(), spec.end(), [&](const OptionSpec& s) { return s.name == name; });
    if (it == spec.end()) throw CliError{v, "unknown option '--" + excerpt(name) + "'" + see};
    if (!it->takes_value) {
      if (inline_value) throw CliError{v, "option --" + excerpt(name) + " takes no value"};
      if (!out.flag(name)) out.flags.push_back(name);
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= args.size()) throw CliError{v, "option --" + name + " needs a value" + see};
      value = args[++i];
    }
    if (out.has(name)) throw CliError{v, "option --" + name + " given more than once"};
    out.values.emplace(name, value);
  }
  return out;
}

std::string input_path(std::string_view verb, const ParsedArgs& a) {
  if (a.positional.size() > 1)
    throw CliError{std::string(verb), "expected at most one input file, got " +
                                          std::to_string(a.positional.size()) + " ('" +
                                          excerpt(a.positional[0]) + "', '" +
                                          excerpt(a.positional[1]) + "', ...)"};
  return a.positional.empty() ? std::string("-") : a.positional[0];
}

std::string read_input(const std::string& path) {
  const bool is_stdin = path == "-";
  const std::string name = is_stdin ? std::string("stdin") : path;
  std::FILE* f = is_stdin ? stdin : std::fopen(path.c_str(), "rb");
  if (!f) throw CliError{path, std::string("cannot open: ") + std::strerror(errno)};
  std::string text;
  struct stat st {};
  if (::fstat(::fileno(f), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      if (!is_stdin) std::fclose(f);
      throw CliError{name, "cannot read: it is a directory (expected a file of input lines)"};
    }
    // A regular file is read into one allocation (no regrowth, no copies).
    if (S_ISREG(st.st_mode) && st.st_size > 0) text.reserve(static_cast<std::size_t>(st.st_size));
  }
  char buf[65536];
  std::size_t n;
  errno = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const int read_errno = errno;
  const bool failed = std::ferror(f) != 0;
  if (!is_stdin) std::fclose(f);
  if (failed)
    throw CliError{name, std::string("read failed: ") +
                             (read_errno != 0 ? std::strerror(read_errno) : "input error")};
  return text;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return lines;
}

bool skip_line(std::string_view line) {
  const auto first = line.find_first_not_of(" \t\f\v\r");
  return first == std::string_view::npos || line[first] == '#';
}

KernelId parse_kernel(std::string_view name) {
  if (name == "float") return KernelId::float_kernel;
  if (name == "fixed") return KernelId::fixed_kernel;
  if (name == "exact") return KernelId::exact_kernel;
  throw CliError{"--kernel",
                 "unknown kernel '" + excerpt(name) + "' (expected float, fixed or exact)"};
}

std::string_view kernel_name(KernelId k) {
  switch (k) {
    case KernelId::fixed_kernel:
      return "fixed";
    case KernelId::exact_kernel:
      return "exact";
    case KernelId::float_kernel:
      break;
  }
  return "float";
}

long parse_count(std::string_view option, std::string_view text, long min, long max) {
  long v = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size() || v < min || v > max)
    throw CliError{std::string(option), "expected an integer in [" + std::to_string(min) + ", " +
                                            std::to_string(max) + "], got '" + excerpt(text) + "'"};
  return v;
}

int parse_frac_bits(std::string_view text) {
  return static_cast<int>(parse_count("--frac-bits", text, 0, FixedKernel::kMaxFracBits));
}

unsigned parse_jobs(const ParsedArgs& a) {
  if (!a.has("jobs")) return 0;
  return static_cast<unsigned>(parse_count("--jobs", a.get("jobs", ""), 0, kMaxJobs));
}

Settings common_settings(const ParsedArgs& a) {
  Settings s;
  if (a.has("kernel")) s.kernel = parse_kernel(a.get("kernel", ""));
  // Only the fixed kernel has a grid: the float and exact kernels ignore
  // --frac-bits (as documented), whatever its value.
  if (a.has("frac-bits") && s.kernel == KernelId::fixed_kernel)
    s.frac_bits = parse_frac_bits(a.get("frac-bits", ""));
  if (a.flag("decimal")) s.style = io::NumberStyle::decimal;
  return s;
}

std::string input_line_where(std::size_t n) {
  return "line " + std::to_string(n);
}

std::string peak_memory_field() {
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);  // ru_maxrss: KiB on Linux
  return " peak_rss_kib=" + std::to_string(u.ru_maxrss);
}

}  // namespace clipkit::cli
