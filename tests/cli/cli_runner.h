// Runs the real `symskel` binary (SYMSKEL_CLI_PATH) in a scratch folder and captures its exit code and output.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace symskel::cli::test {

struct RunResult {
  int exitCode = -1;  ///< the process's exit code; -1 if it died from a signal (a crash)
  std::string out;    ///< stdout
  std::string err;    ///< stderr
};

/// A fresh folder under the system's temporary folder, removed with everything in it on destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return m_path; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

 private:
  std::filesystem::path m_path;
};

/// Runs `symskel ARGUMENTS...` with stdin from /dev/null; stdout and stderr go to files in `scratch`.
[[nodiscard]] RunResult runSymskel(const std::vector<std::string>& arguments, const ScratchDir& scratch);
/// runSymskel with the size of every file the process writes limited to `kibibytes` (ulimit -f, SIGXFSZ
/// ignored): a write beyond it fails as on a full disk. 0: no limit.
[[nodiscard]] RunResult runSymskelWithFileSizeLimit(const std::vector<std::string>& arguments,
                                                    const ScratchDir& scratch, int kibibytes);

/// runSymskel under shell commands `setup` run first (e.g. "ulimit -v 400000"), and ended by `timeout` after
/// `seconds` (0: never): a run that hangs then fails with exit code 124 instead of stopping the test suite.
[[nodiscard]] RunResult runSymskelIn(const std::string& setup, const std::vector<std::string>& arguments,
                                     const ScratchDir& scratch, int seconds = 0);

/// The lines of `text`, without the line breaks; a final empty line is dropped.
[[nodiscard]] std::vector<std::string> lines(const std::string& text);

[[nodiscard]] std::string readText(const std::filesystem::path& path);
void writeText(const std::filesystem::path& path, const std::string& text);

/// resources/samples/ of the checkout (the bundled humanoid).
[[nodiscard]] std::filesystem::path samplesDir();
/// ../shared/data (real shapes); may be missing outside the project's machines.
[[nodiscard]] std::filesystem::path sharedData();

/// The lines of stderr that are errors ("symskel: error: ..."), progress lines left out.
[[nodiscard]] std::vector<std::string> errorLines(const RunResult& run);

/// Expects exit code `code` and exactly one error line, which mentions `mention`.
void expectOneLineError(const RunResult& run, int code, const std::string& mention);

}  // namespace symskel::cli::test
