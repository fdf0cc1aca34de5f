#pragma once
// Fixture for every Vulkan test: a Context with the Khronos validation layer and synchronization
// validation; the test fails if any validation message arrives, including the leak reports that
// arrive while the Context is destroyed. Skips only when no Vulkan device (ICD) exists.
#include "engine/vulkan/context.h"

#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace ramus::test {

class VulkanTest : public ::testing::Test {
protected:
    void SetUp() override {
        if (!engine::vulkan_device_available()) {
            GTEST_SKIP() << "no Vulkan ICD present";
        }
        log_ = std::make_shared<engine::ValidationLog>();
        context_ = std::make_unique<engine::Context>(
            engine::ContextConfig{}.name("ramus-tests").validation(true).validation_log(log_));
    }
    void TearDown() override {
        if (!context_) {
            return;
        }
        release_resources();
        context_.reset();
        EXPECT_EQ(log_->count.load(), 0u) << first_message();
    }
    /// Subclasses destroy their Vulkan objects here (before the context).
    virtual void release_resources() {}

    std::string first_message() const {
        const auto messages = log_->first_messages();
        return messages.empty() ? std::string() : messages.front();
    }
    engine::Context& context() { return *context_; }

    std::shared_ptr<engine::ValidationLog> log_;
    std::unique_ptr<engine::Context> context_;
};

} // namespace ramus::test
