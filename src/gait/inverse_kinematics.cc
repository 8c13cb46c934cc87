#include "gait/inverse_kinematics.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

namespace fivelink::gait {
namespace {

/// Interior angle (rad) at the vertex between side a and the opposite-free
/// side c of a triangle with sides a, b, c (law of cosines).
double triangleAngle(double a, double b, double c, const char* what) {
  const double cosv = (a * a + c * c - b * b) / (2.0 * a * c);
  if (!(cosv >= -1.0 && cosv <= 1.0)) {
    throw std::invalid_argument(
        fmt::format("gait inverse kinematics: {} is out of reach (distance {:.4f} m, "
                    "allowed [{:.4f}, {:.4f}] m)",
                    what, c, std::abs(a - b), a + b));
  }
  return std::acos(cosv);
}

}  // namespace

Vec5 solvePosture(const model::ChainModel& chain, const PostureTarget& target) {
  const auto& l = chain.params().l;
  Vec5 th;
  // Stance leg: foot (origin) -> knee (shank l1) -> hip (thigh l2).
  const Vec2 h = target.hip;
  const double beta = std::atan2(h.x(), h.y());  // foot->hip angle from vertical
  const double alpha = triangleAngle(l[0], l[1], h.norm(), "stance foot-to-hip");
  th(0) = beta + alpha;  // shank leans further forward: knee ahead
  const Vec2 knee = l[0] * Vec2(std::sin(th(0)), std::cos(th(0)));
  th(1) = std::atan2(h.x() - knee.x(), h.y() - knee.y());
  th(2) = target.torso;
  // Swing leg: hip -> knee (thigh l4) -> heel (shank l5).
  const Vec2 r = target.swing_heel - h;
  double gamma = std::atan2(r.x(), r.y());  // ~π: pointing down
  if (gamma < 0.0) gamma += 2.0 * std::numbers::pi;
  const double alpha2 = triangleAngle(l[3], l[4], r.norm(), "hip-to-swing-heel");
  th(3) = gamma - alpha2;  // thigh points further forward: knee ahead
  const Vec2 knee2 = h + l[3] * Vec2(std::sin(th(3)), std::cos(th(3)));
  double t5 = std::atan2(target.swing_heel.x() - knee2.x(), target.swing_heel.y() - knee2.y());
  while (t5 < th(3) - std::numbers::pi) t5 += 2.0 * std::numbers::pi;
  while (t5 > th(3) + std::numbers::pi) t5 -= 2.0 * std::numbers::pi;
  th(4) = t5;
  return th;
}

}  // namespace fivelink::gait
