#include "median_gain.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <utility>

#include "suite_statistics.h"

namespace clearance::sim {
namespace {

// The passes of one scenario (both runs): nominal and biasing clearances, paired deltas.
struct Unit {
  std::vector<double> nominal, biasing, deltas;
};

// Medians over the units listed in `pick` (with repetition): suite gain and paired Δ.
std::pair<double, double> Gains(const std::vector<Unit>& units, const std::vector<size_t>& pick) {
  std::vector<double> n, b, d;
  for (const size_t i : pick) {
    n.insert(n.end(), units[i].nominal.begin(), units[i].nominal.end());
    b.insert(b.end(), units[i].biasing.begin(), units[i].biasing.end());
    d.insert(d.end(), units[i].deltas.begin(), units[i].deltas.end());
  }
  return {ComputeClearanceStats(std::move(b)).median - ComputeClearanceStats(std::move(n)).median,
          ComputeClearanceStats(std::move(d)).median};
}

// The interval of the resampled values that are finite (a resample may hold no pass of a variant).
GainInterval Interval(double estimate, std::vector<double> resampled) {
  resampled.erase(std::remove_if(resampled.begin(), resampled.end(), [](double x) { return !std::isfinite(x); }),
                  resampled.end());
  std::sort(resampled.begin(), resampled.end());
  return {estimate, Percentile(resampled, 0.025), Percentile(resampled, 0.975)};
}

}  // namespace

MedianGain BootstrapMedianGain(const std::vector<ScenarioKey>& scenarios, const std::vector<PassRow>& passes,
                               const Pairing& paired, int resamples, std::uint64_t seed) {
  std::map<ScenarioKey, size_t> index;  // -> unit, in the order given, then first seen
  std::vector<Unit> units;
  auto unit_of = [&](const ScenarioKey& key) -> Unit& {
    const auto [it, added] = index.try_emplace(key, units.size());
    if (added) units.emplace_back();
    return units[it->second];
  };
  for (const ScenarioKey& key : scenarios) unit_of(key);
  for (const PassRow& p : passes) {
    Unit& u = unit_of({p.scenario, p.seed});
    (p.variant == Variant::kNominal ? u.nominal : u.biasing).push_back(p.clearance);
  }
  for (const PassPair& q : paired.pairs) unit_of({q.a.scenario, q.a.seed}).deltas.push_back(q.delta());

  MedianGain g;
  g.scenarios = static_cast<int>(units.size());
  g.resamples = resamples;
  std::vector<size_t> pick(units.size());
  for (size_t i = 0; i < pick.size(); ++i) pick[i] = i;
  const auto [suite, pair] = Gains(units, pick);
  std::vector<double> suite_r, pair_r;
  std::mt19937_64 rng(seed);
  for (int r = 0; r < resamples && !units.empty(); ++r) {
    for (size_t& i : pick) i = static_cast<size_t>(rng() % units.size());
    const auto [s, p] = Gains(units, pick);
    suite_r.push_back(s);
    pair_r.push_back(p);
  }
  g.suite_median = Interval(suite, std::move(suite_r));
  g.paired_median = Interval(pair, std::move(pair_r));
  return g;
}

}  // namespace clearance::sim
