#pragma once
/// Seed 002's elastic ground (Hunt-Crossley eq. 41 + LuGre eq. 42, see
/// engine/hunt_crossley.h) applied to a MuJoCo Plant through xfrc_applied.
///
/// Construction edits the plant's model: the foot contact spheres (dehghani
/// `<p>_foot`, muwu2004 `<p>_heel`/`<p>_toe`) get contype = conaffinity = 0, so
/// MuJoCo's own contact no longer acts on the feet. Every other geom keeps its
/// native contact with the ground and the steps, so Plant::nonFootGroundContact()
/// still detects falls; Plant::footContacts() then reports nothing: use the
/// FootContact values this class returns instead.
///
/// Per foot sphere (centre c = geom position, radius r, world x-z plane) the
/// nearest surface among the ground plane (z = 0, normal +z) and every enabled
/// step box (Plant::setStep; contype != 0) gives the outward normal n, the
/// contact point p = c − r n and the gap y = dist(c, surface) − r. On flat
/// ground or over a step top this is y = c_z − r − h with h = max(0, step
/// top under the foot); near a step edge n tilts (rounded corner); a sphere
/// entering a box exits through the nearest face. Tangent t = (n_z, −n_x)
/// (= +x on flat ground). The velocity of the shank/foot material point at p,
/// v_p = v_c + ω × (p − c), gives ẏ = v_p·n and ẋ = v_p·t; the force
/// F = F_n n + F_tan t (on the foot) is written as a wrench at the body COM,
/// which is where MuJoCo 2.2 applies xfrc_applied (mj_xfrcAccumulate ->
/// mj_applyFT at xipos): xfrc = (F, (p − xipos) × F). A contact at p with a
/// rolling-capable sphere matches the geometry of MuJoCo's native sphere
/// contact; ForcePoint::kSphereCentre instead applies at c with ẋ = v_c·t
/// (the seed's point foot, no rolling).
///
/// Timing: apply() evaluates the current qpos/qvel (it runs mj_kinematics,
/// mj_comPos, mj_comVel on the plant's mjData; contacts/efc are untouched) and
/// the force is held over the next mj_step (explicit in the force, exact in ρ).
/// Call it before EVERY mj_step with dt = plant.timestep(), or use step().
/// The returned contacts belong to the state at the start of that step, as
/// Plant::footContacts() after step() does.
/// Stability at dt = 0.5 ms (Table 3, 15 kg): normal secant stiffness 73 kN/m
/// at 3 mm, ω dt = 0.035 for the whole robot, ~0.14 for a 1 kg swing leg
/// (semi-implicit Euler needs < 2).
///
/// Ownership: each apply() replaces in xfrc_applied of the foot bodies
/// (dehghani shanks, muwu2004 feet) the wrench it added the step before by
/// the new one; what others add there (Plant::setExternalForce, a push on a
/// shank) stays. The ground plane may be tilted (Plant::setGroundPlane).
/// Thread safety: state is per instance and per mjData; no global callbacks.
/// Hot path allocates nothing.
#include <array>

#include "engine/hunt_crossley.h"
#include "engine/plant.h"
#include "model/types.h"

namespace fivelink::engine {

class HuntCrossleyGround {
 public:
  enum class ForcePoint { kContactPoint, kSphereCentre };

  /// Diagnostics of one foot sphere at the last apply().
  struct Point {
    int geom = -1;                ///< MuJoCo geom id (-1: unused slot)
    int body = -1;                ///< its body (shank or foot)
    double gap = 0.0;             ///< y, m (< 0: penetration)
    double gap_rate = 0.0;        ///< ẏ, m/s
    double slip_velocity = 0.0;   ///< ẋ, m/s along t
    model::Vec2 normal_W{0.0, 1.0};     ///< n, world (x, z)
    model::Vec2 point_W = model::Vec2::Zero();  ///< application point, world (x, z), m
    HuntCrossleyForce force;      ///< F_n, F_tan (on the foot), ρ̄, ρ̇
    LuGreState lugre;             ///< ρ after the step
  };

  /// Validates `params` (std::invalid_argument) and disables MuJoCo's foot
  /// contact on `plant`'s model (see above). Bind one instance per Plant; a
  /// copied Plant needs its own instance (the copy inherits the disabled feet).
  explicit HuntCrossleyGround(Plant& plant, const HuntCrossleyParams& params = {},
                              ForcePoint where = ForcePoint::kContactPoint);

  /// Compute the forces at the current state, write them to xfrc_applied of
  /// the foot bodies and advance ρ over dt (s, > 0; normally plant.timestep()).
  /// Returns per leg (index = model::Leg) the summed force on the foot, world
  /// (x, z) N; num_contacts = spheres with y < 0; min_distance = their most
  /// negative y (0 if none). Throws std::invalid_argument if `plant` is not
  /// the one bound at construction.
  std::array<FootContact, 2> apply(Plant& plant, double dt);
  /// apply() for a plant between Plant::stepPositionVelocity() and
  /// Plant::stepAcceleration(): the first half of mj_step has just computed
  /// the kinematics and velocities of the current qpos/qvel, so they are used
  /// as they are (the same numbers apply() computes itself, once instead of
  /// twice per step). Throws as apply().
  std::array<FootContact, 2> applyWithinStep(Plant& plant, double dt);
  /// One engine step with the ground: stepPositionVelocity(),
  /// applyWithinStep(), stepAcceleration(). Bit for bit apply() + Plant::step().
  std::array<FootContact, 2> stepOnce(Plant& plant);
  /// n times stepOnce(plant) (apply(plant, plant.timestep()) then
  /// plant.step()). Returns the contacts of the last apply.
  std::array<FootContact, 2> step(Plant& plant, int n = 1);
  /// The contacts apply() would return at the current state (with ρ frozen,
  /// as for an infinitesimal step), without writing xfrc_applied or changing
  /// any state of this object: e.g. for the first observation of a run.
  std::array<FootContact, 2> measure(Plant& plant) const;

  /// Contacts of the last apply() (zero before the first).
  const std::array<FootContact, 2>& contacts() const { return contacts_; }
  /// Penetration depth of `leg` at the last apply(): max(0, −min y), m.
  double penetration(model::Leg leg) const;
  /// Sphere k (0 heel/sphere, 1 toe) of `leg` at the last apply().
  const Point& point(model::Leg leg, int k) const { return points_[static_cast<int>(leg)][k]; }
  const HuntCrossleyParams& params() const { return params_; }
  /// ρ = 0 and contacts cleared (e.g. after Plant::reset(), which also zeroes
  /// xfrc_applied).
  void reset();

 private:
  /// apply()/measure(): with `commit` the points, ρ, contacts_ and
  /// xfrc_applied are updated; without, `points` is a scratch copy.
  /// `kinematics_current`: xpos, xipos and cvel already belong to qpos/qvel.
  std::array<FootContact, 2> evaluate(Plant& plant, double dt, bool commit,
                                      std::array<std::array<Point, 2>, 2>& points,
                                      bool kinematics_current = false) const;

  HuntCrossleyParams params_;
  ForcePoint where_;
  const mjModel_* bound_ = nullptr;
  std::array<std::array<Point, 2>, 2> points_{};
  std::array<std::array<double, 2>, 2> radius_{};
  std::array<int, 2> foot_body_{-1, -1};
  std::array<FootContact, 2> contacts_{};
  mutable std::array<std::array<double, 6>, 2> applied_{};  ///< wrench added to xfrc_applied, per leg
};

}  // namespace fivelink::engine
