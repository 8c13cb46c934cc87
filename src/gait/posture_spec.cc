#include "gait/posture_spec.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace fivelink::gait {
namespace {

constexpr const char* kBoundKeys[kPostureCoords] = {
    "free.mid.hip_x", "free.mid.hip_y", "free.mid.swing_heel_x", "free.mid.swing_heel_y",
    "free.mid.torso", "free.end.hip_x", "free.end.hip_y",        "free.end.torso"};

/// Strict reader of one table: every key read once, unknown keys rejected.
class Reader {
 public:
  Reader(const toml::table& t, std::string source, std::string prefix)
      : t_(t), source_(std::move(source)), prefix_(std::move(prefix)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const toml::node* n = t_.get(key);
    const auto line = n ? n->source().begin.line : t_.source().begin.line;
    throw std::invalid_argument(
        fmt::format("{}:{}: key '{}{}' {}", source_, line, prefix_, key, what));
  }

  const toml::node& need(const std::string& key) {
    const toml::node* n = t_.get(key);
    if (!n) fail(key, "is missing");
    read_.insert(key);
    return *n;
  }

  double number(const std::string& key, double lo, double hi, const char* unit) {
    const toml::node& n = need(key);
    const std::optional<double> v = n.value<double>();
    if (!v || !(n.is_floating_point() || n.is_integer())) fail(key, "must be a number");
    if (!(std::isfinite(*v) && *v >= lo && *v <= hi))
      fail(key, fmt::format("= {} is outside [{}, {}] {}", *v, lo, hi, unit));
    return *v;
  }

  std::array<double, 2> pair(const std::string& key, double lo, double hi, const char* unit) {
    const toml::node& n = need(key);
    const toml::array* a = n.as_array();
    if (!a || a->size() != 2) fail(key, "must be an array of 2 numbers");
    std::array<double, 2> out{};
    for (size_t i = 0; i < 2; ++i) {
      const std::optional<double> v = a->get(i)->value<double>();
      if (!v) fail(key, "must be an array of 2 numbers");
      out[i] = *v;
    }
    for (double v : out)
      if (!(std::isfinite(v) && v >= lo && v <= hi))
        fail(key, fmt::format("= [{}, {}] is outside [{}, {}] {}", out[0], out[1], lo, hi, unit));
    return out;
  }

  const toml::table& table(const std::string& key) {
    const toml::node& n = need(key);
    if (!n.is_table()) fail(key, "must be a table");
    return *n.as_table();
  }

  void finish() const {
    for (const auto& [k, v] : t_) {
      const std::string key(k.str());
      if (!read_.count(key)) fail(key, "is unknown");
    }
  }

  const std::string& source() const { return source_; }
  const std::string& prefix() const { return prefix_; }

 private:
  const toml::table& t_;
  std::string source_, prefix_;
  std::set<std::string> read_;
};

}  // namespace

const char* postureBoundKey(PostureCoord c) { return kBoundKeys[static_cast<int>(c)]; }

Eigen::Matrix<double, kPostureCoords, 1> PostureSpec::coords() const {
  Eigen::Matrix<double, kPostureCoords, 1> p;
  p << targets.mid.hip.x(), targets.mid.hip.y(), targets.mid.swing_heel.x(),
      targets.mid.swing_heel.y(), targets.mid.torso, targets.end.hip.x(), targets.end.hip.y(),
      targets.end.torso;
  return p;
}

GaitTargets PostureSpec::targetsAt(const Eigen::Matrix<double, kPostureCoords, 1>& p) const {
  GaitTargets t;
  t.mid.hip = Vec2(p(0), p(1));
  t.mid.swing_heel = Vec2(p(2), p(3));
  t.mid.torso = p(4);
  t.end.hip = Vec2(p(5), p(6));
  t.end.swing_heel = Vec2(step_length, 0.0);
  t.end.torso = p(7);
  return t;
}

