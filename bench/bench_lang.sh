#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench_lang.sh ISD [RUNS]: parse + evaluate throughput of the language.
# Generates a 1000-line script of core-language statements (assignments
# with units, arithmetic, function definitions and calls, lists, map,
# conversions), runs `ISD script` RUNS times (default 20; through hyperfine
# when it is installed) and prints runs/s and lines/s.  Not a test: timing
# depends on the machine.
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

if command -v hyperfine >/dev/null 2>&1; then
  hyperfine --warmup 2 --runs "$runs" --export-json "$tmp/h.json" \
    "LC_ALL=C '$isd' '$script' >/dev/null" >&2 || exit 1
  mean=$(sed -n 's/.*"mean": *\([0-9.eE+-]*\).*/\1/p' "$tmp/h.json" | head -n 1)
else
  start=$(date +%s%N)
  i=0
  while [ "$i" -lt "$runs" ]; do
    LC_ALL=C "$isd" "$script" >/dev/null 2>&1 || exit 1
    i=$((i + 1))
  done
  end=$(date +%s%N)
  mean=$(awk -v s="$start" -v e="$end" -v n="$runs" 'BEGIN { printf "%.6f", (e - s) / 1e9 / n }')
fi
awk -v t="$mean" -v l="$lines" -v n="$runs" 'BEGIN {
  if (t <= 0) { print "bench_lang: no time measured"; exit 1 }
  printf "bench_lang: %d-line script, %d runs: %.2f ms/run, %.1f runs/s, %.0f lines/s\n",
    l, n, t * 1e3, 1 / t, l / t
}'
