#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench_optim.sh ISD [RUNS] [LAYOUTS]: minimize's default method "auto"
# against "global" (DIRECT-L then local runs, the default before "auto"
# searched locally first), measured in the same run:
#  - the quarter car (ms 250 kg, mu 35 kg, kt 150 kN/m, strut
#    parallel(spring(60 kN/m), damper(c), inerter(b)), V 25 m/s, kappa
#    5e-7 m^3): J1 over c and b with J5 <= 5 mm, its evaluations and the
#    time of one minimize;
#  - explore of the (2,2,2) budget on one thread (ISD_THREADS=1): every
#    LAYOUTS-th of its 749 layouts (default 37, i.e. 21 layouts; 1 for
#    all), ms a layout with explore's default "global" and with "auto".
# Times are the best wall time of RUNS runs (default 3), less isd's
# start-up.  Not a test: nothing is compared.
if [ $# -lt 1 ] || [ $# -gt 3 ]; then
  echo "usage: bench_optim.sh ISD [RUNS] [LAYOUTS]" >&2
  exit 2
fi
case $1 in /*) isd=$1 ;; *) isd=$PWD/$1 ;; esac
runs=${2:-3}
every=${3:-37}
reps=20
# shellcheck source=bench/best_time.sh
. "$(dirname "$0")/best_time.sh"
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
ISD_THREADS=1
export ISD_THREADS

# best_time SCRIPT: the smallest wall time of $runs runs, in seconds
best_time() { best_wall "$runs" "$isd" "$1"; }

quarter()
{
  cat <<EOS
fn car(c, b) = quarter(ms = 250 kg, mu = 35 kg, kt = 150 kN/m,
                       strut = parallel(spring(60 kN/m), damper(c), inerter(b)))
road = whitenoise(V = 25 m/s, kappa = 5e-7 m^3)
fn run(i) = minimize((c, b) -> rms(car(c, b), road).J1,
                     over = {c: [100 N*s/m, 20 kN*s/m], b: [1 kg, 1000 kg]},
                     subject_to = [(c, b) -> rms(car(c, b), road).J5 <= 5 mm], method = "$1")
EOS
}
explore()
{
  cat <<EOS
car = quarter(ms = 250 kg, mu = 35 kg, kt = 150 kN/m, strut = spring(60 kN/m))
road = whitenoise(V = 25 m/s, kappa = 5e-7 m^3)
j = rms(quarter(strut = parallel(spring(60 kN/m), damper(2615.34 N*s/m))), road)
all = layouts(springs = 2, dampers = 2, inerters = 2)
some = map((i) -> all[i], 0 .. len(all) - 1 step $every)
print(len(some))
t = explore(car, road, some, subject_to = {J3: j.J3, J5: j.J5}, static_stiffness = 60 kN/m,
            top = len(some), method = "$1")
EOS
}

echo 'print(0)' > empty.isd
t0=$(best_time empty.isd) || exit 1
for m in auto global; do
  { quarter "$m"; echo "r = run(0)"; echo 'print(r.evals, r.c / (1 N*s/m), r.b / (1 kg), r.objective / (1 m/s^2))'; } > "q_$m.isd"
  "$isd" "q_$m.isd" > "q_$m.res" 2>&1 || { cat "q_$m.res"; exit 1; }
  { quarter "$m"; echo "x = map(run, 1 .. $reps)"; } > "qt_$m.isd"
  best_time "qt_$m.isd" > "qt_$m.time" || exit 1
  explore "$m" > "e_$m.isd"
  "$isd" "e_$m.isd" > "e_$m.res" 2>&1 || { cat "e_$m.res"; exit 1; }
  best_time "e_$m.isd" > "e_$m.time" || exit 1
done
awk -v t0="$t0" -v reps="$reps" \
    -v qa="$(cat q_auto.res)" -v qg="$(cat q_global.res)" \
    -v ta="$(cat qt_auto.time)" -v tg="$(cat qt_global.time)" \
    -v n="$(head -n 1 e_auto.res)" -v ea="$(cat e_auto.time)" -v eg="$(cat e_global.time)" '
function pos(x) { return x > 0 ? x : 1e-9 }
BEGIN {
  split(qa, a, " "); split(qg, g, " ")
  ma = pos(ta - t0) / reps * 1e3; mg = pos(tg - t0) / reps * 1e3
  printf "quarter car, J1 over c, b with J5 <= 5 mm:\n"
  printf "  auto    %5d evaluations  %7.2f ms  (c %.6g N*s/m, b %.6g kg, J1 %.6g m/s^2)\n", a[1], ma, a[2], a[3], a[4]
  printf "  global  %5d evaluations  %7.2f ms  (c %.6g N*s/m, b %.6g kg, J1 %.6g m/s^2)\n", g[1], mg, g[2], g[3], g[4]
  printf "  auto/global: evaluations %.3f, time %.3f\n", a[1] / g[1], ma / mg
  xa = pos(ea - t0) / n * 1e3; xg = pos(eg - t0) / n * 1e3
  printf "explore, %d layouts of the (2,2,2) budget, one thread:\n", n
  printf "  global (explore'"'"'s default)  %8.2f ms a layout\n", xg
  printf "  auto                       %8.2f ms a layout  (auto/global %.3f)\n", xa, xa / xg
}'
