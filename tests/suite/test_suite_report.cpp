// Suite reports rebuilt from synthetic run directories (sim/suite/suite_report.h,
// report_files.h, suite_statistics.h): statistics, the clearance CSVs, summary and timing,
// report.md, failed and unreadable runs, and the byte-identical merge of shards.

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "errors.h"
#include "files.h"
#include "passes_table.h"
#include "report_files.h"
#include "run_summary.h"
#include "run_timing.h"
#include "scratch_files.h"
#include "shards.h"
#include "suite_report.h"
#include "suite_statistics.h"
#include "text_format.h"

using namespace clearance;
using namespace clearance::sim;
namespace fs = std::filesystem;

namespace {

std::string Read(const fs::path& p) { return testing::ReadFile(p); }

fs::path Scratch(const std::string& name) { return testing::ScratchDir("test_suite_report", name, true); }

constexpr int kSteps = 120;  // control steps per run

// One scenario of the synthetic suite: a single pass of one agent, at `nominal` and `biasing`
// clearance [m] (a pedestrian at lateral offset 2.0 / 2.5 m from a 1.73 m wide ego, etc.).
struct Unit {
  std::string name;
  ObjectClass cls;
  Side side;
  double nominal, biasing;
};
const Unit kUnits[] = {{"peds", ObjectClass::kPedestrian, Side::kLeft, 0.885, 1.385},
                       {"bikes", ObjectClass::kCyclist, Side::kRight, 1.085, 1.885},
                       {"cars", ObjectClass::kCar, Side::kLeft, 1.285, 1.485}};

// A run directory as `clearance run` leaves it for the report: summary.json and timing.json,
// `ms` of solve time at every step; 5 solver iterations per step nominal, 8 biasing.
void WriteRunDir(const fs::path& dir, const Unit& u, bool biasing, double ms) {
  RunSummary s;
  s.scenario = u.name;
  s.biasing = biasing;
  s.seed = 11;
  s.solver = "nlopt-slsqp";
  s.metrics.steps = kSteps;
  Pass p;
  p.agent = "agent";
  p.object_class = u.cls;
  p.side = u.side;
  p.clearance = biasing ? u.biasing : u.nominal;
  p.time = 4.0;
  // Nominal passes at 8 m/s; biasing at 7, 6, 5 m/s and 0, 0.5, 1.0 s later over 6 s of driving.
  const int index = static_cast<int>(&u - kUnits);
  p.ego_speed = biasing ? 7.0 - index : 8.0;
  s.metrics.passes.push_back(p);
  s.metrics.duration = kSteps * 0.05;
  s.metrics.final_speed = 8.0;
  s.metrics.distance = 8.0 * s.metrics.duration - (biasing ? 4.0 * index : 0.0);
  s.metrics.min_clearance = p.clearance;
  s.metrics.mean_iterations = biasing ? 8.0 : 5.0;
  RunTiming t;
  t.scenario = s.scenario;
  t.biasing = biasing;
  t.seed = s.seed;
  t.solver = s.solver;
  t.solve_times.assign(kSteps, 1e-3 * ms);
  CreateDirectories(dir.string());
  WriteFileAtomic((dir / "timing.json").string(), DumpJson(RunTimingToJson(t)));
  WriteFileAtomic((dir / "summary.json").string(), DumpJson(RunSummaryToJson(s)));
}

// Writes the units with index % shards == shard into dir (run dirs + its manifest).
void WriteShard(const fs::path& dir, int shard, int shards, double ms) {
  ShardManifest m;
  m.suite = "synthetic";
  m.shard = shard;
  m.shards = shards;
  m.units = 3;
  for (int u = 0; u < 3; ++u) {
    if (u % shards != shard) continue;
    for (const Variant v : kVariants) {
      RunEntry e;
      e.unit = u;
      e.name = kUnits[u].name;
      e.variant = v;
      e.dir = fmt::format("runs/{}/{}", e.name, VariantName(v));
      e.ok = true;
      WriteRunDir(dir / e.dir, kUnits[u], v == Variant::kBiasing, ms);
      m.runs.push_back(e);
    }
  }
  fs::create_directories(dir / "shards");
  WriteFileAtomic(ManifestPath(dir.string(), shard, shards), DumpJson(ManifestJson(m)));
}

}  // namespace

