#include "card/card.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "card/card_terrain.h"
#include "common/data_paths.h"
#include "common/parallel_for.h"
#include "config/config_error.h"
#include "config/toml_reader.h"
#include "gait/return_map_fit.h"
#include "gait/steps_to_converge.h"
#include "harness/output/output_files.h"
#include "harness/run/runner.h"
#include "harness/config/scenario.h"
#include "harness/output/plot_script.h"

namespace fivelink::card {
namespace fs = std::filesystem;
using harness::SweepValue;

namespace {

nlohmann::json toJson(const SweepValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

/// A --set value as TOML (a number, bool, quoted string or array), else bare text.
toml::table setValueTable(const std::string& text) {
  try {
    return config::parseTomlText("v = " + text, "--set");
  } catch (const config::ConfigError&) {
    toml::table t;
    t.insert("v", text);
    return t;
  }
}

bool hasEntry(const toml::table& t, const std::string& name) {
  const toml::array* a = t["disturbance"].as_array();
  if (!a) return false;
  for (const toml::node& n : *a)
    if (const toml::table* e = n.as_table())
      if ((*e)["name"].value_or((*e)["kind"].value_or(std::string())) == name) return true;
  return false;
}

std::string disturbanceName(const std::string& dotted) {
  const size_t a = dotted.find('.'), b = dotted.find('.', a + 1);
  return dotted.substr(a + 1, b - a - 1);
}

/// Does --set KEY reach this family? A disturbance key only the families
/// with an entry of that name; every other key every family.
bool setApplies(const toml::table& t, const std::string& key) {
  return !harness::isDisturbanceKey(key) || hasEntry(t, disturbanceName(key));
}

bool setsKey(const CardOptions& o, const std::string& key) {
  for (const auto& [k, v] : o.sets)
    if (k == key) return true;
  return false;
}

std::vector<const Family*> selected(const CardOptions& o) {
  std::vector<const Family*> out;
  if (o.families.empty()) {
    for (const Family& f : cardFamilies())
      if (f.in_default) out.push_back(&f);
    return out;
  }
  for (const std::string& name : o.families) {
    const Family* f = findFamily(name);
    if (!f) {
      std::string all;
      for (const Family& g : cardFamilies()) all += (all.empty() ? "" : ", ") + g.name;
      throw CardError(fmt::format("--families: unknown family '{}' (one of {})", name, all));
    }
    out.push_back(f);
  }
  return out;
}

toml::table withKeys(toml::table t, const KeyValues& keys) {
  for (const auto& [k, v] : keys) harness::setValue(t, k, v);
  return t;
}

std::vector<double> zeta0Of(const harness::RunResult& r) { return r.walk ? r.walk->zeta0 : std::vector<double>{}; }

double snapFor(const Family& f, const toml::table& t, double v) { return f.snap ? f.snap(v, t) : v; }

nlohmann::json keysJson(const KeyValues& keys) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : keys) j[k] = toJson(v);
  return j;
}

nlohmann::json outcomeJson(const ProbeOutcome& o) {
  return {{"status", o.status},
          {"fall_category", o.fall_category},
          {"steps", o.steps},
          {"survived", o.survived},
          {"steps_to_recover", o.steps_to_recover ? nlohmann::json(*o.steps_to_recover) : nlohmann::json()},
          {"reason", o.reason},
          {"audit_outside", o.audit_outside}};
}

/// The family's table with the riser placed (stair families) from the
/// undisturbed walk: midway between touchdowns 2 and 3, so that touchdown 3
/// is the first to land on the stair.
void placeRiser(const CardOptions& o, const Family& f, toml::table& t, const Undisturbed& u) {
  if (!f.riser_from_walk || setsKey(o, "plant.step.x_start")) return;
  if (u.x_touchdown.size() < 3)
    throw CardError(fmt::format("{}: family {}: the undisturbed walk has {} touchdowns; the riser needs 3",
                                o.scenario, f.name, u.x_touchdown.size()));
  harness::setValue(t, "plant.step.x_start", 0.5 * (u.x_touchdown[1] + u.x_touchdown[2]));
}

/// The keys the card computes from a family's undisturbed walk (the riser,
/// the covering terrain length), as its probes ran them in card.json's keys.
std::vector<std::string> computedKeys(const Family& f) {
  std::vector<std::string> out;
  if (f.riser_from_walk) out.push_back("plant.step.x_start");
  if (f.terrain) out.push_back(f.terrain->length_key);
  return out;
}

/// The keys a family sets in every probe (its entries, fixed keys, the
/// card's run length, the placed riser and the covering terrain length).
nlohmann::json familyKeys(const Family& f, const toml::table& t) {
  KeyValues set_keys;
  for (const FamilyEntry& e : f.entries) {
    set_keys.emplace_back(fmt::format("disturbance.{}.kind", e.name), e.kind);
    for (const auto& [k, v] : e.keys) set_keys.emplace_back(fmt::format("disturbance.{}.{}", e.name, k), v);
  }
  for (const auto& kv : f.fixed) set_keys.push_back(kv);
  nlohmann::json keys = keysJson(set_keys);
  keys["stop.max_steps"] = kCardMaxSteps;
  keys["stop.duration"] = kCardDuration;
  for (const std::string& key : computedKeys(f))
    if (const auto v = numberAt(t, key)) keys[key] = *v;
  return keys;
}

/// The family's note: why it has no threshold, or what to read it with.
std::string familyNote(const Undisturbed& u, const SearchResult& s, bool whole_range, const nlohmann::json& terrain) {
  std::string note;
  if (!u.outcome.survived) note = "the undisturbed walk does not survive: " + u.outcome.reason;
  else if (whole_range) note = "survives the whole range: the threshold is the range's end";
  else if (!s.monotone) note = "non-monotone: a probe survived that is harder than one that did not";
  else if (!s.last_pass) note = "only the undisturbed walk survives";
  if (terrain.is_object() && !terrain["covers_probe"].get<bool>())
    note += fmt::format("{}a probe came within a step of the terrain's far edge at x = {:.3g} m: the threshold may "
                        "measure that edge too",
                        note.empty() ? "" : "; ", terrain["far_edge_x"].get<double>());
  return note;
}

nlohmann::json scoreFamily(const CardOptions& o, const Family& f) {
  const auto t0 = std::chrono::steady_clock::now();
  toml::table t = familyTable(o, f);
  const Undisturbed u = runUndisturbed(t, f, o.scenario, o.controller);
  placeRiser(o, f, t, u);
  coverProbe(o, f, t, u);
  nlohmann::json probes = nlohmann::json::array();
  SearchSpec spec = f.search;
  if (f.snap) spec.snap = [&](double v) { return f.snap(v, t); };
  SearchResult s;
  std::optional<double> farthest;  // the farthest touchdown of any probe, m
  if (u.outcome.survived) {
    s = searchThreshold(spec, [&](double v) {
      const KeyValues keys = f.keys(v, t);
      std::vector<double> x_touchdown;
      const ProbeOutcome p = runProbe(t, keys, o.scenario, f, &u, o.controller, nullptr, &x_touchdown);
      for (double x : x_touchdown) farthest = std::max(farthest.value_or(x), x);
      nlohmann::json j = outcomeJson(p);
      j["value"] = v;
      j["keys"] = keysJson(keys);
      probes.push_back(j);
      return p.survived;
    });
    for (size_t i = 0; i < s.probes.size(); ++i) probes[i]["role"] = s.probes[i].role;
  }
  nlohmann::json overrides = nlohmann::json::object();
  for (const auto& [k, v] : o.sets)
    if (setApplies(t, k)) overrides[k] = v;
  const bool whole_range = u.outcome.survived && s.last_pass && !s.first_fail;
  nlohmann::json threshold = nullptr;
  if (s.last_pass) threshold = *s.last_pass;
  else if (u.outcome.survived && s.first_fail) threshold = f.search.harder == Harder::kLarger ? nlohmann::json(0.0) : nlohmann::json();
  const nlohmann::json terrain = terrainJson(f, t, u, farthest);
  return {{"name", f.name},
          {"meaning", f.meaning},
          {"unit", f.unit},
          {"swept_key", f.swept},
          {"harder", f.search.harder == Harder::kLarger ? "larger" : "smaller"},
          {"threshold_is", f.search.harder == Harder::kLarger ? "the largest survived" : "the smallest survived"},
          {"recovery", f.recovery == Recovery::kToUndisturbed ? "to_undisturbed" : "own_cycle"},
          {"range", {f.search.lo, f.search.hi}},
          {"resolution", {{"relative", f.search.rel_resolution}, {"absolute", f.search.abs_resolution}}},
          {"base_scenario", o.scenario},
          {"keys", familyKeys(f, t)},
          {"set", overrides},
          {"terrain", terrain},
          {"undisturbed", {{"keys", keysJson(f.undisturbed)},
                           {"outcome", outcomeJson(u.outcome)},
                           {"zeta0_fixed", u.fixed ? nlohmann::json(*u.fixed) : nlohmann::json()}}},
          {"probes", probes},
          {"bracket", {{"last_pass", s.last_pass ? nlohmann::json(*s.last_pass) : nlohmann::json()},
                       {"first_fail", s.first_fail ? nlohmann::json(*s.first_fail) : nlohmann::json()}}},
          {"threshold", threshold},
          {"monotone", s.monotone},
          {"resolved", s.resolved},
          {"whole_range_survived", whole_range},
          {"note", familyNote(u, s, whole_range, terrain)},
          {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
}

std::string familyToml(const toml::table& t) {
  std::ostringstream s;
  s << "# One family of a robustness card (docs/card.md): its scenario without the swept\n"
       "# value; card.json lists each probe's keys.\n"
    << t << "\n";
  return s.str();
}

}  // namespace

toml::table familyTable(const CardOptions& o, const Family& f) {
  toml::table t = harness::readToml(o.scenario);
  if (!o.controller_type.empty()) {
    const std::string current = t.at_path("controller.type").value_or(std::string("passive"));
    if (current != o.controller_type) {
      // Another type: its own option defaults (--set controller.options.K=V for others).
      if (toml::table* c = t["controller"].as_table()) c->erase("options");
      harness::setValue(t, "controller.type", o.controller_type);
    }
  }
  harness::setValue(t, "stop.max_steps", int64_t{kCardMaxSteps});
  harness::setValue(t, "stop.duration", kCardDuration);
  // The analytic replay is not part of survival: skipped where the type has one.
  if (t.at_path("controller.options.analytic_steps").node()) harness::setValue(t, "controller.options.analytic_steps", int64_t{0});
  harness::setValue(t, "suite", false);
  if (!t.contains("disturbance") && !f.entries.empty()) t.insert("disturbance", toml::array{});
  toml::array* entries = t["disturbance"].as_array();
  if (!entries && !f.entries.empty()) throw CardError(o.scenario + ": disturbance must be an array of tables ([[disturbance]])");
  for (const FamilyEntry& e : f.entries) {
    if (hasEntry(t, e.name))
      throw CardError(fmt::format("{}: family {} adds a [[disturbance]] named '{}', which the scenario already has",
                                  o.scenario, f.name, e.name));
    toml::table entry;
    entry.insert("kind", e.kind);
    entry.insert("name", e.name);
    entries->push_back(std::move(entry));
    for (const auto& [k, v] : e.keys) harness::setValue(t, fmt::format("disturbance.{}.{}", e.name, k), v);
  }
  for (const auto& [k, v] : f.fixed) harness::setValue(t, k, v);
  for (const auto& [k, text] : o.sets) {
    if (!setApplies(t, k)) continue;
    if (k == f.swept) throw CardError(fmt::format("--set {}: the swept key of family {} (choose the family's value instead)", k, f.name));
    const toml::table v = setValueTable(text);
    try {
      harness::setKey(t, k, *v.get("v"));
    } catch (const harness::ScenarioError& e) {
      throw CardError(fmt::format("--set {}={}: {}", k, text, e.what()));
    }
  }
  return t;
}

ProbeOutcome runProbe(const toml::table& table, const KeyValues& keys, const std::string& source,
                      const Family& family, const Undisturbed* u, const harness::ControllerSource& controller,
                      std::vector<double>* zeta0, std::vector<double>* x_touchdown) {
  harness::Scenario sc;
  try {
    sc = harness::parseScenario(withKeys(table, keys), source);
  } catch (const harness::ScenarioError& e) {
    throw CardError(fmt::format("family {}, probe {}: {}", family.name, keysJson(keys).dump(), e.what()));
  }
  harness::RunOptions ro;
  ro.quiet = true;
  ro.plots = false;
  ro.controller = controller;
  const harness::RunResult r = harness::runScenario(sc, ro);
  ProbeOutcome p;
  p.status = harness::toString(r.status);
  p.fall_category = harness::toString(r.fall_category);
  p.steps = r.steps;
  if (zeta0) *zeta0 = zeta0Of(r);
  if (r.audit)
    for (const harness::AuditRow* row : r.audit->outside()) p.audit_outside.push_back(row->quantity);
  if (x_touchdown && r.walk)
    for (const auto& s : r.walk->steps) x_touchdown->push_back(s.x_touchdown);
  const int need = sc.stop.max_steps;
  if (r.status != harness::RunStatus::kCompleted) {
    p.reason = p.status + (r.fall_detail.empty() ? r.error : ": " + r.fall_detail);
    return p;
  }
  if (!r.walking || !r.walk) {
    // No touchdowns to count: one double support, held when no foot lifted
    // or slipped more than kDoubleSupportHoldMm (where the run measures it).
    for (const char* what : {"foot_lift_mm", "foot_slip_mm"})
      for (const char* foot : {"left", "right"}) {
        const nlohmann::json* v = r.metrics.contains(what) && r.metrics[what].is_object() && r.metrics[what].contains(foot)
                                      ? &r.metrics[what][foot]
                                      : nullptr;
        if (v && v->is_number() && v->get<double>() > kDoubleSupportHoldMm && p.reason.empty())
          p.reason = fmt::format("{}.{} = {:.3g} mm > {} mm: the double support was not held", what, foot,
                                 v->get<double>(), kDoubleSupportHoldMm);
      }
    p.survived = p.reason.empty();
    return p;
  }
  if (need > 0 && r.steps < need) {
    p.reason = fmt::format("completed with {} of {} touchdowns", r.steps, need);
    return p;
  }
  if (family.recovery == Recovery::kToUndisturbed && u) {
    if (!u->fixed) {
      p.reason = "no undisturbed fixed point";
      return p;
    }
    const int k = gait::stepsToReconverge(r.walk->zeta0, u->zeta0, *u->fixed, kCardTolerance);
    if (k >= 0) p.steps_to_recover = k;
    else p.reason = "zeta0 not back within 2 % of the undisturbed fixed point by the end";
  } else {
    if (r.walk->steps_to_converge) p.steps_to_recover = *r.walk->steps_to_converge;
    else p.reason = "zeta0 does not settle on a cycle (within 2 %) by the end: " + r.walk->convergence.reason;
  }
  p.survived = p.steps_to_recover.has_value();
  return p;
}

Undisturbed runUndisturbed(const toml::table& t, const Family& f, const std::string& source,
                           const harness::ControllerSource& controller) {
  Undisturbed u;
  toml::table ut = t;
  if (f.undisturbed_drops_entries) {
    if (toml::array* a = ut["disturbance"].as_array()) {
      for (const FamilyEntry& e : f.entries)
        for (auto it = a->begin(); it != a->end(); ++it)
          if (const toml::table* x = it->as_table(); x && (*x)["name"].value_or(std::string()) == e.name) {
            a->erase(it);
            break;
          }
      if (a->empty()) ut.erase("disturbance");
    }
  }
  u.outcome = runProbe(ut, f.undisturbed, source, f, nullptr, controller, &u.zeta0, &u.x_touchdown);
  // The fixed point: the measured return map's (gait/return_map_fit.h, as
  // summary.json's zeta0_converged), only of a surviving walk.
  if (u.outcome.survived) u.fixed = gait::fitReturnMap(u.zeta0).fixed_point;
  return u;
}

ProbeOutcome rerunProbe(const CardOptions& o, const nlohmann::json& fj, double value) {
  const Family* f = findFamily(fj.at("name").get<std::string>());
  if (!f) throw CardError("no family " + fj.at("name").get<std::string>());
  toml::table t = familyTable(o, *f);
  const Undisturbed u = runUndisturbed(t, *f, o.scenario, o.controller);
  placeRiser(o, *f, t, u);
  coverProbe(o, *f, t, u);
  return runProbe(t, f->keys(value, t), o.scenario, *f, &u, o.controller);
}

nlohmann::json scoreCard(const CardOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<const Family*> fams = selected(o);
  // Every input checked before any run: each --set reaches a family, each
  // family's scenario parses at its undisturbed and its start value.
  CardOptions bare = o;
  bare.sets.clear();
  for (const auto& [k, v] : o.sets) {
    bool reached = false;
    for (const Family* f : fams) reached |= setApplies(familyTable(bare, *f), k);
    if (!reached)
      throw CardError(fmt::format("--set {}: no selected family has a [[disturbance]] named '{}'", k, disturbanceName(k)));
  }
  std::vector<toml::table> tables;
  for (const Family* f : fams) {
    toml::table t = familyTable(o, *f);
    for (const KeyValues& keys : {f->keys(snapFor(*f, t, f->search.start), t)}) {
      try {
        harness::parseScenario(withKeys(t, keys), o.scenario);
      } catch (const harness::ScenarioError& e) {
        throw CardError(fmt::format("family {}: {}", f->name, e.what()));
      }
    }
  }
  if (!o.out_dir.empty()) harness::prepareOutputFolder(o.out_dir);
  std::vector<nlohmann::json> results(fams.size());
  common::parallelFor(o.jobs, fams.size(), [&](size_t i) { results[i] = scoreFamily(o, *fams[i]); });

  const toml::table base = harness::readToml(o.scenario);
  const std::string type = o.controller_type.empty()
                               ? base.at_path("controller.type").value_or(std::string("passive"))
                               : o.controller_type;
  nlohmann::json card = {
      {"schema", "fivelink-card/1"},
      {"scenario", o.scenario},
      {"robot", base.at_path("plant.robot").value_or(std::string("dehghani"))},
      {"controller", o.controller_label.empty() ? type : o.controller_label},
      {"controller_type", type},
      {"survival_rule",
       "the run completes (no fall, no divergence, every one of stop.max_steps touchdowns) and zeta0 re-converges "
       "within 2 %: a passing disturbance (push, stair) back to the undisturbed walk's fixed point "
       "(stepsToReconverge), a lasting one onto a cycle of its own (steps_to_converge); a run without touchdowns "
       "survives when it completes"},
      {"tolerance", kCardTolerance},
      {"families", results},
      {"jobs", common::parallelJobs(o.jobs, fams.size())},
  };
  nlohmann::json sets = nlohmann::json::object();
  for (const auto& [k, v] : o.sets) sets[k] = v;
  card["set"] = sets;
  if (!o.reference.is_null()) card["reference"] = {{"controller", o.reference.value("controller", "")},
                                                  {"robot", o.reference.value("robot", "")},
                                                  {"scenario", o.reference.value("scenario", "")},
                                                  {"families", o.reference["families"]}};
  card["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.out_dir.empty()) {
    const fs::path dir(o.out_dir);
    harness::ensureDirectory((dir / "families").string());
    for (size_t i = 0; i < fams.size(); ++i) {
      toml::table t = familyTable(o, *fams[i]);
      for (const std::string& key : computedKeys(*fams[i]))
        if (results[i]["keys"].contains(key)) harness::setValue(t, key, results[i]["keys"][key].get<double>());
      harness::writeFileAtomic((dir / "families" / (fams[i]->name + ".toml")).string(), familyToml(t));
    }
    const fs::path json_path = dir / "card.json";
    harness::writeJsonAtomic(json_path.string(), card);
    if (o.plot) {
      const int rc = harness::runPlotScript(json_path, true, common::dataPath("scripts/plot_card.py"),
                                           {(dir / "card.png").string()});
      card["png"] = rc == 0 ? (dir / "card.png").string() : "";
    }
  }
  return card;
}

std::string cardTable(const nlohmann::json& card) {
  std::string s = fmt::format("{:<17} {:>12} {:<7} {:>12} {:>12} {:>6} {:>7}  {}\n", "family", "threshold", "unit",
                              "last pass", "first fail", "probes", "wall [s]", "note");
  auto num = [](const nlohmann::json& v) { return v.is_number() ? fmt::format("{:.4g}", v.get<double>()) : std::string("-"); };
  for (const nlohmann::json& f : card["families"])
    s += fmt::format("{:<17} {:>12} {:<7} {:>12} {:>12} {:>6} {:>7.1f}  {}\n", f["name"].get<std::string>(),
                     num(f["threshold"]), f["unit"].get<std::string>(), num(f["bracket"]["last_pass"]),
                     num(f["bracket"]["first_fail"]), f["probes"].size() + 1, f["wall_s"].get<double>(),
                     f["note"].get<std::string>());
  return s;
}

}  // namespace fivelink::card
