#include "suite_runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>

#include "errors.h"
#include "validation.h"
#include "files.h"
#include "interrupt.h"
#include "json_reader.h"
#include "output_dir.h"
#include "process_pool.h"
#include "report_files.h"
#include "scenario_yaml.h"
#include "text_format.h"
#include "variations.h"

namespace clearance::sim {
namespace {

namespace fs = std::filesystem;

struct Job {
  int unit = 0;
  Variant variant = Variant::kNominal;
  std::string name;
  fs::path scenario, out, log;
  std::string perturbation;
};

// The last lines of a log that say "error" (else its last non-empty line), for the manifest.
std::string LogExcerpt(const fs::path& log) {
  std::ifstream f(log);
  std::string line, last, errors;
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.find("error") != std::string::npos) errors = errors.empty() ? line : errors + " | " + line;
  }
  std::string s = errors.empty() ? last : errors;
  if (s.size() > 600) s = s.substr(s.size() - 600);
  return s;
}

std::string ClockText(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

// Manifests of another sharding of an earlier suite run in this directory would not merge.
void RemoveOtherShardings(const fs::path& shards, int count) {
  const std::string ours = fmt::format("_of_{}.json", count);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(shards)) {
    const std::string f = e.path().filename().string();
    const size_t of = f.find("_of_");
    const bool manifest = of != std::string::npos && f.size() > 5 && f.compare(f.size() - 5, 5, ".json") == 0;
    if (manifest && f.compare(of, std::string::npos, ours) != 0) fs::remove(e.path(), ec);
  }
}

// Temporary run directories a killed `clearance run` child left: `<variant>.tmp-XXXXXX` in a
// unit directory of this suite (ours by construction), of `only` or of every variant.
void RemoveStaleTemporaries(const fs::path& unit_dir, std::optional<Variant> only = std::nullopt) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(unit_dir, ec)) {
    const std::string f = e.path().filename().string();
    for (const Variant v : kVariants) {
      const std::string prefix = std::string(VariantName(v)) + ".tmp-";
      if ((!only || *only == v) && f.size() == prefix.size() + 6 && f.compare(0, prefix.size(), prefix) == 0 &&
          e.is_directory()) {
        fs::remove_all(e.path(), ec);
      }
    }
  }
}

// A run that failed must not leave an earlier suite run's outputs in its directory: they would
// read as this run's. Only what `clearance run` wrote there (the files its marker lists) goes;
// anything else stays, and so does a directory whose marker is not ours.
void RemoveEarlierOutputs(const fs::path& run_dir) {
  std::error_code ec;
  if (!fs::is_regular_file(run_dir / MarkerName(OutputKind::kRun), ec)) return;
  try {
    RemoveOwnOutput(run_dir.string(), OutputKind::kRun);
  } catch (const InputError&) {  // a malformed marker: not ours to judge, leave it
  }
}

// The runs of an earlier, interrupted run of this shard that completed: ok in its manifest and
// their summary.json still there.
std::vector<RunEntry> CompletedRuns(const fs::path& dir, const ShardManifest& expect) {
  const std::string path = ManifestPath(dir.string(), expect.shard, expect.shards);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return {};
  const ShardManifest m = ManifestFromJson(ParseJsonText(ReadTextFile(path, "shard manifest"), path), path);
  if (m.suite != expect.suite || m.units != expect.units) {
    throw InputError(fmt::format("--resume: {} is of suite '{}' with {} scenarios, not '{}' with {}", path, m.suite,
                                 m.units, expect.suite, expect.units));
  }
  std::vector<RunEntry> done;
  for (const RunEntry& e : m.runs) {
    if (e.ok && fs::is_regular_file(dir / e.dir / "summary.json", ec)) done.push_back(e);
  }
  return done;
}

// Every run of this shard's units; writes each unit's scenario.yaml.
std::vector<Job> PrepareJobs(const std::vector<SuiteUnit>& units, const Shard& shard, const fs::path& dir) {
  std::vector<Job> jobs;
  for (const int u : ShardUnits(static_cast<int>(units.size()), shard)) {
    const fs::path ud = dir / "runs" / units[u].name;
    CreateDirectories(ud.string(), "run directory");
    RemoveStaleTemporaries(ud);
    WriteFileAtomic((ud / "scenario.yaml").string(), ScenarioToYaml(units[u].scenario));
    for (const Variant v : kVariants) {
      jobs.push_back({u, v, units[u].name, ud / "scenario.yaml", ud / VariantName(v),
                      ud / (std::string(VariantName(v)) + ".log"), units[u].perturbation});
    }
  }
  return jobs;
}

// How a finished run is recorded.
RunEntry Outcome(const Job& j, const PoolOutcome& o, const fs::path& dir, double timeout) {
  RunEntry entry{j.unit, j.name, j.variant, fs::relative(j.out, dir).string(), false, "", "", j.perturbation};
  if (!o.start_error.empty()) {
    entry.error = o.start_error;
  } else if (o.status.ok()) {
    entry.ok = fs::is_regular_file(j.out / "summary.json");
    if (!entry.ok) entry.error = "exited 0 but wrote no summary.json";
  } else if (o.timed_out) {
    entry.error = fmt::format("killed after the {:g} s timeout", timeout);
  } else {
    entry.error = fmt::format("{}: {}", o.status.Describe(), LogExcerpt(j.log));
  }
  entry.error = WithoutSuitePath(entry.error, dir.string());
  return entry;
}

}  // namespace

