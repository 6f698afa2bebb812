#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# editors_sync.sh ISD TOP: the editor syntax files under editors/ must be
# exactly what scripts/geneditors makes from ISD's lists of keywords,
# builtins and units (run it after adding any of them).
set -u
isd=$1
top=$2
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
sh "$top/scripts/geneditors" "$isd" "$tmp" > /dev/null || exit 99
status=0
for f in vim/syntax/isd.vim textmate/isd.tmLanguage.json; do
  if ! cmp -s "$tmp/$f" "$top/editors/$f"; then
    echo "editors/$f is out of step with isd's keywords, builtins or units; run scripts/geneditors:"
    diff -u "$top/editors/$f" "$tmp/$f" | cut -c 1-200 | head -40
    status=1
  fi
done
[ $status -eq 0 ] && echo "editors/vim and editors/textmate match isd's keywords, builtins and units"
exit $status
