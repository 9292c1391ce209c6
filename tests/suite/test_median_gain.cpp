// The bootstrap intervals of a suite's gain from biasing (sim/suite/median_gain.h).

#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "median_gain.h"
#include "paired_passes.h"

using namespace clearance::sim;

namespace {

PassRow Row(const std::string& scenario, Variant v, int n, double clearance) {
  PassRow r;
  r.scenario = scenario;
  r.seed = 3;
  r.variant = v;
  r.agent = "a";
  r.agent_pass = n;
  r.clearance = clearance;
  return r;
}

struct Suite {
  std::vector<ScenarioKey> scenarios;
  std::vector<PassRow> passes, nominal, biasing;
  // `count` passes of one agent in scenario `name`: nominal at `n`, biasing at `b`.
  void Add(const std::string& name, int count, double n, double b) {
    scenarios.emplace_back(name, 3);
    for (int i = 0; i < count; ++i) {
      nominal.push_back(Row(name, Variant::kNominal, i, n));
      biasing.push_back(Row(name, Variant::kBiasing, i, b));
    }
    passes.insert(passes.end(), nominal.end() - count, nominal.end());
    passes.insert(passes.end(), biasing.end() - count, biasing.end());
  }
  MedianGain Gain(std::uint64_t seed = kGainSeed) const {
    return BootstrapMedianGain(scenarios, passes, PairPasses(nominal, biasing), kGainResamples, seed);
  }
};

}  // namespace

TEST_CASE("The median gain is the difference of the suite's medians, bracketed by resampling its scenarios") {
  Suite s;
  for (int k = 0; k < 10; ++k) s.Add("s" + std::to_string(k), 3, 1.0 + 0.1 * k, 1.0 + 0.15 * k);
  s.scenarios.emplace_back("no_passes", 3);
  const MedianGain g = s.Gain();
  CHECK(g.scenarios == 11);
  CHECK(g.resamples == kGainResamples);
  // Nominal median 1.45 (between s4 and s5), biasing median 1.675.
  CHECK(g.suite_median.estimate == Approx(0.225));
  CHECK(g.paired_median.estimate == Approx(0.225));  // Δ = 0.05 k, median of 0 … 0.45
  for (const GainInterval& i : {g.suite_median, g.paired_median}) {
    CHECK(i.lo < i.estimate);
    CHECK(i.estimate < i.hi);
    CHECK(i.lo > 0.0);
    CHECK(i.hi < 0.45);
  }
  // Deterministic: the same seed gives the same interval, another seed another one.
  const MedianGain again = s.Gain();
  CHECK(again.suite_median.lo == g.suite_median.lo);
  CHECK(again.paired_median.hi == g.paired_median.hi);
  const MedianGain other = s.Gain(1);
  CHECK((other.suite_median.lo != g.suite_median.lo || other.suite_median.hi != g.suite_median.hi));
}

TEST_CASE("A gain that rests on one drive has an interval reaching down to no gain") {
  Suite s;
  for (int k = 0; k < 9; ++k) s.Add("same" + std::to_string(k), 1, 1.0, 1.0);
  s.Add("one_drive", 20, 1.0, 1.5);  // most of the passes, all of the gain
  const MedianGain g = s.Gain();
  CHECK(g.suite_median.estimate == Approx(0.5));
  CHECK(g.paired_median.estimate == Approx(0.5));
  // About a third of the resamples leave the drive out.
  CHECK(g.suite_median.lo == Approx(0.0));
  CHECK(g.paired_median.lo == Approx(0.0));
  CHECK(g.suite_median.hi == Approx(0.5));
}

TEST_CASE("Resamples without a pass of a variant are left out; no pass at all gives no figure") {
  Suite s;
  s.Add("both", 2, 1.0, 1.2);
  s.scenarios.emplace_back("nominal_only", 3);
  s.passes.push_back(Row("nominal_only", Variant::kNominal, 0, 0.8));
  const MedianGain g = s.Gain();
  CHECK(g.scenarios == 2);
  CHECK(std::isfinite(g.suite_median.lo));
  CHECK(std::isfinite(g.suite_median.hi));
  CHECK(g.paired_median.estimate == Approx(0.2));

  const MedianGain none = BootstrapMedianGain({{"empty", 1}}, {}, Pairing{});
  CHECK(none.scenarios == 1);
  CHECK(std::isnan(none.suite_median.estimate));
  CHECK(std::isnan(none.suite_median.lo));
  CHECK(std::isnan(none.paired_median.hi));
  CHECK(std::isnan(BootstrapMedianGain({}, {}, Pairing{}).suite_median.estimate));
}
