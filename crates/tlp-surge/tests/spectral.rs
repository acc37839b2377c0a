//! Tests of the spectral module against independent oracles: a naive O(N^2) DFT, closed-form
//! tones, Parseval's theorem, and the Fourier series of the exact elliptic solution of the paper's
//! free case (integrated here with a test-local RK4).

use approx::assert_relative_eq;
use proptest::prelude::*;
use proptest::test_runner::{FileFailurePersistence, RngSeed};
use std::f64::consts::{PI, TAU};
use tlp_surge::solve::{CosineSeries, OutputGrid, Response, Term, Trajectory};
use tlp_surge::spectral::{
    fft_length, find_peaks, Peak, Peaks, Procedure, SpectralError, Spectrum, SpectrumAnalyzer,
    Window,
};

/// Tolerances, in one place.
mod tol {
    /// FFT against the naive DFT, relative to the largest amplitude.
    pub const DFT: f64 = 1e-12;
    /// On-bin tone amplitude.
    pub const ON_BIN: f64 = 1e-12;
    /// Accurate procedure on noiseless off-bin tones sampled exactly: relative frequency and
    /// amplitude errors (module doc, "Measured accuracy").
    pub const NOISELESS: f64 = 1e-11;
    /// The paper's forced case: the lines at W and 3W, relative frequency error.
    pub const FORCED_LINE: f64 = 1e-10;
    /// The paper's forced case: combination tones n alpha + m W, relative to the tone.
    pub const COMBINATION: f64 = 1e-9;
    /// The free case sampled exactly, first three harmonics: relative frequency error.
    pub const FREE_FREQUENCY: f64 = 1e-10;
    /// The free case sampled exactly, first three harmonics: relative amplitude error.
    pub const FREE_AMPLITUDE: f64 = 1e-9;
    /// Noisy tones: every error within this many predicted standard deviations.
    pub const SIGMAS: f64 = 5.0;
}

/// splitmix64: a fixed-seed generator so the "random" series are reproducible.
struct Rng(u64);
impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    fn series(&mut self, n: usize) -> Vec<f64> {
        (0..n).map(|_| self.next_f64()).collect()
    }
    /// A standard normal deviate (Box-Muller).
    fn gaussian(&mut self) -> f64 {
        let u = 0.5 * (self.next_f64() + 1.0);
        let v = 0.5 * (self.next_f64() + 1.0);
        (-2.0 * (1.0 - u).ln()).sqrt() * (TAU * v).cos()
    }
}

/// Periodic Hann window written independently of the library.
fn hann(n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| (PI * k as f64 / n as f64).sin().powi(2))
        .collect()
}

/// One-sided amplitude spectrum by the naive DFT, with the documented normalisation.
fn naive_amplitude(x: &[f64], window: Window) -> Vec<f64> {
    let n = x.len();
    let w = match window {
        Window::Rectangular => vec![1.0; n],
        _ => hann(n),
    };
    let gain = w.iter().sum::<f64>() / n as f64;
    (0..=n / 2)
        .map(|k| {
            let (mut re, mut im) = (0.0, 0.0);
            for (j, (&xj, &wj)) in x.iter().zip(&w).enumerate() {
                // Reduce k j mod n exactly before forming the angle.
                let phase = -TAU * ((k * j) % n) as f64 / n as f64;
                re += wj * xj * phase.cos();
                im += wj * xj * phase.sin();
            }
            let c = if k == 0 || (n % 2 == 0 && k == n / 2) {
                1.0
            } else {
                2.0
            };
            c * re.hypot(im) / (n as f64 * gain)
        })
        .collect()
}

