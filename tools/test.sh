#!/usr/bin/env bash
# Builds Ramus and runs the whole test suite: once in Release (then the installed package: the
# examples/cpp program built against `cmake --install` alone, and the installed Python module),
# then the unit tests once more
# under AddressSanitizer + UndefinedBehaviorSanitizer (RAMUS_SKIP_SANITIZE=1 skips that run),
# then every libFuzzer target briefly (RAMUS_FUZZ_SECONDS each, default 10; 0 skips) and the
# ThreadSanitizer run of the viewer's background parameterization (RAMUS_SKIP_TSAN=1 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DRAMUS_BUILD_TESTS=ON >/dev/null
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"
# The installed package: `cmake --install`, then a program built against it alone (examples/cpp)
# renders a PNG (77: no Vulkan device), and the installed Python module imports.
prefix=$(mktemp -d)
cmake --install build --prefix "$prefix" >/dev/null
cmake -S examples/cpp -B build-example -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build build-example -j "$jobs"
example_status=0
(cd build-example && ./ramus_example) || example_status=$?
if [[ $example_status != 0 && $example_status != 77 ]]; then
    echo "test.sh: the installed-package example failed ($example_status)" >&2
    exit 1
fi
if [[ -d "$prefix/lib/python3/dist-packages" ]]; then
    PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
        "import ramus; print('installed module:', ramus.__doc__.split(':')[0])"
fi
rm -rf "$prefix"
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
