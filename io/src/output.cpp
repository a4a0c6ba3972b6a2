#include "symskel/io/output.h"

#include "symskel/core/error.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <new>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <system_error>

namespace symskel::io {

namespace {

namespace fs = std::filesystem;

static_assert(std::endian::native == std::endian::little,
              "writePointCloudPly writes binary_little_endian by copying the host's bytes");

[[noreturn]] void failOutput(const fs::path& path, const std::string& what) {
  throw OutputError(path.string() + ": " + what);
}

/// True if `a` and `b` name the same file: the same inode when both exist, else the same normalised path.
bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  // weakly_canonical keeps the "." of a path whose file does not exist yet: normalised after it.
  const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec).lexically_normal();
  if (ec) return a.lexically_normal() == b.lexically_normal();
  const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec).lexically_normal();
  if (ec) return a.lexically_normal() == b.lexically_normal();
  return ca == cb;
}

// ---- Temporaries and signals ---------------------------------------------------------------------------
// A signal handler can reach only globals: the paths of this process's temporary files live in a fixed table
// it reads (a slot's text is written before its flag is set, and the flag cleared before the slot is reused).

constexpr int kSignalSlots = 32;
char g_temporaryPath[kSignalSlots][PATH_MAX];
volatile std::sig_atomic_t g_temporaryListed[kSignalSlots];
std::mutex g_slotMutex;  // slots are taken and given back by whichever thread writes

// Set while a commit renames: a signal then waits for the commit to end (another thread may take it, so blocking
// it in the committing thread is not enough), which re-raises it.
volatile std::sig_atomic_t g_committing = 0;
volatile std::sig_atomic_t g_deferredSignal = 0;

extern "C" void removeTemporariesAndResignal(int signal) {
  if (g_committing) {
    g_deferredSignal = signal;
    return;
  }
  for (int i = 0; i < kSignalSlots; ++i) {
    if (g_temporaryListed[i]) ::unlink(g_temporaryPath[i]);
  }
  ::raise(signal);  // SA_RESETHAND made the action the default again: the process ends as it would have
}

constexpr std::array<int, 3> kCleanupSignals = {SIGTERM, SIGHUP, SIGINT};
bool g_handleSignals = false;  // removeTemporariesOnSignals(): set once at start, before any thread

