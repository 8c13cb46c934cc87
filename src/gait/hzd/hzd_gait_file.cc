#include "gait/hzd/hzd_gait_file.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace fivelink::gait {
namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what) {
  throw std::runtime_error(fmt::format("gait file {}: key '{}': {}", origin, key, what));
}

const nlohmann::json& member(const nlohmann::json& obj, const std::string& origin, const std::string& prefix,
                             const char* key, const char* what) {
  const std::string name = prefix.empty() ? key : prefix + "." + key;
  if (!obj.is_object() || !obj.contains(key)) fail(origin, name, fmt::format("missing ({})", what));
  return obj.at(key);
}

/// A number in [lo, hi].
double numberIn(const nlohmann::json& v, const std::string& origin, const std::string& key, double lo, double hi,
                const char* unit) {
  if (!v.is_number()) fail(origin, key, fmt::format("must be a number in [{}, {}] {}", lo, hi, unit));
  const double x = v.get<double>();
  if (!(std::isfinite(x) && x >= lo && x <= hi))
    fail(origin, key, fmt::format("{} is outside [{}, {}] {}", x, lo, hi, unit));
  return x;
}

/// An array of n numbers in [lo, hi].
template <class V>
void numbers(const nlohmann::json& v, const std::string& origin, const std::string& key, int n, double lo,
             double hi, const char* unit, V&& out) {
  if (!v.is_array() || static_cast<int>(v.size()) != n)
    fail(origin, key, fmt::format("must be an array of {} numbers in [{}, {}] {}", n, lo, hi, unit));
  for (int i = 0; i < n; ++i) out(i) = numberIn(v.at(i), origin, fmt::format("{}[{}]", key, i), lo, hi, unit);
}

}  // namespace

bool isHzdGaitDocument(const nlohmann::json& doc) {
  return doc.is_object() && doc.contains("method") && doc.at("method") == "hzd";
}

nlohmann::json readGaitDocument(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("gait file {}: cannot open", path));
  std::ostringstream text;
  text << in.rdbuf();
  return parseGaitJson(text.str(), path);
}

HzdGaitFile parseHzdGait(const nlohmann::json& doc, const std::string& origin) {
  if (!doc.is_object()) fail(origin, "<root>", "must be a JSON object");
  if (!doc.contains("format") || doc.at("format") != "fivelink-gait-v1")
    fail(origin, "format", "must be \"fivelink-gait-v1\"");
  if (!isHzdGaitDocument(doc)) fail(origin, "method", "must be \"hzd\" for an HZD gait");
  HzdGaitFile g;
  g.robot = parseGaitRobot(doc, origin);
  g.stance = parseStanceLeg(doc, origin);
  g.mu = numberIn(member(doc, origin, "", "mu", "number in [0.01, 10]"), origin, "mu", 0.01, 10.0, "");
  g.step_length = numberIn(member(doc, origin, "", "step_length", "number in [0.01, 2] m"), origin,
                           "step_length", 0.01, 2.0, "m");
  const auto& ph = member(doc, origin, "", "phase", "object {c0, c, theta_plus, theta_minus}");
  const double c0 = numberIn(member(ph, origin, "phase", "c0", "number in [-10, 10] rad"), origin, "phase.c0",
                             -10.0, 10.0, "rad");
  Vec5 c;
  numbers(member(ph, origin, "phase", "c", "5 numbers in [-10, 10]"), origin, "phase.c", 5, -10.0, 10.0, "",
          [&](int i) -> double& { return c(i); });
  const double tp = numberIn(member(ph, origin, "phase", "theta_plus", "number in [-10, 10] rad"), origin,
                             "phase.theta_plus", -10.0, 10.0, "rad");
  const double tm = numberIn(member(ph, origin, "phase", "theta_minus", "number in [-10, 10] rad"), origin,
                             "phase.theta_minus", -10.0, 10.0, "rad");
  if (!(std::abs(tm - tp) >= 1e-3))
    fail(origin, "phase.theta_minus",
         fmt::format("{} must differ from phase.theta_plus = {} by at least 1e-3 rad", tm, tp));
  const auto& out = member(doc, origin, "", "outputs", "object {h0, H0}");
  Vec4 h0;
  numbers(member(out, origin, "outputs", "h0", "4 numbers in [-10, 10] rad"), origin, "outputs.h0", 4, -10.0,
          10.0, "rad", [&](int i) -> double& { return h0(i); });
  const auto& Hj = member(out, origin, "outputs", "H0", "4 arrays of 5 numbers in [-10, 10]");
  if (!Hj.is_array() || Hj.size() != 4)
    fail(origin, "outputs.H0", "must be an array of 4 arrays (one per output) of 5 numbers in [-10, 10]");
  Mat45 H0;
  for (int i = 0; i < 4; ++i)
    numbers(Hj.at(i), origin, fmt::format("outputs.H0[{}]", i), 5, -10.0, 10.0, "",
            [&](int k) -> double& { return H0(i, k); });
  const auto& bz = member(doc, origin, "", "bezier", "object {degree, alpha}");
  const auto& dj = member(bz, origin, "bezier", "degree", "integer in [3, 20]");
  if (!dj.is_number_integer() || dj.get<int>() < 3 || dj.get<int>() > 20)
    fail(origin, "bezier.degree", fmt::format("{} must be an integer in [3, 20]", dj.dump()));
  const int m = dj.get<int>();
  const auto& aj = member(bz, origin, "bezier", "alpha", "4 arrays of degree + 1 numbers in [-10, 10] rad");
  if (!aj.is_array() || aj.size() != 4)
    fail(origin, "bezier.alpha",
         fmt::format("must be an array of 4 arrays (one per output) of {} numbers in [-10, 10] rad", m + 1));
  BezierCoeffs alpha(4, m + 1);
  for (int i = 0; i < 4; ++i)
    numbers(aj.at(i), origin, fmt::format("bezier.alpha[{}]", i), m + 1, -10.0, 10.0, "rad",
            [&](int k) -> double& { return alpha(i, k); });
  try {
    g.gait = HzdGait(c0, c, tp, tm, h0, H0, alpha);
  } catch (const std::invalid_argument& e) {
    fail(origin, "outputs.H0", e.what());  // the only check left: [H0; c] invertible
  }
  for (const char* key : {"predicted", "solver", "notes", "design"})
    if (doc.contains(key)) g.record[key] = doc.at(key);
  return g;
}

