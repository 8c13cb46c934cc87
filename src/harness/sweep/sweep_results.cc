// Sweep outputs: rows, results.csv (write/parse), summary.json, sweep.json.
#include "harness/sweep/sweep_results.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "harness/output/output_files.h"
#include "harness/sweep/csv_reader.h"
#include "harness/sweep/sweep_statistics.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

/// Metric names (last dotted segment) that measure the machine, not the run.
bool wallClock(const std::string& leaf) {
  return leaf == "wall_s" || leaf == "wall_time_s" || leaf == "real_time_factor" ||
         leaf == "rtf";
}

std::string quoteCell(const std::string& cell) {
  if (cell.find_first_of(",\"\r\n") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string hashHex(uint64_t h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64, h);
  return buf;
}

std::string formatDouble(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

SweepManifest SweepManifest::of(const SweepSpec& spec, const ShardSpec& shard) {
  SweepManifest m;
  m.name = spec.name;
  m.sweep_file = spec.source;
  m.hash = spec.hash;
  m.seed = spec.seed;
  m.total = spec.runCount();
  m.shard = shard;
  m.params = spec.paramKeys();
  m.runs = static_cast<int64_t>(shardIndices(spec, shard).size());
  return m;
}

nlohmann::json SweepManifest::toJson() const {
  return {{"format", "fivelink-sweep-1"},
          {"name", name},
          {"sweep_file", sweep_file},
          {"hash", hashHex(hash)},
          {"seed", seed},
          {"total", total},
          {"shard", {{"k", shard.k}, {"n", shard.n}}},
          {"runs", runs},
          {"params", params}};
}

SweepManifest SweepManifest::fromJson(const nlohmann::json& j, const std::string& path) {
  try {
    if (j.at("format").get<std::string>() != "fivelink-sweep-1")
      throw std::runtime_error("format is not fivelink-sweep-1");
    SweepManifest m;
    m.name = j.at("name").get<std::string>();
    m.sweep_file = j.at("sweep_file").get<std::string>();
    m.hash = std::stoull(j.at("hash").get<std::string>(), nullptr, 16);
    m.seed = j.at("seed").get<uint64_t>();
    m.total = j.at("total").get<int64_t>();
    m.shard.k = j.at("shard").at("k").get<int>();
    m.shard.n = j.at("shard").at("n").get<int>();
    m.runs = j.at("runs").get<int64_t>();
    m.params = j.at("params").get<std::vector<std::string>>();
    if (m.shard.n < 1 || m.shard.k < 1 || m.shard.k > m.shard.n || m.total < 0)
      throw std::runtime_error("bad shard or total");
    return m;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not a valid sweep manifest: " + e.what());
  }
}

SweepManifest SweepManifest::read(const std::string& dir) {
  const std::string path = (fs::path(dir) / "sweep.json").string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readText(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return fromJson(j, path);
}

std::vector<std::string> fixedColumns(const std::vector<std::string>& params) {
  std::vector<std::string> cols{"index", "seed"};
  cols.insert(cols.end(), params.begin(), params.end());
  for (const char* c : {"status", "fall_category", "fall_detail", "error", "duration_s", "steps"}) cols.push_back(c);
  return cols;
}

std::vector<std::string> ResultTable::columns() const {
  std::vector<std::string> cols = fixed;
  const std::set<std::string> fixed_set(fixed.begin(), fixed.end());
  std::set<std::string> extra;
  for (const auto& row : rows)
    for (const auto& [name, cell] : row.cells)
      if (!fixed_set.count(name)) extra.insert(name);
  cols.insert(cols.end(), extra.begin(), extra.end());
  return cols;
}

void flattenMetrics(const nlohmann::json& metrics, const std::string& prefix,
                    std::map<std::string, std::string>& cells) {
  if (!metrics.is_object()) return;
  for (auto it = metrics.begin(); it != metrics.end(); ++it) {
    const std::string name = prefix + it.key();
    const auto& v = it.value();
    if (v.is_object()) {
      flattenMetrics(v, name + ".", cells);
      continue;
    }
    if (wallClock(it.key()) || cells.count(name)) continue;
    char buf[64];
    if (v.is_boolean()) {
      cells[name] = v.get<bool>() ? "1" : "0";
    } else if (v.is_number_unsigned()) {
      std::snprintf(buf, sizeof buf, "%" PRIu64, v.get<uint64_t>());
      cells[name] = buf;
    } else if (v.is_number_integer()) {
      std::snprintf(buf, sizeof buf, "%" PRId64, v.get<int64_t>());
      cells[name] = buf;
    } else if (v.is_number_float()) {
      cells[name] = formatDouble(v.get<double>());
    }
  }
}

ResultRow makeRow(const SweepSpec& spec, const SweepRun& run, const RunResult& result) {
  ResultRow row;
  row.index = run.index;
  const auto keys = spec.paramKeys();
  row.cells["index"] = std::to_string(run.index);
  row.cells["seed"] = std::to_string(run.seed);
  for (size_t i = 0; i < keys.size(); ++i) row.cells[keys[i]] = formatValue(run.values[i]);
  row.cells["status"] = toString(result.status);
  row.cells["fall_category"] = toString(result.fall_category);
  row.cells["fall_detail"] = result.fall_detail;
  row.cells["error"] = result.error;
  row.cells["duration_s"] = formatDouble(result.duration_s);
  row.cells["steps"] = std::to_string(result.steps);
  flattenMetrics(result.metrics, "", row.cells);  // never overrides the fixed cells
  return row;
}

std::string csvHeaderLine(const std::vector<std::string>& columns) {
  std::string out;
  for (size_t c = 0; c < columns.size(); ++c) {
    if (c) out += ',';
    out += quoteCell(columns[c]);
  }
  return out + '\n';
}

std::string csvRowLine(const ResultRow& row, const std::vector<std::string>& columns) {
  std::string out;
  for (size_t c = 0; c < columns.size(); ++c) {
    if (c) out += ',';
    auto it = row.cells.find(columns[c]);
    if (it != row.cells.end()) out += quoteCell(it->second);
  }
  return out + '\n';
}

std::string toCsv(ResultTable table) {
  std::sort(table.rows.begin(), table.rows.end(),
            [](const ResultRow& a, const ResultRow& b) { return a.index < b.index; });
  const auto cols = table.columns();
  std::string out = csvHeaderLine(cols);
  for (const auto& row : table.rows) out += csvRowLine(row, cols);
  return out;
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text,
                                               const std::string& source) {
  std::istringstream in(text);
  CsvRecordReader reader(in.rdbuf(), source);
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  while (reader.next(record)) records.push_back(std::move(record));
  return records;
}

ResultTable readCsv(const std::string& path, const std::vector<std::string>& fixed) {
  ResultRowReader reader(path, fixed);
  ResultTable table;
  table.fixed = fixed;
  ResultRow row;
  while (reader.next(row)) table.rows.push_back(std::move(row));
  return table;
}

nlohmann::json sweepSummary(const SweepManifest& manifest, const ResultTable& table) {
  SweepStatistics stats(table.columns(), manifest.params, static_cast<int64_t>(table.rows.size()));
  for (const auto& row : table.rows) stats.add(row);
  return stats.summary(manifest);
}

void writeSweepOutputs(const std::string& dir, const SweepManifest& manifest,
                       const ResultTable& table, const nlohmann::json& summary) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create directory: " + ec.message());
  const fs::path d(dir);
  writeFileAtomic((d / "results.csv").string(), toCsv(table));
  writeFileAtomic((d / "summary.json").string(), summary.dump(2) + "\n");
  writeFileAtomic((d / "sweep.json").string(), manifest.toJson().dump(2) + "\n");
}

}  // namespace fivelink::harness