/// Installs the handler for each cleanup signal whose action is the default (a program's own handler, such as
/// the CLI's SIGINT cancellation while it computes, is left alone).
void installCleanupHandler() {
  if (!g_handleSignals) return;
  for (const int signal : kCleanupSignals) {
    struct sigaction current {};
    if (::sigaction(signal, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
    struct sigaction action {};
    action.sa_handler = removeTemporariesAndResignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    ::sigaction(signal, &action, nullptr);
  }
}

/// Lists `file` for the signal handler; -1 when the table is full or the path too long (it is then only
/// removed on the ordinary paths).
int listTemporary(const fs::path& file) {
  const std::string text = file.string();
  if (text.size() + 1 > PATH_MAX) return -1;
  const std::lock_guard lock(g_slotMutex);
  for (int i = 0; i < kSignalSlots; ++i) {
    if (g_temporaryListed[i]) continue;
    std::memcpy(g_temporaryPath[i], text.c_str(), text.size() + 1);
    g_temporaryListed[i] = 1;
    installCleanupHandler();
    return i;
  }
  return -1;
}

void unlistTemporary(int slot) {
  if (slot < 0) return;
  const std::lock_guard lock(g_slotMutex);
  g_temporaryListed[slot] = 0;
}

/// The prefix of the temporaries of `path`: ".NAME.tmp-" (hidden; built in place, as GCC 12 warns falsely on
/// "." + std::string).
std::string temporaryPrefix(const fs::path& path) {
  std::string name = path.filename().string();
  // A name near NAME_MAX (255 bytes) leaves no room for ".tmp-PID-N": the temporary takes its first 200 bytes
  // (not cutting a UTF-8 sequence).
  constexpr std::size_t kKeep = 200;
  if (name.size() > kKeep) {
    std::size_t cut = kKeep;
    while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
    name.resize(cut);
  }
  name.insert(0, 1, '.');
  name += ".tmp-";
  return name;
}

/// Removes the temporaries of `path` left by processes that no longer run (killed outright, SIGKILL or a power
/// cut): ".NAME.tmp-PID-N" whose PID is gone and which nobody wrote for a minute.
void removeStaleTemporaries(const fs::path& path) {
  const std::string prefix = temporaryPrefix(path);
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  fs::directory_iterator entries(folder, ec);
  if (ec) return;
  const auto now = fs::file_time_type::clock::now();
  for (const fs::directory_entry& entry : entries) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with(prefix)) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || dash > 9 ||
        !std::all_of(rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(dash),
                     [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    const fs::file_status status = entry.symlink_status(ec);
    if (ec || !fs::is_regular_file(status)) continue;
    const auto written = entry.last_write_time(ec);
    if (ec || now - written < std::chrono::minutes(1)) continue;
    fs::remove(entry.path(), ec);
  }
}

/// Creates a new, empty file ".NAME.tmp-PID-N" next to `path` whose name no other file has (O_EXCL) and returns
/// its path. With `slot`, the name is listed for the signal handler before the file exists (a signal between the
/// two must not leave it behind) and `*slot` is its entry.
fs::path createTemporaryNextTo(const fs::path& path, int* slot = nullptr) {
  std::random_device entropy;
  std::mt19937_64 random((static_cast<std::uint64_t>(entropy()) << 32) ^ entropy() ^
                         static_cast<std::uint64_t>(getpid()));
  for (int attempt = 0; attempt < 16; ++attempt) {
    const std::string name =
        temporaryPrefix(path) + std::to_string(::getpid()) + "-" + std::to_string(random() % 1000000000);
    const fs::path candidate = path.parent_path() / name;
    if (slot != nullptr) *slot = listTemporary(candidate);
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return candidate;
    }
    const int error = errno;
    if (slot != nullptr) {
      unlistTemporary(*slot);
      *slot = -1;
    }
    if (error != EEXIST) failOutput(path, std::string("cannot create a temporary file here: ") + std::strerror(error));
  }
  failOutput(path, "cannot create a temporary file here: every name tried exists");
}

/// Marks a commit for the signal handler; on destruction, a signal that arrived meanwhile takes effect (its action
/// is the default again: SA_RESETHAND), now that the outputs are all replaced or all put back.
class CommitInProgress {
 public:
  CommitInProgress() { g_committing = 1; }
  ~CommitInProgress() {
    g_committing = 0;
    if (const int signal = g_deferredSignal; signal != 0) {
      g_deferredSignal = 0;
      ::raise(signal);
    }
  }
  CommitInProgress(const CommitInProgress&) = delete;
  CommitInProgress& operator=(const CommitInProgress&) = delete;
};

/// Blocks the cleanup signals for its lifetime: a commit is not cut between two renames (a signal that arrives
/// meanwhile takes effect after it).
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (const int signal : kCleanupSignals) sigaddset(&set, signal);
    ::pthread_sigmask(SIG_BLOCK, &set, &m_previous);
  }
  ~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &m_previous, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t m_previous{};
};

/// An exclusive lock on each folder (flock on the folder itself: nothing is created), taken in a fixed order so
/// that two runs cannot wait for each other; released by the destructor or when the process ends.
class FolderLocks {
 public:
  explicit FolderLocks(const std::set<fs::path>& folders) {
    for (const fs::path& folder : folders) {  // std::set: sorted, the fixed order
      const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (fd < 0) continue;  // a folder that cannot be opened cannot be locked; the renames still report
      while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
      }
      m_fds.push_back(fd);
    }
  }
  ~FolderLocks() {
    for (const int fd : m_fds) ::close(fd);
  }
  FolderLocks(const FolderLocks&) = delete;
  FolderLocks& operator=(const FolderLocks&) = delete;

 private:
  std::vector<int> m_fds;
};

/// Writes the page cache of `file` to disk (a crash after the rename must not leave an empty file).
void syncToDisk(const fs::path& file, const fs::path& target) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) failOutput(target, std::string("cannot reopen the temporary file: ") + std::strerror(errno));
  const int result = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  if (result != 0) failOutput(target, std::string("cannot flush to disk: ") + std::strerror(error));
}

/// What a non-regular file is, for a message.
std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder";
  if (S_ISCHR(mode)) return "is a character device";
  if (S_ISBLK(mode)) return "is a block device";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "is a socket";
  return "is not a regular file";
}

