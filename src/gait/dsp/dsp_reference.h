#pragma once
/// Reference trajectories p_d(t) = (x_h, y_h, θ3) for the double support
/// phase of seed 000 (§IV). The seed takes its reference from the authors'
/// earlier paper [12], which we do not have; these are designed from the
/// stated figures (docs/conventions.md "Reference gait and stated
/// figures"): step 0.68 m, DSP 0.1 s, hip speed ≈ 1 m/s,
/// trunk nearly upright, C² in time.
///
/// Frame: hip position relative to the LEADING foot (the chain base), x
/// forward, y up (m); θ3 absolute torso angle from the upward vertical (rad,
/// positive leaning forward). The rear foot sits at (L, 0), L = −step.
/// Evaluation is allocation-free.
#include <memory>
#include <string>

#include "model/dsp_model.h"

namespace fivelink::gait {

using model::DspReferencePoint;
using model::Vec3;

/// Quintic x(t) on [0, T] from position/velocity/acceleration at both ends.
class Quintic {
 public:
  Quintic() = default;
  /// Throws std::invalid_argument if T is not finite and > 0.
  Quintic(double T, double x0, double v0, double a0, double x1, double v1, double a1);
  /// Position, velocity, acceleration at t (t outside [0, T] evaluates the
  /// polynomial itself, no clamping).
  void eval(double t, double& x, double& v, double& a) const;

 private:
  double c_[6] = {0, 0, 0, 0, 0, 0};
};

/// Interface shared by the DSP references.
class DspReference {
 public:
  virtual ~DspReference() = default;
  /// p_d, ṗ_d, p̈_d at time t ∈ [0, duration()] (s).
  virtual DspReferencePoint at(double t) const = 0;
  virtual double duration() const = 0;
  /// Signed rear-foot offset L (m) of seed 000 eq. (1), negative.
  virtual double footOffset() const = 0;
};

/// One DSP of walking: each coordinate a quintic between boundary states.
struct DspStepParams {
  double step = 0.68;        ///< m, foot separation, (0.1, 1.2)
  double duration = 0.1;     ///< s, DSP length, (0, 2]
  // Boundary states, hip relative to the leading foot.
  Vec3 p0{-0.39, 0.480, 0.05};   ///< start (m, m, rad)
  Vec3 dp0{1.0, -0.10, -0.30};   ///< start rates (m/s, m/s, rad/s)
  Vec3 p1{-0.29, 0.480, 0.02};   ///< end
  Vec3 dp1{1.0, 0.10, -0.30};    ///< end rates
  Vec3 ddp0 = Vec3::Zero();      ///< start accelerations
  Vec3 ddp1 = Vec3::Zero();      ///< end accelerations
};

class DspStepReference final : public DspReference {
 public:
  explicit DspStepReference(const DspStepParams& params = {});
  DspReferencePoint at(double t) const override;
  double duration() const override { return params_.duration; }
  double footOffset() const override { return -params_.step; }
  const DspStepParams& params() const { return params_; }

 private:
  DspStepParams params_;
  Quintic q_[3];
};

/// "DSP regulation" (a standing test, not in seed 000): starting at rest at `centre`, a weight
/// shift back and forth between the feet with hip-height and trunk
/// variations:
///   g(t) = ( A_x sin ω_x t,
///           −B sin² ω_x t + A_y sin ω_y t,
///            A_θ sin ω_θ t ),            ω = 2π / period
///   p_d(t) = centre + e(t) g(t),  e = quintic smoothstep over [0, ramp]
/// so p_d(0) = centre with ṗ_d = p̈_d = 0. The hip drops by B when it is over
/// either foot, which keeps both legs inside their reach.
struct DspRegulationParams {
  double step = 0.68;                    ///< m, foot separation
  double duration = 3.0;                 ///< s, (0, 60]
  double ramp = 0.5;                     ///< s, envelope rise, (0, duration]
  Vec3 centre{-0.34, 0.480, 0.03};       ///< m, m, rad
  double shift_amplitude = 0.08;         ///< A_x, m
  double shift_period = 1.5;             ///< s
  double dip = 0.035;                    ///< B, m
  double height_amplitude = 0.008;       ///< A_y, m
  double height_period = 0.6;            ///< s
  double trunk_amplitude = 0.08;         ///< A_θ, rad
  double trunk_period = 2.0;             ///< s
};

class DspRegulationReference final : public DspReference {
 public:
  explicit DspRegulationReference(const DspRegulationParams& params = {});
  DspReferencePoint at(double t) const override;
  double duration() const override { return params_.duration; }
  double footOffset() const override { return -params_.step; }
  const DspRegulationParams& params() const { return params_; }

 private:
  DspRegulationParams params_;
};

/// "step" (DspStepReference, defaults) or "regulation" (defaults). Throws
/// std::invalid_argument naming the allowed values otherwise.
std::unique_ptr<DspReference> makeDspReference(const std::string& name);

/// Largest hip–foot distance (m) over either leg, sampled every dt along the
/// reference, and the smallest margin to the leg length (m) of `model`.
struct DspReachReport {
  double max_lead_distance = 0.0, max_rear_distance = 0.0;
  double min_margin = 0.0;  ///< min over t of (leg length − distance), m
};
DspReachReport checkReach(const DspReference& ref, const model::DspModel& model, double dt);

}  // namespace fivelink::gait
