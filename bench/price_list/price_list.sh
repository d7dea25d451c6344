#!/bin/sh
# The price list in one command: builds bench_price_list if needed, runs it (the CSV and its
# context file) and draws the picture next to the CSV.
#   bench/price_list/price_list.sh [--quick] [OUT] [more bench_price_list arguments]
# OUT defaults to out/price_list (out/price_list_quick with --quick); BUILD to build.
# OpenBLAS is pinned to one thread unless OPENBLAS_NUM_THREADS is set: the rows are compared
# with each other, and a shared machine's second core is not reliably free.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${BUILD:-$root/build}
quick=
if [ "${1:-}" = "--quick" ]; then quick=--quick; shift; fi
out=${1:-$root/out/price_list${quick:+_quick}}
[ $# -gt 0 ] && shift
[ -f "$build/build.ninja" ] || { echo "price_list.sh: no configured build in $build (cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTENDRIL_BUILD_BENCH=ON)" >&2; exit 2; }
ninja -C "$build" -j2 bench_price_list >/dev/null
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
if ! git -C "$root" diff --quiet HEAD -- 2>/dev/null; then commit="$commit+changes"; fi
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}
"$build/bin/bench_price_list" $quick --out "$out" --commit "$commit" "$@"
/usr/bin/python3 "$here/plot_price_list.py" "$out/price_list.csv"