/// The end of the chain of symlinks starting at `path`, which does not exist (a dangling link, or `path` itself).
/// Sets `problem` for a loop or a chain longer than the system follows.
fs::path danglingTarget(const fs::path& path, std::string& problem) {
  fs::path at = path;
  for (int hop = 0; hop < 40; ++hop) {
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(at, ec);
    if (!fs::is_symlink(status)) return at;
    const fs::path next = fs::read_symlink(at, ec);
    if (ec) {
      problem = "cannot read the symbolic link " + at.string() + ": " + ec.message();
      return path;
    }
    at = next.is_absolute() ? next : at.parent_path() / next;
  }
  problem = "too many levels of symbolic links";
  return path;
}

template <class T>
void append(std::string& buffer, T value) {
  const auto* bytes = reinterpret_cast<const char*>(&value);
  buffer.append(bytes, sizeof(T));
}

}  // namespace

OutputTarget outputTarget(const fs::path& path) {
  OutputTarget target;
  target.file = path;
  if (path.empty()) {
    target.problem = "expected a file name, found an empty one";
    return target;
  }
  if (path == "-") {
    target.standardOutput = true;
    return target;
  }
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {
    if (S_ISREG(info.st_mode)) {
      std::error_code ec;
      const fs::path resolved = fs::canonical(path, ec);  // the file a chain of links ends at
      if (!ec) target.file = resolved;
      target.exists = true;
    } else if (S_ISCHR(info.st_mode) && info.st_rdev == makedev(1, 3)) {
      target.nullDevice = true;
    } else {
      target.problem = kindOf(info.st_mode) + ", expected a regular file (SymSkel replaces only regular files)";
    }
    return target;
  }
  const int error = errno;
  if (error != ENOENT) {
    target.problem = error == ELOOP ? std::string("too many levels of symbolic links") : std::strerror(error);
    return target;
  }
  // A link to a missing file is refused, not followed: creating its target would put a file wherever a link
  // planted beside the output points (as root: anywhere).
  const fs::path end = danglingTarget(path, target.problem);
  if (target.problem.empty() && end != path) {
    target.problem = "is a symbolic link to " + end.string() +
                     ", which does not exist (SymSkel creates no file through a link: remove the link, or name "
                     "its target)";
  }
  return target;
}

namespace {

/// The file's attributes say it may not be replaced: immutable or append-only (statx, which needs no permission
/// on the file itself).
bool fileAttributesForbidReplacing(const fs::path& file) {
#if defined(__linux__) && defined(STATX_ATTR_IMMUTABLE)
  struct statx info {};
  if (::statx(AT_FDCWD, file.c_str(), 0, STATX_BASIC_STATS, &info) != 0) return false;
  const auto forbidding = static_cast<std::uint64_t>(STATX_ATTR_IMMUTABLE | STATX_ATTR_APPEND);
  return (info.stx_attributes_mask & forbidding) != 0 && (info.stx_attributes & forbidding) != 0;
#else
  (void)file;
  return false;
#endif
}

}  // namespace

std::string writeAccessProblem(const OutputTarget& target) {
  if (!target.problem.empty() || target.nullDevice || target.standardOutput) return {};
  const fs::path folder = target.file.parent_path().empty() ? fs::path(".") : target.file.parent_path();
  if (target.exists && ::access(target.file.c_str(), W_OK) != 0 && errno == EACCES)
    return "the file is read-only (its permissions forbid writing; SymSkel does not replace it)";
  if (::access(folder.c_str(), W_OK | X_OK) != 0 && (errno == EACCES || errno == EROFS))
    return "the folder " + folder.string() + " is not writable (" + std::strerror(errno) + ")";
  if (target.exists && ::access(target.file.c_str(), W_OK) != 0 && errno == EROFS)
    return "the file is on a read-only file system";
  // Immutable and append-only files (chattr +i, +a) pass access() even for root; replacing one fails.
  if (target.exists && fileAttributesForbidReplacing(target.file)) {
    return "the file is immutable or append-only (chattr +i or +a; SymSkel does not replace it)";
  }
  // A folder can pass access() and still refuse new files (/proc, /sys, some network shares): the temporary the
  // write needs is tried here, so that such a target fails before the work, not after it.
  const fs::path named = target.file.parent_path().empty() ? folder / target.file.filename() : target.file;
  const fs::path probe = folder / (temporaryPrefix(named) + std::to_string(::getpid()) + "-probe");
  const int slot = listTemporary(probe);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  const int error = errno;
  if (fd >= 0) {
    ::close(fd);
    ::unlink(probe.c_str());
  }
  unlistTemporary(slot);
  if (fd < 0 && error != EEXIST) {
    return "no file can be created in the folder " + folder.string() + " (" + std::strerror(error) + ")";
  }
  return {};
}

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write,
                         const std::vector<fs::path>& protectedInputs, OutputGroup* group) {
  if (group != nullptr) {
    group->stage(path, write, protectedInputs);
    return;
  }
  OutputGroup single;
  single.stage(path, write, protectedInputs);
  single.commit();
}

