// `symskel`: the command-line front end. Finds the command, parses its options, runs it, and turns every
// exception into one line on stderr and an exit code (docs/cli.md: "Exit codes"); nothing escapes main().
#include "arguments.h"
#include "command.h"
#include "console.h"

#include "symskel/core/error.h"
#include "symskel/io/memory_limit.h"
#include "symskel/io/output.h"

#include <algorithm>
#include <csignal>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

namespace symskel::cli {
namespace {

/// Every command, in the order `symskel --help` lists them.
std::vector<Command> commandTable() {
  return {detectCommand(),   evalCommand(),  sweepCommand(),  skeletonizeCommand(),
          completeCommand(), benchCommand(), paramsCommand(), versionCommand()};
}

std::string mainHelp(const std::vector<Command>& commands) {
  std::string text =
      "symskel: skeleton-based intrinsic symmetry detection on point clouds (Jiang et al. 2013)\n\n"
      "Usage: symskel COMMAND [OPTIONS]\n"
      "       symskel COMMAND --help\n"
      "       symskel --version\n\n"
      "Commands:\n";
  std::size_t width = 0;
  for (const Command& command : commands) width = std::max(width, command.name.size());
  for (const Command& command : commands) {
    text += "  " + command.name + std::string(width - command.name.size() + 2, ' ') + command.summary + "\n";
  }
  text +=
      "\nExit codes: 0 success, 1 output or other failure, 2 usage or parameter error, 3 unusable input,\n"
      "130 interrupted.\n"
      "\nEnvironment: SYMSKEL_MEMORY_LIMIT (e.g. 4G, 512M) lowers the memory SymSkel may use below what the\n"
      "system has available; an input that would need more is refused with a message (docs/cli.md: Large inputs).\n";
  return text;
}

std::string commandHelp(const Command& command) {
  constexpr std::size_t kWidth = 100;
  const std::string lead = "Usage: symskel " + command.name;
  std::string synopsis = lead;
  std::size_t lineStart = 0;
  for (const OptionSpec& option : command.options) {
    std::string item = option.required ? "--" : "[--";
    item += option.name;
    if (!option.valueName.empty()) item.append(" ").append(option.valueName);
    if (!option.required) item += "]";
    if (option.repeatable) item += "...";
    if (synopsis.size() - lineStart + 1 + item.size() > kWidth) {
      synopsis += "\n";
      lineStart = synopsis.size();
      synopsis += std::string(lead.size(), ' ');
    }
    synopsis += " " + item;
  }
  std::vector<OptionSpec> options = command.options;
  options.push_back({"help", "", "print this help"});
  return synopsis + "\n\n" + command.description + "\n\nOptions:\n" + formatOptions(options);
}

int run(const std::vector<std::string>& arguments) {
  const std::vector<Command> commands = commandTable();
  if (arguments.empty()) {
    std::cerr << mainHelp(commands);
    return kExitUsage;
  }
  const std::string& first = arguments.front();
  if (first == "--help" || first == "-h" || first == "help") {
    std::cout << mainHelp(commands);
    return kExitOk;
  }
  const std::string name = first == "--version" ? "version" : first;  // the version command's other spelling
  const auto command = std::find_if(commands.begin(), commands.end(), [&](const Command& c) { return c.name == name; });
  if (command == commands.end()) {
    throw UsageError("unknown command '" + first + "' (see 'symskel --help')");
  }
  const std::vector<std::string> rest(arguments.begin() + 1, arguments.end());
  const ParsedOptions options = parseOptions(rest, command->options, command->name);
  if (options.has("help")) {
    std::cout << commandHelp(*command);
    return kExitOk;
  }
  checkRequired(options, command->options, command->name);
  return command->run(options);
}

}  // namespace
}  // namespace symskel::cli

int main(int argc, char** argv) {
  using namespace symskel;
  io::reuseFreedMemory();
  io::removeTemporariesOnSignals();
  // A reader that closes the pipe (`symskel params | head -1`) makes writes fail with EPIPE, reported below, instead
  // of ending the process silently with SIGPIPE (exit 141) part way through whatever it was doing.
  std::signal(SIGPIPE, SIG_IGN);
  try {
    const std::vector<std::string> arguments(argv + 1, argv + argc);
    const int status = cli::run(arguments);
    std::cout.flush();
    if (!std::cout) {
      // The files the run wrote are complete (they are committed before any summary is printed).
      cli::printError("writing to standard output failed (the reader closed the pipe, or the disk is full)");
      return status == cli::kExitOk ? cli::kExitFailure : status;
    }
    return status;
  } catch (const cli::UsageError& error) {
    cli::printError(error.what());
    return cli::kExitUsage;
  } catch (const ParameterError& error) {
    cli::printError(error.what());
    return cli::kExitUsage;
  } catch (const InputError& error) {
    cli::printError(error.what());
    return cli::kExitInput;
  } catch (const std::bad_alloc&) {
    cli::printError(
        "out of memory (the limit of this process: ulimit -v, the cgroup's memory.max or "
        "SYMSKEL_MEMORY_LIMIT, or the machine's memory)");
    return cli::kExitFailure;
  } catch (const std::exception& error) {  // OutputError, other symskel::Error, anything from the libraries
    cli::printError(error.what());
    return cli::kExitFailure;
  } catch (...) {
    cli::printError("unexpected failure (unknown exception)");
    return cli::kExitFailure;
  }
}
