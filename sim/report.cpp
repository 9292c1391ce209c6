#include "report.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "input_error.h"
#include "run_outputs.h"

extern char** environ;

namespace clearance::sim {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

std::string ReadText(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw InputError(fmt::format("{}: cannot open", p.string()));
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

nlohmann::json ReadJson(const fs::path& p) {
  try {
    return nlohmann::json::parse(ReadText(p));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not valid JSON: {}", p.string(), e.what()));
  }
}

template <typename T>
T Get(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(fmt::format("{}: missing '{}'", where, key));
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(fmt::format("{}: '{}' has the wrong type", where, key));
  }
}

double GetReal(const nlohmann::json& j, const char* key, const std::string& where, double if_null) {
  if (j.is_object() && j.contains(key) && j.at(key).is_null()) return if_null;
  return Get<double>(j, key, where);
}

ojson Real(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

ojson StatsJson(const ClearanceStats& s) {
  return {{"passes", s.count}, {"min", Real(s.min)}, {"p10", Real(s.p10)}, {"median", Real(s.median)},
          {"mean", Real(s.mean)}};
}

std::string Cell(double v, const char* fmt_spec = "{:.2f}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(fmt_spec), v) : "–";
}

// Runs argv (argv[0] looked up on PATH), waits; returns "" on exit status 0, else why not.
std::string RunTool(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (rc != 0) return fmt::format("cannot start {}: {}", args[0], std::strerror(rc));
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return fmt::format("waiting for {} failed", args[0]);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  if (WIFEXITED(status)) return fmt::format("{} exited with status {}", args[0], WEXITSTATUS(status));
  return fmt::format("{} was killed by signal {}", args[0], WTERMSIG(status));
}

}  // namespace

const char* VariantName(Variant v) { return v == Variant::kNominal ? "nominal" : "biasing"; }

Variant VariantFromName(const std::string& name) {
  if (name == "nominal") return Variant::kNominal;
  if (name == "biasing") return Variant::kBiasing;
  throw InputError(fmt::format("unknown variant '{}' (known: nominal, biasing)", name));
}

std::string ManifestPath(const std::string& suite_dir, int shard, int shards) {
  return (fs::path(suite_dir) / "shards" / fmt::format("{}_of_{}.json", shard, shards)).string();
}

ojson ManifestJson(const ShardManifest& m) {
  ojson runs = ojson::array();
  for (const RunEntry& e : m.runs) {
    ojson r;
    r["unit"] = e.unit;
    r["name"] = e.name;
    r["variant"] = VariantName(e.variant);
    r["dir"] = e.dir;
    r["ok"] = e.ok;
    r["error"] = e.error;
    runs.push_back(r);
  }
  ojson j;
  j["suite"] = m.suite;
  j["shard"] = m.shard;
  j["shards"] = m.shards;
  j["units"] = m.units;
  j["runs"] = runs;
  return j;
}

ShardManifest ManifestFromJson(const nlohmann::json& j, const std::string& where) {
  ShardManifest m;
  m.suite = Get<std::string>(j, "suite", where);
  m.shard = Get<int>(j, "shard", where);
  m.shards = Get<int>(j, "shards", where);
  m.units = Get<int>(j, "units", where);
  if (m.shards < 1 || m.shard < 0 || m.shard >= m.shards || m.units < 0) {
    throw InputError(fmt::format("{}: shard {} of {} with {} units is not valid", where, m.shard, m.shards, m.units));
  }
  if (!j.contains("runs") || !j["runs"].is_array()) throw InputError(where + ": 'runs' must be an array");
  for (size_t i = 0; i < j["runs"].size(); ++i) {
    const std::string w = fmt::format("{}: runs[{}]", where, i);
    const auto& r = j["runs"][i];
    RunEntry e;
    e.unit = Get<int>(r, "unit", w);
    e.name = Get<std::string>(r, "name", w);
    e.variant = VariantFromName(Get<std::string>(r, "variant", w));
    e.dir = Get<std::string>(r, "dir", w);
    e.ok = Get<bool>(r, "ok", w);
    e.error = Get<std::string>(r, "error", w);
    if (e.unit < 0 || e.unit >= m.units) throw InputError(fmt::format("{}: unit {} outside 0..{}", w, e.unit, m.units - 1));
    m.runs.push_back(e);
  }
  return m;
}

std::vector<RunEntry> CollectRuns(const std::vector<std::string>& dirs, std::string* suite_name,
                                  std::vector<int>* missing_shards, int* shard_count) {
  if (dirs.empty()) throw InputError("report: no suite directory given");
  std::string suite;
  int shards = -1, units = -1;
  std::set<int> seen_shards;
  std::vector<RunEntry> runs;
  for (const std::string& dir : dirs) {
    const fs::path sd = fs::path(dir) / "shards";
    if (!fs::is_directory(sd)) throw InputError(fmt::format("{}: no shards/ directory (not a suite directory)", dir));
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(sd)) {
      if (e.path().extension() == ".json") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(fmt::format("{}: no shard manifests", sd.string()));
    for (const fs::path& f : files) {
      const ShardManifest m = ManifestFromJson(ReadJson(f), f.string());
      if (shards < 0) {
        suite = m.suite;
        shards = m.shards;
        units = m.units;
      } else if (m.suite != suite || m.shards != shards || m.units != units) {
        throw InputError(fmt::format("{}: suite '{}' with {} shards and {} units does not match '{}' with {} shards "
                                     "and {} units",
                                     f.string(), m.suite, m.shards, m.units, suite, shards, units));
      }
      if (!seen_shards.insert(m.shard).second) {
        throw InputError(fmt::format("{}: shard {} of {} appears twice", f.string(), m.shard, m.shards));
      }
      for (RunEntry e : m.runs) {
        e.root = dir;
        runs.push_back(e);
      }
    }
  }
  for (int i = 0; i < shards; ++i) {
    if (seen_shards.count(i)) continue;
    if (!missing_shards) {
      throw InputError(fmt::format("report: shard {} of {} of suite '{}' is missing (--partial reports without it)", i,
                                   shards, suite));
    }
    missing_shards->push_back(i);
  }
  if (shard_count) *shard_count = shards;
  std::sort(runs.begin(), runs.end(), [](const RunEntry& a, const RunEntry& b) {
    return a.unit != b.unit ? a.unit < b.unit : a.variant < b.variant;
  });
  for (size_t i = 1; i < runs.size(); ++i) {
    if (runs[i].unit == runs[i - 1].unit && runs[i].variant == runs[i - 1].variant) {
      throw InputError(fmt::format("report: run '{}' ({}) listed twice", runs[i].name, VariantName(runs[i].variant)));
    }
  }
  if (suite_name) *suite_name = suite;
  return runs;
}

RunResult LoadRunResult(const RunEntry& entry) {
  RunResult r;
  r.entry = entry;
  r.min_clearance = INFINITY;
  if (!entry.ok) return r;
  const fs::path dir = fs::path(entry.root) / entry.dir;
  try {
    const fs::path sp = dir / "summary.json";
    const std::string w = sp.string();
    const nlohmann::json j = ReadJson(sp);
    r.steps = Get<int>(j, "steps", w);
    r.collisions = Get<int>(j, "collisions", w);
    r.min_clearance = GetReal(j, "min_clearance", w, INFINITY);
    r.max_tube_violation = Get<double>(j, "max_tube_violation", w);
    r.max_abs_yaw_rate = Get<double>(j, "max_abs_yaw_rate", w);
    r.max_abs_lateral_accel = Get<double>(j, "max_abs_lateral_accel", w);
    r.max_abs_lateral_jerk = Get<double>(j, "max_abs_lateral_jerk", w);
    r.rms_lateral_error = Get<double>(j, "rms_lateral_error", w);
    const auto& solver = j.contains("solver") ? j["solver"] : nlohmann::json();
    r.solver = Get<std::string>(solver, "name", w + ": solver");
    r.solver_failures = Get<int>(solver, "failures", w + ": solver");
    r.mean_iterations = Get<double>(solver, "mean_iterations", w + ": solver");
    if (!j.contains("passes") || !j["passes"].is_array()) throw InputError(w + ": 'passes' must be an array");
    for (size_t i = 0; i < j["passes"].size(); ++i) {
      const std::string pw = fmt::format("{}: passes[{}]", w, i);
      const auto& p = j["passes"][i];
      PassRow row;
      row.agent = Get<std::string>(p, "agent", pw);
      row.object_class = ObjectClassFromString(Get<std::string>(p, "class", pw));
      row.side = SideFromName(Get<std::string>(p, "side", pw));
      row.clearance = Get<double>(p, "clearance", pw);
      row.time = Get<double>(p, "time", pw);
      r.passes.push_back(row);
    }
    // timing.csv: t,solve_time_ms,iterations,fallback
    const fs::path tp = dir / "timing.csv";
    std::istringstream in(ReadText(tp));
    std::string line;
    std::getline(in, line);
    if (line.rfind("t,solve_time_ms,", 0) != 0) throw InputError(tp.string() + ": unexpected header '" + line + "'");
    int ln = 1;
    while (std::getline(in, line)) {
      ++ln;
      const size_t a = line.find(','), b = line.find(',', a + 1);
      if (a == std::string::npos || b == std::string::npos) throw InputError(fmt::format("{}:{}: malformed line", tp.string(), ln));
      try {
        r.solve_times.push_back(1e-3 * std::stod(line.substr(a + 1, b - a - 1)));
      } catch (const std::exception&) {
        throw InputError(fmt::format("{}:{}: solve_time_ms is not a number", tp.string(), ln));
      }
    }
  } catch (const InputError& e) {
    RunResult failed;
    failed.entry = entry;
    failed.entry.ok = false;
    failed.entry.error = e.what();
    failed.min_clearance = INFINITY;
    return failed;
  }
  return r;
}

double Percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return NAN;
  const double h = (sorted.size() - 1) * q;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - lo) * (sorted[hi] - sorted[lo]);
}

