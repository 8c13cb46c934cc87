#pragma once
/// The MuJoCo plant of the planar five-link biped: one compiled model plus one
/// mjData (RAII), and every map between MuJoCo and the analytic model.
///
/// Frames: MuJoCo world x forward, z up; analytic (x, y) = MuJoCo (x, z).
/// MJCF conventions (docs/contact.md "Conventions"): root_x, root_z, root_pitch
/// on the torso (hip frame), then per leg <p>_hip, <p>_knee [, <p>_ankle], all
/// hinges about +y (turning +z toward +x, the sense of θ), angle = child −
/// parent, 0 = leg straight down. For stance leg s and swing leg w:
///   θ3 = root_pitch,  θ2 = θ3 + s_hip,  θ1 = θ2 + s_knee,
///   θ4 = θ3 + w_hip + π,  θ5 = θ4 + w_knee,
///   p_W_hip = p_W_base + l1 (sin θ1, cos θ1) + l2 (sin θ2, cos θ2).
/// Link lengths are read from the compiled mjModel (body and site offsets), so
/// the maps follow the MJCF geometry; tests check them against the params.
///
/// Hot path (setState/state, setJointTorques, footContacts, step) allocates
/// nothing: fixed-size Eigen only, ids resolved in the constructor.
#include <array>
#include <string>
#include <vector>

#include "engine/mujoco_runtime.h"
#include "model/params.h"
#include "model/robot_file.h"
#include "model/types.h"

namespace fivelink::engine {

/// Physical links of the plant (the bodies that carry the parameter set).
enum class Link : int { kTorso = 0, kLeftThigh, kLeftShank, kRightThigh, kRightShank };

/// Contact state of one foot, summed over all its contact geoms (the sphere
/// for dehghani, heel + toe for muwu2004) against the ground and the steps.
struct FootContact {
  model::Vec2 force_W = model::Vec2::Zero();  ///< force ON the foot FROM the ground, world (x, z), N
  int num_contacts = 0;                       ///< active MuJoCo contacts on this foot
  double min_distance = 0.0;                  ///< most negative contact dist (penetration < 0), m
  /// Sums over the foot's contacts of the force components in each contact's own
  /// frame (normal along the surface normal: up on a tread, horizontal on a riser), N.
  double contact_normal = 0.0;
  double contact_tangential = 0.0;  ///< sum of |tangential| per contact, N
  bool inContact() const { return num_contacts > 0; }
  double normalForce() const { return force_W.y(); }  ///< vertical component, N (flat ground)
  /// |F_t| / F_n in the contact frames: the friction coefficient this foot uses
  /// (<= mu of a Coulomb cone); 0 without normal load.
  double frictionRatio() const {
    return contact_normal > 1e-9 ? contact_tangential / contact_normal : 0.0;
  }
};

/// Softness of every contact geom (feet, links, ground, steps), MuJoCo format.
struct ContactSoftness {
  std::array<double, 2> solref{};  ///< direct (−k, −b) or (timeconst, dampratio)
  std::array<double, 5> solimp{};  ///< (dmin, dmax, width, midpoint, power)
};

class Plant {
 public:
  /// Load `mjcf_path` (MuJoCo's error text on failure; compiled once per
  /// process, each plant owns a copy: engine::loadModelCopy) and bind the names of
  /// the MJCF convention. Throws std::runtime_error naming the file and the
  /// missing joint/site/actuator. The state is reset to keyframe "stand" if
  /// present. `name` is informational (e.g. "dehghani/rigid").
  explicit Plant(const std::string& mjcf_path, std::string name = "");
  /// The plant generated from the robot file `robot` (a name under
  /// models/robots/ or a path; engine/mjcf_generator.h), contact "rigid" or "soft".
  static Plant fromNamed(const std::string& robot, const std::string& contact);
  /// The plant generated from a loaded robot description; path() is
  /// "<robot file>#<contact>".
  static Plant fromRobot(const model::RobotDescription& robot, const std::string& contact,
                         std::string name = "");
  /// Bind an already compiled model (e.g. engine::compileModelFromText of an
  /// MJCF with extra terrain boxes); `path` stands for the file in messages.
  Plant(ModelPtr model, std::string path, std::string name);

