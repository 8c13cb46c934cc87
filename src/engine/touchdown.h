#pragma once
/// Touchdown detection that ignores bounces: a foot has touched down when its
/// normal force (N) stays above `threshold` for `n_steps` consecutive engine
/// steps, and only while armed (arm it after mid-swing so the lift-off
/// transient of the old stance foot does not count). Allocation-free.
#include <stdexcept>

namespace fivelink::engine {

class TouchdownDetector {
 public:
  /// threshold > 0 (N), n_steps >= 1; throws std::invalid_argument otherwise.
  TouchdownDetector(double threshold, int n_steps) : threshold_(threshold), n_(n_steps) {
    if (!(threshold > 0.0) || n_steps < 1) {
      throw std::invalid_argument("TouchdownDetector: threshold must be > 0 N and n_steps >= 1");
    }
  }
  void arm() { armed_ = true; count_ = 0; }
  void disarm() { armed_ = false; count_ = 0; }
  bool armed() const { return armed_; }
  /// Feed one step's normal force; returns true exactly once, on the step the
  /// condition is met (then disarms itself).
  bool update(double normal_force) {
    if (!armed_) return false;
    count_ = normal_force > threshold_ ? count_ + 1 : 0;
    if (count_ >= n_) {
      armed_ = false;
      count_ = 0;
      return true;
    }
    return false;
  }

 private:
  double threshold_;
  int n_;
  int count_ = 0;
  bool armed_ = true;
};

}  // namespace fivelink::engine
