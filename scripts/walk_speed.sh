#!/usr/bin/env bash
# The default walk (specs/predictive2d/walk.yaml) from its three initial guesses, solved side by
# side by an earlier gaitopt (its binary and its walk.yaml) and by this checkout's, interleaved
# run by run on one core, REPEATS times; medians per guess of CPU time, iterations and the
# objective reached, the mean over the guesses and the ratio new/old, in
# reports/walk_speed/table.md.
#
# Usage: scripts/walk_speed.sh BASE_COMMIT [REPEATS] [-- --set key=value ...]
#   BASE_COMMIT  the earlier version (built once into build/base-<commit>)
#   --set ...    extra overrides for the new runs only (to try a lever against the base)
# TABLE_ONLY=1 re-tabulates the runs already in reports/walk_speed.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=lib/side_by_side.sh
source scripts/lib/side_by_side.sh
side_by_side_setup walk_speed 3 "$@"

run() {  # label binary spec guess repeat [--set ...]
  local label=$1 bin=$2 spec=$3 g=$4 r=$5; shift 5
  local dir=$out/${label}_g${g}_r$r
  "$bin" solve "$spec" -q --overwrite -o "$dir" --set initial_guess.number="$g" "$@" \
    > "$dir.log" 2>&1 || true
  echo "$label guess $g repeat $r: $(tail -1 "$dir.log")" >&2
}

if [ "${TABLE_ONLY:-0}" != 1 ]; then
  for r in $(seq 1 "$repeats"); do
    for g in 1 2 3; do
      # Alternate which goes first, so that a drift of the machine favours neither.
      if (( (r + g) % 2 )); then
        run old "$old_bin" "$tree/specs/predictive2d/walk.yaml" "$g" "$r"
        run new "$new_bin" specs/predictive2d/walk.yaml "$g" "$r" "${extra[@]}"
      else
        run new "$new_bin" specs/predictive2d/walk.yaml "$g" "$r" "${extra[@]}"
        run old "$old_bin" "$tree/specs/predictive2d/walk.yaml" "$g" "$r"
      fi
    done
  done
fi

python3 - "$out" "$sha" "$(git rev-parse --short=12 HEAD)" "${extra[*]:-}" <<'PY' | tee "$out/table.md"
import json, os, statistics, sys
sys.path.insert(0, "scripts/lib")
from side_by_side_runs import table_inputs
out, old_sha, new_sha, extra, runs = table_inputs(sys.argv)
print(f"walk.yaml, old = {old_sha} (its walk.yaml), new = {new_sha}"
      + (f" with {extra}" if extra else "") + "; medians over repeats, CPU s of the solve.\n")
print("| guess | old CPU s | old iterations | old objective | new CPU s | new iterations | new objective | new/old CPU |")
print("|---|---|---|---|---|---|---|---|")
means = {"old": [], "new": []}
for g in (1, 2, 3):
    cells = [str(g)]
    med = {}
    for label in ("old", "new"):
        ms = runs.get((label, g), [])
        if not ms:
            cells += ["—"] * 3; continue
        cpu = statistics.median(m["timing_s"]["total"] for m in ms)
        its = sorted({m["solver"]["iterations"] for m in ms})
        objs = sorted({round(m["solver"]["objective"], 7) for m in ms})
        ok = all(m["solver"]["success"] for m in ms)
        med[label] = cpu
        means[label].append(cpu)
        cells += [f"{cpu:.1f} (n={len(ms)}, {min(m['timing_s']['total'] for m in ms):.1f}–{max(m['timing_s']['total'] for m in ms):.1f})",
                  "/".join(map(str, its)), "/".join(f"{o:.7f}" for o in objs) + ("" if ok else " NOT solved")]
    cells.append(f"{med['new'] / med['old']:.2f}" if len(med) == 2 else "—")
    print("| " + " | ".join(cells) + " |")
if len(means["old"]) == 3 and len(means["new"]) == 3:
    mo, mn = statistics.mean(means["old"]), statistics.mean(means["new"])
    print(f"\nMean over the three guesses: old {mo:.1f} s, new {mn:.1f} s, new/old {mn / mo:.2f}.")
PY
