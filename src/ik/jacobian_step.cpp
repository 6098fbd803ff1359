#include "jacobian_step.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace rigforge {
namespace {

// Below this, a quantity that should be divided by is treated as zero (the step is then zero).
constexpr double kTinySingularValue = 1e-30;
// Eigenvalues of JJᵀ below this × the largest are rounding (σ below about 10⁻⁷ × σmax): singular.
constexpr double kSingularEigenvalue = 1e-14;
// Adaptive damping: full λ above this fraction of the reach as position error, and never below this
// fraction of λ.
constexpr double kAdaptiveErrorFraction = 0.1;
constexpr double kAdaptiveFloor = 0.1;

// Scales `step` so that no joint turns by more than `maxAngle` radians.
void clampJointAngles(const JacobianLayout& layout, double maxAngle, Eigen::VectorXd& step) {
  const double largest = layout.largestJointAngle(step);
  if (largest > maxAngle) step *= maxAngle / largest;
}

// J·Jᵀ of the top `Rows` rows of `jacobian`, as a sum of fixed-size outer products (Eigen's rank update goes
// through its general self-adjoint product, several times slower at this size).
template <int Rows>
Eigen::Matrix<double, Rows, Rows> normalMatrix(const JacobianMatrix& jacobian) {
  Eigen::Matrix<double, Rows, Rows> normal = Eigen::Matrix<double, Rows, Rows>::Zero();
  for (int c = 0; c < jacobian.cols(); ++c) {
    const Eigen::Matrix<double, Rows, 1> column = jacobian.col(c).template head<Rows>();
    normal.noalias() += column * column.transpose();
  }
  return normal;
}

}  // namespace

void JacobianStep::bind(int columns) {
  sigma_.setZero();
  u_.setZero();
  v_.setZero(columns, 6);
  gradient_.setZero(columns);
  columnNorms_.setZero(columns);
}

double JacobianStep::dampingFor(const SolverSettings& settings, double errorNorm, double reach) {
  if (!settings.adaptiveDamping || reach <= 0.0) return settings.damping;
  const double scale = std::clamp(errorNorm / (kAdaptiveErrorFraction * reach), kAdaptiveFloor, 1.0);
  return settings.damping * scale;
}

void JacobianStep::compute(SolverKind kind, const SolverSettings& settings, const JacobianLayout& layout,
                           const JacobianMatrix& jacobian, int rows, const TaskVector& error,
                           double errorNorm, double reach, Eigen::VectorXd& step) {
  switch (kind) {
    case SolverKind::kJacobianTranspose:
      if (rows == 3) {
        transpose<3>(jacobian, error, step);
      } else {
        transpose<6>(jacobian, error, step);
      }
      clampJointAngles(layout, settings.maxStepAngle, step);
      return;
    case SolverKind::kPseudoInverse:
      pseudoInverse(jacobian, rows, error, settings.singularValueCutoff, step);
      clampJointAngles(layout, settings.maxStepAngle, step);
      return;
    case SolverKind::kSelectivelyDamped:
      selectivelyDamped(jacobian, rows, error, settings.sdlsMaxAngle, layout, step);
      return;
    default: {
      const double lambda = dampingFor(settings, errorNorm, reach);
      if (rows == 3) {
        dampedLeastSquares<3>(jacobian, error, lambda, step);
      } else {
        dampedLeastSquares<6>(jacobian, error, lambda, step);
      }
      clampJointAngles(layout, settings.maxStepAngle, step);
      return;
    }
  }
}

template <int Rows>
void JacobianStep::transpose(const JacobianMatrix& jacobian, const TaskVector& error, Eigen::VectorXd& step) {
  using Vector = Eigen::Matrix<double, Rows, 1>;
  const Vector e = error.head<Rows>();
  Vector jjte = Vector::Zero();
  for (int c = 0; c < jacobian.cols(); ++c) {
    const auto column = jacobian.col(c).template head<Rows>();
    step[c] = column.dot(e);
    jjte += step[c] * column;
  }
  const double denominator = jjte.squaredNorm();
  if (denominator < kTinySingularValue) {
    step.setZero();
    return;
  }
  step *= e.dot(jjte) / denominator;
}

