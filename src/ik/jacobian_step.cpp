#include "jacobian_step.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace rigforge {
namespace {

constexpr unsigned kSvdOptions = Eigen::ComputeThinU | Eigen::ComputeThinV;
// Below this, a quantity that should be divided by is treated as zero (the step is then zero).
constexpr double kTinySingularValue = 1e-30;
// Adaptive damping: full λ above this fraction of the reach as position error, and never below this
// fraction of λ.
constexpr double kAdaptiveErrorFraction = 0.1;
constexpr double kAdaptiveFloor = 0.1;

// Scales `step` so that no joint turns by more than `maxAngle` radians.
void clampJointAngles(const JacobianLayout& layout, double maxAngle, Eigen::VectorXd& step) {
  const double largest = layout.largestJointAngle(step);
  if (largest > maxAngle) step *= maxAngle / largest;
}

}  // namespace

void JacobianStep::bind(int columns) {
  rows3_.setZero(3, columns);
  rows6_.setZero(6, columns);
  svd3_ = Eigen::JacobiSVD<Eigen::MatrixXd>(3, columns, kSvdOptions);
  svd6_ = Eigen::JacobiSVD<Eigen::MatrixXd>(6, columns, kSvdOptions);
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
  // J·Jᵀ + λ²·I as a sum of fixed-size outer products (Eigen's rank update goes through its general
  // self-adjoint product, several times slower at this size).
  Matrix normal = Matrix::Identity() * (lambda * lambda);
  for (int c = 0; c < jacobian.cols(); ++c) {
    const Eigen::Matrix<double, Rows, 1> column = jacobian.col(c).template head<Rows>();
    normal.noalias() += column * column.transpose();
  }
  const Eigen::LDLT<Matrix, Eigen::Lower> ldlt(normal);
  const Eigen::Matrix<double, Rows, 1> y = ldlt.solve(error.head<Rows>());
  for (int c = 0; c < jacobian.cols(); ++c) step[c] = jacobian.col(c).template head<Rows>().dot(y);
  if (!step.allFinite()) step.setZero();
}

const Eigen::JacobiSVD<Eigen::MatrixXd>& JacobianStep::decompose(const JacobianMatrix& jacobian, int rows) {
  if (rows == 3) {
    rows3_ = jacobian.topRows<3>();
    svd3_.compute(rows3_, kSvdOptions);
    return svd3_;
  }
  rows6_ = jacobian;
  svd6_.compute(rows6_, kSvdOptions);
  return svd6_;
}

void JacobianStep::pseudoInverse(const JacobianMatrix& jacobian, int rows, const TaskVector& error,
                                 double cutoff, Eigen::VectorXd& step) {
  const Eigen::JacobiSVD<Eigen::MatrixXd>& svd = decompose(jacobian, rows);
  const auto& sigma = svd.singularValues();
  const auto& u = svd.matrixU();
  const auto& v = svd.matrixV();
  step.setZero();
  if (sigma.size() == 0 || sigma[0] < kTinySingularValue) return;
  const double floor = cutoff * sigma[0];
  for (int i = 0; i < sigma.size(); ++i) {
    if (sigma[i] <= floor) break;  // singular values come sorted, largest first
    const double alpha = u.col(i).dot(error.head(rows)) / sigma[i];
    step += alpha * v.col(i);
  }
}

void JacobianStep::selectivelyDamped(const JacobianMatrix& jacobian, int rows, const TaskVector& error,
                                     double maxAngle, const JacobianLayout& layout, Eigen::VectorXd& step) {
  const Eigen::JacobiSVD<Eigen::MatrixXd>& svd = decompose(jacobian, rows);
  const auto& sigma = svd.singularValues();
  const auto& u = svd.matrixU();
  const auto& v = svd.matrixV();
  step.setZero();
  if (sigma.size() == 0 || sigma[0] < kTinySingularValue) return;
  // ρ_j: how far the effector's position and orientation move per radian of column j.
  for (int c = 0; c < jacobian.cols(); ++c) {
    columnNorms_[c] = jacobian.col(c).head<3>().norm() + (rows == 6 ? jacobian.col(c).tail<3>().norm() : 0.0);
  }
  const double floor = 1e-12 * sigma[0];
  for (int i = 0; i < sigma.size(); ++i) {
    if (sigma[i] <= floor) break;
    const double alpha = u.col(i).dot(error.head(rows));
    // N_i: the size of the task change along u_i (one norm per 3-row block); M_i: the effector motion the
    // joint changes of direction i cause, per unit of that change.
    double n = u.col(i).head<3>().norm();
    if (rows == 6) n += u.col(i).tail<3>().norm();
    const double m = v.col(i).cwiseAbs().dot(columnNorms_) / sigma[i];
    const double gamma = m > n ? maxAngle * n / m : maxAngle;
    gradient_ = (alpha / sigma[i]) * v.col(i);
    clampJointAngles(layout, gamma, gradient_);
    step += gradient_;
  }
  clampJointAngles(layout, maxAngle, step);
}

}  // namespace rigforge
