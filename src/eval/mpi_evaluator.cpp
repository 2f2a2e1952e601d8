#include "eval/mpi_evaluator.hpp"

#include <algorithm>
#include <exception>
#include <optional>
#include <stdexcept>

#include "eval/command_evaluator.hpp"

namespace laylearn {

MpiEvaluator::MpiEvaluator(const Task& task, RemoteTask remote, MpiSession& session)
    : task_(task), remote_(std::move(remote)), session_(session) {
  if (session_.rank() != 0 || session_.size() < 2)
    throw std::logic_error("MpiEvaluator runs on rank 0 of at least 2 ranks");
  const auto& hellos = session_.hellos();
  for (std::size_t r = 0; r < hellos.size(); ++r) {
    const auto& t = hellos[r].tasks;
    if (std::find(t.begin(), t.end(), remote_.name()) == t.end())
      throw RobotFailure("MPI rank " + std::to_string(r + 1) + " ('" + hellos[r].robot +
                         "') cannot run task '" + remote_.name() + "'");
  }
}

std::vector<EvalResult> MpiEvaluator::evaluate(std::span<const EvalJob> jobs,
                                               const JobTrialCallback& on_trial) {
  struct InFlight {
    std::size_t job = 0;
    std::uint64_t id = 0;
    std::vector<TrialOutcome> trials;
  };
  std::vector<EvalResult> results(jobs.size());
  std::vector<std::optional<InFlight>> at(static_cast<std::size_t>(session_.size()));
  std::size_t next = 0;
  int busy = 0;
  std::exception_ptr error;
  const auto hand_out = [&](int rank) {
    if (error || next >= jobs.size()) return;
    const EvalJob& job = jobs[next];
    const EvaluateRequest req{next_id_++, remote_, task_.space().to_json(job.policy), job.seed,
                              job.trials};
    at[static_cast<std::size_t>(rank)] = InFlight{next++, req.id, {}};
    session_.send(rank, MpiTag::request, to_line(req));
    ++busy;
  };
  for (int r = 1; r < session_.size(); ++r) hand_out(r);
  while (busy > 0) {
    auto [rank, text] = session_.receive_any(MpiTag::reply);
    auto& slot = at[static_cast<std::size_t>(rank)];
    const std::string who = "MPI rank " + std::to_string(rank);
    try {
      if (!slot) throw RobotFailure(who + " replied with no evaluation in flight");
      RobotReply reply;
      try {
        reply = parse_reply(text);
      } catch (const ProtocolError& e) {
        throw RobotFailure(who + " sent a malformed reply (" + e.what() + ")");
      }
      if (reply.id != slot->id) throw RobotFailure(who + " answered the wrong request");
      if (reply.kind == RobotReply::Kind::trial) {
        if (reply.trial != static_cast<int>(slot->trials.size()))
          throw RobotFailure(who + " sent its trials out of order");
        if (reply.trial >= jobs[slot->job].trials)
          throw RobotFailure(who + " sent more trials than the " +
                             std::to_string(jobs[slot->job].trials) + " requested");
        if (const std::string why = implausible_trial(task_, reply.outcome); !why.empty())
          throw RobotFailure(who + " sent trial " + std::to_string(reply.trial) + " " + why);
        slot->trials.push_back(std::move(reply.outcome));
        continue;
      }
      const InFlight done = std::move(*slot);
      slot.reset();
      --busy;
      if (reply.kind == RobotReply::Kind::error)
        throw RobotFailure(who + " reported an error: " + reply.message);
      if (done.trials.size() != static_cast<std::size_t>(jobs[done.job].trials))
        throw RobotFailure(who + " said done before all its trials");
      EvalResult r = EvalResult::of(task_, done.trials);
      if (on_trial) {
        for (std::size_t k = 0; k < r.trials.size(); ++k)
          on_trial(done.job, static_cast<int>(k), r.trials[k]);
      }
      results[done.job] = std::move(r);
      hand_out(rank);
    } catch (...) {
      // Let the other ranks finish, so no reply is left to confuse a later batch.
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace laylearn
