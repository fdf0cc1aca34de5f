#include "engine/image/exact_edt.h"

#include "engine/core/error.h"

#include <limits>
#include <string>

namespace ramus::engine::image {
namespace {

constexpr std::int64_t kInf = std::numeric_limits<std::int64_t>::max() / 4;

/// Lower envelope of the parabolas (q - p)^2 + f[p] over the p with finite f (FH Algorithm 1),
/// evaluated at every q in [0, n): writes the value and the winning p (-1 when all f are
/// infinite). v and z are scratch of size n+1 and n+2.
void envelope_1d(int n, const std::int64_t* f, std::int64_t* out, int* arg, std::vector<int>& v,
                 std::vector<double>& z) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    int k = -1;
    for (int q = 0; q < n; ++q) {
        if (f[q] >= kInf) {
            continue;
        }
        if (k < 0) {
            k = 0;
            v[0] = q;
            z[0] = -inf;
            z[1] = inf;
            continue;
        }
        const double fq = static_cast<double>(f[q] + std::int64_t(q) * q);
        double s = 0.0;
        while (true) {
            const int p = v[k];
            s = (fq - static_cast<double>(f[p] + std::int64_t(p) * p)) / (2.0 * (q - p));
            if (s > z[k]) {
                break;
            }
            --k; // z[0] = -inf stops this at k = 0
        }
        ++k;
        v[k] = q;
        z[k] = s;
        z[k + 1] = inf;
    }
    if (k < 0) {
        for (int q = 0; q < n; ++q) {
            out[q] = kInf;
            arg[q] = -1;
        }
        return;
    }
    int j = 0;
    for (int q = 0; q < n; ++q) {
        while (z[j + 1] < q) {
            ++j;
        }
        const std::int64_t d = q - v[j];
        out[q] = d * d + f[v[j]];
        arg[q] = v[j];
    }
}

} // namespace

EdtResult exact_edt(int width, int height, std::span<const std::uint8_t> seeds) {
    if (width < 1 || height < 1 || width > 32768 || height > 32768) {
        throw Error("exact_edt: image size " + std::to_string(width) + "x" +
                    std::to_string(height) + " outside [1, 32768]");
    }
    const std::size_t count = std::size_t(width) * std::size_t(height);
    if (seeds.size() != count) {
        throw Error("exact_edt: seed image has " + std::to_string(seeds.size()) +
                    " bytes, expected " + std::to_string(count));
    }
    // Pass 1 (columns): distance along y to the nearest seed in the same column, and its row.
    std::vector<std::int64_t> col_d2(count);
    std::vector<int> col_row(count, -1);
    for (int x = 0; x < width; ++x) {
        int last = -1;
        for (int y = 0; y < height; ++y) {
            const std::size_t i = std::size_t(y) * width + x;
            if (seeds[i]) {
                last = y;
            }
            col_row[i] = last;
        }
        last = -1;
        for (int y = height - 1; y >= 0; --y) {
            const std::size_t i = std::size_t(y) * width + x;
            if (seeds[i]) {
                last = y;
            }
            if (last >= 0 && (col_row[i] < 0 || last - y < y - col_row[i])) {
                col_row[i] = last;
            }
            col_d2[i] = col_row[i] < 0 ? kInf : std::int64_t(col_row[i] - y) * (col_row[i] - y);
        }
    }
    // Pass 2 (rows): lower envelope of (x - q)^2 + col_d2(q).
    EdtResult r;
    r.width = width;
    r.height = height;
    r.distance2.resize(count);
    r.nearest.resize(count);
    std::vector<int> v(width + 1);
    std::vector<double> z(width + 2);
    std::vector<std::int64_t> out(width);
    std::vector<int> arg(width);
    for (int y = 0; y < height; ++y) {
        const std::size_t row = std::size_t(y) * width;
        envelope_1d(width, col_d2.data() + row, out.data(), arg.data(), v, z);
        for (int x = 0; x < width; ++x) {
            if (arg[x] < 0) {
                r.distance2[row + x] = kNoSeedDistance2;
                r.nearest[row + x] = kNoSeed;
            } else {
                r.distance2[row + x] = static_cast<std::uint32_t>(out[x]);
                r.nearest[row + x] =
                    static_cast<std::int32_t>(std::size_t(col_row[row + arg[x]]) * width + arg[x]);
            }
        }
    }
    return r;
}

} // namespace ramus::engine::image
