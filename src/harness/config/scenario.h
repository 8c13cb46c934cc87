#pragma once
/// Scenario files (TOML, scenarios/*.toml): every key has a type, a unit and
/// a range, declared once in the key table (harness/scenario_keys.h), which
/// also generates scenario.resolved.toml and docs/scenarios.md. An unknown
/// key, a wrong type or an out-of-range value throws ScenarioError
/// "FILE:LINE: key 'a.b' = V is outside [lo, hi] unit"; a file without keys
/// throws "FILE: no keys ...". Relative paths follow harness/file_paths.h.
///
/// Loading goes through a config::Table so a sweep can set any dotted key
/// (setKey) before the scenario is parsed and validated.
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/data_paths.h"
#include "config/toml_reader.h"
#include "engine/hunt_crossley.h"
#include "harness/config/disturbance_spec.h"
#include "harness/config/file_paths.h"
#include "harness/config/scenario_error.h"
#include "model/params.h"
#include "model/robot_file.h"
#include "model/types.h"

namespace fivelink::harness {

/// An unexpected box step, unknown to the controller. height > 0: an
/// up-step whose top is `height` above the ground from x_start on; height < 0:
/// a down-step (the robot starts on a platform of |height| ending at x_start).
/// The [plant.step] keys are one spelling of a terrain entry: when enabled,
/// the parse puts a `step` entry named kPlantStepEntry first in
/// Scenario::disturbances, and the run builds its terrain from that entry
/// alone. The keys (not the entry) are what scenario.resolved.toml writes.
struct StepSpec {
  bool enabled = false;
  double x_start = 0.5;  ///< m, [-5, 50]
  double height = 0.02;  ///< m, [-0.1, 0.1], non-zero when enabled
  double length = 5.0;   ///< m, (0, 50]
};

/// The name of the terrain entry that [plant.step] stands for (it cannot
/// clash with a [[disturbance]] name, which has no '.').
inline constexpr const char* kPlantStepEntry = "plant.step";

/// A robot file as the parse read it (the key's check that it loads), kept
/// for the run so that the file is read once: `file` holds for the key's
/// value `name_or_path` only (a Scenario edited after the parse reads again).
struct ReadRobot {
  std::string name_or_path;
  std::shared_ptr<const model::RobotDescription> file;
  /// `file` when it was read for `key`, else nullptr.
  const model::RobotDescription* of(const std::string& key) const {
    return file && key == name_or_path ? file.get() : nullptr;
  }
};

struct PlantSpec {
  /// Robot file: a name under models/robots/ or an absolute path (model/robot_file.h).
  std::string robot = "dehghani";
  ReadRobot robot_read;             ///< `robot` as the parse read it
  std::string contact = "rigid";    ///< rigid | soft | hunt_crossley
  std::string mjcf;                 ///< resolved path of a user MJCF file; "" = generated from `robot`
  StepSpec step;
  std::optional<double> contact_stiffness;  ///< direct solref K (1/s²), [1e2, 1e8]
  std::optional<double> contact_damping;    ///< direct solref B (1/s), [0, 1e5]
  std::optional<double> friction;           ///< sliding μ, [0.001, 5]; the LuGre β on hunt_crossley
  /// Engine timestep opt.timestep (s), [1e-5, 5e-3]; unset = the MJCF's. The
  /// direct solref (−k, −b) and the Hunt-Crossley constants are physical
  /// (1/s², 1/s; N/m^n), so they hold across timesteps.
  std::optional<double> timestep;
  /// Seed 002 eqs. (41)-(42) constants, Table 3 by default; [plant.hunt_crossley],
  /// only with contact = "hunt_crossley".
  engine::HuntCrossleyParams hunt_crossley;
  model::Mismatch scale;  ///< plant mass/inertia/com factors, [0.2, 5]; length fixed at 1
};

struct ControllerSpec {
  std::string type = "passive";        ///< passive | posture_ct | (paper controllers)
  std::string believed_robot;          ///< robot file name or path; defaults to plant.robot
  ReadRobot believed_robot_read;       ///< `believed_robot` as the parse read it
  model::Mismatch mismatch;            ///< model (belief) factors (1+E), [0.2, 5]
  config::Table options;                 ///< controller-specific keys, validated by the factory
  std::map<std::string, uint32_t> option_lines;  ///< source line of each option key
  std::string source;                  ///< file name, for error messages
  std::string type_where;              ///< "FILE:LINE: key 'controller.type'"
};

struct InitialSpec {
  std::string stance = "left";  ///< left | right: the chain-base leg
  model::Vec5 theta = model::Vec5::Zero();   ///< rad, absolute angles
  model::Vec5 dtheta = model::Vec5::Zero();  ///< rad/s
  /// "FILE:LINE: key 'initial.theta'" when the file sets the key, else "":
  /// a controller that starts from its own state refuses a given one.
  std::string theta_where, dtheta_where;
  double base_x = 0.0;                       ///< m, world x of the base foot
  std::string gait;                          ///< optional gait file (start on gait G)
  double zeta_scale = 1.0;                   ///< ζ0 scaled by k, [0.1, 3]
};

struct StopSpec {
  double duration = 2.0;          ///< s, (0, 600]
  int max_steps = 0;              ///< walking steps, 0 = no limit, [0, 10000]
  double min_hip_height = 0.25;   ///< m above the base-foot ground, [0, 2]
  double max_torso_angle = 1.0;   ///< rad from upright, (0, 3.2]
  bool non_foot_contact = true;   ///< a fall when any non-foot geom touches ground
  /// Walking stance-foot lift-off (harness/metrics/stop_rules.h): normal
  /// force below lift_off_force·m·g for longer than lift_off_time, or the
  /// foot out of contact and lift_off_height above its lowest point.
  double lift_off_force = 0.05;   ///< fraction of the robot's weight, [0, 1]; 0 = no force rule
  double lift_off_time = 0.02;    ///< s, [0, 1]
  double lift_off_height = 0.01;  ///< m, (0, 1]
  std::string duration_where;     ///< "FILE:LINE: key 'stop.duration'" for messages
};

struct RecordSpec {
  int trace_every = 10;       ///< engine steps per trace row, [1, 100000]
  double frame_fps = 30.0;    ///< frames/s of --render, (0, 240]
  double stick_dt = 0.1;      ///< s between stick-diagram snapshots, (0, 10]
  int width = 960, height = 540;  ///< frame size, px, [64, 4096]
  /// s, [0, 1]: contact-force metrics (min normal force, friction ratio,
  /// slip, lift) ignore t < settle_time, the transient of feet placed at
  /// zero penetration at t = 0 (reported separately in the trace).
  double settle_time = 0.005;
  /// Name of another suite scenario whose ground forces `fivelink suite`
  /// overlays on this run's (seed 002 Fig. 12: compliant vs rigid); "" = none.
  std::string compare_with;
  std::string compare_with_where;  ///< "FILE:LINE: key 'record.compare_with'" for errors
};

struct Scenario {
  std::string name;        ///< [A-Za-z0-9_-]+
  std::string description;
  std::string source;      ///< file it was read from
  bool suite = false;      ///< part of `fivelink suite`
  PlantSpec plant;
  ControllerSpec controller;
  InitialSpec initial;
  StopSpec stop;
  RecordSpec record;
  std::vector<DisturbanceSpec> disturbances;  ///< [[disturbance]] entries, in file order
  config::Table resolved;    ///< every key with its resolved value (paths absolute)
  /// Values given under a deprecated key name, by the key that replaces it:
  /// {"FILE:LINE: key 'old'", value} (read by the replacing key).
  std::map<std::string, std::pair<std::string, std::string>> alias_values;
};

/// Parse a scenario from a table (source = file name for messages).
Scenario parseScenario(const config::Table& table, const std::string& source);
/// Read and parse a file (readTomlFile): toml syntax errors keep toml++'s
/// text with FILE:LINE; a file without keys is an error.
config::Table readToml(const std::string& path);
Scenario loadScenario(const std::string& path);
/// Set a dotted key (e.g. "plant.scale.torso_mass") in a table, creating
/// sub-tables; value is a TOML value (double, int, bool or string).
/// `disturbance.<name>.<key>` sets the key of the [[disturbance]] entry named <name>.
void setKey(config::Table& table, const std::string& dotted, const config::Node& value);

}  // namespace fivelink::harness
