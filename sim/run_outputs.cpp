#include "run_outputs.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "input_error.h"

namespace clearance::sim {
namespace {

void Dump(const nlohmann::ordered_json& j, int indent, std::string* out) {
  const std::string pad(indent, ' ');
  const std::string inner(indent + 2, ' ');
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      if (j.empty()) {
        *out += "{}";
        return;
      }
      *out += "{\n";
      bool first = true;
      for (auto it = j.begin(); it != j.end(); ++it) {
        if (!first) *out += ",\n";
        first = false;
        *out += inner + nlohmann::json(it.key()).dump() + ": ";
        Dump(it.value(), indent + 2, out);
      }
      *out += "\n" + pad + "}";
      return;
    }
    case nlohmann::json::value_t::array: {
      if (j.empty()) {
        *out += "[]";
        return;
      }
      *out += "[\n";
      bool first = true;
      for (const auto& v : j) {
        if (!first) *out += ",\n";
        first = false;
        *out += inner;
        Dump(v, indent + 2, out);
      }
      *out += "\n" + pad + "]";
      return;
    }
    case nlohmann::json::value_t::number_float: {
      const double v = j.get<double>();
      *out += std::isfinite(v) ? FormatReal(v) : "null";
      return;
    }
    default:
      *out += j.dump();
  }
}

nlohmann::ordered_json Real(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::string FormatReal(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{:.6f}", v);
  if (s == "-0.000000") s = "0.000000";
  return s;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string DumpJson(const nlohmann::ordered_json& j) {
  std::string out;
  Dump(j, 0, &out);
  return out + "\n";
}

nlohmann::ordered_json SummaryJson(const RunRecord& record, const RunMetrics& m, const RunInfo& info) {
  nlohmann::ordered_json j;
  j["scenario"] = record.scenario;
  j["biasing"] = record.biasing;
  j["seed"] = record.seed;
  j["steps"] = m.steps;
  j["collisions"] = m.collisions;
  j["collision_agents"] = m.collision_agents;
  j["min_clearance"] = Real(m.min_clearance);
  nlohmann::ordered_json passes = nlohmann::ordered_json::array();
  for (const Pass& p : m.passes) {
    nlohmann::ordered_json q;
    q["agent"] = p.agent;
    q["class"] = ToString(p.object_class);
    q["side"] = SideName(p.side);
    q["clearance"] = p.clearance;
    q["time"] = p.time;
    passes.push_back(q);
  }
  j["passes"] = passes;
  j["max_tube_violation"] = m.max_tube_violation;
  j["max_abs_yaw_rate"] = m.max_abs_yaw_rate;
  j["max_abs_lateral_accel"] = m.max_abs_lateral_accel;
  j["max_abs_lateral_jerk"] = m.max_abs_lateral_jerk;
  j["rms_lateral_error"] = m.rms_lateral_error;
  j["solver"] = {{"name", info.solver}, {"failures", m.solver_failures}, {"mean_iterations", m.mean_iterations}};
  return j;
}

nlohmann::ordered_json TimingJson(const RunRecord& record, const RunInfo& info) {
  const SolveTimeStats t = ComputeSolveTimeStats(record);
  nlohmann::ordered_json j;
  j["scenario"] = record.scenario;
  j["biasing"] = record.biasing;
  j["seed"] = record.seed;
  j["solver"] = {{"name", info.solver}, {"samples", t.samples}, {"mean_ms", t.mean_ms},
                 {"p99_ms", t.p99_ms}, {"max_ms", t.max_ms}};
  return j;
}

std::string TimeseriesCsv(const RunRecord& record) {
  std::string out =
      "t,x,y,theta,kappa,kappa_des,speed,e_lat,e_lat_min,e_lat_max,u,left_object,right_object,"
      "s_left,s_right,s\n";
  for (const StepRecord& st : record.steps) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", FormatReal(st.time),
                       FormatReal(st.ego(kX)), FormatReal(st.ego(kY)), FormatReal(st.ego(kTheta)),
                       FormatReal(st.ego(kKappa)), FormatReal(st.ego(kKappaDes)), FormatReal(st.speed),
                       FormatReal(st.e_lat), FormatReal(st.e_lat_min), FormatReal(st.e_lat_max),
                       FormatReal(st.u), CsvField(st.left_object), CsvField(st.right_object),
                       FormatReal(st.s_left), FormatReal(st.s_right), FormatReal(st.s));
  }
  return out;
}

std::string TimingCsv(const RunRecord& record) {
  std::string out = "t,solve_time_ms,iterations,fallback\n";
  for (const StepRecord& st : record.steps) {
    out += fmt::format("{},{},{},{}\n", FormatReal(st.time), FormatReal(1e3 * st.solve_time), st.iterations,
                       st.solver_fallback ? 1 : 0);
  }
  return out;
}

void WriteFileAtomic(const std::string& path, const std::string& content) {
  const std::string tmp = fmt::format("{}.tmp.{}", path, static_cast<long>(::getpid()));
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw InputError(fmt::format("{}: cannot open for writing: {}", tmp, std::strerror(errno)));
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      throw InputError(fmt::format("{}: write failed", tmp));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(fmt::format("{}: cannot rename into place: {}", path, why));
  }
}

void WriteRunOutputs(const std::string& dir, const RunRecord& record, const RunMetrics& metrics,
                     const RunInfo& info) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(fmt::format("{}: cannot create output directory: {}", dir, ec.message()));
  const std::filesystem::path d(dir);
  WriteFileAtomic((d / "timeseries.csv").string(), TimeseriesCsv(record));
  WriteFileAtomic((d / "timing.csv").string(), TimingCsv(record));
  WriteFileAtomic((d / "timing.json").string(), DumpJson(TimingJson(record, info)));
  // summary.json last: its presence marks a complete run directory.
  WriteFileAtomic((d / "summary.json").string(), DumpJson(SummaryJson(record, metrics, info)));
}

}  // namespace clearance::sim
