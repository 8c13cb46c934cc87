#pragma once
/// The values of a sweep grid axis {from, to, count}, as the decimals a
/// person writes. Value i is from + i·(to − from)/(count − 1) rounded to D
/// decimals, D being the fewest decimals (at least those of `from` and `to`,
/// at most 6 more) at which the step is exact; each value is the double
/// nearest that decimal. If the step is no such decimal (e.g. 1/3), or the
/// numbers are too large for exact decimal arithmetic, the plain linspace is
/// used. The first value is `from` and the last is `to` exactly.
#include <cstdint>
#include <vector>

namespace fivelink::harness {

std::vector<double> decimalGrid(double from, double to, int64_t count);

/// The fewest decimals d (0..17) with which "%.{d}f" of v reads back as v; -1 if none.
int decimalsOf(double v);

}  // namespace fivelink::harness
