#pragma once
/// The statistics of summary.json (sweep_results.h, sweepSummary), built one
/// row at a time so that neither a sweep nor a merge holds its rows.
///
/// Memory: the status and fall-category counts, and for every metric column
/// the values of the completed runs, 8 bytes per metric per completed run:
/// exact percentiles need every value, and the mean is summed in sorted order
/// (the same sum whatever the run order). Rows must come in index order for
/// the output to be the bytes a sorted table gives (the order decides which
/// of two equal values, 0 and -0, a sort puts first).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/sweep/sweep_results.h"

namespace fivelink::harness {

class SweepStatistics {
 public:
  /// `columns`: every column of the results (ResultTable::columns()); the
  /// metric columns are those that are neither text nor a parameter.
  /// `expected_rows` (when known) reserves the value arrays once.
  SweepStatistics(const std::vector<std::string>& columns, const std::vector<std::string>& params,
                  int64_t expected_rows = 0);
  void add(const ResultRow& row);
  /// summary.json as sweepSummary() writes it.
  nlohmann::json summary(const SweepManifest& manifest) const;
  int64_t rows() const { return rows_; }

 private:
  std::map<std::string, std::vector<double>> values_;  ///< metric column → completed runs' values
  std::map<std::string, int64_t> status_counts_{{"completed", 0}, {"fell", 0}, {"diverged", 0}, {"error", 0}};
  std::map<std::string, int64_t> categories_;
  int64_t rows_ = 0;
  int64_t settled_ = 0;
  bool walking_ = false;
};

}  // namespace fivelink::harness
