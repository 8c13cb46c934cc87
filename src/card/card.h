#pragma once
/// The robustness card of one controller on one scenario (docs/card.md):
/// for each family (card_family.h) the threshold at which the walk stops
/// surviving, by bracketing and bisection (threshold_search.h), every probe
/// recorded so that any one can be rerun. Families run in parallel
/// (common::parallelFor); a family's probes run one after another.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include "config/toml_reader.h"

#include "card/card_family.h"
#include "harness/run/session.h"

namespace fivelink::card {

/// Bad card input (an unknown family, a --set that fits no family): one line.
struct CardError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The keys every family's scenario gets before its own (overridable).
inline constexpr int kCardMaxSteps = 30;
/// s: about three times the 17-21 s that 30 touchdowns take on the committed
/// gaits, so that a probe settling on a slower cycle is not failed by the
/// clock (a family measures its disturbance, not the walking speed); a
/// probe without 30 touchdowns by then has all but stalled.
inline constexpr double kCardDuration = 60.0;
/// The relative ζ0 band of "re-converged" (the convergence front's 2 %).
inline constexpr double kCardTolerance = 0.02;

struct CardOptions {
  std::string scenario;            ///< the base scenario file
  std::string controller_type;     ///< "" = the scenario's controller.type
  std::vector<std::string> families;  ///< empty = every family
  /// --set KEY=VALUE, in order (VALUE as TOML: 1.5, true, "text" or bare text).
  std::vector<std::pair<std::string, std::string>> sets;
  int jobs = 2;
  std::string out_dir;             ///< "" = no files
  /// Builds the controller instead of controller.type (a Python controller).
  harness::ControllerSource controller;
  std::string controller_label;    ///< the card's controller name ("" = the type)
  /// A reference card (its card.json) the bars of card.png are normalised to;
  /// null = the card itself.
  nlohmann::json reference;
  bool plot = true;
};

/// Runs the card; with out_dir writes OUT/card.json, OUT/card.png and
/// OUT/families/NAME.toml (each family's scenario without its swept keys).
/// Throws CardError or harness::ScenarioError (naming file and key) before
/// any run when an input is bad.
nlohmann::json scoreCard(const CardOptions& options);

/// The table printed by `fivelink score`.
std::string cardTable(const nlohmann::json& card);

/// One family's scenario table as the card builds it (base, --controller,
/// card keys, the family's entries and fixed keys, --set), before the
/// swept value: exposed for tests and to rerun one probe.
toml::table familyTable(const CardOptions& options, const Family& family);

/// A probe's outcome under the card's survival rule (docs/card.md).
struct ProbeOutcome {
  std::string status, fall_category;
  int steps = 0;
  bool survived = false;
  std::optional<int> steps_to_recover;  ///< touchdowns until back in the band
  std::string reason;                   ///< why it did not survive ("" if it did)
  /// The run's audit quantities outside their band (summary.json metrics.audit.outside).
  std::vector<std::string> audit_outside;
};

/// The undisturbed walk of a family: its ζ0 sequence and fixed point.
struct Undisturbed {
  std::vector<double> zeta0;
  std::optional<double> fixed;
  std::vector<double> x_touchdown;
  ProbeOutcome outcome;
};

/// Runs `table` with `keys` set (the family's source is `source`), judged by
/// the family's rule against `undisturbed` (unused for kOwnCycle, and for
/// the undisturbed run itself pass nullptr).
ProbeOutcome runProbe(const toml::table& table, const KeyValues& keys, const std::string& source,
                      const Family& family, const Undisturbed* undisturbed,
                      const harness::ControllerSource& controller, std::vector<double>* zeta0 = nullptr,
                      std::vector<double>* x_touchdown = nullptr);

/// The undisturbed probe of a family table (its entries dropped for the
/// families that need it), with the fixed point of a surviving walk.
Undisturbed runUndisturbed(const toml::table& family_table, const Family& family, const std::string& source,
                           const harness::ControllerSource& controller);

/// Reruns the probe of `family_json` (one entry of card["families"]) at the
/// recorded `value` from the card's own inputs: its outcome.
ProbeOutcome rerunProbe(const CardOptions& options, const nlohmann::json& family_json, double value);

}  // namespace fivelink::card
