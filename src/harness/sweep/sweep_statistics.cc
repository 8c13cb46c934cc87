// summary.json statistics from rows streamed in index order.
#include "harness/sweep/sweep_statistics.h"

#include <cstdlib>
#include <set>

#include "harness/sweep/stats.h"

namespace fivelink::harness {
namespace {

bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

const std::string& cellOf(const ResultRow& row, const std::string& name) {
  static const std::string kEmpty;
  const auto it = row.cells.find(name);
  return it == row.cells.end() ? kEmpty : it->second;
}

}  // namespace

SweepStatistics::SweepStatistics(const std::vector<std::string>& columns,
                                 const std::vector<std::string>& params, int64_t expected_rows) {
  const std::set<std::string> skip_params(params.begin(), params.end());
  const std::set<std::string> text{"index", "seed", "status", "fall_category", "fall_detail", "error"};
  for (const auto& col : columns) {
    if (text.count(col) || skip_params.count(col)) continue;
    std::vector<double>& v = values_[col];
    if (expected_rows > 0) v.reserve(static_cast<size_t>(expected_rows));
  }
}

void SweepStatistics::add(const ResultRow& row) {
  ++rows_;
  const std::string& status = cellOf(row, "status");
  ++status_counts_[status];
  if (const std::string& c = cellOf(row, "fall_category"); !c.empty()) ++categories_[c];
  // Walking runs: completed and recovered (the last ζ0 settled).
  const auto settled = row.cells.find("zeta0_settled");
  if (settled != row.cells.end()) walking_ = true;
  const bool completed = status == "completed";
  if (completed && settled != row.cells.end() && settled->second == "1") ++settled_;
  // Statistics of the completed runs: a fallen or diverged run's metrics
  // describe its end, not the controller (they are counted by status).
  if (!completed) return;
  for (const auto& [name, cell] : row.cells) {
    const auto it = values_.find(name);
    double v;
    if (it != values_.end() && parseDouble(cell, v)) it->second.push_back(v);
  }
}

nlohmann::json SweepStatistics::summary(const SweepManifest& manifest) const {
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [col, values] : values_) metrics[col] = describe(values).toJson();
  const int64_t completed = status_counts_.at("completed");
  return {{"name", manifest.name},
          {"hash", hashHex(manifest.hash)},
          {"seed", manifest.seed},
          {"total", manifest.total},
          {"runs", rows_},
          {"status_counts", status_counts_},
          {"completed_settled", walking_ ? nlohmann::json(settled_) : nlohmann::json()},
          {"metrics_over", "completed runs"},
          {"survival_rate", rows_ > 0 ? static_cast<double>(completed) / rows_ : 0.0},
          {"fall_categories", categories_},
          {"metrics", metrics}};
}

}  // namespace fivelink::harness