TEST_CASE("clearance statistics: min, type-7 p10 and median, mean") {
  const ClearanceStats s = ComputeClearanceStats({5, 1, 4, 2, 3});
  CHECK(s.count == 5);
  CHECK(s.min == 1.0);
  CHECK(s.p10 == Approx(1.4));  // x[0.4] between 1 and 2
  CHECK(s.median == Approx(3.0));
  CHECK(s.mean == Approx(3.0));
  CHECK(ComputeClearanceStats({1, 2}).median == Approx(1.5));
  CHECK(std::isnan(ComputeClearanceStats({}).mean));
}

TEST_CASE("a suite directory is rebuilt into CSVs, summary, histogram and report") {
  const fs::path d = Scratch("single");
  WriteShard(d, 0, 1, 2.0);
  std::string png_error;
  const SuiteReport r = RebuildReport({d.string()}, d.string(), &png_error);
  CHECK(r.failed_runs() == 0);
  CHECK(r.runs.size() == 6);
  // Nominal clearances in unit order: 0.885, 1.085, 1.285; biasing 1.385, 1.885, 1.485.
  CHECK(Read(d / "clearance_nominal.csv") == "clearance\n0.885000\n1.085000\n1.285000\n");
  CHECK(Read(d / "clearance_biasing.csv") == "clearance\n1.385000\n1.885000\n1.485000\n");
  // passes.csv: a header and one row per pass, in run order; the paired view nominal → biasing.
  const std::vector<PassRow> rows = ReadPassesCsv((d / "passes.csv").string());
  REQUIRE(rows.size() == 6);
  CHECK(rows[0].scenario == "peds");
  CHECK(rows[0].variant == Variant::kNominal);
  CHECK(rows[1].variant == Variant::kBiasing);
  CHECK(rows[5].clearance == Approx(1.485));
  CHECK(r.paired.pairs.size() == 3);
  const auto j = nlohmann::json::parse(Read(d / "summary.json"));
  CHECK(j["runs"] == 6);
  CHECK(j["failed_runs"].empty());
  CHECK(j["variants"]["nominal"]["clearance"]["passes"] == 3);
  CHECK(j["variants"]["nominal"]["clearance"]["min"].get<double>() == Approx(0.885));
  CHECK(j["variants"]["nominal"]["clearance"]["median"].get<double>() == Approx(1.085));
  CHECK(j["variants"]["biasing"]["clearance"]["mean"].get<double>() == Approx((1.385 + 1.885 + 1.485) / 3));
  CHECK(j["variants"]["biasing"]["clearance_by_class"]["cyclist"]["passes"] == 1);
  CHECK(j["variants"]["biasing"]["clearance_by_class"]["cyclist"]["min"].get<double>() == Approx(1.885));
  CHECK(j["variants"]["biasing"]["clearance_by_class"]["static"]["passes"] == 0);
  CHECK(j["variants"]["biasing"]["clearance_by_class"]["static"]["min"].is_null());
  CHECK(j["variants"]["biasing"]["solver"]["mean_iterations"].get<double>() == Approx(8.0));
  CHECK(j["variants"]["nominal"]["solver"]["name"] == "nlopt-slsqp");
  CHECK(Read(d / "summary.json").find("_ms") == std::string::npos);  // no wall clock
  const auto t = nlohmann::json::parse(Read(d / "timing.json"));
  CHECK(t["nominal"]["mean_ms"].get<double>() == Approx(2.0));
  CHECK(t["biasing"]["max_ms"].get<double>() == Approx(2.0));
  CHECK(t["biasing"]["samples"] == 3 * kSteps);
  const std::string md = Read(d / "report.md");
  CHECK(md.find("| nominal | all | 3 | 0.89 | 0.93 | 1.08 | 1.08 |") != std::string::npos);
  CHECK(md.find("| nominal | pedestrian | 1 | 0.89 |") != std::string::npos);
  CHECK(md.find("| nlopt-slsqp (biasing) | 2.00 ms | 2.00 ms | 2.00 ms | 0 | 8.0 |") != std::string::npos);
  CHECK(md.find("[figure](runs/peds/nominal/figure.svg)") != std::string::npos);
  CHECK(md.find("3 passes matched nominal → biasing") != std::string::npos);
  CHECK(md.find("**0 got worse with biasing by more than 0.05 m.**") != std::string::npos);
  CHECK(j["paired_passes"]["matched"] == 3);
  CHECK(j["paired_passes"]["by_class"]["car"]["worst_delta"].get<double>() == Approx(0.2));
  // Median gain 1.485 − 1.085 = 0.4; paired Δ 0.5, 0.8, 0.2 with median 0.5; the intervals come
  // from resampling the three scenarios, so they stay within the scenarios' own figures.
  CHECK(j["median_gain"]["scenarios"] == 3);
  CHECK(j["median_gain"]["suite_median"]["estimate"].get<double>() == Approx(0.4));
  CHECK(j["median_gain"]["paired_median"]["estimate"].get<double>() == Approx(0.5));
  CHECK(j["median_gain"]["paired_median"]["lo"].get<double>() >= 0.2 - 1e-9);
  CHECK(j["median_gain"]["paired_median"]["hi"].get<double>() <= 0.8 + 1e-9);
  CHECK(md.find("Median gain, biasing − nominal: +0.400 m (95 % bootstrap interval ") != std::string::npos);
  CHECK(md.find("Median Δ: +0.500 m (95 % bootstrap interval ") != std::string::npos);
  CHECK(fs::exists(d / "histogram.svg"));
  if (png_error.empty()) {
    CHECK(Read(d / "histogram.png").substr(1, 3) == "PNG");
    CHECK(md.find("![clearance histograms](histogram.png)") != std::string::npos);
  } else {
    WARN("no PNG: " << png_error);
  }
}

