#pragma once
// Shared helpers for tests: a scratch folder per test process, files in and out, the
// case files of a folder, and a command run as a user runs it, with its exit code and
// captured output.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pushcert::test {

/// A finished command: its exit code (-1 if it did not exit normally) and output.
struct Run {
  int code;
  std::string out;
  std::string err;
};

/// A fresh folder for this test process, under the system's temporary folder.
inline std::filesystem::path scratch(const std::string& name) {
  static const std::filesystem::path dir = [&] {
    std::filesystem::path d = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// The whole contents of a file (empty if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The .json files directly in `dir`, sorted by name.
inline std::vector<std::filesystem::path> json_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// Runs `binary args` through the shell with no input, capturing stdout and stderr in
/// files of the folder `dir`.
inline Run run(const std::string& binary, const std::string& args, const std::filesystem::path& dir) {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = binary + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

/// Starts `argv` (argv[0] the program's path) as a child process with its standard
/// input, output and error on /dev/null, without a shell; returns its pid (-1 if the
/// fork failed). For tests that stop a command at some moment.
inline pid_t spawn_quietly(std::vector<std::string> argv) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  const int null = ::open("/dev/null", O_RDWR);
  ::dup2(null, 0);
  ::dup2(null, 1);
  ::dup2(null, 2);
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  ::execv(args[0], args.data());
  ::_exit(127);
}

/// Whether the child `pid` has not ended yet, asked without reaping it, so that a kill
/// that follows cannot reach another process that took its pid.
inline bool still_running(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == 0;
}

}  // namespace pushcert::test
