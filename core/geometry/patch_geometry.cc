#include "core/geometry/patch_geometry.h"

#include "core/util/check.h"

namespace ppc {

void PatchGeometry::Check() const {
  PPC_CHECK_GT(zoom_scale, 0.0);
  PPC_CHECK_GT(reference_size, 0);
  PPC_CHECK_GT(input_size, 0);
  PPC_CHECK_GT(render_size, 0);
  PPC_CHECK_LE(render_size, input_size);
  PPC_CHECK_LE(input_size, 4096);  // resource limits: checked before a patch is allocated
  PPC_CHECK_LE(reference_size, 4096);
  PPC_CHECK_GE(render_supersample, 1);
  PPC_CHECK_LE(render_supersample, 8);
}

}  // namespace ppc
