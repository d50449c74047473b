#!/usr/bin/env bash
# The regression check on report metrics: solves specs/sweeps/regression.yaml into
# build/regression and compares every run with the committed baselines of
# tests/baselines/regression/ (gaitopt compare: status, sizes, objective, iterations, R²).
# Exit 0 when nothing regressed, 1 when something did, 2 on bad input.
#
# Usage: scripts/regress.sh            check
#        scripts/regress.sh --update   rewrite the baselines from a fresh run — only when a
#                                      change of results is intended (a new formulation, a
#                                      different default); say why in the commit.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
[ -x build/release/app/gaitopt ] || bash scripts/build.sh release
gaitopt=build/release/app/gaitopt
out=build/regression
baselines=tests/baselines/regression
# Reports only of this build: a stale run of an earlier build is never compared.
rm -rf "$out"
"$gaitopt" sweep specs/sweeps/regression.yaml -o "$out" -j "$(nproc)" || true
if [ "${1:-}" = "--update" ]; then
  rm -rf "$baselines"
  for run in "$out"/runs/*/; do
    id=$(basename "$run")
    mkdir -p "$baselines/runs/$id"
    cp "$run/metrics.json" "$baselines/runs/$id/metrics.json"
  done
  echo "regress: baselines rewritten in $baselines ($(ls "$baselines/runs" | wc -l) runs)"
  exit 0
fi
"$gaitopt" compare "$baselines" "$out"
