// `symskel params`: the parameter table as JSON (names, defaults, paper values, units, sections, bounds).
#include "command.h"
#include "console.h"

#include "symskel/core/params.h"
#include "symskel/io/result_io.h"

#include <iostream>
#include <string>

namespace symskel::cli {

Command paramsCommand() {
  Command command;
  command.name = "params";
  command.summary = "print every parameter (default, paper value, unit, section, bounds) as JSON";
  command.description =
      "Prints the parameter table as JSON on stdout. The names are those of `detect --set NAME=VALUE` and of\n"
      "parameter files (`detect --params FILE.json`); \"default\" is the value of the chosen preset.";
  command.options = {
      {"preset", "default|paper", "the preset whose values are listed as defaults (default: default)"},
  };
  command.run = [](const ParsedOptions& options) {
    const core::Params defaults = core::presetParams(options.valueOr("preset", "default"));
    const std::string table = io::parameterTableJson(defaults);
    std::cout << table;
    if (table.empty() || table.back() != '\n') std::cout << '\n';
    std::cout << std::flush;
    return std::cout ? kExitOk : kExitFailure;
  };
  return command;
}

}  // namespace symskel::cli