  Plant(const Plant& other);             ///< deep copy: engine::copyModel + mj_copyData
  Plant& operator=(const Plant&) = delete;
  Plant(Plant&&) noexcept = default;
  Plant& operator=(Plant&&) noexcept = default;
  ~Plant() = default;

  const std::string& name() const { return name_; }
  const std::string& path() const { return path_; }
  /// The compiled model and its data, for src/engine and src/render only (the
  /// MuJoCo types are forward-declared in engine/mujoco_runtime.h). After
  /// editing the model call mj_setConst(model, data) if inertias changed.
  const mjModel_* model() const { return m_.get(); }
  const mjData_* data() const { return d_.get(); }
  mjModel_* mutableModel() { return m_.get(); }
  mjData_* mutableData() { return d_.get(); }

  bool hasAnkles() const { return ankle_qpos_[0] >= 0; }  ///< muwu2004 feet
  double timestep() const;  ///< opt.timestep, s
  double time() const;      ///< simulated time, s
  /// Link lengths from the MJCF: thigh = |shank body offset|, shank = |foot-tip site offset|.
  double thighLength(model::Leg leg) const { return l_thigh_[static_cast<int>(leg)]; }
  double shankLength(model::Leg leg) const { return l_shank_[static_cast<int>(leg)]; }
  double totalMass() const;  ///< sum of body_mass (includes muwu feet), kg

  // ---- state map --------------------------------------------------------------
  /// Write the analytic floating state (base = the stance leg's foot tip) into
  /// qpos/qvel and run mj_forward. Ankles (muwu2004): both feet are set flat
  /// (foot world pitch 0) with zero world pitch rate.
  void setState(const model::FloatingState& s);
  /// Read qpos/qvel as the analytic state with `stance`'s foot tip as the base.
  model::FloatingState state(model::Leg stance) const;
  /// Reset to keyframe "stand" (or qpos0), zero ctrl, time 0, warnings cleared.
  void reset();

  // ---- actuation -------------------------------------------------------------
  /// Joint torques in the order of model::jointTorqueMap() for `stance`:
  /// (stance ankle, stance knee, stance hip, swing hip, swing knee), N·m,
  /// written to ctrl (gear 1, no ctrlrange, so no clipping). Without ankles
  /// (dehghani) |tau_joint(0)| must be <= 1e-9 (seed 002 is underactuated;
  /// a larger value throws std::invalid_argument). With ankles the swing ankle gets the
  /// foot-levelling PD τ = −kp ψ − kd ψ̇ (ψ = swing foot world pitch), which
  /// the massless-foot analytic model does not have (see setSwingAnkleGains).
  void setJointTorques(model::Leg stance, const model::Vec5& tau_joint);
  /// Swing-foot levelling gains (muwu2004 only). Default kp = 20 N·m/rad,
  /// kd = 0.2 N·m·s/rad; foot inertia about the ankle I ≈ 3.1e-4 kg·m²:
  /// ω = 254 rad/s, damping ratio 1.3, kd·dt/I = 0.32 at dt = 0.5 ms (explicit
  /// damping is stable for < 2). The PD is evaluated when setJointTorques()
  /// is called, so call it every engine step.
  void setSwingAnkleGains(double kp, double kd);
  /// Raw ctrl of actuator `<joint>_motor` (e.g. "l_knee"); -1 if absent.
  int actuatorId(const std::string& joint) const;
  void setCtrl(int actuator_id, double value);
  void zeroCtrl();

  // ---- stepping -------------------------------------------------------------
  void step(int n = 1);     ///< mj_step n times
  /// mj_step split in two (Euler only, as every generated plant): the first half
  /// (mj_step1: position and velocity stages, so xpos, xipos, cvel belong to
  /// the current qpos/qvel) and the second (mj_step2: actuation,
  /// acceleration, constraints, integration). ctrl and xfrc_applied written
  /// between the two act on this step; step1 + step2 is bit for bit one
  /// mj_step, without recomputing kinematics for forces computed in between.
  void stepPositionVelocity();
  void stepAcceleration();
  void forward();           ///< mj_forward
  /// Warning counters since the last reset()/clearWarnings() (BADQACC etc.).
  WarningReport warnings() const { return readWarnings(d_.get()); }
  /// Throws std::runtime_error "<name>: MuJoCo diverged: ..." if any counter is set.
  void throwIfWarnings() const;

