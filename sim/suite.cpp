#include "suite.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "input_error.h"
#include "report.h"
#include "run_outputs.h"

extern char** environ;

namespace clearance::sim {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Strict YAML reading: every key of a map must be consumed.

class Reader {
 public:
  Reader(YAML::Node node, std::string path, std::string file) : node_(node), path_(std::move(path)), file_(std::move(file)) {
    if (!node_.IsMap()) Fail("", "expected a mapping");
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    const std::string p = key.empty() ? path_ : Key(key);
    throw InputError(fmt::format("{}: {}: {}", file_, p.empty() ? "(top level)" : p, what));
  }
  std::string Key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  bool Has(const std::string& k) const { return static_cast<bool>(node_[k]); }
  YAML::Node Take(const std::string& k) {
    used_.insert(k);
    return node_[k];
  }
  template <typename T>
  bool Get(const std::string& k, T* out) {
    if (!Has(k)) return false;
    const YAML::Node n = Take(k);
    try {
      *out = n.as<T>();
    } catch (const YAML::Exception&) {
      Fail(k, "wrong type");
    }
    return true;
  }
  template <typename T>
  void Require(const std::string& k, T* out) {
    if (!Get(k, out)) Fail(k, "required key is missing");
  }
  bool GetRange(const std::string& k, Range* r) {
    if (!Has(k)) return false;
    const YAML::Node n = Take(k);
    try {
      if (n.IsScalar()) {
        r->lo = r->hi = n.as<double>();
      } else if (n.IsSequence() && n.size() == 2) {
        r->lo = n[0].as<double>();
        r->hi = n[1].as<double>();
      } else {
        Fail(k, "expected a number or [lo, hi]");
      }
    } catch (const YAML::Exception&) {
      Fail(k, "expected a number or [lo, hi]");
    }
    if (!std::isfinite(r->lo) || !std::isfinite(r->hi) || r->lo > r->hi) {
      Fail(k, fmt::format("range [{}, {}] needs finite lo ≤ hi", r->lo, r->hi));
    }
    return true;
  }
  void Finish() const {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (!used_.count(k)) Fail(k, "unknown key");
    }
  }

 private:
  YAML::Node node_;
  std::string path_, file_;
  std::set<std::string> used_;
};

bool IsMovingKind(AgentKind k) {
  return k == AgentKind::kWalkingPedestrian || k == AgentKind::kCyclist || k == AgentKind::kCar;
}

const AgentKind kKinds[] = {AgentKind::kStandingPedestrian, AgentKind::kWalkingPedestrian, AgentKind::kCyclist,
                            AgentKind::kCar, AgentKind::kParkedCar};

const char* IdPrefix(AgentKind k) {
  switch (k) {
    case AgentKind::kStandingPedestrian: return "ped";
    case AgentKind::kWalkingPedestrian: return "walker";
    case AgentKind::kCyclist: return "cyclist";
    case AgentKind::kCar: return "car";
    case AgentKind::kParkedCar: return "parked";
  }
  return "agent";
}

