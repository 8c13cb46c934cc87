#include "gait/optim/slsqp_solve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <nlopt.hpp>

namespace fivelink::gait {
namespace {

using VecX = Eigen::VectorXd;
using Evaluate = std::function<SlsqpValues(const VecX&)>;

/// Caches value and forward-difference gradient of every function at one x.
class Evaluator {
 public:
  Evaluator(const Evaluate& f, int n) : f_(f), n_(n) {}
  int calls = 0;

  const SlsqpValues& at(const double* x, bool need_grad) {
    const VecX v = Eigen::Map<const VecX>(x, n_);
    if (!(has_ && v == x_)) {
      e_ = f_(v);
      x_ = v;
      has_ = true;
      has_grad_ = false;
      ++calls;
    }
    if (need_grad && !has_grad_) {
      const int m = static_cast<int>(e_.values.size());
      grad_.assign(static_cast<size_t>(m) * n_, 0.0);
      for (int j = 0; j < n_; ++j) {
        VecX xp = v;
        const double h = 1e-7 * std::max(1.0, std::abs(v(j)));
        xp(j) += h;
        const SlsqpValues ep = f_(xp);
        for (int i = 0; i < m; ++i) grad_[i * n_ + j] = (ep.values[i] - e_.values[i]) / h;
      }
      has_grad_ = true;
    }
    return e_;
  }
  const double* grad(int i) const { return &grad_[static_cast<size_t>(i) * n_]; }

 private:
  const Evaluate& f_;
  int n_;
  VecX x_;
  bool has_ = false, has_grad_ = false;
  SlsqpValues e_;
  std::vector<double> grad_;
};

struct Context {
  Evaluator* ev;
  int offset;  // index of the first value of this block in SlsqpValues::values
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  const SlsqpValues& e = c->ev->at(x, grad != nullptr);
  if (grad) std::copy_n(c->ev->grad(0), n, grad);
  return e.values[0];
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  const SlsqpValues& e = c->ev->at(x, grad != nullptr);
  for (unsigned i = 0; i < m; ++i) {
    result[i] = e.values[c->offset + i];
    if (grad) std::copy_n(c->ev->grad(c->offset + i), n, grad + i * n);
  }
}

std::string resultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "SUCCESS";
    case nlopt::STOPVAL_REACHED: return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "MAXTIME_REACHED";
    case nlopt::ROUNDOFF_LIMITED: return "ROUNDOFF_LIMITED";
    default: return fmt::format("NLOPT_RESULT_{}", static_cast<int>(r));
  }
}

}  // namespace

SlsqpOutcome solveSlsqp(const Evaluate& evaluate, const VecX& x0, const SlsqpSettings& s) {
  const int n = static_cast<int>(x0.size());
  Evaluator ev(evaluate, n);
  const SlsqpValues e0 = evaluate(x0);
  nlopt::opt solver(nlopt::LD_SLSQP, n);
  solver.set_lower_bounds(s.lower);
  solver.set_upper_bounds(s.upper);
  Context c_obj{&ev, 0}, c_ineq{&ev, 1}, c_eq{&ev, 1 + e0.n_ineq};
  solver.set_min_objective(objective, &c_obj);
  solver.add_inequality_mconstraint(constraints, &c_ineq, std::vector<double>(e0.n_ineq, s.constraint_tol));
  solver.add_equality_mconstraint(constraints, &c_eq, std::vector<double>(e0.n_eq, s.constraint_tol));
  solver.set_xtol_rel(s.xtol_rel);
  solver.set_ftol_rel(s.ftol_rel);
  solver.set_maxeval(s.max_evals);
  std::vector<double> x(x0.data(), x0.data() + n);
  double fval = 0.0;
  nlopt::result r;
  try {
    r = solver.optimize(x, fval);
  } catch (const nlopt::roundoff_limited&) {
    r = nlopt::ROUNDOFF_LIMITED;
  } catch (const std::runtime_error& err) {
    throw std::runtime_error(fmt::format("{}: NLopt failed: {}", s.who, err.what()));
  }
  SlsqpOutcome out;
  out.x = Eigen::Map<const VecX>(x.data(), n);
  out.status = resultName(r);
  out.evaluations = ev.calls;
  return out;
}

double maxViolation(const SlsqpValues& v) {
  double worst = 0.0;
  for (int i = 1; i <= v.n_ineq; ++i) worst = std::max(worst, v.values[i]);
  for (int i = 0; i < v.n_eq; ++i) worst = std::max(worst, std::abs(v.values[1 + v.n_ineq + i]));
  return worst;
}

}  // namespace fivelink::gait
