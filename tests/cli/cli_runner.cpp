#include "cli_runner.h"

#include <sys/wait.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace symskel::cli::test {
namespace {

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

ScratchDir::ScratchDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "symskel-cli-test-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a folder like " + pattern);
  m_path = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code error;
  std::filesystem::remove_all(m_path, error);
}

RunResult runSymskel(const std::vector<std::string>& arguments, const ScratchDir& scratch) {
  return runSymskelWithFileSizeLimit(arguments, scratch, 0);
}

RunResult runSymskelWithFileSizeLimit(const std::vector<std::string>& arguments, const ScratchDir& scratch,
                                      int kibibytes) {
  // SIGXFSZ ignored (an ignored signal stays ignored across exec): the write fails with EFBIG, as on a full disk.
  return runSymskelIn(kibibytes > 0 ? "trap '' XFSZ; ulimit -f " + std::to_string(kibibytes) : std::string(), arguments,
                      scratch);
}

RunResult runSymskelIn(const std::string& setup, const std::vector<std::string>& arguments, const ScratchDir& scratch,
                       int seconds) {
  const std::filesystem::path outFile = scratch / ".stdout";
  const std::filesystem::path errFile = scratch / ".stderr";
  std::string command = setup.empty() ? std::string() : setup + "; ";
  command += "exec ";
  if (seconds > 0) command += "timeout -k 5 " + std::to_string(seconds) + " ";
  command += shellQuote(SYMSKEL_CLI_PATH);
  for (const std::string& argument : arguments) command += " " + shellQuote(argument);
  command += " </dev/null >" + shellQuote(outFile.string()) + " 2>" + shellQuote(errFile.string());
  const int status = std::system(command.c_str());
  RunResult result;
  result.exitCode = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readText(outFile);
  result.err = readText(errFile);
  std::filesystem::remove(outFile);
  std::filesystem::remove(errFile);
  return result;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::filesystem::path samplesDir() { return SYMSKEL_SAMPLES_DIR; }

std::filesystem::path sharedData() { return SYMSKEL_SHARED_DATA; }

std::vector<std::string> errorLines(const RunResult& run) {
  std::vector<std::string> result;
  for (const std::string& line : lines(run.err)) {
    if (line.rfind("symskel: error: ", 0) == 0) result.push_back(line);
  }
  return result;
}

void expectOneLineError(const RunResult& run, int code, const std::string& mention) {
  EXPECT_EQ(run.exitCode, code) << run.err;
  const std::vector<std::string> errors = errorLines(run);
  ASSERT_EQ(errors.size(), 1U) << run.err;
  EXPECT_THAT(errors.front(), ::testing::HasSubstr(mention));
}

}  // namespace symskel::cli::test
