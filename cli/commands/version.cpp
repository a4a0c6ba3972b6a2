// `symskel version`, also `symskel --version`: the release, the git revision and the paper SymSkel implements.
#include "command.h"
#include "console.h"

#include "symskel/version.h"

#include <iostream>

namespace symskel::cli {

Command versionCommand() {
  Command command;
  command.name = "version";
  command.summary = "print the version, the git revision and the paper SymSkel implements";
  command.description =
      "Prints `symskel VERSION (git REVISION)` (the revision the binary was built from, \"-dirty\" if the checkout\n"
      "had uncommitted changes, \"unknown\" if it was not built from git) and the reference of the paper.\n"
      "`symskel --version` prints the same.";
  command.run = [](const ParsedOptions&) {
    std::cout << "symskel " << version() << " (git " << gitRevision() << ")\n"
              << "Implements " << paperReference() << ".\n"
              << std::flush;
    return std::cout ? kExitOk : kExitFailure;
  };
  return command;
}

}  // namespace symskel::cli
