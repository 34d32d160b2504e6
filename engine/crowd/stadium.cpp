#include "crowd/stadium.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace vantage {
namespace {

constexpr float kTwoPi = 6.28318530718f;

glm::vec3 onOval(float rx, float rz, float a, float y) { return {rx * std::sin(a), y, rz * std::cos(a)}; }

// The stands' Character before any geometry: one rigid node, the concrete material (index 0).
Character emptyStands(const char* sourcePath) {
  Character c;
  c.sourcePath = sourcePath;
  c.nodes.push_back(Node{"stadium", kNoIndex, Transform{}, 0});
  c.palette.push_back({0, glm::mat4(1.0f)});
  Material concrete;
  concrete.name = "concrete";
  concrete.baseColorFactor = glm::vec4(0.55f, 0.55f, 0.58f, 1.0f);
  c.materials.push_back(concrete);
  return c;
}

}  // namespace

// The oval (radii rx, rz) at y = 0 in mown stripes across its length, two shades of grass
// alternating; each stripe in slices whose ends follow the oval, each slice in cells about 3 m
// long (the crowd's shadow reaches only the cells near the stands: the others are drawn without
// a shadow lookup, crowd/shadow_receivers.h). Two primitives, two materials.
void addPitch(Character& c, float rx, float rz) {
  const std::uint32_t firstMaterial = std::uint32_t(c.materials.size());
  for (const glm::vec3 shade : {glm::vec3(0.05f, 0.14f, 0.035f), glm::vec3(0.065f, 0.17f, 0.045f)}) {
    Material grass;
    grass.name = "pitch";
    grass.baseColorFactor = glm::vec4(shade, 1.0f);
    c.materials.push_back(grass);
  }
  constexpr std::uint32_t kStripes = 18;
  auto halfDepth = [&](float x) { return rz * std::sqrt(std::max(0.0f, 1.0f - (x / rx) * (x / rx))); };
  for (std::uint32_t shade = 0; shade < 2; ++shade) {
    Primitive pitch;
    pitch.material = firstMaterial + shade;
    pitch.firstVertex = std::uint32_t(c.vertices.size());
    pitch.firstIndex = std::uint32_t(c.indices.size());
    for (std::uint32_t k = shade; k < kStripes; k += 2) {
      // Each stripe in slices, so its curved ends follow the oval closely.
      constexpr std::uint32_t kSlices = 4;
      for (std::uint32_t j = 0; j < kSlices; ++j) {
        const float x0 = rx * (-1.0f + 2.0f * float(k * kSlices + j) / float(kStripes * kSlices));
        const float x1 = rx * (-1.0f + 2.0f * float(k * kSlices + j + 1) / float(kStripes * kSlices));
        const float d0 = halfDepth(x0), d1 = halfDepth(x1);
        // The same count for every slice: neighbours then share their edge's vertices exactly
        // (different counts would leave T-junctions, and cracks the sky shows through).
        const std::uint32_t cells = std::max(1u, std::uint32_t(std::ceil(2.0f * rz / 3.0f)));
        const std::uint32_t base = std::uint32_t(c.vertices.size());
        for (std::uint32_t i = 0; i <= cells; ++i) {  // pairs (x0, z), (x1, z) from -z to +z
          const float f = -1.0f + 2.0f * float(i) / float(cells);
          for (const glm::vec3& corner : {glm::vec3(x0, 0.0f, f * d0), glm::vec3(x1, 0.0f, f * d1)}) {
            Vertex v;
            v.position = corner;
            v.normal = glm::vec3(0, 1, 0);
            c.vertices.push_back(v);
          }
        }
        for (std::uint32_t i = 0; i < cells; ++i) {
          const std::uint32_t a = base + 2 * i;  // (x0, z_i); a + 1 = (x1, z_i); a + 2, a + 3 the next pair
          for (std::uint32_t idx : {a, a + 3, a + 1, a, a + 2, a + 3}) c.indices.push_back(idx);  // ccw from above
        }
      }
    }
    pitch.vertexCount = std::uint32_t(c.vertices.size()) - pitch.firstVertex;
    pitch.indexCount = std::uint32_t(c.indices.size()) - pitch.firstIndex;
    c.primitives.push_back(pitch);
  }
}

