#pragma once
// The pressure Poisson equation D G phi = rhs on the cell centres of a stretched grid, with
// homogeneous Neumann conditions on non-periodic sides. The matrix depends only on the grid,
// so it is factored once (CHOLMOD supernodal Cholesky) and every step is a back-solve.
#include "grid.h"

#include <memory>
#include <vector>

namespace wap {

class PoissonSolver {
public:
  explicit PoissonSolver(const Grid& grid);
  ~PoissonSolver();
  PoissonSolver(const PoissonSolver&) = delete;
  PoissonSolver& operator=(const PoissonSolver&) = delete;

  // rhs: nx*ny values (i fastest), the divergence to remove; on return phi (same layout),
  // with its mean removed. The compatible part of rhs is solved; a net source (which has no
  // Neumann solution) is removed first, uniformly.
  void solve(std::vector<double>& rhs_to_phi);
  double factor_seconds() const { return factor_seconds_; }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double factor_seconds_ = 0.0;
};

} // namespace wap
