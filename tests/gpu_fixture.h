// Shared setup for GPU tests: a Context on the default device (lavapipe here) with the Khronos
// validation layer on; every warning or error it reports fails the test.
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "gpu/context.h"

namespace vantage::test {

inline std::unique_ptr<gpu::Context> makeValidatedContext(bool sync = false) {
  gpu::ContextOptions options;
  options.validation = true;
  options.syncValidation = sync;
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
    ctx_ = makeValidatedContext(syncValidation());
    ASSERT_NE(ctx_, nullptr);
  }
  void TearDown() override {
    if (!ctx_) return;
    const std::uint32_t messages = ctx_->validationMessageCount();
    const std::string last = ctx_->lastValidationMessage();
    ctx_.reset();  // destruction can report leaks too: count them before checking
    EXPECT_EQ(messages, 0u) << "last validation message: " << last;
  }
  std::unique_ptr<gpu::Context> ctx_;
};

}  // namespace vantage::test
