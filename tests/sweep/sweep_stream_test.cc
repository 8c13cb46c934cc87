// Streamed sweep outputs: the CSV record reader, the summary statistics
// against a plain reference, a merge of small awkward shards against the
// whole-table writer, a sweep whose rows live only in its journal, and a
// merge of a million synthetic rows in bounded memory.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_io.h"

#include "sweep/temp_path.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "harness/sweep/csv_reader.h"
#include "harness/sweep/merge.h"
#include "harness/sweep/sweep.h"
#include "harness/sweep/sweep_output_stream.h"
#include "harness/sweep/sweep_statistics.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;
using fivelink::testing::slurp;
using ::testing::HasSubstr;

const std::string kStreamSource = FIVELINK_TEST_SOURCE_DIR;

fs::path streamTempDir(const std::string& name) {
  const fs::path d = fivelink::testing::tempPath("stream_test") / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// ---------------------------------------------------------------- CSV reader

std::vector<std::vector<std::string>> recordsOf(const std::string& text) {
  std::istringstream in(text);
  CsvRecordReader reader(in.rdbuf(), "t.csv");
  std::vector<std::vector<std::string>> out;
  std::vector<std::string> rec;
  while (reader.next(rec)) out.push_back(rec);
  return out;
}

using Records = std::vector<std::vector<std::string>>;

TEST(CsvRecordReader, ReadsQuotedFieldsAcrossLinesAndTheLastLineWithoutNewline) {
  EXPECT_EQ(recordsOf("a,b\n1,\"x, \"\"y\"\"\nz\"\r\n,\n3,4"),
            (Records{{"a", "b"}, {"1", "x, \"y\"\nz"}, {"", ""}, {"3", "4"}}));
  EXPECT_EQ(recordsOf(""), Records{});
  EXPECT_EQ(recordsOf("\n"), (Records{{""}}));  // an empty line is one empty field
  EXPECT_EQ(recordsOf("a,\n"), (Records{{"a", ""}}));
  EXPECT_EQ(recordsOf("a,"), (Records{{"a", ""}}));
  EXPECT_EQ(recordsOf("a\n\r"), (Records{{"a"}}));  // a lone CR after the last line is no record
}

TEST(CsvRecordReader, NamesTheLineOfAQuoteInsideAnUnquotedField) {
  try {
    recordsOf("a,b\n\"multi\nline\",ok\nbad\"quote,1\n");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "t.csv:4: quote inside an unquoted CSV field");
  }
  EXPECT_THAT([] {
    try {
      recordsOf("a,\"open\n");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  }(), "t.csv: unterminated quoted CSV field");
}

// ------------------------------------------------------ statistics reference

/// summary.json's "metrics" the plain way: every column's values of the
/// completed runs (cells whose whole text reads as a finite number), sorted,
/// type-7 percentiles r = p/100·(n − 1), mean of the sorted values.
nlohmann::json plainMetrics(const ResultTable& t, const std::vector<std::string>& params) {
  const std::set<std::string> text{"index", "seed", "status", "fall_category", "fall_detail", "error"};
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& col : t.columns()) {
    if (text.count(col) || std::count(params.begin(), params.end(), col)) continue;
    std::vector<double> v;
    for (const ResultRow& r : t.rows) {
      if (r.cells.at("status") != "completed" || !r.cells.count(col)) continue;
      const std::string& cell = r.cells.at(col);
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      if (!cell.empty() && end == cell.c_str() + cell.size() && std::isfinite(x)) v.push_back(x);
    }
    std::sort(v.begin(), v.end());
    auto pct = [&](double p) {
      const double rank = p / 100.0 * static_cast<double>(v.size() - 1);
      const size_t lo = static_cast<size_t>(rank);
      const double f = rank - static_cast<double>(lo);
      return f == 0.0 ? v[lo] : v[lo] + f * (v[std::min(lo + 1, v.size() - 1)] - v[lo]);
    };
    double sum = 0.0;
    for (double x : v) sum += x;
    out[col] = v.empty() ? nlohmann::json{{"count", 0}, {"min", 0.0}, {"p5", 0.0}, {"p50", 0.0},
                                          {"p95", 0.0}, {"max", 0.0}, {"mean", 0.0}}
                         : nlohmann::json{{"count", v.size()}, {"min", v.front()}, {"p5", pct(5)},
                                          {"p50", pct(50)}, {"p95", pct(95)}, {"max", v.back()},
                                          {"mean", sum / static_cast<double>(v.size())}};
  }
  return out;
}

