# Sourced by the operator tools' wrappers (forecast.sh, monitor.sh), which run a tool
# against a running simulation from outside the launcher:
#   operator_tool WRAPPER PROGRAM GIVE_RUN RUN_DIR [tool options]
# prints the wrapper's usage (its lines 2-8) for no RUN_DIR or --help (exit 64), checks
# that RUN_DIR is a run folder (its domain.txt; exit 2) and runs PROGRAM under
# $IFOM_BUILD_DIR (default build) with --domain <the run's domain>, then RUN_DIR itself
# when GIVE_RUN is 1, then the tool options.
operator_tool() {
  local wrapper=$1 program=$2 give_run=$3
  shift 3
  if [ $# -lt 1 ] || [ "$1" = "--help" ]; then
    sed -n '2,8p' "$wrapper" | sed 's/^# \{0,1\}//'
    exit 64
  fi
  local run=$1 repo
  shift
  [ -f "$run/domain.txt" ] || { echo "$(basename "$wrapper"): $run/domain.txt not found (is it a run folder?)" >&2; exit 2; }
  [ "$give_run" = 1 ] && set -- "$run" "$@"
  repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  exec "${IFOM_BUILD_DIR:-$repo/build}/$program" --domain "$(cat "$run/domain.txt")" "$@"
}
