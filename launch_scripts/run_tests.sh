#!/usr/bin/env bash
# The test job on a fresh Debian 12 machine: installs what is missing, builds with
# warnings as errors, runs every test tier (unit, component, system) with ctest -j2.
# usage: launch_scripts/run_tests.sh [ctest options, e.g. -L unit]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
"$here/build.sh" "$repo/build"
cd "$repo/build"
ctest -j2 --output-on-failure --timeout 900 "$@"
