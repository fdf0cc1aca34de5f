#!/usr/bin/env bash
# ThreadSanitizer run of the viewer's background parameterization and re-rooting
# (tests/tsan/param_worker_tsan.cpp): builds build-tsan with clang-14 -fsanitize=thread and runs
# it; any race report makes it exit non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
CC=clang-14 CXX=clang++-14 cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DRAMUS_TSAN=ON -DRAMUS_BUILD_TESTS=OFF -DRAMUS_BUILD_VIEWER=OFF >/dev/null
cmake --build build-tsan -j "$(nproc)" --target param_worker_tsan
TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1" build-tsan/tests/tsan/param_worker_tsan
