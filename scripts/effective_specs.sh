#!/usr/bin/env bash
# Writes `gaitopt validate`'s output (size, memory estimate, effective spec) for every shipped
# spec into OUT_DIR, one file per spec, so that two builds can be diffed: a change that is not
# meant to change any spec's meaning must leave these identical.
#
# Usage: scripts/effective_specs.sh OUT_DIR [GAITOPT]   (default: build/release/app/gaitopt)
#   e.g. scripts/effective_specs.sh /tmp/before /path/to/old/gaitopt
#        scripts/effective_specs.sh /tmp/after && diff -r /tmp/before /tmp/after
# Paths under the source tree are written relative to it, so trees in other folders compare.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: scripts/effective_specs.sh OUT_DIR [GAITOPT]}
gaitopt=${2:-build/release/app/gaitopt}
mkdir -p "$out"
root=$(pwd)
status=0
for spec in $(git ls-files 'specs/*.yaml' | grep -v '^specs/sweeps/'); do
  file="$out/$(echo "$spec" | tr / _).txt"
  if ! "$gaitopt" validate "$spec" > "$file.tmp" 2>&1; then
    echo "effective_specs: $spec does not validate (see $file)" >&2
    status=1
  fi
  sed "s|$root/||g" "$file.tmp" > "$file"
  rm -f "$file.tmp"
done
echo "effective_specs: $(ls "$out" | wc -l) specs written to $out"
exit $status
