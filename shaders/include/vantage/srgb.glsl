// How fragment shaders write colour (render/target.h). An _SRGB target encodes linear output
// itself; on a UNORM target (Vantage's own targets and swapchains) the shader writes sRGB-encoded
// values: lavapipe's encode on store costs more than the shader's (measured: 3-5 ms of a
// 10,000-character frame at 1280x720). The renderers set kEncodeSrgb from the target's format.
layout(constant_id = 0) const bool kEncodeSrgb = false;

// Linear to sRGB: the curve's linear toe, then three square roots fitted to its power segment
// (within 0.4 of an 8-bit step of the exact curve; a square root is one instruction where pow is
// exp2(log2) on a CPU driver).
vec3 encodeSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  const vec3 s1 = sqrt(c), s2 = sqrt(s1), s3 = sqrt(s2);
  const vec3 curve = 0.585122381 * s1 + 0.783140355 * s2 - 0.368262736 * s3;
  return mix(curve, 12.92 * c, lessThanEqual(c, vec3(0.0031308)));
}

vec3 decodeSrgb(vec3 s) {
  return mix(pow((s + 0.055) / 1.055, vec3(2.4)), s / 12.92, lessThanEqual(s, vec3(0.04045)));
}

// What the fragment shader writes for a linear colour, and for one already sRGB-encoded.
vec3 targetColor(vec3 linear) { return kEncodeSrgb ? encodeSrgb(linear) : linear; }
vec3 targetColorFromSrgb(vec3 encoded) { return kEncodeSrgb ? encoded : decodeSrgb(encoded); }