fn tone(n: usize, dt: f64, terms: &[(f64, f64, f64)]) -> Vec<f64> {
    (0..n)
        .map(|k| {
            let t = k as f64 * dt;
            terms
                .iter()
                .map(|&(w, a, phi)| a * (w * t + phi).cos())
                .sum()
        })
        .collect()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn fft_matches_naive_dft_even_and_odd_lengths_both_windows() {
    let mut rng = Rng(20140912);
    let dt = 0.07;
    // Odd lengths: the spectrum is that of the first n - 1 samples (module doc, "Which samples
    // the FFT uses"). 2018 = 2 x 1009 (prime half: one DFT of 1009), 4002 = 2 x 3 x 23 x 29
    // (split 29 x 69), 1000 (split 20 x 25).
    for n in [
        4, 5, 6, 7, 16, 17, 100, 101, 243, 256, 257, 1000, 1001, 2018, 4002,
    ] {
        let x = rng.series(n);
        let used = if n % 2 == 0 { n } else { n - 1 };
        assert_eq!(fft_length(n), used);
        for window in [Window::Rectangular, Window::Hann] {
            let mut analyzer = SpectrumAnalyzer::new();
            let s = analyzer.amplitude_spectrum(&x, dt, window).unwrap();
            let reference = naive_amplitude(&x[..used], window);
            assert_eq!(s.len(), used / 2 + 1);
            assert_eq!(s.window, window);
            assert_relative_eq!(s.resolution, TAU / (used as f64 * dt), max_relative = 1e-15);
            let scale = reference.iter().fold(0.0_f64, |m, a| m.max(*a));
            for (k, (&got, &want)) in s.amplitude.iter().zip(&reference).enumerate() {
                assert!(
                    (got - want).abs() <= tol::DFT * scale,
                    "n = {n}, {window}, bin {k}: {got} vs {want}"
                );
                assert_relative_eq!(s.omega[k], k as f64 * s.resolution, max_relative = 1e-15);
            }
        }
    }
}

#[test]
fn on_bin_tone_reads_its_amplitude_exactly_and_dc_nyquist_are_not_doubled() {
    let mut analyzer = SpectrumAnalyzer::new();
    for (n, k) in [(1000, 37), (999, 37), (64, 1), (65, 31)] {
        let dt = 0.1;
        // On a bin of the samples the FFT uses (all of them, or all but the last for odd n).
        let used = if n % 2 == 0 { n } else { n - 1 };
        let w = k as f64 * TAU / (used as f64 * dt);
        let x = tone(n, dt, &[(w, 1.7, 0.4)]);
        for window in [Window::Rectangular, Window::Hann] {
            let s = analyzer.amplitude_spectrum(&x, dt, window).unwrap();
            assert!(
                (s.amplitude[k] - 1.7).abs() < tol::ON_BIN,
                "n = {n}, k = {k}, {window}: {}",
                s.amplitude[k]
            );
            assert!((s.omega[k] - w).abs() < 1e-12 * w);
        }
        let paper = analyzer.series_peaks(&x, dt, Procedure::Paper, 1).unwrap();
        assert!((paper[0].frequency - w).abs() < 1e-12 * w);
        assert!((paper[0].amplitude - 1.7).abs() < tol::ON_BIN);
    }
    // A constant reads |c| at DC (not doubled); with the mean kept, Hann shows it at bin 1 too.
    let c = vec![-0.3; 50];
    let s = analyzer
        .amplitude_spectrum(&c, 1.0, Window::Rectangular)
        .unwrap();
    assert!((s.amplitude[0] - 0.3).abs() < 1e-15 && s.amplitude[1].abs() < 1e-15);
    let s = analyzer.amplitude_spectrum(&c, 1.0, Window::Hann).unwrap();
    assert!((s.amplitude[0] - 0.3).abs() < 1e-15 && (s.amplitude[1] - 0.3).abs() < 1e-15);
    // Nyquist (even N): A cos(pi n) reads A at bin N/2, not 2A.
    let x: Vec<f64> = (0..64)
        .map(|k| if k % 2 == 0 { 0.8 } else { -0.8 })
        .collect();
    let s = analyzer
        .amplitude_spectrum(&x, 0.5, Window::Rectangular)
        .unwrap();
    assert!((s.amplitude[32] - 0.8).abs() < 1e-14);
    assert!((s.omega[32] - PI / 0.5).abs() < 1e-12);
}

#[test]
fn parseval_rectangular() {
    // (1/N) sum x^2 = A_0^2 + A_{N/2}^2 (even N only) + (1/2) sum_{0<k<N/2} A_k^2.
    let mut rng = Rng(7);
    let mut analyzer = SpectrumAnalyzer::new();
    for n in [4, 5, 128, 129, 1000, 1001] {
        let x: Vec<f64> = rng.series(n).iter().map(|v| v + 0.25).collect();
        let s = analyzer
            .amplitude_spectrum(&x, 0.01, Window::Rectangular)
            .unwrap();
        // Over the samples the FFT uses (an odd record drops its last), always an even count.
        let used = fft_length(n);
        assert_eq!(used, n - n % 2);
        let mean_square = x[..used].iter().map(|v| v * v).sum::<f64>() / used as f64;
        let last = s.len() - 1;
        let mut sum = s.amplitude[0].powi(2);
        for k in 1..=last {
            let a2 = s.amplitude[k].powi(2);
            sum += if used % 2 == 0 && k == last {
                a2
            } else {
                0.5 * a2
            };
        }
        assert_relative_eq!(sum, mean_square, max_relative = 1e-12);
    }
}

#[test]
fn off_bin_single_tone_accurate_and_paper() {
    let (w, amp) = (1.1734, 0.97);
    let dt = 0.05;
    let n = 4000; // 200 s
    let x = tone(n, dt, &[(w, amp, 0.7)]);
    let mut analyzer = SpectrumAnalyzer::new();
    let bin = TAU / (n as f64 * dt);
    let acc = analyzer
        .series_peaks(&x, dt, Procedure::Accurate, 3)
        .unwrap();
    assert_eq!(acc.len(), 1, "{acc:?}");
    eprintln!(
        "single off-bin tone, T = 200 s: accurate rel errors: frequency {:.2e}, amplitude {:.2e}",
        rel(acc[0].frequency, w),
        rel(acc[0].amplitude, amp)
    );
    assert!(rel(acc[0].frequency, w) < tol::NOISELESS);
    assert!(rel(acc[0].amplitude, amp) < tol::NOISELESS);

    let paper = analyzer.series_peaks(&x, dt, Procedure::Paper, 1).unwrap();
    let err = (paper[0].frequency - w).abs();
    eprintln!(
        "paper: frequency {} (error {:.4} rad/s = {:.3} bin), amplitude {} (error {:.2} %)",
        paper[0].frequency,
        err,
        err / bin,
        paper[0].amplitude,
        100.0 * rel(paper[0].amplitude, amp)
    );
    // A bin frequency within half a bin of the tone: w / bin = 37.35, so bin 37.
    assert!(err <= 0.5 * bin + 1e-12);
    assert!((paper[0].frequency - 37.0 * bin).abs() < 1e-12);
    // Amplitude between the worst-case scalloping A sinc(1/2) = 0.637 A and A.
    assert!(paper[0].amplitude <= amp * 1.001 && paper[0].amplitude >= amp * 2.0 / PI * 0.99);
}

#[test]
fn paper_frequency_error_bounded_by_half_the_bin_spacing_for_many_record_lengths() {
    let w = 1.1734;
    let dt = 0.05;
    let mut analyzer = SpectrumAnalyzer::new();
    let mut worst: f64 = 0.0;
    for n in (1000..=8000).step_by(250) {
        let x = tone(n, dt, &[(w, 1.0, 0.0)]);
        let bin = TAU / (n as f64 * dt);
        let p = analyzer.series_peaks(&x, dt, Procedure::Paper, 1).unwrap();
        let err = (p[0].frequency - w).abs();
        assert!(
            err <= 0.5 * bin + 1e-12,
            "n = {n}: error {err} > half bin {bin}"
        );
        worst = worst.max(err / bin);
        let a = analyzer
            .series_peaks(&x, dt, Procedure::Accurate, 1)
            .unwrap();
        assert!(rel(a[0].frequency, w) < tol::NOISELESS);
    }
    eprintln!("paper: worst frequency error over T = 50..400 s: {worst:.3} bin");
}

#[test]
fn two_off_bin_tones() {
    let dt = 0.05;
    let n = 4000;
    let terms = [(1.1734, 1.0, 0.3), (2.0517, 0.3, -1.1)];
    let x = tone(n, dt, &terms);
    let mut analyzer = SpectrumAnalyzer::new();
    let acc = analyzer
        .series_peaks(&x, dt, Procedure::Accurate, 2)
        .unwrap();
    for (p, &(w, a, _)) in acc.iter().zip(&terms) {
        eprintln!(
            "two tones: accurate rel errors at {w}: frequency {:.2e}, amplitude {:.2e}",
            rel(p.frequency, w),
            rel(p.amplitude, a)
        );
        assert!(rel(p.frequency, w) < tol::NOISELESS);
        assert!(rel(p.amplitude, a) < tol::NOISELESS);
    }
    let bin = TAU / (n as f64 * dt);
    let paper = analyzer.series_peaks(&x, dt, Procedure::Paper, 2).unwrap();
    for (p, &(w, _, _)) in paper.iter().zip(&terms) {
        assert!((p.frequency - w).abs() <= 0.5 * bin + 1e-12, "{p:?}");
    }
}

#[test]
fn weak_second_tone_ratio_one_to_0_05_is_found() {
    let dt = 0.05;
    let n = 4000;
    let terms = [(1.1734, 1.0, 0.0), (1.6123, 0.05, 0.9)];
    let x = tone(n, dt, &terms);
    let mut analyzer = SpectrumAnalyzer::new();
    // Ask for one peak: the weak tone is still fitted jointly, so the strong one is unbiased.
    let one = analyzer
        .series_peaks(&x, dt, Procedure::Accurate, 1)
        .unwrap();
    assert_eq!(one.len(), 1);
    assert!(rel(one[0].frequency, 1.1734) < tol::NOISELESS);
    let two = analyzer
        .series_peaks(&x, dt, Procedure::Accurate, 5)
        .unwrap();
    assert_eq!(two.len(), 2, "{two:?}");
    for (p, &(w, a, _)) in two.iter().zip(&terms) {
        eprintln!(
            "1 : 0.05 tones: accurate rel errors at {w}: frequency {:.2e}, amplitude {:.2e}",
            rel(p.frequency, w),
            rel(p.amplitude, a)
        );
        assert!(rel(p.frequency, w) < tol::NOISELESS);
        assert!(rel(p.amplitude, a) < tol::NOISELESS);
    }
}

#[test]
fn accurate_ignores_a_mean_offset() {
    let dt = 0.05;
    let x: Vec<f64> = tone(3000, dt, &[(0.9, 0.5, 0.2)])
        .iter()
        .map(|v| v + 2.0)
        .collect();
    let mut analyzer = SpectrumAnalyzer::new();
    let p = analyzer
        .series_peaks(&x, dt, Procedure::Accurate, 4)
        .unwrap();
    assert_eq!(p.len(), 1, "{p:?}");
    assert!(rel(p[0].frequency, 0.9) < tol::NOISELESS && rel(p[0].amplitude, 0.5) < tol::NOISELESS);
}

/// Predicted standard deviations (frequency [rad/s], amplitude) of the Hann-weighted
/// least-squares estimates of a tone of amplitude `amp` in white noise of standard deviation
/// `sigma`, N samples every `dt` s, to first order in sigma for separated tones.
///
/// Derivation: the fit minimises sum w_n r_n^2 with w_n = sin^2(pi (n + 1/2) / N) and
/// tau_n = (n - (N-1)/2) dt. Linearised, an estimate p solves sum w d_n (e_n - d_n dp) = 0 for
/// noise e and the model's derivative d_n, so var(dp) = sigma^2 sum w^2 d^2 / (sum w d^2)^2
/// when p decouples from the other parameters (it does here: the grid is symmetric and the
/// tones are separated). For the amplitude along the phase, d_n = cos(w tau_n + phi) with mean
/// square 1/2: var(A) = 2 sigma^2 sum w^2 / (sum w)^2. For the frequency,
/// d_n = -A tau_n sin(w tau_n + phi): var(w) = 2 sigma^2 sum w^2 tau^2 / (A^2 (sum w tau^2)^2).
/// (With w = 1 these are the Cramer-Rao bounds 2 sigma^2 / N and 24 sigma^2 / (A^2 N^3 dt^2).)
fn hann_ls_std(n: usize, dt: f64, amp: f64, sigma: f64) -> (f64, f64) {
    let (mut s1, mut s2, mut t1, mut t2) = (0.0, 0.0, 0.0, 0.0);
    for k in 0..n {
        let w = (PI * (k as f64 + 0.5) / n as f64).sin().powi(2);
        let tau = (k as f64 - (n as f64 - 1.0) / 2.0) * dt;
        s1 += w;
        s2 += w * w;
        t1 += w * tau * tau;
        t2 += w * w * tau * tau;
    }
    let frequency = (2.0 * sigma * sigma * t2 / (amp * amp * t1 * t1)).sqrt();
    let amplitude = (2.0 * sigma * sigma * s2 / (s1 * s1)).sqrt();
    (frequency, amplitude)
}

#[test]
fn noisy_tones_errors_match_the_predicted_least_squares_scatter() {
    // One and two off-bin tones in Gaussian white noise, 40 fixed-seed realisations each. Every
    // error must lie within tol::SIGMAS predicted standard deviations, and the RMS error over
    // the realisations within [0.6, 1.5] of the prediction (chi-square with 40 degrees of
    // freedom: the RMS ratio lies in [0.75, 1.25] with probability 0.98), i.e. the fit is
    // unbiased and as efficient as the weighted least squares it implements.
    let (n, dt) = (4000, 0.05);
    type Tones = Vec<(f64, f64, f64)>;
    // At sigma = 1e-6 the predicted scatter (6e-10 rad/s) is 60 times below the error of the
    // Hann interpolation that starts the fit (3.5e-8 rad/s): only an unbiased fit passes.
    let two = vec![(1.1734, 1.0, 0.3), (2.0517, 0.3, -1.1)];
    let cases: [(&str, Tones, f64); 5] = [
        ("one tone", vec![(1.1734, 1.0, 0.2)], 0.01),
        ("one tone, more noise", vec![(1.1734, 1.0, 0.2)], 0.1),
        ("one tone, little noise", vec![(1.1734, 1.0, 0.2)], 1e-6),
        ("two tones", two.clone(), 0.01),
        ("two tones, little noise", two, 1e-6),
    ];
    let realisations = 40;
    let mut analyzer = SpectrumAnalyzer::new();
    for (seed, (name, terms, sigma)) in cases.into_iter().enumerate() {
        let mut rng = Rng(17 + seed as u64);
        let clean = tone(n, dt, &terms);
        let mut sum_sq = vec![(0.0, 0.0); terms.len()];
        for _ in 0..realisations {
            let x: Vec<f64> = clean.iter().map(|v| v + sigma * rng.gaussian()).collect();
            let p = analyzer
                .series_peaks(&x, dt, Procedure::Accurate, 5)
                .unwrap();
            assert_eq!(p.len(), terms.len(), "{name}: {p:?}");
            for (j, &(w, amp, _)) in terms.iter().enumerate() {
                let (sw, sa) = hann_ls_std(n, dt, amp, sigma);
                let (ew, ea) = (p[j].frequency - w, p[j].amplitude - amp);
                assert!(
                    ew.abs() < tol::SIGMAS * sw && ea.abs() < tol::SIGMAS * sa,
                    "{name}, tone {w}: errors {ew:.2e} rad/s, {ea:.2e} (std {sw:.2e}, {sa:.2e})"
                );
                sum_sq[j].0 += ew * ew;
                sum_sq[j].1 += ea * ea;
            }
        }
        for (j, &(w, amp, _)) in terms.iter().enumerate() {
            let (sw, sa) = hann_ls_std(n, dt, amp, sigma);
            let rms_w = (sum_sq[j].0 / realisations as f64).sqrt();
            let rms_a = (sum_sq[j].1 / realisations as f64).sqrt();
            eprintln!(
                "{name} (sigma {sigma}), tone {w}: RMS errors {rms_w:.2e} rad/s \
                 (predicted {sw:.2e}, ratio {:.2}), {rms_a:.2e} (predicted {sa:.2e}, ratio {:.2})",
                rms_w / sw,
                rms_a / sa
            );
            assert!((0.6..1.5).contains(&(rms_w / sw)), "{name}: frequency");
            assert!((0.6..1.5).contains(&(rms_a / sa)), "{name}: amplitude");
        }
    }
}

#[test]
fn accurate_is_robust_on_awkward_inputs() {
    let mut rng = Rng(11);
    let dt = 0.1;
    let damped: Vec<f64> = (0..2000)
        .map(|k| {
            let t = k as f64 * dt;
            (-0.05 * t).exp() * (1.3 * t).cos()
        })
        .collect();
    let chirp: Vec<f64> = (0..2000)
        .map(|k| {
            let t = k as f64 * dt;
            (0.5 * t + 0.002 * t * t).cos()
        })
        .collect();
    let damped_copy = damped.clone();
    let cases: Vec<(&str, Vec<f64>)> = vec![
        ("four samples", rng.series(4)),
        ("five samples", rng.series(5)),
        ("constant", vec![1.5; 100]),
        ("ramp", (0..100).map(|k| k as f64).collect()),
        ("noise", rng.series(1000)),
        ("damped", damped),
        ("chirp", chirp),
    ];
    let mut analyzer = SpectrumAnalyzer::new();
    for (name, x) in cases {
        for procedure in [Procedure::Paper, Procedure::Accurate] {
            let p = analyzer.series_peaks(&x, dt, procedure, 5).unwrap();
            assert!(p.len() <= 5);
            for q in &p {
                assert!(
                    q.frequency > 0.0 && q.frequency <= PI / dt + 1e-12,
                    "{name}, {procedure}: {q:?}"
                );
                assert!(
                    q.amplitude.is_finite() && q.amplitude >= 0.0,
                    "{name}: {q:?}"
                );
            }
            assert!(
                p.windows(2).all(|w| w[0].amplitude >= w[1].amplitude),
                "{name}"
            );
        }
    }
    // The decaying tone: the decay only broadens the line; the fit stays within a bin of 1.3.
    let p = analyzer
        .series_peaks(&damped_copy, dt, Procedure::Accurate, 1)
        .unwrap();
    assert!((p[0].frequency - 1.3).abs() < TAU / 200.0, "{p:?}");
}

fn trajectory(terms: Vec<Term>, duration: f64, dt: f64) -> Trajectory {
    CosineSeries::new(terms).trajectory(&OutputGrid::new(duration, dt).unwrap())
}

#[test]
fn paper_velocity_and_acceleration_are_omega_and_omega_squared_times_displacement() {
    let traj = trajectory(
        vec![Term {
            frequency: 1.1734,
            amplitude: 0.97,
        }],
        100.0,
        0.05,
    );
    let mut analyzer = SpectrumAnalyzer::new();
    let Peaks {
        displacement,
        velocity,
        acceleration,
    } = analyzer.peaks(&traj, Procedure::Paper, 1).unwrap();
    let (d, v, a) = (displacement[0], velocity[0], acceleration[0]);
    assert!((v.frequency - d.frequency).abs() < 1e-15 && (a.frequency - d.frequency).abs() < 1e-15);
    assert_relative_eq!(v.amplitude, d.frequency * d.amplitude, max_relative = 1e-15);
    assert_relative_eq!(
        a.amplitude,
        d.frequency * d.frequency * d.amplitude,
        max_relative = 1e-15
    );
    // The paper's own arithmetic: 1.17 x 0.97 = 1.13 m/s, 1.17 x 1.13 = 1.32 m/s².
    let p = analyzer
        .peaks(
            &trajectory(
                vec![Term {
                    frequency: 1.17,
                    amplitude: 0.97,
                }],
                // 1.17 rad/s is bin 23 when N dt = 23 * 2 pi / 1.17; N = 12000 samples.
                11999.0 * (23.0 * TAU / 1.17 / 12000.0),
                23.0 * TAU / 1.17 / 12000.0,
            ),
            Procedure::Paper,
            1,
        )
        .unwrap();
    assert!((p.displacement[0].frequency - 1.17).abs() < 1e-9);
    assert!((p.velocity[0].amplitude - 1.1349).abs() < 1e-6);
    assert!((p.acceleration[0].amplitude - 1.17 * 1.1349).abs() < 1e-6);
}

#[test]
fn duffing_like_signal_velocity_and_acceleration_follow_the_derivative() {
    let w = 1.1734;
    let traj = trajectory(
        vec![
            Term {
                frequency: w,
                amplitude: 1.0,
            },
            Term {
                frequency: 3.0 * w,
                amplitude: 0.05,
            },
        ],
        200.0,
        0.05,
    );
    let mut analyzer = SpectrumAnalyzer::new();
    let p = analyzer.peaks(&traj, Procedure::Accurate, 4).unwrap();
    let expect = |peaks: &[Peak], power: i32, what: &str| {
        assert_eq!(peaks.len(), 2, "{what}: {peaks:?}");
        for (p, (f, a)) in peaks.iter().zip([(w, 1.0), (3.0 * w, 0.05)]) {
            let amplitude = a * f.powi(power);
            eprintln!(
                "duffing-like {what} at {f:.4}: rel errors frequency {:.2e}, amplitude {:.2e}",
                rel(p.frequency, f),
                rel(p.amplitude, amplitude)
            );
            assert!(rel(p.frequency, f) < tol::NOISELESS, "{what}: {p:?}");
            assert!(
                rel(p.amplitude, amplitude) < tol::NOISELESS,
                "{what}: {p:?}"
            );
        }
    };
    expect(&p.displacement, 0, "displacement");
    expect(&p.velocity, 1, "velocity");
    expect(&p.acceleration, 2, "acceleration");
}

/// Complete elliptic integral of the first kind K(m) by the arithmetic-geometric mean.
fn ellip_k(m: f64) -> f64 {
    let (mut a, mut b) = (1.0_f64, (1.0 - m).sqrt());
    for _ in 0..40 {
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    PI / (2.0 * a)
}

/// x'' + wn^2 x + eps x^3 = 0 from (x0, 0) by classical RK4 with step h, sampled every
/// `every` steps.
fn duffing_rk4(wn: f64, eps: f64, x0: f64, h: f64, steps: usize, every: usize) -> Vec<[f64; 3]> {
    let f = |x: f64| -wn * wn * x - eps * x * x * x;
    let (mut x, mut v) = (x0, 0.0);
    let mut out = Vec::new();
    for k in 0..=steps {
        if k % every == 0 {
            out.push([x, v, f(x)]);
        }
        let (k1x, k1v) = (v, f(x));
        let (k2x, k2v) = (v + 0.5 * h * k1v, f(x + 0.5 * h * k1x));
        let (k3x, k3v) = (v + 0.5 * h * k2v, f(x + 0.5 * h * k2x));
        let (k4x, k4v) = (v + h * k3v, f(x + h * k3x));
        x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    out
}

#[test]
fn paper_free_case_against_the_fourier_series_of_the_exact_solution() {
    // x = A cn(w0 t, m), w0^2 = wn^2 + eps A^2, m = eps A^2 / (2 w0^2); frequency
    // w = pi w0 / (2 K(m)); cn's Fourier series gives the harmonic amplitudes
    // A (2 pi / (sqrt(m) K)) q^{j+1/2} / (1 + q^{2j+1}) at (2j+1) w, q = exp(-pi K(1-m)/K(m)).
    let (wn, eps, amp) = (1.0_f64, 0.5_f64, 1.0_f64);
    let w0 = (wn * wn + eps * amp * amp).sqrt();
    let m = eps * amp * amp / (2.0 * w0 * w0);
    let (k, kp) = (ellip_k(m), ellip_k(1.0 - m));
    let q = (-PI * kp / k).exp();
    let w = PI * w0 / (2.0 * k);
    let harmonic =
        |j: i32| amp * TAU / (m.sqrt() * k) * q.powf(j as f64 + 0.5) / (1.0 + q.powi(2 * j + 1));
    assert!((w - 1.170781).abs() < 1e-6);

    let (h, every) = (0.005, 10); // output dt = 0.05 s
    let samples = duffing_rk4(wn, eps, amp, h, 40_000, every); // 200 s
    let dt = h * every as f64;
    let mut traj = Trajectory::with_capacity(dt, samples.len());
    for (i, s) in samples.iter().enumerate() {
        traj.push(tlp_surge::solve::Sample {
            t: i as f64 * dt,
            x: s[0],
            v: s[1],
            a: s[2],
        });
    }
    let mut analyzer = SpectrumAnalyzer::new();
    let p = analyzer.peaks(&traj, Procedure::Accurate, 3).unwrap();
    let fundamental = p.displacement[0];
    eprintln!(
        "exact free case: w = {w:.9}, a1 = {:.9}, a3 = {:.3e}; accurate: w = {:.9}, a1 = {:.9}, \
         a3 = {:.3e} at {:.6}",
        harmonic(0),
        harmonic(1),
        fundamental.frequency,
        fundamental.amplitude,
        p.displacement[1].amplitude,
        p.displacement[1].frequency
    );
    eprintln!(
        "RK4 free case: rel errors w {:.1e}, a1 {:.1e}, 3w {:.1e}, a3 {:.1e}, v1 {:.1e}, a1 {:.1e}",
        rel(fundamental.frequency, w),
        rel(fundamental.amplitude, harmonic(0)),
        rel(p.displacement[1].frequency, 3.0 * w),
        rel(p.displacement[1].amplitude, harmonic(1)),
        rel(p.velocity[0].amplitude, w * harmonic(0)),
        rel(p.acceleration[0].amplitude, w * w * harmonic(0)),
    );
    // The RK4 error (h = 0.005 s) limits these: its phase error, about (w h)^4 w / 120 =
    // 1e-11 rad/s, shifts the frequencies (measured 1.8e-11 relative); amplitudes measured
    // 4e-12 (fundamental) and 3e-10 (third harmonic).
    assert!(rel(fundamental.frequency, w) < 5e-11);
    assert!(rel(fundamental.amplitude, harmonic(0)) < 1e-10);
    assert!(rel(p.displacement[1].frequency, 3.0 * w) < 5e-11);
    assert!(rel(p.displacement[1].amplitude, harmonic(1)) < 1e-9);
    assert!(rel(p.velocity[0].amplitude, w * harmonic(0)) < 1e-10);
    assert!(rel(p.acceleration[0].amplitude, w * w * harmonic(0)) < 1e-10);

    // The paper's reading of the same motion over T = 100 s: bin 19 = 1.1938 rad/s (their
    // "1.19 rad/s"), while the exact value is 1.1708.
    let short: Vec<f64> = traj.x[..2000].to_vec();
    let paper = analyzer
        .series_peaks(&short, dt, Procedure::Paper, 1)
        .unwrap();
    eprintln!(
        "rel errors: w {:.2e}, a1 {:.2e}, a3 {:.2e}; paper reading over 100 s: {:?}",
        rel(fundamental.frequency, w),
        rel(fundamental.amplitude, harmonic(0)),
        rel(p.displacement[1].amplitude, harmonic(1)),
        paper[0]
    );
    assert!((paper[0].frequency - 19.0 * TAU / 100.0).abs() < 1e-12);
}

#[test]
fn paper_free_case_sampled_exactly_first_three_harmonics() {
    // The exact solution x = A cn(w0 t, m) sampled every 0.05 s over 200 s (no integrator
    // error). Oracles for its odd harmonics (2j+1) W, j = 0, 1, 2: the frequency
    // W = pi w0 / (2 K(m)) and the nome-series amplitudes
    // A (2 pi / (sqrt(m) K)) q^(j+1/2) / (1 + q^(2j+1)), computed here from a test-local AGM,
    // and cross-checked against a direct projection of the library's elliptic functions over
    // one period (trapezoidal rule on a periodic analytic function: exact to rounding).
    use tlp_surge::solve::exact::ExactFree;
    let (wn, eps, amp) = (1.0_f64, 0.5_f64, 1.0_f64);
    let w0 = (wn * wn + eps * amp * amp).sqrt();
    let m = eps * amp * amp / (2.0 * w0 * w0);
    let (k, kp) = (ellip_k(m), ellip_k(1.0 - m));
    let q = (-PI * kp / k).exp();
    let w = PI * w0 / (2.0 * k);
    let harmonic =
        |j: i32| amp * TAU / (m.sqrt() * k) * q.powf(j as f64 + 0.5) / (1.0 + q.powi(2 * j + 1));
    let exact = ExactFree::new(&tlp_surge::samples::paper_free(), amp).unwrap();
    assert!(rel(exact.frequency(), w) < 1e-14);
    let points = 256;
    let period = TAU / w;
    for j in 0..3 {
        let f = (2 * j + 1) as f64 * w;
        let projection: f64 = (0..points)
            .map(|i| {
                let t = period * i as f64 / points as f64;
                exact.sample(t).x * (f * t).cos()
            })
            .sum::<f64>()
            * 2.0
            / points as f64;
        assert!(
            (projection - harmonic(j)).abs() < 1e-14,
            "harmonic {j}: projection {projection} vs nome series {}",
            harmonic(j)
        );
    }

    let traj = exact.trajectory(&OutputGrid::new(200.0, 0.05).unwrap());
    let mut analyzer = SpectrumAnalyzer::new();
    let p = analyzer.peaks(&traj, Procedure::Accurate, 3).unwrap();
    for (name, peaks, power) in [
        ("x", &p.displacement, 0),
        ("v", &p.velocity, 1),
        ("a", &p.acceleration, 2),
    ] {
        assert_eq!(peaks.len(), 3, "{name}: {peaks:?}");
        for (j, q) in peaks.iter().enumerate() {
            let f = (2 * j + 1) as f64 * w;
            let want = harmonic(j as i32) * f.powi(power);
            eprintln!(
                "exact free case, {name}, harmonic {}: rel errors frequency {:.1e}, amplitude {:.1e}",
                2 * j + 1,
                rel(q.frequency, f),
                rel(q.amplitude, want)
            );
            assert!(
                rel(q.frequency, f) < tol::FREE_FREQUENCY,
                "{name}: {q:?} vs {f}"
            );
            assert!(
                rel(q.amplitude, want) < tol::FREE_AMPLITUDE,
                "{name}: {q:?} vs {want}"
            );
        }
    }
}

#[test]
fn record_length_table_in_the_module_doc() {
    // Bins nearest the exact 1.170781 rad/s, computed independently (Python) for the doc table.
    let w = 1.170781465960041;
    let dt = 0.05;
    let mut analyzer = SpectrumAnalyzer::new();
    for (t, bin_freq) in [
        (50.0, 1.1309733552923256),
        (100.0, 1.1938052083641215),
        (102.0, 1.1703972631020798),
        (200.0, 1.1623892818282235),
        (400.0, 1.1780972450961724),
    ] {
        let n = (t / dt) as usize;
        let x = tone(n, dt, &[(w, 1.0, 0.0)]);
        let p = analyzer.series_peaks(&x, dt, Procedure::Paper, 1).unwrap();
        assert!(
            (p[0].frequency - bin_freq).abs() < 1e-9,
            "T = {t}: {:?}",
            p[0]
        );
    }
}

#[test]
fn bad_input_gives_specific_errors() {
    let mut analyzer = SpectrumAnalyzer::new();
    let good = tone(64, 0.1, &[(1.0, 1.0, 0.0)]);
    let short = [1.0, 2.0, 3.0];
    let err = analyzer
        .amplitude_spectrum(&short, 0.1, Window::Hann)
        .unwrap_err();
    assert!(matches!(
        err,
        SpectralError::TooShort { len: 3, min: 4, .. }
    ));
    assert_eq!(
        err.to_string(),
        "series has 3 samples: at least 4 are needed"
    );

    let mut nan = good.clone();
    nan[5] = f64::NAN;
    let err = analyzer
        .amplitude_spectrum(&nan, 0.1, Window::Rectangular)
        .unwrap_err();
    assert!(
        err.to_string()
            .starts_with("series contains NaN at index 5"),
        "{err}"
    );
    let mut inf = good.clone();
    inf[63] = f64::NEG_INFINITY;
    let err = analyzer
        .series_peaks(&inf, 0.1, Procedure::Accurate, 1)
        .unwrap_err();
    assert!(
        err.to_string()
            .starts_with("series contains -inf at index 63"),
        "{err}"
    );

    for dt in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        let err = analyzer
            .amplitude_spectrum(&good, dt, Window::Hann)
            .unwrap_err();
        assert!(
            matches!(&err, SpectralError::Invalid(p) if p.name == "dt"),
            "{err}"
        );
        assert!(err.to_string().starts_with("invalid dt = "), "{err}");
    }
    let err = analyzer
        .series_peaks(&good, 0.1, Procedure::Paper, 0)
        .unwrap_err();
    assert!(err.to_string().contains("max_peaks"), "{err}");

    let mut traj = trajectory(
        vec![Term {
            frequency: 1.0,
            amplitude: 1.0,
        }],
        10.0,
        0.1,
    );
    traj.v.pop();
    let err = analyzer.peaks(&traj, Procedure::Accurate, 1).unwrap_err();
    assert!(
        matches!(err, SpectralError::LengthMismatch { name: "v", .. }),
        "{err}"
    );
    traj.v.push(0.0);
    traj.a[2] = f64::NAN;
    let err = analyzer.peaks(&traj, Procedure::Paper, 1).unwrap_err();
    assert!(
        err.to_string().starts_with("a contains NaN at index 2"),
        "{err}"
    );
    traj.output_dt = -1.0;
    traj.a[2] = 0.0;
    let err = analyzer.peaks(&traj, Procedure::Accurate, 1).unwrap_err();
    assert!(err.to_string().starts_with("invalid dt = -1"), "{err}");

    assert_eq!(
        "spline".parse::<Procedure>().unwrap_err().to_string(),
        "unknown procedure 'spline': expected 'paper' or 'accurate'"
    );
    assert_eq!("Paper".parse::<Procedure>().unwrap(), Procedure::Paper);
    assert!("hamming".parse::<Window>().is_err());
}

#[test]
fn serde_names() {
    assert_eq!(serde_json::to_string(&Window::Hann).unwrap(), "\"hann\"");
    assert_eq!(
        serde_json::from_str::<Procedure>("\"accurate\"").unwrap(),
        Procedure::Accurate
    );
    let peaks = Peaks {
        displacement: vec![Peak {
            frequency: 1.17,
            amplitude: 0.97,
        }],
        ..Peaks::default()
    };
    let json = serde_json::to_string(&peaks).unwrap();
    assert_eq!(serde_json::from_str::<Peaks>(&json).unwrap(), peaks);
}

#[test]
fn plans_are_reused_across_lengths() {
    let mut rng = Rng(99);
    let (x, y) = (rng.series(1000), rng.series(777));
    let mut analyzer = SpectrumAnalyzer::new();
    let first = analyzer.amplitude_spectrum(&x, 0.1, Window::Hann).unwrap();
    let other = analyzer.amplitude_spectrum(&y, 0.1, Window::Hann).unwrap();
    let again = analyzer.amplitude_spectrum(&x, 0.1, Window::Hann).unwrap();
    assert_eq!(first, again);
    // Plans are kept per FFT length: 777 samples use their first 776 (776 / 2 = 4 x 97).
    assert_eq!(analyzer.cached_lengths(), vec![776, 1000]);
    let fresh = SpectrumAnalyzer::new()
        .amplitude_spectrum(&y, 0.1, Window::Hann)
        .unwrap();
    assert_eq!(other, fresh);
    let rect = analyzer
        .amplitude_spectrum(&x, 0.1, Window::Rectangular)
        .unwrap();
    let rect_fresh = SpectrumAnalyzer::new()
        .amplitude_spectrum(&x, 0.1, Window::Rectangular)
        .unwrap();
    assert_eq!(rect, rect_fresh);
}

#[test]
fn find_peaks_on_a_spectrum() {
    let s = Spectrum {
        omega: (0..8).map(|k| k as f64 * 0.5).collect(),
        amplitude: vec![9.0, 0.1, 0.4, 0.2, 0.2, 0.7, 0.3, 0.5],
        resolution: 0.5,
        window: Window::Rectangular,
    };
    let p = find_peaks(&s, 10);
    let freqs: Vec<f64> = p.iter().map(|p| p.frequency).collect();
    assert_eq!(freqs, vec![2.5, 3.5, 1.0]);
    assert_eq!(find_peaks(&s, 1).len(), 1);
}

proptest! {
    #![proptest_config(ProptestConfig {
        rng_seed: RngSeed::Fixed(2014),
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        ..ProptestConfig::default()
    })]
    #[test]
    fn random_on_bin_tone_amplitude(
        n in 8usize..600,
        kfrac in 0.0f64..1.0,
        amp in 0.01f64..100.0,
        phase in -PI..PI,
        dt in 0.001f64..1.0,
        hann_window in any::<bool>(),
    ) {
        // Bins 1..=top: below Nyquist and, for the Hann window, clear of the
        // negative-frequency image (bin n - k is next to bin k when k = (n - 1) / 2).
        // On a bin of the samples the FFT uses (all but the last one for odd n).
        let used = n - n % 2;
        prop_assert_eq!(fft_length(n), used);
        let top = used / 2 - 1;
        let k = 1 + ((top - 1) as f64 * kfrac).round() as usize;
        let w = k as f64 * TAU / (used as f64 * dt);
        let x = tone(n, dt, &[(w, amp, phase)]);
        let window = if hann_window { Window::Hann } else { Window::Rectangular };
        let mut analyzer = SpectrumAnalyzer::new();
        let s = analyzer.amplitude_spectrum(&x, dt, window).unwrap();
        let read = s.amplitude[k];
        prop_assert!((read - amp).abs() <= 1e-11 * amp, "bin {} read {}", k, read);
        let p = analyzer.series_peaks(&x, dt, Procedure::Paper, 1).unwrap();
        prop_assert!((p[0].frequency - w).abs() <= 1e-9 * w);
    }
}

