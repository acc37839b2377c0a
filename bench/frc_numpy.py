"""numpy/scipy baseline for examples/frc_timing.rs (run by bench/compare-response-numpy.sh).

The same algorithm as tlp_surge::response, written with numpy: NLvib's Duffing example
(x'' + 0.05 x' + x + 0.1 x^3 = 0.18 cos(W t), W in [0.5, 1.6] rad/s), odd harmonics 1..13,
AFT with N = 64 (numpy.fft.irfft / rfft), the analytic Jacobian from the Fourier coefficients of
the tangent stiffness (product-to-sum, vectorised with index arrays), pseudo-arclength
continuation in scaled variables with the same step control (initial 0.02, max 0.05, halving on
failure or a tangent turn above 0.2 rad, growth 1.5 after <= 3 Newton iterations, exact end at
W1), Moore-Spence folds, the peak of amp1 and of max|x| by Illinois root finding of the slope
along the arclength, Hill's method at every point as stability::HillMethod::Newton (all
harmonics, split into the odd and the even block; Hill's determinant by numpy.linalg.slogdet
predicts the multipliers, Newton's method on the quadratic eigenproblem with
scipy.linalg.lu_factor / lu_solve corrects the dominant exponent, numpy.linalg.eigvals as the
fallback), the reported numbers of every point (amp1, max|x|, x(0), v(0)), of the folds and the
peaks, and the jump targets. Then the sweep kernel with scipy's solve_ivp (DOP853, rtol 1e-10,
atol 1e-13), one call per period until steady to 1e-9 m. Prints the same keys as the Rust
example (frc_seconds: mean wall time of 3 analyses; frc_cpu_seconds: their mean CPU time).
With --frc-once: one analysis and nothing printed (the whole-process comparison).
"""
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import lu_factor, lu_solve

WN, EPS, C, F = 1.0, 0.1, 0.05, 0.18
W0, W1 = 0.5, 1.6
H = 13
KS = np.arange(1, H + 1, 2)  # odd harmonics
NS = 64
XS = F / (C * WN)  # amplitude scale, as amplitude_scale() (clamped to [f/wn^2, 100 f/wn^2])
XS = min(max(XS, F / WN**2), 100 * F / WN**2)
WS = WN


def g(x):
    return x * (WN * WN + EPS * x * x)


def gp(x):
    return WN * WN + 3.0 * EPS * x * x


def gpp(x):
    return 6.0 * EPS * x


