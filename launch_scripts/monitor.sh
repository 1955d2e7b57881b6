#!/usr/bin/env bash
# The live operator view of a running simulation, from outside the launcher: the fleet,
# Kp and Kc per direction and the latest events, refreshed twice a second (Ctrl-C ends).
# usage: launch_scripts/monitor.sh RUN_DIR [ifom_monitor options]
#   e.g. launch_scripts/monitor.sh runs/three_vehicle_ifom-20261217-180000
#        launch_scripts/monitor.sh RUN_DIR --once     (one snapshot, for scripts)
# Options and exit status: build/tools/monitor/ifom_monitor --help. Environment:
# IFOM_BUILD_DIR, where the programs were built (default build).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
if [ $# -lt 1 ] || [ "$1" = "--help" ]; then
  sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
  exit 64
fi
run=$1; shift
[ -f "$run/domain.txt" ] || { echo "monitor.sh: $run/domain.txt not found (is it a run folder?)" >&2; exit 2; }
build=${IFOM_BUILD_DIR:-$repo/build}
exec "$build/tools/monitor/ifom_monitor" "$run" "$@"
