//! Small dense linear algebra for harmonic balance: row-major matrices, LU with partial
//! pivoting, and the eigenvalues of a general real matrix (balancing, reduction to Hessenberg
//! form by stabilised elementary similarity transforms, and the shifted QR algorithm with
//! Francis double shifts; Wilkinson & Reinsch, Handbook for Automatic Computation II, procedures
//! `balance`, `elmhes` and `hqr`).
//!
//! The matrices here are at most a few hundred rows (the Hill matrix of H = 40 harmonics has
//! 2 (2H + 1) = 162), so plain O(n³) loops are the right tool.

use realfft::num_complex::Complex64;

/// A dense row-major matrix of `rows` x `cols` entries.
#[derive(Debug, Clone, PartialEq)]
pub struct Mat {
    rows: usize,
    cols: usize,
    data: Vec<f64>,
}

impl Mat {
    /// A zero matrix.
    pub fn zeros(rows: usize, cols: usize) -> Self {
        Self {
            rows,
            cols,
            data: vec![0.0; rows * cols],
        }
    }
    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }
    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }
    /// Entry (i, j).
    #[inline]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.data[i * self.cols + j]
    }
    /// Sets entry (i, j).
    #[inline]
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        self.data[i * self.cols + j] = v;
    }
    /// Adds to entry (i, j).
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        self.data[i * self.cols + j] += v;
    }
    /// The entries, row by row.
    pub fn as_mut_slice(&mut self) -> &mut [f64] {
        &mut self.data
    }
    /// Sets every entry to zero, keeping the shape.
    pub fn fill_zero(&mut self) {
        self.data.iter_mut().for_each(|v| *v = 0.0);
    }
    /// Matrix-vector product y = A x.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        for (i, yi) in y.iter_mut().enumerate().take(self.rows) {
            let row = &self.data[i * self.cols..(i + 1) * self.cols];
            *yi = row.iter().zip(x).map(|(a, b)| a * b).sum();
        }
    }
}

/// Solves A x = b in place (b becomes x) by Gaussian elimination with partial pivoting; A is
/// overwritten by its factors. Returns false when A is singular to working precision (a zero
/// pivot), leaving b unspecified.
pub fn solve_in_place(a: &mut Mat, b: &mut [f64]) -> bool {
    let n = a.rows;
    debug_assert_eq!(a.cols, n);
    for k in 0..n {
        let mut p = k;
        let mut best = a.get(k, k).abs();
        for i in k + 1..n {
            let v = a.get(i, k).abs();
            if v > best {
                best = v;
                p = i;
            }
        }
        if best == 0.0 || !best.is_finite() {
            return false;
        }
        if p != k {
            for j in 0..n {
                a.data.swap(k * n + j, p * n + j);
            }
            b.swap(k, p);
        }
        let pivot = a.get(k, k);
        let bk = b[k];
        // rows below k -= m row k, as slices
        let (top, rest) = a.data.split_at_mut((k + 1) * n);
        let rk = &top[k * n + k + 1..k * n + n];
        for (row, bi) in rest.chunks_exact_mut(n).zip(&mut b[k + 1..]) {
            let m = row[k] / pivot;
            if m != 0.0 {
                for (u, v) in row[k + 1..].iter_mut().zip(rk) {
                    *u -= m * v;
                }
                *bi -= m * bk;
            }
        }
    }
    for k in (0..n).rev() {
        let row = &a.data[k * n + k + 1..k * n + n];
        let s = b[k] - row.iter().zip(&b[k + 1..]).map(|(u, v)| u * v).sum::<f64>();
        b[k] = s / a.get(k, k);
    }
    b.iter().all(|v| v.is_finite())
}

