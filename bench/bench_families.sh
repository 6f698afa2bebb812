#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench_families.sh ISD [RUNS]: families() over the 551 layouts of at most
# five elements (tests/golden/optim/families5.isd's workload) on one
# thread and on two; the layouts of each admittance shape and element
# count are one task.  Prints the best wall time of RUNS (default 3) and the
# speed-up, the two measured in the same run.  Not a test.
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: bench_families.sh ISD [RUNS]" >&2
  exit 2
fi
case $1 in /*) isd=$1 ;; *) isd=$PWD/$1 ;; esac
runs=${2:-3}
# shellcheck source=bench/best_time.sh
. "$(dirname "$0")/best_time.sh"
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/families.isd" <<'ISD'
f = families(layouts(max_elements = 5))
print(len(f.layout), max(f.family), len(filter((s) -> s == "no", f.settled)))
ISD
cd "$tmp" || exit 1
t1=$(best_wall "$runs" env ISD_THREADS=1 "$isd" families.isd) || exit 1
t2=$(best_wall "$runs" env ISD_THREADS=2 "$isd" families.isd) || exit 1
awk -v t1="$t1" -v t2="$t2" 'BEGIN {
  printf "families of 551 layouts, 1 thread    %.3f s\n", t1
  printf "families of 551 layouts, 2 threads   %.3f s   (speed-up %.2f)\n", t2, t1 / t2
}'
