#pragma once
/// Reduced double-support-phase (DSP) model of seed 000, eqs. (1)–(13).
///
/// Chain base b = LEADING foot at the origin, free end e = REAR foot
/// (docs/conventions.md "Which foot is the chain base"). Both feet planted:
///   Φ(θ) = (x_e − x_b − L, y_e − y_b) = 0                          (1)
///   D θ̈ + H = Jᵀ λ + T,   H = C(θ,θ̇)θ̇ + G(θ)                      (2a)
/// L (m) is the signed offset of the rear foot from the leading foot,
/// negative when walking toward +x (|L| = 0.68 m in the seed). λ ∈ R² is the
/// ground force ON THE REAR FOOT, world frame (N, x forward, y up); T ∈ R⁵ is
/// the generalised force on the absolute angles (N·m), T = S τ_joint with
/// S = jointTorqueMap().
/// Reduced coordinates p = (x_h, y_h, θ3) (m, m, rad), hip relative to the
/// leading foot:                                                   (3)
///   ṗ = R θ̇ (4),  [R; J] θ̇ = [ṗ; 0] (8),
///   [p̈; 0] = S_a [ṗ; 0] + S_b (T − H) + S_c λ                       (11)
///   p̈ = B ṗ + C (T − H)                                            (13)
///   λ = −S_c2⁻¹ (S_a21 ṗ + S_b2 (T − H))                            (12b)
/// Every function is Eigen fixed-size and allocation-free.
#include "model/chain_model.h"
#include "model/types.h"

namespace fivelink::model {

using Mat3 = Eigen::Matrix<double, 3, 3>;
using Mat35 = Eigen::Matrix<double, 3, 5>;
using Mat53 = Eigen::Matrix<double, 5, 3>;
using Mat32 = Eigen::Matrix<double, 3, 2>;
using Mat52 = Eigen::Matrix<double, 5, 2>;
using Mat23 = Eigen::Matrix<double, 2, 3>;

/// Desired reduced coordinates at one instant: p_d (m, m, rad), ṗ_d, p̈_d.
struct DspReferencePoint {
  Vec3 p = Vec3::Zero();
  Vec3 dp = Vec3::Zero();
  Vec3 ddp = Vec3::Zero();
};

/// All matrices of eqs. (1)–(13) at one state (θ, θ̇), in one pass.
struct DspTerms {
  Vec3 p = Vec3::Zero();         ///< (3), m, m, rad
  Vec3 dp = Vec3::Zero();        ///< R θ̇ (4)
  Vec2 phi = Vec2::Zero();       ///< Φ (1), m
  Vec2 dphi = Vec2::Zero();      ///< J θ̇ (6), m/s
  Mat35 R = Mat35::Zero();       ///< ∂p/∂θ (4)
  Mat35 Rdot = Mat35::Zero();    ///< Ṙ (5)
  Mat25 J = Mat25::Zero();       ///< ∂Φ/∂θ (6), = rear-foot Jacobian
  Mat25 Jdot = Mat25::Zero();    ///< J̇ (7)
  Mat5 RJ = Mat5::Zero();        ///< [R; J] (8)
  Mat5 D = Mat5::Zero();         ///< (A1), kg·m²
  Vec5 H = Vec5::Zero();         ///< C(θ,θ̇)θ̇ + G (A2)+(A3), N·m
  Mat5 Sa = Mat5::Zero();        ///< [Ṙ; J̇][R; J]⁻¹ (11)
  Mat5 Sb = Mat5::Zero();        ///< [R D⁻¹; J D⁻¹] (11)
  Mat52 Sc = Mat52::Zero();      ///< [R D⁻¹ Jᵀ; J D⁻¹ Jᵀ] (11)
  Mat3 B = Mat3::Zero();         ///< S_a11 − S_c1 S_c2⁻¹ S_a21 (13), 1/s
  Mat35 C = Mat35::Zero();       ///< S_b1 − S_c1 S_c2⁻¹ S_b2 (13)
  Mat2 Sc2inv = Mat2::Zero();    ///< S_c2⁻¹
};

/// Solution of the full constrained system (KKT form of (2)):
///   [D  −Jᵀ][θ̈]   [T − H          ]
///   [J   0 ][λ] = [−J̇θ̇ − 2ω Jθ̇ − ω² Φ]   (ω = Baumgarte rate, 0 = exact (7))
struct DspKktSolution {
  Vec5 ddtheta = Vec5::Zero();   ///< rad/s²
  Vec2 lambda = Vec2::Zero();    ///< rear-foot ground force, N, world
};

/// Ground forces on both feet (world frame, N) for a DSP state and T.
struct DspFootForces {
  Vec2 lead = Vec2::Zero();      ///< on the leading foot (chain base b)
  Vec2 rear = Vec2::Zero();      ///< on the rear foot (= λ)
};

class DspModel {
 public:
  /// `L` (m): rear-foot offset, finite with 0.05 ≤ |L| ≤ leg reach sum,
  /// else std::invalid_argument.
  DspModel(const ChainModel& chain, double L);

