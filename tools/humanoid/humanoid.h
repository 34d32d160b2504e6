// A procedural, stylised humanoid written as glTF 2.0: a 19-joint skeleton in T-pose, a skinned
// mesh of lofted tubes (one primitive per material: skin, shirt, trousers, shoes), two
// simplified LODs referenced through MSFT_lod, and short clips ("idle", "flex"). It gives the
// engine a character to author view spaces with, whose joint names and proportions are known.
// Conventions: metres, +Y up, the character faces +Z, feet on y = 0, "_l" = the character's
// left = +X. See tools/humanoid/README.md for the layout of the file.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

#include "core/result.h"

namespace vantage::humanoid {

// Joints in parent-before-child order; the value is the node index and the skin joint index.
enum Joint : std::uint8_t {
  kHips,
  kSpine,
  kChest,
  kNeck,
  kHead,
  kShoulderL,
  kUpperArmL,
  kLowerArmL,
  kHandL,
  kShoulderR,
  kUpperArmR,
  kLowerArmR,
  kHandR,
  kUpperLegL,
  kLowerLegL,
  kFootL,
  kUpperLegR,
  kLowerLegR,
  kFootR,
  kJointCount
};

inline constexpr std::array<const char*, kJointCount> kJointNames = {
    "hips",        "spine",       "chest",       "neck",        "head",
    "shoulder_l",  "upper_arm_l", "lower_arm_l", "hand_l",      "shoulder_r",
    "upper_arm_r", "lower_arm_r", "hand_r",      "upper_leg_l", "lower_leg_l",
    "foot_l",      "upper_leg_r", "lower_leg_r", "foot_r"};

// Parent of each joint (kJointCount for the root).
inline constexpr std::array<std::uint8_t, kJointCount> kJointParents = {
    kJointCount, kHips,      kSpine, kChest,     kNeck,      kChest,     kShoulderL,
    kUpperArmL,  kLowerArmL, kChest, kShoulderR, kUpperArmR, kLowerArmR, kHips,
    kUpperLegL,  kLowerLegL, kHips,  kUpperLegR, kLowerLegR};

inline constexpr int kLodCount = 3;

// Every field has a default that gives a plausible adult. Proportions are unitless factors
// relative to that default figure (1 = default); the vertical chain (legs, torso, neck, head) is
// then scaled uniformly so that the top of the head is exactly `height` above the floor, so the
// factors change the figure's shape, never its height.
struct HumanoidParams {
  float height = 1.75f;        // metres, floor to top of head; [0.5, 3]
  float headSize = 1.0f;       // [0.5, 2] for all proportion factors
  float shoulderWidth = 1.0f;  // distance between the shoulder joints (and torso width)
  float hipWidth = 1.0f;       // distance between the hip joints (and pelvis width)
  float armLength = 1.0f;      // upper arm, forearm and hand
  float legLength = 1.0f;      // thigh and shin
  float torsoLength = 1.0f;    // pelvis to the base of the neck
  float limbThickness = 1.0f;  // radii of arms, legs, hands and neck
  // Linear RGB in [0, 1] (written as glTF baseColorFactor, which is linear).
  glm::vec3 skin{0.73f, 0.42f, 0.28f};
  glm::vec3 shirt{0.05f, 0.16f, 0.42f};
  glm::vec3 trousers{0.07f, 0.065f, 0.09f};
  glm::vec3 shoes{0.05f, 0.025f, 0.015f};
  bool clips = true;  // write the "idle" and "flex" animations
};

// Ok, or an Error "humanoid: FIELD: VALUE is ..." naming the first bad field (non-finite or out
// of its range).
Status validate(const HumanoidParams& params);

// Triangle count of each LOD mesh (all primitives), for logs and tests.
struct HumanoidStats {
  std::array<std::uint32_t, kLodCount> triangles{};
  std::array<std::uint32_t, kLodCount> vertices{};
};

// Builds the whole glTF document (one embedded buffer). Fails only if `params` is invalid.
Result<tinygltf::Model> build(const HumanoidParams& params, HumanoidStats* stats = nullptr);

enum class Container : std::uint8_t {
  kGlb,   // binary, buffer in the BIN chunk
  kGltf,  // JSON, buffer as a base64 data URI
};

// Serialises `model` to bytes (its buffer 0 is embedded either way).
Result<std::vector<std::uint8_t>> encode(const tinygltf::Model& model, Container container);

// Writes `model` to `path`; the extension (".glb" or ".gltf", any case) picks the container.
Status write(const tinygltf::Model& model, const std::string& path);

}  // namespace vantage::humanoid
