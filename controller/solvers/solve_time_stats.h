#pragma once
// Summary of measured solve times (Table I's columns): mean, p99 and max in milliseconds.

#include <vector>

namespace clearance {

struct SolveTimeStats {
  int samples = 0;
  double mean_ms = 0.0;
  double p99_ms = 0.0;  ///< nearest-rank 99th percentile: the ⌈0.99 n⌉-th smallest
  double max_ms = 0.0;
};

/// `solve_times` in [s]; InputError for a negative or non-finite time. All zero when empty.
SolveTimeStats ComputeSolveTimeStats(const std::vector<double>& solve_times);

}  // namespace clearance
