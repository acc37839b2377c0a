//! 3×3 linear algebra: real and complex solves (Gaussian elimination with partial pivoting),
//! Cholesky, and the cyclic Jacobi eigen solver for symmetric matrices.

use crate::sea::Complex64;

/// A 3×3 real matrix, row major.
pub type Mat3 = [[f64; 3]; 3];

/// a + b.
pub fn add(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut c = *a;
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] += b[i][j];
        }
    }
    c
}

/// Solves A x = b for complex A, b; None when singular.
pub fn solve_complex(a: [[Complex64; 3]; 3], b: [Complex64; 3]) -> Option<[Complex64; 3]> {
    let mut m = a;
    let mut r = b;
    for col in 0..3 {
        // the largest |m| by |m|² (no hypot: the RAO grids solve 20000 of these); entries of
        // the planar model's matrices are far inside the range where |m|² neither under- nor
        // overflows
        let p = (col..3).max_by(|&i, &j| m[i][col].norm_sqr().total_cmp(&m[j][col].norm_sqr()))?;
        if m[p][col].re == 0.0 && m[p][col].im == 0.0 {
            return None;
        }
        m.swap(col, p);
        r.swap(col, p);
        for row in col + 1..3 {
            let f = m[row][col] / m[col][col];
            for k in col..3 {
                let v = m[col][k];
                m[row][k] -= f * v;
            }
            let v = r[col];
            r[row] -= f * v;
        }
    }
    let mut x = [Complex64::new(0.0, 0.0); 3];
    for i in (0..3).rev() {
        let mut s = r[i];
        for k in i + 1..3 {
            s -= m[i][k] * x[k];
        }
        x[i] = s / m[i][i];
    }
    if x.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
        Some(x)
    } else {
        None
    }
}

/// Solves A x = b for real A (the elimination of [`solve_complex`] in real arithmetic: it runs
/// at every stage of the time-domain integration); None when singular.
pub fn solve_real(a: &Mat3, b: [f64; 3]) -> Option<[f64; 3]> {
    let mut m = *a;
    let mut r = b;
    for col in 0..3 {
        let p = (col..3).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[p][col] == 0.0 {
            return None;
        }
        m.swap(col, p);
        r.swap(col, p);
        let inv = 1.0 / m[col][col];
        for row in col + 1..3 {
            let f = m[row][col] * inv;
            for k in col..3 {
                let v = m[col][k];
                m[row][k] -= f * v;
            }
            let v = r[col];
            r[row] -= f * v;
        }
    }
    let mut x = [0.0; 3];
    for i in (0..3).rev() {
        let mut s = r[i];
        for k in i + 1..3 {
            s -= m[i][k] * x[k];
        }
        x[i] = s / m[i][i];
    }
    if x.iter().all(|v| v.is_finite()) {
        Some(x)
    } else {
        None
    }
}

/// Solves A x = b by the adjugate, x = adj(A) b / det A: no pivoting and no branches, for the
/// well-conditioned symmetric positive definite mass matrix M(θ) + A of the time-domain
/// integration (its condition number in SI units is below 1e4, so the error is below 1e-12
/// relative: the test checks it against [`solve_real`]); None when det A is 0 or a result is not
/// finite.
#[inline]
pub fn solve_adjugate(a: &Mat3, b: [f64; 3]) -> Option<[f64; 3]> {
    let c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    let c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    let c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    let det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    if det == 0.0 {
        return None;
    }
    let c10 = a[0][2] * a[2][1] - a[0][1] * a[2][2];
    let c11 = a[0][0] * a[2][2] - a[0][2] * a[2][0];
    let c12 = a[0][1] * a[2][0] - a[0][0] * a[2][1];
    let c20 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    let c21 = a[0][2] * a[1][0] - a[0][0] * a[1][2];
    let c22 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    let inv = 1.0 / det;
    // x_i = Σ_j adj(A)_ij b_j, adj(A)_ij = C_ji
    let x = [
        (c00 * b[0] + c10 * b[1] + c20 * b[2]) * inv,
        (c01 * b[0] + c11 * b[1] + c21 * b[2]) * inv,
        (c02 * b[0] + c12 * b[1] + c22 * b[2]) * inv,
    ];
    if x.iter().all(|v| v.is_finite()) {
        Some(x)
    } else {
        None
    }
}