  const ChainModel& chain() const { return chain_; }
  double L() const { return L_; }
  /// Leading-leg (l1 + l2) and rear-leg (l4 + l5) lengths, m.
  double leadLegLength() const;
  double rearLegLength() const;

  // ---- kinematics, eqs. (1), (3)–(8) -------------------------------------
  Vec3 p(const Vec5& theta) const;                           ///< (3)
  Mat35 R(const Vec5& theta) const;                          ///< (4)
  Vec3 RdotQdot(const Vec5& theta, const Vec5& dtheta) const;  ///< Ṙθ̇ (5)
  Vec2 phi(const Vec5& theta) const;                         ///< (1), m
  Mat25 J(const Vec5& theta) const;                          ///< (6)
  Vec2 JdotQdot(const Vec5& theta, const Vec5& dtheta) const;  ///< J̇θ̇ (7)
  Mat5 RJ(const Vec5& theta) const;                          ///< [R; J] (8)
  /// 2-norm condition number of [R; J] (σ_max/σ_min). Large near a straight
  /// knee (the hip leaves the reachable set).
  double conditionNumber(const Vec5& theta) const;

  /// θ̇ = [R; J]⁻¹ [ṗ; 0] (8), rad/s.
  Vec5 dthetaFromDp(const Vec5& theta, const Vec3& dp) const;
  /// θ̈ = [R; J]⁻¹ ([p̈; 0] − [Ṙθ̇; J̇θ̇]) (9), rad/s².
  Vec5 ddthetaFromDdp(const Vec5& theta, const Vec5& dtheta, const Vec3& ddp) const;

  /// Inverse kinematics (3) + (1): θ such that p(θ) = p, Φ(θ) = 0, with both
  /// knees bent the physical way (knee ahead of the hip–foot line; engine
  /// knee angles θ1 − θ2 > 0 and θ5 − θ4 > 0). θ4, θ5 are returned in (0, 2π).
  /// Throws std::runtime_error naming the leg when the hip is out of reach.
  Vec5 inverseKinematics(const Vec3& p) const;
  /// As inverseKinematics(), but first lowers y_h, if needed, until each leg
  /// spans at most `max_reach_fraction` ∈ (0.5, 1) of its length (the
  /// nearest reachable hip straight below p). Throws std::runtime_error when
  /// no height works (|x_h − x_foot| too large). For targets that a model
  /// with shorter (estimated) legs cannot reach.
  Vec5 inverseKinematicsClamped(const Vec3& p, double max_reach_fraction = 0.98) const;
  /// Distance hip → leading foot and hip → rear foot (m) for a hip position.
  Vec2 hipToFootDistances(const Vec2& hip) const;

  // ---- dynamics, eqs. (2), (10)–(13) --------------------------------------
  /// Every matrix of (1)–(13) at (θ, θ̇). θ̇ should satisfy J θ̇ = 0.
  DspTerms terms(const Vec5& theta, const Vec5& dtheta) const;
  /// p̈ = B ṗ + C (T − H) (13), with ṗ = terms.dp.
  static Vec3 ddp(const DspTerms& terms, const Vec5& T);
  /// λ = −S_c2⁻¹ (S_a21 ṗ + S_b2 (T − H)) (12b), N, rear foot, world.
  static Vec2 lambda(const DspTerms& terms, const Vec5& T);
  /// Full constrained dynamics (KKT form of (2)); baumgarte_rate ω ≥ 0 (1/s).
  DspKktSolution solveKkt(const Vec5& theta, const Vec5& dtheta, const Vec5& T,
                          double baumgarte_rate = 0.0) const;
  /// Ground forces on both feet. Lead foot from the linear-momentum balance
  /// F_lead + λ − m_t g ŷ = m_t (J_G θ̈ + J̇_G θ̇), θ̈ and λ from solveKkt.
  DspFootForces footForces(const Vec5& theta, const Vec5& dtheta, const Vec5& T) const;

 private:
  ChainModel chain_;
  double L_;
};

}  // namespace fivelink::model
