#include "sumo_session.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <libsumo/libsumo.h>

#include "errors.h"
#include "interrupt.h"
#include "validation.h"

namespace clearance::sim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCaptureFile = "sumo_stderr.log";

// SUMO's lateral dynamics (--lanechange.duration): without them every vehicle is on one lane
// only, and the ego across two lanes (halfway through a lane change, moving around a parked
// car) was invisible to the followers in the other one, which drove into it (city suite,
// braunschweig 001, 002, 010). With them a vehicle reaching over its lane's edge (moveToXY
// keeps the ego's lateral offset) also occupies the lane beside it. SUMO's own lane changes then
// take this long instead of one step.
constexpr const char* kLaneChangeDuration = "1";  // s

std::atomic<bool> gui_left_open{false};

// The lines of `text` joined by "; ", each without SUMO's "Error: " / "Warning: " prefix.
std::string JoinLines(const std::string& text) {
  std::istringstream in(text);
  std::string out, line;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    for (const char* prefix : {"Error: ", "Warning: "}) {
      if (line.rfind(prefix, 0) == 0) line.erase(0, std::char_traits<char>::length(prefix));
    }
    if (line.empty()) continue;
    out += (out.empty() ? "" : "; ") + line;
  }
  return out;
}

}  // namespace

void SumoWorldSettings::Validate(const std::string& where) const {
  RequirePositive(step_length, where + ".step_length");
  RequirePositive(perception_range, where + ".perception_range");
  RequireAtLeast(warmup_steps, 1, where + ".warmup_steps");
  if (pedestrian_model != "striping" && pedestrian_model != "nonInteracting") {
    FailField(where + ".pedestrian_model", "must be 'striping' or 'nonInteracting'", fmt::format("'{}'", pedestrian_model));
  }
  gui.Validate(where + ".gui");
}

SumoSession::SumoSession() {
  if (!std::getenv("SUMO_HOME")) setenv("SUMO_HOME", "/usr/share/sumo", 0);
  std::string tmpl = (fs::temp_directory_path() / "clearance-sumo-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw IoError("cannot create a temporary directory for SUMO");
  dir_ = tmpl;
  RemoveOnAbort(dir_);
}

SumoSession::~SumoSession() {
  Close();
  const std::string left = EndCapture();
  if (!left.empty()) std::cerr << "SUMO: " << left << '\n';
  for (const int fd : {capture_fd_, stderr_copy_}) {
    if (fd >= 0) close(fd);
  }
  std::error_code ec;
  fs::remove_all(dir_, ec);
  ForgetOnAbort(dir_);
}

std::vector<std::string> SumoSession::Options(const std::string& map, unsigned seed, const SumoWorldSettings& st,
                                              const std::vector<std::string>& extra) const {
  std::vector<std::string> o = {"sumo",
                                "--net-file", map,
                                "--step-length", fmt::format("{}", st.step_length),
                                "--seed", std::to_string(seed),
                                "--no-step-log", "true",
                                "--no-warnings", "true",
                                "--error-log", (fs::path(dir_) / "sumo_errors.log").string(),
                                "--pedestrian.model", st.pedestrian_model,
                                "--collision.action", "warn",
                                "--collision.check-junctions", "true",
                                // Only physical contact: by default SUMO reports a follower
                                // closer than its minGap (2.5 m) to its leader as a collision.
                                "--collision.mingap-factor", "0",
                                "--lanechange.duration", kLaneChangeDuration};
  // Never teleport, unless `extra` says otherwise (traffic.time_to_teleport).
  if (std::find(extra.begin(), extra.end(), "--time-to-teleport") == extra.end()) {
    o.insert(o.end(), {"--time-to-teleport", "-1"});
  }
  if (st.gui.enabled) {
    o[0] = "sumo-gui";  // libsumo opens its GUI for this program name
    const std::vector<std::string> gui = SumoGuiOptions(st.gui);
    o.insert(o.end(), gui.begin(), gui.end());
  }
  o.insert(o.end(), extra.begin(), extra.end());
  if (st.gui.enabled) {
    // libsumo 1.15 hands sumo-gui's arguments to FOX as a heap array of exactly argc pointers,
    // and FOX writes a terminating null pointer after the last one: with an odd count that
    // overwrites the next heap chunk's header (found as "free(): invalid pointer" crashes at
    // random places). With an even count the write lands in the chunk's own padding. So the
    // count is made even with the one option that may take its value or not.
    if (o.size() % 2 == 1) {
      o.push_back("--start");
    } else {
      o.insert(o.end(), {"--start", "true"});
    }
  }
  return o;
}

void SumoSession::Start(const std::vector<std::string>& options, const std::string& file, const std::string& map) {
  BeginCapture();
  try {
    libsumo::Simulation::start(options);
    running_ = true;
    InstallInterruptHandlers();  // SUMO installs its own SIGINT handler at start: ours wins again
    InstallAbortHandler();
  } catch (const std::exception& e) {
    std::string detail = EndCapture();
    const std::string logged = Errors();
    if (!logged.empty() && detail.find(logged) == std::string::npos) detail += (detail.empty() ? "" : "; ") + logged;
    throw InputError(fmt::format("{}: map '{}': SUMO refused the configuration: {}", file, map,
                                 detail.empty() ? std::string(e.what()) : detail));
  }
  const std::string said = EndCapture();
  if (!said.empty()) std::cerr << "SUMO: " << said << '\n';
}

// The capture file and a copy of the real standard error stay open for the session, so that a
// capture around every SUMO step costs two dup2 calls and a seek when SUMO says nothing.
void SumoSession::BeginCapture() {
  if (capturing_) return;
  if (capture_fd_ < 0) {
    const std::string path = (fs::path(dir_) / kCaptureFile).string();
    capture_fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (capture_fd_ < 0) return;  // no capture: SUMO prints as it would anyway
  }
  if (stderr_copy_ < 0) {
    stderr_copy_ = fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 0);
    if (stderr_copy_ < 0) return;
  }
  std::cerr.flush();
  std::fflush(stderr);
  capturing_ = dup2(capture_fd_, STDERR_FILENO) >= 0;
}

std::string SumoSession::EndCapture() {
  if (!capturing_) return "";
  std::cerr.flush();
  std::fflush(stderr);
  dup2(stderr_copy_, STDERR_FILENO);
  capturing_ = false;
  const off_t size = lseek(capture_fd_, 0, SEEK_CUR);  // the writes through fd 2 moved it
  if (size <= 0) return "";
  std::string text(static_cast<size_t>(size), '\0');
  const ssize_t got = pread(capture_fd_, text.data(), text.size(), 0);
  text.resize(got > 0 ? static_cast<size_t>(got) : 0);
  lseek(capture_fd_, 0, SEEK_SET);  // the next capture writes, and reads, from the start again
  return JoinLines(text);
}

void SumoSession::Close() {
  if (!running_) return;
  running_ = false;
  if (libsumo::GUI::hasInstance()) {
    gui_left_open = true;
    return;
  }
  try {
    libsumo::Simulation::close();
  } catch (...) {
  }
}

bool SumoGuiLeftOpen() { return gui_left_open; }

std::string SumoSession::Errors() const {
  std::ifstream in(fs::path(dir_) / "sumo_errors.log");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  std::string out;
  for (const char c : text) {
    if (c == '\n') {
      out += "; ";
    } else if (c != '\r') {
      out += c;
    }
  }
  return out;
}

}  // namespace clearance::sim
