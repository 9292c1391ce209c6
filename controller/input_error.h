#pragma once
#include <stdexcept>
#include <string>

namespace clearance {

/// Bad input from a user or an upstream module: a file, a field, a value. The message names
/// where (file, field path, stage index) and what is wrong; callers exit with status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace clearance
