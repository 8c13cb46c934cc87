#pragma once
/// The speed–accuracy frontier of the engine timestep (a section of the main
/// job): the same scenarios run at several opt.timestep values with every
/// physical contact parameter held fixed (the direct solref (−k, −b) in 1/s²
/// and 1/s of the rigid and soft MJCF, the Hunt-Crossley constants of seed 002
/// Table 3). The controller runs once per engine step, so its rate changes
/// with the timestep too.
///
/// Per (case, timestep) point: the thread-CPU cost per simulated second, how
/// the run ended, the accuracy (walking cases: ζ0 per touchdown against the
/// analytic hybrid replay and against the finest timestep's run; DSP cases:
/// the largest task-space tracking error and the eq. (12b) force check), and
/// the dimensionless numbers of the contact's stability limit, √k·dt, b·dt
/// and the semi-implicit Euler index (k·dt² + 2·b·dt)/4 of a direct solref.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fivelink::harness {

struct FrontierCase {
  std::string label;     ///< e.g. "law (40), rigid"
  std::string scenario;  ///< path relative to the data root
  std::string use;       ///< "accuracy" (compared with the finest timestep) or "survival"
  double torso_mass_belief = 1.0;  ///< controller.mismatch.torso_mass (1 = none)
};

struct FrontierPoint {
  std::string label, use;
  double dt_ms = 0.0;
  std::string status;           ///< completed | fell | diverged | error
  std::string note;             ///< fall or divergence text
  double sim_s = 0.0;           ///< simulated time
  int steps = 0;                ///< touchdowns
  double cpu_ms_per_sim_s = 0.0;  ///< thread CPU of setup + loop per simulated second
  double sqrt_k_dt = 0.0, b_dt = 0.0;  ///< direct solref stability numbers (0 on Hunt-Crossley)
  /// (k·dt² + 2·b·dt) / 4 of the direct solref: semi-implicit Euler on
  /// r̈ = −d (k r + b ṙ) (impedance d) is stable iff d·index < 1 and d·b·dt < 2
  /// (eigenvalues of the one-step map: det = 1 − d b dt, trace = 2 − d k dt² − d b dt).
  double euler_index = 0.0;
  /// Walking: max over touchdowns of |ζ0 − ζ0_analytic| / |ζ0_analytic| (−1: none).
  double zeta0_vs_analytic = -1.0;
  /// Walking: max over common touchdowns of |ζ0 − ζ0(finest)| / |ζ0(finest)| (−1: none).
  double zeta0_vs_finest = -1.0;
  /// DSP: largest |task-space tracking error| (m or rad) and the force check RMS (N).
  double max_tracking_error = -1.0, force_rms_N = -1.0;
  /// DSP: |max tracking error − that of the finest timestep| (−1: none).
  double tracking_vs_finest = -1.0;
};

struct FrontierReport {
  std::vector<double> timesteps_ms;
  std::vector<FrontierPoint> points;
  double wall_s = 0.0;
  nlohmann::json toJson() const;
  std::string text() const;  ///< the table of the main job
};

/// The default cases: law (40) on the rigid, soft and Hunt-Crossley grounds,
/// the DSP sliding-mode controller; for survival the 20 mm stair up and
/// down, law (40) with a 10 % torso-mass belief error, the DSP mismatch case.
std::vector<FrontierCase> defaultFrontierCases();
/// 0.1, 0.25, 0.5, 1 and 2 ms (the first is the reference for "vs finest").
std::vector<double> defaultFrontierTimesteps();

/// Runs every case at every timestep on `jobs` threads (walks limited to
/// `max_steps` touchdowns, 0 = the scenario's own limit). Throws on bad input.
FrontierReport runTimestepFrontier(const std::vector<FrontierCase>& cases, const std::vector<double>& timesteps_s,
                                   int jobs, int max_steps);

}  // namespace fivelink::harness
