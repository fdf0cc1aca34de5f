#!/usr/bin/env bash
# Builds Ramus and runs the whole test suite: once in Release, then the unit tests once more
# under AddressSanitizer + UndefinedBehaviorSanitizer (RAMUS_SKIP_SANITIZE=1 skips that run),
# then every libFuzzer target briefly (RAMUS_FUZZ_SECONDS each, default 10; 0 skips) and the
# ThreadSanitizer run of the viewer's background parameterization (RAMUS_SKIP_TSAN=1 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DRAMUS_BUILD_TESTS=ON >/dev/null
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"
if [[ "${RAMUS_SKIP_SANITIZE:-0}" != 1 ]]; then
    # Release flags (no -g) keep the instrumented build within CI's time; only what the unit
    # tests need is built (the Vulkan tests run once, above, under the validation layer).
    cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DRAMUS_BUILD_TESTS=ON \
        -DRAMUS_SANITIZE=ON -DRAMUS_BUILD_VIEWER=OFF >/dev/null
    cmake --build build-sanitize -j "$jobs" --target ramus ramus_geometry_tests ramus_engine_tests ramus_frame_tests \
        ramus_tools_tests
    # Leak checking is off: the Vulkan loader and Mesa keep process-lifetime allocations.
    ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        ctest --test-dir build-sanitize --output-on-failure -j "$jobs" -L unit
fi
fuzz_seconds=${RAMUS_FUZZ_SECONDS:-10}
if [[ "$fuzz_seconds" != 0 ]]; then
    tools/fuzz.sh "$fuzz_seconds"
fi
if [[ "${RAMUS_SKIP_TSAN:-0}" != 1 ]]; then
    tools/tsan.sh
fi