AgentGenerator ReadGenerator(const YAML::Node& n, const std::string& path, const std::string& file) {
  Reader r(n, path, file);
  AgentGenerator g;
  std::string type;
  r.Require("type", &type);
  bool found = false;
  for (const AgentKind k : kKinds) {
    if (type == ToString(k)) {
      g.kind = k;
      found = true;
    }
  }
  if (!found) {
    r.Fail("type", fmt::format("unknown agent type '{}' (known: standing_pedestrian, walking_pedestrian, cyclist, "
                               "car, parked_car)", type));
  }
  if (!r.Has("count")) r.Fail("count", "required key is missing");
  Range count;
  r.GetRange("count", &count);
  if (count.lo < 0 || count.lo != std::floor(count.lo) || count.hi != std::floor(count.hi) || count.hi > 1000) {
    r.Fail("count", "expected whole numbers in 0..1000");
  }
  g.count_min = static_cast<int>(count.lo);
  g.count_max = static_cast<int>(count.hi);
  if (IsMovingKind(g.kind)) {
    if (!r.Has("routes")) r.Fail("routes", "required for moving agents: a list of routes (lists of edge ids)");
    const YAML::Node routes = r.Take("routes");
    if (!routes.IsSequence() || routes.size() == 0) r.Fail("routes", "expected a non-empty list of routes");
    for (size_t i = 0; i < routes.size(); ++i) {
      try {
        g.routes.push_back(routes[i].as<std::vector<std::string>>());
      } catch (const YAML::Exception&) {
        r.Fail(fmt::format("routes[{}]", i), "expected a list of edge ids");
      }
      if (g.routes.back().empty()) r.Fail(fmt::format("routes[{}]", i), "empty route");
    }
    r.GetRange("depart", &g.depart);
    if (!r.GetRange("depart_pos", &g.depart_pos)) r.Fail("depart_pos", "required key is missing");
    r.GetRange("speed", &g.speed);
    if (g.kind == AgentKind::kWalkingPedestrian) r.GetRange("arrival_pos", &g.arrival_pos);
    if (g.depart.lo < 0 || g.depart_pos.lo < 0 || g.speed.lo < 0) {
      r.Fail("", "depart, depart_pos and speed must be ≥ 0");
    }
  } else {
    if (!r.Has("lanes")) r.Fail("lanes", "required for standing/parked agents: a list of lane ids");
    try {
      g.lanes = r.Take("lanes").as<std::vector<std::string>>();
    } catch (const YAML::Exception&) {
      r.Fail("lanes", "expected a list of lane ids");
    }
    if (g.lanes.empty()) r.Fail("lanes", "expected at least one lane id");
    if (!r.GetRange("pos", &g.pos)) r.Fail("pos", "required key is missing");
    if (g.pos.lo < 0) r.Fail("pos", "must be ≥ 0");
    r.GetRange("offset", &g.offset);
    if (g.kind == AgentKind::kParkedCar) r.GetRange("heading_offset_deg", &g.heading_offset_deg);
    g.min_spacing = g.kind == AgentKind::kParkedCar ? 6.0 : 1.0;
    r.Get("min_spacing", &g.min_spacing);
    if (!(g.min_spacing >= 0)) r.Fail("min_spacing", "must be ≥ 0");
  }
  r.GetRange("length", &g.length);
  r.GetRange("width", &g.width);
  if (g.length.lo < 0 || g.width.lo < 0) r.Fail("", "length and width must be ≥ 0");
  r.Finish();
  return g;
}

fs::path Resolve(const std::string& file, const std::string& source) {
  fs::path p(file);
  if (p.is_relative()) p = fs::path(source).parent_path() / p;
  return fs::absolute(p).lexically_normal();
}

std::uint32_t Fnv1a(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 16777619u;
  }
  return h;
}

// ---------------------------------------------------------------------------------------------
// Child processes.

struct Job {
  int unit = 0;
  Variant variant = Variant::kNominal;
  std::string name;
  fs::path scenario, out, log;
};

struct Running {
  Job job;
  pid_t pid = 0;
  std::chrono::steady_clock::time_point start;
  bool killed_for_time = false;
};

pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", args[0], std::strerror(rc)));
  return pid;
}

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

std::string Clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

double SuiteRng::Unit() {
  const std::uint64_t a = Next() >> 5, b = Next() >> 6;
  return (static_cast<double>(a) * 67108864.0 + static_cast<double>(b)) / 9007199254740992.0;
}

double SuiteRng::Uniform(double lo, double hi) { return lo == hi ? lo : lo + (hi - lo) * Unit(); }

int SuiteRng::Integer(int lo, int hi) {
  const std::uint64_t range = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
  const std::uint64_t limit = (std::uint64_t{1} << 32) / range * range;
  std::uint64_t x;
  do {
    x = Next();
  } while (x >= limit);
  return static_cast<int>(lo + static_cast<std::int64_t>(x % range));
}

