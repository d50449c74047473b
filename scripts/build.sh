#!/usr/bin/env bash
# Configure and build gaitopt. Usage: scripts/build.sh [release|debug-asan]
#   release     -O2, the tool and the tests (build/release)
#   debug-asan  -O0 -g with AddressSanitizer + UBSan, for running the tests (build/debug-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
case "$preset" in
  release)    type=Release ;;
  debug-asan) type=DebugAsan ;;
  *) echo "build.sh: unknown configuration '$preset' (valid: release, debug-asan)" >&2; exit 2 ;;
esac
cmake -S . -B "build/$preset" -DCMAKE_BUILD_TYPE="$type" >/dev/null
cmake --build "build/$preset" -j "$(nproc)"
