#!/usr/bin/env bash
# The live operator view of a running simulation, from outside the launcher: the fleet,
# Kp and Kc per direction and the latest events, refreshed twice a second (Ctrl-C ends).
# usage: launch_scripts/monitor.sh RUN_DIR [ifom_monitor options]
#   e.g. launch_scripts/monitor.sh runs/three_vehicle_ifom-20261217-180000
#        launch_scripts/monitor.sh RUN_DIR --once     (one snapshot, for scripts)
# Options and exit status: build/tools/monitor/ifom_monitor --help. Environment:
# IFOM_BUILD_DIR, where the programs were built (default build).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/operator_tool.sh"
operator_tool "$0" tools/monitor/ifom_monitor 1 "$@"
