#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# sweep_threads.sh ISD CASE [THREADS]: CASE run with one thread and with
# THREADS (default 4) gives the same output, byte for byte (sweep hands
# grid points to threads but puts each result in its point's row and writes
# what each point prints in grid order).
set -u
case $1 in /*) isd=$1 ;; *) isd=$PWD/$1 ;; esac
case $2 in /*) case_file=$2 ;; *) case_file=$PWD/$2 ;; esac
threads=${3:-4}
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
cp "$case_file" "$tmp/case.isd" || exit 99
cd "$tmp" || exit 99
ISD_THREADS=1 "$isd" case.isd > serial.out 2>&1 || { cat serial.out; exit 1; }
ISD_THREADS=$threads "$isd" case.isd > parallel.out 2>&1 || { cat parallel.out; exit 1; }
[ -s serial.out ] || { echo "no output"; exit 1; }
if ! cmp -s serial.out parallel.out; then
  diff -u serial.out parallel.out
  exit 1
fi
echo "serial and $threads-thread runs agree ($(wc -l < serial.out) lines)"
