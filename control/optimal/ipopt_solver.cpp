#include "control/optimal/ipopt_solver.h"

#include <chrono>
#include <mutex>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace causact::optimal {

namespace {

using Ipopt::Index;
using Ipopt::Number;

const char* statusName(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS: return "success";
    case Ipopt::MAXITER_EXCEEDED: return "maxiter-exceeded";
    case Ipopt::CPUTIME_EXCEEDED: return "cputime-exceeded";
    case Ipopt::STOP_AT_TINY_STEP: return "stop-at-tiny-step";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "stop-at-acceptable-point";
    case Ipopt::LOCAL_INFEASIBILITY: return "local-infeasibility";
    case Ipopt::USER_REQUESTED_STOP: return "user-requested-stop";
    case Ipopt::FEASIBLE_POINT_FOUND: return "feasible-point-found";
    case Ipopt::DIVERGING_ITERATES: return "diverging-iterates";
    case Ipopt::RESTORATION_FAILURE: return "restoration-failure";
    case Ipopt::ERROR_IN_STEP_COMPUTATION: return "error-in-step-computation";
    case Ipopt::INVALID_NUMBER_DETECTED: return "invalid-number-detected";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM: return "too-few-degrees-of-freedom";
    case Ipopt::INVALID_OPTION: return "invalid-option";
    case Ipopt::OUT_OF_MEMORY: return "out-of-memory";
    case Ipopt::INTERNAL_ERROR: return "internal-error";
    case Ipopt::UNASSIGNED: return "unassigned";
  }
  return "unknown";
}

/// The transcription as Ipopt's TNLP; every callback re-evaluates the points when x is new.
class CollocationNlp : public Ipopt::TNLP {
 public:
  CollocationNlp(HermiteSimpson& nlp, Eigen::VectorXd guess) : nlp_(nlp), guess_(std::move(guess)) {
    nlp_.variableBounds(lower_, upper_);
    guess_ = guess_.cwiseMax(lower_).cwiseMin(upper_);
    nlp_.jacobianStructure(rows_, cols_);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnzJac, Index& nnzHess,
                    IndexStyleEnum& style) override {
    n = nlp_.variables();
    m = nlp_.constraints();
    nnzJac = static_cast<Index>(rows_.size());
    nnzHess = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = lower_[i];
      xu[i] = upper_[i];
    }
    for (Index i = 0; i < m; ++i) gl[i] = gu[i] = 0;
    return true;
  }
  bool get_starting_point(Index n, bool initX, Number* x, bool initZ, Number*, Number*, Index,
                          bool initLambda, Number*) override {
    if (!initX || initZ || initLambda) return false;
    for (Index i = 0; i < n; ++i) x[i] = guess_[i];
    return true;
  }
  bool eval_f(Index n, const Number* x, bool isNew, Number& f) override {
    update(n, x, isNew);
    f = nlp_.objective();
    return std::isfinite(f);
  }
  bool eval_grad_f(Index n, const Number* x, bool isNew, Number* g) override {
    update(n, x, isNew);
    const Eigen::VectorXd grad = nlp_.objectiveGradient();
    for (Index i = 0; i < n; ++i) g[i] = grad[i];
    return grad.allFinite();
  }
  bool eval_g(Index n, const Number* x, bool isNew, Index m, Number* g) override {
    update(n, x, isNew);
    const Eigen::VectorXd c = nlp_.constraintValues();
    for (Index i = 0; i < m; ++i) g[i] = c[i];
    return c.allFinite();
  }
  bool eval_jac_g(Index n, const Number* x, bool isNew, Index, Index nnz, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (Index k = 0; k < nnz; ++k) {
        iRow[k] = rows_[k];
        jCol[k] = cols_[k];
      }
      return true;
    }
    update(n, x, isNew);
    const Eigen::VectorXd v = nlp_.jacobianValues();
    for (Index k = 0; k < nnz; ++k) values[k] = v[k];
    return v.allFinite();
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number objective,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    objective_ = objective;
  }

  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  Eigen::VectorXd solution_;
  double objective_ = 0;

 private:
  void update(Index n, const Number* x, bool isNew) {
    if (isNew || !evaluated_) {
      nlp_.evaluate(Eigen::Map<const Eigen::VectorXd>(x, n));
      evaluated_ = true;
    }
  }

  HermiteSimpson& nlp_;
  Eigen::VectorXd guess_, lower_, upper_;
  std::vector<int> rows_, cols_;
  bool evaluated_ = false;
};

}  // namespace

SolveResult solveWithIpopt(HermiteSimpson& nlp, const Eigen::VectorXd& guess,
                           const SolveOptions& options) {
  // Ipopt with Debian's sequential MUMPS is not documented to be thread-safe: solves take turns
  static std::mutex oneSolveAtATime;
  const std::lock_guard<std::mutex> hold(oneSolveAtATime);
  const auto t0 = std::chrono::steady_clock::now();
  Ipopt::SmartPtr<CollocationNlp> problem = new CollocationNlp(nlp, guess);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", options.printLevel);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options.constraintTolerance);
  app->Options()->SetIntegerValue("max_iter", options.maxIterations);
  SolveResult r;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    r.status = "ipopt-initialization-failed";
    return r;
  }
  app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(problem)));
  r.status = statusName(problem->status_);
  r.converged = problem->status_ == Ipopt::SUCCESS;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); IsValid(stats))
    r.iterations = stats->IterationCount();
  r.z = problem->solution_.size() ? problem->solution_ : guess;
  nlp.evaluate(r.z);
  r.objective = nlp.objective();
  r.constraintViolation = nlp.constraints() ? nlp.constraintValues().lpNorm<Eigen::Infinity>() : 0.0;
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace causact::optimal