/// The determinant of a square matrix as (sign, ln|det|) by LU with partial pivoting; A is
/// overwritten by its factors. The sign is 0 (and the logarithm -inf) when a pivot is exactly
/// zero, and NaN when A has a non-finite entry. The logarithm keeps the determinants of large
/// Hill matrices (entries up to (H W)², H up to 99) from overflowing.
///
/// ```
/// use tlp_surge::response::linalg::{log_det, Mat};
/// let mut a = Mat::zeros(2, 2);
/// a.set(0, 1, 2.0); // [[0, 2], [3, 1]]: det = -6
/// a.set(1, 0, 3.0);
/// a.set(1, 1, 1.0);
/// let (sign, ln) = log_det(&mut a);
/// assert_eq!(sign, -1.0);
/// assert!((ln - 6f64.ln()).abs() < 1e-15);
/// ```
pub fn log_det(a: &mut Mat) -> (f64, f64) {
    let n = a.rows;
    debug_assert_eq!(a.cols, n);
    let mut sign = 1.0;
    let mut ln = 0.0;
    for k in 0..n {
        let mut p = k;
        let mut best = a.data[k * n + k].abs();
        for i in k + 1..n {
            let v = a.data[i * n + k].abs();
            if v > best {
                best = v;
                p = i;
            }
        }
        if !best.is_finite() {
            return (f64::NAN, f64::NAN);
        }
        if best == 0.0 {
            return (0.0, f64::NEG_INFINITY);
        }
        if p != k {
            for j in k..n {
                a.data.swap(k * n + j, p * n + j);
            }
            sign = -sign;
        }
        let pivot = a.data[k * n + k];
        if pivot < 0.0 {
            sign = -sign;
        }
        ln += best.ln();
        let (top, rest) = a.data.split_at_mut((k + 1) * n);
        let rk = &top[k * n + k + 1..k * n + n];
        for row in rest.chunks_exact_mut(n) {
            let m = row[k] / pivot;
            if m != 0.0 {
                for (u, v) in row[k + 1..].iter_mut().zip(rk) {
                    *u -= m * v;
                }
            }
        }
    }
    (sign, ln)
}

/// LU factors with partial pivoting of a complex square matrix (row-major), for repeated
/// solves: [`ComplexLu::factor`] then [`ComplexLu::solve`].
///
/// ```
/// use realfft::num_complex::Complex64 as C;
/// use tlp_surge::response::linalg::ComplexLu;
/// // [[i, 1], [2, 0]] x = [1 + i, 2]: x = (1, 1)
/// let mut lu = ComplexLu::new(2);
/// let a = [C::new(0.0, 1.0), C::new(1.0, 0.0), C::new(2.0, 0.0), C::new(0.0, 0.0)];
/// assert!(lu.factor(&a));
/// let mut b = [C::new(1.0, 1.0), C::new(2.0, 0.0)];
/// lu.solve(&mut b);
/// assert!((b[0] - C::new(1.0, 0.0)).norm() < 1e-15 && (b[1] - C::new(1.0, 0.0)).norm() < 1e-15);
/// ```
///
/// The factors are stored as separate real and imaginary arrays, so the elimination's row
/// updates run as plain real vector loops; every entry is computed with the same operations,
/// in the same order, as `Complex64` arithmetic would (the product (a c - b d, a d + b c), then
/// the subtraction), so the factors and solutions are those of complex row operations bit for
/// bit.
#[derive(Debug, Clone)]
pub struct ComplexLu {
    n: usize,
    re: Vec<f64>,
    im: Vec<f64>,
    piv: Vec<usize>,
}

impl ComplexLu {
    /// Work space for n x n matrices.
    pub fn new(n: usize) -> Self {
        Self {
            n,
            re: vec![0.0; n * n],
            im: vec![0.0; n * n],
            piv: vec![0; n],
        }
    }

    /// Order n.
    pub fn order(&self) -> usize {
        self.n
    }

