#pragma once
// Sampler creation (move-only RAII via UniqueSampler).
#include "engine/vulkan/handle.h"

#include <vulkan/vulkan.h>

namespace ramus::engine {

class Context;

/// A sampler with one filter for min/mag/mip and one address mode for u/v/w; no anisotropy.
UniqueSampler create_sampler(Context& context, VkFilter filter = VK_FILTER_LINEAR,
                             VkSamplerAddressMode address = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);

} // namespace ramus::engine
