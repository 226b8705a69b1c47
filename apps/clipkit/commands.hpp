// The verbs of the clipkit tool. Each fills `out` (written to stdout by main
// only when the verb returns) and returns the exit status; errors are thrown
// as CliError (or clipkit::InvalidInput) and become exit status 2.
#pragma once

#include <string>
#include <vector>

namespace clipkit::cli {

int run_clip(const std::vector<std::string>& args, std::string& out);
int run_clip_homogeneous(const std::vector<std::string>& args, std::string& out);
int run_raster(const std::vector<std::string>& args, std::string& out);
int run_render(const std::vector<std::string>& args, std::string& out);
int run_tessellate(const std::vector<std::string>& args, std::string& out);
int run_boolean(const std::vector<std::string>& args, std::string& out);
int run_demo(const std::vector<std::string>& args, std::string& out);

}  // namespace clipkit::cli
