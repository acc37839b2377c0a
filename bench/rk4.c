/* Plain C baseline for examples/rk4_steps.rs: N classical RK4 steps of the paper's Duffing case
 * x'' + c x' + wn^2 x + eps x^3 = 0 (wn = 1, eps = 0.5, c = 0), x0 = 1, v0 = 0, dt = 1e-3.
 * Build: gcc -O2 -o rk4 rk4.c -lm.  Run: ./rk4 [N]  (default 1e8).
 * Prints steps_per_second and final_x in the same format as the Rust example. */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static const double WN2 = 1.0, EPS = 0.5, DAMP = 0.0;

static inline double accel(double x, double v) { return -DAMP * v - x * (WN2 + EPS * x * x); }

int main(int argc, char **argv) {
    long long n = argc > 1 ? (long long)atof(argv[1]) : 100000000LL;
    const double h = 1e-3, hh = 0.5 * h, h6 = h / 6.0;
    double x = 1.0, v = 0.0;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long long i = 0; i < n; ++i) {
        double a1 = accel(x, v);
        double x2 = x + hh * v, v2 = v + hh * a1;
        double a2 = accel(x2, v2);
        double x3 = x + hh * v2, v3 = v + hh * a2;
        double a3 = accel(x3, v3);
        double x4 = x + h * v3, v4 = v + h * a3;
        double a4 = accel(x4, v4);
        x += h6 * (v + 2.0 * (v2 + v3) + v4);
        v += h6 * (a1 + 2.0 * (a2 + a3) + a4);
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double s = (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
    printf("steps %lld\n", n);
    printf("seconds %.3f\n", s);
    printf("steps_per_second %.6e\n", (double)n / s);
    printf("final_t %.6f\n", (double)n * h);
    printf("final_x %.15e\n", x);
    return 0;
}