template <int Rows>
void JacobianStep::dampedLeastSquares(const JacobianMatrix& jacobian, const TaskVector& error, double lambda,
                                      Eigen::VectorXd& step) {
  using Matrix = Eigen::Matrix<double, Rows, Rows>;
  const Matrix normal = normalMatrix<Rows>(jacobian) + Matrix::Identity() * (lambda * lambda);
  const Eigen::LDLT<Matrix, Eigen::Lower> ldlt(normal);
  const Eigen::Matrix<double, Rows, 1> y = ldlt.solve(error.head<Rows>());
  for (int c = 0; c < jacobian.cols(); ++c) step[c] = jacobian.col(c).template head<Rows>().dot(y);
  if (!step.allFinite()) step.setZero();
}

int JacobianStep::decompose(const JacobianMatrix& jacobian, int rows) {
  return rows == 3 ? decomposeRows<3>(jacobian) : decomposeRows<6>(jacobian);
}

template <int Rows>
int JacobianStep::decomposeRows(const JacobianMatrix& jacobian) {
  using Matrix = Eigen::Matrix<double, Rows, Rows>;
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(normalMatrix<Rows>(jacobian));
  const auto& values = eigen.eigenvalues();  // ascending
  const double largest = values[Rows - 1];
  if (!(largest > kTinySingularValue * kTinySingularValue)) return 0;
  int count = 0;
  for (int k = Rows - 1; k >= 0 && values[k] > kSingularEigenvalue * largest; --k, ++count) {
    sigma_[count] = std::sqrt(values[k]);
    u_.col(count).template head<Rows>() = eigen.eigenvectors().col(k);
    v_.col(count).noalias() = jacobian.template topRows<Rows>().transpose() * eigen.eigenvectors().col(k);
    v_.col(count) /= sigma_[count];
  }
  return count;
}

void JacobianStep::pseudoInverse(const JacobianMatrix& jacobian, int rows, const TaskVector& error,
                                 double cutoff, Eigen::VectorXd& step) {
  const int count = decompose(jacobian, rows);
  step.setZero();
  if (count == 0) return;
  const double floor = cutoff * sigma_[0];
  for (int i = 0; i < count && sigma_[i] > floor; ++i) {
    const double alpha = u_.col(i).head(rows).dot(error.head(rows)) / sigma_[i];
    step += alpha * v_.col(i);
  }
}

void JacobianStep::selectivelyDamped(const JacobianMatrix& jacobian, int rows, const TaskVector& error,
                                     double maxAngle, const JacobianLayout& layout, Eigen::VectorXd& step) {
  const int count = decompose(jacobian, rows);
  step.setZero();
  if (count == 0) return;
  // ρ_j: how far the effector's position and orientation move per radian of column j.
  for (int c = 0; c < jacobian.cols(); ++c) {
    columnNorms_[c] = jacobian.col(c).head<3>().norm() + (rows == 6 ? jacobian.col(c).tail<3>().norm() : 0.0);
  }
  for (int i = 0; i < count; ++i) {
    const double alpha = u_.col(i).head(rows).dot(error.head(rows));
    // N_i: the size of the task change along u_i (one norm per 3-row block); M_i: the effector motion the
    // joint changes of direction i cause, per unit of that change.
    double n = u_.col(i).head<3>().norm();
    if (rows == 6) n += u_.col(i).segment<3>(3).norm();
    const double m = v_.col(i).cwiseAbs().dot(columnNorms_) / sigma_[i];
    const double gamma = m > n ? maxAngle * n / m : maxAngle;
    gradient_ = (alpha / sigma_[i]) * v_.col(i);
    clampJointAngles(layout, gamma, gradient_);
    step += gradient_;
  }
  clampJointAngles(layout, maxAngle, step);
}

}  // namespace rigforge