SuiteConfig ParseSuite(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}: not valid YAML: {}", source, e.what()));
  }
  SuiteConfig s;
  s.source = source;
  Reader r(root, "", source);
  r.Require("version", &s.version);
  if (s.version != 1) r.Fail("version", fmt::format("unsupported suite format version {} (this program reads 1)", s.version));
  s.name = fs::path(source).stem().string();
  r.Get("name", &s.name);
  r.Get("description", &s.description);
  r.Get("seed", &s.seed);
  if (r.Has("scenarios")) {
    std::vector<std::string> files;
    if (!r.Get("scenarios", &files)) r.Fail("scenarios", "expected a list of scenario files");
    for (size_t i = 0; i < files.size(); ++i) {
      const fs::path p = Resolve(files[i], source);
      if (!fs::is_regular_file(p)) r.Fail(fmt::format("scenarios[{}]", i), fmt::format("no such file '{}'", p.string()));
      s.scenarios.push_back(p.string());
    }
  }
  if (r.Has("variations")) {
    const YAML::Node vs = r.Take("variations");
    if (!vs.IsSequence()) r.Fail("variations", "expected a list of variation sets");
    std::set<std::string> names;
    for (size_t i = 0; i < vs.size(); ++i) {
      const std::string path = fmt::format("variations[{}]", i);
      Reader v(vs[i], path, source);
      VariationSet set;
      v.Require("name", &set.name);
      if (set.name.empty() || set.name.find_first_of("/\\ ") != std::string::npos) {
        v.Fail("name", "must be non-empty, without '/', '\\' or spaces");
      }
      if (!names.insert(set.name).second) v.Fail("name", fmt::format("duplicate variation set '{}'", set.name));
      std::string base;
      v.Require("base", &base);
      const fs::path bp = Resolve(base, source);
      if (!fs::is_regular_file(bp)) v.Fail("base", fmt::format("no such file '{}'", bp.string()));
      set.base = bp.string();
      v.Require("count", &set.count);
      if (set.count < 1 || set.count > 100000) v.Fail("count", "must be in 1..100000");
      v.Get("keep_agents", &set.keep_agents);
      set.has_target_speed = v.GetRange("target_speed", &set.target_speed);
      if (set.has_target_speed && !(set.target_speed.lo > 0)) v.Fail("target_speed", "must be > 0");
      v.Get("duration", &set.duration);
      if (!(set.duration >= 0) || !std::isfinite(set.duration)) v.Fail("duration", "must be ≥ 0");
      if (v.Has("agents")) {
        const YAML::Node ag = v.Take("agents");
        if (!ag.IsSequence()) v.Fail("agents", "expected a list of agent generators");
        for (size_t k = 0; k < ag.size(); ++k) {
          set.agents.push_back(ReadGenerator(ag[k], fmt::format("{}.agents[{}]", path, k), source));
        }
      }
      v.Finish();
      s.variations.push_back(set);
    }
  }
  r.Finish();
  if (s.scenarios.empty() && s.variations.empty()) r.Fail("", "a suite needs scenarios or variations");
  return s;
}

SuiteConfig LoadSuiteFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(fmt::format("{}: cannot open suite file", path));
  std::stringstream ss;
  ss << f.rdbuf();
  return ParseSuite(ss.str(), path);
}

Scenario GenerateVariation(const SuiteConfig& suite, const VariationSet& set, int i) {
  Scenario s = LoadScenarioFile(set.base);
  std::seed_seq seq{static_cast<std::uint32_t>(suite.seed), Fnv1a(set.name), static_cast<std::uint32_t>(i)};
  SuiteRng rng(seq);
  // Drawn values are rounded to 1e-3 (mm, ms, mm/s, mdeg) so the scenario files read well.
  auto draw = [&rng](const Range& r) { return std::round(rng.Uniform(r.lo, r.hi) * 1000.0) / 1000.0; };
  s.seed = static_cast<unsigned>(rng.Integer(1, 999999));  // SUMO takes a signed int seed
  s.name = fmt::format("{}_{:03d}", set.name, i);
  s.description = fmt::format("suite {}: variation {} of '{}' (base {})", suite.name, i, set.name,
                              fs::path(set.base).filename().string());
  if (set.duration > 0) s.duration = set.duration;
  if (set.has_target_speed) {
    s.ego.target_speed = draw(set.target_speed);
    s.ego.start_speed = s.ego.target_speed;
    s.planner.target_speed = s.ego.target_speed;
  }
  if (!set.keep_agents) s.agents.clear();
  struct Placed {
    std::string lane;
    double pos, spacing;
  };
  std::vector<Placed> placed;
  for (size_t g = 0; g < set.agents.size(); ++g) {
    const AgentGenerator& gen = set.agents[g];
    const int n = rng.Integer(gen.count_min, gen.count_max);
    for (int k = 0; k < n; ++k) {
      AgentConfig a;
      a.kind = gen.kind;
      a.id = fmt::format("{}_{}_{}", IdPrefix(gen.kind), g, k);
      if (IsMovingKind(gen.kind)) {
        a.route = gen.routes[rng.Integer(0, static_cast<int>(gen.routes.size()) - 1)];
        a.depart = draw(gen.depart);
        a.depart_pos = draw(gen.depart_pos);
        a.speed = draw(gen.speed);
        if (gen.kind == AgentKind::kWalkingPedestrian) a.arrival_pos = draw(gen.arrival_pos);
      } else {
        bool ok = false;
        for (int attempt = 0; attempt < 100 && !ok; ++attempt) {
          a.at.lane = gen.lanes[rng.Integer(0, static_cast<int>(gen.lanes.size()) - 1)];
          a.at.pos = draw(gen.pos);
          ok = std::all_of(placed.begin(), placed.end(), [&](const Placed& p) {
            return p.lane != a.at.lane || std::abs(p.pos - a.at.pos) >= std::max(p.spacing, gen.min_spacing);
          });
        }
        if (!ok) {
          throw InputError(fmt::format("{}: variations '{}' #{}: cannot place {} {} of agents[{}] {} m apart on lanes "
                                       "within pos [{}, {}] after 100 draws",
                                       suite.source, set.name, i, ToString(gen.kind), k, g, gen.min_spacing,
                                       gen.pos.lo, gen.pos.hi));
        }
        placed.push_back({a.at.lane, a.at.pos, gen.min_spacing});
        a.at.offset = draw(gen.offset);
        if (gen.kind == AgentKind::kParkedCar) {
          a.heading_offset_deg = draw(gen.heading_offset_deg);
        }
      }
      a.length = draw(gen.length);
      a.width = draw(gen.width);
      s.agents.push_back(a);
    }
  }
  s.source = fmt::format("{} (variation {} of '{}')", suite.source, i, set.name);
  s.Validate();
  return s;
}