TEST_CASE("collisions: the at-fault count and each kind per variant, every collision listed in the report") {
  const fs::path d = Scratch("collisions");
  WriteShard(d, 0, 1, 2.0);
  CHECK(Read(d / "report.md").find("## Collisions") == std::string::npos);  // none, no section
  const fs::path run = d / "runs/cars/biasing/summary.json";
  RunSummary s = RunSummaryFromJson(nlohmann::json::parse(Read(run)), run.string());
  s.metrics.collision_events = {
      {"car_7", ObjectClass::kCar, 3.5, CollisionKind::kEgoStopped, false, 0.0, 4.25, true},
      {"ped_2", ObjectClass::kPedestrian, 5.0, CollisionKind::kFront, true, 2.5, 1.25, false}};
  s.metrics.collisions = 2;
  s.metrics.collision_agents = {"car_7", "ped_2"};
  s.metrics.at_fault_collisions = 1;
  WriteFileAtomic(run.string(), DumpJson(RunSummaryToJson(s)));
  std::string png_error;
  RebuildReport({d.string()}, d.string(), &png_error);
  const auto j = nlohmann::json::parse(Read(d / "summary.json"));
  CHECK(j["variants"]["biasing"]["collisions"] == 2);
  CHECK(j["variants"]["biasing"]["at_fault_collisions"] == 1);
  CHECK(j["variants"]["biasing"]["collisions_by_kind"]["ego_stopped"] == 1);
  CHECK(j["variants"]["biasing"]["collisions_by_kind"]["front"] == 1);
  CHECK(j["variants"]["nominal"]["at_fault_collisions"] == 0);
  CHECK(j["variants"]["nominal"]["collisions_by_kind"].empty());
  const std::string md = Read(d / "report.md");
  CHECK(md.find("| biasing | 3 | 0 | 2 (1) | 1 |") != std::string::npos);
  CHECK(md.find("2 collisions, each at its first contact") != std::string::npos);
  CHECK(md.find("| cars | biasing | car_7 | car | 3.50 | ego_stopped | no | 0.00 | 4.25 | yes |") != std::string::npos);
  CHECK(md.find("| cars | biasing | ped_2 | pedestrian | 5.00 | front | yes | 2.50 | 1.25 | no (SUMO's report) |") !=
        std::string::npos);
}

