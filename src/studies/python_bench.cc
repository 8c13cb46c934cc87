#include "studies/python_bench.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "common/data_paths.h"

namespace fivelink::harness {
namespace fs = std::filesystem;
namespace {

/// The folder to put on PYTHONPATH for the module beside this program, or nullopt.
std::optional<fs::path> moduleRoot(std::vector<std::string>& tried) {
  const fs::path exe = common::executablePath();
  if (exe.empty()) return std::nullopt;
  for (const fs::path& root : {exe.parent_path() / "python", exe.parent_path().parent_path() / "lib" / "python3" / "dist-packages"}) {
    tried.push_back(root.string());
    if (fs::exists(root / "fivelink" / "__init__.py") && fs::exists(root / "fivelink" / "bench.py")) return root;
  }
  return std::nullopt;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

PythonBench runPythonBench(int batches, int steps_per_batch) {
  PythonBench b;
  std::vector<std::string> tried;
  const std::optional<fs::path> root = moduleRoot(tried);
  if (!root) {
    std::string places;
    for (const std::string& t : tried) places += (places.empty() ? "" : ", ") + t;
    b.why_not = fmt::format("the Python module is not built (looked in {}): no Python rows", places);
    return b;
  }
  if (!fs::exists(kPythonInterpreter)) {
    b.why_not = fmt::format("{} is missing: no Python rows", kPythonInterpreter);
    return b;
  }
  const std::string command =
      fmt::format("PYTHONPATH={} {} -m fivelink.bench --json --batches {} --steps {}", quoted(root->string()),
                  kPythonInterpreter, batches, steps_per_batch);
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    b.why_not = fmt::format("could not start {}: no Python rows", kPythonInterpreter);
    return b;
  }
  std::string out;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = pclose(pipe);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code != 0) {
    b.why_not = fmt::format("{} -m fivelink.bench exited with {} (its error is above): no Python rows",
                            kPythonInterpreter, code);
    return b;
  }
  try {
    b.report = nlohmann::json::parse(out);
    b.ran = true;
  } catch (const nlohmann::json::exception& e) {
    b.why_not = fmt::format("{} -m fivelink.bench printed no JSON report ({})", kPythonInterpreter, e.what());
  }
  return b;
}

std::string PythonBench::text() const {
  if (!ran) return "Python rows: " + why_not + "\n";
  std::string t = fmt::format("Python rows (via {} -m fivelink.bench), scenario {}: median thread-CPU ns per "
                              "step, {} batches of {}\n",
                              kPythonInterpreter, report.value("scenario", ""), report.value("batches", 0),
                              report.value("steps_per_batch", 0));
  t += fmt::format("  {:38s} {:>10s} {:>10s} {:>7s} {:>8s}\n", "row", "bare step", "step", "ratio", "target");
  for (const auto& r : report.at("rows")) {
    const double ratio = r.at("ratio").get<double>();
    std::string target, verdict;
    if (!r.at("target").is_null()) {
      const double limit = r.at("target").get<double>();
      target = fmt::format("<= {}", limit);
      verdict = ratio <= limit ? "  ok" : "  ABOVE TARGET";
    }
    t += fmt::format("  {:38s} {:10.0f} {:10.0f} {:7.2f} {:>8s}{}\n", r.at("row").get<std::string>(),
                     r.at("bare_step_ns").get<double>(), r.at("step_ns").get<double>(), ratio, target, verdict);
  }
  return t;
}

}  // namespace fivelink::harness
