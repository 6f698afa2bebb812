#!/bin/sh
# save(): the session's definitions written as a script, run in a fresh isd,
# make the same names with the same values.  TAP.
# Usage: save.sh ISD
# SPDX-License-Identifier: GPL-3.0-or-later
case $1 in /*) isd=$1 ;; *) isd=$PWD/$1 ;; esac
n=0
failed=0
tmp=$(mktemp -d) || exit 99
trap 'rm -rf "$tmp"' EXIT
export LC_ALL=C
# shellcheck source=tests/repl/tap.sh
. "$(dirname "$0")/tap.sh"
cd "$tmp" || exit 99


# b reads the first a; f reads k when called, after k changed; c reads a
# name cleared since; scratch is cleared and read by nothing; y reads `_`.
cat >session.in <<'IN'
k = 40 kN/m
m = 250 kg
fn wn(k, m) = sqrt(k / m)
a = 1
b = a * 2
a = 5
f = x -> x * k
k = 50 kN/m
g = f(2 m)
tmp = 3
c = tmp + 1
clear("tmp")
scratch = 9
clear("scratch")
3 + \
  4
y = _ * 2
print("<<")
who
print(">>")
save("s.isd")
IN
"$isd" --interactive <session.in >session.out 2>session.err
check "$?:$(cat session.err)" "0:" "the session runs without an error"
who_repl=$(sed 's/\(isd> \|\.\.\. \)//g' session.out | sed -n '/^<<$/,/^>>$/p' | sed '1d;$d')

# By hand: b = 1 * 2; c = 3 + 1; g = 2 m * 50 kN/m = 100 kN;
# y = (3 + 4) * 2; wn = sqrt(50 kN/m / 250 kg) = sqrt(200) rad/s = 2.25079 Hz.
printf 'print(a, b, c, g, y, wn(k, m) in Hz)\nwho\n' >check.isd
out=$(cat s.isd check.isd | "$isd" - 2>&1)
check "$?" 0 "the saved file runs as a script"
check "$(printf '%s\n' "$out" | head -n 1)" "5 2 4 100000 N 14 2.25079 Hz" "the saved definitions have the session's values"
check "$(printf '%s\n' "$out" | sed 1d)" "$who_repl" "who() after the saved file is who() of the session"
check "$(printf '%s\n' "$who_repl" | cut -d' ' -f1 | tr '\n' ' ')" "a b c f g k m wn y " "who() lists the session's names, sorted"
check "$(grep -c scratch s.isd)" 0 "a name cleared and read by nothing is left out"
check "$(tail -n 1 s.isd)" 'clear("tmp")' "a cleared name that a definition read is made, then cleared"
check "$(grep -c '^a = ' s.isd)" 2 "the earlier a that b read is kept"

# A recursive function, a name cleared then made again, a function that
# calls one defined after it.  By hand: 5! = 120; q = 2; h(3) = 3 + 1 = 4.
cat >more.in <<'IN'
fn fact(n) = if(n <= 1, 1, n * fact(n - 1))
q = 1
clear("q")
q = 2
h = x -> inc(x)
fn inc(x) = x + 1
v = h(3)
save("m.isd")
IN
"$isd" --interactive <more.in >/dev/null 2>more.err
out=$(printf 'print(fact(5), q, v)\nwho\n' | cat m.isd - | "$isd" - 2>&1)
check "$(printf '%s\n' "$out" | head -n 1)" "120 2 4" "recursion, a name made again after clear, a function defined after its caller"
check "$(grep -c '^q = ' m.isd):$(grep -c clear m.isd)" "1:0" "only the q in force is saved, and nothing is cleared"

# Element and field updates, a compound assignment and a for loop, which
# defines its variable and what its body assigns, nested loops included:
# written once, whole, with what it read.  By hand: xs = [10, 2, 3];
# total = 0 + 10 + 2 + 3 = 15; the loop leaves i = 3, j = 2, last = 2;
# r = {a: 1, b: 2}; n = 5 after n += 5; sq = 2 * 15 = 30.
cat >loop.in <<'IN'
xs = [1, 2, 3]
xs[0] = 10
r = {a: 1}
r.b = 2
n = 0
n += 5
total = 0
for i in xs {
  total += i
  for j in [1, 2] { last = j }
}
sq = total * 2
save("l.isd")
IN
"$isd" --interactive <loop.in >/dev/null 2>loop.err
out=$(printf 'print(xs, r, n, total, i, j, last, sq)\n' | cat l.isd - | "$isd" - 2>&1)
check "$out" "[10, 2, 3] {a: 1, b: 2} 5 15 3 2 2 30" "updates, += and a for loop with a nested one are saved"
check "$(grep -c '^for i in xs' l.isd)" 1 "the loop is written once for the names it defines"
printf 'total = 0\nfor i in [1, 2] { total += i }\nclear("i")\nsave("c.isd")\n' | "$isd" - 2>&1
check "$(tail -n 1 c.isd)" 'clear("i")' "a loop variable cleared since is made by the loop, then cleared"

# A later save replaces the file whole; a file that cannot be written is an
# error naming it, and the session goes on.
printf 'z = 1\nsave("s.isd")\nsave("nodir/s.isd")\nz\n' | "$isd" --interactive >o2 2>e2
check "$(grep -v '^#' s.isd)" "z = 1" "save() replaces the file"
check "$(grep -c "cannot write 'nodir/s.isd'" e2)" 1 "a file that cannot be written is named in the error"
check "$(tail -c 8 o2)" "1
isd> " "the session goes on after a failed save"

echo "1..$n"
exit $failed
