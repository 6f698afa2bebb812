#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench_map.sh ISD [RUNS]: J1 of a quarter car with a five-element strut,
# mapped over 10,000 inertance values in the language (the issue's target:
# under 0.2 s), and the same through sweep() on every core.  Prints the best
# wall time of RUNS (default 5) and evaluations per second.  Not a test.
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: bench_map.sh ISD [RUNS]" >&2
  exit 2
fi
isd=$1
runs=${2:-5}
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

# best_time FILE: the smallest wall time of $runs runs, in seconds
best_time()
{
  best=
  i=0
  while [ "$i" -lt "$runs" ]; do
    s=$(date +%s.%N)
    "$isd" "$1" > /dev/null || exit 1
    e=$(date +%s.%N)
    t=$(echo "$e - $s" | awk '{ split($0, a, " - "); printf "%.6f", a[1] - a[2] }')
    if [ -z "$best" ] || awk -v a="$t" -v b="$best" 'BEGIN { exit !(a < b) }'; then
      best=$t
    fi
    i=$((i + 1))
  done
  echo "$best"
}

t0=$(best_time "$tmp/empty.isd")
tm=$(best_time "$tmp/map.isd")
ts=$(best_time "$tmp/sweep.isd")
awk -v t0="$t0" -v tm="$tm" -v ts="$ts" 'BEGIN {
  printf "start-up              %.4f s\n", t0
  printf "map of J1, 10000 b    %.4f s   (%.0f evaluations/s after start-up)\n", tm, 10000 / (tm - t0)
  printf "sweep of J1, 10000 b  %.4f s   (%.0f evaluations/s, all cores)\n", ts, 10000 / (ts - t0)
}'
