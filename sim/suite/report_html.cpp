#include "report_html.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "svg.h"

namespace clearance::sim {
namespace {

namespace fs = std::filesystem;

std::string Esc(const std::string& s) { return XmlEscape(s); }

// A table cell with a number: shown with `decimals`, sorted by its value ("–" when not finite).
std::string Num(double v, int decimals = 2) {
  if (!std::isfinite(v)) return "<td class=\"num\" data-v=\"\">–</td>";
  return fmt::format("<td class=\"num\" data-v=\"{:.6f}\">{:.{}f}</td>", v, v, decimals);
}
std::string Int(long long v) { return fmt::format("<td class=\"num\" data-v=\"{}\">{}</td>", v, v); }
std::string Text(const std::string& s) { return "<td>" + Esc(s) + "</td>"; }

// "+0.37", "−0.69", "+0.00" (never "-0.00"), "–" when not finite.
std::string Signed(double v) {
  if (!std::isfinite(v)) return "–";
  if (std::abs(v) < 0.005) v = 0.0;
  return fmt::format("{:+.2f}", v);
}

std::string Header(std::initializer_list<const char*> names) {
  std::string s = "<thead><tr>";
  for (const char* n : names) s += fmt::format("<th>{}</th>", n);
  return s + "</tr></thead>\n";
}

// The unit directory of a run directory ("runs/x/nominal" → "runs/x").
std::string UnitDir(const RunEntry& e) { return fs::path(e.dir).parent_path().string(); }

std::string Link(const ReportHtmlInputs& in, const std::string& path, const std::string& text) {
  if (!in.files.count(path)) return "";
  return fmt::format("<a href=\"{}\">{}</a>", Esc(path), Esc(text));
}

// Paired passes as a scatter plot: nominal on x, biasing on y, the diagonal for "no change".
std::string PairScatter(const std::vector<PassPair>& pairs) {
  double hi = 2.0;
  for (const PassPair& p : pairs) hi = std::max({hi, p.a.clearance, p.b.clearance});
  hi = std::ceil(hi * 2.0) / 2.0;
  const double size = 340, left = 50, top = 20;
  auto X = [&](double v) { return left + v / hi * size; };
  auto Y = [&](double v) { return top + size - v / hi * size; };
  std::string s = fmt::format("<svg class=\"scatter\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
                              "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" font-size=\"11\">\n",
                              left + size + 20, top + size + 50);
  s += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#fafafa\" stroke=\"#000\"/>\n",
                   left, top, size, size);
  const double step = hi > 4 ? 1.0 : 0.5;
  for (double v = 0; v <= hi + 1e-9; v += step) {
    s += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1:.2f}\" x2=\"{0:.2f}\" y2=\"{2:.2f}\" stroke=\"#e0e0e0\"/>"
                     "<line x1=\"{3:.2f}\" y1=\"{4:.2f}\" x2=\"{5:.2f}\" y2=\"{4:.2f}\" stroke=\"#e0e0e0\"/>"
                     "<text x=\"{0:.2f}\" y=\"{6:.2f}\" text-anchor=\"middle\">{7:.1f}</text>"
                     "<text x=\"{8:.2f}\" y=\"{9:.2f}\" text-anchor=\"end\">{7:.1f}</text>\n",
                     X(v), top, top + size, left, Y(v), left + size, top + size + 15, v, left - 6, Y(v) + 4);
  }
  s += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#888\" stroke-dasharray=\"5 4\"/>\n",
                   X(0), Y(0), X(hi), Y(hi));
  for (const PassPair& p : pairs) {
    s += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3.2\" fill=\"{}\" fill-opacity=\"0.75\"><title>{} {} ({}): "
                     "{:.2f} → {:.2f} m</title></circle>\n",
                     X(p.a.clearance), Y(p.b.clearance), ClassColour(p.a.object_class), Esc(p.a.scenario),
                     Esc(p.a.agent), ToString(p.a.object_class), p.a.clearance, p.b.clearance);
  }
  s += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">nominal clearance [m]</text>\n", left + size / 2,
                   top + size + 38);
  s += fmt::format("<text x=\"14\" y=\"{0:.2f}\" text-anchor=\"middle\" transform=\"rotate(-90 14 {0:.2f})\">biasing "
                   "clearance [m]</text>\n",
                   top + size / 2);
  return s + "</svg>\n";
}

