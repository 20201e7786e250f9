#include "app/checker_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "reports/output_files.h"

namespace pushcert::cli {

namespace {

std::string slurp_and_remove(const std::filesystem::path& p) {
  std::string s;
  read_file_whole(p.string(), &s);  // a missing or unreadable file reads as empty
  std::error_code ec;
  std::filesystem::remove(p, ec);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

// "exited with code 3", "was killed by signal 9".
std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                                  strsignal(WTERMSIG(status)) + ")";
  return "stopped";
}

}  // namespace

std::string default_checker_path() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ((ec ? fs::path(".") : self.parent_path()) / "pushcert-check").string();
}

int run_checker(const std::string& certificate, const std::string& case_file, std::string* message) {
  namespace fs = std::filesystem;
  const std::string checker = default_checker_path();
  const fs::path out_file = certificate + ".check.out", err_file = certificate + ".check.err";
  const pid_t pid = fork();
  if (pid < 0) {
    *message = "cannot start pushcert-check";
    return -1;
  }
  if (pid == 0) {
    if (std::freopen(out_file.c_str(), "w", stdout) && std::freopen(err_file.c_str(), "w", stderr))
      execl(checker.c_str(), checker.c_str(), certificate.c_str(), case_file.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string out = slurp_and_remove(out_file), err = slurp_and_remove(err_file);
  if (!WIFEXITED(status)) {
    *message = "pushcert-check did not finish";
    return -1;
  }
  const int code = WEXITSTATUS(status);
  *message = code == 0 ? out : err;
  if (code == 127 && message->empty()) *message = "pushcert-check not found beside pushcert (" + checker + ")";
  return code;
}

CheckerSession::CheckerSession(std::string checker, double timeout_seconds)
    : checker_(std::move(checker)), timeout_seconds_(timeout_seconds) {}

CheckerSession::~CheckerSession() { stop(); }

void CheckerSession::start() {
  // A dead checker must show as EPIPE on write, not kill this process.
  signal(SIGPIPE, SIG_IGN);
  int in[2], out[2];
  if (pipe2(in, O_CLOEXEC) != 0) throw CheckerFailure("cannot create a pipe to " + checker_ + ": " + strerror(errno));
  if (pipe2(out, O_CLOEXEC) != 0) {
    close(in[0]);
    close(in[1]);
    throw CheckerFailure("cannot create a pipe from " + checker_ + ": " + strerror(errno));
  }
  const pid_t pid = fork();
  if (pid < 0) {
    for (int fd : {in[0], in[1], out[0], out[1]}) close(fd);
    throw CheckerFailure("cannot start " + checker_ + ": " + strerror(errno));
  }
  if (pid == 0) {  // dup2 clears close-on-exec on 0 and 1; every other pipe closes at exec
    signal(SIGPIPE, SIG_DFL);
    if (dup2(in[0], STDIN_FILENO) >= 0 && dup2(out[1], STDOUT_FILENO) >= 0)
      execl(checker_.c_str(), checker_.c_str(), "--batch", "-", static_cast<char*>(nullptr));
    const std::string m = "pushcert: cannot run " + checker_ + ": " + strerror(errno) + "\n";
    if (write(STDERR_FILENO, m.data(), m.size()) < 0) {
    }
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  pid_ = pid;
  to_checker_ = in[1];
  from_checker_ = out[0];
}

void CheckerSession::stop() {
  if (to_checker_ >= 0) close(to_checker_);
  if (from_checker_ >= 0) close(from_checker_);
  to_checker_ = from_checker_ = -1;
  if (pid_ > 0) {
    int status = 0;
    waitpid(pid_, &status, 0);  // it ends at the end of its input
  }
  pid_ = -1;
}

void CheckerSession::fail(const std::string& certificate, const std::string& what, bool ended) {
  broken_ = true;
  std::string status_text;
  if (pid_ > 0) {
    int status = 0;
    pid_t done = waitpid(pid_, &status, WNOHANG);
    // A checker whose output ended is exiting: give it a moment to become reapable, so
    // that its exit status or signal can be told.
    for (int i = 0; ended && done == 0 && i < 200; ++i) {
      usleep(10 * 1000);
      done = waitpid(pid_, &status, WNOHANG);
    }
    if (done == 0) {  // still running: hung, or answering nonsense
      kill(pid_, SIGKILL);
      done = waitpid(pid_, &status, 0);
      status_text = " (killed)";
    } else if (done == pid_) {
      status_text = " (it " + describe_status(status) + ")";
    }
    pid_ = -1;
  }
  if (to_checker_ >= 0) close(to_checker_);
  if (from_checker_ >= 0) close(from_checker_);
  to_checker_ = from_checker_ = -1;
  throw CheckerFailure("the checker " + checker_ + " " + what + status_text + " while checking " + certificate);
}

int CheckerSession::check(const std::string& certificate, const std::string& case_file, std::string* message) {
  if (!queue_.empty()) throw std::logic_error("CheckerSession::check: verdicts are still pending");
  submit(certificate, case_file);
  return receive(message);
}

void CheckerSession::submit(const std::string& certificate, const std::string& case_file) {
  Pending p;
  p.certificate = certificate;
  if (certificate.find_first_of("\t\n\r") != std::string::npos || case_file.find_first_of("\t\n\r") != std::string::npos) {
    p.done = true;
    p.code = run_checker(certificate, case_file, &p.message);
    queue_.push_back(std::move(p));
    return;
  }
  if (broken_) throw CheckerFailure("the checker " + checker_ + " failed earlier");
  if (pid_ < 0) start();
  // Room first: at most kMaxPending requests are in the checker's hands, so its verdicts
  // always fit in the pipe and it never blocks while this process writes.
  std::size_t in_flight = 0;
  for (const Pending& q : queue_) in_flight += q.done ? 0 : 1;
  while (in_flight >= kMaxPending) {
    // Move the oldest outstanding verdict into place (earlier done entries keep their order).
    for (Pending& q : queue_)
      if (!q.done) {
        q.code = read_verdict(q.certificate, &q.message);
        q.done = true;
        break;
      }
    --in_flight;
  }
  const std::string request = certificate + "\t" + case_file + "\n";
  for (std::size_t sent = 0; sent < request.size();) {
    const ssize_t n = write(to_checker_, request.data() + sent, request.size() - sent);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(certificate, "stopped reading requests", true);
    sent += static_cast<std::size_t>(n);
  }
  queue_.push_back(std::move(p));
}

int CheckerSession::receive(std::string* message) {
  if (queue_.empty()) throw std::logic_error("CheckerSession::receive: nothing was submitted");
  Pending p = std::move(queue_.front());
  queue_.pop_front();
  if (!p.done) p.code = read_verdict(p.certificate, &p.message);
  *message = std::move(p.message);
  return p.code;
}

void CheckerSession::discard_pending() {
  if (broken_) {  // the checker is gone: nothing more will come
    queue_.clear();
    return;
  }
  std::string ignored;
  while (!queue_.empty()) receive(&ignored);
}

int CheckerSession::read_verdict(const std::string& certificate, std::string* message) {
  if (broken_ || from_checker_ < 0) throw CheckerFailure("the checker " + checker_ + " failed earlier");
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_seconds_));
  std::size_t end;
  while ((end = buffer_.find('\n')) == std::string::npos) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      char text[64];
      std::snprintf(text, sizeof text, "gave no verdict within %g s", timeout_seconds_);
      fail(certificate, text);
    }
    pollfd p{from_checker_, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000 * 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) fail(certificate, std::string("could not be waited for: ") + strerror(errno));
    if (ready == 0) continue;
    char chunk[4096];
    const ssize_t n = read(from_checker_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(certificate, buffer_.empty() ? "died" : "died in the middle of a verdict", true);
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
  const std::string line = buffer_.substr(0, end);
  buffer_.erase(0, end + 1);
  // "CODE MESSAGE" with CODE one of the checker's exit codes.
  if (line.size() < 2 || line[0] < '0' || line[0] > '4' || line[1] != ' ')
    fail(certificate, "answered out of protocol (\"" + line.substr(0, 80) + "\")");
  *message = line.substr(2);
  return line[0] - '0';
}

}  // namespace pushcert::cli
