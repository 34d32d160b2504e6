#include "gpu/faults.h"

#include <cstdlib>

namespace vantage::gpu {
namespace {

constexpr const char* kNames[] = {"allocate-memory", "create-buffer", "submit", "frame-submit"};
constexpr VkResult kResults[] = {VK_ERROR_OUT_OF_DEVICE_MEMORY, VK_ERROR_OUT_OF_DEVICE_MEMORY,
                                 VK_ERROR_DEVICE_LOST, VK_ERROR_DEVICE_LOST};

}  // namespace

Result<FaultPlan> FaultPlan::parse(const std::string& text) {
  FaultPlan plan;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    const std::size_t at = item.find('@');
    bool known = false;
    for (std::size_t p = 0; p < kPoints && at != std::string::npos; ++p) {
      if (item.compare(0, at, kNames[p]) != 0 || at != std::string(kNames[p]).size()) continue;
      if (item.compare(at + 1, std::string::npos, "frame") == 0) {
        plan.atFirstFrame_[p] = known = true;
        break;
      }
      char* rest = nullptr;
      const unsigned long long n = std::strtoull(item.c_str() + at + 1, &rest, 10);
      if (n == 0 || *rest != '\0') break;
      plan.failAt_[p] = n;
      known = true;
    }
    if (!known)
      return Error{
          "fault '" + item +
          "': expected POINT@N (N >= 1) or POINT@frame; points: allocate-memory, create-buffer, "
          "submit, frame-submit"};
    start = end + 1;
  }
  return plan;
}

VkResult FaultPlan::next(FaultPoint point) {
  const auto p = std::size_t(point);
  if (atFirstFrame_[p] && framesBegun_) {
    atFirstFrame_[p] = false;
    return kResults[p];
  }
  return ++calls_[p] == failAt_[p] ? kResults[p] : VK_SUCCESS;
}

}  // namespace vantage::gpu
