// Hardware ceilings that benchmark figures are reported against (measured in the same run).
#pragma once

#include <cstdint>

#include "gpu/context.h"

namespace vantage::render {

// Device bandwidth of a plain compute copy of `bytes` (read + write), GB/s, best of `repeats`
// runs, timed by wall clock around whole submissions minus an empty one's cost.
double measureCopyBandwidthGBps(gpu::Context& ctx, std::uint64_t bytes, int repeats = 5);

}  // namespace vantage::render
