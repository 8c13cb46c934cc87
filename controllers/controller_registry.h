#pragma once
/// Registry of controller types. Each controller type is registered from its
/// own .cc file in controllers/ with FIVELINK_REGISTER_CONTROLLER: a name
/// (the scenario's controller.type), a one-line summary, the
/// [controller.options] keys it declares and a builder. The harness checks a
/// scenario's options against the declared keys (type, range, allowed values,
/// unknown keys), writes their resolved values into scenario.resolved.toml and
/// documents them per type in docs/scenarios.md.
///
/// A builder sees model-side inputs only (BuildInputs): the believed robot,
/// the true plant model for evaluation facts, the gait start, the initial
/// state, the run's duration and the resolved options. It never sees the
/// simulation engine. What it hands the harness for evaluation goes into the
/// type-keyed list ControllerBuild::evaluation (controllers/evaluation_facts.h).
/// This header depends on controllers/, src/config (the key row),
/// src/model and src/gait only.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "config/key_spec.h"
#include "controllers/controller.h"
#include "controllers/evaluation_facts.h"
#include "gait/gait_start.h"
#include "model/five_link_model.h"

namespace fivelink::controllers {

/// What a builder returns.
struct ControllerBuild {
  std::unique_ptr<Controller> controller;
  model::FloatingState initial;  ///< state the run starts from
  /// Model-side facts for the harness's evaluation (never used to control),
  /// one per type, e.g. the walking controllers' GaitFixedPoint
  /// (controllers/walking/gait_fixed_point.h) and law (40)'s TimeScaleReplay
  /// (controllers/walking/time_scale_replay.h). Empty for a controller with none.
  EvaluationFacts evaluation;
  /// The value the builder gave each number option left at an input-
  /// dependent default (std::monostate, e.g. pd_walk's sdot = the gait's
  /// sdot0): scenario.resolved.toml writes them, so that it holds every key.
  std::map<std::string, double> derived_options;
};

/// A set-up error of a builder; the harness reports it as a scenario error.
struct BuildError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// ---------------------------------------------------------------- options

/// A declared [controller.options] key is a row of the one key type of every
/// key table (config/key_spec.h): name (the leaf), type, unit, range,
/// default and meaning. The harness reads, checks, resolves and documents it
/// as it does a scenario key.
using OptionKey = config::KeySpec;
using OptionType = config::KeyType;
/// An option's value; monostate = none (a derived default).
using OptionValue = config::KeyValue;

/// The rows of OptionKey, in the argument order of a controller file.
OptionKey numberOption(std::string key, double fallback, double lo, double hi, std::string unit,
                       std::string meaning, bool lo_open = false);
OptionKey integerOption(std::string key, int64_t fallback, int64_t lo, int64_t hi, std::string meaning);
OptionKey boolOption(std::string key, bool fallback, std::string meaning);
OptionKey stringOption(std::string key, std::string fallback, std::vector<std::string> allowed,
                       std::string meaning);
/// `fallback` empty = derived default, described by `default_doc`.
OptionKey numbersOption(std::string key, std::vector<double> fallback, size_t count, double lo, double hi,
                        std::string unit, std::string meaning, std::string default_doc = "");

/// The resolved options of one run: every declared key's value (the
/// scenario's, else the default), checked by the harness against the
/// declarations before the builder runs.
class Options {
 public:
  double number(const std::string& key) const;
  int64_t integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  const std::string& string(const std::string& key) const;
  /// kNumberList; empty for a derived default that was not given.
  const std::vector<double>& numbers(const std::string& key) const;
  /// Whether the scenario sets the key.
  bool given(const std::string& key) const { return given_.count(key) > 0; }
  /// "FILE:LINE: key 'controller.options.k'" for a builder's messages.
  std::string where(const std::string& key) const;

  void set(const std::string& key, OptionValue v, bool given, std::string where);
  const std::map<std::string, OptionValue>& values() const { return values_; }

