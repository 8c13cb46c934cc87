#pragma once
/// Runs scripts/plots.py (matplotlib) on a run directory from C++, so
/// `fivelink run` can produce its plots without the user calling Python.
#include <filesystem>
#include <string>
#include <vector>

namespace fivelink::harness {

/// <data root>/scripts/plots.py (common/data_paths.h); throws
/// common::DataRootError when no data root is found.
std::filesystem::path defaultPlotScript();

/// Runs `python3 SCRIPT RUN_DIR` (with /usr/bin/python3 when it exists: that is
/// the interpreter with Debian's python3-matplotlib) and returns its exit
/// status (0 = plots written into RUN_DIR/plots/). The script's one-line error
/// goes to stderr; with `quiet` its stdout list of written files is discarded.
/// Throws std::invalid_argument if `script` does not exist.
/// `extra_args` follow RUN_DIR (e.g. {"--compare", OTHER_RUN_DIR}).
int runPlotScript(const std::filesystem::path& run_dir, bool quiet = true,
                  const std::filesystem::path& script = defaultPlotScript(),
                  const std::vector<std::string>& extra_args = {});

}  // namespace fivelink::harness
