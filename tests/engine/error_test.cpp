// engine/core/error.h: RAMUS_VK_CHECK throws VulkanError naming the call and the result.
#include "engine/core/error.h"

#include <gtest/gtest.h>
#include <string>

namespace {
VkResult fails() {
    return VK_ERROR_OUT_OF_DEVICE_MEMORY;
}
VkResult incomplete() {
    return VK_INCOMPLETE;
}
} // namespace

TEST(EngineError, VkCheckThrowsWithCallAndResultName) {
    try {
        RAMUS_VK_CHECK(fails());
        FAIL() << "no throw";
    } catch (const ramus::engine::VulkanError& e) {
        EXPECT_EQ(e.result(), VK_ERROR_OUT_OF_DEVICE_MEMORY);
        EXPECT_EQ(std::string(e.what()), "fails() failed: VK_ERROR_OUT_OF_DEVICE_MEMORY");
    }
}

TEST(EngineError, VkCheckPassesNonErrorCodes) {
    EXPECT_EQ(RAMUS_VK_CHECK(incomplete()), VK_INCOMPLETE);
    EXPECT_EQ(RAMUS_VK_CHECK(VK_SUCCESS), VK_SUCCESS);
}

TEST(EngineError, HierarchyIsCatchableAsRuntimeError) {
    EXPECT_THROW(throw ramus::engine::GraphError("cycle"), ramus::engine::Error);
    EXPECT_THROW(throw ramus::engine::VulkanError("no device"), std::runtime_error);
}
