// The training loop in the shape of pytorch/examples (cpp/): TrainStep (one optimiser step of the
// loss), TrainEpoch (the step-LR schedule and one epoch of loader batches) and Evaluate (no-grad
// scoring of the validation set), on a TrainModel (critic, its moving average, Adam). ppc_train's
// RunTraining (train/trainer.h) and `ppc_eval bench` both run exactly these.
#pragma once

#include <torch/torch.h>

#include <functional>
#include <memory>
#include <vector>

#include "core/model/critic.h"
#include "core/training/batch_loader.h"
#include "core/training/sample_builder.h"
#include "core/training/train_options.h"
#include "core/training/val_metrics.h"

namespace ppc {

// A batch of training samples as tensors on the device.
struct Batch {
  torch::Tensor obs, rend;  // N x 3 x S x S float RGB in [0, 1]
  torch::Tensor seg;        // N x 1 x S/16 x S/16 segmentation target in [0, 1]
  torch::Tensor target;     // N saturated eq. (1) targets, reference-patch px
  torch::Tensor mismatch;   // N x 1 x S/16 x S/16; undefined without model.mismatch_head
  std::vector<double> target_px, true_px;
  std::vector<Proposal> proposals;
  std::vector<int> groups;       // TrainingSample::group of each sample
  torch::Tensor pair_a, pair_b;  // int64 indices of every pair a < b of one group; undefined if none
};

// The samples as tensors on `device`; pair_a / pair_b list the pairs of samples with the same
// TrainingSample::group >= 0.
Batch ToBatch(const std::vector<TrainingSample>& samples, const torch::Device& device);

// The loss of a batch (appendix A.2): reproj_weight * L1(error, target) (with reproj_log_offset_px
// > 0 between log(e + offset)) + seg_weight * BCE(seg) [+ mismatch_weight * BCE(mismatch)]
// [+ pair_weight * mean over the batch's pairs of |(e_a - e_b) - (t_a - t_b)|].
struct CriticLoss {
  torch::Tensor total, l1, bce;
  torch::Tensor pair;  // train.pair_weight's term; undefined when off or the batch has no pair
};
CriticLoss ComputeLoss(const CriticOutput& out, const Batch& batch, const ScheduleOptions& schedule);

// What training updates: the critic, with train.weight_average > 0 the moving average of its
// weights (and BatchNorm statistics), the Adam optimiser and the step count.
struct TrainModel {
  // Seeds torch by (train.seed, 1), builds the critic (FlowNet2-S weights if train.pretrained, a ppc
  // critic's if train.init: ConfigError if its model options or patch geometry are not this run's) and
  // its average on `device`, and the optimiser (train.lr, train.weight_decay).
  TrainModel(const TrainOptions& options, const torch::Device& device);
  Critic critic;
  Critic averaged{nullptr};  // null without weight_average
  std::unique_ptr<torch::optim::Adam> adam;
  torch::Device device;
  int64_t step = 0;
  // Data-parallel training (train/distributed.h sets these; unset in a single process): this
  // process's rank (its dropout draws differ from the other ranks'), the mean over the ranks of the
  // gradients after backward, of BatchNorm's running statistics after each step, and of a value
  // (the logged losses).
  int rank = 0;
  std::function<void(const std::vector<torch::Tensor>&)> average_gradients, average_tensors;
  std::function<double(double)> average_value;
  // The weights validation scores and critic.pt holds: the average when there is one.
  Critic& Scored() { return averaged ? averaged : critic; }
  Critic* averaged_or_null() { return averaged ? &averaged : nullptr; }
};

struct StepLosses {
  double loss = 0, l1 = 0, bce = 0;
};

// One optimiser step on `batch` of epoch `epoch` (0-based), index `batch_index`: dropout seeded by
// (train.seed, 2, epoch, batch_index), forward, loss, backward, Adam, then the moving average.
// std::runtime_error on a non-finite loss.
StepLosses TrainStep(
    TrainModel& model, const Batch& batch, const ScheduleOptions& schedule, int epoch, int batch_index);

// The learning rate of epoch `epoch` (0-based): lr * lr_gamma^(epoch / lr_step_epochs).
double EpochLr(const ScheduleOptions& schedule, int epoch);

// One epoch: sets the epoch's learning rate, then train.batches_per_epoch TrainSteps on the
// loader's next batches; `on_step(batch_index, lr, losses)` after each. Returns the mean loss.
double TrainEpoch(TrainModel& model,
                  BatchLoader& loader,
                  const ScheduleOptions& schedule,
                  int epoch,
                  const std::function<void(int, double, const StepLosses&)>& on_step);

// Scores `critic` on the validation batches (NoGradGuard, eval(), then train() again);
// `predictions` receives one row per sample (val_predictions.csv).
ValMetrics Evaluate(Critic& critic, const std::vector<Batch>& val, std::vector<ValPrediction>* predictions);

}  // namespace ppc
