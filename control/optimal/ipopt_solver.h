// Solving a Hermite–Simpson transcription with Ipopt (interior point; the Hessian of the
// Lagrangian approximated by limited-memory BFGS; exact first derivatives and the exact
// Jacobian sparsity from the transcription). Only Ipopt's C++ TNLP interface is used.
#pragma once

#include <string>

#include <Eigen/Core>

#include "control/optimal/hermite_simpson.h"

namespace causact::optimal {

struct SolveOptions {
  double tolerance = 1e-8;       ///< Ipopt's tol (scaled NLP error)
  double constraintTolerance = 1e-8;  ///< Ipopt's constr_viol_tol (unscaled, max norm)
  int maxIterations = 3000;
  int printLevel = 0;            ///< Ipopt's print_level (0: silent)
};

struct SolveResult {
  Eigen::VectorXd z;             ///< the last iterate
  std::string status;            ///< Ipopt's SolverReturn, e.g. "success", "maxiter-exceeded"
  bool converged = false;        ///< status is "success"
  int iterations = 0;
  double objective = 0;          ///< of the last iterate
  double constraintViolation = 0;  ///< largest |constraint| there, bounds held exactly
  double wallSeconds = 0;
};

/// Solves `nlp` from `guess` (clipped into the variable bounds). Safe to call from several
/// threads: the solves take turns (Ipopt with sequential MUMPS is not known to be reentrant);
/// the wall time counts the solve alone.
SolveResult solveWithIpopt(HermiteSimpson& nlp, const Eigen::VectorXd& guess,
                           const SolveOptions& options = {});

}  // namespace causact::optimal
