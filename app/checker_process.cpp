#include "app/checker_process.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pushcert::cli {

namespace {

std::string slurp_and_remove(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream text;
  text << in.rdbuf();
  in.close();
  std::error_code ec;
  std::filesystem::remove(p, ec);
  std::string s = text.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

}  // namespace

int run_checker(const std::string& certificate, const std::string& case_file, std::string* message) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path checker = (ec ? fs::path(".") : self.parent_path()) / "pushcert-check";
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
  if (code == 127 && message->empty()) *message = "pushcert-check not found beside pushcert (" + checker.string() + ")";
  return code;
}

}  // namespace pushcert::cli
