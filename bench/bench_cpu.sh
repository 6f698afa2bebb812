#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench/bench_cpu.sh ISD [EXAMPLES-DIR]: run every example (*.isd in
# EXAMPLES-DIR, default the examples/ beside this folder) with ISD_THREADS=1
# in a scratch folder and print its wall time, its CPU time (user + system,
# from /usr/bin/time) and CPU / wall, flagging any ratio above 1.1: with one
# isd thread that means another thread spinning (a threaded BLAS's workers,
# which isd limits at start-up).  Runs shorter than 0.05 s are too coarse for
# /usr/bin/time's hundredths and are not judged.  Exit status 1 when a run
# fails or is flagged, 77 without /usr/bin/time.
isd=${1:?usage: bench_cpu.sh ISD [EXAMPLES-DIR]}
dir=${2:-$(cd "$(dirname "$0")/../examples" && pwd)}
case $isd in
  /*) ;;
  *) isd=$(pwd)/$isd ;;
esac
[ -x /usr/bin/time ] || { echo "bench_cpu: /usr/bin/time not found: skipped"; exit 77; }
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
blas=$(ldd "$isd" 2>/dev/null | awk '/libblas|openblas|blis|mkl/ { print $3 }' | tr '\n' ' ')
echo "BLAS loaded: ${blas:-none found by ldd}"
echo "OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS-(unset)} OMP_NUM_THREADS=${OMP_NUM_THREADS-(unset)}"
printf '%-24s %9s %9s %9s\n' example "wall [s]" "CPU [s]" CPU/wall
status=0
for f in "$dir"/*.isd; do
  name=$(basename "$f" .isd)
  mkdir "$tmp/$name" || exit 1
  if ! (cd "$tmp/$name" && ISD_THREADS=1 /usr/bin/time -f '%e %U %S' -o "$tmp/$name.time" \
      "$isd" "$f" >/dev/null 2>"$tmp/$name.err"); then
    echo "$name: failed: $(tail -n 1 "$tmp/$name.err")"
    status=1
    continue
  fi
  line=$(awk -v n="$name" '{ cpu = $2 + $3; r = $1 > 0 ? cpu / $1 : 0;
      flag = $1 < 0.05 ? "  (too short to judge)" : r > 1.1 ? "  ABOVE 1.1" : "";
      printf "%-24s %9.2f %9.2f %9.2f%s\n", n, $1, cpu, r, flag }' "$tmp/$name.time")
  echo "$line"
  case $line in
    *"ABOVE 1.1") status=1 ;;
  esac
done
exit "$status"