/// The paper's forced case (wn = 1, eps = 0.5, f = 1, W = 2 rad/s, from rest) by DOP853 over
/// 1000 s at dt = 0.01 s.
fn paper_forced_trajectory() -> Trajectory {
    use tlp_surge::eom::State;
    use tlp_surge::solve::integrate::{integrate, IntegratorConfig, Method};
    let duffing = tlp_surge::samples::paper_forced();
    let config = IntegratorConfig {
        method: Method::Dop853,
        ..IntegratorConfig::default()
    };
    let grid = OutputGrid::new(1000.0, 0.01).unwrap();
    integrate(
        &duffing.equation(),
        State { x: 0.0, v: 0.0 },
        &grid,
        &config,
    )
    .unwrap()
    .trajectory
}

#[test]
fn paper_forced_case_lines_at_their_exact_frequencies() {
    // Undamped, forced from rest: the response is quasi-periodic with lines at n alpha + m W,
    // alpha the perturbed free frequency. Oracles: the forcing line is at W = 2 rad/s and its
    // third harmonic at 3W = 6 rad/s exactly (the forcing is an explicit function of t); every
    // combination tone lies at n alpha + m W exactly, with the same alpha in x, v and a; and
    // v = x', a = v', so a line of amplitude X in x reads omega X in v and omega^2 X in a.
    use tlp_surge::solve::hpm::forced::{HpmForced, RootSearch};
    let duffing = tlp_surge::samples::paper_forced();
    let hpm_alpha = HpmForced::new(&duffing, &RootSearch::for_duffing(&duffing))
        .unwrap()
        .alpha();
    assert!((hpm_alpha - 1.0707).abs() < 1e-3, "HPM alpha {hpm_alpha}");
    let traj = paper_forced_trajectory();
    let dt = traj.output_dt;
    let bin = TAU / (traj.x.len() as f64 * dt);
    let mut analyzer = SpectrumAnalyzer::new();
    let p = analyzer.peaks(&traj, Procedure::Accurate, 16).unwrap();
    let line = |peaks: &[Peak], f: f64| -> Peak {
        *peaks
            .iter()
            .find(|q| (q.frequency - f).abs() < 0.5 * bin)
            .unwrap_or_else(|| panic!("no line near {f} rad/s in {peaks:?}"))
    };
    // alpha: the strongest line other than W, in the displacement.
    let alpha = p
        .displacement
        .iter()
        .find(|q| (q.frequency - 2.0).abs() > bin)
        .unwrap()
        .frequency;
    assert!(
        rel(alpha, hpm_alpha) < 0.02,
        "alpha {alpha} vs HPM {hpm_alpha}"
    );
    for (name, series, peaks, power) in [
        ("x", &traj.x, &p.displacement, 0),
        ("v", &traj.v, &p.velocity, 1),
        ("a", &traj.a, &p.acceleration, 2),
    ] {
        assert!(peaks.len() >= 10, "{name}: {peaks:?}");
        let mean = series.iter().sum::<f64>() / series.len() as f64;
        let swing = series.iter().fold(0.0_f64, |m, v| m.max((v - mean).abs()));
        for q in peaks.iter() {
            // No spurious component near DC, and no amplitude beyond the motion's own swing.
            assert!(q.frequency > bin, "{name}: near-DC peak {q:?}");
            assert!(
                q.amplitude <= swing,
                "{name}: {q:?} exceeds the swing {swing}"
            );
        }
        for (f, what) in [(2.0, "W"), (6.0, "3W")] {
            let q = line(peaks, f);
            eprintln!(
                "forced {name}, {what}: {:.12} rad/s (rel error {:.1e}), amplitude {:.6e}",
                q.frequency,
                rel(q.frequency, f),
                q.amplitude
            );
            assert!(
                rel(q.frequency, f) < tol::FORCED_LINE,
                "{name}, {what}: {q:?}"
            );
        }
        // Combination tones at their own frequencies (2 alpha - W ~ 0.13 rad/s is not taken
        // for DC), with the alpha of the displacement.
        for (na, nw) in [
            (1, 0),
            (2, -1),
            (-1, 2),
            (-3, 2),
            (2, 1),
            (3, 0),
            (1, 2),
            (5, -2),
            (-4, 3),
            (4, -1),
        ] {
            let f = na as f64 * alpha + nw as f64 * 2.0;
            let q = line(peaks, f);
            eprintln!(
                "forced {name}, {na} alpha + {nw} W: error {:.1e} bin, amplitude {:.3e}",
                (q.frequency - f) / bin,
                q.amplitude
            );
            assert!(
                rel(q.frequency, f) < tol::COMBINATION,
                "{name}: {na} alpha + {nw} W = {f}: {q:?} (rel {:.1e})",
                rel(q.frequency, f)
            );
            // The derivative relation, to the integrator's accuracy.
            let d = line(&p.displacement, f);
            assert!(
                rel(q.amplitude, d.amplitude * f.powi(power)) < 1e-6,
                "{name}: {q:?} vs displacement {d:?}"
            );
        }
    }
}
