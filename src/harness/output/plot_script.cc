#include "harness/output/plot_script.h"

#include "common/data_paths.h"

#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace fivelink::harness {

namespace {
/// POSIX shell single-quoting: 'it'\''s'.
std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}
}  // namespace

std::filesystem::path defaultPlotScript() {
  return common::dataPath("scripts/plots.py");
}

int runPlotScript(const std::filesystem::path& run_dir, bool quiet, const std::filesystem::path& script,
                  const std::vector<std::string>& extra_args) {
  if (!std::filesystem::is_regular_file(script)) {
    throw std::invalid_argument(fmt::format("runPlotScript: plot script {} not found", script.string()));
  }
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string cmd = fmt::format("{} {} {}", python, shellQuote(script.string()), shellQuote(run_dir.string()));
  for (const std::string& a : extra_args) {
    cmd += ' ';
    cmd += shellQuote(a);
  }
  if (quiet) cmd += " > /dev/null";
  const int status = std::system(cmd.c_str());
  if (status == -1) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace fivelink::harness
