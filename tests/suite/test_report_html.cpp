// report.html and the overlaid profiles of a suite (sim/suite/report_html.h, report_files.h),
// from synthetic run directories: paired passes, the page's sections and sortable tables,
// nothing fetched from the network, links only to files that exist, one profile.svg per
// scenario with both variants.

#include <filesystem>
#include <regex>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "files.h"
#include "report_files.h"
#include "report_html.h"
#include "run_profile.h"
#include "run_summary.h"
#include "run_timing.h"
#include "scratch_files.h"
#include "shards.h"
#include "text_format.h"

using namespace clearance;
using namespace clearance::sim;
namespace fs = std::filesystem;

namespace {

// Scenario "street": ped_a passed once (0.9 → 1.5 m), ped_b twice nominal and once biasing;
// scenario "lone" has only its nominal run.
Pass MakePass(const std::string& agent, double clearance, double time) {
  Pass p;
  p.agent = agent;
  p.object_class = ObjectClass::kPedestrian;
  p.clearance = clearance;
  p.time = time;
  return p;
}

void WriteRun(const fs::path& dir, const std::string& name, bool biasing, const std::vector<Pass>& passes,
              bool profile) {
  RunSummary s;
  s.scenario = name;
  s.biasing = biasing;
  s.solver = "sqp";
  s.metrics.steps = 10;
  s.metrics.passes = passes;
  s.metrics.min_clearance = passes.empty() ? INFINITY : passes[0].clearance;
  RunTiming t{name, biasing, 0, "sqp", std::vector<double>(10, 1e-3)};
  CreateDirectories(dir.string());
  WriteFileAtomic((dir / "timing.json").string(), DumpJson(RunTimingToJson(t)));
  WriteFileAtomic((dir / "summary.json").string(), DumpJson(RunSummaryToJson(s)));
  WriteFileAtomic((dir / "figure.svg").string(), "<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n");
  if (profile) {
    RunProfile p;
    p.scenario = name;
    p.biasing = biasing;
    for (int k = 0; k < 10; ++k) {
      p.t.push_back(0.05 * (k + 1));
      p.arc.push_back(k);
      p.offset.push_back(biasing ? -0.3 : 0.0);
      p.reference.push_back(0.0);
      p.tube_min.push_back(-1.0);
      p.tube_max.push_back(1.0);
      p.u.push_back(0.0);
      p.kappa.push_back(0.0);
      p.s.push_back(1.0);
      p.speed.push_back(8.0);
    }
    WriteFileAtomic((dir / "profile.json").string(), DumpJson(RunProfileToJson(p)));
  }
}

fs::path WriteSuite(const std::string& name) {
  const fs::path d = testing::ScratchDir("test_report_html", name);
  ShardManifest m;
  m.suite = "html<&>";
  m.units = 2;
  auto entry = [&](int unit, const std::string& n, Variant v, bool ok) {
    m.runs.push_back({unit, n, v, fmt::format("runs/{}/{}", n, VariantName(v)), ok, ok ? "" : "crashed", "", ""});
  };
  WriteRun(d / "runs/street/nominal", "street", false,
           {MakePass("ped_a", 0.9, 2.0), MakePass("ped_b", 1.0, 3.0), MakePass("ped_b", 1.1, 9.0)}, true);
  WriteRun(d / "runs/street/biasing", "street", true, {MakePass("ped_a", 1.5, 2.0), MakePass("ped_b", 1.4, 3.0)}, true);
  WriteRun(d / "runs/lone/nominal", "lone", false, {MakePass("ped_c", 2.0, 1.0)}, false);
  entry(0, "street", Variant::kNominal, true);
  entry(0, "street", Variant::kBiasing, true);
  entry(1, "lone", Variant::kNominal, true);
  entry(1, "lone", Variant::kBiasing, false);
  fs::create_directories(d / "shards");
  WriteFileAtomic(ManifestPath(d.string(), 0, 1), DumpJson(ManifestJson(m)));
  return d;
}

}  // namespace

