// The backend options every command that runs trials accepts (--backend, --robot-command,
// --robot-time-limit, --robot-tries: docs/evaluator.md), and the mpirun start they share: under
// mpirun every rank runs the command, rank 0 measures or learns and the others serve as robots.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>

#include "eval/backend.hpp"
#include "eval/mpi_session.hpp"

namespace laylearn::cli {

// Adds the four options to `cmd`, filling `into` (checked by apply_backend_override).
void add_backend_options(CLI::App& cmd, BackendOverride& into);

// Under mpirun: makes this process's MPI session; on a robot rank serves evaluations until rank 0
// stops and returns null with `served` set. Outside mpirun: null, `served` false.
std::unique_ptr<MpiSession> start_mpi(bool& served);

}  // namespace laylearn::cli
