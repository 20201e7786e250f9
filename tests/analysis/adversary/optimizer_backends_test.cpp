#define BOOST_TEST_MODULE optimizer_backends
#include <boost/test/unit_test.hpp>

// Smoke tests: the optimizers the adversary uses (NLopt, Ipopt) are linked into its
// library and solve a small problem whose answer is known by hand.

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>
#include <nlopt.hpp>

#include <cmath>

namespace {

// minimize (x - 1)^2 + (y - 2)^2 subject to x + y <= 1: the projection of (1, 2) onto
// the half-plane, (0, 1), with value 2.
double objective(const std::vector<double>& x, std::vector<double>& grad, void*) {
  if (!grad.empty()) {
    grad[0] = 2 * (x[0] - 1);
    grad[1] = 2 * (x[1] - 2);
  }
  return (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
}
double constraint(const std::vector<double>& x, std::vector<double>& grad, void*) {
  if (!grad.empty()) grad = {1.0, 1.0};
  return x[0] + x[1] - 1;
}

class Projection : public Ipopt::TNLP {
 public:
  double x_opt[2] = {0, 0};
  double f_opt = 0;
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = 2;
    m = 1;
    nnz_jac = 2;
    nnz_h = 2;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    xl[0] = xl[1] = -1e19;
    xu[0] = xu[1] = 1e19;
    gl[0] = -1e19;
    gu[0] = 1;
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    x[0] = 3;
    x[1] = -2;
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    g[0] = 2 * (x[0] - 1);
    g[1] = 2 * (x[1] - 2);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    g[0] = x[0] + x[1];
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      rows[0] = rows[1] = 0;
      cols[0] = 0;
      cols[1] = 1;
    } else {
      values[0] = values[1] = 1;
    }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number sigma, Ipopt::Index,
              const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols,
              Ipopt::Number* values) override {
    if (values == nullptr) {
      rows[0] = cols[0] = 0;
      rows[1] = cols[1] = 1;
    } else {
      values[0] = values[1] = 2 * sigma;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number f,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_opt[0] = x[0];
    x_opt[1] = x[1];
    f_opt = f;
  }
};

}  // namespace

BOOST_AUTO_TEST_CASE(NloptSolvesAProjectionOntoAHalfPlane) {
  nlopt::opt opt(nlopt::LD_SLSQP, 2);
  opt.set_min_objective(objective, nullptr);
  opt.add_inequality_constraint(constraint, nullptr, 1e-12);
  opt.set_xtol_rel(1e-12);
  std::vector<double> x = {3.0, -2.0};
  double f = 0;
  opt.optimize(x, f);
  BOOST_TEST(std::abs(x[0] - 0.0) < 1e-6);
  BOOST_TEST(std::abs(x[1] - 1.0) < 1e-6);
  BOOST_TEST(std::abs(f - 2.0) < 1e-6);
}

BOOST_AUTO_TEST_CASE(IpoptSolvesTheSameProjection) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-10);
  BOOST_TEST((app->Initialize() == Ipopt::Solve_Succeeded));
  Ipopt::SmartPtr<Projection> nlp = new Projection();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  BOOST_TEST((status == Ipopt::Solve_Succeeded));
  BOOST_TEST(std::abs(nlp->x_opt[0] - 0.0) < 1e-6);
  BOOST_TEST(std::abs(nlp->x_opt[1] - 1.0) < 1e-6);
  BOOST_TEST(std::abs(nlp->f_opt - 2.0) < 1e-6);
}
