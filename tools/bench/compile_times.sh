#!/usr/bin/env bash
# Times every compile of a clean build as launch_scripts/build.sh makes it
# (RelWithDebInfo, -j2, no ccache) and prints the build's wall time, the compile time
# per top folder and the slowest translation units (docs/performance.md, "Build time").
# Usage: tools/bench/compile_times.sh [BUILD_DIR] [TARGET]
#   BUILD_DIR  a new folder for the timed build (default: build-compile-times; emptied)
#   TARGET     build only this target (default: all), e.g. ifom_core for a quick look
set -euo pipefail
if [ "${1:-}" = --help ]; then
  sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build_dir=$(realpath -m "${1:-$repo/build-compile-times}")
target=${2:-all}
rm -rf "$build_dir"
mkdir -p "$build_dir"
times="$build_dir/compile_times.txt"
wrapper="$build_dir/time_compile.sh"
cat >"$wrapper" <<WRAP
#!/usr/bin/env bash
# The compiler launcher: runs the compile and appends "<seconds> <source>" to $times.
start=\$(date +%s.%N)
"\$@"
status=\$?
source=""
for arg in "\$@"; do case "\$arg" in *.cpp|*.cxx|*.cc) source=\$arg ;; esac; done
echo "\$(echo "\$(date +%s.%N) - \$start" | bc) \$source" >>"$times"
exit \$status
WRAP
chmod +x "$wrapper"
cmake -S "$repo" -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIFOM_WERROR=ON \
  -DCMAKE_CXX_COMPILER_LAUNCHER="$wrapper" >/dev/null
SECONDS=0
cmake --build "$build_dir" -j2 --target "$target" >"$build_dir/build.log"
echo "build of $target: ${SECONDS} s wall"
strip_prefix() { sed "s|$repo/||; s|$build_dir/||"; }
awk '{s += $1; n++} END {printf "%d translation units, %.0f s of compiles\n", n, s}' "$times"
echo "compile time per top folder [s]:"
strip_prefix <"$times" | awk '{split($2, p, "/"); k = p[1]; if (k == "tests") k = p[1] "/" p[2];
  s[k] += $1} END {for (k in s) printf "  %6.0f %s\n", s[k], k}' | sort -rn
echo "slowest translation units [s]:"
sort -rn "$times" | head -12 | strip_prefix | awk '{printf "  %6.1f %s\n", $1, $2}'
