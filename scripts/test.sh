#!/usr/bin/env bash
# The test command: install dependencies, build (Release and ASan/UBSan), run the test suite in both.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
bash scripts/install-deps.sh
bash scripts/build.sh release
(cd build && ctest --output-on-failure -j "$(nproc)" --timeout 900)
if [ "${UWBLAST_SKIP_ASAN:-0}" != 1 ]; then
  bash scripts/build.sh asan
  # Sanitized code is ~3x slower: the slow labels stay in the Release run.
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "$(nproc)" --timeout 900 -LE slow)
fi
echo "all tests passed"
