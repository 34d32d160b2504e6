#include "gpu/image_io.h"

#include <stb_image_write.h>

#include <vector>

#include "core/file.h"

namespace vantage::gpu {

Status writePng(const std::string& path, std::uint32_t width, std::uint32_t height,
                std::span<const std::uint8_t> rgba) {
  if (rgba.size() < std::size_t{width} * height * 4) return Error{path + ": pixel buffer too small"};
  // Encoded in memory, then written atomically: stb's own file writer checks no write or close.
  std::vector<std::uint8_t> png;
  auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    out->insert(out->end(), static_cast<const std::uint8_t*>(data), static_cast<const std::uint8_t*>(data) + size);
  };
  const int stride = static_cast<int>(width * 4);
  if (!stbi_write_png_to_func(append, &png, static_cast<int>(width), static_cast<int>(height), 4,
                              rgba.data(), stride))
    return Error{path + ": cannot encode PNG"};
  return writeFileAtomically(path, png);
}

}  // namespace vantage::gpu
