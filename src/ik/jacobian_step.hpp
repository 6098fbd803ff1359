#pragma once

#include <Eigen/Core>

#include "jacobian_layout.hpp"
#include "rigforge/ik/solver_kind.hpp"
#include "rigforge/ik/solver_settings.hpp"

namespace rigforge {

// Turns a Jacobian J (rows × columns, rows 3 or 6) and a task error e into joint steps Δθ by one of the four
// methods of the Jacobian family (Buss 2004; Buss & Kim 2005):
// - transpose: Δθ = α Jᵀe with α = ⟨e, JJᵀe⟩ / ⟨JJᵀe, JJᵀe⟩;
// - pseudo-inverse: Δθ = J⁺e through an SVD, singular values below cut-off × σmax dropped;
// - damped least squares: Δθ = Jᵀ(JJᵀ + λ²I)⁻¹e (LDLT of the rows × rows matrix), λ fixed or adaptive;
// - selectively damped least squares: each singular direction's step clamped by its own γ_i ≤ γ_max.
// The SVD is the thin one of J's row space, from the eigen decomposition of the rows × rows matrix JJᵀ
// (σ_k² its eigenvalues, u_k its eigenvectors, v_k = Jᵀu_k / σ_k): several times cheaper than a Jacobi SVD
// of the rows × columns matrix, and exact to about 10⁻⁸ × σmax, so directions with σ below 10⁻⁷ × σmax
// count as singular. The workspaces are sized by `bind`; `compute` does not allocate.
class JacobianStep {
 public:
  // Sizes the workspaces for `columns` Jacobian columns.
  void bind(int columns);

  // Writes Δθ (radians per column, model-space axes) into `step` (size columns). `errorNorm` is the
  // unclamped position error, metres, and `reach` the chain's reach, metres (both for adaptive damping).
  // Transpose, pseudo-inverse and DLS steps are scaled so that no joint turns by more than
  // settings.maxStepAngle; SDLS clamps by settings.sdlsMaxAngle as in Buss & Kim.
  void compute(SolverKind kind, const SolverSettings& settings, const JacobianLayout& layout,
               const JacobianMatrix& jacobian, int rows, const TaskVector& error, double errorNorm,
               double reach, Eigen::VectorXd& step);

  // The damping λ the DLS step uses for `settings` at position error `errorNorm` on a chain of `reach`:
  // settings.damping, or with adaptive damping that value scaled down linearly once the error is below a
  // tenth of the reach, never below a tenth of settings.damping. Metres.
  static double dampingFor(const SolverSettings& settings, double errorNorm, double reach);

 private:
  template <int Rows>
  void transpose(const JacobianMatrix& jacobian, const TaskVector& error, Eigen::VectorXd& step);
  template <int Rows>
  void dampedLeastSquares(const JacobianMatrix& jacobian, const TaskVector& error, double lambda,
                          Eigen::VectorXd& step);
  // Decomposes the top `rows` rows of `jacobian` into sigma_, u_ and v_ (largest singular value first);
  // returns how many non-singular directions there are.
  int decompose(const JacobianMatrix& jacobian, int rows);
  template <int Rows>
  int decomposeRows(const JacobianMatrix& jacobian);
  void pseudoInverse(const JacobianMatrix& jacobian, int rows, const TaskVector& error, double cutoff,
                     Eigen::VectorXd& step);
  void selectivelyDamped(const JacobianMatrix& jacobian, int rows, const TaskVector& error, double maxAngle,
                         const JacobianLayout& layout, Eigen::VectorXd& step);

  Eigen::Matrix<double, 6, 1> sigma_;  // singular values, largest first (the first `count` used)
  Eigen::Matrix<double, 6, 6> u_;      // column k: the task-space direction of sigma_[k] (top `rows` rows)
  Eigen::MatrixXd v_;                  // columns × 6; column k: the joint-space direction of sigma_[k]
  Eigen::VectorXd gradient_;           // columns: Jᵀe or one singular direction's contribution
  Eigen::VectorXd columnNorms_;        // columns: SDLS ρ_j, the summed norms of each column's 3-row blocks
};

}  // namespace rigforge
