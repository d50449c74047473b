#!/usr/bin/env bash
# Quick start 1: install dependencies, build, and solve the bundled default spec: the seed
# paper's 2D predictive walking simulation (report in reports/walk/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release
build/release/app/gaitopt solve specs/predictive2d/walk.yaml "$@"
