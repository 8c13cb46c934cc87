// results.csv streamed row by row, the summary accumulated beside it.
#include "harness/sweep/sweep_output_stream.h"

#include <filesystem>
#include <stdexcept>

#include "harness/output/output_files.h"
#include "harness/sweep/sweep_journal.h"

namespace fivelink::harness {
namespace {

namespace fs = std::filesystem;

}  // namespace

void ColumnUnion::add(const ResultRow& row) {
  for (const auto& cell : row.cells) names_.insert(cell.first);
}

std::vector<std::string> ColumnUnion::columns(const std::vector<std::string>& fixed) const {
  std::vector<std::string> cols = fixed;
  const std::set<std::string> fixed_set(fixed.begin(), fixed.end());
  for (const auto& name : names_)
    if (!fixed_set.count(name)) cols.push_back(name);
  return cols;
}

SweepOutputStream::SweepOutputStream(const std::string& dir, const SweepManifest& manifest,
                                     std::vector<std::string> columns, bool keep_rows)
    : dir_(dir),
      manifest_(manifest),
      columns_(std::move(columns)),
      keep_rows_(keep_rows),
      stats_(columns_, manifest.params, manifest.runs) {
  table_.fixed = fixedColumns(manifest.params);
  if (dir_.empty()) return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(dir_ + ": cannot create directory: " + ec.message());
  csv_ = std::make_unique<AtomicFileWriter>((fs::path(dir_) / "results.csv").string());
  csv_->write(csvHeaderLine(columns_));
}

void SweepOutputStream::add(ResultRow row) {
  if (last_index_ && row.index <= *last_index_)
    throw std::logic_error("sweep outputs: run " + std::to_string(row.index) + " after run " +
                           std::to_string(*last_index_) + " (rows must come in index order)");
  last_index_ = row.index;
  if (csv_) csv_->write(csvRowLine(row, columns_));
  stats_.add(row);
  if (keep_rows_) table_.rows.push_back(std::move(row));
}

nlohmann::json SweepOutputStream::finish() {
  nlohmann::json summary = stats_.summary(manifest_);
  if (csv_) {
    csv_->commit();
    csv_.reset();
    const fs::path d(dir_);
    writeFileAtomic((d / "summary.json").string(), summary.dump(2) + "\n");
    writeFileAtomic((d / "sweep.json").string(), manifest_.toJson().dump(2) + "\n");
  }
  return summary;
}

StreamedOutputs outputsFromJournal(const std::string& journal_path, const std::string& dir,
                                   const SweepManifest& manifest, bool keep_rows) {
  // Slot s of the shard k/n is run k − 1 + s·n (shardIndices).
  constexpr uint64_t kMissing = ~uint64_t{0};
  const int64_t n = manifest.shard.n, first = manifest.shard.k - 1;
  std::vector<uint64_t> offsets(static_cast<size_t>(manifest.runs), kMissing);
  JournalReader journal(journal_path);
  ColumnUnion union_of_columns;
  {
    ResultRow row;
    uint64_t offset = 0;
    while (journal.next(row, offset)) {
      const int64_t slot = (row.index - first) / n;
      if (slot < 0 || slot >= manifest.runs || offsets[static_cast<size_t>(slot)] != kMissing)
        throw std::runtime_error(journal_path + ": run " + std::to_string(row.index) +
                                 " is outside the shard or journalled twice");
      offsets[static_cast<size_t>(slot)] = offset;
      union_of_columns.add(row);
    }
  }
  for (size_t slot = 0; slot < offsets.size(); ++slot)
    if (offsets[slot] == kMissing)
      throw std::runtime_error(journal_path + ": run " +
                               std::to_string(first + static_cast<int64_t>(slot) * n) +
                               " is missing from the journal");
  SweepOutputStream out(dir, manifest, union_of_columns.columns(fixedColumns(manifest.params)),
                        keep_rows);
  for (const uint64_t offset : offsets) out.add(journal.rowAt(offset));
  StreamedOutputs done;
  done.summary = out.finish();
  done.rows = out.rows();
  done.table = std::move(out.table());
  return done;
}

}  // namespace fivelink::harness