Status validateStadium(const StadiumOptions& o) {
  auto bad = [](const char* what, const char* range) { return Error{std::string("stadium.") + what + ": must be " + range}; };
  if (o.rows < 1 || o.rows > 2000) return bad("rows", "in [1, 2000]");
  const StadiumLimits& l = kStadiumLimits;
  auto open = [](float v, float lo, float hi) { return v > lo && v < hi; };
  if (!open(o.innerRadiusX, l.innerRadiusMin, l.innerRadiusMax) || !open(o.innerRadiusZ, l.innerRadiusMin, l.innerRadiusMax))
    return bad("innerRadius", "in (1, 10000)");
  if (!open(o.rowDepth, l.rowDepthMin, l.rowDepthMax)) return bad("rowDepth", "in (0.1, 100)");
  if (!(o.rowRise >= l.rowRiseMin && o.rowRise < l.rowRiseMax)) return bad("rowRise", "in [0, 100)");
  if (!open(o.seatWidth, l.seatWidthMin, l.seatWidthMax)) return bad("seatWidth", "in (0.1, 100)");
  if (o.segments < 16 || o.segments > 4096) return bad("segments", "in [16, 4096]");
  return Ok{};
}

Character buildGround(float radius) {
  Character c;
  c.sourcePath = "(procedural ground)";
  c.nodes.push_back(Node{"ground", kNoIndex, Transform{}, 0});
  c.palette.push_back({0, glm::mat4(1.0f)});
  addPitch(c, radius, radius);
  return c;
}

Character buildStadium(const StadiumOptions& o) {
  Character c = emptyStands("(procedural stadium)");
  // Per row: a tread (horizontal ring) then a riser (vertical ring) up to the next row.
  auto quadRing = [&](float rx0, float rz0, float y0, float rx1, float rz1, float y1, const glm::vec3& normalHint) {
    const std::uint32_t base = std::uint32_t(c.vertices.size());
    for (std::uint32_t s = 0; s <= o.segments; ++s) {
      const float a = kTwoPi * float(s) / float(o.segments);
      for (const glm::vec3& p : {onOval(rx0, rz0, a, y0), onOval(rx1, rz1, a, y1)}) {
        Vertex v;
        v.position = p;
        // Treads face up; risers face the pitch (inward).
        v.normal = normalHint.y > 0.5f ? glm::vec3(0, 1, 0)
                                       : glm::normalize(-glm::vec3(std::sin(a) / rx0, 0.0f, std::cos(a) / rz0));
        c.vertices.push_back(v);
      }
    }
    for (std::uint32_t s = 0; s < o.segments; ++s) {
      const std::uint32_t i = base + 2 * s;
      // Winding: counter-clockwise seen from above (treads) or from the pitch (risers), the side
      // the normal faces (glTF's front face: the renderer culls the back of one-sided scenery).
      for (std::uint32_t k : {i, i + 1, i + 2, i + 1, i + 3, i + 2}) c.indices.push_back(k);
    }
  };
  for (std::uint32_t r = 0; r < o.rows; ++r) {
    const float rx = o.innerRadiusX + r * o.rowDepth, rz = o.innerRadiusZ + r * o.rowDepth;
    const float y = r * o.rowRise;
    quadRing(rx, rz, y, rx + o.rowDepth, rz + o.rowDepth, y, glm::vec3(0, 1, 0));
    if (r + 1 < o.rows) quadRing(rx + o.rowDepth, rz + o.rowDepth, y, rx + o.rowDepth, rz + o.rowDepth, y + o.rowRise, glm::vec3(1, 0, 0));
  }
  Primitive p;
  p.vertexCount = std::uint32_t(c.vertices.size());
  p.indexCount = std::uint32_t(c.indices.size());
  c.primitives.push_back(p);

  addPitch(c, o.innerRadiusX, o.innerRadiusZ);
  return c;
}

