#include "reports/output_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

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

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp";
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

void write_file_in_place(const std::string& path, const std::string& contents) {
  const int error = write_and_close(open_for_writing(path, path), contents);
  if (error != 0) {
    std::remove(path.c_str());
    throw std::runtime_error(path + ": write failed: " + std::strerror(error));
  }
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
