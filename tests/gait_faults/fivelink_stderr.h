#pragma once
// The built `fivelink` run through the shell with stdout dropped and stderr
// kept, for the tests of refused gait files; scratch files under tempPath.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "sweep/temp_path.h"
#include "test_io.h"
#include "test_text.h"

namespace fivelink::testing {

struct StderrResult {
  int code = -1;    ///< exit code, -1 when killed by a signal
  std::string err;  ///< everything written to stderr
};

/// `fivelink ARGS`; `tag` names the scratch file that keeps stderr.
inline StderrResult fivelinkStderr(const std::string& args, const std::string& tag) {
  const std::filesystem::path err = tempPath("cli_" + tag + ".err");
  const std::string cmd = "'" + std::string(FIVELINK_BINARY) + "' " + args + " >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

/// `text` written to the scratch file `name`.
inline std::filesystem::path scratchText(const std::string& name, const std::string& text) {
  return writeText(tempPath(name), text);
}

}  // namespace fivelink::testing
