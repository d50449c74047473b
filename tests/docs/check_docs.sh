#!/usr/bin/env bash
# The documentation's references resolve: every "docs/formulation.md §X" the tree cites is a
# heading of docs/formulation.md, and every relative Markdown link of the README and docs/
# names a file that exists. Usage: check_docs.sh SOURCE_DIR
set -euo pipefail
cd "$1"
status=0
headings=$(grep -oE '^#+ [0-9]+(\.[0-9]+)?' docs/formulation.md | sed 's/^#* //')
for section in $(git ls-files | grep -vE '^tests/fuzz/regressions/' |
                 xargs grep -hoE 'formulation\.md §[0-9]+(\.[0-9]+)?' 2>/dev/null |
                 sed 's/.*§//' | sort -u); do
  if ! grep -qx "$section" <<<"$headings"; then
    echo "docs/formulation.md has no section $section, which the tree cites:"
    git grep -n "formulation.md §$section\b" | head -3
    status=1
  fi
done
for doc in README.md docs/*.md docs/measurements/*.md; do
  [ -f "$doc" ] || continue
  dir=$(dirname "$doc")
  for target in $(grep -oE '\]\([^)#:]+(#[^)]*)?\)' "$doc" | sed -E 's/^\]\(([^)#]*).*/\1/' | sort -u); do
    [ -z "$target" ] && continue
    if [ ! -e "$dir/$target" ]; then
      echo "$doc links to $target, which does not exist"
      status=1
    fi
  done
done
# Every gaitopt command of the own-model walkthrough runs in scripts/own_model.sh.
while IFS= read -r command; do
  if ! grep -qF -- "\"\$gaitopt\" ${command#gaitopt }" scripts/own_model.sh; then
    echo "docs/own-model.md runs '$command', which scripts/own_model.sh does not"
    status=1
  fi
done < <(awk '/^```sh/{on=1; next} /^```/{on=0} on && /^gaitopt /' docs/own-model.md)
[ $status -eq 0 ] && echo "every formulation citation and relative link resolves; the walkthrough's commands are in its script"
exit $status
