// Atomic output files and labelled clouds.
#pragma once

#include "symskel/core/regions.h"
#include "symskel/core/types.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace symskel::io {

/// Where an output named `path` goes. SymSkel writes regular files only: a symlink is followed to the file it
/// names (which is then replaced, the link kept), and the null device is written through (its data discarded);
/// anything else that exists (a character or block device, a FIFO, a socket) is refused. "-" names standard output
/// (a file named "-" is "./-").
struct OutputTarget {
  std::filesystem::path file;   ///< the file written: `path`, or the end of its chain of symlinks
  bool exists = false;          ///< `file` is an existing regular file (its mode and owner are kept)
  bool nullDevice = false;      ///< `path` is /dev/null or a link to it: written directly, nothing replaced
  bool standardOutput = false;  ///< `path` is "-": the process's standard output (OutputGroup writes it last)
  std::string problem;          ///< non-empty: why `path` cannot be written ("is a FIFO, expected a regular file")
};
[[nodiscard]] OutputTarget outputTarget(const std::filesystem::path& path);

/// Empty when this process may replace `target` (a regular file or a new one): its folder writable and an existing
/// file not read-only (a file the user made read-only is not replaced); otherwise why not, for a message. Checked
/// before any work is done, so that a run does not fail only at its end.
[[nodiscard]] std::string writeAccessProblem(const OutputTarget& target);

class OutputGroup;

/// Writes `path` atomically: `write` fills a temporary file in the folder of the target (outputTarget), which is
/// renamed over the target only when everything was written and flushed; an existing target keeps its
/// permission bits (and owner, where allowed). Throws OutputError (and leaves any existing `path` untouched,
/// no temporary file behind) on failure, if `path` is not a regular file (outputTarget's problem) or if it is
/// one of `protectedInputs` (same file). Running out of memory while writing is an OutputError saying so.
/// With a `group`, the file is only staged in it and replaced when the group commits (OutputGroup).
void writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write,
                         const std::vector<std::filesystem::path>& protectedInputs = {}, OutputGroup* group = nullptr);

/// The outputs of one run, replaced together. stage() writes each to a temporary file next to its target (checked,
/// flushed and synced as writeFileAtomically does) and replaces nothing; commit() then takes a lock on the
/// targets' folders, so that two runs writing the same outputs commit one after the other, and renames the
/// temporaries in the order staged — stage the main result (the result JSON, which names the other files) last.
/// If a rename fails part way, the files already replaced get their previous contents back. Temporaries not
/// committed are removed by the destructor and, after removeTemporariesOnSignals(), for SIGTERM, SIGHUP and SIGINT
/// arriving while they exist (and the signal's action is the default), by a handler that then lets the signal
/// end the process as it would have; those left by a process killed outright are removed by a later write next
/// to them. An output named "-" (at most one) is held in memory and written to standard output once every file is
/// replaced.
class OutputGroup {
 public:
  OutputGroup() = default;
  ~OutputGroup();
  OutputGroup(const OutputGroup&) = delete;
  OutputGroup& operator=(const OutputGroup&) = delete;

  /// Writes the future contents of `path` (see writeFileAtomically for the checks and errors).
  void stage(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write,
             const std::vector<std::filesystem::path>& protectedInputs = {});
  /// Replaces every staged target. Throws OutputError (the targets as they were) on failure.
  void commit();

 private:
  struct Staged {
    std::filesystem::path path;       ///< as the user named it, for messages
    std::filesystem::path file;       ///< the regular file replaced (a symlink's target); empty: the null device
    std::filesystem::path temporary;  ///< the new contents
    int slot = -1;                    ///< in the signal handler's list (-1: not listed)
  };
  void commitFiles();
  void discard(Staged& staged) noexcept;
  std::vector<Staged> m_staged;
  std::optional<std::string> m_standardOutput;  ///< the contents of the output "-", if one was staged
};

/// Process set-up for a command-line program (call once at start): from then on, while an OutputGroup holds
/// temporaries, SIGTERM, SIGHUP and SIGINT whose action is the default remove them before the signal ends the
/// process, and a signal during a commit's renames waits for them. Without it (the studio, library users) signals
/// keep their actions; temporaries a killed process leaves are removed by a later write beside them.
void removeTemporariesOnSignals();

/// A fresh random id for the files of one run (16 hex digits), e.g. to tie a labelled PLY to its result JSON.
[[nodiscard]] std::string newRunId();

/// Keeps what `path` holds while a group of outputs is written, so that a failure of a later one can put it back
/// (all outputs of a run or none, and a file the user had is never lost): a hard link next to the file (a copy
/// where links fail), removed by the destructor. Without an existing `path` restore() removes what was written.
/// A symlink `path` is followed (the file it names is kept); for the null device it does nothing.
class PreviousFile {
 public:
  explicit PreviousFile(std::filesystem::path path);
  ~PreviousFile();
  PreviousFile(const PreviousFile&) = delete;
  PreviousFile& operator=(const PreviousFile&) = delete;
  /// Puts the previous contents back (or removes `path` if it did not exist). Never throws.
  void restore() noexcept;

 private:
  std::filesystem::path m_path;
  std::filesystem::path m_kept;  ///< empty: `path` did not exist
  bool m_active = true;          ///< false: `path` is not a file (the null device, or unusable)
};

/// Per-point attributes for a labelled PLY; each vector is empty or one entry per point.
struct PointAttributes {
  std::vector<int> label;                           ///< cluster label (-1 none)
  std::vector<int> region;                          ///< region id (-1 none)
  std::vector<int> partner;                         ///< input index of the symmetric counterpart (-1 none)
  std::vector<std::uint8_t> synthesized;            ///< 1 for points made by completion (later issue)
  std::vector<std::array<std::uint8_t, 3>> colors;  ///< overrides the cloud's colours when given
  std::string comment;  ///< an extra PLY comment line (e.g. "symskel run ID", which ties it to its result JSON)
};

/// Binary little-endian PLY with x y z [nx ny nz] [red green blue] and the given int properties.
void writePointCloudPly(const std::filesystem::path& path, const core::PointCloud& cloud,
                        const PointAttributes& attributes = {},
                        const std::vector<std::filesystem::path>& protectedInputs = {}, OutputGroup* group = nullptr);

/// A distinct, stable colour for label `label` (≥ 0); grey for -1.
[[nodiscard]] std::array<std::uint8_t, 3> labelColor(int label);

/// The colour of a region (core/regions.h) as the studio and the labelled PLY show it: one hue per orbit
/// (labelColor of its cluster), the two regions of a pair a darker and a lighter shade of it (the lower id
/// darker), a self-symmetric region the hue itself; grey for -1 or an id out of range.
[[nodiscard]] std::array<std::uint8_t, 3> regionColor(const std::vector<core::Region>& regions, int region);

}  // namespace symskel::io
