// How a run ends, seen from outside: a Session is "running" from its
// construction until its end; a walking stance foot that lifts off ends the
// run with its own fall category and reason (harness/metrics/stop_rules.h),
// before the controller's torques blow up; a controller that starts from its
// own state refuses a given initial.theta / initial.dtheta, and
// scenario.resolved.toml records only the start keys the run used.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "disturbance/disturbance_fixture.h"
#include "harness/harness_fixture.h"
#include "harness/run/session.h"

namespace fivelink::harness::test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

TEST(RunEndings, SessionStatusIsRunningUntilTheRunEnds) {
  const Scenario stand = loadWithOverrides(sourcePath("bench/scenarios/dehghani_stand.toml"), "stop.duration = 0.01");
  Session s(stand, false, false);
  EXPECT_EQ(s.status(), RunStatus::kRunning) << "before the first step";
  EXPECT_STREQ(toString(s.status()), "running");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.status(), RunStatus::kRunning) << "during the run";
  while (s.step()) {
  }
  EXPECT_EQ(s.status(), RunStatus::kCompleted) << "after the run";
  EXPECT_EQ(s.summary().status, RunStatus::kCompleted);

  const Scenario collapse = loadScenario(sourcePath("scenarios/baseline_dehghani_collapse.toml"));
  Session c(collapse, false, false);
  EXPECT_EQ(c.status(), RunStatus::kRunning);
  while (c.step()) EXPECT_EQ(c.status(), RunStatus::kRunning);
  EXPECT_EQ(c.status(), RunStatus::kFell);
}

