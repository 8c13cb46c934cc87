#pragma once
// Runs the built `fivelink` as a child process (fork + exec, no shell), with
// stdout and stderr captured in files, either to the end or in the background.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "test_io.h"

#include "sweep/temp_path.h"

namespace fivelink::testing {

struct CliResult {
  int code = -1;  ///< exit code, -1 when killed by a signal
  std::string out, err;
};

class CliProcess {
 public:
  /// Starts `fivelink ARGS...` in the background.
  explicit CliProcess(const std::vector<std::string>& args) {
    static int calls = 0;
    const std::string tag = "child_" + std::to_string(++calls);
    out_path_ = tempPath(tag + ".out");
    err_path_ = tempPath(tag + ".err");
    pid_ = ::fork();
    if (pid_ == 0) {
      const int out = ::open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = ::open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(out, 1);
      ::dup2(err, 2);
      std::vector<char*> argv;
      std::string binary = FIVELINK_BINARY;
      argv.push_back(binary.data());
      std::vector<std::string> copy = args;
      for (auto& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(binary.c_str(), argv.data());
      ::_exit(127);
    }
  }
  pid_t pid() const { return pid_; }
  /// True while the child has not exited (it is reaped when it has).
  bool running() {
    if (done_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      finish(status);
      return false;
    }
    return true;
  }
  void signal(int sig) { ::kill(pid_, sig); }
  CliResult wait() {
    if (!done_) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      finish(status);
    }
    result_.out = slurp(out_path_);
    result_.err = slurp(err_path_);
    return result_;
  }

 private:
  void finish(int status) {
    done_ = true;
    result_.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  pid_t pid_ = -1;
  bool done_ = false;
  CliResult result_;
  std::filesystem::path out_path_, err_path_;
};

inline CliResult runCli(const std::vector<std::string>& args) { return CliProcess(args).wait(); }

/// Lines of a file (0 when it does not exist).
inline long lineCount(const std::filesystem::path& p) {
  const std::string text = slurp(p);
  return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace fivelink::testing
