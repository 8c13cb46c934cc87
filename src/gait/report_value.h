#pragma once
/// One representation of a gait report's values in the text of `gait
/// analyze`, its FAILED lines and its JSON (JSON has no NaN or inf).
///  - A friction ratio |F_t|/F_n (or |impulse_t|/impulse_n) is unbounded
///    where the normal force is <= 0: the text and the failure lines print
///    "inf (normal force <= 0)"; the JSON writes null and, beside it,
///    "<key>_reason": "unbounded: the normal force is <= 0 (the foot would
///    lift off)".
///  - A value the analysis could not compute (no periodic orbit) is NaN:
///    "n/a (no periodic orbit)" in the text, null with the reason in JSON.
#include <string>

#include <nlohmann/json.hpp>

namespace fivelink::gait {

/// A finite x, else null.
nlohmann::json reportNumber(double x);

/// x formatted with `spec` (e.g. "{:.4f}") when finite, else the words above.
std::string ratioText(double x, const char* spec);

/// j[key] = x (null when not finite) and, when not finite, j[key + "_reason"].
void putRatio(nlohmann::json& j, const std::string& key, double x);

/// ratioText() of the value putRatio() wrote at j[key].
std::string ratioText(const nlohmann::json& j, const std::string& key, const char* spec);

}  // namespace fivelink::gait