std::vector<SuiteUnit> ExpandSuite(const SuiteConfig& suite) {
  std::vector<SuiteUnit> units;
  std::set<std::string> names;
  auto add = [&](Scenario s) {
    if (!names.insert(s.name).second) {
      throw InputError(fmt::format("{}: two scenarios of the suite are named '{}'", suite.source, s.name));
    }
    SuiteUnit u;
    u.index = static_cast<int>(units.size());
    u.name = s.name;
    u.scenario = std::move(s);
    units.push_back(std::move(u));
  };
  for (const std::string& f : suite.scenarios) add(LoadScenarioFile(f));
  for (const VariationSet& set : suite.variations) {
    for (int i = 0; i < set.count; ++i) add(GenerateVariation(suite, set, i));
  }
  return units;
}

Shard ParseShard(const std::string& text) {
  Shard s;
  const size_t slash = text.find('/');
  try {
    size_t a = 0, b = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    s.index = std::stoi(text.substr(0, slash), &a);
    s.count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InputError(fmt::format("--shard '{}': expected I/N, e.g. 0/4", text));
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw InputError(fmt::format("--shard '{}': need 0 ≤ I < N", text));
  }
  return s;
}

std::vector<int> ShardUnits(int units, const Shard& s) {
  std::vector<int> out;
  for (int u = s.index; u < units; u += s.count) out.push_back(u);
  return out;
}

std::string SelfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot resolve /proc/self/exe: " + ec.message());
  return p.string();
}

