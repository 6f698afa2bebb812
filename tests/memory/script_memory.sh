#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# script_memory.sh PEAK_RSS ISD: a 200,000-line script of short statements
# runs in memory that does not grow with its length (a statement's tree is
# dropped once it has run): its peak RSS over that of `isd -e 1` must stay
# under 40 MB, 200 bytes a line (keeping every tree took about 430 bytes a
# line, 86 MB).  The bound is generous: this checks the order of magnitude,
# not a figure.  The script also defines functions, lambdas and a unit
# conversion between the plain lines, which must still work at its end.
peak_rss=$1
isd=$2
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
awk 'BEGIN {
  print "fn f(x) = x + 1"
  print "g = (x) -> 2 * x"
  for (i = 0; i < 66666; ++i) {
    print "x = " i
    print "y = x + 2"
    if (i % 1000 == 0) print "z = y m in km"; else print "y"
  }
  print "f(g(y))"
  print "z"
}' > "$tmp/long.isd"
"$isd" "$tmp/long.isd" > "$tmp/out" || { echo "the script failed"; exit 1; }
lines=$(wc -l < "$tmp/out")
last=$(tail -n 2 "$tmp/out" | tr '\n' ' ')
# 66666 values of y less the 67 lines that were z = ..., then f(g(y)) and z
if [ "$lines" -ne 66601 ] || [ "$last" != "133335 66.002 km " ]; then
  echo "wrong output: $lines lines, ending '$last'"
  exit 1
fi
base=$("$peak_rss" "$isd" -e 1) || exit 99
long=$("$peak_rss" "$isd" "$tmp/long.isd") || exit 1
extra=$((long - base))
echo "peak RSS: $long kB, $extra kB over isd -e 1 ($((extra * 1024 / 200000)) bytes a line)"
if [ "$extra" -ge 40960 ]; then
  echo "more than 40 MB over the baseline"
  exit 1
fi
