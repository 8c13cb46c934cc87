#pragma once
/// One disturbance per family: a terrain family's terrain covers its whole
/// probe (docs/card.md "One disturbance per family"). An up-step's tread
/// ends in a step down of the same height and a downhill slope in a drop;
/// a probe that walked that far would meet a second disturbance, and the
/// family would measure the smaller of the two. The card therefore sets the
/// terrain's unswept length (Family::terrain, unless --set gives it) from
/// the family's undisturbed walk, and records in card.json where the
/// terrain ended and how far the probes walked.
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>
#include "config/toml_reader.h"

#include "card/card.h"

namespace fivelink::card {

/// The unswept length the card gives a terrain starting at `start_x` (m):
/// twice the distance from there to the undisturbed walk's last touchdown
/// (`x_touchdown`, its last entry), rounded up to a whole metre, at least
/// 1 m. A surviving probe re-converges onto the undisturbed walk, so it
/// ends near that walk's last touchdown, a falling one before; twice the
/// distance leaves as many steps again for a transient of longer steps.
double coveringLength(double start_x, const std::vector<double>& x_touchdown);

/// Sets the family's Family::terrain length key in `t` to coveringLength of
/// the terrain's start in `t` (after the riser is placed) and the
/// undisturbed walk `u`; nothing for a family without terrain, when --set
/// gives that key, or when `u` has no touchdowns.
void coverProbe(const CardOptions& o, const Family& f, toml::table& t, const Undisturbed& u);

/// card.json's `terrain` of a family (null without terrain): `start_key`,
/// `start_x`, `length_key`, `length` (m, as run), `far_edge_x` (m, where
/// the terrain ends ahead of the start: start + length; null when nothing
/// ends ahead: the down-step's lower ground, the uphill plane),
/// `undisturbed_last_touchdown_x`, `farthest_touchdown_x` (m, over every
/// probe; null without probes) and `covers_probe`: every probe's farthest
/// touchdown plus one undisturbed step lies before the far edge.
nlohmann::json terrainJson(const Family& f, const toml::table& t, const Undisturbed& u,
                           std::optional<double> farthest_touchdown);

}  // namespace fivelink::card
