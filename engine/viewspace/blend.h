// Blending key poses with a stencil (the paper's equations for m_q):
//   m = sum_k w_k [(1 - beta_k) m_{k,l} + beta_k m_{k,l+1}]
// Rotations: weighted quaternion sum, then normalised (nlerp). buildViewSpace stores every key
// pose's rotation of a joint in one hemisphere (that of the first pose), so q and -q never
// cancel and the sum does not depend on which key is nearest. Translations, scales and morph
// weights blend linearly.
#pragma once

#include "anim/pose.h"
#include "viewspace/stencil.h"
#include "viewspace/view_space.h"

namespace vantage {

// `out` must be sized for the view space's skeleton (jointCount locals, morphWeightCount
// weights); no allocation happens here. A stencil with one entry of weight 1 and beta 0 yields
// that key pose exactly.
void blendPose(const ViewSpace& viewSpace, const BlendStencil& stencil, Pose& out);

// Same, restricted to joints [first, first + count) (body parts with their own camera reuse it).
void blendJoints(const ViewSpace& viewSpace, const BlendStencil& stencil, std::uint32_t first,
                 std::uint32_t count, Pose& out);

}  // namespace vantage
