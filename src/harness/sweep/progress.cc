// Progress line on stderr (TTY only), rate-limited and thread-safe.
#include "harness/sweep/progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace fivelink::harness {
namespace {

std::string duration(double s) {
  char buf[48];
  const long t = std::lround(std::max(0.0, s));
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

}  // namespace

ProgressLine::ProgressLine(std::string label, int64_t total, bool enabled)
    : label_(std::move(label)),
      total_(total),
      shown_(enabled && stderrIsTty()),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressLine::~ProgressLine() { finish(); }

bool ProgressLine::stderrIsTty() { return ::isatty(STDERR_FILENO) == 1; }

std::string ProgressLine::format(const std::string& label, int64_t done, int64_t total,
                                 double elapsed_s) {
  const double rate = elapsed_s > 0.0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const std::string eta =
      rate > 0.0 ? duration(static_cast<double>(total - done) / rate) : std::string("?");
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: %lld/%lld runs, %.2f runs/s, ETA %s", label.c_str(),
                static_cast<long long>(done), static_cast<long long>(total), rate,
                eta.c_str());
  return buf;
}

void ProgressLine::tick() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  draw(false);
}

void ProgressLine::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (!shown_) return;
  draw(true);
  std::fputc('\n', stderr);
  std::fflush(stderr);
}

void ProgressLine::draw(bool force) {
  if (!shown_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_draw_ < std::chrono::milliseconds(250) && done_ != total_) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // \033[K clears the rest of a longer previous line.
  std::fprintf(stderr, "\r%s\033[K", format(label_, done_, total_, elapsed).c_str());
  std::fflush(stderr);
}

}  // namespace fivelink::harness
