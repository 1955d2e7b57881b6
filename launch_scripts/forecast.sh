#!/usr/bin/env bash
# An operator's passenger-flow forecasts into a running simulation, from outside the
# launcher: finds the run's DDS domain in <run>/domain.txt and calls ifom_forecast.
# usage: launch_scripts/forecast.sh RUN_DIR --direction up|down --kp X [ifom_forecast options]
#        launch_scripts/forecast.sh RUN_DIR --schedule FILE [--lead S]   (replay over sim time)
#   e.g. launch_scripts/forecast.sh runs/three_vehicle_ifom-20261213-140000 --direction up --kp 1.3
# Options and exit status: build/tools/operator/ifom_forecast --help. Environment:
# IFOM_BUILD_DIR, where the programs were built (default build).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/operator_tool.sh"
operator_tool "$0" tools/operator/ifom_forecast 0 "$@"
