// Poses and what turns them into a skin palette: sampling a clip at a time, the hierarchy
// (local -> model, one forward loop over parent-before-child nodes), the palette
// (model * inverseBind) and the CPU skinning reference the GPU is tested against.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "asset/character.h"

namespace vantage {

// A character pose: one local transform per node, plus every morph slot's weights.
struct Pose {
  std::vector<Transform> locals;    // size == Character::nodes.size()
  std::vector<float> morphWeights;  // size == Character::morphWeightCount
};

// The rest pose from the file (node TRS and rest morph weights).
Pose restPose(const Character& character);

// Overwrites the channels' targets in `pose` with `clip` sampled at time `t` (clamped to
// [0, duration]). STEP, LINEAR (slerp for rotations) and CUBICSPLINE (Hermite, rotation
// normalised) as the glTF specification defines them. Precondition: pose sized for character.
void sampleClip(const Character& character, const Clip& clip, float t, Pose& pose);

// model[i] = model[parent[i]] * local[i]. `model` must have nodes.size() entries.
void computeModelMatrices(const Character& character, const Pose& pose, std::span<glm::mat4> model);

// palette[i] = model[palette[i].node] * palette[i].inverseBind. `palette` sized to the palette.
void computeSkinPalette(const Character& character, std::span<const glm::mat4> model,
                        std::span<glm::mat4> palette);

struct SkinnedVertex {
  glm::vec3 position;
  glm::vec3 normal;  // normalised
};

// CPU reference skinning: morph targets first (weights from the pose), then linear blend
// skinning with the palette. This is the exact math skin.comp runs. `out` sized to vertices.
void skinVertices(const Character& character, const Pose& pose, std::span<const glm::mat4> palette,
                  std::span<SkinnedVertex> out);

// Every vertex in the rest pose, in model space (static scenery: ray casts, world-space meshes).
std::vector<SkinnedVertex> restVertices(const Character& character);

}  // namespace vantage
