#include "model/params.h"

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

PhysicalParams namedParams(const std::string& name) {
  PhysicalParams p;
  p.name = name;
  if (name == "muwu2004") {
    // Seed 000 Table 1. Table 1 gives d_i from the chain-proximal joint of the
    // stance leg, i.e. from the ankle for the shank and the knee for the thigh
    // (docs/conventions.md "Centre-of-mass distances"); the torso COM is 0.282 m above the hip.
    p.torso = {14.79, 0.486, 3.30e-2, 0.282};
    const LegParams leg{{5.28, 0.302, 3.30e-2, 0.236}, {2.23, 0.332, 3.30e-2, 0.189}};
    p.leg = {leg, leg};
  } else if (name == "dehghani") {
    // Seed 002 Table 1: uniform rods, I = m l^2 / 12 reproduces every inertia,
    // so each COM is at mid-link (docs/conventions.md "Table 1: uniform rods"). Total 15 kg.
    p.torso = {9.0, 0.75, 0.422, 0.375};
    const LegParams leg{{2.0, 0.40, 0.027, 0.20}, {1.0, 0.50, 0.020, 0.25}};
    p.leg = {leg, leg};
  } else if (name == "rabbit") {
    // RABBIT, Chevallereau et al., IEEE Control Systems Magazine 23(6), 2003, Table 1
    // (the values models/robots/rabbit.toml carries; docs/results/rabbit.md "Parameters").
    // The table gives the COMs as 0.24 m above the hip (torso), 0.11 m below the hip
    // (femur) and 0.24 m below the knee (tibia); converted to this struct's ends:
    // thigh from the knee 0.40 - 0.11 = 0.29 m, shank from the foot 0.40 - 0.24 = 0.16 m.
    // Total 32 kg. The inertias exceed a uniform rod's (m l^2 / 12) 3.4x / 5.2x / 4.7x.
    p.torso = {12.0, 0.625, 1.33, 0.24};
    const LegParams leg{{6.8, 0.40, 0.47, 0.29}, {3.2, 0.40, 0.20, 0.16}};
    p.leg = {leg, leg};
  } else {
    throw std::invalid_argument(
        fmt::format("unknown parameter set '{}' (allowed: muwu2004, dehghani, rabbit)", name));
  }
  p.validate();
  return p;
}

// "rabbit": Chevallereau et al. 2003 Table 1 (docs/results/rabbit.md).
std::vector<std::string> namedParamsList() { return {"muwu2004", "dehghani", "rabbit"}; }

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
