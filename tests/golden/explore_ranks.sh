#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# explore_ranks.sh ISD CASE [MPIRUN]: CASE gives the same output, byte for
# byte, run serially (one thread), with four threads, and (given MPIRUN, an
# MPI build) under "mpirun -n 2" on this machine, oversubscribed, one
# thread per rank.
set -u
case $1 in /*) isd=$1 ;; *) isd=$PWD/$1 ;; esac
case $2 in /*) case_file=$2 ;; *) case_file=$PWD/$2 ;; esac
mpirun=${3:-}
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
cp "$case_file" "$tmp/case.isd" || exit 99
cd "$tmp" || exit 99
ISD_THREADS=1 "$isd" case.isd > serial.out 2>&1 || { cat serial.out; exit 1; }
[ -s serial.out ] || { echo "no output"; exit 1; }
ISD_THREADS=4 "$isd" case.isd > threads.out 2>&1 || { cat threads.out; exit 1; }
if ! cmp -s serial.out threads.out; then
  diff -u serial.out threads.out
  exit 1
fi
echo "serial and 4-thread runs agree ($(wc -l < serial.out) lines)"
[ -n "$mpirun" ] || exit 0
# CI runs as root in a container; Open MPI refuses that unless told.
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
  "$mpirun" -n 2 --oversubscribe -x ISD_THREADS=1 "$isd" case.isd > ranks.out 2> ranks.err ||
  { cat ranks.out ranks.err; exit 1; }
if ! cmp -s serial.out ranks.out; then
  diff -u serial.out ranks.out
  exit 1
fi
echo "serial and 2-rank MPI runs agree"
