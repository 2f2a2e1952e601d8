// One simulated robot running ball-acquisition evaluations (the Worker of BallAcquisition).
#pragma once

#include <memory>

#include "core/task.hpp"
#include "robot/robot.hpp"
#include "tasks/ball_acquisition.hpp"

namespace laylearn {

class AcquisitionWorker final : public Worker {
 public:
  explicit AcquisitionWorker(const BallAcquisition& task);
  // Trial k draws its senses from seed.child(k); the first placement (and, in reset mode, every
  // trial's) from seed.child(k).child("placement").
  std::vector<TrialOutcome> evaluate(const Policy& policy, int trials, const Seed& seed,
                                     const TrialCallback& on_trial) override;

 private:
  void place_at_random(Rng& rng);

  const BallAcquisition& task_;
  Robot robot_;
  JointAngles stance_;
};

}  // namespace laylearn
