#include "run_outputs.h"

#include <filesystem>

#include <fmt/format.h>

#include "files.h"
#include "run_profile.h"
#include "run_timing.h"
#include "trajectories.h"
#include "text_format.h"

namespace clearance::sim {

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

std::string MeasuredCsv(const RunRecord& record) {
  std::string out = "t,x,y,theta,kappa,kappa_des,speed\n";
  for (const StepRecord& st : record.steps) {
    out += fmt::format("{},{},{},{},{},{},{}\n", FormatReal(st.time - record.Ts), FormatReal(st.measured(kX)),
                       FormatReal(st.measured(kY)), FormatReal(st.measured(kTheta)), FormatReal(st.measured(kKappa)),
                       FormatReal(st.measured(kKappaDes)), FormatReal(st.measured_speed));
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

void WriteRunOutputs(const std::string& dir, const RunRecord& record, const RunSummary& summary,
                     bool trajectories) {
  CreateDirectories(dir, "output directory");
  const std::filesystem::path d(dir);
  WriteFileAtomic((d / "timeseries.csv").string(), TimeseriesCsv(record));
  WriteFileAtomic((d / "measured.csv").string(), MeasuredCsv(record));
  WriteFileAtomic((d / "timing.csv").string(), TimingCsv(record));
  if (trajectories) WriteFileAtomic((d / "trajectories.csv").string(), TrajectoriesCsv(TrajectoryFrames(record)));
  if (record.route_centreline.size() >= 2) {
    WriteFileAtomic((d / "profile.json").string(), DumpJson(RunProfileToJson(ComputeRunProfile(record, summary.metrics))));
  }
  const RunTiming timing{summary.scenario, summary.biasing, summary.seed, summary.solver, SolveTimes(record)};
  WriteFileAtomic((d / "timing.json").string(), DumpJson(RunTimingToJson(timing)));
  WriteFileAtomic((d / "summary.json").string(), DumpJson(RunSummaryToJson(summary)));
}

}  // namespace clearance::sim
