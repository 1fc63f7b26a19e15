// The decoupled first-order optimisers of the refiner (paper sec. 3, "Optimization Scheme"):
// Adam (Kingma & Ba, with bias correction) for theta_r and theta_d, SGD with momentum for theta_l.
// Each returns the increment to add to its parameter block; the caller supplies the scheduled step.
#pragma once

#include <Eigen/Core>

namespace ppc {

class AdamState {
 public:
  // @param dim      size of the parameter block
  // @param beta1    decay of the first moment (paper: 0.6 rotation, 0.4 depth)
  // @param beta2    decay of the second moment (paper: 0.9)
  // @param epsilon  denominator guard
  AdamState(int dim, double beta1, double beta2, double epsilon);
  // The increment -step * m_hat / (sqrt(v_hat) + epsilon) for gradient `grad`.
  Eigen::VectorXd Step(const Eigen::VectorXd& grad, double step);

 private:
  double beta1_, beta2_, epsilon_;
  int t_ = 0;
  Eigen::VectorXd m_, v_;
};

class MomentumSgdState {
 public:
  MomentumSgdState(int dim, double momentum);
  // PyTorch's form: v = momentum v + grad (v = grad at the first step); increment -step v.
  Eigen::VectorXd Step(const Eigen::VectorXd& grad, double step);

 private:
  double momentum_;
  bool started_ = false;
  Eigen::VectorXd velocity_;
};

}  // namespace ppc
