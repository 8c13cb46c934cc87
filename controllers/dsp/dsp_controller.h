#pragma once
/// Common interface of the double-support-phase (DSP) controllers: the
/// sliding-mode law of seed 000 §III and two baselines.
///
/// Every controller maps a measurement of the DSP state and a reference point
/// p_d(t) = (x_h, y_h, θ3) to the generalised force T ∈ R⁵ on the absolute
/// angles (N·m) and to the five engine joint torques τ_joint = S⁻¹ T
/// (leading ankle, leading knee, leading hip, rear hip, rear knee; see
/// model::jointTorqueMap()). The rear ankle is passive.
/// Controllers use an ESTIMATED model φ̂ = (1 + E)φ (seed 000 §III), given
/// at construction as a model::DspModel. Their only memory is the explicit
/// DspControllerState; compute() is const and allocation-free.
#include <memory>
#include <string>

#include "model/dsp_model.h"

namespace fivelink::controllers {

using model::DspReferencePoint;
using model::Mat5;
using model::Vec3;
using model::Vec5;

/// What a DSP controller reads from the plant (seed 000 §III assumption 2:
/// the state is measured). Chain rooted at the LEADING foot.
struct DspMeasurement {
  Vec5 theta = Vec5::Zero();   ///< absolute link angles, rad
  Vec5 dtheta = Vec5::Zero();  ///< rad/s
  Vec3 p = Vec3::Zero();       ///< measured (x_h, y_h) relative to the leading foot (m), θ3 (rad)
  Vec3 dp = Vec3::Zero();      ///< m/s, m/s, rad/s
};

/// Controller memory, owned by the caller: the integral ∫₀ᵗ e dτ of the
/// reduced-coordinate error e = p − p_d (m·s, m·s, rad·s) of eq. (14).
struct DspControllerState {
  Vec3 integral_e = Vec3::Zero();
};

struct DspControlOutput {
  Vec5 T = Vec5::Zero();          ///< generalised force on θ, N·m
  Vec5 tau_joint = Vec5::Zero();  ///< engine joint torques S⁻¹ T, N·m
  Vec3 e = Vec3::Zero();          ///< p − p_d
  Vec3 de = Vec3::Zero();         ///< ṗ − ṗ_d
  Vec3 s = Vec3::Zero();          ///< sliding variable (14) (zero for the baselines)
};

class DspController {
 public:
  virtual ~DspController() = default;
  virtual std::string name() const = 0;
  /// Prepare `state` for a run starting at measurement m, reference r.
  /// Default: ∫e = 0.
  virtual void reset(const DspMeasurement& m, const DspReferencePoint& r,
                     DspControllerState& state) const;
  /// One control step of length dt (s) (zero-order hold): returns the torques
  /// for [t, t + dt) and advances state.integral_e by e·dt.
  virtual DspControlOutput compute(const DspMeasurement& m, const DspReferencePoint& r, double dt,
                                   DspControllerState& state) const = 0;
};

/// Measurement from a floating state whose chain base is the LEADING foot
/// (s.stance = leading leg): θ, θ̇ as given; p = (hip − base foot, θ3) and
/// ṗ = R θ̇ on `geometry` (the plant's own link lengths, i.e. the true
/// model; the base velocity is ignored, the foot is planted).
DspMeasurement measureDsp(const model::FloatingState& s, const model::DspModel& geometry);

/// The output of one step with its tracking errors e = p − p_d, ė = ṗ − ṗ_d
/// filled in (the start of every DspController::compute).
DspControlOutput trackingErrors(const DspMeasurement& m, const DspReferencePoint& r);

/// The end of every DspController::compute: τ_joint = S⁻¹ T from out.T, and
/// ∫e advanced by e·dt (state of the integral surface (14); diagnostics for
/// the baselines).
void finishStep(DspControlOutput& out, double dt, DspControllerState& state);

/// Joint torques from generalised forces, τ_joint = S⁻¹ T (S = jointTorqueMap()).
Vec5 jointTorquesFromGeneralised(const Vec5& T);

/// Ĉ⁻ = Ĉᵀ (Ĉ Ĉᵀ)⁻¹, the torque-distribution pseudo-inverse of seed 000
/// below (17); Ĉ is 3×5, the result 5×3.
model::Mat53 pseudoInverse(const model::Mat35& C);

}  // namespace fivelink::controllers
