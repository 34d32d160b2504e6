// The CPU reference evaluator: camera -> stencil -> blended local pose -> model-space joints ->
// skin palette. Every GPU pass that evaluates view spaces is held to this.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "anim/pose.h"
#include "asset/character.h"
#include "viewspace/stencil.h"
#include "viewspace/view_space.h"

namespace vantage {

struct Evaluation {
  BlendStencil stencil;
  Pose pose;
  std::vector<glm::mat4> model;    // per node
  std::vector<glm::mat4> palette;  // per palette entry
};

// Sizes `out` for `character` (allocates; call once, then evaluate() allocates nothing).
void prepareEvaluation(const Character& character, Evaluation& out);

// Precondition: viewSpace was built for character's skeleton (jointCount == nodes.size()).
void evaluate(const Character& character, const ViewSpace& viewSpace, const ViewCamera& camera,
              const StencilOptions& options, Evaluation& out);

}  // namespace vantage
