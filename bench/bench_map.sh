#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench_map.sh ISD [RUNS [LIBBENCH]]: J1 of a quarter car with a
# five-element strut, mapped over 10,000 inertance values in the language,
# and the same through sweep() on every core; then the same 10,000
# evaluations through the library alone (LIBBENCH, default
# bench/bench_map_lib of ISD's build), measured in the same run, and the
# language's time per evaluation over the library's: what the interpreter
# adds, the two run in turns.  Prints the best wall time of RUNS
# (default 5).  Not a test.
if [ $# -lt 1 ] || [ $# -gt 3 ]; then
  echo "usage: bench_map.sh ISD [RUNS [LIBBENCH]]" >&2
  exit 2
fi
isd=$1
runs=${2:-5}
lib=${3:-$(dirname "$isd")/../bench/bench_map_lib}
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/map.isd" <<'ISD'
fn strut(b) = parallel(spring(60 kN/m), damper(2 kN*s/m), series(spring(10 kN/m), inerter(b), damper(1 kN*s/m)))
js = map((b) -> rms(quarter(strut = strut(b))).J1, 1 kg .. 10000 kg)
print(len(js))
ISD
cat > "$tmp/sweep.isd" <<'ISD'
fn strut(b) = parallel(spring(60 kN/m), damper(2 kN*s/m), series(spring(10 kN/m), inerter(b), damper(1 kN*s/m)))
t = sweep((b) -> rms(quarter(strut = strut(b))).J1, b = 1 kg .. 10000 kg)
print(len(t))
ISD
echo 'print(0)' > "$tmp/empty.isd"

# shellcheck source=bench/best_time.sh
. "$(dirname "$0")/best_time.sh"
# best_time FILE: the smallest wall time of $runs runs, in seconds
best_time() { best_wall "$runs" "$isd" "$1"; }

# best_time_once FILE: the wall time of one run, in seconds
best_time_once()
{
  s=$(date +%s.%N)
  "$isd" "$1" > /dev/null || exit 1
  e=$(date +%s.%N)
  echo "$e - $s" | awk '{ split($0, a, " - "); printf "%.6f", a[1] - a[2] }'
}

t0=$(best_time "$tmp/empty.isd")
tm=$(best_time "$tmp/map.isd")
ts=$(best_time "$tmp/sweep.isd")
awk -v t0="$t0" -v tm="$tm" -v ts="$ts" 'BEGIN {
  printf "start-up              %.4f s\n", t0
  printf "map of J1, 10000 b    %.4f s   (%.0f evaluations/s after start-up)\n", tm, 10000 / (tm - t0)
  printf "sweep of J1, 10000 b  %.4f s   (%.0f evaluations/s, all cores)\n", ts, 10000 / (ts - t0)
}'
if [ ! -x "$lib" ]; then
  echo "($lib not built: no library figure)"
  exit 0
fi
# The language and the library in turns, so that both see the machine's
# load alike; the best of $runs each.
tm2=
tl=
i=0
while [ "$i" -lt "$runs" ]; do
  t=$(best_time_once "$tmp/map.isd")
  if [ -z "$tm2" ] || awk -v a="$t" -v b="$tm2" 'BEGIN { exit !(a < b) }'; then
    tm2=$t
  fi
  line=$("$lib" 1) || exit 1
  # the library's time for the 10,000 evaluations, in seconds
  t=$(echo "$line" | awk '{ for (i = 1; i < NF; ++i) if ($(i + 1) == "s") { print $i; exit } }')
  if [ -z "$tl" ] || awk -v a="$t" -v b="$tl" 'BEGIN { exit !(a < b) }'; then
    tl=$t
    best_line=$line
  fi
  i=$((i + 1))
done
echo "$best_line"
awk -v t0="$t0" -v tm="$tm2" -v tl="$tl" 'BEGIN {
  lang = (tm - t0) / 10000; libe = tl / 10000
  printf "language / library    %.2f   (%.2f us against %.2f us an evaluation: %.2f us added)\n",
         lang / libe, 1e6 * lang, 1e6 * libe, 1e6 * (lang - libe)
}'
