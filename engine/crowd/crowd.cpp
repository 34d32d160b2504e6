#include "crowd/crowd.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/pose.h"
#include "core/math.h"

namespace vantage {

glm::mat4 placementMatrix(const Instance& in) {
  glm::mat4 m = glm::rotate(glm::mat4(1.0f), in.yaw, glm::vec3(0.0f, 1.0f, 0.0f));
  m[0] *= in.scale;
  m[1] *= in.scale;
  m[2] *= in.scale;
  m[3] = glm::vec4(in.position, 1.0f);
  return m;
}

namespace {

float maxComponent(const glm::vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// Upper bound on |M x| / |x| for the linear part of M (Frobenius norm).
float linearNorm(const glm::mat4& m) {
  float s = 0.0f;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) s += m[c][r] * m[c][r];
  return std::sqrt(s);
}

}  // namespace

BoundingSphere computeConservativeBound(const Character& c, const ViewSpace& vs) {
  const std::size_t n = c.nodes.size();
  // Per node over all key poses: longest local translation, largest scale; root positions' box.
  std::vector<float> maxLength(n, 0.0f), maxScale(n, 0.0f);
  glm::vec3 rootMin(INFINITY), rootMax(-INFINITY);
  std::vector<float> maxMorph(c.morphWeightCount, 0.0f);
  for (const Pose& p : vs.poses()) {
    for (std::size_t j = 0; j < n; ++j) {
      const Transform& t = p.locals[j];
      maxScale[j] = std::max(maxScale[j], maxComponent(t.scale));
      if (c.nodes[j].parent == kNoIndex) {
        rootMin = glm::min(rootMin, t.translation);
        rootMax = glm::max(rootMax, t.translation);
      } else {
        maxLength[j] = std::max(maxLength[j], glm::length(t.translation));
      }
    }
    for (std::size_t m = 0; m < maxMorph.size(); ++m)
      maxMorph[m] = std::max(maxMorph[m], std::abs(p.morphWeights[m]));
  }
  if (vs.poses().empty()) rootMin = rootMax = glm::vec3(0.0f);
  // Along each chain: the farthest a joint can be from its root, and the scale it carries.
  std::vector<float> reach(n, 0.0f), scale(n, 1.0f);
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint32_t p = c.nodes[j].parent;
    if (p == kNoIndex) {
      scale[j] = maxScale[j];
    } else {
      reach[j] = reach[p] + scale[p] * maxLength[j];
      scale[j] = scale[p] * maxScale[j];
    }
  }
  // Morph displacement bound per vertex, then the farthest skinned vertex.
  float farthest = 0.0f;
  for (const Primitive& prim : c.primitives) {
    for (std::uint32_t v = 0; v < prim.vertexCount; ++v) {
      const Vertex& vert = c.vertices[prim.firstVertex + v];
      float morph = 0.0f;
      if (prim.morphSlot != kNoIndex) {
        const MorphSlot& slot = c.morphSlots[prim.morphSlot];
        for (std::uint32_t k = 0; k < slot.targetCount; ++k)
          morph += maxMorph[slot.weightOffset + k] *
                   glm::length(c.morphDeltas[prim.firstDelta + k * prim.vertexCount + v].position);
      }
      for (int i = 0; i < 4; ++i) {
        if (vert.weights[i] <= 0.0f) continue;
        const PaletteEntry& e = c.palette[vert.joints[i]];
        const float offset = glm::length(glm::vec3(e.inverseBind * glm::vec4(vert.position, 1.0f))) +
                             linearNorm(e.inverseBind) * morph;
        farthest = std::max(farthest, reach[e.node] + scale[e.node] * offset);
      }
    }
  }
  BoundingSphere s;
  s.center = 0.5f * (rootMin + rootMax);
  s.radius = 0.5f * glm::length(rootMax - rootMin) + farthest;
  return s;
}

Result<Archetype> makeArchetype(std::shared_ptr<const Character> character,
                                std::shared_ptr<const ViewSpace> viewSpace,
                                StencilOptions stencil) {
  if (!character || !viewSpace) return Error{"archetype: needs a character and a view space"};
  if (viewSpace->jointCount() != character->nodes.size())
    return Error{"archetype: the view space was built for another skeleton"};
  VANTAGE_RETURN_IF_ERROR(checkStencilOptions(*viewSpace, stencil));
  Archetype a;
  a.bound = computeConservativeBound(*character, *viewSpace);
  a.wavePath = CameraPath::throughKeyViews(*viewSpace, 1.0f);
  a.waveSamples = tabulateWavePath(a.wavePath);
  a.character = std::move(character);
  a.viewSpace = std::move(viewSpace);
  a.stencil = stencil;
  return a;
}

std::vector<ViewCamera> tabulateWavePath(const CameraPath& path) {
  std::vector<ViewCamera> out(kWaveSamples);
  for (std::uint32_t i = 0; i < kWaveSamples; ++i) {
    const float s = float(i) / float(kWaveSamples - 1);
    out[i] = path.evaluate(path.startTime() + s * (path.endTime() - path.startTime()));
  }
  return out;
}

ViewCamera waveCamera(const std::vector<ViewCamera>& samples, float s) {
  const float x = std::clamp(s, 0.0f, 1.0f) * float(kWaveSamples - 1);
  const std::uint32_t i = std::min(std::uint32_t(x), kWaveSamples - 2);
  const float f = x - float(i);
  const ViewCamera& a = samples[i];
  const ViewCamera& b = samples[i + 1];
  ViewCamera c;
  c.lookAt = a.lookAt + f * (b.lookAt - a.lookAt);
  c.direction = glm::normalize(a.direction + f * (b.direction - a.direction));
  c.distance = a.distance + f * (b.distance - a.distance);
  c.time = a.time + f * (b.time - a.time);
  return c;
}

}  // namespace vantage
