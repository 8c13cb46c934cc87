#include "model/params.h"

#include "model/robot_file.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fivelink::model {
namespace {

void checkRange(const std::string& set, const std::string& key, double value, double lo,
                double hi, bool lo_open) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) {
    throw std::invalid_argument(fmt::format("parameter set '{}': {} = {} is outside {}{}, {}]",
                                            set, key, value, lo_open ? "(" : "[", lo, hi));
  }
}

void checkLink(const std::string& set, const std::string& link, const LinkParams& p) {
  checkRange(set, link + ".mass (kg)", p.mass, 0.0, 1e3, true);
  checkRange(set, link + ".length (m)", p.length, 0.0, 10.0, true);
  checkRange(set, link + ".inertia (kg*m^2)", p.inertia, 0.0, 1e3, true);
  checkRange(set, link + ".com (m)", p.com, 0.0, p.length, false);
}

LinkParams scaled(const LinkParams& p, const LinkScale& s) {
  return {p.mass * s.mass, p.length * s.length, p.inertia * s.inertia, p.com * s.com};
}

}  // namespace

void PhysicalParams::validate() const {
  checkLink(name, "torso", torso);
  for (int k = 0; k < 2; ++k) {
    const std::string side = k == 0 ? "left" : "right";
    checkLink(name, side + "_thigh", leg[k].thigh);
    checkLink(name, side + "_shank", leg[k].shank);
  }
  checkRange(name, "gravity (m/s^2)", gravity, 0.0, 100.0, true);
}

double PhysicalParams::totalMass() const {
  return torso.mass + leg[0].thigh.mass + leg[0].shank.mass + leg[1].thigh.mass +
         leg[1].shank.mass;
}

PhysicalParams namedParams(const std::string& name) { return loadRobot(name).params; }

std::vector<std::string> namedParamsList() { return robotNames(); }

PhysicalParams applyMismatch(const PhysicalParams& params, const Mismatch& mm) {
  PhysicalParams out = params;
  out.torso = scaled(params.torso, mm.torso);
  for (int k = 0; k < 2; ++k) {
    out.leg[k].thigh = scaled(params.leg[k].thigh, mm.thigh[k]);
    out.leg[k].shank = scaled(params.leg[k].shank, mm.shank[k]);
  }
  out.validate();
  return out;
}

ChainParams ChainParams::fromPhysical(const PhysicalParams& p, Leg stance) {
  p.validate();
  const LegParams& st = p.leg[static_cast<int>(stance)];
  const LegParams& sw = p.leg[static_cast<int>(other(stance))];
  ChainParams c;
  c.stance = stance;
  c.gravity = p.gravity;
  // Link 1: stance shank, walked up from the ankle.
  c.m[0] = st.shank.mass; c.l[0] = st.shank.length; c.I[0] = st.shank.inertia;
  c.d[0] = st.shank.com;
  // Link 2: stance thigh, walked up from the knee.
  c.m[1] = st.thigh.mass; c.l[1] = st.thigh.length; c.I[1] = st.thigh.inertia;
  c.d[1] = st.thigh.com;
  // Link 3: torso, from the hip.
  c.m[2] = p.torso.mass; c.l[2] = p.torso.length; c.I[2] = p.torso.inertia;
  c.d[2] = p.torso.com;
  // Links 4, 5: swing leg walked top-down, so d is measured from the hip
  // (thigh) and the knee (shank): d = l - (offset from the lower end).
  c.m[3] = sw.thigh.mass; c.l[3] = sw.thigh.length; c.I[3] = sw.thigh.inertia;
  c.d[3] = sw.thigh.length - sw.thigh.com;
  c.m[4] = sw.shank.mass; c.l[4] = sw.shank.length; c.I[4] = sw.shank.inertia;
  c.d[4] = sw.shank.length - sw.shank.com;
  return c;
}

}  // namespace fivelink::model
