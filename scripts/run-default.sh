#!/usr/bin/env bash
# The main job: install dependencies, build, run the default case into out/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
bash scripts/install-deps.sh
bash scripts/build.sh release
CASE="${1:-cases/bubble.toml}"
shift || true
./build/app/uwblast run "$CASE" --out out/default "$@"