ClearanceStats ComputeClearanceStats(std::vector<double> values) {
  ClearanceStats s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) {
    s.min = s.p10 = s.median = s.mean = NAN;
    return s;
  }
  std::sort(values.begin(), values.end());
  s.min = values.front();
  s.p10 = Percentile(values, 0.10);
  s.median = Percentile(values, 0.50);
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  return s;
}

SuiteReport BuildSuiteReport(const std::string& suite, std::vector<RunResult> runs) {
  SuiteReport r;
  r.suite = suite;
  std::sort(runs.begin(), runs.end(), [](const RunResult& a, const RunResult& b) {
    return a.entry.unit != b.entry.unit ? a.entry.unit < b.entry.unit : a.entry.variant < b.entry.variant;
  });
  r.runs = std::move(runs);
  for (const Variant var : kVariants) {
    VariantSummary& v = r.variants[static_cast<int>(var)];
    v.variant = var;
    std::map<ObjectClass, std::vector<double>> by_class;
    std::set<std::string> solvers;
    std::vector<double> times;
    double iterations = 0.0;
    for (const RunResult& run : r.runs) {
      if (run.entry.variant != var) continue;
      ++v.runs;
      if (!run.entry.ok) {
        ++v.failed_runs;
        continue;
      }
      for (const PassRow& p : run.passes) {
        v.clearances.push_back(p.clearance);
        by_class[p.object_class].push_back(p.clearance);
      }
      v.collisions += run.collisions;
      if (run.collisions > 0) ++v.runs_with_collision;
      v.max_tube_violation = std::max(v.max_tube_violation, run.max_tube_violation);
      if (run.max_tube_violation > r.tube_tolerance) ++v.runs_with_tube_violation;
      v.max_abs_yaw_rate = std::max(v.max_abs_yaw_rate, run.max_abs_yaw_rate);
      v.max_abs_lateral_accel = std::max(v.max_abs_lateral_accel, run.max_abs_lateral_accel);
      v.max_abs_lateral_jerk = std::max(v.max_abs_lateral_jerk, run.max_abs_lateral_jerk);
      v.max_rms_lateral_error = std::max(v.max_rms_lateral_error, run.rms_lateral_error);
      solvers.insert(run.solver);
      v.solver_failures += run.solver_failures;
      iterations += run.mean_iterations * run.steps;
      v.steps += run.steps;
      times.insert(times.end(), run.solve_times.begin(), run.solve_times.end());
    }
    v.all = ComputeClearanceStats(v.clearances);
    for (const ObjectClass c : kObjectClasses) v.by_class[c] = ComputeClearanceStats(by_class[c]);
    for (const std::string& s : solvers) v.solver += (v.solver.empty() ? "" : ",") + s;
    v.mean_iterations = v.steps > 0 ? iterations / v.steps : 0.0;
    v.timing = ComputeSolveTimeStats(times);
  }
  return r;
}