TEST_CASE("report.html pairs the k-th pass of an agent with its k-th in the other variant of the scenario") {
  const fs::path d = WriteSuite("pairs");
  RebuildReport({d.string()}, d.string(), nullptr);
  const std::string html = testing::ReadFile(d / "report.html");
  // ped_b's second nominal pass has no partner, nor has lone's pass (its biasing run failed).
  CHECK(html.find("<p>2 passes paired (") != std::string::npos);
  CHECK(html.find(", 2 without a counterpart") != std::string::npos);
  CHECK(html.find("<title>street ped_a (pedestrian): 0.90 → 1.50 m</title>") != std::string::npos);
  CHECK(html.find("<title>street ped_b (pedestrian): 1.00 → 1.40 m</title>") != std::string::npos);
  CHECK(html.find("1.10 →") == std::string::npos);
}

TEST_CASE("report.html: sections, sortable tables, the inline histogram, links to what exists, nothing fetched") {
  const fs::path d = WriteSuite("page");
  RebuildReport({d.string()}, d.string(), nullptr);
  const std::string html = testing::ReadFile(d / "report.html");
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(html.find("<title>Suite html&lt;&amp;&gt;</title>") != std::string::npos);
  for (const char* id : {"id=\"histogram\"", "id=\"by-class\"", "id=\"pairs\"", "id=\"safety-table\"",
                         "id=\"solver-table\"", "id=\"runs-table\"", "id=\"scenarios\"", "id=\"failed\"",
                         "id=\"median-gain\""}) {
    CAPTURE(id);
    CHECK(html.find(id) != std::string::npos);
  }
  CHECK(html.find("class=\"panel\" data-variant=\"nominal\"") != std::string::npos);  // histogram.svg inline
  CHECK(html.find("<?xml") == std::string::npos);
  CHECK(html.find("2 passes paired") != std::string::npos);
  CHECK(html.find("<td class=\"num\" data-v=\"0.600000\">0.60</td>") != std::string::npos);  // Δ of ped_a
  int sortable = 0;
  for (size_t p = html.find("class=\"sortable\""); p != std::string::npos; p = html.find("class=\"sortable\"", p + 1)) {
    ++sortable;
  }
  CHECK(sortable == 5);
  // Only the SVG namespace is a URL; every href/src is a relative file that exists.
  for (size_t p = html.find("http"); p != std::string::npos; p = html.find("http", p + 1)) {
    CHECK(html.compare(p, 26, "http://www.w3.org/2000/svg") == 0);
  }
  std::regex link("(href|src)=\"([^\"]+)\"");
  int links = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator(); ++it) {
    CAPTURE((*it)[2].str());
    CHECK(fs::exists(d / (*it)[2].str()));
    ++links;
  }
  CHECK(links >= 8);
  CHECK(html.find("runs/street/profile.svg") != std::string::npos);
  CHECK(html.find("runs/lone/nominal/replay.html") == std::string::npos);  // not replayed: not linked
  // The overlaid profile of "street" has both variants; "lone" has no profile.json: none.
  const std::string profile = testing::ReadFile(d / "runs/street/profile.svg");
  CHECK(profile.find("class=\"path\" data-variant=\"nominal\"") != std::string::npos);
  CHECK(profile.find("class=\"path\" data-variant=\"biasing\"") != std::string::npos);
  CHECK_FALSE(fs::exists(d / "runs/lone/profile.svg"));
  // A replay written later is linked by the next rebuild.
  WriteFileAtomic((d / "runs/lone/nominal/replay.html").string(), "<!DOCTYPE html>\n");
  RebuildReport({d.string()}, d.string(), nullptr);
  CHECK(testing::ReadFile(d / "report.html").find("href=\"runs/lone/nominal/replay.html\"") != std::string::npos);
}
