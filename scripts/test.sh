#!/usr/bin/env bash
# The README's test command: install, build (Release, warnings as errors) and run the whole CTest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build/test -G Ninja -DCMAKE_BUILD_TYPE=Release -DSK_WERROR=ON -DSK_BUILD_BENCH=ON
cmake --build build/test -j"$(nproc)"
ctest --test-dir build/test --output-on-failure -j"$(nproc)" "$@"
