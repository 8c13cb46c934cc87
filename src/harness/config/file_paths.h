#pragma once
/// The one rule for relative paths in scenario and sweep files (gait file,
/// MJCF, sweep `base`): tried first relative to the folder of the file that
/// names them, then relative to the data root (common/data_paths.h). An
/// absolute path is used as written. Found paths are absolute and normalised.
#include <string>
#include <string_view>
#include <vector>

#include "config/config_error.h"

namespace fivelink::harness {

/// A user's text as it may appear in a one-line error (config/config_error.h).
using config::printable;


struct FileLookup {
  std::string path;                ///< absolute path found ("" if none)
  std::vector<std::string> tried;  ///< every place looked at, in order
  bool found() const { return !path.empty(); }
  /// "A, B, C" of `tried`.
  std::string triedList() const;
};

/// Looks `written` up by the rule above for a key of the file `source`.
FileLookup findFile(const std::string& written, const std::string& source);

}  // namespace fivelink::harness