ojson SuiteSummaryJson(const SuiteReport& r) {
  ojson j;
  j["suite"] = r.suite;
  j["runs"] = r.runs.size();
  ojson failed = ojson::array();
  for (const RunResult& run : r.runs) {
    if (!run.entry.ok) failed.push_back({{"name", run.entry.name}, {"variant", VariantName(run.entry.variant)}});
  }
  j["failed_runs"] = failed;
  if (!r.missing_shards.empty()) j["missing_shards"] = r.missing_shards;  // partial reports only
  j["histogram"] = {{"bin_width", r.histogram.bin_width}, {"max_clearance", r.histogram.max_clearance}};
  j["tube_tolerance"] = r.tube_tolerance;
  ojson variants;
  for (const VariantSummary& v : r.variants) {
    ojson o;
    o["runs"] = v.runs;
    o["failed_runs"] = v.failed_runs;
    o["clearance"] = StatsJson(v.all);
    ojson classes;
    for (const ObjectClass c : kObjectClasses) classes[ToString(c)] = StatsJson(v.by_class.at(c));
    o["clearance_by_class"] = classes;
    o["collisions"] = v.collisions;
    o["runs_with_collision"] = v.runs_with_collision;
    o["max_tube_violation"] = v.max_tube_violation;
    o["runs_with_tube_violation"] = v.runs_with_tube_violation;
    o["max_abs_yaw_rate"] = v.max_abs_yaw_rate;
    o["max_abs_lateral_accel"] = v.max_abs_lateral_accel;
    o["max_abs_lateral_jerk"] = v.max_abs_lateral_jerk;
    o["max_rms_lateral_error"] = v.max_rms_lateral_error;
    o["solver"] = {{"name", v.solver}, {"failures", v.solver_failures}, {"mean_iterations", v.mean_iterations},
                   {"steps", v.steps}};
    variants[VariantName(v.variant)] = o;
  }
  j["variants"] = variants;
  ojson runs = ojson::array();
  for (const RunResult& run : r.runs) {
    ojson o;
    o["name"] = run.entry.name;
    o["variant"] = VariantName(run.entry.variant);
    o["ok"] = run.entry.ok;
    if (!run.entry.ok) {
      o["error"] = run.entry.error;
    } else {
      o["passes"] = run.passes.size();
      o["min_clearance"] = Real(run.min_clearance);
      o["collisions"] = run.collisions;
      o["max_tube_violation"] = run.max_tube_violation;
    }
    runs.push_back(o);
  }
  j["run_results"] = runs;
  return j;
}

