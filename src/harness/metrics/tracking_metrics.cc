#include "harness/metrics/tracking_metrics.h"

#include <algorithm>
#include <cmath>

namespace fivelink::harness {

TrackingMetrics::TrackingMetrics(const std::vector<controllers::SignalInfo>& signals, int num_actuators,
                                 int max_steps) {
  int found = 0;
  for (size_t i = 0; i < signals.size(); ++i) {
    const controllers::SignalInfo& s = signals[i];
    if (s.quantity != "tracking_error") continue;
    if (!s.coordinate.empty()) {
      coord_signal_.push_back(static_cast<int>(i));
      coord_name_.push_back(s.coordinate);
    } else if (s.index >= 1 && s.index <= 5 && joint_[s.index - 1] < 0) {
      joint_[s.index - 1] = static_cast<int>(i);
      ++found;
    }
  }
  has_joint_ = found == 5;
  coord_max_.assign(coord_signal_.size(), 0.0);
  coord_sum_sq_.assign(coord_signal_.size(), 0.0);
  rms_per_step_.reserve(max_steps > 0 ? static_cast<size_t>(max_steps) + 1 : 4096);
  max_abs_ctrl_.assign(static_cast<size_t>(num_actuators), 0.0);
}

void TrackingMetrics::onStart(const StepSample& initial) { t_first_ = t_last_ = initial.t; }

void TrackingMetrics::onControl(const ControlSample& c) {
  if (has_joint_) {
    model::Vec5 e;
    for (int i = 0; i < 5; ++i) e(i) = c.signals[joint_[i]];
    max_abs_joint_ = std::max(max_abs_joint_, e.cwiseAbs().maxCoeff());
    const double sq = e.squaredNorm() / 5.0;
    sum_sq_joint_ += sq;
    step_sum_sq_ += sq;
    ++step_n_;
  }
  for (size_t k = 0; k < coord_signal_.size(); ++k) {
    const double e = c.signals[coord_signal_[k]];
    coord_max_[k] = std::max(coord_max_[k], std::abs(e));
    coord_sum_sq_[k] += e * e;
  }
  if (n_control_ > 0) tv_ += (*c.tau - prev_tau_).cwiseAbs().sum();
  prev_tau_ = *c.tau;
  ++n_control_;
  t_last_ = c.t;
}

void TrackingMetrics::onStep(const StepSample& s) {
  for (size_t a = 0; a < max_abs_ctrl_.size(); ++a) max_abs_ctrl_[a] = std::max(max_abs_ctrl_[a], std::abs(s.ctrl[a]));
}

void TrackingMetrics::onTouchdown(const TouchdownEvent&) {
  if (!has_joint_) return;
  rms_per_step_.push_back(step_n_ ? std::sqrt(step_sum_sq_ / step_n_) : 0.0);
  step_sum_sq_ = 0.0;
  step_n_ = 0;
}

TrackingResult TrackingMetrics::result() const {
  TrackingResult r;
  r.has_joint_errors = has_joint_;
  r.max_abs_joint_error_rad = max_abs_joint_;
  r.rms_joint_error_rad = n_control_ ? std::sqrt(sum_sq_joint_ / n_control_) : 0.0;
  r.rms_joint_error_per_step = rms_per_step_;
  const double n = static_cast<double>(std::max<long>(n_control_, 1));
  for (size_t k = 0; k < coord_signal_.size(); ++k)
    r.coordinates.push_back({coord_name_[k], coord_max_[k], std::sqrt(coord_sum_sq_[k] / n)});
  const double T = t_last_ - t_first_;
  r.chattering = T > 0 ? tv_ / T : 0.0;
  r.max_abs_ctrl = max_abs_ctrl_;
  return r;
}

}  // namespace fivelink::harness