// Starting on the gait's manifold is the HZD controller's design: a given
// initial.theta is refused with one line naming the file, the key and what
// to use instead; so are law (40) (same start on its gait) and dsp.
TEST(RunEndings, ControllersStartingOnTheirOwnStateRefuseInitialTheta) {
  const std::string theta = "initial.theta = [0.1, 0.1, 0.0, 3.0, 3.0]";
  for (const char* file : {"scenarios/rabbit_hzd.toml", "scenarios/dehghani_nominal.toml",
                           "scenarios/muwu_dsp_nominal.toml"}) {
    const Scenario s = loadWithOverrides(sourcePath(file), theta);
    const std::string msg = scenarioErrorOf([&] { Session session(s, false, false); });
    EXPECT_THAT(msg, AllOf(HasSubstr(sourcePath(file)), HasSubstr("key 'initial.theta'"), HasSubstr("starts"),
                           HasSubstr("remove the key")))
        << file;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  const Scenario d = loadWithOverrides(sourcePath("scenarios/rabbit_hzd.toml"), "initial.dtheta = [1, 0, 0, 0, 0]");
  EXPECT_THAT(scenarioErrorOf([&] { Session session(d, false, false); }),
              AllOf(HasSubstr("key 'initial.dtheta'"), HasSubstr("controller.type = \"hzd\""),
                    HasSubstr("initial.zeta_scale")));
}

/// A backward push of 400 N on the torso for 0.1 s, 30 % into the step after
/// touchdown 3, on the HZD walk of RABBIT (rigid ground): the stance foot
/// unloads at once and the robot tips back about it.
constexpr const char* kBackwardPush =
    "[[disturbance]]\nkind = \"push\"\nname = \"back\"\nmagnitude = 400.0\ndirection_deg = 180.0\n"
    "duration = 0.1\nbody = \"torso\"\nafter_touchdown = 3\nphase = 0.3\n";
constexpr const char* kRabbitHzd = "scenarios/rabbit_hzd.toml";

struct TorquePeaks {
  double before_push = 0.0;  ///< N·m, largest |τ| of any joint before the push starts
  double whole_run = 0.0;    ///< N·m, largest |τ| of any joint until the run ended
};

/// The session stepped to its end; the torque peaks from its per-step trace.
TorquePeaks runToEnd(Session& s, double push_start) {
  while (s.step()) {
  }
  const TraceRecorder& tr = *s.trace();
  const size_t n = tr.columns().size();
  TorquePeaks p;
  for (size_t row = 0; row * n < tr.data().size(); ++row) {
    const double t = tr.data()[row * n];
    for (size_t c = 0; c < n; ++c) {
      if (tr.columns()[c].name.rfind("tau_", 0) != 0) continue;
      const double tau = std::abs(tr.data()[row * n + c]);
      p.whole_run = std::max(p.whole_run, tau);
      if (t < push_start) p.before_push = std::max(p.before_push, tau);
    }
  }
  return p;
}

// The lift-off ends the run with its own category and a reason naming the
// foot, the time and the force, while the law's torques are still those of a
// walk; without the rule the same run goes on until the law's torques blow
// up (MN·m) and it ends hip_low or diverged, naming no lift-off.
TEST(RunEndings, StanceLiftOffEndsTheRunBeforeTheTorquesBlowUp) {
  const Scenario with_rule = nominalWith(kBackwardPush, "record.trace_every = 1", kRabbitHzd);
  Session s(with_rule, true, false);
  // the push starts 30 % into the step after touchdown 3: not before touchdown 3
  while (s.touchdowns() < 3 && s.step()) {
  }
  ASSERT_EQ(s.touchdowns(), 3);
  const double push_start = s.plant().time();
  const TorquePeaks p = runToEnd(s, push_start);
  const RunSummary r = s.summary();
  ASSERT_EQ(r.status, RunStatus::kFell) << r.fall_detail;
  EXPECT_EQ(r.fall_category, FallCategory::kStanceLiftOff);
  EXPECT_STREQ(toString(r.fall_category), "stance_lift_off");
  EXPECT_THAT(r.fall_detail, AllOf(HasSubstr("the stance foot (right) lifted off"), HasSubstr("normal force"),
                                   HasSubstr(" N, below stop.lift_off_force = 0.05 of the weight"),
                                   HasSubstr("longer than stop.lift_off_time = 0.02 s")));
  EXPECT_EQ(r.fall_detail.rfind(fmt::format("t = {:.3f} s: ", r.duration_s), 0), 0u) << r.fall_detail;
  EXPECT_GT(r.duration_s, push_start);
  // No torque beyond twice the walk's own peak (100 N·m before the push) was applied.
  EXPECT_GT(p.before_push, 50.0);
  EXPECT_LT(p.whole_run, 2.0 * p.before_push) << "before push " << p.before_push;

  const Scenario without_rule = nominalWith(
      kBackwardPush, "record.trace_every = 1\nstop.lift_off_force = 0.0\nstop.lift_off_height = 1.0", kRabbitHzd);
  Session off(without_rule, true, false);
  const TorquePeaks q = runToEnd(off, push_start);
  const RunSummary ro = off.summary();
  EXPECT_NE(ro.status, RunStatus::kCompleted);
  EXPECT_NE(ro.fall_category, FallCategory::kStanceLiftOff);
  EXPECT_GT(ro.duration_s, r.duration_s);
  EXPECT_GT(q.whole_run, 100.0 * p.before_push) << "the law blows up once the foot is off";
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// scenario.resolved.toml holds initial.theta / initial.dtheta only where the
// run started there (the passive collapse sets them), not for a controller
// that starts on its gait (hzd); each file reruns as written.
TEST(RunEndings, ResolvedScenarioRecordsOnlyTheStartItUsed) {
  for (const auto& [file, used] : {std::pair<const char*, bool>{"scenarios/rabbit_hzd.toml", false},
                                   {"scenarios/baseline_dehghani_collapse.toml", true}}) {
    const Scenario s = loadWithOverrides(sourcePath(file), "stop.duration = 0.01");
    RunOptions o;
    o.quiet = true;
    o.plots = false;
    o.out_dir = scratchDir(std::string("resolved_") + (used ? "passive" : "hzd")).string();
    const RunResult r = runScenario(s, o);
    ASSERT_EQ(r.status, RunStatus::kCompleted) << file;
    const fs::path resolved = fs::path(o.out_dir) / "scenario.resolved.toml";
    const toml::table t = readToml(resolved.string());
    EXPECT_EQ(t["initial"]["theta"].is_array(), used) << file;
    EXPECT_EQ(t["initial"]["dtheta"].is_array(), used) << file;
    EXPECT_TRUE(t["initial"]["stance"].is_string()) << file;
    const RunResult again = runQuiet(loadScenario(resolved.string()));
    EXPECT_EQ(again.status, RunStatus::kCompleted) << readText(resolved);
  }
}

}  // namespace
}  // namespace fivelink::harness::test
