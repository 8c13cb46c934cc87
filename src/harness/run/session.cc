#include "harness/run/session.h"

#include <cmath>

#include <fmt/format.h>

#include "controllers/walking/gait_fixed_point.h"
#include "controllers/walking/gait_prediction.h"
#include "controllers/signal_quantities.h"
#include "harness/run/controller_factory.h"

namespace fivelink::harness {

Session::Session(const Scenario& s, bool record_trace, bool record_snapshots,
                 const ControllerSource& controller)
    : scenario_(s), setup_(resolveRunSetup(s)), stop_(s.stop, setup_.plant, s.record.settle_time) {
  // Seed 002 eqs. (41)-(42), Table 3: the harness computes the ground force of
  // each foot and applies it through xfrc_applied; MuJoCo's foot contact is off.
  if (s.plant.contact == "hunt_crossley")
    hunt_crossley_ = std::make_unique<engine::HuntCrossleyGround>(setup_.plant, s.plant.hunt_crossley);
  disturbances_ = makeDisturbances(s.disturbances);
  for (const auto& d : disturbances_) {
    d->prepare(setup_.plant, setup_.truth);
    // The loop hooks each kind's class overrides, in file order per hook.
    if (d->hooks().sense) sensing_.push_back(d.get());
    if (d->hooks().actuate) actuation_.push_back(d.get());
    if (d->hooks().forces) forcing_.push_back(d.get());
    control_every_ = std::max(control_every_, d->engineStepsPerControl());
  }
  if (!sensing_.empty()) sensed_ = std::make_unique<controllers::Observation>();
  clock_ = GaitClock(s.initial.stance == "right" ? model::Leg::kRight : model::Leg::kLeft);

  ControllerBuild build = controller ? controller(s, setup_.start) : buildController(s, setup_);
  controller_ = std::move(build.controller);
  evaluation_ = std::move(build.evaluation);
  derived_options_ = std::move(build.derived_options);
  setup_.plant.setState(build.initial);
  signal_info_ = controller_->signals();
  try {
    controllers::checkSignalQuantities(controller_->name(), signal_info_);
  } catch (const controllers::BuildError& e) {
    throw ScenarioError(fmt::format("{}: {}", s.source, e.what()));
  }
  signals_.assign(signal_info_.size(), 0.0);
  for (int a = 0; a < setup_.plant.numActuators(); ++a) {
    std::string nm = setup_.plant.actuatorName(a);
    if (nm.empty()) nm = fmt::format("a{}", a);
    if (nm.size() > 6 && nm.compare(nm.size() - 6, 6, "_motor") == 0) nm.resize(nm.size() - 6);
    actuators_.push_back(nm);
  }
  ctrl_.assign(actuators_.size(), 0.0);

  observe();
  try {
    controller_->reset(obs_);
  } catch (const ControllerError& e) {
    fail(e);  // the observers are still built: the summary reports the error
  }
  contacts_ = setup_.plant.footContacts();
  if (!finished_) controller_->signalValues(signals_.data());
  setup_.plant.copyCtrl(ctrl_.data());

  // ---- observers ----
  const long n_steps = static_cast<long>(std::ceil(s.stop.duration / setup_.plant.timestep())) + 2;
  contact_ = std::make_unique<ContactMetrics>(setup_.plant.totalMass() * 9.81, s.record.settle_time,
                                              !setup_.plant.hasAnkles(), setup_.plant.footRadius());
  tracking_ = std::make_unique<TrackingMetrics>(signal_info_, setup_.plant.numActuators(), s.stop.max_steps);
  evaluators_ = {contact_.get(), tracking_.get()};
  if (controller_->walks()) {
    int phase = -1;
    for (size_t i = 0; i < signal_info_.size(); ++i)
      if (signal_info_[i].quantity == "phase") phase = static_cast<int>(i);
    std::optional<double> zeta0_star;  // the gait's fixed point, when the builder gave it
    if (const auto* fp = evaluation_.find<controllers::GaitFixedPoint>()) zeta0_star = fp->zeta0;
    std::optional<double> rate;  // the gait's predicted return-map slope
    if (const auto* p = evaluation_.find<controllers::GaitPrediction>()) rate = p->rate;
    walking_ = std::make_unique<WalkingMetrics>(setup_.truth, *contact_, zeta0_star, rate,
                                                setup_.terrain.first_riser, phase, s.stop.max_steps);
    evaluators_.push_back(walking_.get());
  }
  registered_ = std::make_unique<RegisteredObservers>(
      ObserverInputs{s, setup_.plant, setup_.truth, signal_info_, controller_->walks(), n_steps});
  evaluators_.push_back(registered_.get());
  evaluators_.push_back(&stop_);
  if (record_trace) {
    std::vector<TraceColumn> columns = traceColumns(actuators_, signal_info_);
    for (const auto& d : disturbances_) {
      std::vector<TraceColumn> own = d->traceColumns();
      trace_widths_.push_back(own.size());
      for (TraceColumn& c : own) columns.push_back(std::move(c));
    }
    size_t own_columns = 0;
    for (size_t w : trace_widths_) own_columns += w;
    disturbance_trace_.assign(own_columns, 0.0);
    trace_ = std::make_unique<TraceRecorder>(std::move(columns), s.record.trace_every, n_steps);
    trace_->setSignalSource(signals_);
    trace_->setExtraSource(disturbance_trace_);
    recorders_.push_back(trace_.get());
  }
  if (record_snapshots) {
    snapshots_ = std::make_unique<SnapshotRecorder>(s.record, s.stop.duration, setup_.plant);
    recorders_.push_back(snapshots_.get());
  }
  publishStart();
}

Session::~Session() = default;

void Session::publishStart() {
  const StepSample s = sample();
  for (StepObserver* o : evaluators_) o->onStart(s);
  for (StepObserver* o : recorders_) o->onStart(s);
}

void Session::observe() {
  obs_.t = setup_.plant.time();
  obs_.state = setup_.plant.state(controller_->stance());
  for (int k = 0; k < 2; ++k) foot_W_[k] = setup_.plant.footPosition(static_cast<model::Leg>(k));
  obs_.p_W_hip = setup_.plant.hipPosition();
  obs_.v_W_hip = setup_.plant.hipVelocity();
  for (int k = 0; k < 2; ++k) {
    obs_.foot_force_W[k] = contacts_[k].force_W;
    obs_.foot_contact[k] = contacts_[k].inContact();
  }
}

StepSample Session::sample() const {
  StepSample s;
  s.t = setup_.plant.time();
  s.engine_step = engine_steps_;
  s.obs = &obs_;
  s.contacts = &contacts_;
  s.foot_W = &foot_W_;
  s.tau = &tau_;
  s.ctrl = ctrl_;
  s.stance = controller_->stance();
  s.walking = controller_->walks();
  s.hip_height = hip_height_;
  return s;
}

void Session::diverge(RunStatus status, const std::string& message) {
  status_ = status;
  error_ = message;
  finished_ = true;
}

void Session::fail(const ControllerError& e) {
  diverge(RunStatus::kError, e.what());
  error_detail_ = e.detail;
}

void Session::handleTouchdown() {
  const model::Leg new_stance = model::other(controller_->stance());
  obs_.state = setup_.plant.state(new_stance);
  TouchdownEvent e;
  e.index = walking_->touchdowns() + 1;
  e.t = setup_.plant.time();
  e.new_stance = new_stance;
  e.x_touchdown = foot_W_[static_cast<int>(new_stance)].x();
  e.obs_new_stance = &obs_;
  e.signals = signals_;
  for (StepObserver* o : evaluators_) o->onTouchdown(e);
  for (StepObserver* o : recorders_) o->onTouchdown(e);
  controller_->onTouchdown(obs_);
  controller_->signalValues(signals_.data());
}

bool Session::step(const model::Vec5* command) {
  if (finished_) return false;
  try {
    return stepUnguarded(command);
  } catch (const ControllerError& e) {
    fail(e);
    return false;
  }
}

bool Session::stepUnguarded(const model::Vec5* command) {
  const double dt = setup_.plant.timestep();
  // obs_ already holds the current state: the constructor and the previous
  // step (or its touchdown relabelling) observed it. The controller updates
  // every control_every_ engine steps and its torque is held in between.
  if (engine_steps_ % control_every_ == 0) {
    const controllers::Observation* seen = &obs_;
    if (sensed_) {
      *sensed_ = obs_;
      for (Disturbance* d : sensing_) d->sense(*sensed_);
      seen = sensed_.get();
    }
    const double period = dt * control_every_;
    controller_->compute(*seen, period, command_);
    if (command) command_ = *command;
    command_stance_ = controller_->stance();
    if (!command_.allFinite()) {
      tau_ = command_;
      diverge(RunStatus::kDiverged, fmt::format("t = {:.3f} s: controller '{}' returned a non-finite torque",
                                                setup_.plant.time(), controller_->name()));
      return false;
    }
    controller_->signalValues(signals_.data());
    ControlSample c;
    c.t = obs_.t;
    c.dt = period;
    c.obs = seen;
    c.tau = &command_;
    c.signals = signals_;
    for (StepObserver* o : evaluators_) o->onControl(c);
  }
  tau_ = command_;
  for (Disturbance* d : actuation_) d->actuate(tau_, command_stance_, dt);
  for (Disturbance* d : forcing_) d->applyForces(setup_.plant, clock_, setup_.plant.time(), dt);

  setup_.plant.setJointTorques(command_stance_, tau_);
  const double t_before = setup_.plant.time();
  if (hunt_crossley_) {
    // The ground's forces from the kinematics the first half of mj_step computes.
    contacts_ = hunt_crossley_->stepOnce(setup_.plant);
  } else {
    setup_.plant.step();
  }
  ++engine_steps_;
  const engine::WarningReport w = setup_.plant.warnings();
  if (w.any()) {
    // MuJoCo 2.2 resets its data (time included) on BADQACC: report the step's time.
    diverged_at_ = t_before + dt;
    diverge(RunStatus::kDiverged, fmt::format("t = {:.4f} s: MuJoCo diverged: {}", diverged_at_, w.describe()));
    return false;
  }
  if (!hunt_crossley_) contacts_ = setup_.plant.footContacts();
  clock_.update(setup_.plant.time(), dt, contacts_);
  observe();
  if (!obs_.state.theta.allFinite() || !obs_.state.dtheta.allFinite()) {
    diverge(RunStatus::kDiverged, fmt::format("t = {:.3f} s: state became non-finite", setup_.plant.time()));
    return false;
  }
  setup_.plant.copyCtrl(ctrl_.data());
  // Hip height above the lower foot: the fall criterion of the stop rules.
  hip_height_ = obs_.p_W_hip.y() - std::min(foot_W_[0].y(), foot_W_[1].y());
  const StepSample s = sample();
  for (StepObserver* o : evaluators_) o->onStep(s);

  if (controller_->walks() && controller_->touchdownArmed()) {
    if (!touchdown_.armed()) touchdown_.arm();
    const int swing = static_cast<int>(model::other(controller_->stance()));
    if (touchdown_.update(contacts_[swing].inContact() ? contacts_[swing].normalForce() : 0.0))
      handleTouchdown();
  } else if (touchdown_.armed()) {
    touchdown_.disarm();
  }
  if (!disturbance_trace_.empty()) {
    double* out = disturbance_trace_.data();
    for (size_t i = 0; i < disturbances_.size(); ++i) {
      disturbances_[i]->traceValues(out);
      out += trace_widths_[i];
    }
  }
  const StepSample after = sample();  // in the new chain after a touchdown
  for (StepObserver* o : recorders_) o->onStep(after);
  if (stop_.check(after, touchdowns())) {
    finished_ = true;
    status_ = stop_.result().fell ? RunStatus::kFell : RunStatus::kCompleted;
  }
  return !finished_;
}

void Session::restorePhysics(const engine::PlantPhysics& physics) {
  engine::restorePhysics(setup_.plant, physics);
  if (!hunt_crossley_) contacts_ = setup_.plant.footContacts();
  observe();
  setup_.plant.copyCtrl(ctrl_.data());
  hip_height_ = obs_.p_W_hip.y() - std::min(foot_W_[0].y(), foot_W_[1].y());
}

const std::vector<double>& Session::frameSnapshots() const {
  static const std::vector<double> none;
  return snapshots_ ? snapshots_->frames() : none;
}

const std::vector<double>& Session::stickSnapshots() const {
  static const std::vector<double> none;
  return snapshots_ ? snapshots_->sticks() : none;
}

RunSummary Session::summary() const {
  RunSummary r;
  r.name = scenario_.name;
  r.controller = controller_->name();
  r.status = status_;
  r.error = error_;
  r.user_mjcf = !scenario_.plant.mjcf.empty();
  r.plant_model_differences = setup_.model_differences;
  r.stop = stop_.result();
  if (status_ == RunStatus::kFell) {
    r.fall_category = r.stop.category;
    r.fall_detail = r.stop.detail;
  }
  r.duration_s = diverged_at_ >= 0.0 ? diverged_at_ : setup_.plant.time();
  r.steps = touchdowns();
  r.engine_steps = engine_steps_;
  r.mu = hunt_crossley_ ? scenario_.plant.hunt_crossley.beta : setup_.plant.friction();
  r.actuators = actuators_;
  r.walking = controller_->walks();
  r.contact = contact_->result();
  r.tracking = tracking_->result();
  // A run still going makes no convergence claim yet either.
  if (walking_) r.walk = walking_->result(status_ != RunStatus::kCompleted);
  if (walking_) r.audit = auditWalk(*r.walk, evaluation_.find<controllers::GaitPrediction>());
  r.observed = registered_->blocks();
  for (const auto& d : disturbances_)  // [plant.step]'s entry is reported as those keys, not as an entry
    if (d->spec().name != kPlantStepEntry) r.disturbances.push_back(d->record());
  return r;
}

}  // namespace fivelink::harness