std::string SelfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot resolve /proc/self/exe: " + ec.message());
  return p.string();
}

SuiteRunSummary RunSuite(const SuiteConfig& suite, const SuiteRunOptions& options) {
  if (options.out.empty()) throw InputError("suite: --out must name a directory");
  RequireAtLeast(options.jobs, 1, "suite: -j");
  if (options.executable.empty()) throw InputError("suite: no clearance executable to run");
  const std::vector<SuiteUnit> units = ExpandSuite(suite);
  const fs::path dir = fs::absolute(options.out).lexically_normal();
  AdoptLegacySuiteDir(dir.string());
  CheckOutputTarget(options.out, OutputKind::kSuite, false, "--out");
  CreateDirectories((dir / "shards").string(), "suite directory");
  MarkOutput(dir.string(), OutputKind::kSuite, {"shards", "runs", "slurm"});
  RemoveOtherShardings(dir / "shards", options.shard.count);

  ShardManifest manifest;
  manifest.suite = suite.name;
  manifest.shard = options.shard.index;
  manifest.shards = options.shard.count;
  manifest.units = static_cast<int>(units.size());
  manifest.complete = false;
  if (options.resume) manifest.runs = CompletedRuns(dir, manifest);
  std::vector<Job> jobs;
  for (const Job& j : PrepareJobs(units, options.shard, dir)) {
    const bool done = std::any_of(manifest.runs.begin(), manifest.runs.end(),
                                  [&](const RunEntry& e) { return e.unit == j.unit && e.variant == j.variant; });
    if (!done) jobs.push_back(j);
  }
  const std::string manifest_path = ManifestPath(dir.string(), options.shard.index, options.shard.count);
  auto write_manifest = [&] {
    ShardManifest m = manifest;
    std::sort(m.runs.begin(), m.runs.end(), [](const RunEntry& a, const RunEntry& b) {
      return a.unit != b.unit ? a.unit < b.unit : a.variant < b.variant;
    });
    WriteFileAtomic(manifest_path, DumpJson(ManifestJson(m)));
  };
  write_manifest();
  SuiteRunSummary summary;
  summary.runs = static_cast<int>(jobs.size() + manifest.runs.size());
  int done = static_cast<int>(manifest.runs.size());

  const bool tty = isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  const int done_before = done;
  auto progress = [&](bool final_line) {
    if (!options.progress) return;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int done_now = done - done_before;
    const std::string eta =
        done_now > 0 && done < summary.runs ? ClockText(t / done_now * (summary.runs - done)) : "–";
    const std::string shard =
        options.shard.count > 1 ? fmt::format(" [shard {}/{}]", options.shard.index, options.shard.count) : "";
    const std::string line = fmt::format("suite {}{}: {}/{} runs done, {} failed, elapsed {}, ETA {}", suite.name, shard,
                                         done, summary.runs, summary.failed, ClockText(t), eta);
    if (tty) {
      std::cerr << "\r\033[K" << line << (final_line ? "\n" : "") << std::flush;
    } else {
      std::cerr << line << '\n';
    }
  };

  std::vector<PoolJob> pool_jobs;
  for (const Job& j : jobs) {
    std::vector<std::string> args = {options.executable, "run", j.scenario.string(), "--biasing",
                                     j.variant == Variant::kBiasing ? "on" : "off", "--out", j.out.string(),
                                     "--overwrite"};
    args.insert(args.end(), options.run_args.begin(), options.run_args.end());
    pool_jobs.push_back({args, j.log.string()});
  }
  progress(false);
  ProcessPool(options.jobs, options.timeout)
      .Run(
          pool_jobs,
          [&](size_t i, const PoolOutcome& o) {
            if (InterruptSignal() != 0) return;  // terminated by us: not an outcome of the run
            RunEntry entry = Outcome(jobs[i], o, dir, options.timeout);
            if (!entry.ok) {
              ++summary.failed;
              RemoveEarlierOutputs(jobs[i].out);
              // A child killed by a signal (libsumo aborting on an assertion) had no time to
              // remove its temporary directory; the other variant may still be running.
              RemoveStaleTemporaries(jobs[i].out.parent_path(), jobs[i].variant);
            }
            manifest.runs.push_back(std::move(entry));
            ++done;
            write_manifest();
            progress(false);
          },
          [&] {
            if (tty) progress(false);  // keep the elapsed time ticking on a terminal
          },
          [] { return InterruptSignal() != 0; });
  progress(true);
  ThrowIfInterrupted();  // the manifest keeps what finished, marked incomplete
  manifest.complete = true;
  write_manifest();
  if (options.report && options.shard.count == 1) {
    std::string png_error;
    summary.report = RebuildReport({dir.string()}, dir.string(), &png_error);
    if (!png_error.empty()) std::cerr << "warning: no histogram.png: " << png_error << '\n';
  }
  return summary;
}

}  // namespace clearance::sim
