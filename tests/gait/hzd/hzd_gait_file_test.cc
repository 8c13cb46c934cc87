// HZD gait format: Bézier outputs against finite differences, the file
// reader's errors, the writer's round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "gait/hzd/bezier.h"
#include "gait/hzd/hzd_gait_file.h"
#include "hzd_fixture.h"

namespace fivelink::gait {
namespace {

using testing::fittedRabbit;

BezierCoeffs someCoeffs(int m) {
  BezierCoeffs a(4, m + 1);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k <= m; ++k) a(i, k) = std::sin(1.3 * i + 0.7 * k) + 0.1 * k;
  return a;
}

TEST(Bezier, EndValuesAndSlopesAreTheCoefficients) {
  for (int m : {3, 5, 6, 9}) {
    const BezierCoeffs a = someCoeffs(m);
    const BezierPoint p0 = evalBezier(a, 0.0), p1 = evalBezier(a, 1.0);
    EXPECT_LT((p0.h - a.col(0)).norm(), 1e-14);
    EXPECT_LT((p1.h - a.col(m)).norm(), 1e-14);
    EXPECT_LT((p0.dh - m * (a.col(1) - a.col(0))).norm(), 1e-13);
    EXPECT_LT((p1.dh - m * (a.col(m) - a.col(m - 1))).norm(), 1e-13);
  }
}

TEST(Bezier, DerivativesMatchCentralDifferences) {
  // Central differences with step 1e-5: truncation ~h² |h'''| ~ 1e-9, round-off
  // ~1e-16/h ~ 1e-11 (first) and 1e-16/h² ~ 1e-6 (second); hence 1e-7 and 1e-4.
  const double h = 1e-5;
  for (int m : {3, 6, 8}) {
    const BezierCoeffs a = someCoeffs(m);
    for (double s : {0.0, 0.13, 0.5, 0.77, 1.0, 1.05}) {
      const BezierPoint p = evalBezier(a, s), lo = evalBezier(a, s - h), hi = evalBezier(a, s + h);
      EXPECT_LT((p.dh - (hi.h - lo.h) / (2 * h)).cwiseAbs().maxCoeff(), 1e-7) << m << " " << s;
      EXPECT_LT((p.ddh - (hi.dh - lo.dh) / (2 * h)).cwiseAbs().maxCoeff(), 1e-7) << m << " " << s;
      EXPECT_LT((p.ddh - (hi.h - 2 * p.h + lo.h) / (h * h)).cwiseAbs().maxCoeff(), 1e-4) << m << " " << s;
    }
  }
}

TEST(Bezier, BernsteinBasisIsAPartitionOfUnity) {
  for (double s : {0.0, 0.3, 1.0}) {
    double sum = 0.0;
    for (int k = 0; k <= 7; ++k) sum += bernstein(7, k, s);
    EXPECT_NEAR(sum, 1.0, 1e-14);
  }
}

TEST(HzdGait, ManifoldHasZeroOutputAndItsDerivativesMatchFiniteDifferences) {
  const HzdGait& g = fittedRabbit().gait;
  const double h = 1e-6 * std::abs(g.thetaSpan());
  for (double s : {0.0, 0.25, 0.6, 1.0}) {
    const double th = g.thetaPlus() + s * g.thetaSpan();
    const TrajectoryPoint p = g.manifold(th);
    EXPECT_LT(g.output(p.q).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(g.phase(p.q), th, 1e-12);
    // λ = dq/dθ keeps ẏ = 0: the manifold is invariant to first order.
    EXPECT_LT(g.outputRate(p.q, p.dq).cwiseAbs().maxCoeff(), 1e-12);
    const TrajectoryPoint lo = g.manifold(th - h), hi = g.manifold(th + h);
    EXPECT_LT((p.dq - (hi.q - lo.q) / (2 * h)).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((p.ddq - (hi.dq - lo.dq) / (2 * h)).cwiseAbs().maxCoeff(), 1e-5);
  }
}

class HzdFile : public ::testing::Test {
 protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("hzd_file_test_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  HzdGaitFile sample() const {
    HzdGaitFile f;
    f.robot = fittedRabbit().source.robot;
    f.stance = model::Leg::kLeft;
    f.step_length = 0.31;
    f.mu = 0.6;
    f.gait = fittedRabbit().gait;
    f.record["predicted"] = {{"delta_sq_zero", 0.5}};
    return f;
  }
  std::string write(const nlohmann::json& j) const {
    const std::string p = (dir / "g.json").string();
    std::ofstream(p) << j.dump(2);
    return p;
  }
  std::string errorOf(const nlohmann::json& j) const {
    try {
      loadHzdGaitFile(write(j));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(HzdFile, RoundTripIsExactAndLeavesNoTemporary) {
  const std::string p = (dir / "out.json").string();
  saveHzdGaitFile(p, sample());
  EXPECT_FALSE(std::filesystem::exists(p + ".tmp"));
  const HzdGaitFile r = loadHzdGaitFile(p);
  const HzdGait& a = sample().gait;
  EXPECT_EQ(r.gait.alpha(), a.alpha());
  EXPECT_EQ(r.gait.H0(), a.H0());
  EXPECT_EQ(r.gait.c(), a.c());
  EXPECT_EQ(r.gait.h0(), a.h0());
  EXPECT_EQ(r.gait.thetaPlus(), a.thetaPlus());
  EXPECT_EQ(r.gait.thetaMinus(), a.thetaMinus());
  EXPECT_EQ(r.robot.hash, sample().robot.hash);
  EXPECT_EQ(std::filesystem::weakly_canonical(r.robot.file), std::filesystem::weakly_canonical(sample().robot.file));
  EXPECT_EQ(r.record["predicted"]["delta_sq_zero"], 0.5);
  EXPECT_EQ(r.mu, 0.6);
}

TEST_F(HzdFile, ErrorsNameTheFileTheKeyAndTheRange) {
  const nlohmann::json good = hzdGaitToJson(sample());
  ASSERT_EQ(errorOf(good), "");
  struct Case {
    const char* pointer;
    nlohmann::json value;
    const char* expect;
  } cases[] = {
      {"/bezier/degree", 2, "key 'bezier.degree': 2 must be an integer in [3, 20]"},
      {"/bezier/alpha/1/3", 11.0, "key 'bezier.alpha[1][3]': 11 is outside [-10, 10] rad"},
      {"/phase/c", {1, 2}, "key 'phase.c': must be an array of 5 numbers in [-10, 10]"},
      {"/phase/theta_minus", nullptr, "key 'phase.theta_minus': must be a number in [-10, 10] rad"},
      {"/outputs/H0/0", {0, 0, 0, 0, 0}, "key 'outputs.H0': hzd gait: [H0; c] is singular"},
      {"/mu", 0.0, "key 'mu': 0 is outside [0.01, 10]"},
      {"/method", "time_scale", "key 'method': must be \"hzd\""},
  };
  for (const Case& c : cases) {
    nlohmann::json j = good;
    j[nlohmann::json::json_pointer(c.pointer)] = c.value;
    const std::string e = errorOf(j);
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.pointer << ": " << e;
    EXPECT_NE(e.find("gait file "), std::string::npos) << e;
  }
  nlohmann::json j = good;
  j["phase"]["theta_minus"] = j["phase"]["theta_plus"];
  EXPECT_NE(errorOf(j).find("must differ from phase.theta_plus"), std::string::npos);
  j = good;
  j["bezier"].erase("alpha");
  EXPECT_NE(errorOf(j).find("key 'bezier.alpha': missing"), std::string::npos);
}

TEST_F(HzdFile, TheTimeScaleReaderRefusesAnHzdGait) {
  const std::string p = write(hzdGaitToJson(sample()));
  try {
    loadGaitFile(p);
    FAIL() << "an HZD gait was read as a time-scale gait";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("key 'method': \"hzd\" is not a time-scale gait"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fivelink::gait
