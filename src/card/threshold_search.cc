#include "card/threshold_search.h"

#include <algorithm>
#include <cmath>

namespace fivelink::card {

bool harderThan(Harder h, double a, double b) { return h == Harder::kLarger ? a > b : a < b; }

SearchResult searchThreshold(const SearchSpec& spec, const std::function<bool(double)>& probe) {
  SearchResult r;
  const bool larger = spec.harder == Harder::kLarger;
  auto snap = [&](double v) { return spec.snap ? spec.snap(v) : v; };
  auto clamp = [&](double v) { return snap(std::clamp(v, spec.lo, spec.hi)); };
  const double hardest = larger ? spec.hi : spec.lo;
  auto harder = [&](double v) { return clamp(larger ? v * 2.0 : v / 2.0); };
  // Halving towards 0 ends at the resolution: below it, the undisturbed end.
  const double floor = std::max(spec.abs_resolution, 1e-3 * std::abs(spec.start));
  auto easier = [&](double v) {
    const double e = larger ? v / 2.0 : v * 2.0;
    if (larger && std::abs(e - spec.easiest) < floor) return spec.easiest;
    return harderThan(spec.harder, e, spec.easiest) ? clamp(e) : spec.easiest;
  };
  auto run = [&](double v, const char* role) {
    const bool ok = probe(v);
    r.probes.push_back({v, ok, role});
    return ok;
  };
  // 1. Bracket.
  double v = clamp(spec.start);
  std::optional<double> pass, fail;
  if (run(v, "bracket")) {
    pass = v;
    while (!fail && *pass != hardest) {
      const double next = harder(*pass);
      if (next == *pass) break;
      if (run(next, "bracket")) pass = next;
      else fail = next;
    }
  } else {
    fail = v;
    while (!pass) {
      const double next = easier(*fail);
      if (next == spec.easiest || next == *fail) break;  // the undisturbed end: survived by the caller's run
      if (run(next, "bracket")) pass = next;
      else fail = next;
    }
  }
  // 2. Bisect between the last pass (or the easy end) and the first fail.
  if (fail) {
    double p = pass ? *pass : spec.easiest;
    double f = *fail;
    while (true) {
      const double width = std::abs(f - p);
      if (pass && width <= std::max(spec.rel_resolution * std::abs(p), spec.abs_resolution)) {
        r.resolved = true;
        break;
      }
      if (!pass && width <= std::max(spec.abs_resolution, spec.rel_resolution * std::abs(f))) {
        r.resolved = true;
        break;
      }
      const double mid = snap(0.5 * (p + f));
      if (mid == p || mid == f) {
        r.resolved = true;
        break;
      }
      if (run(mid, "bisect")) {
        p = mid;
        pass = mid;
      } else {
        f = mid;
      }
    }
    fail = f;
    // 3. One value past the first fail.
    const double past = harder(f);
    const bool probed = std::any_of(r.probes.begin(), r.probes.end(), [&](const Probe& q) { return q.value == past; });
    if (past != f && !probed) run(past, "check");
  } else {
    r.resolved = true;  // the hardest end survived: the threshold is the range's end
  }
  r.last_pass = pass;
  r.first_fail = fail;
  for (const Probe& a : r.probes)
    for (const Probe& b : r.probes)
      if (a.survived && !b.survived && harderThan(spec.harder, a.value, b.value)) r.monotone = false;
  return r;
}

}  // namespace fivelink::card
