// Google Benchmark of the analytic model (fixed-size Eigen, no allocation):
// D(θ) (seed 000 A1), C(θ,θ̇)θ̇ (A2), G(θ) (A3), forward dynamics, the floating
// mass matrix M(q) and bias h(q,q̇) (seed 002 §7), and the rigid impact map
// with relabelling (seed 002 §2.2, eqs. 4–6). Arg 0 = muwu2004, 1 = dehghani.
#include <benchmark/benchmark.h>

#include "model/five_link_model.h"
#include "model/impact.h"

namespace {

using namespace fivelink::model;

const char* kParams[] = {"muwu2004", "dehghani"};

const FiveLinkModel& modelOf(const benchmark::State& state) {
  static const FiveLinkModel muwu(namedParams("muwu2004"));
  static const FiveLinkModel dehghani(namedParams("dehghani"));
  return state.range(0) == 0 ? muwu : dehghani;
}

/// A walking-like state: stance leg leaning forward, swing leg behind, rates
/// of a mid-stride (rad, rad/s).
FloatingState walkingState() {
  FloatingState s;
  s.theta << 0.2, 0.25, 0.05, 3.3, 3.1;
  s.dtheta << -0.8, -0.6, 0.1, 1.2, 1.5;
  return s;
}

void BM_MassMatrixD(benchmark::State& state) {
  const ChainModel& chain = modelOf(state).chain(Leg::kLeft);
  Vec5 theta = walkingState().theta;
  for (auto _ : state) {
    Mat5 D = chain.massMatrix(theta);
    benchmark::DoNotOptimize(D);
    theta(0) += 1e-9;  // defeat hoisting
  }
  state.SetLabel(kParams[state.range(0)]);
}

void BM_CoriolisC(benchmark::State& state) {
  const ChainModel& chain = modelOf(state).chain(Leg::kLeft);
  const FloatingState s = walkingState();
  Vec5 theta = s.theta;
  for (auto _ : state) {
    Vec5 c = chain.coriolis(theta, s.dtheta);
    benchmark::DoNotOptimize(c);
    theta(0) += 1e-9;
  }
  state.SetLabel(kParams[state.range(0)]);
}

void BM_GravityG(benchmark::State& state) {
  const ChainModel& chain = modelOf(state).chain(Leg::kLeft);
  Vec5 theta = walkingState().theta;
  for (auto _ : state) {
    Vec5 g = chain.gravityVector(theta);
    benchmark::DoNotOptimize(g);
    theta(0) += 1e-9;
  }
  state.SetLabel(kParams[state.range(0)]);
}

void BM_ForwardDynamics(benchmark::State& state) {
  const ChainModel& chain = modelOf(state).chain(Leg::kLeft);
  const FloatingState s = walkingState();
  Vec5 theta = s.theta;
  const Vec5 tau = Vec5::Constant(1.0);
  for (auto _ : state) {
    Vec5 a = chain.forwardDynamics(theta, s.dtheta, tau);
    benchmark::DoNotOptimize(a);
    theta(0) += 1e-9;
  }
  state.SetLabel(kParams[state.range(0)]);
}

void BM_FloatingMandH(benchmark::State& state) {
  const FloatingModel& fm = modelOf(state).floating(Leg::kLeft);
  const FloatingState s = walkingState();
  Vec5 theta = s.theta;
  for (auto _ : state) {
    Mat7 M = fm.massMatrix(theta);
    Vec7 h = fm.bias(theta, s.dtheta);
    benchmark::DoNotOptimize(M);
    benchmark::DoNotOptimize(h);
    theta(0) += 1e-9;
  }
  state.SetLabel(kParams[state.range(0)]);
}

void BM_RigidImpact(benchmark::State& state) {
  const FiveLinkModel& m = modelOf(state);
  FloatingState pre = walkingState();
  for (auto _ : state) {
    ImpactResult r = rigidImpact(pre, m);
    benchmark::DoNotOptimize(r);
    pre.theta(0) += 1e-9;
  }
  state.SetLabel(kParams[state.range(0)]);
}

BENCHMARK(BM_MassMatrixD)->Arg(0)->Arg(1);
BENCHMARK(BM_CoriolisC)->Arg(0)->Arg(1);
BENCHMARK(BM_GravityG)->Arg(0)->Arg(1);
BENCHMARK(BM_ForwardDynamics)->Arg(0)->Arg(1);
BENCHMARK(BM_FloatingMandH)->Arg(0)->Arg(1);
BENCHMARK(BM_RigidImpact)->Arg(0)->Arg(1);

}  // namespace
