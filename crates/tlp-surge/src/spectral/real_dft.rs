//! The real DFT behind every spectrum: an even length N' = 2 M, M = P Q, computed as one complex
//! DFT of length M (the even and odd samples packed as real and imaginary parts) by the
//! Cooley-Tukey "four-step" split into M/P DFTs of length P and M/Q of length Q, with the
//! twiddle factors computed on the fly.
//!
//! Memory: two buffers of M complex numbers (16 bytes per real sample in all) and plans of the
//! short lengths P and Q only (about sqrt(N') numbers), where a plan of the whole length would
//! hold N'/2 complex twiddles (8 bytes per sample) and a Bluestein plan of a length with a large
//! prime factor up to 84 bytes per sample more (realfft 3.5 / rustfft 6.4, measured).
//!
//! # The derivation
//!
//! With `z_j = x_{2j} + i x_{2j+1}` (j < M) and `Z = DFT_M(z)`, the DFTs of the even and odd
//! samples are `E_k = (Z_k + conj Z_{M-k}) / 2` and `O_k = (Z_k - conj Z_{M-k}) / (2 i)`
//! (indices mod M; x real makes `E_{M-k} = conj E_k`), and `X_k = E_k + exp(-2 pi i k / N') O_k`
//! for k = 0..=M. For `Z`, write `j = Q n1 + n2` (n1 < P, n2 < Q) and `k = k1 + P k2` (k1 < P,
//! k2 < Q): since `exp(-2 pi i j k / M) = W_P^(n1 k1) W_M^(n2 k1) W_Q^(n2 k2)` (`W_L =
//! exp(-2 pi i / L)`; the term in `n1 k2` is `W_M^(M n1 k2) = 1`),
//!
//! ```text
//! Z[k1 + P k2] = sum_n2 W_Q^(n2 k2) [ W_M^(n2 k1) sum_n1 z[Q n1 + n2] W_P^(n1 k1) ]
//! ```
//!
//! i.e. Q DFTs of length P (over n1), a twiddle `W_M^(n2 k1)` (exact integer argument
//! `n2 k1 < M`, one `sin_cos` each), a transpose, and P DFTs of length Q (over n2).

use realfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

/// Largest factor Q of M = N'/2 for the split when it is not balanced (`Q <= 16 P` is always
/// accepted): the plans of P and Q then hold O(sqrt(N')) numbers, or a few thousand for
/// short records, whatever their prime factors (rustfft's Bluestein plan of a prime Q holds
/// O(Q) numbers).
pub const MAX_SPLIT_FACTOR: usize = 1 << 10;

/// The most balanced split M = P Q, P <= Q (P the largest divisor of M not above sqrt(M)), when
/// Q is at most [`MAX_SPLIT_FACTOR`] or at most 16 P.
fn split(m: usize) -> Option<(usize, usize)> {
    let mut p = (m as f64).sqrt() as usize;
    while p * p > m {
        p -= 1;
    }
    while (p + 1) * (p + 1) <= m {
        p += 1;
    }
    while m % p != 0 {
        p -= 1;
    }
    let q = m / p;
    (q <= MAX_SPLIT_FACTOR || q <= 16 * p).then_some((p, q))
}

/// The number of samples of a record of `n` samples that its spectrum uses: the largest even
/// N' <= n whose half splits as P Q with Q <= [`MAX_SPLIT_FACTOR`] (or Q <= 16 P), the FFT being
/// taken over the first N' samples (see the module doc of [`crate::spectral`]).
///
/// Every even length up to 2048 qualifies, and so does nearly every longer one (its half has a
/// divisor P between sqrt(half) / 4 and sqrt(half), or is at most 1024 times one): an odd
/// record loses its last sample (the DFT period is then the span of the samples, e.g. exactly
/// 1000 s for 100001 samples 0.01 s apart), and over every n <= 2,000,000 at most 35 samples
/// are dropped (n = 1,176,749 uses 1,176,714), a fraction below 1e-3 from n = 10^4 on, 2e-4
/// from 10^5 and 3e-5 from 10^6.
/// Lengths below 4 are returned as they are.
///
/// ```
/// use tlp_surge::spectral::fft_length;
/// assert_eq!(fft_length(100_001), 100_000);
/// assert_eq!(fft_length(1_000_000), 1_000_000);
/// assert_eq!(fft_length(1_000_001), 1_000_000);
/// assert_eq!(fft_length(777), 776);
/// ```
pub fn fft_length(n: usize) -> usize {
    if n < 4 {
        return n;
    }
    let mut m = n / 2;
    while split(m).is_none() {
        m -= 1;
    }
    2 * m
}