  // ---- feet and contacts ----------------------------------------------------------
  model::Vec2 footPosition(model::Leg leg) const;   ///< foot-tip site, world (x, z), m
  model::Vec2 footVelocity(model::Leg leg) const;   ///< foot-tip site, world (x, z), m/s
  model::Vec2 hipPosition() const;                  ///< (qpos root_x, root_z), m
  model::Vec2 hipVelocity() const;                  ///< (qvel root_x, root_z), m/s
  /// Contact forces per foot (index = Leg), from mj_contactForce rotated out of
  /// the contact frame, sign = force on the foot from the ground. They belong
  /// to the contacts of the last mj_forward, i.e. after step() to the state at
  /// the START of the last step (one timestep old); call forward() first if
  /// the current state's contacts are needed.
  std::array<FootContact, 2> footContacts() const;
  /// True if any geom other than a foot contact geom touches the ground or a
  /// step (fall detection); `geom_id` receives the first such geom. Same
  /// timing as footContacts().
  bool nonFootGroundContact(int* geom_id = nullptr) const;
  /// Radius of the foot contact spheres (m): ground height of a standing foot tip.
  double footRadius() const { return foot_radius_; }
  /// Foot contact sphere geom ids of `leg`: {heel, toe} (muwu2004) or
  /// {sphere, -1} (dehghani). For custom contact (engine/hunt_crossley_ground.h).
  std::array<int, 2> footGeoms(model::Leg leg) const {
    return foot_geoms_[static_cast<int>(leg)];
  }
  int groundGeom() const { return ground_geom_; }  ///< the plane "ground"
  /// Geom id of step box k; throws std::out_of_range outside [0, numSteps()).
  int stepGeom(int k) const;

  // ---- runtime edits ----------------------------------------------------------
  /// Number of step boxes in the MJCF (step0..stepN-1; 4 in the generated plants,
  /// at most kMaxSteps).
  int numSteps() const { return num_steps_; }
  static constexpr int kMaxSteps = 1024;
  /// Enable step k as a box whose top face is at height `height` (m) from
  /// x_start to x_start + length (m), spanning y. Edits geom_pos/size/rbound/
  /// contype/conaffinity/rgba of the disabled box in the MJCF (2.2 cannot add
  /// geoms). Throws std::out_of_range / std::invalid_argument on a bad index
  /// or non-positive length/height.
  void setStep(int k, double x_start, double length, double height);
  void disableStep(int k);
  /// Enable step box k as a solid from z_bottom to z_top (m, z_top > z_bottom)
  /// over [x_start, x_start + length]: setStep is setBox(k, x, l, 0, h).
  void setBox(int k, double x_start, double length, double z_bottom, double z_top);
  /// Enable step box k as a box pitched by `angle` (rad, rising along +x > 0):
  /// its top face runs `length` m from (x_top, z_top) along (cos, sin)(angle),
  /// `thickness` m deep (a slope's face that can end, unlike the plane).
  void setSlopedBox(int k, double x_top, double z_top, double length, double thickness, double angle);
  /// Tilt the ground plane by `angle` (rad, uphill in +x > 0) about the line
  /// through (x_pivot, z_pivot) (geom_quat and geom_pos of "ground").
  void setGroundPlane(double angle, double x_pivot, double z_pivot);
  /// The ground plane's unit normal (world x, z) and a point on it (x, z), m.
  model::Vec2 groundNormal() const;
  model::Vec2 groundPoint() const;
  /// Softness of every contact geom (feet, links, ground, steps).
  void setContactSoftness(const ContactSoftness& s);
  ContactSoftness contactSoftness() const;  ///< of the left foot geom
  /// Friction coefficient (sliding) of every geom.
  void setFriction(double mu);
  /// Sliding friction coefficient of the left foot's first geom.
  double friction() const;
  /// Scale a link: mass × mass_factor, inertia × inertia_factor, COM offset
  /// along the link × com_factor (from the same reference point as in
  /// params.h: torso from hip, thigh from knee, shank from the foot tip).
  /// Factors must be finite and > 0. Calls mj_setConst.
  void scaleLink(Link link, double mass_factor, double inertia_factor, double com_factor);
  /// Engine timestep opt.timestep (s): finite, in [1e-6, 0.1]; otherwise
  /// std::invalid_argument. Contact parameters are not touched (the direct
  /// solref (−k, −b) is in 1/s² and 1/s, independent of the timestep).
  void setTimestep(double dt);
  /// Disable/enable all contacts (opt.disableflags mjDSBL_CONTACT).
  void setContactsEnabled(bool enabled);

