#pragma once
/// The Poincaré domain of the committed gait against the engine.
///
/// Prediction: `gait analyze` gives D_p = (η_lo, η_hi) (seed 002 eqs. (19),
/// (31)) and η* (eq. 21). A start ζ0 = k·ζ0* is the post-impact value of a
/// pre-impact η = k²·η* (ζ0² = Δζ²η, eq. 18), so the map predicts survival for
/// k in (√(η_lo/η*), √(η_hi/η*)).
///
/// Measurement: for each ground, law (40) walks from initial.zeta_scale = k
/// for stop.max_steps steps; a run survives when it completes. A coarse scan
/// of k over [lo, hi] finds the survive/fall transitions, then each one is
/// bisected until its bracket is at most `resolution` wide; the boundary is
/// the bracket's middle (so within resolution/2 of the true change).
/// Every evaluated run is kept (status, steps, fall category and detail, ζ0
/// sequence) so the falls can be read.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fivelink::harness {

struct DomainGround {
  std::string ground;    ///< label: rigid, soft, hunt_crossley
  std::string scenario;  ///< scenario file, relative to the data root
};

/// rigid: dehghani_nominal, soft: dehghani_soft_native, hunt_crossley: dehghani_hunt_crossley.
std::vector<DomainGround> defaultDomainGrounds();

struct DomainOptions {
  std::vector<DomainGround> grounds = defaultDomainGrounds();
  int jobs = 2;
  int max_steps = 10;        ///< steps a run must complete to survive
  double lo = 0.5, hi = 3.0; ///< scanned initial.zeta_scale range
  double coarse = 0.1;       ///< coarse scan spacing
  double resolution = 0.02;  ///< final bracket width of every boundary
  std::string out_dir;       ///< DIR/poincare_domain.{json,png}; "" = no files
  bool plot = true;
};

struct DomainReport {
  nlohmann::json doc;   ///< poincare_domain.json
  std::string text;     ///< a few lines for the suite table
  double wall_s = 0.0;
  int runs = 0;
};

DomainReport runPoincareDomain(const DomainOptions& options);

}  // namespace fivelink::harness
