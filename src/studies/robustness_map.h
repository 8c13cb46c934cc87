#pragma once
/// Robustness maps: a two-axis sweep drawn as a heat map of survival or of
/// steps_to_recover (scenarios/suite_maps/*.toml, renders/maps/).
///
/// A map file is a sweep file (sweep_spec.h) with exactly two [[axis]]
/// entries (the first is x, the second y, no [montecarlo]) and a [map] table:
///
///   [map]
///   metric = "steps_to_recover"         # or "survival"
///   title = "law (40): stair height x stair position"
///   [map.undisturbed]                   # keys that make the base run undisturbed
///   "plant.step.height" = 0.0
///   [map.limits]                        # optional: upper bounds on summary metrics
///   "foot_lift_mm.right" = 2.0
///
/// With [map.limits], a run survives only if it completed and every listed
/// number of its summary's `metrics` (a dotted path below it) is at most the
/// bound: "completed" alone says nothing of, e.g., a double support that
/// lost a foot. Each path must name a number in the undisturbed run's
/// metrics. The cell then also carries within_limits and the first key over
/// its bound (results.csv columns map.within_limits and map.limit_exceeded,
/// the 1-based index of that key, 0 = none; evaluated for every run, also
/// one that fell, where a missing metric counts as over its bound).
///
/// Before the sweep, the undisturbed run (the base scenario with the
/// [map.undisturbed] keys) gives the fixed point ζ0_u (its zeta0_converged)
/// and the ζ0 sequence a disturbed run is compared with. Each run's
/// steps_to_recover is gait::stepsToReconverge(ζ0, ζ0 of the undisturbed
/// run, ζ0_u, 2 %): touchdowns after the disturbance first shows in ζ0 until
/// ζ0 is back, to stay, within 2 % of ζ0_u; null for a run that did not
/// complete or is not back by its end. It is the results.csv column
/// map.steps_to_recover. It is not the run's own steps_to_reconverge
/// (walking_metrics.h: from the first touchdown past a stair edge until ζ0
/// stays within 2 % of the run's own converged ζ0), hence its own name.
///
/// Outputs in DIR (renders/maps): DIR/NAME/ (the sweep's results.csv,
/// summary.json, sweep.json), DIR/NAME.json (axes, the undisturbed run, one
/// cell per grid point: status, survived, steps, steps_to_recover, value of
/// the metric) and DIR/NAME.png (scripts/plot_map.py).
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/sweep/sweep_spec.h"

namespace fivelink::harness {

enum class MapMetric { kSurvival, kStepsToReconverge };

/// One [map.limits] entry: metrics.<key> of a run's summary must be <= max.
struct MapLimit {
  std::string key;  ///< dotted path below the summary's metrics, e.g. "foot_lift_mm.right"
  double max = 0.0;
  int line = 0;     ///< in the map file
};

struct MapSpec {
  SweepSpec sweep;
  MapMetric metric = MapMetric::kSurvival;
  std::string title;
  std::vector<std::pair<std::string, SweepValue>> undisturbed;  ///< keys of the undisturbed run
  std::vector<MapLimit> limits;                                 ///< [map.limits], in file order
};

/// Throws SweepError naming the file and the bad key (two axes, no Monte
/// Carlo, metric one of the two, [map.undisturbed] values scalars,
/// [map.limits] values finite numbers, their keys dotted paths).
MapSpec loadMap(const std::string& path);

/// The relative band of steps_to_recover: 2 % of the undisturbed fixed point.
inline constexpr double kReconvergeTolerance = 0.02;

struct MapOptions {
  std::string out_dir;  ///< DIR: DIR/NAME/, DIR/NAME.json, DIR/NAME.png
  int jobs = 2;
  bool progress = false;
  bool plot = true;     ///< run scripts/plot_map.py
};

struct MapOutcome {
  nlohmann::json map;   ///< the NAME.json document
  std::string png;      ///< path of NAME.png ("" when not drawn or the plot failed)
  double wall_s = 0.0;  ///< undisturbed run + sweep + plot
  std::string text;     ///< one line for the suite table
};

MapOutcome runMap(const MapSpec& spec, const MapOptions& options);

/// The header line matching MapOutcome::text.
std::string mapTableHeader();

}  // namespace fivelink::harness
