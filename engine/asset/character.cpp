#include "asset/character.h"

#include <glm/gtc/matrix_transform.hpp>

namespace vantage {

glm::mat4 toMatrix(const Transform& t) {
  glm::mat4 m = glm::mat4_cast(t.rotation);
  m[0] *= t.scale.x;
  m[1] *= t.scale.y;
  m[2] *= t.scale.z;
  m[3] = glm::vec4(t.translation, 1.0f);
  return m;
}

std::uint32_t Character::findNode(const std::string& name) const {
  for (std::uint32_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return i;
  return kNoIndex;
}

std::uint32_t Character::findClip(const std::string& name) const {
  for (std::uint32_t i = 0; i < clips.size(); ++i)
    if (clips[i].name == name) return i;
  return kNoIndex;
}

}  // namespace vantage
