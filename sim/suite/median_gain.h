#pragma once
// How sure a suite's gain from biasing is. The suite's median clearance is taken over all the
// passes of all its drives, and the drives decide the mix of passes (a city suite's passes fall
// into groups with gaps between them, where the median can jump). So the gain gets a percentile
// bootstrap interval that resamples scenarios, each with both of its runs: the passes of one
// drive are not independent draws. Two figures, resampled the same way:
//   - the suite median gain: median of the biasing passes − median of the nominal passes;
//   - the paired median: the median of Δ = biasing − nominal over the paired passes.
// Deterministic: std::mt19937_64 with a fixed seed, indices drawn by modulo
// (std::uniform_int_distribution differs between standard libraries).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "paired_passes.h"
#include "passes_table.h"

namespace clearance::sim {

struct GainInterval {
  double estimate = 0.0;      ///< on the suite as it is [m]; NaN without passes
  double lo = 0.0, hi = 0.0;  ///< 2.5 % and 97.5 % percentiles over the resamples [m]
};

/// A scenario of the suite: its name and seed, as in passes.csv.
using ScenarioKey = std::pair<std::string, unsigned>;

struct MedianGain {
  int scenarios = 0;  ///< resampled units: the scenarios with a successful run, passes or not
  int resamples = 0;
  GainInterval suite_median;
  GainInterval paired_median;
};

inline constexpr int kGainResamples = 2000;
inline constexpr std::uint64_t kGainSeed = 617006;

/// `scenarios`: every scenario with a successful run (a drive without passes is a draw too);
/// `passes`: every pass of both variants; `paired`: nominal (a) paired with biasing (b). A pass
/// of a scenario not listed is added as one.
MedianGain BootstrapMedianGain(const std::vector<ScenarioKey>& scenarios, const std::vector<PassRow>& passes,
                               const Pairing& paired, int resamples = kGainResamples,
                               std::uint64_t seed = kGainSeed);

}  // namespace clearance::sim
