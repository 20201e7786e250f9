#pragma once
// Running the independent checker pushcert-check from the command line front end: one
// process per certificate (run_checker), or one long-lived `pushcert-check --batch -`
// that answers certificate after certificate over pipes (CheckerSession).

#include <sys/types.h>

#include <stdexcept>
#include <deque>
#include <string>

namespace pushcert::cli {

/// The pushcert-check executable beside the running pushcert.
std::string default_checker_path();

/// Runs pushcert-check (the executable beside this one) on a certificate and its case;
/// returns its exit code (-1 if it could not run) and its one-line verdict (stdout on
/// success, stderr otherwise) through *message.
int run_checker(const std::string& certificate, const std::string& case_file, std::string* message);

/// The checker process died, hung or answered out of protocol: the batch cannot go on.
struct CheckerFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One long-lived `CHECKER --batch -` process, started at the first check and ended by
/// the destructor (its stdin closed, then waited for). Each check() sends one request
/// line and reads one verdict line, so verdicts are those of run_checker. Not thread-safe;
/// meant for one process (a batch worker) at a time, and not to be copied.
/// How long one certificate may take to check by default (batch --check-timeout, certify -o).
inline constexpr double kDefaultCheckTimeoutSeconds = 300;

class CheckerSession {
 public:
  /// `checker`: the executable (default_checker_path() normally); `timeout_seconds`:
  /// how long one certificate may take before the checker counts as hung (> 0).
  CheckerSession(std::string checker, double timeout_seconds);
  ~CheckerSession();
  CheckerSession(const CheckerSession&) = delete;
  CheckerSession& operator=(const CheckerSession&) = delete;

  /// Checks one certificate: returns pushcert-check's exit code for it (0 established,
  /// 2 malformed, 3 refuted, 4 wrong case) and its verdict line through *message.
  /// A path holding a tab or a line break cannot be sent over the line protocol and is
  /// checked by run_checker instead. Throws CheckerFailure (naming the certificate and
  /// what happened: exit status or signal, silence past the timeout, a garbled answer)
  /// if the checker cannot be started, dies, or does not answer in time; the process is
  /// then killed and reaped, and the session is unusable.
  int check(const std::string& certificate, const std::string& case_file, std::string* message);

  /// The same split in two, so that certificates are checked while the next ones are
  /// computed: submit() sends a certificate (waiting first for the oldest verdict when
  /// kMaxPending are outstanding, so neither pipe can fill), receive() returns the
  /// verdicts in submission order. receive() with nothing pending, and check() with
  /// something pending, throw std::logic_error.
  /// The timeout counts from the start of each receive() (or of the wait in submit()).
  void submit(const std::string& certificate, const std::string& case_file);
  int receive(std::string* message);
  std::size_t pending() const { return queue_.size(); }
  /// Receives and drops every pending verdict (after a failure midway through a part).
  void discard_pending();
  static constexpr std::size_t kMaxPending = 16;

 private:
  struct Pending {
    std::string certificate;
    bool done = false;  // checked already (by run_checker): code and message below
    int code = -1;
    std::string message;
  };
  // Waits for the verdict line of the oldest request sent to the checker process.
  int read_verdict(const std::string& certificate, std::string* message);
  void start();
  // Marks the session broken, reaps the checker (killing it unless it already ended, or,
  // with `ended`, ends within 2 s) and throws CheckerFailure.
  [[noreturn]] void fail(const std::string& certificate, const std::string& what, bool ended = false);
  void stop();

  std::string checker_;
  double timeout_seconds_;
  pid_t pid_ = -1;
  int to_checker_ = -1, from_checker_ = -1;
  std::string buffer_;  // bytes read past the last verdict line
  bool broken_ = false;
  std::deque<Pending> queue_;  // submitted, not yet received, oldest first
};

}  // namespace pushcert::cli
