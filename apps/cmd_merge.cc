// `fivelink merge DIR1 ... DIRN --out DIR`: join `fivelink sweep --shard K/N`
// folders into the single-machine results.csv (byte for byte) and summary.json.
#include <cstdio>
#include <memory>

#include "command_registry.h"
#include "harness/sweep/merge.h"

namespace {

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out_dir;
};

std::function<int()> setupMerge(CLI::App& parent) {
  auto args = std::make_shared<MergeArgs>();
  auto* cmd = parent.add_subcommand(
      "merge", "Merge the shard folders of one sweep (every index exactly once)");
  cmd->add_option("dirs", args->dirs, "shard folders written by `fivelink sweep --shard K/N`")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args->out_dir, "output folder")->required();
  return [args]() {
    using namespace fivelink::harness;
    const SweepOutcome out = mergeShardsTo(args->dirs, args->out_dir);
    std::printf("merged %zu shard folders of sweep %s: %lld runs, %lld completed, survival %.3f -> %s\n",
                args->dirs.size(), out.manifest.name.c_str(),
                static_cast<long long>(out.runs),
                out.summary["status_counts"].value("completed", 0LL), out.summary["survival_rate"].get<double>(),
                args->out_dir.c_str());
    return 0;
  };
}

}  // namespace

FIVELINK_REGISTER_COMMAND("merge", setupMerge);
