#pragma once
/// The registered observers (observer_registry.h) that apply to one run, as
/// one StepObserver for the session: built from every factory that accepts
/// the run, each handed only the samples it subscribes to, and their blocks
/// gathered at the end. The lists are filled at construction, so the
/// callbacks allocate nothing of their own.
#include <memory>
#include <vector>

#include "harness/metrics/observer_registry.h"

namespace fivelink::harness {

class RegisteredObservers final : public StepObserver {
 public:
  explicit RegisteredObservers(const ObserverInputs& inputs);
  void onStart(const StepSample& initial) override;
  void onControl(const ControlSample& sample) override;
  void onStep(const StepSample& sample) override;
  void onTouchdown(const TouchdownEvent& event) override;
  /// One block per observer built, in the registry's order.
  std::vector<ObserverBlock> blocks() const;
  /// Names of the observers built for this run.
  std::vector<std::string> names() const;

 private:
  std::vector<const ObserverType*> types_;
  std::vector<std::unique_ptr<RegisteredObserver>> observers_;
  std::vector<StepObserver*> control_, step_, touchdown_;
};

}  // namespace fivelink::harness
