#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench_memory.sh ISD PEAK_RSS: the peak memory of a 1,000,000-line script of
# short statements (x = 1, y = x + 2, y), against that of `isd -e 1` in the
# same run, as bytes per line; and its run time, as lines per second.
# PEAK_RSS is tests/tools/peak_rss of the same build.  Not a test (that is
# tests/memory/script_memory.sh).
if [ $# -ne 2 ]; then
  echo "usage: bench_memory.sh ISD PEAK_RSS" >&2
  exit 2
fi
isd=$1
peak_rss=$2
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
awk 'BEGIN { for (i = 0; i < 333334; ++i) print "x = " i "\ny = x + 2\ny" }' > "$tmp/long.isd"
lines=$(wc -l < "$tmp/long.isd")
base=$("$peak_rss" "$isd" -e 1) || exit 1
s=$(date +%s.%N)
long=$("$peak_rss" "$isd" "$tmp/long.isd") || exit 1
e=$(date +%s.%N)
awk -v base="$base" -v long="$long" -v n="$lines" -v s="$s" -v e="$e" 'BEGIN {
  printf "isd -e 1              %.1f MB peak RSS\n", base / 1024
  printf "%d-line script   %.1f MB peak RSS (%.0f bytes a line over isd -e 1), %.2f s (%.0f lines/s)\n",
         n, long / 1024, (long - base) * 1024 / n, e - s, n / (e - s)
}'
