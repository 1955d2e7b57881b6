#!/usr/bin/env bash
# Installs what is missing (Debian packages), configures and builds the project.
# usage: launch_scripts/build.sh [BUILD_DIR]   (default: build)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
build_dir=${1:-$repo/build}

"$here/install_deps.sh"
cmake -S "$repo" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIFOM_WERROR=ON >/dev/null
cmake --build "$build_dir" -j2
