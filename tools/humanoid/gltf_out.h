// Internal to vantage_humanoid: turning the skeleton and LOD bodies into a glTF document.
#pragma once

#include <array>

#include <tiny_gltf.h>

#include "body.h"

namespace vantage::humanoid {

// The whole document: joints as nodes 0..kJointCount-1 (Joint order), then "lod0".."lod2",
// the skin, one material per region, and (if params.clips) the clips.
tinygltf::Model assemble(const HumanoidParams& params, const Skeleton& skeleton,
                         const std::array<Body, kLodCount>& lods);

// Appends the "idle" and "flex" rotation clips (targets: the joint nodes).
void addClips(tinygltf::Model& model);

}  // namespace vantage::humanoid
