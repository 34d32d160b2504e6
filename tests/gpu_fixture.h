// Shared setup for GPU tests: a Context on the default device (lavapipe here) with the Khronos
// validation layer on; every warning or error it reports fails the test.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include <gtest/gtest.h>

#include "gpu/context.h"

namespace vantage::test {

// `counter`, if given, counts every validation message, those reported while the context is
// destroyed included (leaks): it must outlive the context.
inline std::unique_ptr<gpu::Context> makeValidatedContext(bool sync = false,
                                                          std::atomic<std::uint32_t>* counter = nullptr) {
  gpu::ContextOptions options;
  options.validation = true;
  options.syncValidation = sync;
  options.messageCounter = counter;
  auto ctx = gpu::Context::create(options);
  if (!ctx) {
    ADD_FAILURE() << ctx.error().message;
    return nullptr;
  }
  return std::move(ctx).value();
}

class GpuTest : public ::testing::Test {
 protected:
  virtual bool syncValidation() const { return false; }
  void SetUp() override {
    ctx_ = makeValidatedContext(syncValidation(), &messages_);
    ASSERT_NE(ctx_, nullptr);
  }
  void TearDown() override {
    if (!ctx_) return;
    const std::string last = ctx_->lastValidationMessage();
    ctx_.reset();  // leaks are reported by the destruction itself: counted after it
    EXPECT_EQ(messages_.load(), 0u) << "last validation message before teardown: " << last;
  }
  std::atomic<std::uint32_t> messages_{0};  // declared before ctx_: outlives it
  std::unique_ptr<gpu::Context> ctx_;
};

}  // namespace vantage::test
