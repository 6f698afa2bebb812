#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench_explore.sh ISD EXAMPLE [MPI-ISD MPIRUN] [RUNS]: examples/explore.isd
# (39 layouts optimised) on one thread, on two, and, given an MPI build and
# mpirun, on two MPI ranks of one thread each against one rank.  Prints the
# best wall time of RUNS (default 3) and the speed-ups.  Not a test.
if [ $# -ne 2 ] && [ $# -ne 4 ] && [ $# -ne 5 ]; then
  echo "usage: bench_explore.sh ISD EXAMPLE [MPI-ISD MPIRUN [RUNS]]" >&2
  exit 2
fi
abspath() { case $1 in /*) echo "$1" ;; *) echo "$PWD/$1" ;; esac; }
isd=$(abspath "$1")
example=$2
mpi_isd=${3:+$(abspath "$3")}
mpirun=${4:-}
runs=${5:-3}
# shellcheck source=bench/best_time.sh
. "$(dirname "$0")/best_time.sh"
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
cp "$example" "$tmp/explore.isd" || exit 1
cd "$tmp" || exit 1
# CI machines run as root; Open MPI refuses that unless told.
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_ALLOW_RUN_AS_ROOT OMPI_ALLOW_RUN_AS_ROOT_CONFIRM

# best_time CMD...: the smallest wall time of $runs runs, in seconds
best_time() { best_wall "$runs" "$@"; }

t1=$(best_time env ISD_THREADS=1 "$isd" explore.isd) || exit 1
t2=$(best_time env ISD_THREADS=2 "$isd" explore.isd) || exit 1
awk -v t1="$t1" -v t2="$t2" 'BEGIN {
  printf "explore.isd, 1 thread    %.3f s\n", t1
  printf "explore.isd, 2 threads   %.3f s   (speed-up %.2f)\n", t2, t1 / t2
}'
[ -n "$mpirun" ] || exit 0
r1=$(best_time "$mpirun" -n 1 -x ISD_THREADS=1 "$mpi_isd" explore.isd) || exit 1
r2=$(best_time "$mpirun" -n 2 --oversubscribe -x ISD_THREADS=1 "$mpi_isd" explore.isd) || exit 1
r0=$(best_time "$mpirun" -n 2 --oversubscribe "$mpi_isd" -e 'print(0)') || exit 1
awk -v r1="$r1" -v r2="$r2" -v r0="$r0" 'BEGIN {
  printf "mpirun -n 1              %.3f s\n", r1
  printf "mpirun -n 2              %.3f s   (speed-up %.2f; %.2f without the %.3f s MPI start-up)\n", r2, r1 / r2, (r1 - r0) / (r2 - r0), r0
}'
