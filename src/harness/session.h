#pragma once
/// One scenario being simulated: the plant with its edits, the controller,
/// the stop conditions, the per-step metrics and the trace buffer. step() is
/// the harness step that `fivelink bench` times against bare mj_step; it
/// does not allocate (buffers are reserved in the constructor).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "engine/plant.h"
#include "engine/hunt_crossley_ground.h"
#include "engine/touchdown.h"
#include "harness/runner.h"
#include "harness/scenario.h"

namespace fivelink::harness {

/// Per walking step record (filled at each touchdown).
struct StepRecord {
  double t_touchdown = 0.0, duration = 0.0, length = 0.0;
  double peak_swing_height = 0.0;  ///< m above the stance foot's ground
  /// Stance foot in single support (swing foot off the ground), after settle.
  double max_friction_ratio = 0.0, min_normal_force = 0.0;
  /// Either loaded foot while both feet touch the ground (the weight transfer
  /// around a touchdown). A step's record holds the transfer at its start
  /// (the old stance foot leaving, after the detection) and at its end (the
  /// new foot landing, before the detection).
  double max_friction_ratio_transfer = 0.0;
  double stance_slip_mm = 0.0;
  double peak_normal_force = 0.0;  ///< N, either foot (the touchdown impact peak), after settle
  std::array<double, 5> peak_torque{};  ///< |τ| per joint (chain order of the step)
};

class Session {
 public:
  /// Builds plant + controller; throws ScenarioError / std::runtime_error on
  /// bad input (MJCF load, bad option).
  Session(const Scenario& scenario, bool record_trace, bool record_snapshots);

  /// One control step + one engine step. Returns false once the run is over
  /// (duration, step count, fall or divergence).
  bool step();
  bool finished() const { return finished_; }
  RunResult result(double wall_s) const;

  const engine::Plant& plant() const { return plant_; }
  engine::Plant& mutablePlant() { return plant_; }
  const std::vector<std::string>& traceColumns() const { return columns_; }
  const std::vector<double>& trace() const { return trace_; }
  /// qpos snapshots (time, nq values) for frames and the stick diagram.
  const std::vector<double>& frameSnapshots() const { return frames_; }
  const std::vector<double>& stickSnapshots() const { return sticks_; }
  int nq() const { return plant_.numQpos(); }
  const std::vector<StepRecord>& stepRecords() const { return step_records_; }

 private:
  void observe();
  void recordRow();
  void updateMetrics();
  void checkStop();
  void handleTouchdown();
  void snapshot(std::vector<double>& buf);

  const Scenario& scenario_;
  engine::Plant plant_;
  std::unique_ptr<engine::HuntCrossleyGround> hunt_crossley_;  ///< plant.contact = "hunt_crossley"
  std::unique_ptr<controllers::Controller> controller_;
  controllers::Observation obs_;
  model::Vec5 tau_ = model::Vec5::Zero();
  std::array<engine::FootContact, 2> contacts_{};
  std::array<model::Vec2, 2> foot_W_{};  ///< foot-tip positions at obs_, world (x, z), m
  double hip_height_ = 0.0;              ///< hip above the lower foot at obs_, m
  engine::TouchdownDetector touchdown_{20.0, 3};
  double ground_y_ = 0.0;        ///< height of the ground under the base at start
  double foot_radius_ = 0.0;
  std::vector<int> actuator_ids_;
  std::array<int, 2> hip_qpos_{0, 0}, hip_dof_{0, 0};  ///< root_x, root_z
  std::vector<std::string> columns_;
  std::vector<double> trace_, row_;
  std::vector<double> frames_, sticks_;
  bool record_trace_, record_snapshots_;
  double next_frame_t_ = 0.0, next_stick_t_ = 0.0;
  long engine_steps_ = 0;
  bool finished_ = false, fell_ = false;
  std::string fall_reason_, error_;

  // harness metrics
  std::vector<double> max_abs_ctrl_;
  std::array<double, 2> min_normal_{1e300, 1e300};
  std::array<int, 2> prev_num_contacts_{0, 0};
  double last_contact_event_t_ = 0.0;  ///< s, last change of either foot's contact count
  std::array<double, 2> min_normal_steady_{1e300, 1e300};
  double max_friction_ratio_steady_ = 0.0;
  void addWalkingSummary(nlohmann::json& metrics) const;
  bool rolling_feet_ = false;  ///< sphere feet on the shank: slip excludes rolling
  int stair_touchdown_ = -1;   ///< zeta0 index of the first touchdown past the stair edge
  double diverged_at_ = -1.0;  ///< s, end time of a diverged run (mjData was reset)
  double max_friction_ratio_ss_ = 0.0;  ///< walking, single support only
  double max_friction_ratio_ = 0.0, min_hip_height_ = 1e300, max_torso_dev_ = 0.0;
  std::array<double, 2> slip_mm_{0.0, 0.0};      ///< since the foot was loaded (walking: this step)
  std::array<double, 2> max_slip_mm_{0.0, 0.0};  ///< over the run: metrics foot_slip_mm
  std::array<double, 2> contact_anchor_x_{0.0, 0.0};
  std::array<bool, 2> was_in_contact_{false, false};
  std::array<double, 2> foot_y0_{0.0, 0.0}, lift_mm_{0.0, 0.0};
  std::array<double, 2> max_pen_mm_{0.0, 0.0}, sum_pen_mm_{0.0, 0.0};
  std::array<long, 2> n_pen_{0, 0};
  // walking
  std::vector<StepRecord> step_records_;
  StepRecord current_step_;
  double step_start_t_ = 0.0, step_start_x_ = 0.0;
};

}  // namespace fivelink::harness
