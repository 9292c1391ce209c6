#pragma once
// Starting and closing the in-process SUMO (libsumo: one simulation per process, global state)
// with the options every run uses, and a private temporary directory for the files SUMO reads
// and writes (its error log, the generated parked-car additional file).

#include <string>
#include <vector>

#include "sumo_gui.h"

namespace clearance::sim {

struct SumoWorldSettings {
  double step_length = 0.05;        ///< SUMO step and control period [s]
  double perception_range = 80.0;   ///< objects farther from the ego's rear axle are not reported [m]
  int warmup_steps = 2;             ///< SUMO steps before the ego appears (parked cars settle) [-]
  std::string pedestrian_model = "striping";  ///< SUMO --pedestrian.model
  SumoGuiSettings gui;              ///< sumo-gui (drawing only: the simulation is the same)
  void Validate(const std::string& where) const;
};

class SumoSession {
 public:
  /// Creates the temporary directory (/tmp/clearance-sumo-XXXXXX). std::runtime_error if it cannot.
  SumoSession();
  ~SumoSession();  ///< closes SUMO if running and removes the directory
  SumoSession(const SumoSession&) = delete;
  SumoSession& operator=(const SumoSession&) = delete;

  /// The common options for `map` and `seed`, plus `extra`.
  std::vector<std::string> Options(const std::string& map, unsigned seed, const SumoWorldSettings& settings,
                                   const std::vector<std::string>& extra = {}) const;
  /// Starts SUMO (capturing its standard error). InputError "<file>: map '<map>': SUMO refused
  /// the configuration: <SUMO's errors>".
  void Start(const std::vector<std::string>& options, const std::string& file, const std::string& map);
  /// Closes SUMO. With sumo-gui in this process it is left open instead (see SumoGuiLeftOpen).
  void Close();
  bool running() const { return running_; }

  /// What SUMO wrote to its error log so far, lines joined by "; " ("" if nothing).
  std::string Errors() const;
  const std::string& dir() const { return dir_; }

  /// libsumo prints its errors ("Error: ...") to the process's standard error as well as to the
  /// error log (which it writes only when closed). Between BeginCapture() and EndCapture() the
  /// standard error goes to a file in dir(), so that those lines become part of our own message
  /// instead of being printed before it. EndCapture() restores it and returns what was written,
  /// lines joined by "; " without SUMO's "Error: " and "Warning: " prefixes ("" if nothing).
  void BeginCapture();
  std::string EndCapture();

 private:
  std::string dir_;
  bool running_ = false;
  int capture_fd_ = -1;    // the capture file (kept open)
  int stderr_copy_ = -1;   // the process's standard error (kept open)
  bool capturing_ = false;
};

/// True once a session with sumo-gui in this process has been "closed". libsumo 1.15 cannot
/// close its in-process GUI reliably: libsumo::Simulation::close stops FOX's event loop and joins
/// the thread running it, and that thread can re-enter the loop after the stop (the join then
/// waits forever), or FOX's application object is freed twice (measured: 4 hangs and 2 aborts at
/// close in 40 `replay --gui`, none before it). So the GUI stays open until the process ends,
/// and a program that used it must end with std::_Exit once its files are written: the normal
/// exit would run static destructors under the still-running GUI thread. Only one sumo-gui
/// session per process, then: a second libsumo start would close the first one.
bool SumoGuiLeftOpen();

}  // namespace clearance::sim
