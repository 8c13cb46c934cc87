#pragma once
/// Sweep files (TOML, scenarios/sweeps/*.toml): a base scenario plus axes.
///
///   base = "../baseline_muwu_stand.toml"   # the sweep file's folder, then the data root
///   name = "friction_x_mass"               # [A-Za-z0-9_-]+, default: file stem
///   seed = 12345                           # sweep seed, [0, 2^63), required with [montecarlo]
///   [set]                                  # fixed overrides for every run
///   stop.duration = 0.5
///   [[axis]]                               # list axis
///   key = "plant.scale.torso.mass"
///   values = [0.9, 1.0, 1.1]
///   [[axis]]                               # grid axis (decimal_grid.h: -0.02, not -0.019999999999999997)
///   key = "plant.friction"
///   grid = { from = 0.3, to = 1.0, count = 8 }
///   [montecarlo]                           # count samples per grid point
///   count = 200
///   [[montecarlo.param]]
///   key = "controller.mismatch.torso.inertia"
///   dist = "uniform"                       # low, high
///   low = 0.6
///   high = 1.4
///   [[montecarlo.param]]
///   key = "plant.friction"
///   dist = "normal"                        # mean, stddev; optional clip [low, high]
///   mean = 0.8
///   stddev = 0.1
///   low = 0.3                              # optional: clamp to [low, high]
///   high = 1.2
///
/// Runs are indexed 0..N-1 with N = Π(axis sizes) × max(count, 1). Index
/// i = grid_point · M + sample (M = count or 1); grid points in row-major
/// order, the last axis fastest. The run seed is runSeed(sweep seed, i)
/// (splitmix64), and the Monte Carlo samples of run i are drawn from a
/// splitmix64 stream started at that seed, so every shard computes the same
/// parameters for an index, whatever the thread or shard layout.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "config/toml_reader.h"

#include "harness/config/scenario.h"

namespace fivelink::harness {

/// A sweep-file mistake: the message names the sweep file (and line), the
/// axis key and the value.
struct SweepError : ScenarioError {
  using ScenarioError::ScenarioError;
};

/// One swept value: a TOML scalar.
using SweepValue = std::variant<double, int64_t, bool, std::string>;

struct SweepAxis {
  std::string key;                 ///< dotted scenario key
  std::vector<SweepValue> values;  ///< list, or the linspace of a grid
  int line = 0;                    ///< line in the sweep file
  std::vector<int> value_lines;    ///< line of each value (a grid's: the grid's line)
};

enum class Distribution { kUniform, kNormal };

struct MonteCarloParam {
  std::string key;
  Distribution dist = Distribution::kUniform;
  double low = 0.0, high = 1.0;     ///< uniform bounds, or the normal clip bounds
  double mean = 0.0, stddev = 1.0;  ///< normal only
  bool clip = false;                ///< normal: clamp samples to [low, high]
  int line = 0;
};

struct SweepSpec {
  std::string source;     ///< sweep file path (for messages)
  std::string base_path;  ///< resolved path of the base scenario
  std::string name;
  uint64_t seed = 0;
  config::Table base;       ///< base scenario table with [set] applied
  std::vector<std::string> set_keys;  ///< keys fixed by [set] (already in `base`)
  std::vector<SweepAxis> axes;
  int64_t mc_count = 0;   ///< 0 = no Monte Carlo
  std::vector<MonteCarloParam> mc;
  uint64_t hash = 0;      ///< FNV-1a 64 of the canonical sweep + base tables

  int64_t gridSize() const;  ///< Π axis sizes (1 without axes)
  int64_t runCount() const;  ///< gridSize() × max(mc_count, 1)
  /// Parameter column names: axis keys, then Monte Carlo keys, in file order.
  std::vector<std::string> paramKeys() const;
};

/// The parameters of one run.
struct SweepRun {
  int64_t index = 0;
  uint64_t seed = 0;
  std::vector<SweepValue> values;  ///< in paramKeys() order
};

/// A shard K/N (1-based K) holds the indices with index % N == K − 1.
struct ShardSpec {
  int k = 1, n = 1;
  /// Parse "K/N", 1 <= K <= N <= 100000; throws std::invalid_argument.
  static ShardSpec parse(const std::string& text);
  bool contains(int64_t index) const { return index % n == k - 1; }
  std::string str() const { return std::to_string(k) + "/" + std::to_string(n); }
};

/// Parse a sweep table read from `source`; a relative `base` follows the path
/// rule of file_paths.h (the sweep file's folder, then the data root). Keys in
/// [set], axes and Monte Carlo params are checked against the scenario key
/// table at the sweep file's line. Throws SweepError.
SweepSpec parseSweep(const config::Table& table, const std::string& source);
SweepSpec loadSweep(const std::string& path);

/// splitmix64 finaliser (Steele, Lea, Flood 2014): a bijection on 64 bits.
uint64_t splitmix64(uint64_t x);
/// Seed of run `index`: splitmix64(sweep_seed ⊕ splitmix64(index + 1)).
uint64_t runSeed(uint64_t sweep_seed, int64_t index);
/// FNV-1a 64-bit hash of a byte string, continuing from `h`.
uint64_t fnv1a64(const std::string& bytes, uint64_t h = 0xcbf29ce484222325ULL);

/// Parameters of run `index` (0 <= index < runCount(), else std::out_of_range).
SweepRun expandRun(const SweepSpec& spec, int64_t index);
/// Indices of a shard in increasing order.
std::vector<int64_t> shardIndices(const SweepSpec& spec, const ShardSpec& shard);
/// The base table with the run's parameters set.
config::Table runTable(const SweepSpec& spec, const SweepRun& run);
/// runTable() parsed; a ScenarioError becomes a SweepError naming the sweep
/// file, the run index, every parameter and its value.
Scenario runScenarioOf(const SweepSpec& spec, const SweepRun& run);
/// Check every list/grid value and the Monte Carlo bounds one at a time on
/// the base scenario, the scenario keys and the controller options
/// (SweepError naming file:line, key and value).
void validateSweepValues(const SweepSpec& spec);
/// Check the whole scenario of every run in `indices` as the run would read
/// it (scenario keys, disturbance keys, controller options), without running
/// anything: SweepError "SWEEP: run i (key = v at line L, ...): ..." for the
/// first bad one.
void validateSweepRuns(const SweepSpec& spec, const std::vector<int64_t>& indices);

/// CSV cell text: doubles the shortest text that reads back exactly, integers
/// %lld, bools true/false, strings raw.
std::string formatValue(const SweepValue& value);
/// setKey() with the TOML node of `value`.
void setValue(config::Table& table, const std::string& key, const SweepValue& value);

}  // namespace fivelink::harness
