#include "analysis/adversary/quiet_ipopt.h"

#include <stdexcept>

namespace pushcert {

Ipopt::SmartPtr<Ipopt::IpoptApplication> quiet_ipopt(double tol) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", tol);
  app->Options()->SetIntegerValue("max_iter", 500);
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
  return app;
}

}  // namespace pushcert
