// Sweep runner: the runs on the shared parallel-for, each row journalled, the
// outputs streamed from the journal in index order.
#include "harness/sweep/sweep.h"

#include <chrono>
#include <mutex>
#include <optional>
#include <set>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "common/parallel_for.h"
#include "harness/sweep/progress.h"
#include "harness/sweep/sweep_folder.h"
#include "harness/sweep/sweep_output_stream.h"

namespace fivelink::harness {
namespace {

ResultRow errorRow(const SweepSpec& spec, const SweepRun& run, const std::string& message) {
  RunResult failed;
  failed.status = RunStatus::kError;
  failed.error = message.empty() ? std::string("unknown error") : message;
  return makeRow(spec, run, failed);
}

}  // namespace

SweepOutcome runSweep(const SweepSpec& spec, const SweepOptions& options) {
  static std::once_flag tuned;
  std::call_once(tuned, tuneAllocatorForSweeps);
  // Every run's whole scenario is checked before the output folder (its
  // lock and journal) exists: a sweep refused on bad input leaves nothing.
  validateSweepValues(spec);
  validateSweepRuns(spec, shardIndices(spec, options.shard));
  const SweepManifest manifest = SweepManifest::of(spec, options.shard);
  std::optional<SweepFolder> folder;
  if (!options.out_dir.empty())
    folder.emplace(options.out_dir, manifest, SweepFolderMode{options.resume, options.replace});
  std::vector<int64_t> indices;
  {
    std::set<int64_t> finished;
    if (folder)
      for (const ResultRow& row : folder->finished()) finished.insert(row.index);
    for (int64_t index : shardIndices(spec, options.shard))
      if (!finished.count(index)) indices.push_back(index);
  }
  const RunFunction run_fn = options.run ? options.run : RunFunction(runScenario);

  const int jobs = common::parallelJobs(options.jobs, indices.size());

  RunOptions run_options;
  run_options.out_dir.clear();
  run_options.render = false;
  run_options.plots = false;
  run_options.quiet = true;

  // With a folder the rows live in its journal only; without one, here.
  std::vector<std::optional<ResultRow>> rows(folder ? 0 : indices.size());
  ProgressLine progress("sweep " + spec.name + " " + options.shard.str(),
                        static_cast<int64_t>(indices.size()), options.progress);

  // A ScenarioError (a bad swept value) and a failed journal write stop the
  // sweep: parallelFor starts no further run and rethrows the error of the
  // lowest run index.
  auto runOne = [&](size_t slot) {
    const SweepRun run = expandRun(spec, indices[slot]);
    std::optional<ResultRow> row;
    try {
      const Scenario scenario = runScenarioOf(spec, run);  // SweepError on a bad value
      try {
        row = makeRow(spec, run, run_fn(scenario, run_options));
      } catch (const ScenarioError& e) {
        throw SweepError(spec.source + ": run " + std::to_string(run.index) + ": " + e.what());
      } catch (const std::exception& e) {
        row = errorRow(spec, run, e.what());
      } catch (...) {
        row = errorRow(spec, run, "non-standard exception");
      }
    } catch (const ScenarioError& e) {
      throw SweepError(e.what());
    }
    if (folder) folder->append(*row);
    else rows[slot] = std::move(row);
    progress.tick();
  };

  const auto t0 = std::chrono::steady_clock::now();
  try {
    common::parallelFor(jobs, indices.size(), runOne);
  } catch (...) {
    progress.finish();
    throw;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish();

  SweepOutcome out;
  out.manifest = manifest;
  out.wall_s = wall;
  out.jobs = jobs;
  StreamedOutputs done;
  if (folder) {
    out.resumed = static_cast<int64_t>(folder->finished().size());
    indices = {};
    done = outputsFromJournal(folder->journalPath(), folder->dir(), manifest, options.keep_rows);
    folder->removeJournalAndUnlock();
  } else {
    ColumnUnion columns;
    for (const auto& r : rows) columns.add(*r);
    SweepOutputStream stream("", manifest, columns.columns(fixedColumns(manifest.params)),
                             options.keep_rows);
    for (auto& r : rows) stream.add(std::move(*r));  // slot order is index order
    done.summary = stream.finish();
    done.rows = stream.rows();
    done.table = std::move(stream.table());
  }
  out.table = std::move(done.table);
  out.summary = std::move(done.summary);
  out.runs = done.rows;
  return out;
}

void tuneAllocatorForSweeps() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

}  // namespace fivelink::harness
