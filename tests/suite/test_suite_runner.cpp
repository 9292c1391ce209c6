// The suite runner (sim/suite/suite_runner.h): failing, crashing and hanging runs are recorded
// and the suite goes on; shards run apart merge identically. With a fake `clearance run`
// (tests/suite/fake_clearance.sh), so no SUMO is needed. The end-to-end suite with the real
// binary, locally, sharded and on Slurm, is tests/suite/*.sh.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "report_files.h"
#include "scratch_files.h"
#include "shards.h"
#include "suite_file.h"
#include "suite_runner.h"

using namespace clearance;
using namespace clearance::sim;
namespace fs = std::filesystem;

namespace {

// A virtual suite file next to the scenarios: relative paths resolve against scenarios/.
const std::string kSource = std::string(CLEARANCE_SOURCE_DIR) + "/scenarios/test_suite.yaml";
const std::string kFakeClearance = std::string(CLEARANCE_SOURCE_DIR) + "/tests/suite/fake_clearance.sh";

std::string Read(const fs::path& p) { return testing::ReadFile(p); }

// Runs by the fake clearance into `out`, `jobs` at a time, without progress lines.
SuiteRunOptions FakeRuns(int jobs, const std::string& out) {
  SuiteRunOptions o;
  o.executable = kFakeClearance;
  o.jobs = jobs;
  o.progress = false;
  o.out = out;
  return o;
}

// Not created: the runner makes the suite directory itself.
fs::path Scratch(const std::string& name) { return testing::ScratchDir("test_suite_runner", name, false); }

}  // namespace

TEST_CASE("the runner records failing and crashing runs, goes on, and shards merge identically") {
  const std::string yaml = R"(
version: 1
name: fake
scenarios: [two_pedestrians.yaml]
variations:
  - {name: crash, base: two_pedestrians.yaml, count: 1}
  - {name: broken, base: two_pedestrians.yaml, count: 1}
  - {name: fine, base: two_pedestrians.yaml, count: 2}
)";
  const SuiteConfig suite = ParseSuite(yaml, kSource);
  const fs::path all = Scratch("all");
  SuiteRunOptions o = FakeRuns(3, all.string());
  const SuiteRunSummary s = RunSuite(suite, o);
  CHECK(s.runs == 10);
  CHECK(s.failed == 2);
  const auto m = ManifestFromJson(nlohmann::json::parse(Read(ManifestPath(all.string(), 0, 1))), "manifest");
  REQUIRE(m.runs.size() == 10);
  CHECK(m.units == 5);
  for (const RunEntry& e : m.runs) {
    CAPTURE(e.name, VariantName(e.variant), e.error);
    const bool crash = e.name == "crash_000" && e.variant == Variant::kBiasing;
    const bool broken = e.name == "broken_000" && e.variant == Variant::kNominal;
    CHECK(e.ok == !(crash || broken));
    if (crash) CHECK_THAT(e.error, Catch::Contains("killed by signal 11"));
    if (broken) CHECK_THAT(e.error, Catch::Contains("exit status 2") && Catch::Contains("no lane 'XX_9'"));
    CHECK(fs::exists(all / "runs" / e.name / "scenario.yaml"));
    CHECK(fs::exists(all / "runs" / e.name / (std::string(VariantName(e.variant)) + ".log")));
  }
  // The crashed child's temporary directory is gone with it (it had no time to remove it).
  for (const auto& f : fs::directory_iterator(all / "runs" / "crash_000")) {
    CAPTURE(f.path());
    CHECK(f.path().filename().string().find(".tmp-") == std::string::npos);
  }
  // The report was written and returned: 4 nominal passes at 1.0 m, 4 biasing at 1.5 m.
  REQUIRE(s.report.has_value());
  CHECK(s.report->failed_runs() == 2);
  CHECK(s.report->runs.size() == 10);
  CHECK(Read(all / "clearance_nominal.csv") == "clearance\n1.000000\n1.000000\n1.000000\n1.000000\n");
  CHECK(Read(all / "clearance_biasing.csv") == "clearance\n1.500000\n1.500000\n1.500000\n1.500000\n");
  CHECK(Read(all / "report.md").find("- `crash_000` (biasing): killed by signal 11") != std::string::npos);

  // Two shards in two directories, merged by the report: byte-identical deterministic files.
  const fs::path a = Scratch("shard_a"), b = Scratch("shard_b"), merged = Scratch("merged");
  o.out = a.string();
  o.shard = {0, 2};
  const SuiteRunSummary sa = RunSuite(suite, o);
  o.out = b.string();
  o.shard = {1, 2};
  const SuiteRunSummary sb = RunSuite(suite, o);
  CHECK(sa.runs + sb.runs == 10);
  CHECK(sa.failed + sb.failed == 2);
  CHECK_FALSE(sa.report.has_value());  // shards do not report on their own
  CHECK_FALSE(sb.report.has_value());
  CHECK_FALSE(fs::exists(a / "summary.json"));
  const SuiteReport r = RebuildReport({a.string(), b.string()}, merged.string(), nullptr);
  CHECK(r.failed_runs() == 2);
  CHECK(r.shards == 2);
  for (const char* f : {"summary.json", "clearance_nominal.csv", "clearance_biasing.csv", "histogram.svg"}) {
    CAPTURE(f);
    CHECK(Read(all / f) == Read(merged / f));
  }
  // Re-running unsharded into a shard's directory replaces the old sharding's manifests.
  o.out = a.string();
  o.shard = {0, 1};
  RunSuite(suite, o);
  CHECK_FALSE(fs::exists(ManifestPath(a.string(), 0, 2)));
  CHECK(Read(all / "summary.json") == Read(a / "summary.json"));
}