constexpr const char* kStyle = R"CSS(
body { font-family: sans-serif; margin: 20px auto; max-width: 1280px; color: #222; padding: 0 12px; }
h1 { font-size: 22px; } h2 { font-size: 18px; margin-top: 28px; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 8px 0 16px 0; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 8px; }
th { background: #f0f0f0; cursor: pointer; user-select: none; }
th[aria-sort="ascending"]::after { content: " ▲"; } th[aria-sort="descending"]::after { content: " ▼"; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.note { color: #555; font-size: 13px; }
.figure svg, .figure img { max-width: 100%; height: auto; }
details { margin: 6px 0; border: 1px solid #ddd; padding: 4px 8px; }
details summary { cursor: pointer; }
details img { max-width: 100%; display: block; margin: 6px 0; border: 1px solid #eee; }
.pairs { display: flex; gap: 24px; align-items: flex-start; flex-wrap: wrap; }
.scroll { max-height: 420px; overflow-y: auto; }
.failed { color: #a00; }
)CSS";

constexpr const char* kScript = R"JS(
(function () {
  "use strict";
  function key(td) {
    const v = td.dataset.v;
    if (v !== undefined) return v === "" ? NaN : Number(v);
    return td.textContent.trim().toLowerCase();
  }
  document.querySelectorAll("table.sortable").forEach(function (table) {
    const heads = table.querySelectorAll("thead th");
    heads.forEach(function (th, col) {
      th.addEventListener("click", function () {
        const asc = th.getAttribute("aria-sort") !== "ascending";
        heads.forEach(function (h) { h.removeAttribute("aria-sort"); });
        th.setAttribute("aria-sort", asc ? "ascending" : "descending");
        const body = table.tBodies[0];
        const rows = Array.from(body.rows);
        rows.sort(function (a, b) {
          const x = key(a.cells[col]), y = key(b.cells[col]);
          const xn = typeof x === "number" && isNaN(x), yn = typeof y === "number" && isNaN(y);
          if (xn || yn) return xn === yn ? 0 : xn ? 1 : -1;  // empty cells last
          return (x < y ? -1 : x > y ? 1 : 0) * (asc ? 1 : -1);
        });
        rows.forEach(function (r) { body.appendChild(r); });
      });
    });
  });
  document.body.dataset.ready = "1";
})();
)JS";

}  // namespace

std::string ReportHtml(const SuiteReport& r, const ReportHtmlInputs& in) {
  const VariantSummary& n = r.variants[0];
  const VariantSummary& b = r.variants[1];
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  s += fmt::format("<title>Suite {}</title>\n<style>{}</style>\n</head>\n<body>\n", Esc(r.suite), kStyle);
  s += fmt::format("<h1>Suite <code>{}</code></h1>\n", Esc(r.suite));
  s += fmt::format("<p>{} runs ({} scenarios × nominal/biasing on the same seed), {} failed. The same numbers as "
                   "<a href=\"report.md\">report.md</a> and <a href=\"summary.json\">summary.json</a>; click a column "
                   "header to sort.</p>\n",
                   r.runs.size(), r.runs.size() / 2, r.failed_runs());
  if (!r.missing_shards.empty()) {
    std::string list;
    for (const int i : r.missing_shards) list += (list.empty() ? "" : ", ") + std::to_string(i);
    s += fmt::format("<p class=\"failed\"><b>Partial report:</b> shard(s) {} of {} missing.</p>\n", list, r.shards);
  }

  // Fig. 6.
  s += "<h2 id=\"histograms\">Lateral clearance while passing (the paper's Fig. 6)</h2>\n";
  std::string svg = in.histogram_svg;
  if (svg.rfind("<?xml", 0) == 0) svg = svg.substr(svg.find('\n') + 1);
  s += "<div class=\"figure\" id=\"histogram\">\n" + svg + "</div>\n";
  s += fmt::format("<p class=\"note\">Clearance: the lateral gap between the two footprints while they overlap "
                   "longitudinally, the minimum per pass. Data: <a href=\"clearance_nominal.csv\">clearance_nominal.csv"
                   "</a>, <a href=\"clearance_biasing.csv\">clearance_biasing.csv</a> ({:g} m bins, 0–{:g} m).</p>\n",
                   r.histogram.bin_width, r.histogram.max_clearance);
  s += "<table class=\"sortable\" id=\"by-class\">\n" +
       Header({"variant", "class", "passes", "min [m]", "p10 [m]", "median [m]", "mean [m]"}) + "<tbody>\n";
  for (const VariantSummary* v : {&n, &b}) {
    auto row = [&](const std::string& cls, const ClearanceStats& st) {
      s += "<tr>" + Text(VariantName(v->variant)) + Text(cls) + Int(st.count) + Num(st.min) + Num(st.p10) +
           Num(st.median) + Num(st.mean) + "</tr>\n";
    };
    row("all", v->all);
    for (const ObjectClass c : kObjectClasses) {
      if (v->by_class.at(c).count > 0) row(ToString(c), v->by_class.at(c));
    }
  }
  s += "</tbody></table>\n";
  auto interval = [](const GainInterval& g) {
    return fmt::format("{} m (95 % bootstrap interval {} … {} m)", Signed(g.estimate), Signed(g.lo), Signed(g.hi));
  };
  s += fmt::format("<p id=\"median-gain\">Median gain, biasing − nominal: {}; median Δ of the paired passes: {}. "
                   "From {} resamples of the {} scenarios, each with its two runs.</p>\n",
                   interval(r.gain.suite_median), interval(r.gain.paired_median), r.gain.resamples,
                   r.gain.scenarios);

  // Paired passes.
  const std::vector<PassPair>& pairs = r.paired.pairs;
  const size_t unpaired = r.paired.only_a.size() + r.paired.only_b.size();
  std::vector<double> deltas;
  int better = 0;
  for (const PassPair& p : pairs) {
    deltas.push_back(p.delta());
    if (p.delta() > 0.0) ++better;
  }
  const ClearanceStats ds = ComputeClearanceStats(deltas);
  s += "<h2 id=\"paired\">Paired passes: the same agent, nominal and biasing</h2>\n";
  s += fmt::format("<p>{} passes paired (the k-th pass of an agent in a scenario's nominal run with its k-th in the "
                   "biasing run), {} without a counterpart. Biasing gives more clearance in {} of them; the change "
                   "Δ = biasing − nominal has median {} m, p10 {} m, min {} m.</p>\n",
                   pairs.size(), unpaired, better, Signed(ds.median), Signed(ds.p10), Signed(ds.min));
  s += "<div class=\"pairs\"><div class=\"figure\">\n" + PairScatter(pairs) + "</div>\n<div class=\"scroll\">";
  s += "<table class=\"sortable\" id=\"pairs\">\n" +
       Header({"scenario", "agent", "class", "nominal [m]", "biasing [m]", "Δ [m]"}) + "<tbody>\n";
  for (const PassPair& p : pairs) {
    s += "<tr>" + Text(p.a.scenario) + Text(p.a.agent) + Text(ToString(p.a.object_class)) + Num(p.a.clearance) +
         Num(p.b.clearance) + Num(p.delta()) + "</tr>\n";
  }
  s += "</tbody></table></div></div>\n";

  // Safety, comfort, solver.
  s += "<h2 id=\"safety\">Safety and comfort</h2>\n";
  s += "<table class=\"sortable\" id=\"safety-table\">\n" +
       Header({"variant", "runs", "failed", "collisions", "runs with collision", "at fault", "max tube violation [m]",
               "max yaw rate [rad/s]", "max lat. accel [m/s²]", "max lat. jerk [m/s³]", "max RMS lat. error [m]"}) +
       "<tbody>\n";
  for (const VariantSummary* v : {&n, &b}) {
    s += "<tr>" + Text(VariantName(v->variant)) + Int(v->runs) + Int(v->failed_runs) + Int(v->collisions) +
         Int(v->runs_with_collision) + Int(v->at_fault_collisions) + Num(v->max_tube_violation, 3) +
         Num(v->max_abs_yaw_rate, 3) + Num(v->max_abs_lateral_accel, 3) + Num(v->max_abs_lateral_jerk, 3) +
         Num(v->max_rms_lateral_error, 3) + "</tr>\n";
  }
  s += "</tbody></table>\n";
  s += "<h2 id=\"solver\">Solver (the paper's Table I; wall clock on the machine that ran the suite, N = 60)</h2>\n";
  s += "<table class=\"sortable\" id=\"solver-table\">\n" +
       Header({"solver", "variant", "mean [ms]", "p99 [ms]", "max [ms]", "fallbacks", "mean iterations"}) +
       "<tbody>\n";
  for (const VariantSummary* v : {&n, &b}) {
    s += "<tr>" + Text(v->solver.empty() ? "–" : v->solver) + Text(VariantName(v->variant)) + Num(v->timing.mean_ms) +
         Num(v->timing.p99_ms) + Num(v->timing.max_ms) + Int(v->solver_failures) + Num(v->mean_iterations, 1) +
         "</tr>\n";
  }
  s += "</tbody></table>\n";

  // Runs.
  s += "<h2 id=\"runs\">Runs</h2>\n";
  s += "<table class=\"sortable\" id=\"runs-table\">\n" +
       Header({"scenario", "variant", "passes", "min clearance [m]", "collisions", "max tube violation [m]",
               "max lat. accel [m/s²]", "files"}) +
       "<tbody>\n";
  for (const RunResult& run : r.runs) {
    if (!run.entry.ok) continue;
    const RunMetrics& m = run.summary.metrics;
    const std::string d = run.entry.dir;
    std::string links;
    for (const auto& [file, text] : {std::pair<std::string, std::string>{"figure.svg", "figure"},
                                     {"profile.svg", "profile"}, {"replay.html", "replay"}, {"summary.json", "summary"}}) {
      const std::string l = Link(in, d + "/" + file, text);
      if (!l.empty()) links += (links.empty() ? "" : " · ") + l;
    }
    s += "<tr>" + Text(run.entry.name) + Text(VariantName(run.entry.variant)) + Int(static_cast<long long>(m.passes.size())) +
         Num(m.min_clearance, 3) + Int(m.collisions) + Num(m.max_tube_violation, 3) + Num(m.max_abs_lateral_accel, 3) +
         "<td>" + links + "</td></tr>\n";
  }
  s += "</tbody></table>\n";
  s += "<p class=\"note\">A replay link appears for runs replayed with <code>clearance replay runs/&lt;scenario&gt;/"
       "&lt;variant&gt;</code> (it writes replay.html into the run directory).</p>\n";

  // Per scenario: the overlaid profile and both figures.
  s += "<h2 id=\"scenarios\">Scenarios: lateral profile (the paper's Fig. 5) and figures</h2>\n";
  std::map<int, std::pair<const RunResult*, const RunResult*>> units;
  for (const RunResult& run : r.runs) {
    auto& u = units[run.entry.unit];
    (run.entry.variant == Variant::kNominal ? u.first : u.second) = &run;
  }
  for (const auto& [unit, u] : units) {
    const RunResult* any = u.first ? u.first : u.second;
    if (!any) continue;
    auto min_text = [](const RunResult* run) {
      if (!run || !run->entry.ok) return std::string("failed");
      const double c = run->summary.metrics.min_clearance;
      return std::isfinite(c) ? fmt::format("{:.2f} m", c) : std::string("no pass");
    };
    s += fmt::format("<details data-unit=\"{}\"><summary><b>{}</b> — min clearance {} nominal, {} biasing</summary>\n",
                     unit, Esc(any->entry.name), min_text(u.first), min_text(u.second));
    const std::string profile = UnitDir(any->entry) + "/profile.svg";
    if (in.files.count(profile)) {
      s += fmt::format("<img loading=\"lazy\" src=\"{}\" alt=\"lateral profile of {}, nominal and biasing\">\n", Esc(profile),
                       Esc(any->entry.name));
    }
    for (const RunResult* run : {u.first, u.second}) {
      if (!run || !run->entry.ok) continue;
      const std::string fig = run->entry.dir + "/figure.svg";
      if (in.files.count(fig)) {
        s += fmt::format("<img loading=\"lazy\" src=\"{}\" alt=\"{} {} figure\">\n", Esc(fig), Esc(run->entry.name),
                         VariantName(run->entry.variant));
      }
    }
    s += "</details>\n";
  }

  bool any_failed = false;
  for (const RunResult& run : r.runs) any_failed |= !run.entry.ok;
  if (any_failed) {
    s += "<h2 id=\"failed\">Failed runs</h2>\n<ul class=\"failed\">\n";
    for (const RunResult& run : r.runs) {
      if (!run.entry.ok) {
        s += fmt::format("<li><code>{}</code> ({}): {}</li>\n", Esc(run.entry.name), VariantName(run.entry.variant),
                         Esc(run.entry.error));
      }
    }
    s += "</ul>\n";
  }
  s += "<script>";
  s += kScript;
  s += "</script>\n</body>\n</html>\n";
  return s;
}

}  // namespace clearance::sim
