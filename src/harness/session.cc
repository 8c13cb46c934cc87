#include "harness/session.h"

#include <cmath>

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "harness/controller_factory.h"

namespace fivelink::harness {
namespace {

engine::Link linkOf(int k) {
  static const engine::Link links[5] = {engine::Link::kTorso, engine::Link::kLeftThigh,
                                        engine::Link::kLeftShank, engine::Link::kRightThigh,
                                        engine::Link::kRightShank};
  return links[k];
}


// Friction ratios are only meaningful once the foot carries load: below 5% of
// the robot's weight the ratio is dominated by touch-down/lift-off noise.
constexpr double kLoadedFraction = 0.05;
constexpr double kPi = 3.14159265358979323846;
constexpr double kEventWindow = 5e-3;  // s after a contact make/break the _steady metrics skip

}  // namespace

Session::Session(const Scenario& s, bool record_trace, bool record_snapshots)
    : scenario_(s), plant_(s.plant.mjcf, s.name), record_trace_(record_trace),
      record_snapshots_(record_snapshots) {
  // ---- plant edits (unknown to the controller) ----
  for (int k = 0; k < 5; ++k) {
    const model::LinkScale& f = s.plant.scale.link(k);
    if (f.mass != 1.0 || f.inertia != 1.0 || f.com != 1.0) plant_.scaleLink(linkOf(k), f.mass, f.inertia, f.com);
  }
  if (s.plant.contact_stiffness || s.plant.contact_damping) {
    engine::ContactSoftness soft = plant_.contactSoftness();
    if (s.plant.contact_stiffness) soft.solref[0] = -*s.plant.contact_stiffness;
    if (s.plant.contact_damping) soft.solref[1] = -*s.plant.contact_damping;
    if (soft.solref[0] > 0 && s.plant.contact_stiffness && !s.plant.contact_damping)
      throw ScenarioError(fmt::format("{}: plant.contact_stiffness needs plant.contact_damping too", s.source));
    plant_.setContactSoftness(soft);
  }
  if (s.plant.friction) plant_.setFriction(*s.plant.friction);
  ground_y_ = 0.0;
  if (s.plant.step.enabled) {
    if (s.plant.step.height > 0) {
      plant_.setStep(0, s.plant.step.x_start, s.plant.step.length, s.plant.step.height);
    } else {
      const double h = -s.plant.step.height, platform = 20.0;
      plant_.setStep(0, s.plant.step.x_start - platform, platform, h);
      if (s.initial.base_x < s.plant.step.x_start) ground_y_ = h;
    }
  }
  foot_radius_ = plant_.footRadius();
  rolling_feet_ = !plant_.hasAnkles();  // a sphere on the shank tip (dehghani)
  // Seed 002 eq. (41)-(42), Table 3: the harness computes the ground force of
  // each foot and applies it through xfrc_applied; MuJoCo's foot contact is off.
  if (s.plant.contact == "hunt_crossley")
    hunt_crossley_ = std::make_unique<engine::HuntCrossleyGround>(plant_, s.plant.hunt_crossley);

  {
    const mjModel* m = plant_.model();
    const char* names[2] = {"root_x", "root_z"};
    for (int k = 0; k < 2; ++k) {
      const int j = mj_name2id(m, mjOBJ_JOINT, names[k]);
      if (j < 0) throw std::runtime_error(fmt::format("MJCF '{}': joint '{}' missing", s.plant.mjcf, names[k]));
      hip_qpos_[k] = m->jnt_qposadr[j];
      hip_dof_[k] = m->jnt_dofadr[j];
    }
  }
  // ---- controller and initial state ----
  model::FloatingState init;
  init.stance = s.initial.stance == "left" ? model::Leg::kLeft : model::Leg::kRight;
  init.theta = s.initial.theta;
  init.dtheta = s.initial.dtheta;
  // On Hunt-Crossley ground the stance foot starts at its static penetration
  // under the full weight shared by its contact spheres, (m g / (N k_v))^(1/n)
  // (seed 002 eq. 41 at rest), not on the surface: an elastic contact would
  // otherwise bounce at t = 0.
  double start_penetration = 0.0;
  if (hunt_crossley_) {
    int spheres = 0;
    for (int g : plant_.footGeoms(init.stance)) spheres += g >= 0 ? 1 : 0;
    start_penetration = std::pow(plant_.totalMass() * 9.81 / (std::max(spheres, 1) * s.plant.hunt_crossley.k_v),
                                 1.0 / s.plant.hunt_crossley.n);
  }
  init.p_W_base = model::Vec2(s.initial.base_x, ground_y_ + foot_radius_ - start_penetration);
  ControllerBuild build = buildController(s, plant_, init);
  controller_ = std::move(build.controller);
  plant_.setState(build.initial);
  observe();
  controller_->reset(obs_);
  for (int k = 0; k < 2; ++k) foot_y0_[k] = foot_W_[k].y();
  contacts_ = plant_.footContacts();
  step_start_x_ = foot_W_[static_cast<int>(controller_->stance())].x();

  // ---- trace layout ----
  columns_ = {"t", "stance"};
  for (int i = 1; i <= 5; ++i) columns_.push_back(fmt::format("theta{}", i));
  for (int i = 1; i <= 5; ++i) columns_.push_back(fmt::format("dtheta{}", i));
  columns_.insert(columns_.end(), {"hip_x", "hip_y"});
  const mjModel* m = plant_.model();
  for (int a = 0; a < m->nu; ++a) {
    std::string nm = mj_id2name(m, mjOBJ_ACTUATOR, a) ? mj_id2name(m, mjOBJ_ACTUATOR, a) : fmt::format("a{}", a);
    if (nm.size() > 6 && nm.compare(nm.size() - 6, 6, "_motor") == 0) nm.resize(nm.size() - 6);
    columns_.push_back("tau_" + nm);
    actuator_ids_.push_back(a);
  }
  columns_.insert(columns_.end(), {"fx_l", "fz_l", "fx_r", "fz_r", "fric_l", "fric_r"});
  controller_->traceNames(columns_);
  row_.assign(columns_.size(), 0.0);
  max_abs_ctrl_.assign(m->nu, 0.0);
  const double dt = plant_.timestep();
  const long n_steps = static_cast<long>(std::ceil(s.stop.duration / dt)) + 2;
  if (record_trace_) trace_.reserve((n_steps / s.record.trace_every + 2) * columns_.size());
  if (record_snapshots_) {
    frames_.reserve(static_cast<size_t>((s.stop.duration * s.record.frame_fps + 2) * (m->nq + 1)));
    sticks_.reserve(static_cast<size_t>((s.stop.duration / s.record.stick_dt + 2) * (m->nq + 1)));
  }
  current_step_.min_normal_force = 1e300;
  step_records_.reserve(s.stop.max_steps > 0 ? s.stop.max_steps + 1 : 1024);
  if (record_trace_) recordRow();
  if (record_snapshots_) {
    snapshot(frames_);
    snapshot(sticks_);
    next_frame_t_ = 1.0 / s.record.frame_fps;
    next_stick_t_ = s.record.stick_dt;
  }
}

void Session::observe() {
  obs_.t = plant_.time();
  obs_.state = plant_.state(controller_->stance());
  for (int k = 0; k < 2; ++k) foot_W_[k] = plant_.footPosition(static_cast<model::Leg>(k));
  const mjData* d = plant_.data();
  obs_.p_W_hip = model::Vec2(d->qpos[hip_qpos_[0]], d->qpos[hip_qpos_[1]]);
  obs_.v_W_hip = model::Vec2(d->qvel[hip_dof_[0]], d->qvel[hip_dof_[1]]);
  for (int k = 0; k < 2; ++k) {
    obs_.foot_force_W[k] = contacts_[k].force_W;
    obs_.foot_contact[k] = contacts_[k].inContact();
  }
}

void Session::snapshot(std::vector<double>& buf) {
  const mjData* d = plant_.data();
  buf.push_back(d->time);
  buf.insert(buf.end(), d->qpos, d->qpos + plant_.model()->nq);
}

void Session::recordRow() {
  const mjData* d = plant_.data();
  size_t c = 0;
  row_[c++] = d->time;
  row_[c++] = static_cast<double>(static_cast<int>(controller_->stance()));
  for (int i = 0; i < 5; ++i) row_[c++] = obs_.state.theta(i);
  for (int i = 0; i < 5; ++i) row_[c++] = obs_.state.dtheta(i);
  const model::Vec2& hip = obs_.p_W_hip;
  row_[c++] = hip.x();
  row_[c++] = hip.y();
  for (int a : actuator_ids_) row_[c++] = d->ctrl[a];
  for (int k = 0; k < 2; ++k) {
    row_[c++] = contacts_[k].force_W.x();
    row_[c++] = contacts_[k].force_W.y();
  }
  for (int k = 0; k < 2; ++k) row_[c++] = contacts_[k].frictionRatio();
  controller_->traceValues(row_.data() + c);
  trace_.insert(trace_.end(), row_.begin(), row_.end());
}

void Session::updateMetrics() {
  const mjData* d = plant_.data();
  for (size_t a = 0; a < actuator_ids_.size(); ++a)
    max_abs_ctrl_[a] = std::max(max_abs_ctrl_[a], std::abs(d->ctrl[actuator_ids_[a]]));
  const double weight = plant_.totalMass() * 9.81;
  const model::Leg stance = controller_->stance();
  const bool settled = plant_.time() >= scenario_.record.settle_time;
  const bool walking = controller_->walks();
  // Walking single support: the swing foot touches nothing. The weight
  // transfer with both feet down is not (before the detection the new foot
  // lands, after it the old stance foot, now the swing foot, leaves): there
  // a foot unloads by design (a rigid impact empties the old one at once).
  const bool single_support = walking && !contacts_[static_cast<int>(model::other(stance))].inContact();
  // Contact events: the number of contacts on a foot changed (a heel or toe
  // sphere entered or left MuJoCo's contact set). The "steady" metrics skip
  // kEventWindow after each, on both feet: a single-step dropout of a loaded
  // toe moves that foot's load to its heel for one step, and the rebound
  // shifts load between the feet for a few ms (measured on muwu_dsp_nominal).
  for (int k = 0; k < 2; ++k) {
    if (contacts_[k].num_contacts != prev_num_contacts_[k]) last_contact_event_t_ = plant_.time();
    prev_num_contacts_[k] = contacts_[k].num_contacts;
  }
  const bool steady = plant_.time() - last_contact_event_t_ > kEventWindow;
  for (int k = 0; k < 2 && settled; ++k) {
    const engine::FootContact& fc = contacts_[k];
    const bool loaded = fc.inContact() && fc.contact_normal > kLoadedFraction * weight;
    const model::Leg leg = static_cast<model::Leg>(k);
    // Min normal force where a foot is expected on the ground: the stance
    // foot in single support when walking, both feet in double support.
    if (!walking || (leg == stance && single_support)) {
      const double fn = fc.inContact() ? fc.contact_normal : 0.0;
      min_normal_[k] = std::min(min_normal_[k], fn);
      if (steady) min_normal_steady_[k] = std::min(min_normal_steady_[k], fn);
    }
    if (loaded) {
      const double ratio = fc.frictionRatio();
      max_friction_ratio_ = std::max(max_friction_ratio_, ratio);
      if (steady) max_friction_ratio_steady_ = std::max(max_friction_ratio_steady_, ratio);
      if (single_support) {
        max_friction_ratio_ss_ = std::max(max_friction_ratio_ss_, ratio);
        current_step_.max_friction_ratio = std::max(current_step_.max_friction_ratio, ratio);
      } else if (walking) {
        current_step_.max_friction_ratio_transfer = std::max(current_step_.max_friction_ratio_transfer, ratio);
      }
    }
    // Penetration of a loaded foot (mm): MuJoCo's contact distance, or the
    // Hunt-Crossley gap; mean over loaded steps approximates the static value.
    if (loaded) {
      const double pen = 1e3 * std::max(0.0, -fc.min_distance);
      max_pen_mm_[k] = std::max(max_pen_mm_[k], pen);
      sum_pen_mm_[k] += pen;
      ++n_pen_[k];
    }
    // Slip of the ground contact point, not of the foot centre: a sphere foot
    // rolling through Δθ moves its centre by r·Δθ without sliding, so the
    // rolled distance is taken off (θ = the shank's world pitch, in the
    // stance chain θ1 for the stance leg and θ5 − π for the other one).
    double x = foot_W_[k].x();
    if (rolling_feet_) {
      const double shank = leg == stance ? obs_.state.theta(0) : obs_.state.theta(4) - kPi;
      x -= foot_radius_ * shank;
    }
    if (loaded && !was_in_contact_[k]) contact_anchor_x_[k] = x;
    if (loaded) slip_mm_[k] = std::max(slip_mm_[k], 1e3 * std::abs(x - contact_anchor_x_[k]));
    max_slip_mm_[k] = std::max(max_slip_mm_[k], slip_mm_[k]);
    was_in_contact_[k] = loaded;
    // Double support: how far a foot tip rose above where it started (a
    // heel-off or tip-over breaks the seed 000 constraint (1)).
    if (!controller_->walks())
      lift_mm_[k] = std::max(lift_mm_[k], 1e3 * (foot_W_[k].y() - foot_y0_[k]));
  }
  // Hip height above the lower foot: the fall criterion of checkStop().
  hip_height_ = obs_.p_W_hip.y() - std::min(foot_W_[0].y(), foot_W_[1].y());
  min_hip_height_ = std::min(min_hip_height_, hip_height_);
  max_torso_dev_ = std::max(max_torso_dev_, std::abs(obs_.state.theta(2)));
  if (controller_->walks()) {
    const model::Leg swing = model::other(stance);
    const double h = foot_W_[static_cast<int>(swing)].y() - foot_W_[static_cast<int>(stance)].y();
    current_step_.peak_swing_height = std::max(current_step_.peak_swing_height, h);
    const engine::FootContact& st = contacts_[static_cast<int>(stance)];
    if (settled && single_support)
      current_step_.min_normal_force = std::min(current_step_.min_normal_force,
                                                st.inContact() ? st.contact_normal : 0.0);
    if (settled)
      for (const engine::FootContact& fc : contacts_)
        current_step_.peak_normal_force = std::max(current_step_.peak_normal_force, fc.contact_normal);
    for (int j = 0; j < 5; ++j)
      current_step_.peak_torque[j] = std::max(current_step_.peak_torque[j], std::abs(tau_(j)));
    current_step_.stance_slip_mm = slip_mm_[static_cast<int>(stance)];
  }
}

void Session::handleTouchdown() {
  const model::Leg old_stance = controller_->stance();
  const model::Leg new_stance = model::other(old_stance);
  const double t = plant_.time();
  current_step_.t_touchdown = t;
  current_step_.duration = t - step_start_t_;
  const double x_new = foot_W_[static_cast<int>(new_stance)].x();
  current_step_.length = x_new - step_start_x_;
  step_records_.push_back(current_step_);
  current_step_ = StepRecord{};
  current_step_.min_normal_force = 1e300;
  step_start_t_ = t;
  step_start_x_ = x_new;
  slip_mm_[static_cast<int>(new_stance)] = 0.0;
  if (scenario_.plant.step.enabled && stair_touchdown_ < 0 && x_new >= scenario_.plant.step.x_start)
    stair_touchdown_ = static_cast<int>(step_records_.size());
  obs_.state = plant_.state(new_stance);
  controller_->onTouchdown(obs_);
}

void Session::checkStop() {
  const double t = plant_.time();
  if (t >= scenario_.stop.duration - 0.5 * plant_.timestep()) finished_ = true;
  if (scenario_.stop.max_steps > 0 && static_cast<int>(step_records_.size()) >= scenario_.stop.max_steps)
    finished_ = true;
  auto fall = [&](std::string why) {
    fell_ = true;
    finished_ = true;
    fall_reason_ = fmt::format("t = {:.3f} s: {}", t, why);
  };
  if (hip_height_ < scenario_.stop.min_hip_height) {
    fall(fmt::format("hip {:.3f} m above the lower foot, below stop.min_hip_height = {} m",
                     hip_height_, scenario_.stop.min_hip_height));
  } else if (std::abs(obs_.state.theta(2)) > scenario_.stop.max_torso_angle) {
    fall(fmt::format("torso at {:.3f} rad from upright, beyond stop.max_torso_angle = {} rad",
                     obs_.state.theta(2), scenario_.stop.max_torso_angle));
  } else if (scenario_.stop.non_foot_contact) {
    int geom = -1;
    if (plant_.nonFootGroundContact(&geom)) {
      const char* nm = mj_id2name(plant_.model(), mjOBJ_GEOM, geom);
      fall(fmt::format("geom '{}' touches the ground", nm ? nm : std::to_string(geom)));
    }
  }
}

bool Session::step() {
  if (finished_) return false;
  const double dt = plant_.timestep();
  // obs_ already holds the current state: the constructor and the previous
  // step (or its touchdown relabelling) observed it.
  controller_->compute(obs_, dt, tau_);
  if (!tau_.allFinite()) {
    error_ = fmt::format("t = {:.3f} s: controller '{}' returned a non-finite torque", plant_.time(),
                         controller_->name());
    fell_ = finished_ = true;
    return false;
  }
  plant_.setJointTorques(controller_->stance(), tau_);
  if (hunt_crossley_) contacts_ = hunt_crossley_->apply(plant_, dt);
  const double t_before = plant_.time();
  plant_.step();
  ++engine_steps_;
  const engine::WarningReport w = plant_.warnings();
  if (w.any()) {
    // MuJoCo 2.2 resets mjData (time included) on BADQACC: report the step's time.
    diverged_at_ = t_before + dt;
    error_ = fmt::format("t = {:.4f} s: MuJoCo diverged: {}", diverged_at_, w.describe());
    fell_ = finished_ = true;
    return false;
  }
  if (!hunt_crossley_) contacts_ = plant_.footContacts();
  observe();
  if (!obs_.state.theta.allFinite() || !obs_.state.dtheta.allFinite()) {
    error_ = fmt::format("t = {:.3f} s: state became non-finite", plant_.time());
    fell_ = finished_ = true;
    return false;
  }
  updateMetrics();
  if (controller_->walks() && controller_->touchdownArmed()) {
    if (!touchdown_.armed()) touchdown_.arm();
    const int swing = static_cast<int>(model::other(controller_->stance()));
    if (touchdown_.update(contacts_[swing].inContact() ? contacts_[swing].normalForce() : 0.0))
      handleTouchdown();
  } else if (touchdown_.armed()) {
    touchdown_.disarm();
  }
  if (record_trace_ && engine_steps_ % scenario_.record.trace_every == 0) recordRow();
  if (record_snapshots_) {
    const double t = plant_.time();
    if (t >= next_frame_t_ - 1e-12) {
      snapshot(frames_);
      next_frame_t_ += 1.0 / scenario_.record.frame_fps;
    }
    if (t >= next_stick_t_ - 1e-12) {
      snapshot(sticks_);
      next_stick_t_ += scenario_.record.stick_dt;
    }
  }
  checkStop();
  return !finished_;
}

// Issue 6 per-step keys that the controller measures (ζ0 just after each
// touchdown, RMS tracking error of each step), the stair's re-convergence,
// and no convergence claim for a run that fell.
void Session::addWalkingSummary(nlohmann::json& m) const {
  nlohmann::json& steps = m["per_step"];
  const nlohmann::json& z = m["zeta0"];
  const nlohmann::json& rms = m["rms_tracking_error_per_step"];
  for (size_t k = 0; k < steps.size(); ++k) {
    steps[k]["zeta0"] = k + 1 < z.size() ? z[k + 1] : nlohmann::json();
    steps[k]["rms_tracking_error_rad"] = k < rms.size() ? rms[k] : nlohmann::json();
  }
  if (fell_) {
    m["zeta0_converged"] = nullptr;
    m["zeta0_offset"] = nullptr;
    m["steps_to_converge"] = nullptr;
    m["zeta0_settled"] = false;
  }
  // The first touchdown past the stair edge (x >= plant.step.x_start): zeta0
  // index k_s. steps_to_reconverge counts touchdowns from it until ζ0 stays
  // within 2 % of zeta0_converged (0 if it never left).
  if (scenario_.plant.step.enabled) {
    m["stair_touchdown"] = stair_touchdown_ > 0 ? nlohmann::json(stair_touchdown_) : nlohmann::json();
    const nlohmann::json& stc = m["steps_to_converge"];
    m["steps_to_reconverge"] = nullptr;
    if (stair_touchdown_ > 0 && stc.is_number_integer())
      m["steps_to_reconverge"] = std::max(0, stc.get<int>() - stair_touchdown_);
  }
}

RunResult Session::result(double wall_s) const {
  RunResult r;
  r.name = scenario_.name;
  r.fell = fell_;
  r.fall_reason = fall_reason_;
  r.error = error_;
  r.duration_s = diverged_at_ >= 0.0 ? diverged_at_ : plant_.time();
  r.steps = static_cast<int>(step_records_.size());
  r.engine_steps = engine_steps_;
  r.wall_s = wall_s;
  r.real_time_factor = wall_s > 0 ? r.duration_s / wall_s : 0.0;
  nlohmann::json& m = r.metrics;
  m["controller"] = controller_->name();
  nlohmann::json torque = nlohmann::json::object();
  for (size_t a = 0; a < actuator_ids_.size(); ++a)
    torque[columns_[12 + 2 + a].substr(4)] = max_abs_ctrl_[a];
  m["max_abs_torque"] = torque;
  // Per-foot minima; 0 for a foot that never had a sample (still at 1e300).
  auto perFootMin = [](const std::array<double, 2>& v) {
    return nlohmann::json{{"left", v[0] > 1e299 ? 0.0 : v[0]}, {"right", v[1] > 1e299 ? 0.0 : v[1]}};
  };
  m["min_normal_force"] = perFootMin(min_normal_);
  // The ground's friction coefficient (the LuGre β on Hunt-Crossley ground).
  m["mu"] = hunt_crossley_ ? scenario_.plant.hunt_crossley.beta : plant_.friction();
  m["max_friction_ratio"] = max_friction_ratio_;
  m["max_friction_ratio_steady"] = max_friction_ratio_steady_;
  m["min_normal_force_steady"] = perFootMin(min_normal_steady_);
  m["steady_note"] = "the _steady metrics skip 5 ms after each change of either foot's contact count";
  if (controller_->walks()) m["max_friction_ratio_single_support"] = max_friction_ratio_ss_;
  m["foot_slip_mm"] = {{"left", max_slip_mm_[0]}, {"right", max_slip_mm_[1]}};
  if (!controller_->walks()) m["foot_lift_mm"] = {{"left", lift_mm_[0]}, {"right", lift_mm_[1]}};
  m["min_hip_height"] = min_hip_height_;
  m["max_penetration_mm"] = {{"left", max_pen_mm_[0]}, {"right", max_pen_mm_[1]}};
  m["mean_loaded_penetration_mm"] = {{"left", n_pen_[0] ? sum_pen_mm_[0] / n_pen_[0] : 0.0},
                                     {"right", n_pen_[1] ? sum_pen_mm_[1] / n_pen_[1] : 0.0}};
  m["max_torso_deviation_rad"] = max_torso_dev_;
  if (controller_->walks()) {
    nlohmann::json steps = nlohmann::json::array();
    for (const StepRecord& s : step_records_) {
      steps.push_back({{"t_touchdown", s.t_touchdown},
                       {"duration", s.duration},
                       {"length", s.length},
                       {"peak_swing_height", s.peak_swing_height},
                       {"max_friction_ratio", s.max_friction_ratio},
                       {"max_friction_ratio_transfer", s.max_friction_ratio_transfer},
                       // null: no single-support sample in the step
                       {"min_normal_force", s.min_normal_force > 1e299 ? nlohmann::json() : nlohmann::json(s.min_normal_force)},
                       {"stance_slip_mm", s.stance_slip_mm},
                       {"peak_normal_force", s.peak_normal_force},
                       // |τ| per joint by role in that step (the stance ankle is unactuated).
                       {"peak_torque", {{"stance_knee", s.peak_torque[1]},
                                        {"stance_hip", s.peak_torque[2]},
                                        {"swing_hip", s.peak_torque[3]},
                                        {"swing_knee", s.peak_torque[4]}}}});
    }
    m["per_step"] = steps;
  }
  controller_->metrics(m);
  if (controller_->walks()) addWalkingSummary(m);
  return r;
}

}  // namespace fivelink::harness
