#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# bench/peers.sh ISD [RUNS]: the same three workloads in isd's language and
# in each peer that is installed (scipy, python-control, Octave with its
# control package; each one missing is skipped, saying so), and the ratio
# isd / peer for each (below 1: isd is faster).  Optional, never run by
# scripts/test; the numbers depend on the machine and its load.
#   J      one J1/J3/J5 of the quarter car (ms 250 kg, mu 35 kg, kt 150 kN/m)
#          with the strut parallel(spring(40 kN/m), damper(1500 N*s/m),
#          series(spring(12 kN/m), inerter(b), damper(800 N*s/m))) rebuilt
#          for each of 2,000 inertances b; the peers solve the Lyapunov
#          equation of the controller form of Delta (scipy
#          solve_continuous_lyapunov, Octave lyap);
#   resp   the magnitude and unwrapped phase of zs at 2,000 log-spaced
#          frequencies from 0.1 to 1000 rad/s, b = 50 kg (scipy freqs,
#          control.frequency_response, Octave polyval);
#   step   a 10 cm step of road displacement, 10 s at 1 ms, b = 50 kg (isd's
#          default method; scipy lsim, control.forced_response, Octave lsim:
#          zs alone).
# isd's time per call is (script - empty script) / calls, the best of RUNS
# (default 3) runs; a peer's is the best of RUNS repetitions.  The peers'
# transfer functions are written out by hand as in bench/floor_astrom.c.
# Python modules are found on PYTHONPATH as usual.
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: peers.sh ISD [RUNS]" >&2
  exit 2
fi
isd=$1
runs=${2:-3}
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

strut='fn strut(b) = parallel(spring(40 kN/m), damper(1500 N*s/m), series(spring(12 kN/m), inerter(b), damper(800 N*s/m)))'
nj=2000
nr=200
ns=20
cat > "$tmp/j.isd" <<ISD
$strut
js = map((b) -> rms(quarter(strut = strut(b))).J1, 5 kg .. $((5 + nj - 1)) kg)
ISD
cat > "$tmp/resp.isd" <<ISD
$strut
car = quarter(strut = strut(50 kg))
x = map((i) -> len(response(car, 0.1 rad/s, 1000 rad/s, 2000, outputs = "zs")), 1 .. $nr)
ISD
cat > "$tmp/step.isd" <<ISD
$strut
car = quarter(strut = strut(50 kg))
x = map((i) -> len(simulate(car, step(10 cm), 10 m/s, 10 s, dt = 1 ms)), 1 .. $ns)
ISD
echo "$strut" > "$tmp/empty.isd"

# isd_wall FILE: the smallest wall time of $runs runs of isd on FILE [s]
# shellcheck source=bench/best_time.sh
. "$(dirname "$0")/best_time.sh"
isd_wall() { best_wall "$runs" "$isd" "$1"; }

t0=$(isd_wall "$tmp/empty.isd") || exit 1
per_call()
{
  t=$(isd_wall "$1") || return 1
  awk -v t="$t" -v t0="$t0" -v n="$2" 'BEGIN { printf "%.6g", (t - t0) / n }'
}
isd_j=$(per_call "$tmp/j.isd" "$nj") || exit 1
isd_resp=$(per_call "$tmp/resp.isd" "$nr") || exit 1
isd_step=$(per_call "$tmp/step.isd" "$ns") || exit 1
printf 'isd (language): J %.3g us, resp %.3g ms, step %.3g ms\n' \
  "$(awk -v t="$isd_j" 'BEGIN { print t * 1e6 }')" \
  "$(awk -v t="$isd_resp" 'BEGIN { print t * 1e3 }')" \
  "$(awk -v t="$isd_step" 'BEGIN { print t * 1e3 }')"

# ratios PEER J RESP STEP: one line of isd / peer ratios ("-" where the
# peer gave no figure)
ratios()
{
  awk -v p="$1" -v j="$2" -v r="$3" -v s="$4" -v ij="$isd_j" -v ir="$isd_resp" -v is="$isd_step" '
    function show(name, i, t) {
      if (t == "-" || t <= 0) return sprintf("  %s -", name)
      return sprintf("  %s %.3g (peer %.3g ms)", name, i / t, t * 1e3)
    }
    BEGIN { printf "%-16s isd/peer:%s%s%s\n", p, show("J", ij, j), show("resp", ir, r),
            show("step", is, s) }'
}

# The Python peers: one script, told which module to use.
cat > "$tmp/peer.py" <<'PY'
import sys, time
import numpy as np
which, runs = sys.argv[1], int(sys.argv[2])
ms, mu, kt, k, c, k1, c1 = 250.0, 35.0, 150e3, 40e3, 1500.0, 12e3, 800.0
M, P = ms + mu, ms * mu
pm, pa = np.polymul, np.polyadd  # descending coefficients

def polys(b):
    Kd = np.array([b * c1, k1 * b, k1 * c1])
    Kn = pa(pm([c, k], Kd), [k1 * b * c1, 0.0, 0.0])
    s2 = [1.0, 0.0, 0.0]
    delta = pa(pa(pm([P, 0, 0, 0, 0], Kd), pm(M * np.array(s2), Kn)),
               pa(pm(ms * kt * np.array(s2), Kd), kt * Kn))
    zs = kt * Kn                                        # per road displacement
    acc = pm([kt, 0.0], Kn)                             # per road velocity
    tyre = -kt * pm([1.0, 0.0], pa(pm([P, 0, 0], Kd), M * Kn))
    defl = -ms * kt * pm([1.0, 0.0], Kd)
    return delta, zs, (acc, tyre, defl)