 private:
  const OptionValue& at(const std::string& key) const;
  std::map<std::string, OptionValue> values_;
  std::set<std::string> given_;
  std::map<std::string, std::string> where_;
};

// ---------------------------------------------------------------- builders

/// Everything a builder may use: the model side of the scenario only.
struct BuildInputs {
  const model::FiveLinkModel& believed;  ///< the controller's (possibly wrong) model
  /// The plant's model (plant.robot with plant.scale), for evaluation facts
  /// only (e.g. ζ0* of the gait), never to control.
  const model::FiveLinkModel& truth;
  /// The robot file of the plant (plant.robot: name or path) and its unscaled model.
  std::string robot;
  const model::FiveLinkModel& robot_nominal;
  /// The robot has actuated ankles with flat feet (muwu2004); otherwise point
  /// feet with passive ankles (dehghani).
  bool actuated_ankles = false;
  /// [initial]'s "start on this gait": initial.gait (loaded, or nullptr) and
  /// initial.zeta_scale (gait/gait_start.h).
  gait::GaitStart gait_start;
  model::FloatingState initial;          ///< from [initial]
  /// "FILE:LINE: key 'initial.theta'" (resp. 'initial.dtheta') when the
  /// scenario sets the key, else "" (startOnOwnState() refuses a given one).
  std::string theta_where, dtheta_where;
  double duration = 0.0;                 ///< stop.duration, s
  std::string duration_where;            ///< "FILE:LINE: key 'stop.duration'"
  std::string source;                    ///< the scenario file
  const Options& options;                ///< resolved [controller.options]
};

using Builder = std::function<ControllerBuild(const BuildInputs&)>;

/// The one-line refusal of a given initial.theta / initial.dtheta by a
/// controller that starts from its own state: "WHERE: WHO starts HOW, never
/// at a given initial.theta/initial.dtheta; remove the key (INSTEAD)", or ""
/// when neither key is set (the *_where of BuildInputs / InitialSpec).
std::string initialStateRefusal(const std::string& theta_where, const std::string& dtheta_where,
                                const std::string& who, const std::string& how, const std::string& instead);

/// A builder's start on its own state x0 (its gait, its reference): throws
/// BuildError with initialStateRefusal() when the scenario sets
/// initial.theta or initial.dtheta; else b.initial = in.initial at x0 with the
/// base at rest. `type` is the controller.type.
void startOnOwnState(ControllerBuild& b, const BuildInputs& in, const model::ChainState& x0, const std::string& type,
                     const std::string& how, const std::string& instead);

struct ControllerType {
  std::string name;     ///< controller.type
  std::string summary;  ///< one line for the docs
  std::vector<OptionKey> options;
  Builder build;
  /// Registered from a file that controllers/CMakeLists.txt lists as built-in
  /// (compiled with FIVELINK_BUILTIN_CONTROLLER). Any other registering file,
  /// a user's own, gives a type that runs like the built-ins but stays out of
  /// the generated docs and the tests' lists of known types.
  bool builtin = false;
  std::string source_file;  ///< name of the registering .cc file, without its folder (a built-in's: below controllers/)
};

/// Every registered type, by name.
const std::map<std::string, ControllerType>& controllerRegistry();
/// Names of the built-in types (ControllerType::builtin), sorted.
std::vector<std::string> builtinControllerTypes();
/// nullptr when unknown.
const ControllerType* findControllerType(const std::string& name);
/// Registers a type (used by FIVELINK_REGISTER_CONTROLLER); throws on a
/// duplicate name.
bool registerController(ControllerType type);

}  // namespace fivelink::controllers

#define FIVELINK_CONTROLLER_CONCAT_INNER(a, b) a##b
#define FIVELINK_CONTROLLER_CONCAT(a, b) FIVELINK_CONTROLLER_CONCAT_INNER(a, b)
#ifdef FIVELINK_BUILTIN_CONTROLLER
#define FIVELINK_CONTROLLER_IS_BUILTIN true
#else
#define FIVELINK_CONTROLLER_IS_BUILTIN false
#endif
// The file's name only: the binary must not carry the source folder. A
// built-in's path below controllers/ comes from controllers/CMakeLists.txt.
#if defined(FIVELINK_BUILTIN_CONTROLLER_FILE)
#define FIVELINK_CONTROLLER_SOURCE_FILE FIVELINK_BUILTIN_CONTROLLER_FILE
#elif defined(__FILE_NAME__)
#define FIVELINK_CONTROLLER_SOURCE_FILE __FILE_NAME__
#else
#define FIVELINK_CONTROLLER_SOURCE_FILE ""
#endif
/// FIVELINK_REGISTER_CONTROLLER("name", "summary", {option keys...}, builder);
#define FIVELINK_REGISTER_CONTROLLER(name, summary, options, builder)                       \
  static const bool FIVELINK_CONTROLLER_CONCAT(fivelink_controller_registered_, __LINE__) = \
      ::fivelink::controllers::registerController(::fivelink::controllers::ControllerType{  \
          name, summary, options, builder, FIVELINK_CONTROLLER_IS_BUILTIN, FIVELINK_CONTROLLER_SOURCE_FILE})