    /// Factors the row-major n x n matrix `a` (resizing the work space to its order); false
    /// when a pivot is exactly zero or not finite.
    ///
    /// # Panics
    /// When `a.len()` is not a square (a programmer error).
    pub fn factor(&mut self, a: &[Complex64]) -> bool {
        let n = (a.len() as f64).sqrt().round() as usize;
        assert_eq!(n * n, a.len(), "a square matrix");
        if n != self.n {
            *self = Self::new(n);
        }
        for ((r, i), z) in self.re.iter_mut().zip(self.im.iter_mut()).zip(a) {
            *r = z.re;
            *i = z.im;
        }
        let (re, im) = (&mut self.re, &mut self.im);
        for k in 0..n {
            let mut p = k;
            let mut best = Complex64::new(re[k * n + k], im[k * n + k]).norm_sqr();
            for i in k + 1..n {
                let v = Complex64::new(re[i * n + k], im[i * n + k]).norm_sqr();
                if v > best {
                    best = v;
                    p = i;
                }
            }
            if best == 0.0 || !best.is_finite() {
                return false;
            }
            self.piv[k] = p;
            if p != k {
                for j in 0..n {
                    re.swap(k * n + j, p * n + j);
                    im.swap(k * n + j, p * n + j);
                }
            }
            let inv = Complex64::new(re[k * n + k], im[k * n + k]).inv();
            let (top_re, rest_re) = re.split_at_mut((k + 1) * n);
            let (top_im, rest_im) = im.split_at_mut((k + 1) * n);
            let rk_re = &top_re[k * n + k + 1..k * n + n];
            let rk_im = &top_im[k * n + k + 1..k * n + n];
            for (row_re, row_im) in rest_re.chunks_exact_mut(n).zip(rest_im.chunks_exact_mut(n)) {
                let m = Complex64::new(row_re[k], row_im[k]) * inv;
                row_re[k] = m.re;
                row_im[k] = m.im;
                let (mr, mi) = (m.re, m.im);
                for (((ur, ui), &vr), &vi) in row_re[k + 1..]
                    .iter_mut()
                    .zip(row_im[k + 1..].iter_mut())
                    .zip(rk_re)
                    .zip(rk_im)
                {
                    // u -= m v, as Complex64's Mul and SubAssign
                    *ur -= mr * vr - mi * vi;
                    *ui -= mr * vi + mi * vr;
                }
            }
        }
        true
    }

    /// Solves A x = b in place with the factors of the last [`ComplexLu::factor`].
    pub fn solve(&self, b: &mut [Complex64]) {
        let n = self.n;
        let (re, im) = (&self.re, &self.im);
        for k in 0..n {
            b.swap(k, self.piv[k]);
        }
        // sum_j L_ij b_j over `cols`, from zero in index order as `Sum` of Complex64 adds
        let dot = |i: usize, cols: std::ops::Range<usize>, b: &[Complex64]| {
            let (lr, li) = (&re[i * n..i * n + n], &im[i * n..i * n + n]);
            let (mut sr, mut si) = (0.0, 0.0);
            for ((&ar, &ai), z) in lr[cols.clone()].iter().zip(&li[cols.clone()]).zip(&b[cols]) {
                sr += ar * z.re - ai * z.im;
                si += ar * z.im + ai * z.re;
            }
            Complex64::new(sr, si)
        };
        for i in 1..n {
            let s = dot(i, 0..i, b);
            b[i] -= s;
        }
        for i in (0..n).rev() {
            let s = dot(i, i + 1..n, b);
            b[i] = (b[i] - s) / Complex64::new(re[i * n + i], im[i * n + i]);
        }
    }
}

/// The eigenvalues (re, im) of a general real square matrix, in no particular order; None when
/// the QR iteration does not converge (60 iterations per eigenvalue) or the input has NaNs.
pub fn eigenvalues(a: &Mat) -> Option<Vec<(f64, f64)>> {
    let n = a.rows;
    debug_assert_eq!(a.cols, n);
    if n == 0 {
        return Some(Vec::new());
    }
    if a.data.iter().any(|v| !v.is_finite()) {
        return None;
    }
    // 1-based copy, as in the Handbook procedures.
    let w = n + 1;
    let mut m = vec![0.0; w * w];
    for i in 0..n {
        for j in 0..n {
            m[(i + 1) * w + (j + 1)] = a.get(i, j);
        }
    }
    balance(&mut m, n);
    elmhes(&mut m, n);
    for i in 1..=n {
        for j in 1..i.saturating_sub(1) {
            m[i * w + j] = 0.0;
        }
    }
    hqr(&mut m, n)
}

fn balance(a: &mut [f64], n: usize) {
    const RADIX: f64 = 2.0;
    let w = n + 1;
    let sqrdx = RADIX * RADIX;
    let mut done = false;
    while !done {
        done = true;
        for i in 1..=n {
            let (mut r, mut c) = (0.0, 0.0);
            for j in 1..=n {
                if j != i {
                    c += a[j * w + i].abs();
                    r += a[i * w + j].abs();
                }
            }
            if c != 0.0 && r != 0.0 {
                let mut g = r / RADIX;
                let mut f = 1.0;
                let s = c + r;
                while c < g {
                    f *= RADIX;
                    c *= sqrdx;
                }
                g = r * RADIX;
                while c > g {
                    f /= RADIX;
                    c /= sqrdx;
                }
                if (c + r) / f < 0.95 * s {
                    done = false;
                    let g = 1.0 / f;
                    for j in 1..=n {
                        a[i * w + j] *= g;
                    }
                    for j in 1..=n {
                        a[j * w + i] *= f;
                    }
                }
            }
        }
    }
}

