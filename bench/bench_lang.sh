#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench_lang.sh ISD [RUNS]: parse + evaluate throughput of the language.
# Generates a 1000-line script of core-language statements (assignments
# with units, arithmetic, function definitions and calls, lists, map,
# conversions) and runs it RUNS times (default 20) in turns with isd's
# start-up alone (`isd -e 1`): prints the best time of each, their ratio
# and the time a line adds.  Not a test: the times depend on the machine,
# the ratio much less.
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: bench_lang.sh ISD [RUNS]" >&2
  exit 2
fi
isd=$1
runs=${2:-20}
lines=1000
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
script=$tmp/bench.isd

# Ten lines per block, 100 blocks; names carry the block number.
awk -v blocks=$((lines / 10)) 'BEGIN {
  for (i = 1; i <= blocks; i++) {
    printf "k%d = 19.5 kN/m + %d N/m\n", i, i
    printf "m%d = 250 kg + %d g\n", i, i
    printf "r%d = k%d / m%d * 1 s^2\n", i, i, i
    printf "fn f%d(x, y) = (x + y) * %d - x / 2\n", i, i
    printf "F%d = f%d(k%d, 1 kN/m) * 3 cm\n", i, i, i
    printf "xs%d = [1 m, 2 m, 3.5 m, %d cm]\n", i, i
    printf "ys%d = map((x) -> x * 2 + 1 cm, xs%d)\n", i, i
    printf "t%d = sum(ys%d) / len(ys%d) - mean(xs%d)\n", i, i, i, i
    printf "v%d = 65 km/h * (1 + r%d / 1000)\n", i, i
    printf "F%d in kN\n", i
  }
}' >"$script"

if ! LC_ALL=C "$isd" "$script" >"$tmp/out" 2>"$tmp/err"; then
  echo "bench_lang: $isd failed on the generated script:" >&2
  head -n 20 "$tmp/err" >&2
  exit 1
fi

# The script and isd's start-up (`isd -e 1`) in turns, best of each: the
# ratio carries over between machines, the milliseconds do not.
# shellcheck source=bench/best_time.sh
. "$(dirname "$0")/best_time.sh"
t_script=$(best_wall "$runs" env LC_ALL=C "$isd" "$script") || exit 1
t_start=$(best_wall "$runs" env LC_ALL=C "$isd" -e 1) || exit 1
awk -v t="$t_script" -v s="$t_start" -v l="$lines" -v n="$runs" 'BEGIN {
  if (t <= 0 || s <= 0) { print "bench_lang: no time measured"; exit 1 }
  printf "bench_lang: %d-line script, best of %d: %.2f ms, %.2f times the start-up (isd -e 1, %.2f ms); %.1f us a line over it (%.0f lines/s)\n",
    l, n, t * 1e3, t / s, s * 1e3, (t - s) / l * 1e6, (t > s ? l / (t - s) : 0)
}'