ResultRow rowOf(int64_t index, std::map<std::string, std::string> cells) {
  ResultRow r;
  r.index = index;
  r.cells = std::move(cells);
  r.cells["index"] = std::to_string(index);
  return r;
}

/// Rows of a pretend sweep over param "x": awkward text cells, a metric only
/// some rows have, a metric only a fallen row has, -0 and 0, an unparsable
/// cell, inf.
ResultTable awkwardTable(int64_t runs) {
  ResultTable t;
  t.fixed = fixedColumns({"x"});
  for (int64_t i = 0; i < runs; ++i) {
    const bool completed = i % 3 != 1;
    std::map<std::string, std::string> c{{"seed", std::to_string(1000 + i)},
                                         {"x", formatDouble(0.1 * static_cast<double>(i))},
                                         {"status", completed ? "completed" : "fell"},
                                         {"fall_category", completed ? "" : "hip_low"},
                                         {"fall_detail", completed ? "" : "hip, \"low\"\nat t=1"},
                                         {"error", ""},
                                         {"duration_s", formatDouble(0.25 * static_cast<double>(i % 7))},
                                         {"steps", std::to_string(i % 4)}};
    c["m.signed_zero"] = i % 2 ? "-0" : "0";
    if (i % 4 == 0) c["m.sometimes"] = formatDouble(std::sin(static_cast<double>(i)));
    if (!completed && i == 1) c["m.only_fallen"] = "5";
    if (i == 2) c["m.odd"] = "n/a";
    if (i == 5) c["m.odd"] = "inf";
    if (i == 8) c["m.odd"] = "2.5";
    t.rows.push_back(rowOf(i, c));
  }
  return t;
}

