#!/usr/bin/env bash
# Quick start 2: install dependencies, build, and run the test suite.
# Usage: scripts/test.sh [release|debug-asan]   (default release)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
scripts/setup.sh
scripts/build.sh "$preset"
cd "build/$preset"
ctest --output-on-failure -j "$(nproc)"
