#include "reports/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "reports/output_files.h"

namespace pushcert {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFolderLock = ".pushcert.lock";
constexpr const char* kShardPrefix = ".pushcert-shard-";

std::string shard_lock_name(std::size_t k, std::size_t n) {
  return std::string(kShardPrefix) + std::to_string(k) + "-of-" + std::to_string(n) + ".lock";
}

// Opens (creating, with its folder) the lock file; -1 if it is absent and cannot be
// made because the folder is read-only to us: no one who needs the lock can write
// there either (a run that writes the folder makes the file first). An existing lock
// file that is read-only to us is opened for reading, which flock accepts.
int open_lock_file(const std::string& file, bool* writable) {
  *writable = true;
  int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0 && errno == ENOENT) {
    std::error_code ec;
    fs::create_directories(fs::path(file).parent_path(), ec);
    if (ec) throw std::runtime_error(file + ": cannot create its folder: " + ec.message());
    fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  }
  if (fd < 0 && (errno == EACCES || errno == EROFS || errno == EPERM)) {
    *writable = false;
    fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 && errno == ENOENT) return -1;
  }
  if (fd < 0) throw std::runtime_error(file + ": cannot open the lock file: " + std::strerror(errno));
  return fd;
}

// flock without waiting: true if taken, false if another process holds it in a
// conflicting mode; throws on any other failure.
bool try_flock(int fd, int operation, const std::string& file) {
  for (;;) {
    if (::flock(fd, operation | LOCK_NB) == 0) return true;
    if (errno == EINTR) continue;
    if (errno == EWOULDBLOCK) return false;
    const int e = errno;
    ::close(fd);
    throw std::runtime_error(file + ": cannot lock: " + std::strerror(e));
  }
}

// Whether some process holds `file` in a mode that excludes `operation` (tested by
// taking it that way on a descriptor of our own and letting it go at once).
bool held_against(const std::string& file, int operation) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool free = ::flock(fd, operation | LOCK_NB) == 0;
  ::close(fd);  // releases the test lock, if it was taken
  return !free;
}

// "pid 123, batch --shard 1/4", from what the exclusive holder wrote into `file`.
std::string holder_of(const std::string& file) {
  std::string text;
  if (read_file_whole(file, &text, 4096) != ReadFailure::kNone) text.clear();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (text.empty()) return "pid unknown";
  const std::size_t space = text.find(' ');
  if (space == std::string::npos) return "pid " + text;
  return "pid " + text.substr(0, space) + ", " + text.substr(space + 1);
}

// The shard lock files of `dir` that some run holds now, as (n, holder) pairs.
struct HeldShard {
  std::size_t n = 0;
  std::string holder;
};

std::vector<HeldShard> held_shards(const std::string& dir) {
  std::vector<HeldShard> held;
  std::error_code ec;
  const std::string prefix = kShardPrefix;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0 || name.size() < prefix.size() + 5 ||
        name.compare(name.size() - 5, 5, ".lock") != 0)
      continue;
    const std::size_t of = name.find("-of-", prefix.size());
    if (of == std::string::npos) continue;
    const std::string n_text = name.substr(of + 4, name.size() - 5 - (of + 4));
    if (n_text.empty() || n_text.size() > 9 || n_text.find_first_not_of("0123456789") != std::string::npos) continue;
    if (!held_against(it->path().string(), LOCK_SH)) continue;
    held.push_back(HeldShard{std::stoul(n_text), holder_of(it->path().string())});
  }
  return held;
}

const char* kOneRunAtATime = "; a folder takes one run at a time: wait for it to end, or write to another folder";

}  // namespace

OutputLock::OutputLock(OutputLock&& other) noexcept : fd_(other.fd_), clear_on_release_(other.clear_on_release_) {
  other.fd_ = -1;
}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = other.fd_;
    clear_on_release_ = other.clear_on_release_;
    other.fd_ = -1;
  }
  return *this;
}

OutputLock::~OutputLock() { release(); }

void OutputLock::release() noexcept {
  if (fd_ < 0) return;
  if (clear_on_release_ && ::ftruncate(fd_, 0) != 0) {
    // The holder's line stays behind: harmless, it is read only while the file is held.
  }
  ::close(fd_);  // releases the flock
  fd_ = -1;
}

std::optional<OutputLock> OutputLock::try_exclusive(const std::string& file, const std::string& holder) {
  bool writable = true;
  const int fd = open_lock_file(file, &writable);
  if (fd < 0) return OutputLock(-1, false);
  if (!try_flock(fd, LOCK_EX, file)) {
    ::close(fd);
    return std::nullopt;
  }
  OutputLock lock(fd, writable);
  const std::string line = std::to_string(::getpid()) + " " + holder + "\n";
  if (writable &&
      (::ftruncate(fd, 0) != 0 || ::pwrite(fd, line.data(), line.size(), 0) != static_cast<ssize_t>(line.size())))
    throw std::runtime_error(file + ": cannot write the lock file: " + std::strerror(errno));
  return lock;
}

std::optional<OutputLock> OutputLock::try_shared(const std::string& file) {
  bool writable = true;
  const int fd = open_lock_file(file, &writable);
  if (fd < 0) return OutputLock(-1, false);
  if (!try_flock(fd, LOCK_SH, file)) {
    ::close(fd);
    return std::nullopt;
  }
  return OutputLock(fd, false);
}

FolderClaim claim_folder(const std::string& dir, const std::string& what) {
  const std::string file = (fs::path(dir) / kFolderLock).string();
  FolderClaim claim;
  if (std::optional<OutputLock> lock = OutputLock::try_exclusive(file, what)) {
    claim.locks.push_back(std::move(*lock));
    return claim;
  }
  // Held exclusively by a run of the whole folder (its line is in the file), or shared
  // by shards (each named in its own lock file).
  std::string holders;
  if (held_against(file, LOCK_SH)) {
    holders = holder_of(file);
  } else {
    for (const HeldShard& s : held_shards(dir)) holders += (holders.empty() ? "" : "; ") + s.holder;
    if (holders.empty()) holders = "pid unknown";
  }
  claim.refusal = dir + " is in use by another pushcert run (" + holders + ")" + kOneRunAtATime;
  return claim;
}

FolderClaim claim_shard(const std::string& dir, std::size_t k, std::size_t n) {
  const std::string folder = (fs::path(dir) / kFolderLock).string();
  const std::string label = "shard " + std::to_string(k) + "/" + std::to_string(n);
  FolderClaim claim;
  std::optional<OutputLock> shared = OutputLock::try_shared(folder);
  if (!shared) {
    claim.refusal = dir + " is in use by another pushcert run (" + holder_of(folder) + ")" + kOneRunAtATime;
    return claim;
  }
  const std::string file = (fs::path(dir) / shard_lock_name(k, n)).string();
  std::optional<OutputLock> mine = OutputLock::try_exclusive(file, "batch --shard " + std::to_string(k) + "/" +
                                                                       std::to_string(n));
  if (!mine) {
    claim.refusal = label + " of " + dir + " is being run by another pushcert run (" + holder_of(file) +
                    "); a shard takes one run at a time";
    return claim;
  }
  for (const HeldShard& s : held_shards(dir))
    if (s.n != n) {
      claim.refusal = dir + " holds a shard of another split of the library (" + s.holder + "), whose parts overlap " +
                      label + "'s; the shards that write one folder must all split it into the same number N";
      return claim;  // both claims are released here
    }
  claim.locks.push_back(std::move(*shared));
  claim.locks.push_back(std::move(*mine));
  return claim;
}

}  // namespace pushcert
