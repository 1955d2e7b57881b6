#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs what is missing, builds, runs the
# default scenario as separate processes and writes its report.
# usage: launch_scripts/run_default.sh [run_scenario.sh options, e.g. --rate 1.0]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
"$here/build.sh" "$repo/build"
exec "$here/run_scenario.sh" "$repo/scenarios/three_vehicle_ifom.yaml" --build-dir "$repo/build" "$@"
