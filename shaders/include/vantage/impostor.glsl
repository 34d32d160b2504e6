// Far characters (impostors): what crowd_impostor.vert (quads) and crowd_impostor_point.vert
// (point sprites) share. Needs: quadTexels, quadTexelsUint (ImpostorQuadGpu as 3 texels: center,
// size as floats, tile as uints), and what vantage/impostor_sprite.glsl needs.
#include "vantage/impostor_sprite.glsl"

ImpostorQuadGpu impostorQuad(uint slot) {
  const int t = int(slot) * VANTAGE_IMPOSTOR_QUAD_TEXELS;
  return ImpostorQuadGpu(texelFetch(quadTexels, t), texelFetch(quadTexels, t + 1), texelFetch(quadTexelsUint, t + 2));
}

// The shadow pass leaves out impostor quads smaller on screen than frame.shadow.w (the colour
// pass's is 0): their vertices go to kLeftOut, outside the clip volume, where the clipper drops
// them. (Its point sprites are the casters' list: lavapipe clips a draw with any vertex outside
// the volume through its slow path, and the point sprites are many; the quads few.)
const vec4 kLeftOut = vec4(2.0, 2.0, 2.0, 1.0);
bool impostorLeftOut(ImpostorQuadGpu q) { return q.size.z < frame.shadow.w; }

// The sprite of the impostor in `slot` on this frame's screen (impostorOnScreen).
ImpostorOnScreen impostorOnScreen(uint slot) { return impostorOnScreen(impostorQuad(slot)); }