OutputGroup::~OutputGroup() {
  for (Staged& staged : m_staged) discard(staged);
}

void OutputGroup::discard(Staged& staged) noexcept {
  std::error_code ec;
  if (!staged.temporary.empty()) fs::remove(staged.temporary, ec);
  unlistTemporary(staged.slot);
  staged.temporary.clear();
  staged.slot = -1;
}

void OutputGroup::stage(const fs::path& path, const std::function<void(std::ostream&)>& write,
                        const std::vector<fs::path>& protectedInputs) {
  for (const fs::path& input : protectedInputs) {
    if (sameFile(path, input)) failOutput(path, "refusing to overwrite an input file (" + input.string() + ")");
  }
  const OutputTarget target = outputTarget(path);
  if (!target.problem.empty()) failOutput(path, target.problem);
  std::error_code ec;
  if (target.standardOutput) {  // kept until the files are replaced: a failing run prints nothing
    if (m_standardOutput) failOutput(path, "standard output is already another output of this run");
    try {
      std::ostringstream out;
      write(out);
      m_standardOutput = std::move(out).str();
    } catch (const std::bad_alloc&) {
      failOutput(path, "out of memory while writing (nothing was written)");
    }
    return;
  }
  if (target.nullDevice) {  // nothing to replace: written through, so that a failing writer still reports
    try {
      std::ofstream out(path, std::ios::binary);
      if (!out) failOutput(path, std::string("cannot open for writing: ") + std::strerror(errno));
      write(out);
    } catch (const std::bad_alloc&) {
      failOutput(path, "out of memory while writing");
    }
    return;
  }
  const fs::path& file = target.file;
  if (fs::is_directory(file, ec)) failOutput(path, "is a folder, expected a file name");
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  if (!fs::is_directory(folder, ec)) failOutput(path, "the folder " + folder.string() + " does not exist");
  if (const std::string problem = writeAccessProblem(target); !problem.empty()) failOutput(path, problem);
  for (const Staged& other : m_staged) {
    if (sameFile(other.file, file)) {
      failOutput(path, "is also another output of this run (" + other.path.string() + ")");
    }
  }
  struct stat existing {};
  const bool keepMode = target.exists && ::stat(file.c_str(), &existing) == 0;

  const fs::path named = file.parent_path().empty() ? folder / file.filename() : file;
  removeStaleTemporaries(named);
  Staged staged{path, named, {}, -1};
  staged.temporary = createTemporaryNextTo(named, &staged.slot);
  const fs::path& temporary = staged.temporary;
  try {
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out) failOutput(path, "cannot open the temporary file " + temporary.string() + " for writing");
      write(out);
      out.flush();
      if (!out) failOutput(path, "writing failed (disk full?)");
      out.close();
      if (out.fail()) failOutput(path, "closing the file failed (disk full?)");
    }
    if (keepMode) {
      // The replacement gets the mode of the file it replaces (a 0600 result stays private), and its owner
      // where this process may give it (root; others keep their own, as any editor saving a file does).
      if (::chown(temporary.c_str(), existing.st_uid, existing.st_gid) != 0) {
        // not permitted: the new file is this user's, which is what writing it means
      }
      if (::chmod(temporary.c_str(), existing.st_mode & 07777) != 0) {
        failOutput(path,
                   std::string("cannot give the new file the existing one's permissions: ") + std::strerror(errno));
      }
    }
    syncToDisk(temporary, path);
    m_staged.push_back(staged);
  } catch (const OutputError&) {
    discard(staged);
    throw;
  } catch (const std::bad_alloc&) {
    discard(staged);
    failOutput(path, "out of memory while writing (nothing was written)");
  } catch (const std::exception& e) {
    discard(staged);
    failOutput(path, std::string("writing failed: ") + e.what());
  } catch (...) {
    discard(staged);
    throw;
  }
}

