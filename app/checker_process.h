#pragma once
// Running the independent checker pushcert-check from the command line front end.

#include <string>

namespace pushcert::cli {

/// Runs pushcert-check (the executable beside this one) on a certificate and its case;
/// returns its exit code (-1 if it could not run) and its one-line verdict (stdout on
/// success, stderr otherwise) through *message.
int run_checker(const std::string& certificate, const std::string& case_file, std::string* message);

}  // namespace pushcert::cli
