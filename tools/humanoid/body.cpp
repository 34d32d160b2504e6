// The rest skeleton and the LOD0 body. Every body part is a "tube": a straight loft along one
// axis whose cross-section (a superellipse) varies smoothly between a few stations, closed by
// rounded caps. Limbs are one tube per chain (upper arm + forearm, thigh + shin), not one capsule
// per bone, so an elbow or knee is a continuous surface whose rings blend smoothly from one
// bone to the next: bending it folds the surface instead of tearing it. Where two materials
// meet (cuff, collar, waist, shoe), the parts overlap instead of sharing vertices.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "body.h"

namespace vantage::humanoid {
namespace {

// Measurements of the default figure (metres at height 1.75) with the proportion factors
// applied, before the uniform scale that fixes the height. Only the vertical chain matters here.
struct Chain {
  float ankle, lowerLeg, upperLeg, hipDrop, pelvisToSpine, spineToChest, chestToNeck, neck, head;
  float total() const {
    return ankle + lowerLeg + upperLeg + hipDrop + pelvisToSpine + spineToChest + chestToNeck +
           neck + head;
  }
};

Chain chainOf(const HumanoidParams& p) {
  return {0.085f,
          0.42f * p.legLength,
          0.43f * p.legLength,
          0.06f * p.torsoLength,
          0.10f * p.torsoLength,
          0.15f * p.torsoLength,
          0.21f * p.torsoLength,
          0.09f,
          0.205f * p.headSize};
}

// Default-figure measurements the geometry needs besides joint positions.
constexpr float kHandLength = 0.175f;
constexpr float kHeadAbove = 0.205f;  // head joint to the top of the head (same as Chain::head)

}  // namespace

Skeleton buildSkeleton(const HumanoidParams& p) {
  const Chain c = chainOf(p);
  Skeleton sk;
  sk.scale = p.height / c.total();
  auto& at = sk.position;
  const float legX = 0.09f * p.hipWidth;
  const float knee = c.ankle + c.lowerLeg, hip = knee + c.upperLeg;
  const float pelvis = hip + c.hipDrop, spine = pelvis + c.pelvisToSpine;
  const float chest = spine + c.spineToChest, neck = chest + c.chestToNeck;
  at[kHips] = {0.0f, pelvis, 0.0f};
  at[kSpine] = {0.0f, spine, 0.0f};
  at[kChest] = {0.0f, chest, 0.0f};
  at[kNeck] = {0.0f, neck, 0.0f};
  at[kHead] = {0.0f, neck + c.neck, 0.0f};
  at[kShoulderL] = {0.03f * p.shoulderWidth, neck - 0.04f, 0.0f};
  at[kUpperArmL] = {0.165f * p.shoulderWidth, neck - 0.055f, 0.0f};
  at[kLowerArmL] = at[kUpperArmL] + glm::vec3(0.28f * p.armLength, 0.0f, 0.0f);
  at[kHandL] = at[kLowerArmL] + glm::vec3(0.255f * p.armLength, 0.0f, 0.0f);
  at[kUpperLegL] = {legX, hip, 0.0f};
  at[kLowerLegL] = {legX, knee, 0.0f};
  at[kFootL] = {legX, c.ankle, 0.0f};
  // The right side mirrors the left (x -> -x).
  const std::array<std::pair<Joint, Joint>, 7> mirror = {{{kShoulderL, kShoulderR},
                                                          {kUpperArmL, kUpperArmR},
                                                          {kLowerArmL, kLowerArmR},
                                                          {kHandL, kHandR},
                                                          {kUpperLegL, kUpperLegR},
                                                          {kLowerLegL, kLowerLegR},
                                                          {kFootL, kFootR}}};
  for (auto [l, r] : mirror) at[r] = at[l] * glm::vec3(-1.0f, 1.0f, 1.0f);
  for (glm::vec3& v : at) v *= sk.scale;
  return sk;
}

namespace {

// A cross-section at distance `s` along the tube's axis: half-extents along `side` and `up`, and
// the centre's offset from the axis.
struct Station {
  float s, rSide, rUp, oSide = 0.0f, oUp = 0.0f;
};

// From `begin` on, the surface follows `joint`; around `begin` (± blend) it fades in from the
// previous span's joint.
struct Span {
  Joint joint;
  float begin, blend;
};

struct Tube {
  glm::vec3 origin, side, up;            // axis = cross(side, up), so rings wind counter-clockwise
  std::vector<Station> stations;         // increasing s; at least one
  std::vector<Span> spans;               // increasing begin; the first one's begin is ignored
  float exponent = 2.0f;                 // superellipse: 2 = ellipse, larger = boxier
  int segments = 12;                     // vertices per ring
  float spacing = 0.03f;                 // ring spacing along the axis
  float fineSpacing = 0.03f;             // ring spacing around joints (span blend zones)
  float capStart = 0.0f, capEnd = 0.0f;  // length of the rounded caps beyond the end stations
  int capRings = 3;
};

float smoothstep01(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Up to two influences for a ring at axis distance s (a ring moves with one or two joints).
void weightsAt(const std::vector<Span>& spans, float s, BodyVertex& v) {
  std::size_t k = 0;
  while (k + 1 < spans.size() && s >= spans[k + 1].begin) ++k;
  auto blend = [&](std::size_t later) {
    const Span& b = spans[later];
    const float t = smoothstep01((s - (b.begin - b.blend)) / (2.0f * b.blend));
    v.joints = {spans[later - 1].joint, b.joint, 0, 0};
    v.weights = {1.0f - t, t, 0.0f, 0.0f};
  };
  if (k + 1 < spans.size() && s > spans[k + 1].begin - spans[k + 1].blend) return blend(k + 1);
  if (k >= 1 && s < spans[k].begin + spans[k].blend) return blend(k);
  v.joints = {spans[k].joint, 0, 0, 0};
  v.weights = {1.0f, 0.0f, 0.0f, 0.0f};
}

// Catmull-Rom through the stations, clamped at the ends: smooth profiles from few numbers.
Station profileAt(const std::vector<Station>& st, float s) {
  if (st.size() == 1 || s <= st.front().s) return st.front();
  if (s >= st.back().s) return st.back();
  std::size_t i = 0;
  while (st[i + 1].s < s) ++i;
  const Station& p0 = st[i == 0 ? 0 : i - 1];
  const Station &p1 = st[i], &p2 = st[i + 1];
  const Station& p3 = st[std::min(i + 2, st.size() - 1)];
  const float t = (s - p1.s) / (p2.s - p1.s);
  auto cr = [t](float a, float b, float c, float d) {
    return 0.5f * (2.0f * b + (c - a) * t + (2.0f * a - 5.0f * b + 4.0f * c - d) * t * t +
                   (3.0f * b - a - 3.0f * c + d) * t * t * t);
  };
  return {s, std::max(cr(p0.rSide, p1.rSide, p2.rSide, p3.rSide), 1e-4f),
          std::max(cr(p0.rUp, p1.rUp, p2.rUp, p3.rUp), 1e-4f),
          cr(p0.oSide, p1.oSide, p2.oSide, p3.oSide), cr(p0.oUp, p1.oUp, p2.oUp, p3.oUp)};
}

// One ring of the loft: the cross-section `st` shrunk by `scale` (caps), placed at axis
// distance `s` (which may lie beyond the end stations, inside a cap).
struct Ring {
  Station st;
  float s, scale;
};

std::vector<Ring> ringsOf(const Tube& t) {
  std::vector<Ring> rings;
  const float half = 0.5f * std::numbers::pi_v<float>;
  for (int j = t.capRings; j >= 1; --j) {
    const float phi = half * float(j) / float(t.capRings + 1);
    rings.push_back(
        {t.stations.front(), t.stations.front().s - t.capStart * std::sin(phi), std::cos(phi)});
  }
  rings.push_back({t.stations.front(), t.stations.front().s, 1.0f});
  // Rings every `spacing`, closer together where a joint bends the surface.
  auto stepAt = [&t](float s) {
    for (std::size_t k = 1; k < t.spans.size(); ++k)
      if (std::abs(s - t.spans[k].begin) < t.spans[k].blend + t.fineSpacing) return t.fineSpacing;
    return t.spacing;
  };
  for (std::size_t i = 0; i + 1 < t.stations.size(); ++i) {
    const float b = t.stations[i + 1].s;
    for (float s = t.stations[i].s;;) {
      const float step = stepAt(s);
      s = b - s < 1.5f * step ? b : s + step;
      rings.push_back({profileAt(t.stations, s), s, 1.0f});
      if (s == b) break;
    }
  }
  for (int j = 1; j <= t.capRings; ++j) {
    const float phi = half * float(j) / float(t.capRings + 1);
    rings.push_back(
        {t.stations.back(), t.stations.back().s + t.capEnd * std::sin(phi), std::cos(phi)});
  }
  return rings;
}

float superellipse(float c, float e) {
  return std::copysign(std::pow(std::abs(c), 2.0f / e), c);
}

void addTube(const Tube& t, Region& out) {
  const glm::vec3 axis = glm::cross(t.side, t.up);
  const std::vector<Ring> rings = ringsOf(t);
  const auto base = std::uint32_t(out.vertices.size());
  const auto seg = std::uint32_t(t.segments);
  auto vertexAt = [&](const Station& st, float s, float scale, float px, float py) {
    BodyVertex v;
    v.position = t.origin + axis * s + t.side * (st.oSide + scale * st.rSide * px) +
                 t.up * (st.oUp + scale * st.rUp * py);
    weightsAt(t.spans, s, v);
    return v;
  };
  // Pole, rings, pole.
  out.vertices.push_back(vertexAt(t.stations.front(), t.stations.front().s - t.capStart, 0, 0, 0));
  for (const Ring& r : rings)
    for (std::uint32_t k = 0; k < seg; ++k) {
      // Starting at -90 degrees puts a vertex exactly at -up (a shoe's sole touches y = 0) and,
      // with an even count, keeps the ring symmetric about the side axis.
      const float theta = std::numbers::pi_v<float> * (2.0f * float(k) / float(seg) - 0.5f);
      out.vertices.push_back(vertexAt(r.st, r.s, r.scale, superellipse(std::cos(theta), t.exponent),
                                      superellipse(std::sin(theta), t.exponent)));
    }
  out.vertices.push_back(vertexAt(t.stations.back(), t.stations.back().s + t.capEnd, 0, 0, 0));

  const std::uint32_t first = base + 1, last = first + seg * std::uint32_t(rings.size() - 1);
  const std::uint32_t endPole = last + seg;
  auto tri = [&out](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    out.indices.insert(out.indices.end(), {a, b, c});
  };
  for (std::uint32_t k = 0; k < seg; ++k) {
    const std::uint32_t k1 = (k + 1) % seg;
    tri(base, first + k1, first + k);
    for (std::uint32_t r = first; r < last; r += seg) {
      tri(r + k, r + k1, r + seg + k1);
      tri(r + k, r + seg + k1, r + seg + k);
    }
    tri(last + k, last + k1, endPole);
  }
}

// Appends a mirrored (x -> -x) copy of region[from..] with left joints renamed to right ones;
// the winding is reversed so the copy still faces outwards.
void mirrorFrom(Region& r, std::size_t fromVertex, std::size_t fromIndex) {
  constexpr auto kOffset = std::uint8_t(kShoulderR - kShoulderL);
  static_assert(kUpperLegR - kUpperLegL == 3 && kShoulderR - kShoulderL == 4);
  auto toRight = [](std::uint8_t j) -> std::uint8_t {
    if (j >= kShoulderL && j <= kHandL) return std::uint8_t(j + kOffset);
    if (j >= kUpperLegL && j <= kFootL) return std::uint8_t(j + 3);
    return j;
  };
  const std::size_t vEnd = r.vertices.size(), iEnd = r.indices.size();
  const auto shift = std::uint32_t(vEnd - fromVertex);
  for (std::size_t i = fromVertex; i < vEnd; ++i) {
    BodyVertex v = r.vertices[i];
    v.position.x = -v.position.x;
    for (std::uint8_t& j : v.joints) j = toRight(j);
    r.vertices.push_back(v);
  }
  for (std::size_t i = fromIndex; i < iEnd; i += 3) {
    const std::uint32_t a = r.indices[i] + shift, b = r.indices[i + 1] + shift;
    const std::uint32_t c = r.indices[i + 2] + shift;
    r.indices.insert(r.indices.end(), {a, c, b});
  }
}

// Smooth normals: area-weighted sums of the faces around each vertex (parts share no vertices,
// so each closed part gets its own outward normals).
void computeNormals(Region& r) {
  std::vector<glm::vec3> sum(r.vertices.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i < r.indices.size(); i += 3) {
    const std::uint32_t a = r.indices[i], b = r.indices[i + 1], c = r.indices[i + 2];
    const glm::vec3 n = glm::cross(r.vertices[b].position - r.vertices[a].position,
                                   r.vertices[c].position - r.vertices[a].position);
    sum[a] += n;
    sum[b] += n;
    sum[c] += n;
  }
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const float len = glm::length(sum[i]);
    r.vertices[i].normal = len > 0.0f ? sum[i] / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

const glm::vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

}  // namespace

namespace {

// Width and depth factors of the pelvis and the shirt's hem: hipWidth, widened where thick
// thighs would otherwise poke out of the hem (its half-extents are 0.165 by 0.112).
glm::vec2 hipFactors(const HumanoidParams& p) {
  const float th = p.limbThickness;
  return {std::max(p.hipWidth, (0.09f * p.hipWidth + 0.09f * th + 0.01f) / 0.165f),
          std::max(1.0f, (0.085f * th + 0.015f) / 0.112f)};
}

// Tubes along +Y use side = +Z (depth) and up = +X (width): cross(Z, X) = +Y.
Tube torsoTube(const HumanoidParams& p, const Skeleton& sk, float m) {
  const auto& at = sk.position;
  const glm::vec2 hip = hipFactors(p);
  const float hw = hip.x, hd = hip.y, sw = p.shoulderWidth, mid = 0.5f * (hw + sw);
  const float chest = (at[kChest].y - at[kHips].y) / m, neck = (at[kNeck].y - at[kHips].y) / m;
  Tube t{at[kHips], kZ, kX};
  t.stations = {{-0.09f, 0.112f * hd, 0.165f * hw},
                {0.02f, 0.107f * hd, 0.155f * hw},
                {0.12f * p.torsoLength, 0.103f * hd, std::max(0.148f * mid, 0.15f * hw)},
                {chest, 0.116f, 0.168f * sw},
                {neck - 0.07f, 0.11f, 0.186f * sw},
                {neck - 0.02f, 0.095f, 0.17f * sw}};
  t.spans = {{kHips, 0.0f, 0.0f},
             {kSpine, (at[kSpine].y - at[kHips].y) / m, 0.06f},
             {kChest, chest, 0.07f},
             {kNeck, neck, 0.03f}};
  t.exponent = 2.6f;
  t.segments = 16;
  t.spacing = 0.06f;
  t.fineSpacing = 0.05f;
  t.capStart = 0.04f;
  t.capEnd = 0.055f;
  return t;
}

// Stays inside the shirt: below the shirt's waist station and narrower than the shirt there.
Tube pelvisTube(const HumanoidParams& p, const Skeleton& sk) {
  const glm::vec2 hip = hipFactors(p);
  const float hw = hip.x, hd = hip.y;
  Tube t{sk.position[kHips], kZ, kX};
  t.stations = {{-0.10f, 0.09f * hd, 0.13f * hw},
                {-0.04f, 0.10f * hd, 0.155f * hw},
                {0.03f, 0.098f * hd, 0.148f * hw},
                {std::min(0.075f, 0.1f * p.torsoLength), 0.095f * hd, 0.142f * hw}};
  t.spans = {{kHips, 0.0f, 0.0f}};
  t.exponent = 2.4f;
  t.segments = 14;
  t.spacing = 0.04f;
  t.fineSpacing = 0.04f;
  t.capRings = 2;
  t.capStart = 0.04f;
  t.capEnd = 0.03f;
  return t;
}

// Left leg along -Y: side = +X, up = +Z (cross(X, Z) = -Y).
Tube legTube(const HumanoidParams& p, const Skeleton& sk, float m) {
  const auto& at = sk.position;
  const float th = p.limbThickness;
  const float upper = (at[kUpperLegL].y - at[kLowerLegL].y) / m;
  const float lower = (at[kLowerLegL].y - at[kFootL].y) / m;
  Tube t{at[kUpperLegL], kX, kZ};
  t.stations = {{-0.07f, 0.080f * th, 0.080f * th},
                {0.0f, 0.085f * th, 0.082f * th},
                {0.45f * upper, 0.074f * th, 0.074f * th},
                {upper, 0.055f * th, 0.057f * th},
                {upper + 0.3f * lower, 0.056f * th, 0.060f * th},
                {upper + lower - 0.005f, 0.044f * th, 0.045f * th}};
  t.spans = {{kHips, 0.0f, 0.0f}, {kUpperLegL, -0.02f, 0.05f}, {kLowerLegL, upper, 0.06f}};
  t.segments = 12;
  t.spacing = 0.1f;
  t.fineSpacing = 0.035f;
  t.capRings = 2;
  t.capStart = 0.04f;
  t.capEnd = 0.015f;
  return t;
}

// Left shoe along +Z: side = +X, up = +Y; each station's centre sits rUp above the floor.
Tube footTube(const Skeleton& sk) {
  Tube t{glm::vec3(sk.position[kFootL].x, 0.0f, 0.0f), kX, kY};
  auto st = [](float s, float w, float h) { return Station{s, w, h, 0.0f, h}; };
  t.stations = {st(-0.05f, 0.042f, 0.05f), st(-0.02f, 0.05f, 0.055f), st(0.06f, 0.05f, 0.045f),
                st(0.13f, 0.048f, 0.034f), st(0.16f, 0.045f, 0.03f)};
  t.spans = {{kFootL, 0.0f, 0.0f}};
  t.exponent = 3.0f;
  t.segments = 10;
  t.spacing = 0.05f;
  t.fineSpacing = 0.05f;
  t.capStart = 0.02f;
  t.capEnd = 0.03f;
  return t;
}

// Left sleeve along +X: side = +Y, up = +Z (cross(Y, Z) = +X).
Tube sleeveTube(const HumanoidParams& p, const Skeleton& sk, float m) {
  const auto& at = sk.position;
  const float th = p.limbThickness;
  const float upper = (at[kLowerArmL].x - at[kUpperArmL].x) / m;
  const float lower = (at[kHandL].x - at[kLowerArmL].x) / m;
  Tube t{at[kUpperArmL], kY, kZ};
  auto round = [th](float s, float r) { return Station{s, r * th, r * th}; };
  t.stations = {round(-0.03f, 0.05f),
                round(0.0f, 0.052f),
                round(0.45f * upper, 0.046f),
                round(upper, 0.040f),
                round(upper + 0.3f * lower, 0.041f),
                round(upper + lower - 0.01f, 0.034f),
                round(upper + lower + 0.01f, 0.036f)};
  t.spans = {{kShoulderL, 0.0f, 0.0f}, {kUpperArmL, 0.0f, 0.04f}, {kLowerArmL, upper, 0.05f}};
  t.segments = 10;
  t.spacing = 0.09f;
  t.fineSpacing = 0.035f;
  t.capRings = 2;
  t.capStart = 0.045f * th;
  t.capEnd = 0.012f;
  return t;
}

// Left hand (a mitten) along +X, flat in XZ: side = +Y (thickness), up = +Z (width).
Tube handTube(const HumanoidParams& p, const Skeleton& sk) {
  const float th = p.limbThickness, a = p.armLength;
  Tube t{sk.position[kHandL], kY, kZ};
  t.stations = {{-0.03f, 0.020f * th, 0.030f * th},
                {0.02f, 0.022f * th, 0.040f * th},
                {0.09f * a, 0.020f * th, 0.045f * th},
                {0.14f * a, 0.016f * th, 0.040f * th}};
  t.spans = {{kLowerArmL, 0.0f, 0.0f}, {kHandL, 0.0f, 0.02f}};
  t.exponent = 2.5f;
  t.segments = 8;
  t.spacing = 0.05f;
  t.fineSpacing = 0.05f;
  t.capStart = 0.01f;
  t.capEnd = (kHandLength - 0.14f) * a;
  return t;
}

Tube neckTube(const HumanoidParams& p, const Skeleton& sk, float m) {
  const float th = p.limbThickness;
  const float len = (sk.position[kHead].y - sk.position[kNeck].y) / m;
  Tube t{sk.position[kNeck], kZ, kX};
  t.stations = {{-0.05f, 0.05f * th, 0.05f * th}, {len, 0.047f * th, 0.047f * th}};
  t.spans = {{kNeck, 0.0f, 0.0f}, {kHead, len, 0.03f}};
  t.segments = 8;
  t.spacing = 0.05f;
  t.fineSpacing = 0.05f;
  t.capRings = 2;
  t.capStart = 0.02f;
  t.capEnd = 0.02f;
  return t;
}

// The head's top pole lies exactly kHeadAbove * headSize above the head joint, i.e. at height.
Tube headTube(const HumanoidParams& p, const Skeleton& sk) {
  const float h = p.headSize;
  Tube t{sk.position[kHead], kZ, kX};
  t.stations = {{0.02f * h, 0.095f * h, 0.085f * h},
                {0.08f * h, 0.108f * h, 0.098f * h},
                {0.115f * h, 0.11f * h, 0.10f * h}};
  t.spans = {{kHead, 0.0f, 0.0f}};
  t.segments = 14;
  t.spacing = 0.03f;
  t.fineSpacing = 0.03f;
  t.capStart = 0.055f * h;
  t.capEnd = (kHeadAbove - 0.115f) * h;
  t.capRings = 4;
  return t;
}

// A nose says where the front is (view-dependent poses are authored against it).
Tube noseTube(const HumanoidParams& p, const Skeleton& sk, float m) {
  const float h = p.headSize;
  Tube t{sk.position[kHead] + m * glm::vec3(0.0f, 0.065f * h, 0.098f * h), kX, kY};
  t.stations = {{0.0f, 0.014f * h, 0.02f * h}, {0.018f * h, 0.011f * h, 0.013f * h}};
  t.spans = {{kHead, 0.0f, 0.0f}};
  t.segments = 8;
  t.spacing = 0.02f;
  t.capStart = 0.005f * h;
  t.capEnd = 0.01f * h;
  t.capRings = 2;
  return t;
}

// Scales a tube's lengths (stations, caps, spacing are written for the default figure) to
// metres; positions from the skeleton are already in metres.
Tube inMetres(Tube t, float m) {
  for (Station& s : t.stations) {
    s.s *= m;
    s.rSide *= m;
    s.rUp *= m;
    s.oSide *= m;
    s.oUp *= m;
  }
  for (Span& s : t.spans) {
    s.begin *= m;
    s.blend *= m;
  }
  t.spacing *= m;
  t.fineSpacing *= m;
  t.capStart *= m;
  t.capEnd *= m;
  return t;
}

void addMirrored(Region& r, const Tube& t) {
  const std::size_t v = r.vertices.size(), i = r.indices.size();
  addTube(t, r);
  mirrorFrom(r, v, i);
}

}  // namespace

Body buildBody(const HumanoidParams& p, const Skeleton& sk) {
  const float m = sk.scale;
  Body body;
  // Tubes' positions come from the skeleton (metres); their measurements are default-figure
  // units, converted by inMetres.
  auto tube = [m](Tube t) { return inMetres(std::move(t), m); };
  addTube(tube(torsoTube(p, sk, m)), body[kShirt]);
  addMirrored(body[kShirt], tube(sleeveTube(p, sk, m)));
  addTube(tube(pelvisTube(p, sk)), body[kTrousers]);
  addMirrored(body[kTrousers], tube(legTube(p, sk, m)));
  addMirrored(body[kShoes], tube(footTube(sk)));
  addTube(tube(headTube(p, sk)), body[kSkin]);
  addTube(tube(noseTube(p, sk, m)), body[kSkin]);
  addTube(tube(neckTube(p, sk, m)), body[kSkin]);
  addMirrored(body[kSkin], tube(handTube(p, sk)));
  for (Region& r : body) computeNormals(r);
  return body;
}

}  // namespace vantage::humanoid