class Hb:
    """Residual and Jacobian in the basis `ks` (0 = the mean)."""

    def __init__(self, ks):
        self.ks = np.asarray(ks)
        self.has0 = self.ks[0] == 0
        self.kh = self.ks[self.ks > 0]
        self.n = len(self.kh) * 2 + (1 if self.has0 else 0)
        k = self.kh[:, None]
        m = self.kh[None, :]
        self.kmm = np.abs(k - m)
        self.kpm = k + m
        self.sgn = np.sign(k - m)

    def synth(self, x):
        spec = np.zeros(NS // 2 + 1, dtype=complex)
        o = 0
        if self.has0:
            spec[0] = x[0] * NS
            o = 1
        a, b = x[o::2], x[o + 1::2]
        spec[self.kh] = 0.5 * NS * (a - 1j * b)
        return np.fft.irfft(spec, NS)

    def weighted(self, q):
        z = np.fft.rfft(q) / NS
        cc, ss = z.real, -z.imag
        nh = len(self.kh)
        j = np.empty((2 * nh, 2 * nh))
        ckm, ckp = cc[self.kmm], cc[self.kpm]
        skm, skp = self.sgn * ss[self.kmm], ss[self.kpm]
        j[0::2, 0::2] = ckm + ckp
        j[0::2, 1::2] = skp - skm
        j[1::2, 0::2] = skp + skm
        j[1::2, 1::2] = ckm - ckp
        if not self.has0:
            return j
        full = np.empty((self.n, self.n))
        full[1:, 1:] = j
        full[0, 0] = cc[0]
        full[0, 1::2] = cc[self.kh]
        full[0, 2::2] = ss[self.kh]
        full[1::2, 0] = 2 * cc[self.kh]
        full[2::2, 0] = 2 * ss[self.kh]
        return full

    def linear(self, w):
        lin = np.zeros((self.n, self.n))
        o = 1 if self.has0 else 0
        for i, k in enumerate(self.kh):
            kw = k * w
            p = o + 2 * i
            lin[p, p] = lin[p + 1, p + 1] = -kw * kw
            lin[p, p + 1] = C * kw
            lin[p + 1, p] = -C * kw
        return lin

    def eval(self, x, w, jac=True):
        t = self.synth(x)
        z = np.fft.rfft(g(t)) / NS
        o = 1 if self.has0 else 0
        a, b = x[o::2], x[o + 1::2]
        kw = self.kh * w
        r = np.empty(self.n)
        if self.has0:
            r[0] = z[0].real
        r[o::2] = -kw * kw * a + C * kw * b + 2 * z.real[self.kh]
        r[o + 1::2] = -kw * kw * b - C * kw * a - 2 * z.imag[self.kh]
        r[o] -= F
        if not jac:
            return r
        jw = np.empty(self.n)
        if self.has0:
            jw[0] = 0.0
        jw[o::2] = -2 * self.kh**2 * w * a + C * self.kh * b
        jw[o + 1::2] = -2 * self.kh**2 * w * b - C * self.kh * a
        jx = self.weighted(gp(t)) + self.linear(w)
        return r, jx, jw, t


HB = Hb(KS)
HB_ALL = Hb(np.arange(0, H + 1))
N = HB.n
RS = 1.0 / (WS * WS * XS)


def tangent(x, w, prev):
    _, jx, jw, _ = HB.eval(x, w)
    a = np.zeros((N + 1, N + 1))
    a[:N, :N] = jx * XS * RS
    a[:N, N] = jw * WS * RS
    a[N] = prev if prev is not None else np.eye(N + 1)[N]
    rhs = np.zeros(N + 1)
    rhs[N] = 1.0
    t = np.linalg.solve(a, rhs)
    return t / np.linalg.norm(t)


def correct(y, t, y0, s, tol=1e-12, maxit=10):
    y = y.copy()
    for it in range(1, maxit + 1):
        x, w = y[:N] * XS, y[N] * WS
        if w <= 0:
            return None, 0
        r, jx, jw, _ = HB.eval(x, w)
        a = np.empty((N + 1, N + 1))
        a[:N, :N] = jx * XS * RS
        a[:N, N] = jw * WS * RS
        a[N] = t
        rhs = np.empty(N + 1)
        rhs[:N] = -r * RS
        rhs[N] = s - t @ (y - y0)
        d = np.linalg.solve(a, rhs)
        step = np.max(np.abs(d))
        if not np.isfinite(step) or step > 1e3:
            return None, 0
        y += d
        if step < tol:
            return y, it
    return None, 0


def solve_fixed(x, w, tol=1e-12, maxit=40):
    x = x.copy()
    for _ in range(maxit):
        r, jx, _, _ = HB.eval(x, w)
        d = np.linalg.solve(jx, -r)
        f0 = np.max(np.abs(r))
        lam = 1.0
        while True:
            xt = x + lam * d
            if np.max(np.abs(HB.eval(xt, w, jac=False))) <= f0 or lam < 1 / 64 or f0 < 1e-14:
                break
            lam *= 0.5
        x = xt
        if np.max(np.abs(d)) * lam / XS < tol:
            return x
    raise RuntimeError("no convergence")


def linear_guess(w):
    k, c = WN * WN - w * w, C * w
    d = k * k + c * c
    x = np.zeros(N)
    x[0], x[1] = F * k / d, F * c / d
    return x


def continuation():
    x0 = solve_fixed(linear_guess(W0), W0)
    pts = [(x0, W0, tangent(x0, W0, None))]
    ds = 0.02
    while True:
        x, w, t = pts[-1]
        y0 = np.append(x / XS, w / WS)
        y, it = correct(y0 + ds * t, t, y0 + ds * t, 0.0)
        ok = False
        if y is not None:
            xn, wn = y[:N] * XS, y[N] * WS
            tn = tangent(xn, wn, t)
            if np.arccos(np.clip(tn @ t, -1, 1)) <= 0.2:
                ok = True
        if not ok:
            ds *= 0.5
            if ds < 1e-8:
                raise RuntimeError("stalled")
            continue
        if wn >= W1:
            s = (W1 - w) / (wn - w)
            xe = solve_fixed(x + s * (xn - x), W1)
            pts.append((xe, W1, tangent(xe, W1, tn)))
            return pts
        pts.append((xn, wn, tn))
        if it <= 3:
            ds = min(ds * 1.5, 0.05)


def moore_spence(x, w, t):
    phi = t[:N].copy()
    l = phi / (phi @ phi)
    for _ in range(40):
        r, jx, jw, tt = HB.eval(x, w)
        yphi = HB.synth(phi)
        hphi = HB.weighted(gpp(tt) * yphi)
        hw = np.zeros(N)
        a_, b_ = phi[0::2], phi[1::2]
        hw[0::2] = -2 * KS**2 * w * a_ + C * KS * b_
        hw[1::2] = -2 * KS**2 * w * b_ - C * KS * a_
        big = np.zeros((2 * N + 1, 2 * N + 1))
        big[:N, :N] = jx
        big[:N, N] = jw
        big[N:2 * N, :N] = hphi
        big[N:2 * N, N] = hw
        big[N:2 * N, N + 1:] = jx
        big[2 * N, N + 1:] = l
        rhs = np.concatenate([-r, -jx @ phi, [1 - l @ phi]])
        d = np.linalg.solve(big, rhs)
        x, w, phi = x + d[:N], w + d[N], phi + d[N + 1:]
        if max(np.max(np.abs(d[:N])) / XS, abs(d[N]) / w) < 1e-14:
            return x, w
    raise RuntimeError("Moore-Spence")


def series(x, th):
    kth = np.outer(th, KS)
    c, s = np.cos(kth), np.sin(kth)
    a, b = x[0::2], x[1::2]
    k2 = KS * KS
    return c @ a + s @ b, -s @ (KS * a) + c @ (KS * b), -(c @ (k2 * a) + s @ (k2 * b))


def max_abs(x):
    # odd harmonics: x(theta + pi) = -x(theta), the first half of the 16 (H + 1) phases suffices
    m = 16 * (H + 1)
    th = 2 * np.pi * np.arange(m // 2) / m
    v, _, _ = series(x, th)
    j = np.argmax(np.abs(v))
    best, tb = abs(v[j]), th[j]
    h = 2 * np.pi / m
    for _ in range(20):
        _, d1, d2 = series(x, np.array([tb]))
        step = np.clip(d1[0] / d2[0], -h, h)
        tb -= step
        if abs(step) < 1e-15:
            break
    v, _, _ = series(x, np.array([tb]))
    return (abs(v[0]), tb) if abs(v[0]) >= best else (best, th[j])


def value_slope(x, t, which):
    if which == 0:
        a = np.hypot(x[0], x[1])
        return a, (x[0] * t[0] + x[1] * t[1]) / a
    m, th = max_abs(x)
    v, _, _ = series(x, np.array([th]))
    vt, _, _ = series(t[:N], np.array([th]))
    return m, np.sign(v[0]) * vt[0]


def peak(pts, which):
    vals = [value_slope(x, t, which) for x, _, t in pts]
    i = int(np.argmax([v[0] for v in vals]))
    j = i if vals[i][1] >= 0 else i - 1
    (x0, w0, t0), (x1, w1, _) = pts[j], pts[j + 1]
    y0, y1 = np.append(x0 / XS, w0 / WS), np.append(x1 / XS, w1 / WS)
    length = t0 @ (y1 - y0)
    a, ga, b, gb = 0.0, vals[j][1], length, vals[j + 1][1]
    side, best = 0, (w0, x0)
    for _ in range(200):
        s = (a * gb - b * ga) / (gb - ga) if gb != ga else 0.5 * (a + b)
        if not (min(a, b) < s < max(a, b)):
            s = 0.5 * (a + b)
        y, _ = correct(y0 + s / length * (y1 - y0), t0, y0, s, 1e-13, 20)
        x, w = y[:N] * XS, y[N] * WS
        tn = tangent(x, w, t0)
        _, gs = value_slope(x, tn, which)
        best = (w, x)
        if gs == 0 or abs(b - a) < 1e-14 * abs(length):
            break
        if (gs > 0) == (ga > 0):
            a, ga = s, gs
            if side == -1:
                gb *= 0.5
            side = -1
        else:
            b, gb = s, gs
            if side == 1:
                ga *= 0.5
            side = 1
    return best


# The blocks of the Hill matrix in the full basis [a0, a1, b1, a2, b2, ..] (harmonic k > 0 at
# 2k - 1, 2k): odd harmonics, and the mean with the even harmonics. POS: positions of a_k in the
# block, KP: their k (for the derivative D).
def _block(ks):
    idx = [0] if ks[0] == 0 else []
    idx += [i for k in ks if k > 0 for i in (2 * k - 1, 2 * k)]
    off = 1 if ks[0] == 0 else 0
    kp = np.array([k for k in ks if k > 0])
    return np.array(idx), off + 2 * np.arange(len(kp)), kp


BLOCKS = [_block(list(range(1, H + 1, 2))), _block(list(range(0, H + 1, 2)))]
KALL = np.arange(1, H + 1)
REACH = 0.05  # Newton may move the predicted exponent by at most REACH * W


def averaged_factor(q0, c, period):
    """(1 - mu1)(1 - mu2) of y'' + c y' + q0 y = 0 over one period, without cancellation."""
    disc = q0 - 0.25 * c * c
    a = 0.5 * c * period
    if disc > 0:
        s = np.sin(0.5 * np.sqrt(disc) * period)
        return np.expm1(-a) ** 2 + 4 * np.exp(-a) * s * s
    k = np.sqrt(-disc) * period
    return np.expm1(k - a) * np.expm1(-k - a)


def quadratic_roots(tr, det):
    half = 0.5 * tr
    disc = half * half - det
    if disc >= 0:
        r = np.sqrt(disc)
        l1 = half + r if half >= 0 else half - r
        return [complex(l1), complex(det / l1 if l1 != 0 else half - r)]
    r = np.sqrt(-disc)
    return [complex(half, r), complex(half, -r)]


def hill_eigenvalues(jx, w):
    """All eigenvalues of the companion form of each block; the two with the smallest |Im|."""
    ev = []
    for idx, pos, kp in BLOCKS:
        m = len(idx)
        a = np.zeros((2 * m, 2 * m))
        a[:m, m:] = np.eye(m)
        a[m:, :m] = -jx[np.ix_(idx, idx)]
        a[m:, m:] = -C * np.eye(m)
        a[m + pos, m + pos + 1] -= 2 * kp * w
        a[m + pos + 1, m + pos] += 2 * kp * w
        ev.extend(np.linalg.eigvals(a))
    ev = np.array(ev)
    ev = ev[np.lexsort((-ev.real, np.abs(ev.imag)))][:2]
    return np.exp(ev * 2 * np.pi / w)


def newton_start(jb, pos, kp, lam, w):
    """First Newton step on T(lam) p = 0, w.p = 1 from p = T(lam)^-1 (1, .., 1)."""
    m = len(jb)
    t = jb + (lam * lam + C * lam) * np.eye(m)
    t[pos, pos + 1] += 2 * lam * kp * w
    t[pos + 1, pos] -= 2 * lam * kp * w
    lu = lu_factor(t, check_finite=False)
    p = lu_solve(lu, np.ones(m, dtype=complex), check_finite=False)
    wv = p.conj() / np.vdot(p, p).real
    return newton_finish(lu, p, wv, pos, kp, lam, w)


def newton_finish(lu, p, wv, pos, kp, lam, w):
    u = (2 * lam + C) * p
    u[pos] += 2 * kp * w * p[pos + 1]
    u[pos + 1] -= 2 * kp * w * p[pos]
    u = lu_solve(lu, u, check_finite=False)
    s = wv @ u
    return -1 / s, u / s, wv


def newton_step(jb, pos, kp, lam, w, p, wv):
    m = len(jb)
    t = jb + (lam * lam + C * lam) * np.eye(m)
    t[pos, pos + 1] += 2 * lam * kp * w
    t[pos + 1, pos] -= 2 * lam * kp * w
    return newton_finish(lu_factor(t, check_finite=False), p, wv, pos, kp, lam, w)


def hill(x, w):
    """As stability::Hill with HillMethod::Newton: Hill's determinant predicts the multipliers,
    Newton's method on the quadratic eigenproblem corrects the dominant exponent, Liouville
    gives the other; the eigenvalues when the correction fails."""
    full = np.zeros(HB_ALL.n)
    full[1:][np.repeat(KS - 1, 2) * 2 + np.tile([0, 1], len(KS))] = x
    _, jx, _, t = HB_ALL.eval(full, w)
    q0 = np.mean(gp(t))
    period = 2 * np.pi / w
    kw = KALL * w
    d0 = np.concatenate(([q0], (q0 - kw * kw) ** 2 + (C * kw) ** 2))
    phi0 = averaged_factor(q0, C, period)
    sign = np.prod(np.sign(d0)) * np.sign(phi0)
    ln = np.log(abs(phi0)) - np.sum(np.log(np.abs(d0)))
    jbs = [jx[np.ix_(idx, idx)] for idx, _, _ in BLOCKS]
    for jb in jbs:
        s_, l_ = np.linalg.slogdet(jb)
        sign *= s_
        ln += l_
    det = np.exp(-C * period)
    pred = quadratic_roots(1 + det - (0.0 if sign == 0 else sign * np.exp(ln)), det)
    mu = None
    target = pred[0] if abs(pred[0]) >= abs(pred[1]) else pred[1]
    target = complex(target.real, abs(target.imag))
    lam0 = np.log(target) / period
    starts = [newton_start(jb, pos, kp, lam0, w) for jb, (_, pos, kp) in zip(jbs, BLOCKS)]
    b = int(np.argmin([abs(st[0]) for st in starts]))
    step, p, wv = starts[b]
    lam = lam0 + step
    _, pos, kp = BLOCKS[b]
    for _ in range(10):
        if not abs(lam - lam0) <= REACH * w:
            break
        d, p, wv = newton_step(jbs[b], pos, kp, lam, w, p, wv)
        lam += d
        if abs(d) <= 1e-13 * (abs(lam) + w):
            if abs(lam - lam0) <= REACH * w:
                mu1 = np.exp(lam * period)
                mu = np.array([mu1, det / mu1])
            break
    if mu is None:
        mu = hill_eigenvalues(jx, w)
    return mu, np.max(np.abs(mu)) <= 1 + 1e-9


def point_row(x, w, mu=None, stable=None):
    """The numbers the Rust driver reports for a point: amp1, max|x|, x(0), v(0), stability."""
    return {
        "omega": w,
        "amp1": np.hypot(x[0], x[1]),
        "max_abs_x": max_abs(x)[0],
        "x0": np.sum(x[0::2]),
        "v0": w * np.sum(KS * x[1::2]),
        "multipliers": mu,
        "stable": stable,
    }


def frc():
    pts = continuation()
    folds = []
    for i in range(len(pts) - 1):
        if pts[i][2][N] * pts[i + 1][2][N] < 0:
            p = pts[i] if abs(pts[i][2][N]) <= abs(pts[i + 1][2][N]) else pts[i + 1]
            folds.append((i, moore_spence(*p)))
    pk = peak(pts, 1)
    pk1 = peak(pts, 0)
    curve = [point_row(x, w, *hill(x, w)) for x, w, _ in pts]
    fold_rows = []
    for i, (xf, wf) in folds:
        row = point_row(xf, wf, *hill(xf, wf))
        jumps = []
        for j in range(len(pts) - 1):
            if i - 1 <= j <= i + 1:
                continue
            wa, wb = pts[j][1], pts[j + 1][1]
            if (wa - wf) * (wb - wf) > 0:
                continue
            s = (wf - wa) / (wb - wa)
            xj = solve_fixed(pts[j][0] + s * (pts[j + 1][0] - pts[j][0]), wf)
            _, st = hill(xj, wf)
            if st:
                jumps.append((np.hypot(xj[0], xj[1]), max_abs(xj)[0]))
        row["jumps"] = jumps
        fold_rows.append(row)
    peaks = [point_row(x, w) for w, x in (pk, pk1)]
    return pts, folds, peaks, curve, fold_rows


def sweep():
    s = np.array([0.0, 0.0])
    periods = 0
    for i in range(12):
        w = 1.0 + 0.25 * i / 11
        period = 2 * np.pi / w

        def rhs(t, y, w=w):
            return [y[1], F * np.cos(w * t) - C * y[1] - g(y[0])]

        for _ in range(20000):
            sol = solve_ivp(rhs, (0.0, period), s, method="DOP853", rtol=1e-10, atol=1e-13)
            e = sol.y[:, -1]
            periods += 1
            change = abs(e[0] - s[0]) + abs(e[1] - s[1]) / w
            s = e
            if change <= 1e-9:
                break
    return periods, s[0]


def main():
    if "--frc-once" in sys.argv[1:]:
        # the whole-process comparison: start-up, imports and one analysis, nothing printed
        frc()
        return
    reps = 3
    t0 = time.perf_counter()
    c0 = time.process_time()
    for _ in range(reps):
        pts, folds, peaks, curve, fold_rows = frc()
    per = (time.perf_counter() - t0) / reps
    cpu = (time.process_time() - c0) / reps
    print(f"frc_seconds {per:e}")
    print(f"frc_cpu_seconds {cpu:e}")
    print(f"frc_points {len(pts)}")
    for k, (_, (_, w)) in enumerate(folds):
        print(f"fold{k}_omega {w:.15f}")
    print(f"peak_omega {peaks[0]['omega']:.15f}")
    print(f"peak_max_abs_x {peaks[0]['max_abs_x']:.15f}")
    print(f"unstable_points {sum(1 for r in curve if not r['stable'])}")
    print(f"multiplier_sum {sum(np.max(np.abs(r['multipliers'])) for r in curve):.12f}")
    t0 = time.perf_counter()
    periods, last = sweep()
    print(f"sweep_seconds {time.perf_counter() - t0:e}")
    print(f"sweep_periods {periods}")
    print(f"sweep_last_x0 {last:.12f}")


if __name__ == "__main__":
    main()