TEST(SweepStatistics, StreamedRowsGiveThePlainReference) {
  const ResultTable t = awkwardTable(40);
  SweepManifest m;
  m.name = "awkward";
  m.total = m.runs = 40;
  m.params = {"x"};
  SweepStatistics stats(t.columns(), m.params, m.runs);
  for (const ResultRow& r : t.rows) stats.add(r);
  const nlohmann::json s = stats.summary(m);
  EXPECT_EQ(s["metrics"], plainMetrics(t, m.params));
  EXPECT_EQ(s["runs"], 40);
  EXPECT_EQ(s["status_counts"]["fell"], 13);  // i % 3 == 1 for i < 40
  EXPECT_EQ(s["status_counts"]["completed"], 27);
  EXPECT_EQ(s["fall_categories"]["hip_low"], 13);
  EXPECT_EQ(s["metrics"]["m.only_fallen"]["count"], 0);  // a column of fallen runs only
  EXPECT_EQ(s["metrics"]["m.odd"]["count"], 1);          // n/a unparsed, inf skipped
  EXPECT_TRUE(s["completed_settled"].is_null());          // no zeta0_settled column
  EXPECT_EQ(s, sweepSummary(m, t));
  // A small case by hand: {1, 2, 3, 4} → p5 = 1.15, p50 = 2.5, p95 = 3.85.
  ResultTable four;
  four.fixed = fixedColumns({});
  for (int i = 0; i < 4; ++i)
    four.rows.push_back(rowOf(i, {{"seed", "0"}, {"status", "completed"}, {"duration_s", std::to_string(i + 1)},
                                  {"steps", "0"}}));
  SweepManifest m4;
  const nlohmann::json d = sweepSummary(m4, four)["metrics"]["duration_s"];
  EXPECT_DOUBLE_EQ(d["p5"].get<double>(), 1.15);
  EXPECT_DOUBLE_EQ(d["p50"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(d["p95"].get<double>(), 3.85);
  EXPECT_DOUBLE_EQ(d["mean"].get<double>(), 2.5);
}

// ---------------------------------------------------------- synthetic shards

SweepManifest manifestOf(const std::string& name, int64_t total, ShardSpec shard) {
  SweepManifest m;
  m.name = name;
  m.sweep_file = name + ".toml";
  m.hash = 0x1234abcdULL;
  m.seed = 7;
  m.total = total;
  m.shard = shard;
  m.params = {"x"};
  m.runs = 0;
  for (int64_t i = shard.k - 1; i < total; i += shard.n) ++m.runs;
  return m;
}

/// Writes the shards of `table` (whole-table writer, the plain reference).
std::vector<std::string> writeShards(const fs::path& root, const ResultTable& table, int n) {
  std::vector<std::string> dirs;
  for (int k = 1; k <= n; ++k) {
    const ShardSpec shard{k, n};
    ResultTable part;
    part.fixed = table.fixed;
    for (const ResultRow& r : table.rows)
      if (shard.contains(r.index)) part.rows.push_back(r);
    const SweepManifest m = manifestOf("awkward", static_cast<int64_t>(table.rows.size()), shard);
    const fs::path d = root / ("s" + std::to_string(k));
    writeSweepOutputs(d.string(), m, part, sweepSummary(m, part));
    dirs.push_back(d.string());
  }
  return dirs;
}

TEST(StreamedMerge, SmallAwkwardShardsGiveTheWholeTableBytes) {
  const fs::path root = streamTempDir("awkward");
  const ResultTable whole = awkwardTable(50);
  // A column that only one shard's rows have (index 7 is in shard 2 of 3).
  ResultTable t = whole;
  t.rows[7].cells["m.rare"] = "3.5";
  const std::vector<std::string> dirs = writeShards(root, t, 3);
  const fs::path merged = root / "merged";
  const SweepOutcome out = mergeShardsTo({dirs[1], dirs[2], dirs[0]}, merged.string());
  const SweepManifest m = manifestOf("awkward", 50, ShardSpec{});
  EXPECT_EQ(slurp(merged / "results.csv"), toCsv(t));
  EXPECT_EQ(nlohmann::json::parse(slurp(merged / "summary.json")), sweepSummary(m, t));
  EXPECT_EQ(nlohmann::json::parse(slurp(merged / "summary.json"))["metrics"], plainMetrics(t, {"x"}));
  EXPECT_EQ(slurp(merged / "sweep.json"), m.toJson().dump(2) + "\n");
  EXPECT_EQ(out.runs, 50);
  EXPECT_TRUE(out.table.rows.empty());  // the streamed merge keeps no rows
  EXPECT_FALSE(fs::exists(merged / "sweep.journal"));
  EXPECT_FALSE(fs::exists(merged / "sweep.lock"));
  // The in-memory merge keeps them, in index order, with the same summary.
  const SweepOutcome kept = mergeShards(dirs);
  ASSERT_EQ(kept.table.rows.size(), 50u);
  for (size_t i = 0; i < 50; ++i) EXPECT_EQ(kept.table.rows[i].cells, t.rows[i].cells) << i;
  EXPECT_EQ(kept.summary, out.summary);
}

std::string streamErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(StreamedMerge, RefusesShardsOutOfOrderDuplicatedOrMissingBeforeWritingAnything) {
  const fs::path root = streamTempDir("refused");
  ResultTable t = awkwardTable(12);
  for (ResultRow& r : t.rows) r.cells["fall_detail"] = "";  // one line per record
  const std::vector<std::string> dirs = writeShards(root, t, 2);
  const fs::path out = root / "out";
  // Shard 2 missing: its first index is the lowest one missing.
  EXPECT_THAT(streamErrorOf([&] { mergeShardsTo({dirs[0]}, out.string()); }),
              HasSubstr("index 1 is missing (shard 2/2"));
  EXPECT_FALSE(fs::exists(out));
  // Rows swapped in shard 1 (indices 0, 2, ...): index 2 before 0.
  const fs::path csv = fs::path(dirs[0]) / "results.csv";
  const std::string text = slurp(csv);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  auto rewrite = [&](const std::vector<std::string>& ls) {
    std::ofstream f(csv, std::ios::binary | std::ios::trunc);
    for (const auto& l : ls) f << l << "\n";
  };
  std::vector<std::string> swapped = lines;
  ASSERT_GE(swapped.size(), 3u);
  std::swap(swapped[1], swapped[2]);
  rewrite(swapped);
  EXPECT_THAT(streamErrorOf([&] { mergeShardsTo(dirs, out.string()); }),
              HasSubstr("index 0 comes after index 2 (results.csv rows must be in index order)"));
  std::vector<std::string> twice = lines;
  twice[2] = twice[1];
  rewrite(twice);
  EXPECT_THAT(streamErrorOf([&] { mergeShardsTo(dirs, out.string()); }), HasSubstr("index 0 appears twice"));
  std::vector<std::string> gap = lines;
  gap.erase(gap.begin() + 2);  // index 2 gone
  rewrite(gap);
  EXPECT_THAT(streamErrorOf([&] { mergeShardsTo(dirs, out.string()); }), HasSubstr("holds 5 rows, its sweep.json says 6"));
  EXPECT_FALSE(fs::exists(out));
}

// ------------------------------------------------ a sweep through its journal

SweepSpec fakeSweep(const std::string& name, int count) {
  const fs::path path = streamTempDir("specs_" + name) / (name + ".toml");
  std::ofstream(path) << "base = \"" << kStreamSource << "/scenarios/baseline_muwu_stand.toml\"\n"
                      << "name = \"" << name << "\"\nseed = 5\n"
                      << "[montecarlo]\ncount = " << count << "\n"
                      << "[[montecarlo.param]]\nkey = \"plant.friction\"\ndist = \"uniform\"\n"
                      << "low = 0.2\nhigh = 1.2\n";
  return loadSweep(path.string());
}

/// Metrics from the scenario only; low friction falls, the lowest throws.
RunResult streamFakeRun(const Scenario& s, const RunOptions&) {
  const double mu = s.plant.friction.value();
  if (mu < 0.25) throw std::runtime_error("fake error, mu = " + formatDouble(mu));
  RunResult r;
  if (mu < 0.5) {
    r.status = RunStatus::kFell;
    r.fall_category = FallCategory::kTorsoTilt;
    r.fall_detail = "tilted,\n\"fake\"";
  }
  r.duration_s = mu;
  r.metrics = {{"score", std::round(mu * 10.0) / 10.0 - 0.6}, {"flag", mu > 0.7}};
  if (mu > 1.0) r.metrics["rare"] = -0.0;
  return r;
}

TEST(StreamedSweep, RowsReadBackFromTheJournalGiveTheInMemoryOutputs) {
  const SweepSpec spec = fakeSweep("journal_back", 120);
  SweepOptions o;
  o.run = streamFakeRun;
  o.progress = false;
  o.jobs = 3;
  const SweepOutcome memory = runSweep(spec, o);  // no folder: rows in memory
  ASSERT_EQ(memory.table.rows.size(), 120u);
  EXPECT_EQ(memory.runs, 120);
  o.out_dir = streamTempDir("journal_back").string();
  o.keep_rows = false;
  const SweepOutcome streamed = runSweep(spec, o);
  EXPECT_TRUE(streamed.table.rows.empty());
  EXPECT_EQ(streamed.runs, 120);
  EXPECT_EQ(slurp(fs::path(o.out_dir) / "results.csv"), toCsv(memory.table));
  EXPECT_EQ(slurp(fs::path(o.out_dir) / "summary.json"), memory.summary.dump(2) + "\n");
  EXPECT_EQ(streamed.summary, memory.summary);
  EXPECT_EQ(streamed.summary["metrics"], plainMetrics(memory.table, spec.paramKeys()));
  // keep_rows with a folder: the rows come back from the journal.
  o.keep_rows = true;
  o.jobs = 1;
  const SweepOutcome kept = runSweep(spec, o);
  ASSERT_EQ(kept.table.rows.size(), 120u);
  for (size_t i = 0; i < 120; ++i) EXPECT_EQ(kept.table.rows[i].cells, memory.table.rows[i].cells);
}

// ------------------------------------------- a million rows, bounded memory

/// kB of a /proc/self/status field (VmRSS, VmHWM), -1 if unknown.
long statusKb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  return -1;
}

/// Resets VmHWM to the current RSS (Linux: "5" to /proc/self/clear_refs).
bool resetPeakRss() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.flush();
  return static_cast<bool>(f);
}