def best(f):
    t = float("inf")
    for _ in range(runs):
        s = time.perf_counter(); f(); t = min(t, time.perf_counter() - s)
    return t

g = 2 * np.pi * np.sqrt(25.0 * 5e-7)
w = np.logspace(-1, 3, 2000)
tt = np.arange(0, 10.0005, 1e-3)
out = {"J": "-", "resp": "-", "step": "-"}
if which == "scipy":
    import scipy.linalg as sl, scipy.signal as ss
    bs = 5.0 + np.arange(2000.0)
    def j_all():
        for b in bs:
            den, _, nums = polys(b)
            n = len(den) - 1
            A = np.zeros((n, n)); A[:-1, 1:] = np.eye(n - 1); A[-1, :] = -den[:0:-1] / den[0]
            B = np.zeros((n, 1)); B[-1, 0] = 1.0
            X = sl.solve_continuous_lyapunov(A, -B @ B.T)
            for num in nums:
                C = np.zeros(n); C[:len(num)] = num[::-1] / den[0]
                g * np.sqrt(C @ X @ C)
    out["J"] = best(j_all) / len(bs)
    den, zs, _ = polys(50.0)
    def resp():
        _, h = ss.freqs(zs, den, worN=w)
        np.abs(h); np.unwrap(np.angle(h))
    out["resp"] = best(resp)
    sys_zs = ss.lti(zs, den)
    out["step"] = best(lambda: ss.lsim(sys_zs, 0.1 * np.ones_like(tt), tt))
elif which == "control":
    import control as ct
    den, zs, _ = polys(50.0)
    G = ct.tf(zs, den)
    def resp():
        r = ct.frequency_response(G, w)
        np.abs(r.fresp); np.unwrap(np.angle(r.fresp))
    out["resp"] = best(resp)
    out["step"] = best(lambda: ct.forced_response(G, tt, 0.1 * np.ones_like(tt)))
print(out["J"], out["resp"], out["step"])
PY

status=0
for peer in scipy control; do
  mods="numpy scipy"
  [ "$peer" = control ] && mods="numpy scipy control"
  if ! python3 -c "import $(echo "$mods" | sed 's/ /, /g')" 2>/dev/null; then
    echo "$peer: not installed (python3 cannot import $mods): skipped"
    continue
  fi
  figures=$(python3 "$tmp/peer.py" "$peer" "$runs") || { status=1; continue; }
  # three numbers: split them on purpose
  # shellcheck disable=SC2086
  set -- $figures
  ratios "$peer" "$1" "$2" "$3"
done

if ! command -v octave >/dev/null 2>&1; then
  echo "octave: not installed: skipped"
elif ! octave --no-gui --quiet --eval 'pkg load control' >/dev/null 2>&1; then
  echo "octave: its control package is not installed: skipped"
else
  cat > "$tmp/peer.m" <<OCT
pkg load control
runs = $runs;
ms = 250; mu = 35; kt = 150e3; k = 40e3; c = 1500; k1 = 12e3; c1 = 800; M = ms + mu; P = ms * mu;
function [delta, zs, nums] = polys(b, ms, mu, kt, k, c, k1, c1, M, P)
  Kd = [b * c1, k1 * b, k1 * c1];
  Kn = conv([c, k], Kd) + [0, k1 * b * c1, 0, 0];
  delta = [conv([P, 0, 0, 0, 0], Kd)] + [0, conv(M * [1, 0, 0], Kn)] ...
          + [0, 0, conv(ms * kt * [1, 0, 0], Kd)] + [0, 0, 0, kt * Kn];
  zs = kt * Kn;
  nums = {conv([kt, 0], Kn), -kt * conv([1, 0], conv([P, 0, 0], Kd) + [0, M * Kn]), -ms * kt * conv([1, 0], Kd)};
end
g = 2 * pi * sqrt(25 * 5e-7); bs = 5 + (0:1999);
tj = inf;
for r = 1:runs
  t0 = tic;
  for b = bs
    [den, zs, nums] = polys(b, ms, mu, kt, k, c, k1, c1, M, P);
    n = numel(den) - 1;
    A = [zeros(n - 1, 1), eye(n - 1); -fliplr(den(2:end)) / den(1)];
    B = [zeros(n - 1, 1); 1];
    X = lyap(A, B * B');
    for m = 1:3
      num = nums{m}; C = zeros(1, n); C(1:numel(num)) = fliplr(num) / den(1);
      J = g * sqrt(C * X * C');
    end
  end
  tj = min(tj, toc(t0) / numel(bs));
end
[den, zs] = polys(50, ms, mu, kt, k, c, k1, c1, M, P);
w = logspace(-1, 3, 2000); tr = inf;
for r = 1:runs
  t0 = tic; h = polyval(zs, 1i * w) ./ polyval(den, 1i * w); abs(h); unwrap(angle(h)); tr = min(tr, toc(t0));
end
tt = 0:1e-3:10; G = tf(zs, den); tsim = inf;
for r = 1:runs
  t0 = tic; lsim(G, 0.1 * ones(size(tt)), tt); tsim = min(tsim, toc(t0));
end
printf("%g %g %g\n", tj, tr, tsim);
OCT
  figures=$(octave --no-gui --quiet "$tmp/peer.m" 2>/dev/null | tail -n 1)
  # shellcheck disable=SC2086
  set -- $figures
  if [ $# -eq 3 ]; then
    ratios octave "$1" "$2" "$3"
  else
    echo "octave: the workload failed"
    status=1
  fi
fi
exit "$status"
