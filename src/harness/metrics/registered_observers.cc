#include "harness/metrics/registered_observers.h"

namespace fivelink::harness {

RegisteredObservers::RegisteredObservers(const ObserverInputs& in) {
  for (const ObserverType* type : observerTypesInOrder()) {
    std::unique_ptr<RegisteredObserver> o = type->make(in);
    if (!o) continue;  // does not apply to this run
    if (type->samples & kControlSamples) control_.push_back(o.get());
    if (type->samples & kStepSamples) step_.push_back(o.get());
    if (type->samples & kTouchdownEvents) touchdown_.push_back(o.get());
    types_.push_back(type);
    observers_.push_back(std::move(o));
  }
}

void RegisteredObservers::onStart(const StepSample& initial) {
  for (const auto& o : observers_) o->onStart(initial);
}

void RegisteredObservers::onControl(const ControlSample& sample) {
  for (StepObserver* o : control_) o->onControl(sample);
}

void RegisteredObservers::onStep(const StepSample& sample) {
  for (StepObserver* o : step_) o->onStep(sample);
}

void RegisteredObservers::onTouchdown(const TouchdownEvent& event) {
  for (StepObserver* o : touchdown_) o->onTouchdown(event);
}

std::vector<ObserverBlock> RegisteredObservers::blocks() const {
  std::vector<ObserverBlock> out;
  for (size_t i = 0; i < observers_.size(); ++i) {
    ObserverBlock b;
    b.name = types_[i]->name;
    observers_[i]->summarize(b);
    out.push_back(std::move(b));
  }
  return out;
}

std::vector<std::string> RegisteredObservers::names() const {
  std::vector<std::string> out;
  for (const ObserverType* t : types_) out.push_back(t->name);
  return out;
}

}  // namespace fivelink::harness
