# shellcheck shell=sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by the benchmark scripts.
# best_wall RUNS CMD...: the smallest wall time of RUNS runs of CMD (its
# output discarded), in seconds with six decimals; a failing run names the
# command on stderr and returns 1.
best_wall()
{
  bw_runs=$1
  shift
  bw_best=
  bw_i=0
  while [ "$bw_i" -lt "$bw_runs" ]; do
    bw_s=$(date +%s.%N)
    if ! "$@" > /dev/null 2>&1; then
      echo "$(basename "$0"): failed: $*" >&2
      return 1
    fi
    bw_e=$(date +%s.%N)
    bw_best=$(awk -v s="$bw_s" -v e="$bw_e" -v b="$bw_best" \
      'BEGIN { t = e - s; if (b == "" || t < b) b = t; printf "%.6f", b }')
    bw_i=$((bw_i + 1))
  done
  echo "$bw_best"
}
