// The mpi backend: rank 0 hands evaluations to the other ranks (each one robot) as they become
// free, with the same request and reply lines as the command backend.
#pragma once

#include "eval/evaluator.hpp"
#include "eval/mpi_session.hpp"
#include "eval/robot_protocol.hpp"

namespace laylearn {

// Needs a session of at least 2 ranks, on rank 0. A robot rank that reports an error stops the
// run (RobotFailure from command_evaluator.hpp) once the other ranks have finished their
// evaluations; a rank that dies takes the MPI job with it (OpenMPI aborts the whole run), so
// there are no retries here. Trials reach on_trial when their evaluation is complete.
class MpiEvaluator final : public Evaluator {
 public:
  MpiEvaluator(const Task& task, RemoteTask remote, MpiSession& session);
  std::vector<EvalResult> evaluate(std::span<const EvalJob> jobs,
                                   const JobTrialCallback& on_trial) override;
  int robots() const override { return session_.size() - 1; }

 private:
  const Task& task_;
  RemoteTask remote_;
  MpiSession& session_;
  std::uint64_t next_id_ = 1;
};

}  // namespace laylearn