TEST_CASE("a run over its time limit is killed and recorded") {
  const std::string yaml = "version: 1\nname: slow\nvariations:\n  - {name: hang, base: two_pedestrians.yaml, count: 1}\n";
  SuiteRunOptions o = FakeRuns(2, Scratch("timeout").string());
  o.timeout = 0.5;
  const SuiteRunSummary s = RunSuite(ParseSuite(yaml, kSource), o);
  CHECK(s.failed == 2);
  const auto m = ManifestFromJson(nlohmann::json::parse(Read(ManifestPath(o.out, 0, 1))), "manifest");
  REQUIRE(m.runs.size() == 2);
  CHECK_THAT(m.runs[0].error, Catch::Contains("timeout"));
}

TEST_CASE("a run that fails when the suite is run again leaves none of its earlier outputs behind") {
  const std::string yaml = "version: 1\nname: again\nvariations:\n  - {name: fine, base: two_pedestrians.yaml, count: 1}\n";
  const SuiteConfig suite = ParseSuite(yaml, kSource);
  const fs::path dir = Scratch("again");
  const SuiteRunOptions o = FakeRuns(2, dir.string());
  CHECK(RunSuite(suite, o).failed == 0);
  const fs::path nominal = dir / "runs" / "fine_000" / "nominal", biasing = dir / "runs" / "fine_000" / "biasing";
  REQUIRE(fs::exists(nominal / "summary.json"));
  REQUIRE(fs::exists(biasing / "summary.json"));
  std::ofstream(biasing / "notes.txt") << "the user's, not clearance's\n";

  setenv("FAKE_CLEARANCE_FAIL", "1", 1);
  const SuiteRunSummary s = RunSuite(suite, o);
  unsetenv("FAKE_CLEARANCE_FAIL");
  CHECK(s.failed == 2);
  // The earlier outputs are gone (they would read as this run's); the user's file is kept.
  CHECK_FALSE(fs::exists(nominal));
  CHECK_FALSE(fs::exists(biasing / "summary.json"));
  CHECK_FALSE(fs::exists(biasing / ".clearance-run"));
  CHECK(Read(biasing / "notes.txt") == "the user's, not clearance's\n");
  REQUIRE(s.report.has_value());
  CHECK(s.report->failed_runs() == 2);
  CHECK(Read(dir / "clearance_nominal.csv") == "clearance\n");
}
