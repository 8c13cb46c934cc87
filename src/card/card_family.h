#pragma once
/// The families of the robustness card (docs/card.md): what each one sweeps,
/// in which unit, which way is harder, the keys it adds to the scenario and
/// how its value becomes scenario keys.
///
/// A family's scenario is the card's base scenario plus the family's
/// [[disturbance]] entries and fixed dotted keys (all overridable with
/// --set), plus the keys of the swept value. Values are positive
/// magnitudes; the sign (backward, down, lighter) is the family's.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/toml_reader.h"

#include "card/threshold_search.h"
#include "harness/sweep/sweep_spec.h"

namespace fivelink::card {

using KeyValues = std::vector<std::pair<std::string, harness::SweepValue>>;

/// How a surviving walk must end (docs/card.md "Survival").
enum class Recovery {
  kToUndisturbed,  ///< a passing disturbance: ζ0 back within 2 % of the undisturbed fixed point
  kOwnCycle,       ///< a lasting one: ζ0 settles on a cycle of its own (within 2 %)
};

/// One [[disturbance]] entry a family appends: kind, name and its keys.
struct FamilyEntry {
  std::string kind, name;
  KeyValues keys;
};

/// Where a terrain family's terrain begins (`start_key`, m) and the key of
/// its unswept length (`length_key`, m), which the card sets from the
/// undisturbed walk so that the terrain covers the whole probe
/// (card_terrain.h). `ends_ahead`: that length ends ahead of the start in a
/// second edge (an up-step's tread steps down again, a downhill slope drops
/// off); else it lies behind the start (a down-step's platform) or never
/// ends (the uphill plane).
struct TerrainSpan {
  std::string start_key, length_key;
  bool ends_ahead = false;
};

struct Family {
  std::string name;     ///< e.g. "push_forward"
  std::string meaning;  ///< one line: what is swept
  std::string unit;     ///< of the value
  std::string swept;    ///< the dotted key the value drives (the card's "swept key")
  Recovery recovery = Recovery::kOwnCycle;
  SearchSpec search;    ///< start, range, resolution, direction (snap set per table)
  std::vector<FamilyEntry> entries;
  KeyValues fixed;      ///< dotted keys set in every probe of the family
  /// Keys of the undisturbed probe (the family's neutral: no push, no lag,...).
  KeyValues undisturbed;
  /// The undisturbed probe runs without the family's entries (a slope of 0°
  /// or a motor without lag is not a valid entry).
  bool undisturbed_drops_entries = false;
  /// The swept value's keys, given the family's table (after --set), e.g.
  /// the push force from the impulse and the table's push duration.
  std::function<KeyValues(double value, const toml::table& table)> keys;
  /// The value a probe applies for a requested one, given the table (the
  /// delay: whole control periods); empty = identity.
  std::function<double(double value, const toml::table& table)> snap;
  /// The stair families: the riser goes where touchdown 3 of the undisturbed
  /// walk lands unless plant.step.x_start is set with --set.
  bool riser_from_walk = false;
  /// The terrain families' extent (card_terrain.h); empty for the others.
  std::optional<TerrainSpan> terrain;
  /// Part of a card without --families (false: the double-support push,
  /// which only a double-support controller's card names).
  bool in_default = true;
};

/// Every family, in the card's order.
const std::vector<Family>& cardFamilies();
/// The family named `name`, nullptr if none.
const Family* findFamily(const std::string& name);

/// The number at a dotted key of a scenario table (`disturbance.<name>.<key>`
/// addresses the entry named <name>); nullopt if absent or not a number.
std::optional<double> numberAt(const toml::table& table, const std::string& dotted);

/// A run without touchdowns (one double support) holds it when each foot
/// lifts and slips at most this much (mm; the double-support push map's limits).
inline constexpr double kDoubleSupportHoldMm = 2.0;

/// Sensor noise: the rate σ is this many times the angle σ (rad/s per rad).
inline constexpr double kNoiseRateRatio = 10.0;
/// The control rate of the delay family, Hz (overridable: disturbance.rate.rate_hz).
inline constexpr double kDelayControlHz = 1000.0;

}  // namespace fivelink::card
