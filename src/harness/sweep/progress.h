#pragma once
/// One self-overwriting progress line on stderr ("\r...") for long loops,
/// shown only when enabled and stderr is a TTY. tick() is thread-safe and
/// redraws at most every 0.25 s.
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace fivelink::harness {

class ProgressLine {
 public:
  /// `label` prefixes the line, e.g. "sweep". Shown iff enabled && stderrIsTty().
  ProgressLine(std::string label, int64_t total, bool enabled = true);
  ~ProgressLine();  ///< finish()
  /// One more unit done.
  void tick();
  /// Final line (if shown) and a newline; idempotent.
  void finish();
  bool shown() const { return shown_; }

  static bool stderrIsTty();
  /// "LABEL: D/T runs, R runs/s, ETA E" (pure; ETA as 1h02m, 3m05s or 12s).
  static std::string format(const std::string& label, int64_t done, int64_t total,
                            double elapsed_s);

 private:
  void draw(bool force);

  std::string label_;
  int64_t total_ = 0, done_ = 0;
  bool shown_ = false, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
  std::mutex mutex_;
};

}  // namespace fivelink::harness
