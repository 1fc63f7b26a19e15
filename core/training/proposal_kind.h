// The four kinds of training proposal (paper appendix A.3; core/training/proposal_sampler.h) and
// their names in val_predictions.csv and the validation scatter.
#pragma once

#include "core/util/enum_names.h"

namespace ppc {

enum class ProposalKind { kRotation, kLateral, kDepth, kJoint };

inline const EnumNameTable<ProposalKind>& EnumNames(ProposalKind) {
  static const EnumNameTable<ProposalKind> names = {{ProposalKind::kRotation, "rotation"},
                                                    {ProposalKind::kLateral, "lateral"},
                                                    {ProposalKind::kDepth, "depth"},
                                                    {ProposalKind::kJoint, "joint"}};
  return names;
}

}  // namespace ppc
