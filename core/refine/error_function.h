// The objective J(theta) of the paper (sec. 3, Part III): for ONE observation (image, intrinsics)
// and one object, the estimated eq. (1) error of candidate poses, in pixels of the 512 px
// reference patch. Implementations: OracleErrorFunction (the true error against the ground truth)
// and CriticErrorFunction (render + zoom-in + the learned critic).
#pragma once

#include <memory>
#include <vector>

#include "core/geometry/rigid3.h"

namespace ppc {

class ErrorBackend;

class ErrorFunction {
 public:
  virtual ~ErrorFunction() = default;

  // Estimated errors (px, reference patch) of `cam_from_model` candidates (mm), one per pose, in
  // order. Every pose has its centre in front of the camera (z > 0). Called once per iteration
  // with the whole finite-difference stencil, so an implementation can batch its work.
  virtual std::vector<double> Evaluate(const std::vector<Rigid3d>& cam_from_model) = 0;

  // A backend that evaluates the batches of several error functions in one pass (e.g. one render
  // batch and one forward pass for all instances of a frame); nullptr if there is none.
  virtual ErrorBackend* backend() { return nullptr; }
};

// Evaluates batches of several ErrorFunctions that share it in one pass.
class ErrorBackend {
 public:
  virtual ~ErrorBackend() = default;
  // result[i] = functions[i]->Evaluate(poses[i]), computed jointly. All functions return this
  // backend from backend().
  virtual std::vector<std::vector<double>> EvaluateMany(const std::vector<ErrorFunction*>& functions,
                                                        const std::vector<std::vector<Rigid3d>>& poses) = 0;
};

// result[i] = functions[i]->Evaluate(poses[i]); functions sharing a backend go through one
// EvaluateMany call, the others one Evaluate call each.
std::vector<std::vector<double>> EvaluateJointly(const std::vector<ErrorFunction*>& functions,
                                                 const std::vector<std::vector<Rigid3d>>& poses);

// The mean of several error functions of one observation: J(theta) = (1/M) sum_m J_m(theta), e.g.
// two critics of the object trained with different seeds (ppc_eval's `ensemble.critics`). Critics
// trained apart err apart, and their mean has fewer of either's small-scale bumps for refinement
// to follow (docs/training.md, "Two critics in one objective"). Every ensemble shares one backend
// that evaluates member m of all the functions of a call through EvaluateJointly, so members
// sharing a backend (one object's critic) are still batched across instances and frames; each
// member makes its own patches.
class EnsembleErrorFunction : public ErrorFunction {
 public:
  // @param members  at least one error function, all of the same observation and object
  explicit EnsembleErrorFunction(std::vector<std::unique_ptr<ErrorFunction>> members);
  std::vector<double> Evaluate(const std::vector<Rigid3d>& cam_from_model) override;
  ErrorBackend* backend() override;
  const std::vector<std::unique_ptr<ErrorFunction>>& members() const { return members_; }

 private:
  std::vector<std::unique_ptr<ErrorFunction>> members_;
};

}  // namespace ppc
