#include "anim/pose.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace vantage {
namespace {

// Where time t falls among a channel's keys: between k0 and k1 at fraction s of the interval
// dt, or exactly on/outside the keys (k0 == k1, s = 0), which holds that key's value.
struct KeySpan {
  std::size_t k0 = 0, k1 = 0;
  float s = 0.0f;
  float dt = 0.0f;
};

KeySpan findKeys(const std::vector<float>& times, float t) {
  const std::size_t last = times.size() - 1;
  if (t <= times.front()) return {0, 0, 0.0f, 0.0f};
  if (t >= times.back()) return {last, last, 0.0f, 0.0f};
  // times[k0] <= t < times[k1], so dt > 0 even when keys repeat.
  const std::size_t k1 =
      std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
  const std::size_t k0 = k1 - 1;
  const float dt = times[k1] - times[k0];
  return {k0, k1, (t - times[k0]) / dt, dt};
}

// The value of key k (for CUBICSPLINE the middle of in-tangent, value, out-tangent).
const float* keyValue(const Channel& ch, std::size_t k) {
  if (ch.interpolation == Interpolation::kCubicSpline)
    return ch.values.data() + (3 * k + 1) * ch.components;
  return ch.values.data() + k * ch.components;
}

// Component-wise STEP / LINEAR / CUBICSPLINE (glTF 2.0 appendix C; tangents scaled by dt).
void sampleComponents(const Channel& ch, const KeySpan& span, float* out) {
  const std::size_t n = ch.components;
  const float* v0 = keyValue(ch, span.k0);
  if (span.k0 == span.k1 || ch.interpolation == Interpolation::kStep) {
    std::copy(v0, v0 + n, out);
    return;
  }
  const float* v1 = keyValue(ch, span.k1);
  const float s = span.s;
  if (ch.interpolation == Interpolation::kLinear) {
    for (std::size_t c = 0; c < n; ++c) out[c] = v0[c] + (v1[c] - v0[c]) * s;
    return;
  }
  const float* b0 = v0 + n;  // out-tangent of k0
  const float* a1 = v1 - n;  // in-tangent of k1
  const float s2 = s * s, s3 = s2 * s;
  const float h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const float h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  for (std::size_t c = 0; c < n; ++c)
    out[c] = h00 * v0[c] + h10 * span.dt * b0[c] + h01 * v1[c] + h11 * span.dt * a1[c];
}

glm::quat toQuat(const float* xyzw) {
  return glm::quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

// Slerp along the shorter arc; nlerp where the angle is too small for slerp to be accurate.
glm::quat slerpShortest(const glm::quat& a, glm::quat b, float s) {
  float d = glm::dot(a, b);
  if (d < 0.0f) {
    b = -b;
    d = -d;
  }
  if (d > 0.9995f) return glm::normalize(a * (1.0f - s) + b * s);
  const float theta = std::acos(d);
  const float sinTheta = std::sin(theta);
  return glm::normalize(a * (std::sin((1.0f - s) * theta) / sinTheta) +
                        b * (std::sin(s * theta) / sinTheta));
}

glm::quat sampleRotation(const Channel& ch, const KeySpan& span) {
  if (ch.interpolation == Interpolation::kLinear && span.k0 != span.k1)
    return slerpShortest(glm::normalize(toQuat(keyValue(ch, span.k0))),
                         glm::normalize(toQuat(keyValue(ch, span.k1))), span.s);
  float q[4];
  sampleComponents(ch, span, q);
  const glm::quat r = toQuat(q);
  const float len = glm::length(r);
  return len > 0.0f ? r / len : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
}

const MorphSlot* slotOfNode(const Character& character, std::uint32_t node) {
  for (const MorphSlot& slot : character.morphSlots)
    if (slot.node == node) return &slot;
  return nullptr;
}

}  // namespace

Pose restPose(const Character& character) {
  Pose pose;
  pose.locals.reserve(character.nodes.size());
  for (const Node& node : character.nodes) pose.locals.push_back(node.rest);
  pose.morphWeights.assign(character.morphWeightCount, 0.0f);
  for (const MorphSlot& slot : character.morphSlots)
    std::copy(slot.restWeights.begin(), slot.restWeights.end(),
              pose.morphWeights.begin() + slot.weightOffset);
  return pose;
}

void sampleClip(const Character& character, const Clip& clip, float t, Pose& pose) {
  assert(pose.locals.size() == character.nodes.size());
  assert(pose.morphWeights.size() == character.morphWeightCount);
  t = std::clamp(t, 0.0f, clip.duration);
  for (const Channel& ch : clip.channels) {
    if (ch.times.empty() || ch.node >= pose.locals.size()) continue;
    const KeySpan span = findKeys(ch.times, t);
    Transform& local = pose.locals[ch.node];
    float v[3];
    switch (ch.path) {
      case ChannelPath::kTranslation:
        sampleComponents(ch, span, v);
        local.translation = glm::vec3(v[0], v[1], v[2]);
        break;
      case ChannelPath::kScale:
        sampleComponents(ch, span, v);
        local.scale = glm::vec3(v[0], v[1], v[2]);
        break;
      case ChannelPath::kRotation:
        local.rotation = sampleRotation(ch, span);
        break;
      case ChannelPath::kWeights: {
        const MorphSlot* slot = slotOfNode(character, ch.node);
        if (!slot || slot->targetCount != ch.components) break;  // importer guarantees a match
        sampleComponents(ch, span, pose.morphWeights.data() + slot->weightOffset);
        break;
      }
    }
  }
}

void computeModelMatrices(const Character& character, const Pose& pose,
                          std::span<glm::mat4> model) {
  assert(model.size() == character.nodes.size());
  assert(pose.locals.size() == character.nodes.size());
  for (std::size_t i = 0; i < character.nodes.size(); ++i) {
    const glm::mat4 local = toMatrix(pose.locals[i]);
    const std::uint32_t parent = character.nodes[i].parent;
    assert(parent == kNoIndex || parent < i);
    model[i] = parent == kNoIndex ? local : model[parent] * local;
  }
}

void computeSkinPalette(const Character& character, std::span<const glm::mat4> model,
                        std::span<glm::mat4> palette) {
  assert(palette.size() == character.palette.size());
  for (std::size_t i = 0; i < character.palette.size(); ++i) {
    const PaletteEntry& entry = character.palette[i];
    assert(entry.node < model.size());
    palette[i] = model[entry.node] * entry.inverseBind;
  }
}

void skinVertices(const Character& character, const Pose& pose, std::span<const glm::mat4> palette,
                  std::span<SkinnedVertex> out) {
  assert(out.size() == character.vertices.size());
  assert(palette.size() == character.palette.size());
  for (const Primitive& prim : character.primitives) {
    const MorphSlot* slot =
        prim.morphSlot == kNoIndex ? nullptr : &character.morphSlots[prim.morphSlot];
    for (std::uint32_t v = 0; v < prim.vertexCount; ++v) {
      const Vertex& in = character.vertices[prim.firstVertex + v];
      // 1. Morph targets, in mesh space.
      glm::vec3 p = in.position, n = in.normal;
      if (slot) {
        for (std::uint32_t k = 0; k < slot->targetCount; ++k) {
          const float w = pose.morphWeights[slot->weightOffset + k];
          const MorphDelta& d =
              character.morphDeltas[prim.firstDelta + std::size_t(k) * prim.vertexCount + v];
          p += w * d.position;
          n += w * d.normal;
        }
      }
      // 2. Linear blend skinning; normals through the upper 3x3 of the same matrices.
      glm::vec4 skinned(0.0f);
      glm::vec3 normal(0.0f);
      for (int i = 0; i < 4; ++i) {
        const glm::mat4& m = palette[in.joints[i]];
        skinned += in.weights[i] * (m * glm::vec4(p, 1.0f));
        normal += in.weights[i] * (glm::mat3(m) * n);
      }
      SkinnedVertex& o = out[prim.firstVertex + v];
      o.position = glm::vec3(skinned);
      const float len2 = glm::dot(normal, normal);
      const float inLen2 = glm::dot(n, n);
      // A degenerate blend keeps the (morphed) input normal; a zero input normal stays zero.
      o.normal = len2 > 0.0f ? normal * (1.0f / std::sqrt(len2))
                             : (inLen2 > 0.0f ? n * (1.0f / std::sqrt(inLen2)) : n);
    }
  }
}

std::vector<SkinnedVertex> restVertices(const Character& character) {
  std::vector<glm::mat4> model(character.nodes.size()), palette(character.palette.size());
  const Pose rest = restPose(character);
  computeModelMatrices(character, rest, model);
  computeSkinPalette(character, model, palette);
  std::vector<SkinnedVertex> out(character.vertices.size());
  skinVertices(character, rest, palette, out);
  return out;
}

}  // namespace vantage
