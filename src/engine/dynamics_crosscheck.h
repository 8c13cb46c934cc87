#pragma once
/// Analytic floating model (seed 002 §7, src/model/floating_model.h) versus
/// the MuJoCo plant, contacts disabled.
///
/// Coordinates: analytic q_a = (x_b, y_b, θ1..θ5) (base = stance foot tip);
/// MuJoCo q_m = f(q_a) = (x_hip, z_hip, θ3, s_hip, s_knee, w_hip, w_knee)
/// (plant.h). With J_f = ∂f/∂q_a (7×7, constant except the hip-position rows)
///   M_a = J_fᵀ M_m J_f,   h_a = J_fᵀ (h_m + M_m J̇_f q̇_a),
///   q̈_a = J_f⁻¹ (q̈_m − J̇_f q̇_a),
/// where h_m = qfrc_bias = C(q,q̇)q̇ + g(q), and
///   J̇_f q̇_a = −Σ_{i=1,2} l_i (sin θ_i, cos θ_i) θ̇_i² in the hip rows.
/// Forward accelerations are compared under joint torques τ (order of
/// jointTorqueMap()): the analytic side uses Q = (0, 0, S τ); MuJoCo gets τ1..τ4
/// through ctrl, and the stance-ankle torque τ0 (muwu2004) as the reaction a
/// grounded foot transmits: a pure couple −τ0 about +y on the stance shank
/// (xfrc_applied), since without contacts the ankle motor only spins the foot.
///
/// muwu2004 feet: the plant's feet have mass (0.1 kg each), the analytic model
/// has none. The check runs on a model copy with foot mass and inertia set to
/// 0 and ankle armature 1 kg·m², so the ankle DOFs are exactly decoupled from
/// the rest (block-diagonal M, zero foot bias) and the 7 body DOFs are the
/// massless-foot robot: the comparison is exact, not approximately so.
///
/// Errors (dimensionless, per sample; the report keeps the maxima):
///   mass_matrix  = max_ij |ΔM_ij| / sqrt(M_ii M_jj)     (scale-free per entry)
///   bias         = ‖Δh‖₂ / ‖h‖₂
///   acceleration = ‖Δq̈‖₂ / ‖q̈‖₂
#include <cstdint>
#include <random>
#include <string>

#include "engine/plant.h"
#include "model/five_link_model.h"

namespace fivelink::engine {

struct CrossCheckErrors {
  double mass_matrix = 0.0, bias = 0.0, acceleration = 0.0;
  double max() const;
};

/// MuJoCo quantities in analytic coordinates at one state (for tests/CLI).
struct EngineDynamics {
  model::Mat7 M = model::Mat7::Zero();
  model::Vec7 h = model::Vec7::Zero();
  model::Vec7 qdd = model::Vec7::Zero();  ///< under the torques passed in
};

/// Copy of `plant` prepared for comparisons with the analytic model: contacts
/// off, muwu2004 feet massless (mass = inertia = 0, ankle armature 1), so its
/// 7 body DOFs are exactly the massless-foot robot. Throws if any DOF has
/// damping or frictionloss.
Plant preparedForCrossCheck(const Plant& plant);

class DynamicsCrossCheck {
 public:
  /// `plant` is copied and prepared (contacts off, massless feet);
  /// `analytic` is the parameter set of the analytic side (perturb it to see
  /// the check fail). Throws std::invalid_argument if the gravities differ.
  DynamicsCrossCheck(const Plant& plant, const model::PhysicalParams& analytic);

  /// MuJoCo M, h and q̈ (under τ) mapped to analytic coordinates at state s.
  /// Throws std::runtime_error if MuJoCo raised any warning.
  EngineDynamics engine(const model::FloatingState& s, const model::Vec5& tau_joint);
  /// Analytic counterparts.
  EngineDynamics analytic(const model::FloatingState& s, const model::Vec5& tau_joint) const;
  CrossCheckErrors compare(const model::FloatingState& s, const model::Vec5& tau_joint);

  const Plant& plant() const { return plant_; }
  const model::FiveLinkModel& model() const { return model_; }

 private:
  Plant plant_;
  model::FiveLinkModel model_;
};

/// Random state for the check (seeded by the caller's rng): θ around a walking
/// posture (0.1, −0.1, 0, π+0.2, π−0.1) ± 0.6 rad, θ̇ ∈ ±3 rad/s, base position
/// x ∈ ±1 m, y ∈ ±0.1 m, base velocity ∈ ±1 m/s; stance leg as given.
model::FloatingState randomCheckState(std::mt19937_64& rng, model::Leg stance);
/// Random joint torques: τ1..τ4 ∈ ±50 N·m, τ0 ∈ ±20 N·m if with_ankle else 0.
model::Vec5 randomCheckTorques(std::mt19937_64& rng, bool with_ankle);

struct CrossCheckReport {
  std::string model;
  std::string mjcf;  ///< the user MJCF checked ("" = the plant generated from the robot file)
  int samples = 0;
  std::uint64_t seed = 0;
  CrossCheckErrors max;  ///< maxima over the samples (both stance legs)
};

/// The `fivelink check-dynamics` computation: `samples` random states and
/// torques (stance leg alternating). The analytic side is the robot file
/// `params_name` (a name under models/robots/ or a path), or
/// `analytic_override` if given. The engine side is the rigid plant generated
/// from that robot file, or the MJCF file `mjcf_path` if it is not empty (a
/// user's own plant, engine/plant.h naming): then the errors measure how far
/// that MJCF's dynamics are from the robot file's. Contact parameters are
/// irrelevant with contacts off.
CrossCheckReport runDynamicsCrossCheck(const std::string& params_name, int samples,
                                       std::uint64_t seed,
                                       const model::PhysicalParams* analytic_override = nullptr,
                                       const std::string& mjcf_path = "");

}  // namespace fivelink::engine
