#pragma once
/// Tracking and actuation metrics, evaluated from the controller's
/// tracking_error signals and the applied torques (controllers only expose
/// the error; the statistics are the harness's):
///  - joint space (tracking_error signals with index 1..5): the largest
///    |e_i|, the RMS of e over the run (mean over the five links) and per
///    walking step;
///  - task space (tracking_error signals with a coordinate, e.g. Mu & Wu
///    2004's x_h, y_h, θ3): max |e| and RMS per coordinate;
///  - the largest |ctrl| per actuator and the chattering index, the total
///    variation of τ per second.
#include <string>
#include <vector>

#include "harness/core/step_observer.h"

namespace fivelink::harness {

struct CoordinateError {
  std::string coordinate;
  double max_abs = 0.0, rms = 0.0;
};

struct TrackingResult {
  bool has_joint_errors = false;
  double max_abs_joint_error_rad = 0.0, rms_joint_error_rad = 0.0;
  std::vector<double> rms_joint_error_per_step;  ///< rad, one per touchdown
  std::vector<CoordinateError> coordinates;      ///< task-space errors, signal order
  double chattering = 0.0;                       ///< Σ|Δτ| / T, N·m/s
  std::vector<double> max_abs_ctrl;              ///< N·m per actuator (MJCF order)
};

class TrackingMetrics final : public StepObserver {
 public:
  TrackingMetrics(const std::vector<controllers::SignalInfo>& signals, int num_actuators, int max_steps);
  void onStart(const StepSample& initial) override;
  void onControl(const ControlSample& sample) override;
  void onStep(const StepSample& sample) override;
  void onTouchdown(const TouchdownEvent& event) override;
  TrackingResult result() const;

 private:
  std::array<int, 5> joint_{-1, -1, -1, -1, -1};  ///< signal index of e_i
  bool has_joint_ = false;
  std::vector<int> coord_signal_;
  std::vector<std::string> coord_name_;
  std::vector<double> coord_max_, coord_sum_sq_;
  long n_control_ = 0;
  double max_abs_joint_ = 0.0, sum_sq_joint_ = 0.0, step_sum_sq_ = 0.0;
  long step_n_ = 0;
  std::vector<double> rms_per_step_;
  model::Vec5 prev_tau_ = model::Vec5::Zero();
  double tv_ = 0.0, t_first_ = 0.0, t_last_ = 0.0;
  std::vector<double> max_abs_ctrl_;
};

}  // namespace fivelink::harness
