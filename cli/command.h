// The command table of `symskel`: each command is a name, its help and options, and a function. A new command
// is one more file in commands/ and one more entry in main.cpp's table.
#pragma once

#include "arguments.h"

#include <functional>
#include <string>
#include <vector>

namespace symskel::cli {

struct Command {
  std::string name;         ///< e.g. "detect"
  std::string summary;      ///< one line for `symskel --help`
  std::string description;  ///< the paragraph of `symskel NAME --help`, after the synopsis
  std::vector<OptionSpec> options;
  /// Runs the command on parsed, complete options (required ones present); returns the exit code. Throws
  /// symskel::Error subclasses, which main() turns into a message and an exit code.
  std::function<int(const ParsedOptions&)> run;
};

[[nodiscard]] Command detectCommand();
[[nodiscard]] Command evalCommand();
[[nodiscard]] Command paramsCommand();
[[nodiscard]] Command skeletonizeCommand();
[[nodiscard]] Command completeCommand();
[[nodiscard]] Command sweepCommand();
[[nodiscard]] Command benchCommand();
[[nodiscard]] Command versionCommand();

}  // namespace symskel::cli
