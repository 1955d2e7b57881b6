#!/usr/bin/env bash
# Builds the fuzz targets (tools/fuzz/CMakeLists.txt) with clang's libFuzzer under
# AddressSanitizer and UndefinedBehaviorSanitizer in a build folder of their own, and runs
# each for a bounded time from the committed corpus (tools/fuzz/corpus/<target>/, and
# tools/fuzz/<target>.dict when there is one). The committed corpus is read, never
# written: new inputs go to <build>/corpus/<target>/, a finding to
# <build>/findings/<target>/ (crash-*, leak-*, timeout-*; replay one with
# <build>/tools/fuzz/ifom_fuzz_<target> FILE).
#
# usage: tools/fuzz/run_fuzz.sh [--build-dir DIR] [--time S] [--opt N] [--target T]... [--merge]
#   --build-dir DIR  the fuzz build folder (default: build-fuzz in the repository)
#   --time S         wall seconds each target runs (default 600)
#   --opt N          clang's optimisation level, 0 or 1 (default 1: more executions per
#                    second; 0 compiles in about half the CPU time, for short runs such
#                    as the test suite's)
#   --target T       scenario or forecast_schedule (default: both, one after the other)
#   --merge          afterwards, minimise the committed corpus: the inputs of
#                    corpus/<target>/ and <build>/corpus/<target>/ that add coverage
#                    replace corpus/<target>/ (libFuzzer -merge=1)
# Needs clang++ and libclang-rt-14-dev (launch_scripts/install_deps.sh installs them).
# Exit status: 0 no finding; 1 a finding (its input is in <build>/findings/<target>/);
# 2 the fuzz build failed; 64 bad command line.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
build="$repo/build-fuzz"
time_s=600
opt=1
merge=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build=$2; shift 2 ;;
    --time) time_s=$2; shift 2 ;;
    --opt) opt=$2; shift 2 ;;
    --target) targets+=("$2"); shift 2 ;;
    --merge) merge=1; shift ;;
    --help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "run_fuzz: unknown option $1 (see --help)" >&2; exit 64 ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=(scenario forecast_schedule)
for t in "${targets[@]}"; do
  [ -d "$here/corpus/$t" ] || { echo "run_fuzz: no target $t (no $here/corpus/$t)" >&2; exit 64; }
done
[[ "$opt" =~ ^[01]$ ]] || { echo "run_fuzz: --opt $opt: 0 or 1" >&2; exit 64; }
[[ "$time_s" =~ ^[0-9]+$ ]] && [ "$time_s" -gt 0 ] ||
  { echo "run_fuzz: --time $time_s: a whole number of seconds > 0" >&2; exit 64; }

clangxx=$(command -v clang++ || command -v clang++-14 || true)
clangc=$(command -v clang || command -v clang-14 || true)
if [ -z "$clangxx" ] || [ -z "$clangc" ]; then
  echo "run_fuzz: clang++ not found (launch_scripts/install_deps.sh installs clang)" >&2
  exit 2
fi
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
mkdir -p "$build"
# -O1 (or -O0) and line tables only: quicker to compile than -O2 -g, stack traces still
# name the lines, and without -DNDEBUG every assert is checked. A unity build, like the
# main one (IFOM_UNITY_BUILD). Configured again when the level differs from the folder's.
flags="-O$opt -gline-tables-only"
if ! grep -qxF "CMAKE_CXX_FLAGS_RELWITHDEBINFO:STRING=$flags" "$build/CMakeCache.txt" 2>/dev/null; then
  cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DIFOM_FUZZ=ON \
    -DIFOM_BUILD_TESTS=OFF -DIFOM_WERROR=ON -DCMAKE_CXX_COMPILER="$clangxx" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_C_COMPILER="$clangc" \
    "${launcher[@]}" >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log" >&2; echo "run_fuzz: configure failed" >&2; exit 2; }
fi
cmake --build "$build" -j2 --target "${targets[@]/#/ifom_fuzz_}" >"$build/build.log" 2>&1 ||
  { tail -n 40 "$build/build.log" >&2; echo "run_fuzz: build failed" >&2; exit 2; }

status=0
for t in "${targets[@]}"; do
  work="$build/corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$work" "$findings"
  dict=()
  if [ -f "$here/$t.dict" ]; then dict=(-dict="$here/$t.dict"); fi
  echo "run_fuzz: $t for $time_s s"
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: 2 GB is a runaway.
  if ! "$build/tools/fuzz/ifom_fuzz_$t" -max_total_time="$time_s" -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings/" "${dict[@]}" \
      "$work" "$here/corpus/$t" 2>"$build/fuzz-$t.log"; then
    tail -n 60 "$build/fuzz-$t.log" >&2
    echo "run_fuzz: $t: a finding, in $findings/" >&2
    status=1
    continue
  fi
  grep -E '^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss_mb)' \
    "$build/fuzz-$t.log" || true
  if [ "$merge" = 1 ]; then
    merged="$build/merged/$t"
    rm -rf "$merged" && mkdir -p "$merged"
    "$build/tools/fuzz/ifom_fuzz_$t" -merge=1 "$merged" "$here/corpus/$t" "$work" \
      2>>"$build/fuzz-$t.log"
    rm -f "$here/corpus/$t"/* && cp "$merged"/* "$here/corpus/$t/"
    echo "run_fuzz: $t: corpus/$t now $(ls "$here/corpus/$t" | wc -l) inputs"
  fi
done
exit $status
