#pragma once
/// Gait files (models/gaits/*.json): the time-scale trajectory and the
/// context it was designed for. Only `format`, `params`, `mu`,
/// `coefficients` are read back; everything else (`predicted`, `margins`,
/// `solver`, notes) is a record of the optimiser's run that `gait analyze`
/// re-derives from the coefficients.
///
/// {
///   "format": "fivelink-gait-v1",
///   "params": "dehghani",               // model::namedParams name
///   "stance_leg": "left",               // chain the gait was designed on
///   "step_length": 0.35, "mu": 0.5,     // m, static friction μ_s
///   "angles": "absolute (docs/conventions.md), chain order stance shank .. swing shank",
///   "coefficients": [[a0..a5] x 5],     // q_d,i(s) = Σ a_ik s^k, rad
///   "sdot0": ..., "predicted": {...}, "margins": {...}, "solver": {...}
/// }
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "gait/trajectory.h"
#include "model/types.h"

namespace fivelink::gait {

struct GaitFile {
  std::string params = "dehghani";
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
/// Parses the text of a gait file (`origin` names it in error messages).
GaitFile parseGaitText(std::string_view text, const std::string& origin);
/// Parses an already-read document (`origin` names it in error messages).
GaitFile parseGait(const nlohmann::json& doc, const std::string& origin);

/// Serialises `gait` plus its `record` blocks.
nlohmann::json gaitToJson(const GaitFile& gait);
/// Writes atomically (temporary file, then rename). Throws on I/O failure.
void saveGaitFile(const std::string& path, const GaitFile& gait);

}  // namespace fivelink::gait