TEST_CASE("shards in separate directories merge byte-identically to the single run") {
  const fs::path single = Scratch("merge_single"), a = Scratch("merge_a"), b = Scratch("merge_b"),
                 out = Scratch("merge_out");
  WriteShard(single, 0, 1, 2.0);
  WriteShard(a, 0, 2, 3.0);  // other wall-clock times: only timing differs
  WriteShard(b, 1, 2, 5.0);
  std::string e1, e2;
  RebuildReport({single.string()}, single.string(), &e1);
  RebuildReport({a.string(), b.string()}, out.string(), &e2);
  for (const char* f : {"summary.json", "clearance_nominal.csv", "clearance_biasing.csv", "passes.csv", "histogram.svg"}) {
    CAPTURE(f);
    CHECK(Read(single / f) == Read(out / f));
  }
  CHECK(Read(single / "timing.json") != Read(out / "timing.json"));
  // A missing shard is refused, naming it; so is a shard given twice.
  CHECK_THROWS_WITH(RebuildReport({a.string()}, out.string(), nullptr), Catch::Contains("shard 1 of 2"));
  CHECK_THROWS_WITH(RebuildReport({a.string(), a.string(), b.string()}, out.string(), nullptr),
                    Catch::Contains("appears twice"));
  CHECK_THROWS_AS(RebuildReport({single.string(), a.string()}, out.string(), nullptr), InputError);
  // --partial: the report is written from shard 0 alone and says shard 1 is missing.
  const SuiteReport partial_report = RebuildReport({a.string()}, out.string(), nullptr, true);
  CHECK(partial_report.missing_shards == std::vector<int>{1});
  const auto partial = nlohmann::json::parse(Read(out / "summary.json"));
  CHECK(partial["missing_shards"] == std::vector<int>{1});
  CHECK(partial["runs"] == 4);
  CHECK(Read(out / "report.md").find("**Partial report:** shard(s) 1 of 2 missing.") != std::string::npos);
}

TEST_CASE("failed and unreadable runs are reported, the rest still counted") {
  const fs::path d = Scratch("failed");
  WriteShard(d, 0, 1, 2.0);
  // Unit 1 biasing crashed; unit 2 nominal left a broken summary.json.
  const std::string path = ManifestPath(d.string(), 0, 1);
  auto m = ManifestFromJson(nlohmann::json::parse(Read(path)), path);
  for (RunEntry& e : m.runs) {
    if (e.unit == 1 && e.variant == Variant::kBiasing) {
      e.ok = false;
      e.error = "killed by signal 11 (SIGSEGV)";
    }
  }
  WriteFileAtomic(path, DumpJson(ManifestJson(m)));
  WriteFileAtomic((d / "runs/cars/nominal/summary.json").string(), "{\"steps\": ");
  const SuiteReport r = RebuildReport({d.string()}, d.string(), nullptr);
  CHECK(r.failed_runs() == 2);
  const auto j = nlohmann::json::parse(Read(d / "summary.json"));
  CHECK(j["failed_runs"].size() == 2);
  CHECK(j["variants"]["nominal"]["clearance"]["passes"] == 2);
  CHECK(j["variants"]["biasing"]["clearance"]["passes"] == 2);
  const std::string md = Read(d / "report.md");
  CHECK(md.find("- `bikes` (biasing): killed by signal 11") != std::string::npos);
  CHECK(md.find("runs/cars/nominal/summary.json: not valid JSON") != std::string::npos);
}