void OutputGroup::commit() {
  const bool withFiles = !m_staged.empty();
  commitFiles();
  if (!m_standardOutput) return;
  const std::string text = std::move(*m_standardOutput);
  m_standardOutput.reset();
  std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
  std::cout.flush();
  if (!std::cout) {
    failOutput("-", std::string("writing to standard output failed (the reader closed the pipe, or the disk is full)") +
                        (withFiles ? "; the files of this run were written" : ""));
  }
}

void OutputGroup::commitFiles() {
  if (m_staged.empty()) return;
  const CommitInProgress committing;
  const SignalsHeld held;
  std::set<fs::path> folders;
  for (const Staged& staged : m_staged) {
    std::error_code ec;
    const fs::path folder = fs::weakly_canonical(staged.file.parent_path(), ec);
    folders.insert(ec ? staged.file.parent_path() : folder);
  }
  const FolderLocks locks(folders);

  // With several files, each existing target is kept (a hard link) until all are replaced, to put back.
  std::vector<fs::path> kept(m_staged.size());
  const auto dropKept = [&] {
    std::error_code ec;
    for (const fs::path& k : kept) {
      if (!k.empty()) fs::remove(k, ec);
    }
  };
  std::vector<int> keptSlots(m_staged.size(), -1);
  if (m_staged.size() > 1) {
    for (std::size_t i = 0; i < m_staged.size(); ++i) {
      std::error_code ec;
      if (!fs::exists(m_staged[i].file, ec)) continue;
      kept[i] = createTemporaryNextTo(m_staged[i].file);
      fs::remove(kept[i], ec);
      fs::create_hard_link(m_staged[i].file, kept[i], ec);
      if (ec) fs::copy_file(m_staged[i].file, kept[i], fs::copy_options::overwrite_existing, ec);
      if (ec) {
        kept[i].clear();
        dropKept();
        failOutput(m_staged[i].path, "cannot keep the existing file while writing: " + ec.message());
      }
    }
  }
  for (std::size_t i = 0; i < m_staged.size(); ++i) {
    std::error_code ec;
    fs::rename(m_staged[i].temporary, m_staged[i].file, ec);
    if (!ec) {
      unlistTemporary(m_staged[i].slot);
      m_staged[i].slot = -1;
      m_staged[i].temporary.clear();
      continue;
    }
    for (std::size_t j = 0; j < i; ++j) {  // put back what this commit replaced
      std::error_code ignored;
      if (kept[j].empty()) {
        fs::remove(m_staged[j].file, ignored);
      } else {
        fs::rename(kept[j], m_staged[j].file, ignored);
        if (!ignored) kept[j].clear();
      }
    }
    dropKept();
    const std::string what = ec.message();
    const fs::path path = m_staged[i].path;
    for (Staged& staged : m_staged) discard(staged);
    m_staged.clear();
    failOutput(path,
               "cannot replace the file: " + what + (i > 0 ? " (the outputs written before it were put back)" : ""));
  }
  dropKept();
  m_staged.clear();
}

void removeTemporariesOnSignals() { g_handleSignals = true; }

std::string newRunId() {
  std::random_device entropy;
  const std::uint64_t id = (static_cast<std::uint64_t>(entropy()) << 32) ^ entropy();
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(id));
  return text;
}

PreviousFile::PreviousFile(fs::path path) : m_path(std::move(path)) {
  const OutputTarget target = outputTarget(m_path);
  if (!target.problem.empty() || target.nullDevice || target.standardOutput) {
    m_active = false;  // nothing of the user's to keep; writing it fails (or discards) on its own
    return;
  }
  m_path = target.file;
  std::error_code ec;
  if (!target.exists) return;
  const fs::path folder = m_path.parent_path().empty() ? fs::path(".") : m_path.parent_path();
  m_kept = createTemporaryNextTo(folder / m_path.filename());
  fs::remove(m_kept, ec);
  fs::create_hard_link(m_path, m_kept, ec);
  if (ec) fs::copy_file(m_path, m_kept, fs::copy_options::overwrite_existing, ec);
  if (ec) {
    fs::remove(m_kept, ec);
    failOutput(m_path, "cannot keep the existing file while writing: " + ec.message());
  }
}

PreviousFile::~PreviousFile() {
  std::error_code ec;
  if (!m_kept.empty()) fs::remove(m_kept, ec);
}

