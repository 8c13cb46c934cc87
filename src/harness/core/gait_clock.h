#pragma once
/// Touchdowns observed by the harness itself, from the feet's normal forces
/// alone (nothing from the controller): a foot other than the current stance
/// foot that was unloaded (normal force <= threshold) for at least
/// `unloaded_time` and is then loaded above the threshold for `n_steps`
/// consecutive engine steps has touched down and becomes the stance foot.
/// Pushes that start "after touchdown k" use it. Allocation-free.
#include <array>

#include "engine/plant.h"
#include "model/types.h"

namespace fivelink::harness {

class GaitClock {
 public:
  explicit GaitClock(model::Leg initial_stance, double threshold = 20.0, int n_steps = 3,
                     double unloaded_time = 0.01)
      : stance_(initial_stance), threshold_(threshold), n_(n_steps), unloaded_time_(unloaded_time) {}

  /// After each engine step (t = the time after it); true on a touchdown.
  bool update(double t, double dt, const std::array<engine::FootContact, 2>& contacts) {
    const int swing = 1 - static_cast<int>(stance_);
    if (contacts[swing].normalForce() <= threshold_) {
      unloaded_ += dt;
      loaded_ = 0;
      return false;
    }
    if (unloaded_ + 1e-12 < unloaded_time_) return false;
    if (++loaded_ < n_) return false;
    previous_ = last_;
    last_ = t;
    ++count_;
    stance_ = static_cast<model::Leg>(swing);
    unloaded_ = 0.0;
    loaded_ = 0;
    return true;
  }
  int count() const { return count_; }
  model::Leg stance() const { return stance_; }
  double lastTouchdown() const { return last_; }      ///< s; 0 before the first
  double previousTouchdown() const { return previous_; }  ///< s; 0 (the run's start) before the second

 private:
  model::Leg stance_;
  double threshold_;
  int n_;
  double unloaded_time_;
  double unloaded_ = 0.0;
  int loaded_ = 0;
  int count_ = 0;
  double last_ = 0.0, previous_ = 0.0;
};

}  // namespace fivelink::harness
