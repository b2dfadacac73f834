#!/usr/bin/env bash
# The README's test command: installs dependencies, builds, runs the default
# test suite (labels unit and verification; 'slow' is excluded).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
ctest --output-on-failure -L "unit|verification" -j 2