  // ---- read access for the harness (no MuJoCo types) ---------------------------
  /// Number of qpos values (root joints included): the stride - 1 of the
  /// (time, qpos...) snapshots render::renderSnapshots replays.
  int nq() const;
  void copyQpos(double* out) const;        ///< nq() values
  int numActuators() const;                ///< nu
  std::string actuatorName(int id) const;  ///< "" if unnamed
  void copyCtrl(double* out) const;        ///< numActuators() values, N·m
  std::string geomName(int id) const;      ///< the MJCF name, or the id as text

  // ---- external forces --------------------------------------------------------
  /// A force on `link` at its centre of mass, world (x, z), N, held until
  /// changed. Only this call's previous value is replaced in xfrc_applied, so
  /// forces others add there (the Hunt-Crossley ground) stay. reset() zeroes it.
  void setExternalForce(Link link, const model::Vec2& force_W);
  model::Vec2 externalForce(Link link) const { return external_[static_cast<int>(link)]; }
  /// Total linear momentum, world (x, z), kg m/s, of the current qpos/qvel
  /// (recomputes the kinematics and subtree velocities of this mjData; the
  /// next step recomputes them anyway).
  model::Vec2 linearMomentum();

  /// Body id of a link (for renderers / tests).
  int bodyId(Link link) const { return link_body_[static_cast<int>(link)]; }

 private:
  void bind();
  bool isFootGeom(int g, int* leg) const;
  bool isGroundGeom(int g) const;

  std::string name_, path_;
  ModelPtr m_;
  DataPtr d_;
  /// On data MuJoCo has just cleared (mj_makeData): the "stand" keyframe's
  /// state, as mj_resetDataKeyframe puts it after its own clear.
  void copyStandKeyframe();
  /// The rest of reset(): zero ctrl and the external forces, mj_forward, clear warnings.
  void finishReset();
  int key_stand_ = -1;
  // qpos/qvel addresses (planar hinges/slides: qpos adr == dof adr here)
  int q_x_ = -1, q_z_ = -1, q_pitch_ = -1;
  std::array<int, 2> hip_qpos_{-1, -1}, knee_qpos_{-1, -1}, ankle_qpos_{-1, -1};
  std::array<int, 2> hip_dof_{-1, -1}, knee_dof_{-1, -1}, ankle_dof_{-1, -1};
  std::array<int, 2> hip_act_{-1, -1}, knee_act_{-1, -1}, ankle_act_{-1, -1};
  std::array<int, 2> foot_site_{-1, -1};
  std::array<double, 2> l_thigh_{}, l_shank_{};
  std::array<int, 5> link_body_{};
  std::array<std::array<int, 2>, 2> foot_geoms_{{{-1, -1}, {-1, -1}}};  ///< per leg up to 2
  int ground_geom_ = -1;
  std::vector<int> step_geoms_;  ///< step0, step1, ... (bound in the constructor)
  std::array<model::Vec2, 5> external_{};  ///< setExternalForce per link
  int num_steps_ = 0;
  double foot_radius_ = 0.0;
  double ankle_kp_ = 20.0, ankle_kd_ = 0.2;
};

}  // namespace fivelink::engine
