// pushcert-check CERT.json CASE.json: the independent certificate checker (checker.cpp,
// docs/certificates.md), with small blocks of GMP's numbers on free lists.
#include "app/alloc/gmp_pool.h"
#include "checker.h"

int main(int argc, char** argv) {
  pushcert::cli::use_gmp_pool();
  return check::run_command_line(argc, argv);
}
