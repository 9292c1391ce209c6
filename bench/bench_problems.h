#pragma once
// A fixed, seeded set of MPC problems for solver benchmarks: straight, curved and S-shaped
// references at urban speeds, initial offsets, narrowing tubes and, with biasing, objects on
// both sides. Deterministic for a given seed (the generator is written out, not std::*_distribution).

#include <cstdint>
#include <vector>

#include "mpc_problem.h"

namespace clearance::bench {

std::vector<MpcProblem> MakeBenchProblems(int count, bool biasing, std::uint64_t seed, int N = 60);

}  // namespace clearance::bench
