#include "command_support.h"

#include "console.h"
#include "progress_line.h"

#include "symskel/core/error.h"
#include "symskel/io/memory_limit.h"
#include "symskel/io/output.h"
#include "symskel/io/result_io.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <new>
#include <sstream>
#include <system_error>

namespace symskel::cli {

namespace fs = std::filesystem;

void checkOutputPath(const std::string& output, const std::vector<fs::path>& inputs, const std::string& option) {
  if (output == "-") return;  // standard output (io::OutputGroup)
  for (const fs::path& input : inputs) {
    std::error_code error;
    if (fs::equivalent(output, input, error)) {
      throw OutputError("refusing to overwrite the input " + input.string() + " (--" + option + " " + output + ")");
    }
  }
  std::error_code error;
  if (fs::is_directory(output, error)) {
    throw UsageError("--" + option + " " + output + ": expected a file, found a folder");
  }
  const io::OutputTarget target = io::outputTarget(output);
  if (!target.problem.empty()) throw UsageError("--" + option + " " + output + ": " + target.problem);
  if (target.nullDevice) return;
  const fs::path folder = target.file.parent_path();
  if (!folder.empty() && !fs::is_directory(folder, error)) {
    throw OutputError("cannot write " + output + ": the folder " + folder.string() + " does not exist");
  }
  if (const std::string problem = io::writeAccessProblem(target); !problem.empty())
    throw OutputError("cannot write " + output + ": " + problem);
}

namespace {

/// Passes what is written on to `target` a line at a time, through terminalSafe: a summary names files, and a
/// file name's control bytes must not reach the terminal.
class TerminalSafeBuffer final : public std::streambuf {
 public:
  explicit TerminalSafeBuffer(std::ostream& target) : m_target(target) {}
  TerminalSafeBuffer(const TerminalSafeBuffer&) = delete;
  TerminalSafeBuffer& operator=(const TerminalSafeBuffer&) = delete;
  ~TerminalSafeBuffer() override { flushLine(); }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    m_line += traits_type::to_char_type(c);
    if (m_line.back() == '\n') flushLine();
    return c;
  }
  int sync() override {
    flushLine();
    m_target.flush();
    return 0;
  }

 private:
  void flushLine() {
    if (m_line.empty()) return;
    m_target << terminalSafe(m_line);
    m_line.clear();
  }

  std::ostream& m_target;
  std::string m_line;
};

}  // namespace

std::ostream& summaryStream(const std::vector<std::optional<std::string>>& outputs) {
  const bool toStandardOutput =
      std::any_of(outputs.begin(), outputs.end(), [](const std::optional<std::string>& o) { return o == "-"; });
  static TerminalSafeBuffer toOutput(std::cout);
  static TerminalSafeBuffer toError(std::cerr);
  static std::ostream safeOutput(&toOutput);
  static std::ostream safeError(&toError);
  return toStandardOutput ? safeError : safeOutput;
}

bool sameFile(const std::string& a, const std::string& b) {
  // Normalised after resolving the links of the part that exists: "s.ply", "./s.ply", "/abs/s.ply" and a link to
  // it are one file (weakly_canonical alone keeps the "." of a path whose file does not exist yet).
  std::error_code error;
  const fs::path canonicalA = fs::weakly_canonical(fs::absolute(a), error).lexically_normal();
  if (error) return fs::absolute(a).lexically_normal() == fs::absolute(b).lexically_normal();
  const fs::path canonicalB = fs::weakly_canonical(fs::absolute(b), error).lexically_normal();
  if (error) return fs::absolute(a).lexically_normal() == fs::absolute(b).lexically_normal();
  return canonicalA == canonicalB;
}

core::Params resolveParams(const ParsedOptions& options) {
  core::Params params = core::presetParams(options.valueOr("preset", "default"));
  if (const auto file = options.optionalValue("params")) params = io::readParamsJson(*file, params);
  for (const std::string& assignment : options.values("set")) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw UsageError("--set expects NAME=VALUE (e.g. --set similarity.threshold=0.05), got '" + assignment + "'");
    }
    core::setParameter(params, assignment.substr(0, equals), assignment.substr(equals + 1));
  }
  return params;
}

io::MeshMode parseMeshMode(const std::string& text) {
  if (text == "vertices") return io::MeshMode::Vertices;
  if (text == "sample") return io::MeshMode::Sample;
  throw UsageError("--mesh-mode expects 'vertices' or 'sample', got '" + text + "'");
}

core::SkeletonChoice extractWithProgress(const core::PointCloud& cloud, const std::string& cloudPath,
                                         const core::Params& params, bool quiet,
                                         const std::vector<std::array<int, 3>>* triangles) {
  ProgressLine progress(std::cerr, !quiet, stderrIsTerminal());
  try {
    core::SkeletonChoice choice = core::chooseSkeleton(cloud, params, &progress, io::availableMemory(), triangles);
    if (progress.release()) choice.status = core::Status::Cancelled;  // Ctrl-C after the last check: still honoured
    return choice;
  } catch (const InputError& error) {
    progress.finish();
    throw InputError(cloudPath + ": " + error.what());
  } catch (const std::bad_alloc&) {
    progress.finish();
    throw Error(cloudPath + ": out of memory in the skeleton extraction of its " + std::to_string(cloud.size()) +
                " points (the limit of this process: ulimit -v, the cgroup's memory.max or SYMSKEL_MEMORY_LIMIT, "
                "or the machine's memory; skeleton.max_points lowers the points the extraction takes)");
  }
}

std::string describeChoice(const core::SkeletonChoice& choice) {
  if (choice.candidates.size() < 2) return {};
  const bool byConfidence = choice.rule == core::SkeletonChoiceRule::Confidence;
  std::ostringstream line;
  line << choice.candidates.size() << " candidates (";
  const auto contractions = static_cast<std::size_t>(
      std::count_if(choice.candidates.begin(), choice.candidates.end(),
                    [](const core::SkeletonCandidate& c) { return c.method == "contraction"; }));
  if (contractions > 0) {
    line << "contraction seeds " << choice.candidates.front().seed << "-" << choice.candidates[contractions - 1].seed;
  }
  if (contractions < choice.candidates.size()) line << (contractions > 0 ? ", " : "") << "level sets";
  line << "), " << (byConfidence ? "confidence" : "agreement");
  line << std::fixed << std::setprecision(2);
  for (const core::SkeletonCandidate& candidate : choice.candidates) {
    if (candidate.error.empty()) {
      line << ' ' << (byConfidence ? candidate.confidence : candidate.agreement);
    } else {
      line << " failed";
    }
  }
  const core::SkeletonCandidate& kept = choice.candidates[static_cast<std::size_t>(choice.chosen)];
  line << "; kept " << (kept.method == "contraction" ? "seed " + std::to_string(kept.seed) : kept.method) << " ("
       << kept.nodes << " nodes, " << kept.terminals << " terminals, " << kept.junctions << " junctions)";
  if (!kept.error.empty()) {
    line << "; no candidate could be detected with";
  } else if (!byConfidence && choice.candidatesDisagree()) {
    line << "; no two detections agree well (best " << kept.agreement
         << "): the extracted skeleton is likely wrong, give one with --skeleton";
  }
  return line.str();
}

std::filesystem::path bundledSamples() {
  namespace fs = std::filesystem;
  const fs::path checkout = "resources/samples";
  std::error_code error;
  if (fs::is_regular_file(checkout / "elephant.obj", error)) return checkout;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (error) return checkout;
  return executable.parent_path().parent_path() / "share" / "symskel" / "samples";
}

}  // namespace symskel::cli
