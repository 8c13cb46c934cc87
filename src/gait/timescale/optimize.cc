#include "gait/timescale/optimize.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "gait/optim/slsqp_solve.h"
#include "model/impact.h"

namespace fivelink::gait {
namespace {

using VecX = Eigen::VectorXd;
using Posture8 = Eigen::Matrix<double, kPostureCoords, 1>;
constexpr int kVel = 11;  // velocity part of the decision vector

/// Data of one optimisation: knots and the impact matrix at q(1) (fixed
/// postures: once; free postures: per decision vector, postureKnots()).
struct Problem {
  const model::FiveLinkModel* model;
  OptimizeOptions opt;
  Vec5 q0, qm, q1;
  model::Mat5 impact;  ///< E Δ(q(1)): θ̇⁺ = impact · θ̇⁻ (relabelled chain)
  double mg;
  int n = kVel;        ///< decision-vector length
};

TimeScaleTrajectory makeTrajectory(const Problem& p, const VecX& x) {
  const Vec5 dq1 = x.head<5>();
  const Vec5 dq0 = x(5) * (p.impact * dq1);
  const Vec5 dqm = x.segment<5>(6);
  return TimeScaleTrajectory::fromKnots(p.q0, p.qm, p.q1, dq0, dqm, dq1);
}

model::Mat5 impactMatrix(const model::FiveLinkModel& model, const Vec5& q1) {
  model::Mat5 W;
  for (int i = 0; i < 5; ++i) {
    model::FloatingState pre;
    pre.stance = model::Leg::kLeft;
    pre.theta = q1;
    pre.dtheta = Vec5::Unit(i);
    W.col(i) = model::rigidImpact(pre, model).post.dtheta;
  }
  return W;
}

/// Objective and all constraints at x: values[0] = objective, then the
/// inequality constraints (≤ 0), then the equalities (= 0). Scaled to O(1).
using Evaluation = SlsqpValues;

/// Knots and impact matrix of the postures `t` (IK, relabelling q(0) = E q(1) + d).
void postureKnots(Problem& p, const GaitTargets& t) {
  const model::ChainModel& chain = p.model->chain(model::Leg::kLeft);
  p.q1 = solvePosture(chain, t.end);
  p.qm = solvePosture(chain, t.mid);
  p.q0 = model::relabelMatrix() * p.q1 + model::relabelOffset();
  p.impact = impactMatrix(*p.model, p.q1);
}

/// Groups of the inequality constraints, for naming the active ones.
enum class Group : unsigned char {
  kDeltaZeta, kOrbit, kZetaMargin, kFriction, kNormalForce, kForward, kKnee, kTorso,
  kClearance, kHeelPeak
};
const char* groupName(Group g) {
  switch (g) {
    case Group::kDeltaZeta: return "delta_zeta_sq <= max_delta_zeta_sq (22)";
    case Group::kOrbit: return "periodic orbit phi2(1) < 0 (21)";
    case Group::kZetaMargin: return "zeta^2 margin at domain_lo_factor*eta* (19)";
    case Group::kFriction: return "friction |Ft| <= (mu - margin) Fn over the eta range (30)";
    case Group::kNormalForce: return "normal force Fn >= min_normal_force_frac*mg (30)";
    case Group::kForward: return "forward motion B_perp D q' >= min_forward (14)";
    case Group::kKnee: return "knee flexion limits";
    case Group::kTorso: return "torso |theta3| <= max_torso";
    case Group::kClearance: return "swing-foot clearance";
    case Group::kHeelPeak: return "swing heel highest at s = 1/2";
  }
  return "?";
}

Evaluation evaluate(const Problem& base, const VecX& x, std::vector<Group>* groups = nullptr) {
  Problem free_p;
  if (base.opt.free_postures) {
    free_p = base;
    postureKnots(free_p, base.opt.postures.targetsAt(x.tail<kPostureCoords>()));
  }
  const Problem& p = base.opt.free_postures ? free_p : base;
  const OptimizeOptions& o = p.opt;
  const TimeScaleTrajectory traj = makeTrajectory(p, x);
  AnalysisOptions ao;
  ao.panels = o.panels;
  ao.mu = o.mu;
  GaitAnalysis a = analyzeGait(*p.model, traj, ao);
  const bool orbit = std::isfinite(a.eta_star) && a.stable;
  if (!orbit) {
    ao.eta = 50.0;  // nominal η (kg·m²/s)² while no stable orbit exists
    a = analyzeGait(*p.model, traj, ao);
  }
  const double eta = orbit ? a.eta_star : ao.eta;
  Evaluation e;
  auto& v = e.values;
  Group g = Group::kDeltaZeta;
  auto push = [&](double value) {
    v.push_back(value);
    if (groups) groups->push_back(g);
  };
  v.push_back((o.literal_work ? a.work : a.actuator_work) / 100.0);
  // Stability (22) and the orbit's existence.
  push(a.delta_zeta_sq - o.max_delta_zeta_sq);
  g = Group::kOrbit;
  push((a.phi2_1 + 1.0) / 10.0);
  // ζ² margin of (19)/(31) at the low end of the required η range.
  g = Group::kZetaMargin;
  push((a.phi2_max - o.domain_lo_factor * a.delta_zeta_sq * eta + 1.0) / 10.0);
  const double mud = o.mu - o.mu_margin;
  const int n = o.panels;
  const double y_mid = a.samples[n / 2].geo.swing_foot.y();
  for (int k = 0; k <= n; ++k) {
    const GaitSample& smp = a.samples[k];
    const double s = static_cast<double>(k) / n;
    for (double f : {o.domain_lo_factor, o.domain_hi_factor}) {
      const Vec2 F = smp.force_eta0 + f * eta * smp.force_eta1;
      g = Group::kFriction;
      push((F.x() - mud * F.y()) / p.mg);
      push((-F.x() - mud * F.y()) / p.mg);
      g = Group::kNormalForce;
      push((o.min_normal_force_frac * p.mg - F.y()) / p.mg);
    }
    g = Group::kForward;
    push(o.min_forward - smp.geo.bdq);
    const Vec5& q = smp.geo.traj.q;
    g = Group::kKnee;
    for (double flex : {q(0) - q(1), q(4) - q(3)}) {
      push((o.min_knee - flex) / 0.1);
      push((flex - (std::numbers::pi - o.min_knee)) / 0.1);
    }
    g = Group::kTorso;
    push((q(2) - o.max_torso) / 0.1);
    push((-q(2) - o.max_torso) / 0.1);
    if (k > 0 && k < n) {
      const double y = smp.geo.swing_foot.y();
      g = Group::kClearance;
      push((o.clearance * 4.0 * s * (1.0 - s) - y) / 0.01);
      g = Group::kHeelPeak;
      push((y - y_mid - 0.002) / 0.01);  // peak at s = 1/2
    }
  }
  e.n_ineq = static_cast<int>(v.size()) - 1;
  // Peak of the swing heel at s = 1/2: vertical heel velocity zero there.
  const Vec5 dqm = x.segment<5>(6);
  v.push_back((p.model->chain(model::Leg::kLeft).swingFootJacobian(p.qm).row(1) * dqm)(0));
  e.n_eq = 1;
  return e;
}

Problem makeProblem(const model::FiveLinkModel& model, const OptimizeOptions& options) {
  Problem p;
  p.model = &model;
  p.opt = options;
  p.n = decisionSize(options.free_postures);
  const model::ChainModel& chain = model.chain(model::Leg::kLeft);
  if (options.free_postures) options.postures.checkReach(chain);
  postureKnots(p, options.postures.targets);
  p.mg = chain.totalMass() * chain.params().gravity;
  return p;
}

}  // namespace

int decisionSize(bool free_postures) { return free_postures ? kVel + kPostureCoords : kVel; }

void OptimizeOptions::validate() const {
  if (!postures.loaded())
    throw std::invalid_argument("gait optimize: no postures (load a posture file, gait/posture_spec.h)");
  auto bad = [](const char* key, double v, const char* range) {
    throw std::invalid_argument(fmt::format("gait optimize: {} = {} is outside {}", key, v, range));
  };
  if (!(mu > 0.0 && mu <= 10.0)) bad("mu", mu, "(0, 10]");
  if (!(mu_margin >= 0.0 && mu_margin < mu)) bad("mu_margin", mu_margin, "[0, mu)");
  if (!(min_normal_force_frac >= 0.0 && min_normal_force_frac < 1.0))
    bad("min_normal_force_frac", min_normal_force_frac, "[0, 1)");
  if (!(max_delta_zeta_sq > 0.0 && max_delta_zeta_sq < 1.0))
    bad("max_delta_zeta_sq", max_delta_zeta_sq, "(0, 1)");
  if (!(domain_lo_factor > 0.0 && domain_lo_factor <= 1.0))
    bad("domain_lo_factor", domain_lo_factor, "(0, 1]");
  if (!(domain_hi_factor >= 1.0 && domain_hi_factor <= 100.0))
    bad("domain_hi_factor", domain_hi_factor, "[1, 100]");
  if (!(min_forward >= 0.0 && min_forward <= 100.0)) bad("min_forward", min_forward, "[0, 100]");
  if (!(min_knee >= 0.0 && min_knee < 1.5)) bad("min_knee", min_knee, "[0, 1.5)");
  if (!(clearance >= 0.0 && clearance <= 0.5)) bad("clearance", clearance, "[0, 0.5]");
  if (!(max_torso > 0.0 && max_torso <= 1.5)) bad("max_torso", max_torso, "(0, 1.5]");
  if (!(panels >= 8 && panels <= 2000 && panels % 2 == 0)) bad("panels", panels, "[8, 2000], even");
  if (!(max_evals >= 1 && max_evals <= 1000000)) bad("max_evals", max_evals, "[1, 1e6]");
}

TimeScaleTrajectory trajectoryFromDecision(const model::FiveLinkModel& model,
                                           const GaitTargets& targets, const VecX& x) {
  if (x.size() < kVel) throw std::invalid_argument("gait: decision vector needs 11 entries");
  Problem p;
  p.model = &model;
  postureKnots(p, targets);
  return makeTrajectory(p, x);
}

OptimizeResult optimizeGait(const model::FiveLinkModel& model, const OptimizeOptions& options) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const Problem p = makeProblem(model, options);
  const int n = p.n;

