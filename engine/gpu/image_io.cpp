#include "gpu/image_io.h"

#include <stb_image_write.h>

namespace vantage::gpu {

Status writePng(const std::string& path, std::uint32_t width, std::uint32_t height,
                std::span<const std::uint8_t> rgba) {
  if (rgba.size() < std::size_t{width} * height * 4) return Error{path + ": pixel buffer too small"};
  const int stride = static_cast<int>(width * 4);
  if (!stbi_write_png(path.c_str(), static_cast<int>(width), static_cast<int>(height), 4,
                      rgba.data(), stride))
    return Error{path + ": cannot write PNG"};
  return Ok{};
}

}  // namespace vantage::gpu
