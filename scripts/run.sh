#!/usr/bin/env bash
# The README's run command: install, build (Release) and run the main job on the embedded default scenario.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release -DSK_BUILD_TESTS=OFF -DSK_BUILD_BENCH=OFF >/dev/null
cmake --build build/release --target stationkeep -j"$(nproc)"
./build/release/apps/stationkeep run "$@"
