// Writing rendered pixels to disk.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "core/result.h"

namespace vantage::gpu {

// Writes tightly packed RGBA8 pixels (row 0 at the top) as a PNG.
Status writePng(const std::string& path, std::uint32_t width, std::uint32_t height,
                std::span<const std::uint8_t> rgba);

}  // namespace vantage::gpu
