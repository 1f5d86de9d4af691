#pragma once
// Error types of the spectrad library.
//
// The library never prints and never exits: it throws. Two kinds matter to callers:
//   InputError  - the input is wrong (a file, a name, a value); the message names the
//                 source (file), the line (0 when not applicable) and the field. The CLI
//                 maps it to exit code 2.
//   Error       - anything else (an internal failure); the CLI maps it to exit code 1.
#include <stdexcept>
#include <string>

namespace spectrad {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a piece of input came from. `source` is a file path or a pseudo-name such
/// as "spectrum" (a parameter) or "<embedded:illuminant/CIE-A>"; `line` is 1-based (0 = unknown);
/// `field` names the column, keyword or option. A message that names another parameter of the
/// same job writes it between backquotes, `spp`: each front end shows it in its own spelling
/// (the command line as --spp, Python as written).
struct InputLocation {
  std::string source;
  int line = 0;
  std::string field;
};

class InputError : public Error {
 public:
  InputError(const InputLocation& where, const std::string& message);
  const InputLocation& where() const noexcept { return where_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  InputLocation where_;
  std::string reason_;
};

}  // namespace spectrad