  // Initial guess: straight-line slopes, unit impact scale, the file's postures.
  VecX x0(n);
  const Vec5 chord = p.q1 - p.q0;
  x0.head<kVel>() << chord, 1.0, chord;
  if (options.free_postures) x0.tail<kPostureCoords>() = options.postures.coords();
  if (options.x0) {
    const VecX& w = *options.x0;
    if (w.size() == n) {
      x0 = w;
    } else if (options.free_postures && w.size() == kVel) {
      x0.head<kVel>() = w;
    } else {
      throw std::invalid_argument(fmt::format(
          "gait optimize: warm start has {} entries, expected {}", w.size(), n));
    }
  }

  std::vector<double> lb(n, -20.0), ub(n, 20.0);
  lb[5] = 0.05;
  ub[5] = 20.0;
  if (options.free_postures) {
    for (int i = 0; i < kPostureCoords; ++i) {
      lb[kVel + i] = options.postures.bounds[i].lo;
      ub[kVel + i] = options.postures.bounds[i].hi;
      x0(kVel + i) = std::clamp(x0(kVel + i), lb[kVel + i], ub[kVel + i]);
    }
  }
  SlsqpSettings settings;
  settings.lower = lb;
  settings.upper = ub;
  settings.xtol_rel = options.xtol_rel;
  settings.max_evals = options.max_evals;
  settings.who = "gait optimize";
  const SlsqpOutcome r = solveSlsqp([&p](const VecX& x) { return evaluate(p, x); }, x0, settings);

