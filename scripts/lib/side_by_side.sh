# Sourced by the side-by-side speed scripts (walk_speed.sh, tracking3d_speed.sh), which time an
# earlier commit's gaitopt against this checkout's.
#
# side_by_side_setup NAME DEFAULT_REPEATS "$@" reads the scripts' common arguments
# (BASE_COMMIT [REPEATS] [-- --set key=value ...]) and sets: sha (the base commit, 12 hex
# digits), repeats, extra (the --set arguments for the new runs), out (reports/NAME), tree (the
# base commit's sources), old_bin and new_bin. Unless TABLE_ONLY=1 it builds this checkout's
# release tool when it is missing and the base commit's tool once, from `git archive` of it,
# into build/base-SHA.
side_by_side_setup() {
  local name=$1 default_repeats=$2
  shift 2
  local base=${1:?usage: scripts/$name.sh BASE_COMMIT [REPEATS] [-- --set key=value ...]}
  shift
  repeats=$default_repeats
  if [ $# -gt 0 ] && [ "$1" != "--" ]; then repeats=$1; shift; fi
  if [ $# -gt 0 ] && [ "$1" = "--" ]; then shift; fi
  extra=("$@")
  sha=$(git rev-parse --short=12 "$base")
  out=reports/$name
  mkdir -p "$out"
  tree=build/base-$sha/src
  old_bin=build/base-$sha/build/app/gaitopt
  new_bin=build/release/app/gaitopt
  [ "${TABLE_ONLY:-0}" = 1 ] && return 0
  [ -x "$new_bin" ] || { scripts/setup.sh && scripts/build.sh release; }
  if [ ! -x "$old_bin" ]; then
    rm -rf "build/base-$sha" && mkdir -p "$tree"
    git archive "$sha" | tar -x -C "$tree"
    cmake -S "$tree" -B "build/base-$sha/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "build/base-$sha/build" -j "$(nproc)" --target gaitopt
  fi
}
