#pragma once
/// Gait files (models/gaits/*.json): the time-scale trajectory and the
/// context it was designed for. Only `format`, `robot` (or the older
/// `params`), `stance_leg`, `step_length`, `mu`, `coefficients`, `sdot0` are
/// read back; everything else (`predicted`, `margins`, `solver`, notes) is a
/// record of the optimiser's run that `gait analyze` re-derives from the
/// coefficients.
///
/// {
///   "format": "fivelink-gait-v1",
///   "robot": {"name": "dehghani",       // the robot file's `name`
///             "file": "../robots/dehghani.toml",  // relative to the gait file's folder
///             "hash": "fnv1a64:..."},   // model::robotHash() when designed
///   (older files: "params": "dehghani", a robot under models/robots/, no file or hash)
///   "stance_leg": "left",               // chain the gait was designed on
///   "step_length": 0.35, "mu": 0.5,     // m, static friction μ_s
///   "angles": "absolute (docs/conventions.md), chain order stance shank .. swing shank",
///   "coefficients": [[a0..a5] x 5],     // q_d,i(s) = Σ a_ik s^k, rad
///   "sdot0": ..., "predicted": {...}, "margins": {...}, "solver": {...}
/// }
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "gait/timescale/trajectory.h"
#include "model/types.h"

namespace fivelink::gait {

/// The robot a gait was designed for (gait/gait_robot.h loads and checks it).
struct GaitRobot {
  std::string name = "dehghani";  ///< the robot file's `name`
  /// The robot file: in memory as a usable path (a relative one in the file is
  /// resolved against the gait file's folder); empty for an older gait that
  /// only names a robot under models/robots/.
  std::string file;
  std::string hash;  ///< model::robotHash() of the file when designed; empty for an older gait
};

struct GaitFile {
  GaitRobot robot;
  model::Leg stance = model::Leg::kLeft;
  double step_length = 0.35;  ///< m
  double mu = 0.5;            ///< μ_s
  TimeScaleTrajectory trajectory;
  double sdot0 = 0.0;         ///< as recorded (1/s); re-derived by analysis
  nlohmann::json record;      ///< predicted / margins / solver blocks as written
};

/// Reads and validates a gait file. Throws std::runtime_error naming the
/// file and the offending key with the allowed range/type.
GaitFile loadGaitFile(const std::string& path);
/// Parses the text of a gait file (`origin` names it in error messages and is
/// the path a relative `robot.file` is resolved against).
GaitFile parseGaitText(std::string_view text, const std::string& origin);
/// Parses an already-read document (`origin` as for parseGaitText).
GaitFile parseGait(const nlohmann::json& doc, const std::string& origin);

/// The `robot` block ({name, file, hash}) of a gait document, or an older
/// file's `params` (a robot name); a relative `file` is resolved against the
/// folder of `origin`. Throws std::runtime_error naming the file and key.
GaitRobot parseGaitRobot(const nlohmann::json& doc, const std::string& origin);
/// The `stance_leg` of a gait document ("left" or "right"; left when absent).
/// Throws std::runtime_error naming the file and key.
model::Leg parseStanceLeg(const nlohmann::json& doc, const std::string& origin);
/// The JSON document of a gait file's text. Throws std::runtime_error
/// "gait file ORIGIN: invalid JSON: ..." (saying so when it holds NaN or Infinity).
nlohmann::json parseGaitJson(std::string_view text, const std::string& origin);

/// `robot` as a gait file at `path` records it: `file` relative to the folder
/// of `path` (absolute when no relative path exists; empty stays empty).
GaitRobot robotRelativeTo(const GaitRobot& robot, const std::string& path);
/// Writes `doc` (2-space indent, final newline) to "<path>.tmp", then renames
/// it to `path`. Throws std::runtime_error "gait file F: ..." on I/O failure.
void writeGaitJson(const std::string& path, const nlohmann::json& doc);

/// The keys every gait file has: format, robot {name, file, hash}, stance_leg,
/// step_length, mu and the note on the angles.
nlohmann::json gaitJsonHeader(const GaitRobot& robot, model::Leg stance, double step_length, double mu);
/// Serialises `gait` plus its `record` blocks; `robot.file` is written as it is.
nlohmann::json gaitToJson(const GaitFile& gait);
/// Writes atomically (temporary file, then rename), with `robot.file`
/// relative to the folder of `path` (absolute when no relative path exists).
/// Throws on I/O failure.
void saveGaitFile(const std::string& path, const GaitFile& gait);

}  // namespace fivelink::gait
