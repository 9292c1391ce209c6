#pragma once
// File helpers of the harness tests: read a file whole; per-process scratch directories,
// removed when the test program exits.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace clearance::testing {

inline std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// A fresh directory path /tmp/clearance_<prefix>_<pid>_<name>: emptied, and created when
/// `create` (some callers need it not to exist yet).
inline std::filesystem::path ScratchDir(const std::string& prefix, const std::string& name, bool create = true) {
  struct Registry {
    std::vector<std::filesystem::path> dirs;
    ~Registry() {
      std::error_code ec;
      for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
    }
  };
  static Registry registry;
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / fmt::format("clearance_{}_{}_{}", prefix, ::getpid(), name);
  registry.dirs.push_back(d);
  std::filesystem::remove_all(d);
  if (create) std::filesystem::create_directories(d);
  return d;
}

}  // namespace clearance::testing
