#!/usr/bin/env bash
# An operator's passenger-flow forecasts into a running simulation, from outside the
# launcher: finds the run's DDS domain in <run>/domain.txt and calls ifom_forecast.
# usage: launch_scripts/forecast.sh RUN_DIR --direction up|down --kp X [ifom_forecast options]
#        launch_scripts/forecast.sh RUN_DIR --schedule FILE [--lead S]   (replay over sim time)
#   e.g. launch_scripts/forecast.sh runs/three_vehicle_ifom-20261213-140000 --direction up --kp 1.3
# Options and exit status: build/tools/operator/ifom_forecast --help. Environment:
# IFOM_BUILD_DIR, where the programs were built (default build).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
if [ $# -lt 1 ] || [ "$1" = "--help" ]; then
  sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
  exit 64
fi
run=$1; shift
[ -f "$run/domain.txt" ] || { echo "forecast.sh: $run/domain.txt not found (is it a run folder?)" >&2; exit 2; }
build=${IFOM_BUILD_DIR:-$repo/build}
exec "$build/tools/operator/ifom_forecast" --domain "$(cat "$run/domain.txt")" "$@"
