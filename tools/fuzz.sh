#!/usr/bin/env bash
# Fuzzes every input parser with libFuzzer (ASan + UBSan): tools/fuzz.sh SECONDS [TARGET...]
# Targets: ply obj stl off vtk gltf glb style script (default: all). Each runs SECONDS seconds
# from its seed corpus (tests/fuzz/corpus/TARGET, read only; new inputs go to a scratch folder).
# Exits non-zero on any crash, leak, timeout or out-of-memory; the input that did it is kept in
# build-fuzz/findings/TARGET/ (make it a regression test: tests/fuzz/corpus/TARGET/).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?usage: tools/fuzz.sh SECONDS [TARGET...]}
shift
targets=("$@")
if ((${#targets[@]} == 0)); then
    targets=(ply obj stl off vtk gltf glb style script)
fi
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DRAMUS_FUZZ=ON -DRAMUS_BUILD_TESTS=OFF -DRAMUS_BUILD_VIEWER=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]/#/fuzz_}"
status=0
for t in "${targets[@]}"; do
    scratch=$(mktemp -d)
    findings=build-fuzz/findings/$t
    mkdir -p "$findings"
    echo "fuzz: $t for ${seconds}s" >&2
    if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        "build-fuzz/tests/fuzz/fuzz_$t" "$scratch" "tests/fuzz/corpus/$t" \
        -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
        -artifact_prefix="$findings/" -print_final_stats=1 >"$findings/log.txt" 2>&1; then
        echo "fuzz: $t FAILED (see $findings/log.txt)" >&2
        tail -n 30 "$findings/log.txt" >&2
        status=1
    else
        grep -E "stat::number_of_executed_units" "$findings/log.txt" | sed "s/^/fuzz: $t /" >&2 || true
    fi
    rm -rf "$scratch"
done
exit $status
