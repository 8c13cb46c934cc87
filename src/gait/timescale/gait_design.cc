#include "gait/timescale/gait_design.h"

#include <filesystem>

#include <fmt/format.h>

#include "gait/timescale/gait_report.h"
#include "gait/gait_robot.h"
#include "gait/inverse_kinematics.h"
#include "model/five_link_model.h"
#include "model/robot_file.h"

namespace fivelink::gait {

GaitDesign designGait(const std::string& robot_name_or_path, const OptimizeOptions& o) {
  const model::RobotDescription robot = model::loadRobot(robot_name_or_path);
  const model::FiveLinkModel m(robot.params);
  GaitDesign d;
  d.solver = optimizeGait(m, o);
  AnalysisOptions ao;
  ao.mu = o.mu;
  d.analysis = analyzeGait(m, d.solver.trajectory, ao);
  const GaitAnalysis& a = d.analysis;

  GaitFile& g = d.file;
  g.robot = gaitRobotOf(robot);
  g.stance = model::Leg::kLeft;
  g.step_length = o.postures.step_length;
  g.mu = o.mu;
  g.trajectory = d.solver.trajectory;
  g.sdot0 = a.sdot0;
  g.record["predicted"] = analysisJson(a, o.mu);
  const GaitTargets& t = d.solver.targets;
  auto posture = [](double s, const PostureTarget& p) {
    return nlohmann::json{{"s", s},
                          {"hip", {p.hip.x(), p.hip.y()}},
                          {"swing_heel", {p.swing_heel.x(), p.swing_heel.y()}},
                          {"torso", p.torso}};
  };
  const std::string file = std::filesystem::path(o.postures.source).filename().string();
  // Only the Table 2 file holds seed 002's rows; another posture file is named as itself.
  const std::string fixed_by =
      file == "table2_postures.toml"
          ? fmt::format("fixed by {} (seed 002 Table 2 rows s = 1/2, s = 1, docs/conventions.md)", file)
          : fmt::format("fixed by {} (its rows s = 1/2 and s = 1)", file);
  g.record["targets"] = {{"source", o.free_postures
                                        ? fmt::format("free within the [free] bounds of {}", file)
                                        : fixed_by},
                         {"mid", posture(0.5, t.mid)},
                         {"end", posture(1.0, t.end)}};
  if (o.free_postures) {
    nlohmann::json b;
    for (int i = 0; i < kPostureCoords; ++i)
      b[postureBoundKey(static_cast<PostureCoord>(i))] = {o.postures.bounds[i].lo,
                                                         o.postures.bounds[i].hi};
    g.record["targets"]["bounds"] = b;
  }
  nlohmann::json x = nlohmann::json::array();
  for (int i = 0; i < d.solver.x.size(); ++i) x.push_back(d.solver.x(i));
  g.record["solver"] = {
      {"algorithm", "NLopt LD_SLSQP, forward-difference gradients"},
      {"objective", o.literal_work ? "eq. 32 literal: integral |q'^T tau_gen| ds"
                                   : "eq. 32 per actuator: integral sum_j |omega'_j u_j| ds"},
      {"status", d.solver.status},
      {"iterations", d.solver.iterations},
      {"seconds", d.solver.seconds},
      {"objective_value", d.solver.objective},
      {"max_scaled_violation", d.solver.max_violation},
      {"decision_vector", x},
      {"decision_vector_note", o.free_postures
                                   ? "(q'(1) [5], lambda, q'(1/2) [5], postures [8]); q'(0) = lambda E Delta q'(1)"
                                   : "(q'(1) [5], lambda, q'(1/2) [5]); q'(0) = lambda E Delta q'(1)"},
      {"active_constraints", d.solver.active},
      {"options",
       {{"free_postures", o.free_postures},
        {"mu_margin", o.mu_margin},
        {"min_normal_force_frac", o.min_normal_force_frac},
        {"max_delta_zeta_sq", o.max_delta_zeta_sq},
        {"domain_factors", {o.domain_lo_factor, o.domain_hi_factor}},
        {"min_forward", o.min_forward},
        {"min_knee", o.min_knee},
        {"clearance", o.clearance},
        {"max_torso", o.max_torso},
        {"panels", o.panels}}}};
  g.record["notes"] = {
      {"zeta_sign",
       "zeta = B_perp D thetadot with B_perp = [1 1 1 1 1] on absolute angles is the angular "
       "momentum about the stance foot, positive for forward (clockwise, x forward / y up) "
       "rotation (model::ChainModel::zeta). The seed's zeta = B_perp M qdot has the opposite "
       "sign: its cyclic zeta0 = -8.01 is to be compared with zeta0_star_seed_sign. zeta^2, "
       "phi2, Delta_zeta, eta and the Poincare map are the same in both conventions."},
      {"sdot0", "sdot0 = zeta0* / (B_perp D(q(0)) q'(0)) on the periodic orbit eta*"},
      {"knees", "knee flexion theta1-theta2 (stance) and theta5-theta4 (swing) in (0, pi): "
                "the seed's 0 < q2 < pi, -pi < q4 < 0 in its relative angles"}};
  return d;
}

}  // namespace fivelink::gait
