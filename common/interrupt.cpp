#include "interrupt.h"

#include <signal.h>
#include <string.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

namespace clearance {
namespace {

std::atomic<int> g_signal{0};

extern "C" void OnSignal(int sig) {
  int expected = 0;
  g_signal.compare_exchange_strong(expected, sig);
}

std::vector<std::string>& AbortPaths() {
  static std::vector<std::string> paths;
  return paths;
}

extern "C" void OnAbort(int sig) {
  bool removed = false;
  for (const std::string& p : AbortPaths()) {
    std::error_code ec;
    removed = std::filesystem::remove_all(p, ec) > 0 || removed;
  }
  static const char kRemoved[] = "clearance: aborted (SIGABRT); its unfinished output was removed\n";
  if (removed) (void)!write(STDERR_FILENO, kRemoved, sizeof kRemoved - 1);
  signal(sig, SIG_DFL);
  raise(sig);
}

}  // namespace

Interrupted::Interrupted(int sig)
    : std::runtime_error(fmt::format("interrupted by signal {} ({})", sig, strsignal(sig))), signal_(sig) {}

void InstallInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: blocking calls return with EINTR and loops see the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int InterruptSignal() { return g_signal.load(); }

void ThrowIfInterrupted() {
  const int s = g_signal.load();
  if (s != 0) throw Interrupted(s);
}

void InstallAbortHandler() {
  struct sigaction sa {};
  sa.sa_handler = OnAbort;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGABRT, &sa, nullptr);
}

void RemoveOnAbort(const std::string& path) {
  InstallAbortHandler();
  AbortPaths().push_back(path);
}

void ForgetOnAbort(const std::string& path) {
  std::vector<std::string>& paths = AbortPaths();
  paths.erase(std::remove(paths.begin(), paths.end(), path), paths.end());
}

}  // namespace clearance