PostureSpec PostureSpec::atStep(double L) const {
  if (!(L > 0.0 && L <= 0.6))
    throw std::invalid_argument(fmt::format("gait: step length {} m is outside (0, 0.6]", L));
  PostureSpec s = *this;
  // Same operation order as seed 002's generalisation x = 0.17·L/0.35.
  s.targets.end.hip.x() = targets.end.hip.x() * L / step_length;
  s.targets.end.swing_heel = Vec2(L, 0.0);
  auto& b = s.bounds[static_cast<int>(PostureCoord::kEndHipX)];
  b.lo = b.lo * L / step_length;
  b.hi = b.hi * L / step_length;
  s.step_length = L;
  return s;
}

void PostureSpec::checkReach(const model::ChainModel& chain) const {
  auto corner = [&](int i, bool hi) {
    const Bound& b = bounds[i];
    return hi ? b.hi : b.lo;
  };
  // Every corner of the hip box and of the hip-to-heel difference box at
  // s = 1/2: the outer reach l1 + l2 bounds a disk (convex), so it holds on a
  // box when it holds at its corners. (The inner radius |l1 − l2| lies far
  // inside any standing posture.)
  for (int m = 0; m < 16; ++m) {
    Eigen::Matrix<double, kPostureCoords, 1> p = coords();
    p(0) = corner(0, m & 1);
    p(1) = corner(1, m & 2);
    p(2) = corner(2, m & 4);
    p(3) = corner(3, m & 8);
    p(5) = corner(5, m & 1);
    p(6) = corner(6, m & 2);
    const GaitTargets t = targetsAt(p);
    try {
      solvePosture(chain, t.mid);
      solvePosture(chain, t.end);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format(
          "{}: the [free] boxes reach outside the leg: corner mid hip ({}, {}), heel ({}, {}), "
          "end hip ({}, {}): {}",
          source, p(0), p(1), p(2), p(3), p(5), p(6), e.what()));
    }
  }
}

PostureSpec parsePostureSpec(const toml::table& table, const std::string& source) {
  PostureSpec s;
  s.source = source;
  Reader top(table, source, "");
  s.step_length = top.number("step_length", 1e-3, 0.6, "m");
  Reader mid(top.table("mid"), source, "mid.");
  const auto mh = mid.pair("hip", -1.0, 1.0, "m");
  const auto mf = mid.pair("swing_heel", -1.0, 1.0, "m");
  s.targets.mid.hip = Vec2(mh[0], mh[1]);
  s.targets.mid.swing_heel = Vec2(mf[0], mf[1]);
  s.targets.mid.torso = mid.number("torso", -1.0, 1.0, "rad");
  mid.finish();
  Reader end(top.table("end"), source, "end.");
  const auto eh = end.pair("hip", -1.0, 1.0, "m");
  s.targets.end.hip = Vec2(eh[0], eh[1]);
  s.targets.end.swing_heel = Vec2(s.step_length, 0.0);
  s.targets.end.torso = end.number("torso", -1.0, 1.0, "rad");
  end.finish();

  Reader fr(top.table("free"), source, "free.");
  Reader fmid(fr.table("mid"), source, "free.mid.");
  Reader fend(fr.table("end"), source, "free.end.");
  const Eigen::Matrix<double, kPostureCoords, 1> value = s.coords();
  for (int i = 0; i < kPostureCoords; ++i) {
    const std::string dotted = kBoundKeys[i];
    const bool is_mid = dotted.rfind("free.mid.", 0) == 0;
    Reader& r = is_mid ? fmid : fend;
    const std::string key = dotted.substr(9);  // after "free.mid." / "free.end."
    const bool angle = key == "torso";
    const auto b = r.pair(key, -1.0, 1.0, angle ? "rad" : "m");
    if (!(b[0] <= b[1])) r.fail(key, fmt::format("= [{}, {}]: lo must be <= hi", b[0], b[1]));
    if (!(value(i) >= b[0] && value(i) <= b[1]))
      r.fail(key, fmt::format("= [{}, {}] must contain the fixed value {}", b[0], b[1], value(i)));
    s.bounds[i] = {b[0], b[1]};
  }
  fmid.finish();
  fend.finish();
  fr.finish();
  top.finish();
  return s;
}

PostureSpec loadPostureSpec(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw std::invalid_argument(fmt::format("{}: posture file does not exist", path));
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(fmt::format("{}:{}: TOML syntax error: {}", path,
                                            e.source().begin.line, e.description()));
  }
  return parsePostureSpec(t, path);
}

}  // namespace fivelink::gait
