#pragma once
/// Sweep outputs: results.csv (one row per run), summary.json and the
/// sweep.json manifest, shared by `fivelink sweep` and `fivelink merge` so the
/// two write the same bytes for the same runs.
///
/// results.csv columns: the fixed columns
///   index, seed, <param keys...>, status, fall_category, fall_detail, error, duration_s, steps
/// then every numeric (or bool, as 0/1) leaf of RunResult::metrics with a
/// dotted name, sorted by name (the union over the rows; a row without the
/// metric has an empty cell). Wall-clock metrics (wall_s, real_time_factor)
/// are left out: they are not reproducible. Metrics are printed with %.17g,
/// parameter values the shortest way that reads back exactly (formatValue:
/// a grid value -0.02 prints as -0.02), so the file is byte-reproducible. Rows are sorted by
/// index. Cells with , " CR LF are quoted as in RFC 4180.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/output/output_files.h"  // writeFileAtomic
#include "harness/run/runner.h"
#include "harness/sweep/sweep_spec.h"

namespace fivelink::harness {

/// sweep.json: identifies the sweep and the shard a folder holds.
struct SweepManifest {
  std::string name;
  std::string sweep_file;  ///< as given on the command line (informational)
  uint64_t hash = 0;       ///< SweepSpec::hash; shards must agree
  uint64_t seed = 0;
  int64_t total = 0;       ///< runs in the whole sweep
  ShardSpec shard;         ///< 1/1 for a whole (or merged) sweep
  int64_t runs = 0;        ///< rows in this folder
  std::vector<std::string> params;  ///< parameter columns

  static SweepManifest of(const SweepSpec& spec, const ShardSpec& shard);
  nlohmann::json toJson() const;
  /// Throws std::runtime_error naming `path` and the missing/bad field.
  static SweepManifest fromJson(const nlohmann::json& j, const std::string& path);
  static SweepManifest read(const std::string& dir);  ///< DIR/sweep.json
};

struct ResultRow {
  int64_t index = 0;
  std::map<std::string, std::string> cells;  ///< column → unquoted cell text
};

struct ResultTable {
  std::vector<std::string> fixed;  ///< fixedColumns(params)
  std::vector<ResultRow> rows;
  /// fixed, then the sorted union of every other column of the rows.
  std::vector<std::string> columns() const;
};

/// index, seed, params..., status, fall_category, fall_detail, error, duration_s, steps.
std::vector<std::string> fixedColumns(const std::vector<std::string>& params);
/// %.17g.
std::string formatDouble(double v);
/// The row of a finished run.
ResultRow makeRow(const SweepSpec& spec, const SweepRun& run, const RunResult& result);
/// Flatten numeric/bool leaves of `metrics` into `cells` as "a.b.c" (arrays
/// and strings skipped, wall-clock keys skipped, existing cells kept).
void flattenMetrics(const nlohmann::json& metrics, const std::string& prefix,
                    std::map<std::string, std::string>& cells);

/// results.csv text, rows sorted by index.
std::string toCsv(ResultTable table);
/// One line of results.csv with its newline: the header, or a row's cells
/// in the order of `columns` (an absent cell is empty).
std::string csvHeaderLine(const std::vector<std::string>& columns);
std::string csvRowLine(const ResultRow& row, const std::vector<std::string>& columns);
/// Parse a results.csv; its header must start with `fixed`. Throws
/// std::runtime_error naming the file and line.
ResultTable readCsv(const std::string& path, const std::vector<std::string>& fixed);
/// RFC 4180 parse of a whole CSV text (records of fields).
std::vector<std::vector<std::string>> parseCsv(const std::string& text,
                                               const std::string& source);

/// summary.json (built by SweepStatistics, sweep_statistics.h): name, hash, seed, total, runs, status_counts {completed,
/// fell, diverged, error}, completed_settled (walking sweeps: completed runs
/// whose ζ0 settled; null otherwise), survival_rate (completed / runs),
/// fall_categories {category: count} and metrics {column: {count, min, p5,
/// p50, p95, max, mean}} over the completed runs for duration_s, steps and
/// every metric column. Depends only on the rows and on manifest
/// fields that all shards share, so a merge reproduces it.
nlohmann::json sweepSummary(const SweepManifest& manifest, const ResultTable& table);

/// results.csv, summary.json, sweep.json in `dir` (created), each atomically.
void writeSweepOutputs(const std::string& dir, const SweepManifest& manifest,
                       const ResultTable& table, const nlohmann::json& summary);

/// "0x%016llx".
std::string hashHex(uint64_t h);

}  // namespace fivelink::harness