/// Lower-triangular Cholesky factor L (A = L Lᵀ) of a symmetric positive definite A.
pub fn cholesky(a: &Mat3) -> Option<Mat3> {
    let mut l = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..=i {
            let mut s = a[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            if i == j {
                if !(s > 0.0) {
                    return None;
                }
                l[i][i] = s.sqrt();
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    Some(l)
}

/// Eigenvalues and eigenvectors (columns of the returned matrix) of a symmetric 3×3 matrix by
/// cyclic Jacobi rotations, iterated until the off-diagonal part is below 1e-15 of the norm.
///
/// Jacobi is used rather than the closed-form trigonometric solution of the cubic because it
/// keeps the small eigenvalues to relative accuracy when they differ by orders of magnitude
/// (a TLP's surge and heave stiffnesses differ by about 400), where the closed form loses
/// digits to cancellation.
pub fn jacobi_eigen(a: &Mat3) -> ([f64; 3], Mat3) {
    let mut m = *a;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let norm: f64 = m.iter().flatten().map(|x| x * x).sum::<f64>().sqrt();
    for _ in 0..100 {
        let off = (m[0][1].powi(2) + m[0][2].powi(2) + m[1][2].powi(2)).sqrt();
        if off <= 1e-15 * norm {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if m[p][q] == 0.0 {
                continue;
            }
            let theta = (m[q][q] - m[p][p]) / (2.0 * m[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // m ← Gᵀ m G with G the rotation in the (p, q) plane
            for k in 0..3 {
                let mkp = m[k][p];
                let mkq = m[k][q];
                m[k][p] = c * mkp - s * mkq;
                m[k][q] = s * mkp + c * mkq;
            }
            for k in 0..3 {
                let mpk = m[p][k];
                let mqk = m[q][k];
                m[p][k] = c * mpk - s * mqk;
                m[q][k] = s * mpk + c * mqk;
            }
            for row in v.iter_mut() {
                let vp = row[p];
                let vq = row[q];
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    ([m[0][0], m[1][1], m[2][2]], v)
}

#[cfg(test)]
mod solve_tests {
    use super::*;

    fn residual(a: &Mat3, x: [f64; 3], b: [f64; 3]) -> f64 {
        (0..3)
            .map(|i| (a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2] - b[i]).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn real_solve_pivots_and_agrees_with_the_complex_one() {
        // a zero leading pivot (no solve without a row swap), a tiny one (elimination without
        // pivoting loses every digit: 1e-20 against 1), and a mass-matrix-like SPD matrix
        let cases: [(Mat3, [f64; 3]); 3] = [
            (
                [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]],
                [1.0, 2.0, 3.0],
            ),
            (
                [[1e-20, 1.0, 0.0], [1.0, 1.0, 1.0], [0.0, 1.0, 2.0]],
                [1.0, 2.0, 3.0],
            ),
            (
                [
                    [2.2e7, 0.0, -6.1e8],
                    [0.0, 1.4e7, 0.0],
                    [-6.1e8, 0.0, 3.3e10],
                ],
                [1e6, -2e5, 4e7],
            ),
        ];
        for (a, b) in cases {
            let x = solve_real(&a, b).unwrap();
            let scale = a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()))
                * x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(residual(&a, x, b) <= 1e-14 * scale, "{a:?}: {x:?}");
            let c = |v: f64| Complex64::new(v, 0.0);
            let xc = solve_complex(a.map(|r| r.map(c)), b.map(c)).unwrap();
            for i in 0..3 {
                assert!((x[i] - xc[i].re).abs() <= 1e-13 * x[i].abs().max(1e-300));
            }
        }
        // the tiny pivot's exact solution: x = (1, 1, 1) for b = A (1, 1, 1)
        let a = [[1e-20, 1.0, 0.0], [1.0, 1.0, 1.0], [0.0, 1.0, 2.0]];
        let x = solve_real(&a, [1.0 + 1e-20, 3.0, 3.0]).unwrap();
        for v in x {
            assert!((v - 1.0).abs() < 1e-15, "{x:?}");
        }
        assert!(solve_real(
            &[[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]],
            [1.0; 3]
        )
        .is_none());
    }

    #[test]
    fn adjugate_solve_matches_elimination_on_mass_matrices() {
        // the MIT/NREL planar body: m = 9.3e6 kg (+ added 1.2e7 in surge and heave), CG at
        // -32.8 m, pitch inertia about the origin 1.8e10 kg m² (+ strips), tilted by ±0.05 rad
        for th in [-0.05f64, 0.0, 0.02, 0.05] {
            let (m, ax, a33) = (9.297e6, 1.25e7, 2.0e6);
            let (rx, rz) = (-32.78 * th.sin(), -32.78 * th.cos());
            let a: Mat3 = [
                [m + ax, 0.0, m * rz - 3.0e8],
                [0.0, m + a33, -m * rx],
                [m * rz - 3.0e8, -m * rx, 1.8e10 + 1.1e10],
            ];
            for b in [[1e6, 2e5, -3e7], [0.0, -1e5, 4e8], [3e5, 0.0, 0.0]] {
                let x = solve_adjugate(&a, b).unwrap();
                let y = solve_real(&a, b).unwrap();
                let scale = y.iter().fold(0.0f64, |s, v| s.max(v.abs()));
                for i in 0..3 {
                    assert!((x[i] - y[i]).abs() <= 1e-13 * scale, "{x:?} vs {y:?}");
                }
                assert!(residual(&a, x, b) <= 1e-15 * 3.0e10 * scale);
            }
        }
        assert!(solve_adjugate(
            &[[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]],
            [1.0; 3]
        )
        .is_none());
    }
}
