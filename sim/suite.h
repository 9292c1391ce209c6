#pragma once
// Scenario suites (docs/suites.md): a suite file lists scenario files and sets of generated
// variations (seeded random placement and motion of pedestrians, cyclists, parked cars,
// oncoming traffic, target speeds) over the maps. Every scenario ("unit") is run twice on the
// same seed, biasing off ("nominal") and on ("biasing"), each run a `clearance run` child
// process (libsumo holds one simulation per process), several at a time.
//
// Determinism: the generator uses std::mt19937 (its output sequence is fixed by the standard)
// seeded through std::seed_seq (also fixed), and draws its numbers with SuiteRng below rather
// than std::uniform_*_distribution, whose algorithms are implementation-defined: the same suite
// file generates the same scenarios with any standard library.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "scenario.h"

namespace clearance::sim {

/// Deterministic draws from std::mt19937.
class SuiteRng {
 public:
  explicit SuiteRng(std::seed_seq& seq) : engine_(seq) {}
  explicit SuiteRng(std::uint32_t seed) : engine_(seed) {}
  std::uint32_t Next() { return static_cast<std::uint32_t>(engine_()); }
  /// [0, 1) with 53 random bits: (a·2^26 + b) / 2^53 with a = Next() >> 5, b = Next() >> 6.
  double Unit();
  /// lo + (hi − lo)·Unit(); exactly lo when lo == hi.
  double Uniform(double lo, double hi);
  /// Uniform integer in [lo, hi] by rejection (no modulo bias). Precondition lo ≤ hi.
  int Integer(int lo, int hi);

 private:
  std::mt19937 engine_;
};

/// A value drawn uniformly from [lo, hi]; a scalar in the file gives lo == hi.
struct Range {
  double lo = 0.0, hi = 0.0;
};

/// How a set of variations adds agents of one type.
struct AgentGenerator {
  AgentKind kind = AgentKind::kStandingPedestrian;
  int count_min = 0, count_max = 0;          ///< number of agents, uniform in [min, max]
  std::vector<std::string> lanes;            ///< standing/parked: lane chosen uniformly
  std::vector<std::vector<std::string>> routes;  ///< moving: route chosen uniformly
  Range pos, offset, heading_offset_deg;     ///< standing/parked placement [m, m, deg]
  Range depart, depart_pos, speed;           ///< moving agents [s, m, m/s]
  Range arrival_pos{-1.0, -1.0};             ///< walking pedestrians [m], < 0: end of route
  Range length, width;                       ///< [m]; 0 = class default
  double min_spacing = 0.0;  ///< standing/parked: min. distance along a lane to other placed agents [m]
};

/// `count` scenarios generated from a base scenario file: its map, ego, controller and planner
/// settings, with generated agents (replacing the base's unless keep_agents) and target speed.
struct VariationSet {
  std::string name;
  std::string base;            ///< resolved path of the base scenario file
  int count = 1;
  bool keep_agents = false;
  bool has_target_speed = false;
  Range target_speed;          ///< [m/s]; also the start speed
  double duration = 0.0;       ///< [s]; 0 keeps the base's
  std::vector<AgentGenerator> agents;
};

struct SuiteConfig {
  int version = 1;
  std::string name;            ///< defaults to the file's stem
  std::string description;
  unsigned seed = 1;           ///< generator seed
  std::vector<std::string> scenarios;  ///< resolved scenario file paths, run as they are
  std::vector<VariationSet> variations;
  std::string source;          ///< the suite file
};

/// Reads and checks a suite file (YAML). InputError naming the file and key path for bad
/// YAML, unknown keys, wrong types, bad ranges, missing scenario or base files.
SuiteConfig LoadSuiteFile(const std::string& path);
SuiteConfig ParseSuite(const std::string& yaml_text, const std::string& source);

/// One scenario of the suite, run nominal and biasing.
struct SuiteUnit {
  int index = 0;
  std::string name;  ///< unique; a scenario file's name, or "<set>_<NNN>" for a variation
  Scenario scenario;
};

/// The suite's scenarios in order: the scenario files, then every variation set's variations.
/// Variation i of set S draws from std::mt19937 seeded with seed_seq{suite seed, FNV-1a(S), i};
/// its SUMO seed is drawn first, uniform in 1..999999; drawn values are rounded to 1e-3.
/// InputError if a generated agent cannot be placed.
std::vector<SuiteUnit> ExpandSuite(const SuiteConfig& suite);

/// Generates variation `i` of `set` (exposed for tests).
Scenario GenerateVariation(const SuiteConfig& suite, const VariationSet& set, int i);

/// "I/N" with 0 ≤ I < N; InputError otherwise.
struct Shard {
  int index = 0, count = 1;
};
Shard ParseShard(const std::string& text);
/// Units of shard s: those with index % count == s.index (both variants of a unit stay together).
std::vector<int> ShardUnits(int units, const Shard& s);

struct SuiteRunOptions {
  std::string out;                 ///< suite directory
  int jobs = 1;                    ///< parallel `clearance run` processes
  Shard shard;
  std::string executable;          ///< the `clearance` binary to spawn
  std::vector<std::string> run_args;  ///< extra arguments for every `clearance run` (e.g. --solver X)
  double timeout = 0.0;            ///< per run [s]; 0: none. A run over time is killed and fails.
  bool progress = true;            ///< progress line on stderr (redrawn on a terminal)
  bool report = true;              ///< rebuild the report when done (only for an unsharded run)
};

struct SuiteRunSummary {
  int runs = 0;
  int failed = 0;
};

/// Writes DIR/runs/<unit>/scenario.yaml for this shard's units, runs each nominal and biasing
/// into DIR/runs/<unit>/{nominal,biasing} (log in <variant>.log), records every outcome in the
/// shard manifest DIR/shards/<I>_of_<N>.json and, unsharded, writes the report. A run that fails
/// or crashes is recorded with its error and the suite goes on.
SuiteRunSummary RunSuite(const SuiteConfig& suite, const SuiteRunOptions& options);

/// The current process's executable (/proc/self/exe).
std::string SelfExecutable();

}  // namespace clearance::sim
