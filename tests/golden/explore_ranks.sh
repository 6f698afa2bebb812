#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# explore_ranks.sh ISD CASE [MPIRUN]: CASE gives the same output and the
# same notes on stderr, each byte for byte, run serially (one thread), with
# two, four and eight threads, and (given MPIRUN, an MPI build) under "mpirun -n 2" on this
# machine, oversubscribed, one thread per rank.
set -u
case $1 in /*) isd=$1 ;; *) isd=$PWD/$1 ;; esac
case $2 in /*) case_file=$2 ;; *) case_file=$PWD/$2 ;; esac
mpirun=${3:-}
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
cp "$case_file" "$tmp/case.isd" || exit 99
cd "$tmp" || exit 99
# same NAME: NAME.out and NAME.err are serial.out and serial.err
same() {
  for s in out err; do
    if ! cmp -s "serial.$s" "$1.$s"; then
      diff -u "serial.$s" "$1.$s"
      return 1
    fi
  done
}
ISD_THREADS=1 "$isd" case.isd > serial.out 2> serial.err || { cat serial.out serial.err; exit 1; }
[ -s serial.out ] || { echo "no output"; exit 1; }
for n in 2 4 8; do
  ISD_THREADS=$n "$isd" case.isd > threads.out 2> threads.err || { cat threads.out threads.err; exit 1; }
  same threads || exit 1
done
echo "serial, 2-, 4- and 8-thread runs agree ($(wc -l < serial.out) lines, $(wc -l < serial.err) on stderr)"
[ -n "$mpirun" ] || exit 0
# CI runs as root in a container; Open MPI refuses that unless told.
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
  "$mpirun" -n 2 --oversubscribe -x ISD_THREADS=1 "$isd" case.isd > ranks.out 2> ranks.err ||
  { cat ranks.out ranks.err; exit 1; }
same ranks || exit 1
echo "serial and 2-rank MPI runs agree"
