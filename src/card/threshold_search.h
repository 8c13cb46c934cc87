#pragma once
/// The threshold of one family: bracketing, then bisection (no grid).
///
/// A family's value v is harder the larger it is (kLarger: a push, a
/// delay) or the smaller (kSmaller: a torque limit, a friction
/// coefficient). `probe(v)` runs the walk at v and says whether it
/// survived. The search:
///  1. probes `start`; if it survives, steps harder (×2 for kLarger, ÷2
///     for kSmaller, clamped to the range) until a probe fails or the
///     hardest end of the range survives; if it fails, steps easier (the
///     inverse) until a probe survives or the easy end `easiest` is
///     reached, which counts as survived without a probe (the caller has
///     run the undisturbed walk there);
///  2. bisects the bracket (last pass, first fail) at its arithmetic
///     midpoint until |fail − pass| <= max(rel·|pass|, abs_resolution),
///     or until the midpoint snaps onto an end (a value grid, e.g. whole
///     control periods);
///  3. probes one value past the first fail (one more bracketing step
///     harder), so that a pass above a fail can show: such a family is
///     flagged non-monotone, its threshold still the bisection's.
/// The threshold is the last pass (the largest survived for kLarger, the
/// smallest for kSmaller).
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fivelink::card {

enum class Harder { kLarger, kSmaller };

struct SearchSpec {
  Harder harder = Harder::kLarger;
  double start = 1.0;
  double lo = 0.0, hi = 1.0;  ///< the values the family may take
  double easiest = 0.0;       ///< the undisturbed end (0 for kLarger)
  double rel_resolution = 0.05;
  double abs_resolution = 0.0;
  /// The value actually applied for a requested one (a grid); identity if empty.
  std::function<double(double)> snap;
};

struct Probe {
  double value = 0.0;
  bool survived = false;
  std::string role;  ///< "bracket", "bisect" or "check"
};

struct SearchResult {
  std::vector<Probe> probes;        ///< in the order they ran
  std::optional<double> last_pass;  ///< the threshold; nullopt if only the easy end survived
  std::optional<double> first_fail; ///< nullopt: the hardest end of the range survived
  bool monotone = true;             ///< no pass harder than a fail among the probes
  bool resolved = false;            ///< the bracket is within the resolution (or on the grid)
};

/// Runs the search; `probe` is called once per value, in order.
SearchResult searchThreshold(const SearchSpec& spec, const std::function<bool(double)>& probe);

/// True if a is strictly harder than b.
bool harderThan(Harder h, double a, double b);

}  // namespace fivelink::card
