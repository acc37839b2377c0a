//! Quintic Hermite interpolation inside one step: the dense output of the fixed-step methods and
//! [`Trajectory::at`](super::Trajectory::at) between output samples.
//!
//! x(t0 + theta h) is the quintic matching x, x' = v and x'' = a at both ends of the step; its
//! error is O(h⁶) in x and O(h⁵) in v (Hermite interpolation error formula, e.g. Burden &
//! Faires, Numerical Analysis, 3.4).

use crate::solve::Sample;

/// (x, v, a) at `y0.t + theta h` from the quintic Hermite interpolant of (x, v, a) at `y0` and
/// `y1` (the interpolant and its first two derivatives).
#[inline]
pub(crate) fn quintic(y0: &Sample, y1: &Sample, h: f64, theta: f64) -> (f64, f64, f64) {
    let s = theta;
    let s2 = s * s;
    let s3 = s2 * s;
    let s4 = s3 * s;
    let s5 = s4 * s;
    // Basis on [0, 1]: value, first and second derivative at 0 and at 1.
    let h00 = 1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5;
    let h10 = s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5;
    let h20 = 0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5);
    let h21 = 0.5 * (s3 - 2.0 * s4 + s5);
    let h11 = -4.0 * s3 + 7.0 * s4 - 3.0 * s5;
    let h01 = 10.0 * s3 - 15.0 * s4 + 6.0 * s5;
    // Their derivatives with respect to s.
    let d00 = -30.0 * s2 + 60.0 * s3 - 30.0 * s4;
    let d10 = 1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4;
    let d20 = 0.5 * (2.0 * s - 9.0 * s2 + 12.0 * s3 - 5.0 * s4);
    let d21 = 0.5 * (3.0 * s2 - 8.0 * s3 + 5.0 * s4);
    let d11 = -12.0 * s2 + 28.0 * s3 - 15.0 * s4;
    let d01 = 30.0 * s2 - 60.0 * s3 + 30.0 * s4;
    // Second derivatives.
    let e00 = -60.0 * s + 180.0 * s2 - 120.0 * s3;
    let e10 = -36.0 * s + 96.0 * s2 - 60.0 * s3;
    let e20 = 0.5 * (2.0 - 18.0 * s + 36.0 * s2 - 20.0 * s3);
    let e21 = 0.5 * (6.0 * s - 24.0 * s2 + 20.0 * s3);
    let e11 = -24.0 * s + 84.0 * s2 - 60.0 * s3;

    let (p0, q0, r0) = (y0.x, h * y0.v, h * h * y0.a);
    let (p1, q1, r1) = (y1.x, h * y1.v, h * h * y1.a);
    let x = h00 * p0 + h10 * q0 + h20 * r0 + h21 * r1 + h11 * q1 + h01 * p1;
    let dx = d00 * p0 + d10 * q0 + d20 * r0 + d21 * r1 + d11 * q1 + d01 * p1;
    let ddx = e00 * (p0 - p1) + e10 * q0 + e20 * r0 + e21 * r1 + e11 * q1;
    (x, dx / h, ddx / (h * h))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The interpolant reproduces every quintic polynomial exactly.
    #[test]
    fn reproduces_quintics() {
        let c = [0.3, -1.2, 0.7, 2.0, -0.4, 0.9];
        let p = |t: f64| c.iter().rev().fold(0.0, |acc, &ci| acc * t + ci);
        let dp = |t: f64| (1..6).rev().fold(0.0, |acc, i| acc * t + i as f64 * c[i]);
        let ddp = |t: f64| {
            (2..6)
                .rev()
                .fold(0.0, |acc, i| acc * t + (i * (i - 1)) as f64 * c[i])
        };
        let (t0, h) = (0.4, 0.7);
        let at = |t: f64| Sample {
            t,
            x: p(t),
            v: dp(t),
            a: ddp(t),
        };
        let (y0, y1) = (at(t0), at(t0 + h));
        for theta in [0.0, 0.1, 0.37, 0.5, 0.93, 1.0] {
            let t = t0 + theta * h;
            let (x, v, a) = quintic(&y0, &y1, h, theta);
            assert!((x - p(t)).abs() < 1e-13, "x at theta {theta}");
            assert!((v - dp(t)).abs() < 1e-12, "v at theta {theta}");
            assert!((a - ddp(t)).abs() < 1e-11, "a at theta {theta}");
        }
    }
}