fn elmhes(a: &mut [f64], n: usize) {
    let w = n + 1;
    for m in 2..n {
        let mut x = 0.0f64;
        let mut i = m;
        for j in m..=n {
            if a[j * w + m - 1].abs() > x.abs() {
                x = a[j * w + m - 1];
                i = j;
            }
        }
        if i != m {
            for j in m - 1..=n {
                a.swap(i * w + j, m * w + j);
            }
            for j in 1..=n {
                a.swap(j * w + i, j * w + m);
            }
        }
        if x != 0.0 {
            for i in m + 1..=n {
                let mut y = a[i * w + m - 1];
                if y != 0.0 {
                    y /= x;
                    a[i * w + m - 1] = y;
                    // row i -= y row m (i > m), as slices
                    let (head, tail) = a.split_at_mut(i * w);
                    let rm = &head[m * w + m..m * w + n + 1];
                    for (u, v) in tail[m..n + 1].iter_mut().zip(rm) {
                        *u -= y * v;
                    }
                    for j in 1..=n {
                        a[j * w + m] += y * a[j * w + i];
                    }
                }
            }
        }
    }
}

// The Handbook's negligibility tests `a + s == s` are deliberate exact comparisons.
#[allow(clippy::many_single_char_names, unused_assignments, clippy::float_cmp)]
fn hqr(a: &mut [f64], n: usize) -> Option<Vec<(f64, f64)>> {
    let w = n + 1;
    let idx = |i: usize, j: usize| i * w + j;
    let sign = |a: f64, b: f64| if b >= 0.0 { a.abs() } else { -a.abs() };
    let mut wr = vec![0.0; n + 1];
    let mut wi = vec![0.0; n + 1];
    let mut anorm = 0.0;
    for i in 1..=n {
        for j in i.saturating_sub(1).max(1)..=n {
            anorm += a[idx(i, j)].abs();
        }
    }
    let mut nn = n;
    let mut t = 0.0;
    let (mut p, mut q, mut r) = (0.0f64, 0.0f64, 0.0f64);
    let (mut x, mut y, mut z);
    let mut wv;
    while nn >= 1 {
        let mut its = 0;
        loop {
            let mut l = nn;
            while l >= 2 {
                let mut s = a[idx(l - 1, l - 1)].abs() + a[idx(l, l)].abs();
                if s == 0.0 {
                    s = anorm;
                }
                if a[idx(l, l - 1)].abs() + s == s {
                    a[idx(l, l - 1)] = 0.0;
                    break;
                }
                l -= 1;
            }
            x = a[idx(nn, nn)];
            if l == nn {
                wr[nn] = x + t;
                wi[nn] = 0.0;
                nn -= 1;
            } else {
                y = a[idx(nn - 1, nn - 1)];
                wv = a[idx(nn, nn - 1)] * a[idx(nn - 1, nn)];
                if l == nn - 1 {
                    p = 0.5 * (y - x);
                    q = p * p + wv;
                    z = q.abs().sqrt();
                    x += t;
                    if q >= 0.0 {
                        z = p + sign(z, p);
                        wr[nn - 1] = x + z;
                        wr[nn] = x + z;
                        if z != 0.0 {
                            wr[nn] = x - wv / z;
                        }
                        wi[nn - 1] = 0.0;
                        wi[nn] = 0.0;
                    } else {
                        wr[nn - 1] = x + p;
                        wr[nn] = x + p;
                        wi[nn - 1] = -z;
                        wi[nn] = z;
                    }
                    nn -= 2;
                } else {
                    if its == 60 {
                        return None;
                    }
                    if its == 10 || its == 20 || its == 40 {
                        t += x;
                        for i in 1..=nn {
                            a[idx(i, i)] -= x;
                        }
                        let s = a[idx(nn, nn - 1)].abs() + a[idx(nn - 1, nn - 2)].abs();
                        x = 0.75 * s;
                        y = x;
                        wv = -0.4375 * s * s;
                    }
                    its += 1;
                    let mut m = nn - 2;
                    loop {
                        z = a[idx(m, m)];
                        let rr = x - z;
                        let ss = y - z;
                        p = (rr * ss - wv) / a[idx(m + 1, m)] + a[idx(m, m + 1)];
                        q = a[idx(m + 1, m + 1)] - z - rr - ss;
                        r = a[idx(m + 2, m + 1)];
                        let s = p.abs() + q.abs() + r.abs();
                        p /= s;
                        q /= s;
                        r /= s;
                        if m == l {
                            break;
                        }
                        let u = a[idx(m, m - 1)].abs() * (q.abs() + r.abs());
                        let v = p.abs()
                            * (a[idx(m - 1, m - 1)].abs() + z.abs() + a[idx(m + 1, m + 1)].abs());
                        if u + v == v {
                            break;
                        }
                        m -= 1;
                    }
                    for i in m + 2..=nn {
                        a[idx(i, i - 2)] = 0.0;
                        if i != m + 2 {
                            a[idx(i, i - 3)] = 0.0;
                        }
                    }
                    let mut k = m;
                    while k < nn {
                        if k != m {
                            p = a[idx(k, k - 1)];
                            q = a[idx(k + 1, k - 1)];
                            r = 0.0;
                            if k != nn - 1 {
                                r = a[idx(k + 2, k - 1)];
                            }
                            x = p.abs() + q.abs() + r.abs();
                            if x != 0.0 {
                                p /= x;
                                q /= x;
                                r /= x;
                            }
                        }
                        let s = sign((p * p + q * q + r * r).sqrt(), p);
                        if s != 0.0 {
                            if k == m {
                                if l != m {
                                    a[idx(k, k - 1)] = -a[idx(k, k - 1)];
                                }
                            } else {
                                a[idx(k, k - 1)] = -s * x;
                            }
                            p += s;
                            x = p / s;
                            y = q / s;
                            z = r / s;
                            q /= p;
                            r /= p;
                            // row update on rows k, k + 1 (and k + 2), as slices
                            {
                                let (top, rest) = a.split_at_mut((k + 1) * w);
                                let rk = &mut top[k * w + k..k * w + nn + 1];
                                let (mid, bot) = rest.split_at_mut(w);
                                let rk1 = &mut mid[k..nn + 1];
                                if k != nn - 1 {
                                    let rk2 = &mut bot[k..nn + 1];
                                    for ((u0, u1), u2) in
                                        rk.iter_mut().zip(rk1.iter_mut()).zip(rk2.iter_mut())
                                    {
                                        let t = *u0 + q * *u1 + r * *u2;
                                        *u2 -= t * z;
                                        *u1 -= t * y;
                                        *u0 -= t * x;
                                    }
                                } else {
                                    for (u0, u1) in rk.iter_mut().zip(rk1.iter_mut()) {
                                        let t = *u0 + q * *u1;
                                        *u1 -= t * y;
                                        *u0 -= t * x;
                                    }
                                }
                            }
                            let mmin = if nn < k + 3 { nn } else { k + 3 };
                            for i in l..=mmin {
                                let len = if k != nn - 1 { 3 } else { 2 };
                                let row = &mut a[i * w + k..i * w + k + len];
                                let mut t = x * row[0] + y * row[1];
                                if k != nn - 1 {
                                    t += z * row[2];
                                    row[2] -= t * r;
                                }
                                row[1] -= t * q;
                                row[0] -= t;
                            }
                        }
                        k += 1;
                    }
                }
            }
            if nn < 2 || l + 1 >= nn {
                break;
            }
        }
    }
    let out: Vec<(f64, f64)> = (1..=n).map(|i| (wr[i], wi[i])).collect();
    if out.iter().all(|(a, b)| a.is_finite() && b.is_finite()) {
        Some(out)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_rows(rows: &[&[f64]]) -> Mat {
        let n = rows.len();
        let mut m = Mat::zeros(n, rows[0].len());
        for (i, r) in rows.iter().enumerate() {
            for (j, v) in r.iter().enumerate() {
                m.set(i, j, *v);
            }
        }
        m
    }

    fn sorted(mut v: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
        v.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        v
    }

    #[test]
    fn lu_solves_a_known_system() {
        let mut a = from_rows(&[&[0.0, 2.0, 1.0], &[1.0, 1.0, 0.0], &[3.0, 0.0, 1.0]]);
        // x = (1, 2, 3): b = A x
        let mut b = vec![7.0, 3.0, 6.0];
        assert!(solve_in_place(&mut a, &mut b));
        for (x, e) in b.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - e).abs() < 1e-15);
        }
        let mut s = from_rows(&[&[1.0, 2.0], &[2.0, 4.0]]);
        assert!(!solve_in_place(&mut s, &mut [1.0, 1.0]));
    }

    /// Partial pivoting, not only on exact zeros: [[1e-20, 1], [1, 1]] x = (1, 2) has the
    /// solution x = (1 / (1 - 1e-20), (1 - 2e-20) / (1 - 1e-20)) = (1, 1) to rounding; without
    /// a row swap the multiplier 1e20 wipes out a22 and x1 comes out 0. The 3x3
    /// [[1e-20, 1, 1], [1, 1, 0], [1, 0, 1]] (det = 1e-20 - 2) becomes exactly singular without
    /// pivoting: the solver, the determinant and the complex LU must all get it right.
    #[test]
    #[allow(clippy::float_cmp)] // the sign is exactly -1
    fn partial_pivoting_keeps_accuracy_with_a_tiny_leading_entry() {
        let mut a = from_rows(&[&[1e-20, 1.0], &[1.0, 1.0]]);
        let mut b = vec![1.0, 2.0];
        assert!(solve_in_place(&mut a, &mut b));
        for x in &b {
            assert!((x - 1.0).abs() < 1e-15, "{b:?}");
        }
        let rows: [&[f64]; 3] = [&[1e-20, 1.0, 1.0], &[1.0, 1.0, 0.0], &[1.0, 0.0, 1.0]];
        // x = (1, 2, 3): b = A x
        let mut b = vec![5.0 + 1e-20, 3.0, 4.0];
        assert!(solve_in_place(&mut from_rows(&rows), &mut b));
        for (x, e) in b.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - e).abs() < 1e-14, "{b:?}");
        }
        let (sign, ln) = log_det(&mut from_rows(&rows));
        assert_eq!(sign, -1.0);
        assert!((ln - 2f64.ln()).abs() < 1e-15, "{ln}");
        let c: Vec<Complex64> = rows
            .iter()
            .flat_map(|r| r.iter().map(|v| Complex64::new(*v, 0.0)))
            .collect();
        let mut lu = ComplexLu::new(3);
        assert!(lu.factor(&c));
        let mut z = vec![
            Complex64::new(5.0, 0.0),
            Complex64::new(3.0, 0.0),
            Complex64::new(4.0, 0.0),
        ];
        lu.solve(&mut z);
        for (x, e) in z.iter().zip([1.0, 2.0, 3.0]) {
            assert!((x - e).norm() < 1e-14, "{z:?}");
        }
    }

    /// A = P L U with L unit lower triangular, U upper triangular and P a row permutation of
    /// known sign: det A = sign(P) prod diag(U) (the oracle), also for large entries whose
    /// product would overflow without logarithms; negating a row flips the sign.
    #[test]
    #[allow(clippy::float_cmp)] // the signs are exactly -1, 0 or 1
    fn log_det_of_a_known_factorisation() {
        let n = 9;
        for scale in [1.0, 1e40] {
            let diag: Vec<f64> = (0..n).map(|i| scale * (i as f64 - 3.5)).collect();
            let mut l = Mat::zeros(n, n);
            let mut u = Mat::zeros(n, n);
            for i in 0..n {
                l.set(i, i, 1.0);
                u.set(i, i, diag[i]);
                for j in 0..n {
                    let v = ((i * 5 + j * 7) % 13) as f64 / 13.0 - 0.5;
                    if j < i {
                        l.set(i, j, v);
                    } else if j > i {
                        u.set(i, j, scale * v);
                    }
                }
            }
            // P: a cycle of three rows (even) and one swap (odd): sign -1
            let perm = [1, 2, 0, 3, 5, 4, 6, 7, 8];
            let mut a = Mat::zeros(n, n);
            for i in 0..n {
                for j in 0..n {
                    let v: f64 = (0..n).map(|k| l.get(perm[i], k) * u.get(k, j)).sum();
                    a.set(i, j, v);
                }
            }
            let ln_exact: f64 = diag.iter().map(|d| d.abs().ln()).sum();
            let sign_exact = -diag.iter().map(|d| d.signum()).product::<f64>();
            for flip in [1.0, -1.0] {
                let mut b = a.clone();
                for j in 0..n {
                    b.set(2, j, flip * a.get(2, j));
                }
                let (sign, ln) = log_det(&mut b);
                assert_eq!(sign, flip * sign_exact);
                assert!(
                    (ln - ln_exact).abs() < 1e-12 * ln_exact.abs().max(1.0),
                    "{ln} {ln_exact}"
                );
            }
        }
        let mut z = from_rows(&[&[1.0, 2.0], &[2.0, 4.0]]);
        assert_eq!(log_det(&mut z).0, 0.0);
        let mut nan = from_rows(&[&[f64::NAN, 2.0], &[2.0, 4.0]]);
        assert!(log_det(&mut nan).0.is_nan());
    }

    /// A complex system with a known solution: b = A x computed directly, solved back to
    /// rounding; a singular matrix is refused; the factors serve several right-hand sides.
    #[test]
    fn complex_lu_solves_a_known_system() {
        let n = 7;
        let a: Vec<Complex64> = (0..n * n)
            .map(|e| {
                let (i, j) = (e / n, e % n);
                let d = if i == j { 3.0 } else { 0.0 };
                Complex64::new(
                    d + ((i * 3 + j) % 5) as f64 / 5.0 - 0.4,
                    ((i + 2 * j) % 7) as f64 / 7.0 - 0.5,
                )
            })
            .collect();
        let mut lu = ComplexLu::new(3);
        assert!(lu.factor(&a));
        assert_eq!(lu.order(), n);
        for shift in [0.0, 1.5] {
            let x: Vec<Complex64> = (0..n)
                .map(|i| Complex64::new(i as f64 - 2.0 + shift, 0.5 * i as f64))
                .collect();
            let mut b: Vec<Complex64> = (0..n)
                .map(|i| (0..n).map(|j| a[i * n + j] * x[j]).sum())
                .collect();
            lu.solve(&mut b);
            for (u, v) in b.iter().zip(&x) {
                assert!((u - v).norm() < 1e-13, "{b:?}");
            }
        }
        let singular = vec![Complex64::new(1.0, 1.0); 4];
        assert!(!lu.factor(&singular));
    }

    /// The textbook complex LU (Complex64 arithmetic throughout, as `ComplexLu` was first
    /// written): the oracle `ComplexLu`'s split real/imaginary storage must match bit for bit.
    fn reference_lu_solve(a: &[Complex64], b: &mut [Complex64]) {
        let n = b.len();
        let mut lu = a.to_vec();
        let mut piv = vec![0; n];
        for k in 0..n {
            let mut p = k;
            let mut best = lu[k * n + k].norm_sqr();
            for i in k + 1..n {
                if lu[i * n + k].norm_sqr() > best {
                    best = lu[i * n + k].norm_sqr();
                    p = i;
                }
            }
            piv[k] = p;
            for j in 0..n {
                lu.swap(k * n + j, p * n + j);
            }
            let inv = lu[k * n + k].inv();
            for i in k + 1..n {
                let m = lu[i * n + k] * inv;
                lu[i * n + k] = m;
                for j in k + 1..n {
                    let v = lu[k * n + j];
                    lu[i * n + j] -= m * v;
                }
            }
        }
        for k in 0..n {
            b.swap(k, piv[k]);
        }
        for i in 1..n {
            let s: Complex64 = (0..i).map(|j| lu[i * n + j] * b[j]).sum();
            b[i] -= s;
        }
        for i in (0..n).rev() {
            let s: Complex64 = (i + 1..n).map(|j| lu[i * n + j] * b[j]).sum();
            b[i] = (b[i] - s) / lu[i * n + i];
        }
    }

    #[test]
    fn complex_lu_matches_complex_arithmetic_bit_for_bit() {
        for n in [1, 2, 5, 13, 14, 27] {
            // deterministic pseudo-random entries (a 64-bit LCG), with pivoting needed
            let mut state = 0x2545_f491_4f6c_dd1du64 ^ n as u64;
            let mut next = || {
                state = state
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            };
            let a: Vec<Complex64> = (0..n * n).map(|_| Complex64::new(next(), next())).collect();
            let b: Vec<Complex64> = (0..n).map(|_| Complex64::new(next(), next())).collect();
            let mut want = b.clone();
            reference_lu_solve(&a, &mut want);
            let mut lu = ComplexLu::new(1);
            assert!(lu.factor(&a));
            let mut got = b.clone();
            lu.solve(&mut got);
            for (g, w) in got.iter().zip(&want) {
                assert_eq!(g.re.to_bits(), w.re.to_bits(), "n = {n}");
                assert_eq!(g.im.to_bits(), w.im.to_bits(), "n = {n}");
            }
        }
    }

    /// Companion matrix of prod (z - r_k) with roots 1..=6 and the pair -1 ± 2i: the QR
    /// iteration returns the roots (the oracle) to rounding.
    #[test]
    fn eigenvalues_of_a_companion_matrix_are_its_roots() {
        // polynomial coefficients from the roots, highest degree first
        let roots = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let mut c = vec![1.0];
        for r in roots {
            let mut next = vec![0.0; c.len() + 1];
            for (i, ci) in c.iter().enumerate() {
                next[i] += ci;
                next[i + 1] -= r * ci;
            }
            c = next;
        }
        // times z^2 + 2 z + 5 (roots -1 ± 2i)
        let mut next = vec![0.0; c.len() + 2];
        for (i, ci) in c.iter().enumerate() {
            next[i] += ci;
            next[i + 1] += 2.0 * ci;
            next[i + 2] += 5.0 * ci;
        }
        let c = next;
        let n = c.len() - 1;
        let mut m = Mat::zeros(n, n);
        for j in 0..n {
            m.set(0, j, -c[j + 1]);
        }
        for i in 1..n {
            m.set(i, i - 1, 1.0);
        }
        let ev = sorted(eigenvalues(&m).unwrap());
        let expected = sorted(vec![
            (-1.0, -2.0),
            (-1.0, 2.0),
            (1.0, 0.0),
            (2.0, 0.0),
            (3.0, 0.0),
            (4.0, 0.0),
            (5.0, 0.0),
            (6.0, 0.0),
        ]);
        for (e, x) in ev.iter().zip(&expected) {
            assert!(
                (e.0 - x.0).abs() < 1e-9 && (e.1 - x.1).abs() < 1e-9,
                "{ev:?}"
            );
        }
    }

    /// A = S D S⁻¹ with D holding rotation-scaling blocks: the eigenvalues are D's, and their
    /// sum and product equal the trace and the determinant.
    #[test]
    fn eigenvalues_of_a_similarity_transform() {
        let n = 7;
        // D: blocks [[a, b], [-b, a]] (eigenvalues a ± i b) and diagonal entries
        let blocks = [(-0.3, 1.7), (0.2, 0.05)];
        let diag = [-2.0, 0.5, 3.25];
        let mut d = Mat::zeros(n, n);
        for (k, (a, b)) in blocks.iter().enumerate() {
            let i = 2 * k;
            d.set(i, i, *a);
            d.set(i, i + 1, *b);
            d.set(i + 1, i, -b);
            d.set(i + 1, i + 1, *a);
        }
        for (k, v) in diag.iter().enumerate() {
            d.set(4 + k, 4 + k, *v);
        }
        // S = I + small deterministic entries (well conditioned), and its inverse by LU.
        let mut s = Mat::zeros(n, n);
        for i in 0..n {
            for j in 0..n {
                let v = ((i * 7 + j * 3) % 11) as f64 / 22.0 - 0.25;
                s.set(i, j, if i == j { 2.0 + v } else { v });
            }
        }
        let mut sinv = Mat::zeros(n, n);
        for j in 0..n {
            let mut e = vec![0.0; n];
            e[j] = 1.0;
            let mut f = s.clone();
            assert!(solve_in_place(&mut f, &mut e));
            for i in 0..n {
                sinv.set(i, j, e[i]);
            }
        }
        let mut a = Mat::zeros(n, n);
        for i in 0..n {
            for j in 0..n {
                let mut v = 0.0;
                for k in 0..n {
                    for l in 0..n {
                        v += s.get(i, k) * d.get(k, l) * sinv.get(l, j);
                    }
                }
                a.set(i, j, v);
            }
        }
        let ev = sorted(eigenvalues(&a).unwrap());
        let expected = sorted(vec![
            (-0.3, 1.7),
            (-0.3, -1.7),
            (0.2, 0.05),
            (0.2, -0.05),
            (-2.0, 0.0),
            (0.5, 0.0),
            (3.25, 0.0),
        ]);
        for (e, x) in ev.iter().zip(&expected) {
            assert!(
                (e.0 - x.0).abs() < 1e-12 && (e.1 - x.1).abs() < 1e-12,
                "{ev:?}"
            );
        }
    }
}
