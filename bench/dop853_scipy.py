"""scipy baseline for examples/dop853_accuracy.rs (run by bench/compare-scipy.sh).

The paper's free Duffing case x'' + x + 0.5 x^3 = 0, x(0) = 1 m, v(0) = 0, t in [0, 1000] s,
solve_ivp(method="DOP853", rtol=1e-10, atol=1e-12) with dense output sampled on a 0.01 s grid.
Reference: x = A cn(w t | m), w^2 = wn^2 + eps A^2, m = eps A^2 / (2 w^2), scipy.special.ellipj.
Prints the same keys as the Rust example.
"""
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.special import ellipj

WN, EPS, AMP = 1.0, 0.5, 1.0
T_END, OUTPUT_DT = 1000.0, 0.01


def rhs(t, y):
    x, v = y
    return [v, -x * (WN * WN + EPS * x * x)]


def solve():
    t_grid = np.arange(int(round(T_END / OUTPUT_DT)) + 1) * OUTPUT_DT
    sol = solve_ivp(rhs, (0.0, T_END), [AMP, 0.0], method="DOP853", rtol=1e-10, atol=1e-12,
                    t_eval=t_grid)
    return sol, t_grid


def main():
    start = time.perf_counter()
    solves = 0
    while True:
        sol, t_grid = solve()
        solves += 1
        if time.perf_counter() - start >= 1.0:
            break
    per_solve = (time.perf_counter() - start) / solves
    w = np.sqrt(WN * WN + EPS * AMP * AMP)
    m = EPS * AMP * AMP / (2.0 * w * w)
    _, cn, _, _ = ellipj(w * t_grid, m)
    max_err = np.max(np.abs(sol.y[0] - AMP * cn))
    print(f"samples {t_grid.size}")
    print(f"rhs_evaluations {sol.nfev}")
    print(f"seconds_per_solve {per_solve:.6e}")
    print(f"max_error_x {max_err:.6e}")


if __name__ == "__main__":
    main()
