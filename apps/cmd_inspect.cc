// `fivelink inspect`: the pinned-chain quantities of the analytic model at one
// state, stance foot at the origin, absolute angles of docs/conventions.md, g = 9.81;
// with --impact also the rigid impact map of src/model/impact.h at that state.
#include <cstdio>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli_options.h"
#include "command_registry.h"
#include "model/chain_model.h"
#include "model/five_link_model.h"
#include "model/impact.h"
#include "model/params.h"

namespace {

using fivelink::model::Vec5;

struct Options {
  std::string model, theta, dtheta;
  bool json = false;
  bool impact = false;
};

Vec5 parseVec5(const std::string& text, const char* flag) {
  Vec5 out;
  std::stringstream ss(text);
  std::string item;
  int n = 0;
  while (std::getline(ss, item, ',')) {
    if (n >= 5) break;
    try {
      std::size_t used = 0;
      out(n) = std::stod(item, &used);
      if (used != item.size() && item.find_first_not_of(" ", used) != std::string::npos) throw 0;
    } catch (...) {
      throw std::invalid_argument(
          fmt::format("inspect: {} entry {} '{}' is not a number", flag, n + 1, item));
    }
    if (!std::isfinite(out(n))) {
      throw std::invalid_argument(fmt::format("inspect: {} entry {} is not finite", flag, n + 1));
    }
    ++n;
  }
  if (n != 5 || std::getline(ss, item, ',')) {
    throw std::invalid_argument(
        fmt::format("inspect: {} needs exactly 5 comma-separated values (rad or rad/s)", flag));
  }
  return out;
}

nlohmann::json vec(const Eigen::Ref<const Eigen::VectorXd>& v) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) j.push_back(v(i));
  return j;
}

/// The rigid impact of the swing foot at (theta, dtheta) with the left foot
/// pinned at the origin (seed 002 §2.2, H1-H3), then the relabelling (eqs. 4-6):
/// the post-impact absolute angles and rates in the new chain (base = the old
/// swing foot), the impulse on that foot and the angular momentum about it
/// before and after (clockwise +, as zeta; conserved by a plastic impact at that point).
nlohmann::ordered_json impactJson(const fivelink::model::PhysicalParams& p, const Vec5& th, const Vec5& dth) {
  using namespace fivelink::model;
  const FiveLinkModel robot(p);
  FloatingState pre;
  pre.stance = Leg::kLeft;
  pre.theta = th;
  pre.dtheta = dth;
  const ImpactResult r = rigidImpact(pre, robot);
  const ChainModel& before = robot.chain(Leg::kLeft);
  const Vec2 foot = before.swingFoot(th), v_com = before.comJacobian(th) * dth;
  // About the swing foot P with the base at the origin at rest: zeta - ((0 - P) x m v_com)_z.
  const double h_before = before.zeta(th, dth) + p.totalMass() * (foot.x() * v_com.y() - foot.y() * v_com.x());
  const double h_after = robot.chain(r.post.stance).zeta(r.post.theta, r.post.dtheta);
  nlohmann::ordered_json j;
  j["stance_after"] = r.post.stance == Leg::kLeft ? "left" : "right";
  j["theta"] = vec(r.post.theta);
  j["dtheta"] = vec(r.post.dtheta);
  j["base"] = vec(r.post.p_W_base);
  j["impulse"] = vec(r.impulse);
  j["angular_momentum_about_impact_foot"] = {{"before", h_before}, {"after", h_after}};
  return j;
}

int run(const Options& o) {
  using namespace fivelink::model;
  PhysicalParams p = namedParams(o.model);
  p.gravity = 9.81;
  const ChainModel chain(ChainParams::fromPhysical(p, Leg::kLeft));
  const Vec5 th = parseVec5(o.theta, "--theta");
  const Vec5 dth = parseVec5(o.dtheta, "--dtheta");
  const Mat5 D = chain.massMatrix(th);
  const Vec5 Cdq = chain.coriolis(th, dth);
  const Vec5 G = chain.gravityVector(th);
  const double ke = chain.kineticEnergy(th, dth);
  const double pe = chain.potentialEnergy(th);
  const double zeta = chain.zeta(th, dth);
  const Vec2 com = chain.com(th), foot = chain.swingFoot(th), hip = chain.hip(th);
  const Vec2 com_velocity = chain.comJacobian(th) * dth;
  if (o.json) {
    nlohmann::ordered_json j;
    nlohmann::json rows = nlohmann::json::array();
    for (int i = 0; i < 5; ++i) rows.push_back(vec(D.row(i).transpose()));
    j["model"] = o.model;
    j["theta"] = vec(th);
    j["dtheta"] = vec(dth);
    j["D"] = rows;
    j["C_dtheta"] = vec(Cdq);
    j["G"] = vec(G);
    j["kinetic_energy"] = ke;
    j["potential_energy"] = pe;
    j["zeta"] = zeta;
    j["com"] = vec(com);
    j["swing_foot"] = vec(foot);
    j["hip"] = vec(hip);
    j["com_velocity"] = vec(com_velocity);
    if (o.impact) j["impact"] = impactJson(p, th, dth);
    std::puts(j.dump().c_str());
    return 0;
  }
  fmt::print("inspect: model {}, stance foot at the origin, g = 9.81 m/s^2\n", o.model);
  fmt::print("  theta  (rad)   = [{:.6f}]\n", fmt::join(th, ", "));
  fmt::print("  dtheta (rad/s) = [{:.6f}]\n", fmt::join(dth, ", "));
  fmt::print("D (kg m^2):\n");
  for (int i = 0; i < 5; ++i) {
    fmt::print("  [{: .9f}]\n", fmt::join(D.row(i), ", "));
  }
  fmt::print("C_dtheta (N m)       = [{: .9f}]\n", fmt::join(Cdq, ", "));
  fmt::print("G (N m)              = [{: .9f}]\n", fmt::join(G, ", "));
  fmt::print("kinetic_energy (J)   = {:.9f}\n", ke);
  fmt::print("potential_energy (J) = {:.9f}  (from the stance foot height)\n", pe);
  fmt::print("zeta (kg m^2/s)      = {:.9f}  (about the stance foot, + forward)\n", zeta);
  fmt::print("com (m)              = [{:.9f}, {:.9f}]\n", com.x(), com.y());
  fmt::print("swing_foot (m)       = [{:.9f}, {:.9f}]\n", foot.x(), foot.y());
  fmt::print("hip (m)              = [{:.9f}, {:.9f}]\n", hip.x(), hip.y());
  if (o.impact) fmt::print("impact: {}\n", impactJson(p, th, dth).dump());
  return 0;
}

FIVELINK_REGISTER_COMMAND("inspect", [](CLI::App& parent) {
  auto opts = std::make_shared<Options>();
  CLI::App* sub = parent.add_subcommand(
      "inspect",
      "Print D, C(theta,dtheta)dtheta, G, energies, zeta, COM, swing foot and hip of the "
      "analytic chain (stance foot at the origin, absolute angles of docs/conventions.md)");
  fivelink::apps::addRobotOption(sub, opts->model, "--model");
  sub->add_option("--theta", opts->theta, "5 absolute angles, rad: a,b,c,d,e")->required();
  sub->add_option("--dtheta", opts->dtheta, "5 absolute rates, rad/s: a,b,c,d,e")->required();
  sub->add_flag("--json", opts->json, "print one JSON object");
  sub->add_flag("--impact", opts->impact,
                "add the rigid impact map at the state (post-impact angles and rates after relabelling, "
                "impulse, angular momentum about the impacting foot)");
  return [opts]() { return run(*opts); };
});

}  // namespace
