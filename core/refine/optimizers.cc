#include "core/refine/optimizers.h"

#include <cmath>

#include "core/util/check.h"

namespace ppc {

AdamState::AdamState(int dim, double beta1, double beta2, double epsilon)
    : beta1_(beta1), beta2_(beta2), epsilon_(epsilon), m_(Eigen::VectorXd::Zero(dim)), v_(Eigen::VectorXd::Zero(dim)) {}

Eigen::VectorXd AdamState::Step(const Eigen::VectorXd& grad, double step) {
  PPC_CHECK_EQ(grad.size(), m_.size());
  ++t_;
  m_ = beta1_ * m_ + (1.0 - beta1_) * grad;
  v_ = beta2_ * v_ + (1.0 - beta2_) * grad.cwiseAbs2();
  const double c1 = 1.0 - std::pow(beta1_, t_);
  const double c2 = 1.0 - std::pow(beta2_, t_);
  const Eigen::ArrayXd m_hat = m_.array() / c1;
  const Eigen::ArrayXd v_hat = v_.array() / c2;
  return (-step * m_hat / (v_hat.sqrt() + epsilon_)).matrix();
}

MomentumSgdState::MomentumSgdState(int dim, double momentum)
    : momentum_(momentum), velocity_(Eigen::VectorXd::Zero(dim)) {}

Eigen::VectorXd MomentumSgdState::Step(const Eigen::VectorXd& grad, double step) {
  PPC_CHECK_EQ(grad.size(), velocity_.size());
  velocity_ = started_ ? Eigen::VectorXd(momentum_ * velocity_ + grad) : grad;
  started_ = true;
  return -step * velocity_;
}

}  // namespace ppc
