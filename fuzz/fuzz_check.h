#pragma once
/// What every fuzz target checks: reading one input either succeeds or
/// throws a std::exception whose message is one line naming the file, the
/// way `fivelink` prints it ("fivelink: error: ..."). Anything else (another
/// exception, std::bad_alloc, a message over several lines or without the
/// file name) aborts, which libFuzzer and the replay test report as a crash.
/// Aborts, hangs and unbounded memory are caught by the sanitizers and by
/// libFuzzer's -timeout and -rss_limit_mb.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>
#include <string_view>

namespace fivelink::fuzzing {

/// Where the fuzz input is taken to live: relative paths in it are looked up
/// from there, as for a file in the repository's scenarios/ folder.
inline std::string inputPath(const std::string& relative) {
  return std::string(FIVELINK_FUZZ_SOURCE_DIR) + "/" + relative;
}

inline std::string_view bytes(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

[[noreturn]] inline void reject(const char* why, const std::string& message) {
  std::fprintf(stderr, "fuzz check failed: %s: [%s]\n", why, message.c_str());
  std::abort();
}

/// Runs `read`; returns normally if it succeeded or threw a one-line error
/// that names `file`.
template <class Read>
void expectOneLineError(const std::string& file, Read&& read) {
  try {
    read();
  } catch (const std::bad_alloc&) {
    reject("std::bad_alloc (unbounded memory)", "");
  } catch (const std::exception& e) {
    const std::string m = e.what();
    if (m.empty()) reject("empty error message", m);
    if (m.find('\n') != std::string::npos || m.find('\r') != std::string::npos)
      reject("error message is not one line", m);
    if (m.find(file) == std::string::npos) reject("error message does not name the file", m);
  } catch (...) {
    reject("an exception that is not a std::exception", "");
  }
}

}  // namespace fivelink::fuzzing
