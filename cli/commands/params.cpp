// `symskel params`: the parameter table as JSON (names, defaults, paper values, units, sections, bounds), or as
// Markdown for the parameter reference (docs/parameters.md).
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
  command.summary = "print every parameter (default, paper value, unit, section, bounds) as JSON or Markdown";
  command.description =
      "Prints the parameter table on stdout. The names are those of `detect --set NAME=VALUE` and of\n"
      "parameter files (`detect --params FILE.json`); \"default\" is the value of the chosen preset. Markdown\n"
      "gives one table per stage with the values of both presets side by side (docs/parameters.md).";
  command.options = {
      {"preset", "default|paper", "the preset whose values are listed as defaults (default: default)"},
      {"format", "json|markdown", "the output format (default: json)"},
  };
  command.run = [](const ParsedOptions& options) {
    const core::Params defaults = core::presetParams(options.valueOr("preset", "default"));
    const std::string format = options.valueOr("format", "json");
    if (format != "json" && format != "markdown") {
      throw UsageError("--format: expected json or markdown, got '" + format + "'");
    }
    const std::string table =
        format == "json" ? io::parameterTableJson(defaults) : io::parameterTableMarkdown(defaults, core::paperParams());
    std::cout << table;
    if (table.empty() || table.back() != '\n') std::cout << '\n';
    std::cout << std::flush;
    return std::cout ? kExitOk : kExitFailure;
  };
  return command;
}

}  // namespace symskel::cli