void PreviousFile::restore() noexcept {
  std::error_code ec;
  if (!m_active) return;
  if (m_kept.empty()) {
    fs::remove(m_path, ec);
    return;
  }
  fs::rename(m_kept, m_path, ec);
  if (!ec) m_kept.clear();
}

void writePointCloudPly(const fs::path& path, const core::PointCloud& cloud, const PointAttributes& attributes,
                        const std::vector<fs::path>& protectedInputs, OutputGroup* group) {
  const std::size_t n = cloud.size();
  const auto check = [&](std::size_t size, const char* name) {
    if (size != 0 && size != n) {
      failOutput(path, std::string("cannot write: ") + name + " has " + std::to_string(size) + " entries for " +
                           std::to_string(n) + " points");
    }
    return size != 0;
  };
  const bool normals = check(cloud.normals.size(), "normals");
  const auto& colors = attributes.colors.empty() ? cloud.colors : attributes.colors;
  const bool hasColors = check(colors.size(), "colours");
  const bool label = check(attributes.label.size(), "label");
  const bool region = check(attributes.region.size(), "region");
  const bool partner = check(attributes.partner.size(), "partner");
  const bool synthesized = check(attributes.synthesized.size(), "synthesized");

  writeFileAtomically(
      path,
      [&](std::ostream& out) {
        out << "ply\nformat binary_little_endian 1.0\ncomment written by SymSkel\n";
        if (!attributes.comment.empty()) out << "comment " << attributes.comment << '\n';
        out << "element vertex " << n << "\n"
            << "property float x\nproperty float y\nproperty float z\n";
        if (normals) out << "property float nx\nproperty float ny\nproperty float nz\n";
        if (hasColors) out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
        if (label) out << "property int label\n";
        if (region) out << "property int region\n";
        if (partner) out << "property int partner\n";
        if (synthesized) out << "property uchar synthesized\n";
        out << "end_header\n";
        std::string chunk;
        constexpr std::size_t kChunkPoints = 4096;
        for (std::size_t i = 0; i < n; ++i) {
          for (int c = 0; c < 3; ++c) append(chunk, static_cast<float>(cloud.points[i][c]));
          if (normals) {
            for (int c = 0; c < 3; ++c) append(chunk, static_cast<float>(cloud.normals[i][c]));
          }
          if (hasColors) chunk.append(reinterpret_cast<const char*>(colors[i].data()), 3);
          if (label) append(chunk, static_cast<std::int32_t>(attributes.label[i]));
          if (region) append(chunk, static_cast<std::int32_t>(attributes.region[i]));
          if (partner) append(chunk, static_cast<std::int32_t>(attributes.partner[i]));
          if (synthesized) append(chunk, attributes.synthesized[i]);
          if ((i + 1) % kChunkPoints == 0 || i + 1 == n) {
            out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
            chunk.clear();
          }
        }
      },
      protectedInputs, group);
}

std::array<std::uint8_t, 3> labelColor(int label) {
  // Sasha Trubetskoy's distinct colours, without grey (the colour of -1), white and black.
  static constexpr std::array<std::array<std::uint8_t, 3>, 19> kPalette{{
      {230, 25, 75},   {60, 180, 75},   {255, 225, 25},  {0, 130, 200},   {245, 130, 48},
      {145, 30, 180},  {70, 240, 240},  {240, 50, 230},  {210, 245, 60},  {250, 190, 212},
      {0, 128, 128},   {220, 190, 255}, {170, 110, 40},  {255, 250, 200}, {128, 0, 0},
      {170, 255, 195}, {128, 128, 0},   {255, 215, 180}, {0, 0, 128},
  }};
  if (label < 0) return {160, 160, 160};
  return kPalette[static_cast<std::size_t>(label) % kPalette.size()];
}

std::array<std::uint8_t, 3> regionColor(const std::vector<core::Region>& regions, int region) {
  if (region < 0 || static_cast<std::size_t>(region) >= regions.size()) return labelColor(-1);
  const core::Region& r = regions[static_cast<std::size_t>(region)];
  std::array<std::uint8_t, 3> colour = labelColor(r.cluster);
  if (r.kind != core::RegionKind::Pair || r.partner < 0) return colour;
  const bool darker = r.id < r.partner;
  for (std::uint8_t& c : colour) {
    const double value = darker ? 0.62 * c : c + 0.45 * (255.0 - c);
    c = static_cast<std::uint8_t>(std::lround(value));
  }
  return colour;
}

}  // namespace symskel::io