/// The synthetic row i: a tenth of the runs complete (so the percentile
/// arrays stay a small part of what is measured), metrics exact in binary.
void writeSyntheticRow(std::FILE* f, int64_t i) {
  const bool completed = i % 10 == 0;
  std::fprintf(f, "%" PRId64 ",%" PRId64 ",%g,%s,%s,,,%g,%" PRId64 ",%g,%s\n", i, 77 + i,
               0.5 * static_cast<double>(i % 8), completed ? "completed" : "fell",
               completed ? "" : "hip_low", 0.125 * static_cast<double>(i % 1000), i % 9,
               static_cast<double>(i) * 0.5, i % 2 ? "1" : "");
}

TEST(StreamedMerge, AMillionRowsMergeInBoundedMemory) {
  constexpr int64_t kTotal = 1000000;
  constexpr int kShards = 8;
  const fs::path root = streamTempDir("million");
  std::vector<std::string> dirs;
  for (int k = 1; k <= kShards; ++k) {
    const SweepManifest m = manifestOf("million", kTotal, ShardSpec{k, kShards});
    const fs::path d = root / ("shard" + std::to_string(k));
    fs::create_directories(d);
    std::ofstream(d / "sweep.json") << m.toJson().dump(2) << "\n";
    std::FILE* f = std::fopen((d / "results.csv").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("index,seed,x,status,fall_category,fall_detail,error,duration_s,steps,m.half_index,m.odd\n", f);
    for (int64_t i = k - 1; i < kTotal; i += kShards) writeSyntheticRow(f, i);
    ASSERT_EQ(std::fclose(f), 0);
    dirs.push_back(d.string());
  }
  const fs::path merged = root / "merged";
  const bool peak_known = resetPeakRss();
  const long rss_before = statusKb("VmRSS");
  const SweepOutcome out = mergeShardsTo(dirs, merged.string());
  const long peak = statusKb(peak_known ? "VmHWM" : "VmRSS");
  ASSERT_GT(rss_before, 0);
  RecordProperty("merge_rss_growth_kb", std::to_string(peak - rss_before));
  // The bound: the merge holds one row per shard, a 1 MB write buffer, the
  // column names, and the percentile arrays: 4 metric columns x 100,000
  // completed runs x 8 bytes = 3.2 MB (x2 while describe() sorts a copy).
  // 48 MB leaves room for allocator slack; a merge that holds the rows (as
  // the whole-table one did) needs more than 500 MB for these 1,000,000
  // rows of 11 cells.
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer keeps freed memory in its quarantine (256 MB), so RSS
  // says nothing about what the merge holds there.
  (void)peak;
#else
  EXPECT_LT(peak - rss_before, 48 * 1024) << "peak " << peak << " kB, before " << rss_before
                                          << " kB (VmHWM reset: " << peak_known << ")";
#endif
  EXPECT_EQ(out.runs, kTotal);

  // The result against the plain reference: every line is the synthetic row
  // of its index (as the single-machine writer would print it).
  std::ifstream in(merged / "results.csv");
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "index,seed,x,status,fall_category,fall_detail,error,duration_s,steps,m.half_index,m.odd");
  char* buf = nullptr;
  size_t len = 0;
  std::FILE* mem = open_memstream(&buf, &len);
  int64_t rows = 0, wrong = 0;
  for (; std::getline(in, line); ++rows) {
    std::rewind(mem);
    writeSyntheticRow(mem, rows);
    std::fflush(mem);
    if (line + "\n" != std::string(buf, len)) ++wrong;
  }
  std::fclose(mem);
  std::free(buf);
  EXPECT_EQ(rows, kTotal);
  EXPECT_EQ(wrong, 0);
  // Statistics by formula: the completed runs are i = 0, 10, ..., 999990.
  const nlohmann::json& s = out.summary;
  EXPECT_EQ(s["status_counts"]["completed"], 100000);
  EXPECT_EQ(s["status_counts"]["fell"], 900000);
  const nlohmann::json& half = s["metrics"]["m.half_index"];
  EXPECT_EQ(half["count"], 100000);
  EXPECT_EQ(half["min"], 0.0);
  EXPECT_EQ(half["max"], 499995.0);
  // n = 100000 values 5·j: p50 at rank 49999.5 → 5·49999.5; mean 5·49999.5.
  EXPECT_DOUBLE_EQ(half["p50"].get<double>(), 249997.5);
  EXPECT_DOUBLE_EQ(half["mean"].get<double>(), 249997.5);
  EXPECT_DOUBLE_EQ(half["p95"].get<double>(), 5.0 * 0.95 * 99999.0);
  EXPECT_EQ(s["metrics"]["m.odd"]["count"], 0);  // only odd (never completed) runs have it
  fs::remove_all(root);
}

}  // namespace
}  // namespace fivelink::harness
