#include "viewspace/evaluator.h"

#include <cassert>

#include "viewspace/blend.h"

namespace vantage {

void prepareEvaluation(const Character& character, Evaluation& out) {
  out.pose = restPose(character);
  out.model.assign(character.nodes.size(), glm::mat4(1.0f));
  out.palette.assign(character.palette.size(), glm::mat4(1.0f));
}

void evaluate(const Character& character, const ViewSpace& viewSpace, const ViewCamera& camera,
              const StencilOptions& options, Evaluation& out) {
  assert(viewSpace.jointCount() == character.nodes.size());
  out.stencil = computeStencil(viewSpace, camera, options);
  blendPose(viewSpace, out.stencil, out.pose);
  computeModelMatrices(character, out.pose, out.model);
  computeSkinPalette(character, out.model, out.palette);
}

}  // namespace vantage
