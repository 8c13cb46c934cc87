#pragma once
/// Registry of observers that need no typed result. Each registers itself
/// from its own .cc file with FIVELINK_REGISTER_OBSERVER: a name (its block
/// in summary.json: "metrics.<name>"), a one-line summary, the samples it
/// subscribes to, the schema entries of its block (key, unit, meaning) and
/// a factory. For every run the session asks each factory, which decides
/// from the scenario, the plant and the controller's signals whether the
/// observer applies (nullptr: it does not); the observers built are handed
/// only the samples they subscribe to and give one ObserverBlock each at the
/// end (observer_block.h). schema.json lists every registered observer's
/// entries, so a new observer is one file and no other file changes.
///
/// The observers with a typed result that sweeps, cards and Python read
/// (contact, tracking, walking, stop rules, the recorders) are members of
/// the session instead.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "engine/plant.h"
#include "harness/config/scenario.h"
#include "harness/core/step_observer.h"
#include "harness/metrics/observer_block.h"
#include "model/five_link_model.h"

namespace fivelink::harness {

/// The samples an observer subscribes to (a bit set). onStart comes to every
/// observer.
enum ObserverSamples : unsigned {
  kControlSamples = 1u << 0,    ///< onControl: each control update
  kStepSamples = 1u << 1,       ///< onStep: each engine step, before its touchdown is handled
  kTouchdownEvents = 1u << 2,   ///< onTouchdown
};

/// What a factory may use to decide and to size its buffers.
struct ObserverInputs {
  const Scenario& scenario;
  const engine::Plant& plant;                              ///< the plant with the scenario's edits
  const model::FiveLinkModel& truth;                       ///< the plant's model (evaluation facts)
  const std::vector<controllers::SignalInfo>& signals;     ///< the controller's signals, in order
  bool walking = false;                                    ///< the controller walks
  long max_engine_steps = 0;                               ///< an upper bound of onStep calls (reserve with it)
};

/// An observer of the registry: a StepObserver that writes one block. The
/// callbacks must not allocate (reserve in the factory).
class RegisteredObserver : public StepObserver {
 public:
  /// Appends the block's leaves (the session has set its name).
  virtual void summarize(ObserverBlock& block) const = 0;
};

using ObserverFactory = std::function<std::unique_ptr<RegisteredObserver>(const ObserverInputs&)>;

/// One schema.json entry of an observer's block: `key` is a leaf's name, or
/// "" for the whole block ("metrics.<name>"), which then covers every leaf.
struct ObserverKey {
  std::string key, unit, meaning;
};

struct ObserverType {
  std::string name;     ///< the block's key under "metrics"
  std::string summary;  ///< one line for the docs
  unsigned samples = 0; ///< ObserverSamples
  std::vector<ObserverKey> keys;
  ObserverFactory make;
  /// Registered from a file compiled with FIVELINK_BUILTIN_OBSERVER (the
  /// harness's own). Any other file, a user's own, gives an observer that
  /// runs like the built-ins but stays out of the generated docs and the
  /// tests' lists of known observers.
  bool builtin = false;
  std::string source_file;  ///< name of the registering .cc file, without its folder
};

/// Every registered observer, by name.
const std::map<std::string, ObserverType>& observerRegistry();
/// The registered observers in the order the session builds them and
/// schema.json lists them: the built-ins by name, then the others by name.
std::vector<const ObserverType*> observerTypesInOrder();
/// Names of the built-ins, sorted.
std::vector<std::string> builtinObserverNames();
/// Registers an observer (used by FIVELINK_REGISTER_OBSERVER); throws
/// std::logic_error on a duplicate or empty name, a name reserved by
/// reserveMetricsNames, no samples or no keys.
bool registerObserver(ObserverType type);
/// Reserves the names of the keys the harness itself writes under "metrics"
/// (the output layer's list: this layer may not include it, so the output
/// layer hands it down from a static initialiser, before main()). Both
/// orders refuse a clash: a later registerObserver of a reserved name
/// throws, and so does this call when an observer of one of `names` is
/// registered already. Either throws std::logic_error, one
/// line naming the observer's file, its name and the harness key.
bool reserveMetricsNames(const std::vector<std::string>& names);

/// The summary.json key of an entry: "metrics.<name>" or "metrics.<name>.<key>".
std::string observerSummaryKey(const ObserverType& type, const ObserverKey& key);

}  // namespace fivelink::harness

#define FIVELINK_OBSERVER_CONCAT_INNER(a, b) a##b
#define FIVELINK_OBSERVER_CONCAT(a, b) FIVELINK_OBSERVER_CONCAT_INNER(a, b)
#ifdef FIVELINK_BUILTIN_OBSERVER
#define FIVELINK_OBSERVER_IS_BUILTIN true
#else
#define FIVELINK_OBSERVER_IS_BUILTIN false
#endif
// The file's name only: the binary must not carry the source folder.
#ifdef __FILE_NAME__
#define FIVELINK_OBSERVER_SOURCE_FILE __FILE_NAME__
#else
#define FIVELINK_OBSERVER_SOURCE_FILE ""
#endif
/// FIVELINK_REGISTER_OBSERVER("name", "summary", samples, factory,
///                            {"leaf", "unit", "meaning"}, ...);
/// (the schema entries last: a macro argument may not hold a braced list).
#define FIVELINK_REGISTER_OBSERVER(name, summary, samples, factory, ...)                         \
  static const bool FIVELINK_OBSERVER_CONCAT(fivelink_observer_registered_, __LINE__) =         \
      ::fivelink::harness::registerObserver(::fivelink::harness::ObserverType{                  \
          name, summary, samples, std::vector<::fivelink::harness::ObserverKey>{__VA_ARGS__}, factory, \
          FIVELINK_OBSERVER_IS_BUILTIN, FIVELINK_OBSERVER_SOURCE_FILE})
