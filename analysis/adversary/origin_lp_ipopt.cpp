#include "analysis/adversary/origin_lp_ipopt.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include <limits>

#include "analysis/adversary/quiet_ipopt.h"

namespace pushcert {

namespace {

class OriginLpNlp : public Ipopt::TNLP {
 public:
  OriginLpNlp(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& c)
      : x_(x), y_(y), c_(c) {}
  double value = std::numeric_limits<double>::quiet_NaN();
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(x_.size());
    m = 3;
    nnz_jac = 3 * n;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      xl[i] = 0;
      xu[i] = 1e19;
    }
    gl[0] = gu[0] = 1;
    gl[1] = gu[1] = 0;
    gl[2] = gu[2] = 0;
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = 1.0 / n;
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0;
    for (Ipopt::Index i = 0; i < n; ++i) f += c_[i] * x[i];
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* g) override {
    for (Ipopt::Index i = 0; i < n; ++i) g[i] = c_[i];
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    g[0] = g[1] = g[2] = 0;
    for (Ipopt::Index i = 0; i < n; ++i) {
      g[0] += x[i];
      g[1] += x_[i] * x[i];
      g[2] += y_[i] * x[i];
    }
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    for (Ipopt::Index i = 0; i < n; ++i)
      for (int r = 0; r < 3; ++r) {
        const Ipopt::Index k = 3 * i + r;
        if (values == nullptr) {
          rows[k] = r;
          cols[k] = i;
        } else {
          values[k] = r == 0 ? 1.0 : (r == 1 ? x_[i] : y_[i]);
        }
      }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number, Ipopt::Index, const Ipopt::Number*, bool,
              Ipopt::Index, Ipopt::Index*, Ipopt::Index*, Ipopt::Number*) override {
    return true;  // linear: the Hessian has no entries
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number f, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    value = f;
  }

 private:
  const std::vector<double>& x_;
  const std::vector<double>& y_;
  const std::vector<double>& c_;
};

}  // namespace

double solve_origin_lp_with_ipopt(const std::vector<double>& x, const std::vector<double>& y,
                                  const std::vector<double>& c) {
  // The barrier leaves an objective error of about (number of variables) * mu; a tight
  // tolerance keeps it below 1e-10 for the sample sizes used.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = quiet_ipopt(1e-15);
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetStringValue("hessian_constant", "yes");
  // No relaxation of m >= 0 (Ipopt's default relaxes bounds by 1e-8, which moves the
  // optimum by about that much).
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  Ipopt::SmartPtr<OriginLpNlp> nlp = new OriginLpNlp(x, y, c);
  app->OptimizeTNLP(nlp);
  return nlp->value;
}

}  // namespace pushcert
