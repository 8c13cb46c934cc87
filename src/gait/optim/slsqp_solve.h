#pragma once
/// The one NLopt set-up of the gait optimisers (optimize.h, hzd_design.h):
/// LD_SLSQP on a function that returns the objective and every constraint at
/// once, with forward-difference gradients (step 1e-7 · max(1, |x_j|)) and
/// the value and gradient of the last x cached, so that NLopt's separate
/// objective and constraint calls at one x cost one evaluation.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace fivelink::gait {

/// Everything at one decision vector: values[0] the objective, then n_ineq
/// inequalities (feasible when <= 0), then n_eq equalities (= 0).
struct SlsqpValues {
  std::vector<double> values;
  int n_ineq = 0, n_eq = 0;
};

struct SlsqpSettings {
  std::vector<double> lower, upper;  ///< bounds of x, one per entry
  double xtol_rel = 1e-8;
  double ftol_rel = 1e-10;
  int max_evals = 1000;
  double constraint_tol = 1e-9;  ///< per constraint
  std::string who;               ///< starts an NLopt failure message, e.g. "gait optimize"
};

struct SlsqpOutcome {
  Eigen::VectorXd x;   ///< the last iterate
  std::string status;  ///< NLopt's result, e.g. "XTOL_REACHED", "ROUNDOFF_LIMITED"
  int evaluations = 0; ///< evaluations at distinct x (finite-difference ones not counted)
};

/// Runs SLSQP from x0. The numbers of inequalities and equalities are those of
/// evaluate(x0). Throws std::runtime_error "WHO: NLopt failed: ..." when
/// NLopt fails (a roundoff-limited stop is a status, not a failure).
SlsqpOutcome solveSlsqp(const std::function<SlsqpValues(const Eigen::VectorXd&)>& evaluate,
                        const Eigen::VectorXd& x0, const SlsqpSettings& settings);

/// The largest violation of v: max(0, inequalities, |equalities|).
double maxViolation(const SlsqpValues& v);

}  // namespace fivelink::gait
