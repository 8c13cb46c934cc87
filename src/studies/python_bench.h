#pragma once
/// The Python rows of `fivelink bench`. The fivelink program does not link
/// Python: when the Python module is built (build/python/fivelink beside the
/// program, or lib/python3/dist-packages/fivelink under an install prefix),
/// it runs the module's bench (`/usr/bin/python3 -m fivelink.bench --json`,
/// python/fivelink/bench.py) and reports its rows: the harness step with a
/// Python controller and a Python loop over Session.step(tau), each over a
/// bare mj_step, beside the C++ controller; otherwise it says why not.
#include <string>

#include <nlohmann/json.hpp>

namespace fivelink::harness {

struct PythonBench {
  bool ran = false;
  std::string why_not;     ///< when !ran: "the Python module is not built (looked in ...)" or the failure
  nlohmann::json report;   ///< the module's report when ran (python/fivelink/bench.py run_bench)
  std::string text() const;  ///< the rows as a table, or the one line of why_not
};

/// The interpreter the module was built for (Debian's).
inline constexpr const char* kPythonInterpreter = "/usr/bin/python3";

PythonBench runPythonBench(int batches, int steps_per_batch);

}  // namespace fivelink::harness
