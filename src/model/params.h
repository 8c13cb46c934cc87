#pragma once
/// Physical parameters of the planar five-link biped and their chain form.
///
/// PhysicalParams describe the robot as built: one torso and two legs, each
/// link with mass (kg), length (m), inertia about its COM about the
/// out-of-plane axis (kg·m²) and COM offset (m) measured along the link from
/// a stated physical end:
///   torso: from the hip;  thigh: from the knee;  shank: from the ankle/foot.
/// ChainParams are the seed 000 Appendix quantities (m_i, l_i, I_i, d_i) for
/// a given stance leg, with d_i measured from the chain-proximal joint of
/// link i (docs/conventions.md "Centre-of-mass distances").
#include <array>
#include <string>
#include <vector>

#include "model/types.h"

namespace fivelink::model {

struct LinkParams {
  double mass = 0.0;     ///< kg, (0, 1e3]
  double length = 0.0;   ///< m, (0, 10]
  double inertia = 0.0;  ///< kg·m² about the COM, (0, 1e3]
  double com = 0.0;      ///< m from the stated reference end, [0, length]
};

struct LegParams {
  LinkParams thigh;  ///< com measured from the knee
  LinkParams shank;  ///< com measured from the ankle (foot tip)
};

struct PhysicalParams {
  std::string name;
  LinkParams torso;             ///< com measured from the hip
  std::array<LegParams, 2> leg; ///< indexed by Leg (0 left, 1 right)
  double gravity = 9.81;        ///< m/s², (0, 100]

  /// Throws std::invalid_argument naming the field and allowed range when a
  /// value is non-finite, non-positive or out of range.
  void validate() const;
  double totalMass() const;
};

/// Named parameter sets: "muwu2004" (seed 000 Table 1, COMs per docs/conventions.md)
/// and "dehghani" (seed 002 Table 1, uniform rods). Throws on unknown name.
PhysicalParams namedParams(const std::string& name);
std::vector<std::string> namedParamsList();

/// Multiplicative factors (1 + E_i) per physical link and parameter, the
/// estimated-model form φ̂ = (1 + E)φ of seed 000 §III.
struct LinkScale {
  double mass = 1.0, length = 1.0, inertia = 1.0, com = 1.0;
};
struct Mismatch {
  LinkScale torso;
  std::array<LinkScale, 2> thigh;
  std::array<LinkScale, 2> shank;
  /// Physical link k: 0 torso, 1 left thigh, 2 left shank, 3 right thigh,
  /// 4 right shank (the order of engine::Link and of scenario keys).
  LinkScale& link(int k) {
    switch (k) {
      case 0: return torso;
      case 1: return thigh[0];
      case 2: return shank[0];
      case 3: return thigh[1];
      default: return shank[1];
    }
  }
  const LinkScale& link(int k) const { return const_cast<Mismatch*>(this)->link(k); }
};
/// Returns params with every field multiplied by its factor, then validated.
PhysicalParams applyMismatch(const PhysicalParams& params, const Mismatch& mismatch);

/// Seed 000 Appendix parameters for the chain rooted at `stance`'s foot.
/// Index k = 0..4 is chain link k+1.
struct ChainParams {
  Leg stance = Leg::kLeft;
  std::array<double, 5> m{}, l{}, I{}, d{};
  double gravity = 9.81;
  static ChainParams fromPhysical(const PhysicalParams& p, Leg stance);
};

}  // namespace fivelink::model
