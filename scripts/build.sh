#!/usr/bin/env bash
# Configure and build one flavour: scripts/build.sh [release|asan|fuzz]  (folder build/,
# build-asan/ or build-fuzz/: the case loader's libFuzzer target, built with clang)
set -euo pipefail
cd "$(dirname "$0")/.."
flavour="${1:-release}"
case "$flavour" in
  release) dir=build; args=(-DCMAKE_BUILD_TYPE=Release) ;;
  # -g1: line tables only, all a sanitizer's stack trace needs (a third less compile time than -g).
  asan) dir=build-asan; args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG"
        -DUWBLAST_SANITIZE=ON -DUWBLAST_BUILD_BENCH=OFF) ;;
  # -O0: the loader's 30 s of fuzzing in CI wants the build soon more than fast code (a third
  # less compile time than -O1, which built in 100 s instead of -O2's 120 s).
  fuzz) dir=build-fuzz; args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O0 -g1 -DNDEBUG" -DUWBLAST_FUZZ=ON -DUWBLAST_BUILD_TESTS=OFF
        -DUWBLAST_BUILD_BENCH=OFF -DUWBLAST_NATIVE=OFF -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14) ;;
  *) echo "usage: $0 [release|asan|fuzz]" >&2; exit 2 ;;
esac
target=(); [ "$flavour" = fuzz ] && target=(--target uwblast_fuzz_case_loader)
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
# UWBLAST_UNITY=1 (the test command): unity batches of 8 sources, parsing the shared headers once
# a batch (the ASan build: 11.4 instead of 17.8 CPU minutes); a developer's folder stays per file.
[ "${UWBLAST_UNITY:-0}" = 1 ] && args+=(-DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8)
[ -f "$dir/CMakeCache.txt" ] || cmake -S . -B "$dir" "${gen[@]}" "${args[@]}" >/dev/null
cmake --build "$dir" -j "$(nproc)" "${target[@]}"