HzdGaitFile loadHzdGaitFile(const std::string& path) { return parseHzdGait(readGaitDocument(path), path); }

nlohmann::json hzdGaitToJson(const HzdGaitFile& g) {
  const HzdGait& z = g.gait;
  nlohmann::json j = gaitJsonHeader(g.robot, g.stance, g.step_length, g.mu);
  j["method"] = "hzd";
  j["phase"] = {{"c0", z.c0()},
                {"c", std::vector<double>(z.c().data(), z.c().data() + 5)},
                {"theta_plus", z.thetaPlus()},
                {"theta_minus", z.thetaMinus()},
                {"note", "theta(q) = c0 + c.q; s = (theta - theta_plus) / (theta_minus - theta_plus)"}};
  nlohmann::json H = nlohmann::json::array(), a = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) {
    nlohmann::json row = nlohmann::json::array(), arow = nlohmann::json::array();
    for (int k = 0; k < 5; ++k) row.push_back(z.H0()(i, k));
    for (int k = 0; k <= z.degree(); ++k) arow.push_back(z.alpha()(i, k));
    H.push_back(row);
    a.push_back(arow);
  }
  j["outputs"] = {{"h0", std::vector<double>(z.h0().data(), z.h0().data() + 4)},
                  {"H0", H},
                  {"note", "y = h0 + H0 q - h_d(s), driven to zero by controller.type = \"hzd\""}};
  j["bezier"] = {{"degree", z.degree()},
                 {"alpha", a},
                 {"note", "h_d,i(s) = sum_k alpha[i][k] * binom(M, k) * s^k * (1 - s)^(M - k)"}};
  for (auto it = g.record.begin(); it != g.record.end(); ++it) j[it.key()] = it.value();
  return j;
}

void saveHzdGaitFile(const std::string& path, const HzdGaitFile& gait) {
  HzdGaitFile written = gait;
  written.robot = robotRelativeTo(gait.robot, path);
  writeGaitJson(path, hzdGaitToJson(written));
}

GaitFile robotShell(const HzdGaitFile& gait) {
  GaitFile g;
  g.robot = gait.robot;
  g.stance = gait.stance;
  g.mu = gait.mu;
  g.step_length = gait.step_length;
  return g;
}

}  // namespace fivelink::gait
