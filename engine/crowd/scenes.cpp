#include "crowd/scenes.h"

#include <cmath>
#include <random>
#include <vector>

namespace vantage {

void fillStadiumGrid(Crowd& crowd, const StadiumGridOptions& o) {
  crowd.instances.clear();
  crowd.waveCenter = glm::vec3(0.0f);
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<std::uint32_t> weights = o.archetypeWeights;
  weights.resize(std::max<std::size_t>(crowd.archetypes.size(), 1), o.archetypeWeights.empty() ? 1u : 0u);
  std::discrete_distribution<std::uint32_t> pick(weights.begin(), weights.end());
  std::mt19937 pickRng(o.seed * 7919u + 1u);  // its own stream: tints do not depend on the mix
  for (std::uint32_t row = 0; crowd.instances.size() < o.characters; ++row) {
    const float rx = o.innerRadiusX + row * o.rowDepth, rz = o.innerRadiusZ + row * o.rowDepth;
    // Ramanujan's approximation of the ellipse's perimeter sets the seats per row.
    const float h = (rx - rz) * (rx - rz) / ((rx + rz) * (rx + rz));
    const float perimeter = 3.14159265f * (rx + rz) * (1.0f + 3.0f * h / (10.0f + std::sqrt(4.0f - 3.0f * h)));
    const std::uint32_t seats = std::max<std::uint32_t>(8, std::uint32_t(perimeter / o.seatWidth));
    for (std::uint32_t s = 0; s < seats && crowd.instances.size() < o.characters; ++s) {
      const float a = 6.2831853f * (float(s) + 0.5f * float(row % 2)) / float(seats);
      Instance in;
      in.archetype = pick(pickRng);
      in.position = {rx * std::sin(a), row * o.rowRise, rz * std::cos(a)};
      in.yaw = std::atan2(-in.position.x, -in.position.z);  // +Z (the face) toward the centre
      in.scale = 0.9f + 0.2f * unit(rng);
      in.mapping = o.mapping;
      in.waveWidth = o.waveWidth;
      in.phase = 0.05f * (unit(rng) - 0.5f);  // a ragged crest
      in.tint = glm::vec3(0.75f) + 0.25f * glm::vec3{unit(rng), unit(rng), unit(rng)};  // braces: in order
      crowd.instances.push_back(in);
    }
  }
}

GlobalCamera stadiumCamera(const StadiumGridOptions& o, float t) {
  GlobalCamera c;
  const float a = 0.25f * t;
  c.position = {0.55f * o.innerRadiusX * std::sin(a), 6.0f, 0.55f * o.innerRadiusZ * std::cos(a)};
  // Look across the pitch at the rows on the far side.
  c.lookAt = {-o.innerRadiusX * std::sin(a), 3.0f, -o.innerRadiusZ * std::cos(a)};
  c.fovYDegrees = 60.0f;
  c.nearPlane = 0.5f;
  c.farPlane = 400.0f;
  c.time = t;
  return c;
}

}  // namespace vantage
