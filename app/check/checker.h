// pushcert-check's two entry points (checker.cpp): the command line, and one certificate
// checked from bytes in memory, for the fuzzer (tests/fuzz/). Nothing here is shared with
// the pushcert libraries.
#pragma once

#include <string>

namespace check {

/// The command line `pushcert-check ARGS...` (its usage: `pushcert-check --help`): prints
/// what it prints and returns its exit code (0 established, 1 bad usage, 2 malformed,
/// 3 refuted, 4 wrong case). Never throws: a failure becomes its message on stderr and
/// its code.
int run_command_line(int argc, char** argv);

/// One certificate checked as `pushcert-check CERT CASE` checks files named cert_name and
/// case_name holding these bytes: its exit code, and through *line the line that run
/// prints (without its final newline). Never throws.
int verdict_of_texts(const std::string& cert_name, const std::string& cert_text, const std::string& case_name,
                     const std::string& case_text, std::string* line);

}  // namespace check
