#include <fmt/format.h>

#include "../input_error.h"
#include "ipopt_solver.h"
#include "nlopt_solver.h"
#include "solver.h"

namespace clearance {

std::vector<std::string> SolverNames() { return {"nlopt", "ipopt"}; }

std::unique_ptr<Solver> MakeSolver(const std::string& name, const SolverOptions& options) {
  if (name == "nlopt") return std::make_unique<NloptSolver>(options);
  if (name == "ipopt") return std::make_unique<IpoptSolver>(options);
  throw InputError(fmt::format("unknown solver '{}' (known: {})", name, fmt::join(SolverNames(), ", ")));
}

}  // namespace clearance