/// Samples per block of [`rotations`].
const ROTATION_BLOCK: usize = 64;

/// Calls `f(i, exp(i theta i))` for i = 0..count, in order, with `exp(i theta (B b + r)) =
/// exp(i theta B b) exp(i theta r)` (B = [`ROTATION_BLOCK`]): one `sin_cos` per block and a
/// table of B, instead of one per value, at one rounding more (a few ulps; no error growth
/// along the sequence, each block starting from a directly computed value).
fn rotations(theta: f64, count: usize, mut f: impl FnMut(usize, Complex<f64>)) {
    let block = ROTATION_BLOCK.min(count);
    let mut table = [Complex::new(0.0, 0.0); ROTATION_BLOCK];
    for (r, t) in table.iter_mut().enumerate().take(block) {
        let (s, c) = (theta * r as f64).sin_cos();
        *t = Complex::new(c, s);
    }
    for start in (0..count).step_by(ROTATION_BLOCK) {
        let (s, c) = (theta * start as f64).sin_cos();
        let base = Complex::new(c, s);
        for (r, t) in table.iter().enumerate().take(block.min(count - start)) {
            f(start + r, base * t);
        }
    }
}

/// Plans and buffers for one even length N' = 2 P Q (see the module doc).
pub(crate) struct RealDft {
    n: usize,
    p: usize,
    q: usize,
    fft_p: Arc<dyn Fft<f64>>,
    fft_q: Arc<dyn Fft<f64>>,
    /// Q rows of P: the packed input, then its DFTs over n1.
    a: Vec<Complex<f64>>,
    /// P rows of Q: the twiddled transpose, then Z with `Z[k1 + P k2] = b[k1 Q + k2]`.
    b: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl RealDft {
    /// Plans for the even length `n` (a value of [`fft_length`]).
    ///
    /// # Panics
    /// When `n` is odd, below 2, or not a value of [`fft_length`] (programmer errors).
    pub(crate) fn new(planner: &mut FftPlanner<f64>, n: usize) -> Self {
        assert!(n >= 2 && n % 2 == 0, "even FFT length, got {n}");
        let m = n / 2;
        let (p, q) = split(m).expect("a length from fft_length");
        let fft_p = planner.plan_fft_forward(p);
        let fft_q = planner.plan_fft_forward(q);
        let scratch_len = fft_p
            .get_inplace_scratch_len()
            .max(fft_q.get_inplace_scratch_len());
        Self {
            n,
            p,
            q,
            fft_p,
            fft_q,
            a: vec![Complex::new(0.0, 0.0); m],
            b: vec![Complex::new(0.0, 0.0); m],
            scratch: vec![Complex::new(0.0, 0.0); scratch_len],
        }
    }

    /// The DFT `X_k = sum_j x(j) exp(-2 pi i j k / N')` of the N' values `x(0), .., x(N'-1)`
    /// (each asked for once, in order): calls `sink(k, X_k)` for k = 0..=N'/2, in order.
    pub(crate) fn process(
        &mut self,
        mut x: impl FnMut(usize) -> f64,
        mut sink: impl FnMut(usize, Complex<f64>),
    ) {
        let (p, q) = (self.p, self.q);
        let m = p * q;
        // z[Q n1 + n2] into row n2, column n1 of `a` (reading the series in order).
        for n1 in 0..p {
            for n2 in 0..q {
                let j = q * n1 + n2;
                let re = x(2 * j);
                let im = x(2 * j + 1);
                self.a[n2 * p + n1] = Complex::new(re, im);
            }
        }
        self.fft_p
            .process_with_scratch(&mut self.a, &mut self.scratch);
        let step = TAU / m as f64;
        for k1 in 0..p {
            let row = &mut self.b[k1 * q..(k1 + 1) * q];
            let a = &self.a;
            // W_M^(n2 k1) = exp(-i (2 pi k1 / M) n2).
            rotations(-step * k1 as f64, q, |n2, w| row[n2] = a[n2 * p + k1] * w);
        }
        self.fft_q
            .process_with_scratch(&mut self.b, &mut self.scratch);
        let z = |k: usize| self.b[(k % p) * q + k / p];
        let half_step = PI / m as f64;
        rotations(-half_step, m + 1, |k, w| {
            let zk = z(k % m);
            let zc = z((m - k) % m).conj();
            let even = (zk + zc) * 0.5;
            // (zk - zc) / (2 i) = -i (zk - zc) / 2.
            let d = zk - zc;
            let odd = Complex::new(0.5 * d.im, -0.5 * d.re);
            sink(k, even + w * odd);
        });
        debug_assert_eq!(2 * m, self.n);
    }

    /// A workspace of N'/2 complex numbers (the first buffer), free between transforms.
    pub(crate) fn workspace(&mut self) -> &mut [Complex<f64>] {
        &mut self.a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_match_direct_sin_cos() {
        for (theta, count) in [(0.3, 5_usize), (-0.0123, 1000), (-PI / 7.0, 64), (-PI, 200)] {
            let mut seen = 0;
            rotations(theta, count, |i, w| {
                assert_eq!(i, seen);
                seen += 1;
                let (s, c) = (theta * i as f64).sin_cos();
                // A few ulps, plus the rounding of the arguments (theta i against theta B b
                // and theta r), which grows with the angle as the direct value's own does.
                let tol = f64::EPSILON * (4.0 + 2.0 * (theta * i as f64).abs());
                assert!(
                    (w.re - c).abs() < tol && (w.im - s).abs() < tol,
                    "{theta} {i}"
                );
            });
            assert_eq!(seen, count);
        }
    }

    #[test]
    fn split_is_balanced_and_exact() {
        assert_eq!(split(500_000), Some((625, 800)));
        assert_eq!(split(1), Some((1, 1)));
        assert_eq!(split(2), Some((1, 2)));
        // 1031 and 65537 are prime: Q = M itself is above the limit and not balanced.
        assert_eq!(split(1031), None);
        assert_eq!(split(1021), Some((1, 1021)));
        assert_eq!(split(65_537), None);
        assert_eq!(split(65_536), Some((256, 256)));
        // 97 x 1031: balanced enough; 42 x 2381 (2 x 3 x 7 x 2381) is not.
        assert_eq!(split(100_007), Some((97, 1031)));
        assert_eq!(split(100_002), None);
    }

    #[test]
    fn lengths_are_even_splittable_and_maximal() {
        for n in 4..2050 {
            let l = fft_length(n);
            assert!(l <= n && l % 2 == 0 && l >= n - 1, "n = {n}: {l}");
        }
        for n in 2050..200_000 {
            let l = fft_length(n);
            // At most 35 samples dropped (the documented bound up to 2,000,000).
            assert!(l <= n && l % 2 == 0 && l + 35 >= n, "n = {n}: {l}");
            assert!(split(l / 2).is_some());
            // Maximal: no even length between l and n splits.
            assert!((l / 2 + 1..=n / 2).all(|m| split(m).is_none()), "n = {n}");
        }
        // 2 x 65537 (prime): the next even length down, 131072 = 2^17.
        assert_eq!(fft_length(131_074), 131_072);
        // 2 x 1031 (prime): 2060 = 2 x 2 x 5 x 103 splits as 10 x 103.
        assert_eq!(fft_length(2062), 2060);
        assert_eq!(fft_length(1_176_749), 1_176_714);
    }
}