TEST_CASE("the report pairs passing speed with clearance and measures the time biasing loses") {
  const fs::path d = Scratch("speed");
  WriteShard(d, 0, 1, 2.0);
  std::string png_error;
  const SuiteReport r = RebuildReport({d.string()}, d.string(), &png_error);
  REQUIRE(r.variants[1].pass_speeds.size() == 3);
  CHECK(r.variants[1].pass_speeds[2].speed == 5.0);
  CHECK(r.variants[1].pass_speeds[2].clearance == Approx(1.485));
  CHECK(r.variants[0].speed.median == Approx(8.0));
  CHECK(r.variants[1].speed.min == Approx(5.0));
  // Time lost: ΔT + ΔD / v_final = 0, 4/8, 8/8 s.
  CHECK(r.time_lost.scenarios == 3);
  CHECK(r.time_lost.median == Approx(0.5));
  CHECK(r.time_lost.max == Approx(1.0));
  const auto j = nlohmann::json::parse(Read(d / "summary.json"));
  CHECK(j["time_lost"]["mean"].get<double>() == Approx(0.5));
  CHECK(j["variants"]["biasing"]["pass_speed"]["mean"].get<double>() == Approx(6.0));
  const std::string svg = Read(d / "speed_clearance.svg");
  CHECK(svg.find("data-variant=\"biasing\"") != std::string::npos);
  CHECK(svg.find("3 passes") != std::string::npos);
  const std::string md = Read(d / "report.md");
  CHECK(md.find("[speed_clearance.svg](speed_clearance.svg)") != std::string::npos);
  CHECK(md.find("| biasing | 3 | 5.00 | 5.20 | 6.00 | 6.00 |") != std::string::npos);
  CHECK(md.find("over 3 scenarios: median 0.50 s, mean 0.50 s, max 1.00 s") != std::string::npos);
}

TEST_CASE("any bytes in a failed run's message or summary: the report survives, its files stay valid") {
  const fs::path d = Scratch("garbage");
  WriteShard(d, 0, 1, 2.0);
  const std::string path = ManifestPath(d.string(), 0, 1);
  auto m = ManifestFromJson(nlohmann::json::parse(Read(path)), path);
  // A child's message with invalid UTF-8, control characters, a line break and Markdown syntax.
  const std::string message = std::string("agents[0].at.lane: lane '\xff\xfe' not in map |x| `y`\nline two\x01\x1b[31m") +
                              std::string(1, '\0') + "end";
  for (RunEntry& e : m.runs) {
    if (e.unit == 1 && e.variant == Variant::kBiasing) {
      e.ok = false;
      e.error = message;
    }
  }
  WriteFileAtomic(path, DumpJson(ManifestJson(m)));
  // Garbage where summaries should be: random bytes, a string that is not UTF-8, deep nesting.
  std::string noise;
  for (int i = 0; i < 4096; ++i) noise += static_cast<char>((i * 7919 + 13) % 256);
  WriteFileAtomic((d / "runs/cars/nominal/summary.json").string(), noise);
  WriteFileAtomic((d / "runs/cars/biasing/summary.json").string(), "{\"scenario\": \"\xc3\x28\", \"steps\": 3}");
  WriteFileAtomic((d / "runs/bikes/nominal/summary.json").string(), std::string(100000, '['));

  SuiteReport r;
  REQUIRE_NOTHROW(r = RebuildReport({d.string()}, d.string(), nullptr));
  CHECK(r.failed_runs() == 4);
  // Every file the report wrote is valid UTF-8, the JSON ones valid JSON.
  const auto j = nlohmann::json::parse(Read(d / "summary.json"));
  CHECK(j["failed_runs"].size() == 4);
  const std::string md = Read(d / "report.md");
  CHECK(ValidUtf8(md) == md);
  // One line per failed run, its message intact but harmless.
  const size_t at = md.find("- `bikes` (biasing): agents[0].at.lane: lane '\xef\xbf\xbd\xef\xbf\xbd' not in map \\|x\\| \\`y\\` line two");
  CHECK(at != std::string::npos);
  CHECK(md.find('\n', at) > md.find("end", at));
  CHECK(md.find("runs/cars/nominal/summary.json: not valid JSON") != std::string::npos);
  CHECK(md.find("nested deeper than 64 levels") != std::string::npos);
  for (const char* f : {"clearance_nominal.csv", "clearance_biasing.csv", "histogram.svg"}) {
    const std::string text = Read(d / f);
    CHECK(ValidUtf8(text) == text);
  }
}

