#include "gait/report_value.h"

#include <cmath>

#include <fmt/format.h>

namespace fivelink::gait {
namespace {

constexpr const char* kUnboundedText = "inf (normal force <= 0)";
constexpr const char* kUnboundedReason = "unbounded: the normal force is <= 0 (the foot would lift off)";
constexpr const char* kMissingText = "n/a (no periodic orbit)";
constexpr const char* kMissingReason = "not computed: the gait has no periodic orbit";

}  // namespace

nlohmann::json reportNumber(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

std::string ratioText(double x, const char* spec) {
  if (std::isfinite(x)) return fmt::format(fmt::runtime(spec), x);
  return std::isinf(x) ? kUnboundedText : kMissingText;
}

void putRatio(nlohmann::json& j, const std::string& key, double x) {
  j[key] = reportNumber(x);
  if (!std::isfinite(x)) j[key + "_reason"] = std::isinf(x) ? kUnboundedReason : kMissingReason;
}

std::string ratioText(const nlohmann::json& j, const std::string& key, const char* spec) {
  if (j.contains(key) && j.at(key).is_number()) return fmt::format(fmt::runtime(spec), j.at(key).get<double>());
  const std::string reason = j.value(key + "_reason", std::string(kMissingReason));
  return reason == kUnboundedReason ? kUnboundedText : kMissingText;
}

}  // namespace fivelink::gait