  OptimizeResult out;
  out.x = r.x;
  Problem at = p;
  out.targets = options.postures.targets;
  if (options.free_postures) {
    out.targets = options.postures.targetsAt(out.x.tail<kPostureCoords>());
    postureKnots(at, out.targets);
  }
  out.trajectory = makeTrajectory(at, out.x);
  std::vector<Group> groups;
  const Evaluation ef = evaluate(p, out.x, &groups);
  out.objective = ef.values[0] * 100.0;
  out.max_violation = maxViolation(ef);
  // Active constraints: within 1e-3 of the bound (values are scaled to O(1)).
  std::vector<bool> seen(static_cast<int>(Group::kHeelPeak) + 1, false);
  for (int i = 1; i <= ef.n_ineq; ++i) {
    const Group g = groups[i - 1];
    if (ef.values[i] > -1e-3 && !seen[static_cast<int>(g)]) {
      seen[static_cast<int>(g)] = true;
      out.active.push_back(groupName(g));
    }
  }
  if (options.free_postures) {
    for (int i = 0; i < kPostureCoords; ++i) {
      const auto& b = options.postures.bounds[i];
      const double v = out.x(kVel + i), tol = 1e-6 * std::max(1.0, b.hi - b.lo);
      if (b.hi > b.lo && v <= b.lo + tol) out.active.push_back(fmt::format("{} at lo = {}", postureBoundKey(static_cast<PostureCoord>(i)), b.lo));
      if (b.hi > b.lo && v >= b.hi - tol) out.active.push_back(fmt::format("{} at hi = {}", postureBoundKey(static_cast<PostureCoord>(i)), b.hi));
    }
  }
  out.status = r.status;
  out.iterations = r.evaluations;
  AnalysisOptions ao;
  ao.panels = options.panels;
  ao.mu = options.mu;
  out.sdot0 = analyzeGait(model, out.trajectory, ao).sdot0;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace fivelink::gait