Character buildStadiumRelief(const StadiumOptions& o) {
  Character c = emptyStands("(procedural stadium, relief)");
  constexpr std::uint32_t kConcrete = 0, kSteps = 1;  // materials: a flat surface, the relief
  Material steps = c.materials[kConcrete];
  steps.reliefRise = o.rowRise;
  c.materials.push_back(steps);
  // A ring of quads between the ovals at row offsets s0 and s1 (metres out from the first row's
  // front edge), at heights y0 and y1, counter-clockwise seen from above or from the pitch.
  auto ring = [&](std::uint32_t material, float s0, float y0, float s1, float y1) {
    Primitive p;
    p.material = material;
    p.firstVertex = std::uint32_t(c.vertices.size());
    p.firstIndex = std::uint32_t(c.indices.size());
    for (std::uint32_t k = 0; k <= o.segments; ++k) {
      const float a = kTwoPi * float(k) / float(o.segments);
      for (const float off : {s0, s1}) {
        const float rx = o.innerRadiusX + off, rz = o.innerRadiusZ + off;
        Vertex v;
        v.position = onOval(rx, rz, a, off == s0 ? y0 : y1);
        if (material == kSteps) {
          // The oval's outward normal; the row offset grows along it by 1 / (its cosine with
          // the direction both radii grow in, (sin a, cos a)) metres a metre.
          const glm::vec2 n = glm::normalize(glm::vec2(std::sin(a) / rx, std::cos(a) / rz));
          v.normal = -glm::vec3(n.x, 0.0f, n.y);  // a riser faces the pitch
          v.uv = {off / o.rowDepth, 1.0f / (o.rowDepth * glm::dot(n, glm::vec2(std::sin(a), std::cos(a))))};
        } else {
          v.normal = glm::vec3(0, 1, 0);
        }
        c.vertices.push_back(v);
      }
    }
    for (std::uint32_t k = 0; k < o.segments; ++k) {
      const std::uint32_t i = p.firstVertex + 2 * k;
      for (std::uint32_t idx : {i, i + 1, i + 2, i + 1, i + 3, i + 2}) c.indices.push_back(idx);
    }
    p.vertexCount = std::uint32_t(c.vertices.size()) - p.firstVertex;
    p.indexCount = std::uint32_t(c.indices.size()) - p.firstIndex;
    c.primitives.push_back(p);
  };
  // Rows 0 .. rows - 2 as slopes (front edge r at row offset r * depth, height r * rise), then the
  // last row's tread, which has no riser behind it.
  constexpr std::uint32_t kRowsPerSlope = 8;
  const std::uint32_t last = o.rows - 1;
  for (std::uint32_t r = 0; r < last; r += kRowsPerSlope) {
    const std::uint32_t e = std::min(last, r + kRowsPerSlope);
    ring(kSteps, float(r) * o.rowDepth, float(r) * o.rowRise, float(e) * o.rowDepth,
         float(e) * o.rowRise);
  }
  ring(kConcrete, float(last) * o.rowDepth, float(last) * o.rowRise, float(o.rows) * o.rowDepth,
       float(last) * o.rowRise);
  addPitch(c, o.innerRadiusX, o.innerRadiusZ);
  return c;
}

std::vector<SeatCandidate> seatCandidates(const StadiumOptions& o) {
  std::vector<SeatCandidate> out;
  for (std::uint32_t r = 0; r < o.rows; ++r) {
    // The seat line: a third into the tread, so the character stands clear of the riser behind.
    const float rx = o.innerRadiusX + (r + 0.35f) * o.rowDepth, rz = o.innerRadiusZ + (r + 0.35f) * o.rowDepth;
    const float h = (rx - rz) * (rx - rz) / ((rx + rz) * (rx + rz));
    const float perimeter = 3.14159265f * (rx + rz) * (1.0f + 3.0f * h / (10.0f + std::sqrt(4.0f - 3.0f * h)));
    const std::uint32_t seats = std::max<std::uint32_t>(8, std::uint32_t(perimeter / o.seatWidth));
    for (std::uint32_t s = 0; s < seats; ++s) {
      const float a = kTwoPi * (float(s) + 0.5f * float(r % 2)) / float(seats);
      const glm::vec3 p = onOval(rx, rz, a, 0.0f);
      out.push_back({p.x, p.z, std::atan2(-p.x, -p.z)});
    }
  }
  return out;
}

}  // namespace vantage
