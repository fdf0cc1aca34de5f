#pragma once
// The temporal coherence of V (issue: the paper's stated limitation, V recomputed per frame):
// each surface pixel of frame k is carried through its world position into frame k+1 (projected
// with k+1's camera); where frame k+1 sees the same surface there (its depth, bilinearly
// interpolated over the four surface pixels around, whose depths span less than r̄, matches the
// point's depth in k+1 within a tolerance plus that span) the change |V_k+1(q) − V_k(p)| of V at
// that surface point is taken, V interpolated likewise. Reported relative to the mesh's mean vessel
// radius r̄: the mean and the 95th percentile over every matched pixel of every frame pair, and the
// share of them whose V jumps by more than half a radius. A V that stays put on the surface scores
// 0.
#include "passes/frame/surface_sample.h"

#include <array>
#include <cstdint>
#include <vector>

namespace ramus::frame {

struct CoherenceOptions {
    double radius = 1.0;          ///< r̄ (world units, > 0): the unit of the results
    double depth_tolerance = 0.1; ///< × r̄: the same surface when the depths agree this closely
    double jump = 0.5;            ///< × r̄: a change above it is a jump
};

struct CoherenceStats {
    long long frame_pairs = 0;
    long long pixels = 0;     ///< matched pixels over all pairs
    long long candidates = 0; ///< surface pixels with a finite V in the earlier frames
    double mean = 0.0;        ///< mean |ΔV| / r̄
    double p95 = 0.0;         ///< 95th percentile of |ΔV| / r̄ (histogram bins of 1e-3)
    double jump_share = 0.0;  ///< share of matched pixels with |ΔV| > jump · r̄
};

/// Accumulates frame pairs (consecutive frames of a sequence; any two frames of one size).
class CoherenceMeter {
public:
    /// Throws std::invalid_argument for a non-positive radius or tolerance.
    explicit CoherenceMeter(const CoherenceOptions& options);
    /// Adds the pixels of `earlier` carried into `later`; with `map`, also sets it to |ΔV| / r̄ per
    /// pixel of `earlier` (NaN where not matched). Throws std::invalid_argument when the
    /// samples' sizes differ or a buffer is short.
    void add(const SurfaceSample& earlier, const SurfaceSample& later,
             std::vector<float>* map = nullptr);
    [[nodiscard]] CoherenceStats stats() const;

private:
    static constexpr double kBin = 1e-3; // × r̄
    static constexpr int kBins = 20000;  // up to 20 r̄; larger values count in the last bin
    CoherenceOptions options_;
    std::vector<long long> histogram_;
    double sum_ = 0.0;
    long long pixels_ = 0, candidates_ = 0, jumps_ = 0, pairs_ = 0;
};

} // namespace ramus::frame