SuiteRunSummary RunSuite(const SuiteConfig& suite, const SuiteRunOptions& options) {
  if (options.out.empty()) throw InputError("suite: --out must name a directory");
  if (options.jobs < 1) throw InputError(fmt::format("suite: -j must be ≥ 1, got {}", options.jobs));
  if (options.executable.empty()) throw InputError("suite: no clearance executable to run");
  const std::vector<SuiteUnit> units = ExpandSuite(suite);
  const fs::path dir = fs::absolute(options.out).lexically_normal();
  std::error_code ec;
  fs::create_directories(dir / "shards", ec);
  if (ec) throw InputError(fmt::format("{}: cannot create suite directory: {}", dir.string(), ec.message()));
  // Manifests of another sharding of an earlier suite run in this directory would not merge.
  const std::string ours = fmt::format("_of_{}.json", options.shard.count);
  for (const auto& e : fs::directory_iterator(dir / "shards")) {
    const std::string f = e.path().filename().string();
    const size_t of = f.find("_of_");
    const bool manifest = of != std::string::npos && f.size() > 5 && f.compare(f.size() - 5, 5, ".json") == 0;
    if (manifest && f.compare(of, std::string::npos, ours) != 0) fs::remove(e.path(), ec);
  }

  std::vector<Job> jobs;
  for (const int u : ShardUnits(static_cast<int>(units.size()), options.shard)) {
    const fs::path ud = dir / "runs" / units[u].name;
    fs::create_directories(ud, ec);
    if (ec) throw InputError(fmt::format("{}: cannot create run directory: {}", ud.string(), ec.message()));
    WriteFileAtomic((ud / "scenario.yaml").string(), ScenarioToYaml(units[u].scenario));
    for (const Variant v : kVariants) {
      Job j;
      j.unit = u;
      j.variant = v;
      j.name = units[u].name;
      j.scenario = ud / "scenario.yaml";
      j.out = ud / VariantName(v);
      j.log = ud / (std::string(VariantName(v)) + ".log");
      jobs.push_back(j);
    }
  }

  ShardManifest manifest;
  manifest.suite = suite.name;
  manifest.shard = options.shard.index;
  manifest.shards = options.shard.count;
  manifest.units = static_cast<int>(units.size());
  SuiteRunSummary summary;
  summary.runs = static_cast<int>(jobs.size());
  const bool tty = isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  int done = 0;
  auto progress = [&](bool final_line) {
    if (!options.progress) return;
    const double t = elapsed();
    const std::string eta = done > 0 && done < summary.runs ? Clock(t / done * (summary.runs - done)) : "–";
    const std::string line = fmt::format("suite {}{}: {}/{} runs done, {} failed, elapsed {}, ETA {}", suite.name,
                                         options.shard.count > 1 ? fmt::format(" [shard {}/{}]", options.shard.index,
                                                                               options.shard.count)
                                                                 : "",
                                         done, summary.runs, summary.failed, Clock(t), eta);
    if (tty) {
      std::cerr << "\r\033[K" << line << (final_line ? "\n" : "") << std::flush;
    } else {
      std::cerr << line << '\n';
    }
  };

  std::vector<Running> running;
  size_t next = 0;
  auto last_redraw = std::chrono::steady_clock::now();
  progress(false);
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < options.jobs) {
      const Job& j = jobs[next++];
      std::vector<std::string> args = {options.executable, "run", j.scenario.string(), "--biasing",
                                       j.variant == Variant::kBiasing ? "on" : "off", "--out", j.out.string()};
      args.insert(args.end(), options.run_args.begin(), options.run_args.end());
      Running r;
      r.job = j;
      r.start = std::chrono::steady_clock::now();
      try {
        r.pid = Spawn(args, j.log);
      } catch (const std::exception& e) {
        RunEntry entry{j.unit, j.name, j.variant, fs::relative(j.out, dir).string(), false, e.what(), ""};
        manifest.runs.push_back(entry);
        ++summary.failed;
        ++done;
        continue;
      }
      running.push_back(r);
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t p = waitpid(it->pid, &status, WNOHANG);
      if (p == 0) {
        if (options.timeout > 0 && !it->killed_for_time &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - it->start).count() > options.timeout) {
          kill(it->pid, SIGKILL);
          it->killed_for_time = true;
        }
        ++it;
        continue;
      }
      const Job& j = it->job;
      RunEntry entry{j.unit, j.name, j.variant, fs::relative(j.out, dir).string(), false, "", ""};
      if (p < 0) {
        entry.error = fmt::format("waitpid failed: {}", std::strerror(errno));
      } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        entry.ok = fs::is_regular_file(j.out / "summary.json");
        if (!entry.ok) entry.error = "exited 0 but wrote no summary.json";
      } else if (it->killed_for_time) {
        entry.error = fmt::format("killed after the {:g} s timeout", options.timeout);
      } else if (WIFEXITED(status)) {
        entry.error = fmt::format("exit status {}: {}", WEXITSTATUS(status), LogExcerpt(j.log));
      } else if (WIFSIGNALED(status)) {
        entry.error = fmt::format("killed by signal {} ({}): {}", WTERMSIG(status), strsignal(WTERMSIG(status)),
                                  LogExcerpt(j.log));
      }
      if (!entry.ok) {
        ++summary.failed;
        // Paths inside the suite directory are written relative to it, so the record does not
        // depend on where the suite ran (shards in other directories merge byte-identically).
        const std::string prefix = dir.string() + "/";
        for (size_t p = entry.error.find(prefix); p != std::string::npos; p = entry.error.find(prefix, p)) {
          entry.error.erase(p, prefix.size());
        }
      }
      manifest.runs.push_back(entry);
      ++done;
      reaped = true;
      progress(false);
      it = running.erase(it);
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (tty && !reaped && std::chrono::steady_clock::now() - last_redraw > std::chrono::seconds(1)) {
      last_redraw = std::chrono::steady_clock::now();
      progress(false);  // keep the elapsed time ticking on a terminal
    }
  }
  progress(true);
  std::sort(manifest.runs.begin(), manifest.runs.end(), [](const RunEntry& a, const RunEntry& b) {
    return a.unit != b.unit ? a.unit < b.unit : a.variant < b.variant;
  });
  WriteFileAtomic(ManifestPath(dir.string(), options.shard.index, options.shard.count), DumpJson(ManifestJson(manifest)));
  if (options.report && options.shard.count == 1) {
    std::string png_error;
    RebuildReport({dir.string()}, dir.string(), &png_error);
    if (!png_error.empty()) std::cerr << "warning: no histogram.png: " << png_error << '\n';
  }
  return summary;
}

}  // namespace clearance::sim