ojson SuiteTimingJson(const SuiteReport& r) {
  ojson j;
  j["suite"] = r.suite;
  for (const VariantSummary& v : r.variants) {
    j[VariantName(v.variant)] = {{"name", v.solver},       {"samples", v.timing.samples}, {"mean_ms", v.timing.mean_ms},
                                 {"p99_ms", v.timing.p99_ms}, {"max_ms", v.timing.max_ms}};
  }
  return j;
}

std::string ClearanceCsv(const VariantSummary& v) {
  std::string out;
  for (const double c : v.clearances) out += FormatReal(c) + "\n";
  return out;
}

std::string ReportMarkdown(const SuiteReport& r, bool have_png) {
  const VariantSummary& n = r.variants[0];
  const VariantSummary& b = r.variants[1];
  std::string s = fmt::format("# Suite `{}`\n\n", r.suite);
  s += fmt::format("{} runs ({} scenarios × nominal/biasing on the same seed), {} failed.\n\n", r.runs.size(),
                   r.runs.size() / 2, n.failed_runs + b.failed_runs);
  if (!r.missing_shards.empty()) {
    std::string list;
    for (const int i : r.missing_shards) list += (list.empty() ? "" : ", ") + std::to_string(i);
    s += fmt::format("**Partial report:** shard(s) {} of {} missing.\n\n", list, r.shards);
  }
  s += "## Lateral clearance while passing (the paper's Fig. 6)\n\n";
  s += have_png ? "![clearance histograms](histogram.png)\n\n" : "";
  s += fmt::format("[histogram.svg](histogram.svg) · data: [clearance_nominal.csv](clearance_nominal.csv), "
                   "[clearance_biasing.csv](clearance_biasing.csv) ({:g} m bins, 0–{:g} m).\n\n",
                   r.histogram.bin_width, r.histogram.max_clearance);
  s += "Clearance: the lateral gap between the two footprints while they overlap longitudinally, the minimum per "
       "pass [m].\n\n";
  s += "| variant | class | passes | min | p10 | median | mean |\n|---|---|---:|---:|---:|---:|---:|\n";
  for (const VariantSummary* v : {&n, &b}) {
    auto row = [&](const std::string& cls, const ClearanceStats& st) {
      s += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", VariantName(v->variant), cls, st.count, Cell(st.min),
                       Cell(st.p10), Cell(st.median), Cell(st.mean));
    };
    row("all", v->all);
    for (const ObjectClass c : kObjectClasses) {
      if (v->by_class.at(c).count > 0) row(ToString(c), v->by_class.at(c));
    }
  }
  s += "\n## Safety and comfort\n\n";
  s += fmt::format("| variant | runs | failed | collisions (runs) | max tube violation [m] | runs > {:g} m | "
                   "max yaw rate [rad/s] | max lat. accel [m/s²] | max lat. jerk [m/s³] | max RMS lat. error [m] |\n",
                   r.tube_tolerance);
  s += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const VariantSummary* v : {&n, &b}) {
    s += fmt::format("| {} | {} | {} | {} ({}) | {:.3f} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |\n",
                     VariantName(v->variant), v->runs, v->failed_runs, v->collisions, v->runs_with_collision,
                     v->max_tube_violation, v->runs_with_tube_violation, v->max_abs_yaw_rate, v->max_abs_lateral_accel,
                     v->max_abs_lateral_jerk, v->max_rms_lateral_error);
  }
  s += "\n## Solver (the paper's Table I; wall clock on this machine, N = 60)\n\n";
  s += "|  | Average | p99 | Maximum | fallbacks | mean iterations |\n|---|---:|---:|---:|---:|---:|\n";
  for (const VariantSummary* v : {&n, &b}) {
    s += fmt::format("| {}{} | {:.2f} ms | {:.2f} ms | {:.2f} ms | {} | {:.1f} |\n", v->solver.empty() ? "–" : v->solver,
                     v->variant == Variant::kBiasing ? " (biasing)" : "", v->timing.mean_ms, v->timing.p99_ms,
                     v->timing.max_ms, v->solver_failures, v->mean_iterations);
  }
  s += "\n## Runs\n\n| scenario | variant | passes | min clearance [m] | collisions | max tube violation [m] | "
       "figure |\n|---|---|---:|---:|---:|---:|---|\n";
  for (const RunResult& run : r.runs) {
    if (!run.entry.ok) continue;
    s += fmt::format("| {} | {} | {} | {} | {} | {:.3f} | [figure]({}/figure.svg) |\n", run.entry.name,
                     VariantName(run.entry.variant), run.passes.size(), Cell(run.min_clearance, "{:.3f}"),
                     run.collisions, run.max_tube_violation, run.entry.dir);
  }
  bool any_failed = false;
  for (const RunResult& run : r.runs) any_failed |= !run.entry.ok;
  if (any_failed) {
    s += "\n## Failed runs\n\n";
    for (const RunResult& run : r.runs) {
      if (run.entry.ok) continue;
      std::string err = run.entry.error;
      std::replace(err.begin(), err.end(), '\n', ' ');
      s += fmt::format("- `{}` ({}): {}\n", run.entry.name, VariantName(run.entry.variant), err);
    }
  }
  return s;
}

