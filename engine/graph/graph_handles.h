#pragma once
// Typed, versioned handles of render-graph resources (Filament-style). A handle names one
// resource (index into its graph) and one version of its contents: version 0 is the content
// before any pass of the frame wrote it (undefined for transients, the imported content for
// imports); every PassBuilder::write() returns the next version. Reads bind to the exact version
// they name, so the graph orders passes by data flow, not by declaration order. Handles are plain
// values, meaningful only for the graph that created them.
#include <cstdint>
#include <limits>

namespace ramus::engine {

inline constexpr std::uint32_t kInvalidGraphIndex = std::numeric_limits<std::uint32_t>::max();

/// An image resource of a RenderGraph at one version.
struct ImageHandle {
    std::uint32_t index = kInvalidGraphIndex;
    std::uint32_t version = 0;

    bool valid() const noexcept { return index != kInvalidGraphIndex; }
    friend bool operator==(const ImageHandle&, const ImageHandle&) = default;
};

/// A buffer resource of a RenderGraph at one version.
struct BufferHandle {
    std::uint32_t index = kInvalidGraphIndex;
    std::uint32_t version = 0;

    bool valid() const noexcept { return index != kInvalidGraphIndex; }
    friend bool operator==(const BufferHandle&, const BufferHandle&) = default;
};

/// A pass of a RenderGraph, in declaration order (0, 1, ...).
struct PassId {
    std::uint32_t index = kInvalidGraphIndex;

    bool valid() const noexcept { return index != kInvalidGraphIndex; }
    friend bool operator==(const PassId&, const PassId&) = default;
};

} // namespace ramus::engine
