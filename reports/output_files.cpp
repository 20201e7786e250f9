#include "reports/output_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace pushcert {

namespace {

// Opens `tmp` (the target itself, or a temporary file beside it) for writing, creating
// the target's missing folders when the first try finds none (a batch writes dozens of
// files into each folder: the common case costs one system call).
int open_for_writing(const std::string& path, const std::string& tmp) {
  const int flags = O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC;
  int fd = ::open(tmp.c_str(), flags, 0666);
  if (fd < 0 && (errno == ENOENT || errno == ENOTDIR)) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    std::error_code ec;
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    if (ec) throw std::runtime_error(path + ": cannot create its folder: " + ec.message());
    fd = ::open(tmp.c_str(), flags, 0666);
  }
  if (fd < 0) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  return fd;
}

}  // namespace

namespace {

// Writes all of `contents` to fd and closes it; returns the first failure's errno, or 0.
int write_and_close(int fd, const std::string& contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  int error = 0;
  while (left > 0) {
    const ssize_t wrote = ::write(fd, data, left);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) {
      error = wrote < 0 ? errno : ENOSPC;  // a write of nothing: the device took no more
      break;
    }
    data += wrote;
    left -= static_cast<std::size_t>(wrote);
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  return error;
}

}  // namespace

namespace {

// ".<name>.<pid>-<n>.tmp" beside `path`: a name no other process (another pid) and no
// other thread (another n) writes.
std::string temporary_name(const std::string& path) {
  static std::atomic<unsigned long> writes{0};
  const std::string::size_type slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return folder + "." + name + "." + std::to_string(::getpid()) + "-" + std::to_string(++writes) + ".tmp";
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string tmp = temporary_name(path);
  const int error = write_and_close(open_for_writing(path, tmp), contents);
  if (error != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": write failed: " + std::strerror(error));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot move into place: " + std::strerror(e));
  }
}

std::size_t remove_temporary_files(const std::string& dir, const std::string& prefix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::size_t removed = 0;
  const std::string start = "." + prefix;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() > start.size() + 4 && name.compare(0, start.size(), start) == 0 &&
        name.compare(name.size() - 4, 4, ".tmp") == 0) {
      std::error_code gone;
      removed += fs::remove(it->path(), gone);
    }
  }
  return removed;
}

ReadFailure read_file_whole(const std::string& path, std::string* text, std::size_t max_bytes) {
  text->clear();
  // Opened without waiting: a named pipe that no program writes to would otherwise
  // block the open forever. Reads then wait as usual (a pipe with a writer, a
  // terminal), and a pipe without one reads as empty.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return ReadFailure::kCannotOpen;
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) < 0) {
    ::close(fd);
    return ReadFailure::kCannotRead;
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
      ::close(fd);
      text->clear();
      return ReadFailure::kTooLarge;
    }
    text->reserve(static_cast<std::size_t>(st.st_size));
  }
  char buf[1 << 16];
  for (;;) {
    // Straight into the string when its reserved room allows, else through the buffer.
    const std::size_t room = text->capacity() - text->size();
    ssize_t got;
    if (room >= sizeof buf) {
      const std::size_t old = text->size();
      text->resize(old + room);
      got = ::read(fd, &(*text)[old], room);
      text->resize(old + (got > 0 ? static_cast<std::size_t>(got) : 0));
    } else {
      got = ::read(fd, buf, sizeof buf);
      if (got > 0) text->append(buf, static_cast<std::size_t>(got));
    }
    if (got == 0) break;
    if (text->size() > max_bytes) {
      ::close(fd);
      text->clear();
      return ReadFailure::kTooLarge;
    }
    if (got < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      text->clear();
      return ReadFailure::kCannotRead;
    }
  }
  ::close(fd);
  return ReadFailure::kNone;
}

}  // namespace pushcert