void WriteSuiteReport(const std::string& out_dir, const SuiteReport& r, std::string* png_error) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(fmt::format("{}: cannot create report directory: {}", out_dir, ec.message()));
  const fs::path d(out_dir);
  WriteFileAtomic((d / "clearance_nominal.csv").string(), ClearanceCsv(r.variants[0]));
  WriteFileAtomic((d / "clearance_biasing.csv").string(), ClearanceCsv(r.variants[1]));
  const std::string svg = (d / "histogram.svg").string();
  WriteFileAtomic(svg, RenderHistogramSvg(r.variants[0].clearances, r.variants[1].clearances,
                                          fmt::format("Lateral clearance while passing — suite {}", r.suite),
                                          r.histogram));
  const std::string png = (d / "histogram.png").string();
  const std::string png_tmp = fmt::format("{}.tmp.{}", png, static_cast<long>(::getpid()));
  std::string err = RunTool({"rsvg-convert", "--format=png", "--output=" + png_tmp, svg});
  if (err.empty() && std::rename(png_tmp.c_str(), png.c_str()) != 0) err = "cannot rename " + png_tmp;
  if (!err.empty()) std::remove(png_tmp.c_str());
  if (png_error) *png_error = err;
  WriteFileAtomic((d / "timing.json").string(), DumpJson(SuiteTimingJson(r)));
  WriteFileAtomic((d / "report.md").string(), ReportMarkdown(r, err.empty()));
  WriteFileAtomic((d / "summary.json").string(), DumpJson(SuiteSummaryJson(r)));
}

int RebuildReport(const std::vector<std::string>& dirs, const std::string& out_dir, std::string* png_error,
                  bool partial) {
  std::string suite;
  std::vector<int> missing;
  int shards = 1;
  const std::vector<RunEntry> entries = CollectRuns(dirs, &suite, partial ? &missing : nullptr, &shards);
  std::vector<RunResult> runs;
  for (const RunEntry& e : entries) runs.push_back(LoadRunResult(e));
  SuiteReport report = BuildSuiteReport(suite, std::move(runs));
  report.shards = shards;
  report.missing_shards = missing;
  WriteSuiteReport(out_dir, report, png_error);
  return report.variants[0].failed_runs + report.variants[1].failed_runs;
}

}  // namespace clearance::sim
