#!/usr/bin/env bash
# Quick start 1: install dependencies, build, and solve the bundled default spec.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release
build/release/app/gaitopt solve specs/default.yaml "$@"
