#pragma once
/// The front of actuator work against convergence rate (seed 002's "about 4
/// steps" claim): for each posture mode (Table 2's fixed postures, or free
/// within the posture file's bounds) it designs gaits with Δζ² ≤ C for C from
/// the unconstrained optimum down to the lowest feasible value (each
/// optimisation warm-started from its neighbour), then walks every gait on
/// MuJoCo with law (40) from ζ0 = zeta_scale·ζ0* and counts the touchdowns to
/// converge with the same rule as the Poincaré prediction
/// (gait/steps_to_converge.h), against the run's measured fixed point
/// (gait/return_map_fit.h, the definition of summary.json's steps_to_converge).
///
/// Outputs in out_dir: front.json (one object per feasible gait in `points`,
/// the attempts that failed per mode, the answer), gaits/<mode>_NN.json
/// (every gait of the front) and front.png (scripts/plot_front.py).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fivelink::harness {

struct FrontOptions {
  std::string out_dir;               ///< required
  std::string params = "dehghani";   ///< model::namedParams name
  std::string postures_file;         ///< default <data>/models/gaits/table2_postures.toml
  /// Engine run template (law (40), rigid plant); its initial.gait,
  /// initial.zeta_scale and stop keys are set per gait.
  std::string scenario;              ///< default <data>/scenarios/dehghani_perturbed.toml
  std::vector<std::string> modes = {"table2", "free"};
  int min_points = 10;               ///< feasible points per mode (gaps are filled)
  /// Explicit bounds C instead of the search (tests): the first is the
  /// unconstrained start (e.g. 0.95), each later one warm-starts from the previous.
  std::vector<double> c_values;
  double c_unconstrained = 0.95;     ///< the optimiser's default bound
  double coarse_step = 0.05;         ///< ΔC of the descent below the optimum
  double floor_resolution = 0.002;   ///< bisection of the floor stops below this gap
  double zeta_scale = 0.8;           ///< initial.zeta_scale of every run and prediction
  double tolerance = 0.02;           ///< the named tolerance of steps_predicted / steps_engine
  std::vector<double> tolerances = {0.01, 0.02, 0.05};  ///< also reported
  int claim_steps = 4;               ///< seed 002's "about 4 steps"
  int jobs = 2;                      ///< threads: one chain per mode, then the engine runs
  int max_evals = 3000;              ///< SLSQP evaluations per point
  bool plot = true;
  bool quiet = false;
};

struct FrontOutcome {
  nlohmann::json front;      ///< what front.json holds
  std::string text;          ///< a few summary lines for the suite table
  double wall_s = 0.0;
};

/// Runs the front and writes its outputs. Throws std::runtime_error /
/// std::invalid_argument for bad input (posture file, scenario).
FrontOutcome runGaitFront(const FrontOptions& options);

}  // namespace fivelink::harness
