//! The time stepping both record simulators use: the surge model ([`super::SeaSimulator`]) and
//! the planar surge-heave-pitch model ([`crate::planar`]'s `PlanarSimulator`).
//!
//! Every wave quantity of a record is synthesised on the grid of Δt/2 (the fine grid, n2
//! samples, periodic), so each stage of the classical RK4 step of Δt falls on a grid point:
//! the step from fine index j reads the forcing at j (stage 1), j + 1 (stages 2 and 3) and
//! j + 2 (stage 4), all modulo n2. The start-up window of `n_tr` steps before the record ends
//! at index 0 ([`startup_index`]), so the window uses the record's own (periodic) waves.
//!
//! [`rk4_step`] is the step for any number of degrees of freedom; each model supplies its
//! acceleration (and, through the stage number, any auxiliary states it steps alongside, as
//! the planar model's radiation memory). The arithmetic is the textbook sequence, the same for
//! every model: q_{s+1} = q_1 + h_s v_s, v_{s+1} = v_1 + h_s a_s with h = Δt/2, Δt/2, Δt, then
//! q ← q_1 + Δt/6 (v_1 + 2 v_2 + 2 v_3 + v_4), v ← v_1 + Δt/6 (a_1 + 2 a_2 + 2 a_3 + a_4).

/// How a record simulator steps its equation of motion and where its output samples come from.
///
/// Both are the classical RK4 on forcing synthesised exactly (by inverse FFT) at every stage's
/// time; they differ in the step and in how the samples between step ends are formed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[non_exhaustive]
pub enum Stepping {
    /// RK4 steps of the output step Δt on forcing synthesised at Δt/2: every output sample is a
    /// step end. The reference; the default of the single-record commands (`sea`, `extremes`).
    #[default]
    OutputStep,
    /// RK4 steps of 2Δt on forcing synthesised at the output step Δt (half the steps, half the
    /// FFT length): even output samples are step ends, odd ones the cubic Hermite interpolant
    /// of the step's end states at its midpoint, q_m = (q₀ + q₁)/2 + 2Δt (q₀' − q₁')/8 and
    /// q'_m = (q₀' + q₁')/2 + 2Δt (q₀'' − q₁'')/8 (q'' at a step end is the next step's
    /// stage-1 acceleration, already evaluated). The default of `fatigue`; its accuracy
    /// against [`Stepping::OutputStep`] at half the step is in the surge module's doc.
    DoubleStep,
}

impl Stepping {
    /// The names the CLI and case files use: `output-step`, `double-step`.
    pub fn name(self) -> &'static str {
        match self {
            Stepping::OutputStep => "output-step",
            Stepping::DoubleStep => "double-step",
        }
    }
    /// The forcing grid's refinement of the output grid (2 or 1).
    pub fn refinement(self) -> usize {
        match self {
            Stepping::OutputStep => 2,
            Stepping::DoubleStep => 1,
        }
    }
}

impl std::str::FromStr for Stepping {
    type Err = super::SeaError;
    fn from_str(s: &str) -> Result<Self, super::SeaError> {
        match s.trim() {
            "output-step" => Ok(Stepping::OutputStep),
            "double-step" => Ok(Stepping::DoubleStep),
            other => Err(super::SeaError::UnknownName {
                what: "stepping",
                given: other.to_string(),
                expected: "output-step or double-step",
            }),
        }
    }
}

/// The midpoint of the cubic Hermite interpolant on an interval of length `h` between values
/// `p0`, `p1` with slopes `d0`, `d1`: (p0 + p1)/2 + h (d0 − d1)/8.
///
/// ```
/// use tlp_surge::sea::stepping::hermite_midpoint;
/// // exact for cubics: p(t) = t³ on [0, 2] → p(1) = 1
/// assert_eq!(hermite_midpoint(0.0, 8.0, 0.0, 12.0, 2.0), 1.0);
/// ```
#[inline(always)]
pub fn hermite_midpoint(p0: f64, p1: f64, d0: f64, d1: f64, h: f64) -> f64 {
    0.5 * (p0 + p1) + 0.125 * h * (d0 - d1)
}

/// The fine-grid index at which a start-up window of `n_tr` steps (2 fine samples each) must
/// start for it to end at index 0 of a periodic grid of `n2` samples.
///
/// ```
/// use tlp_surge::sea::stepping::startup_index;
/// assert_eq!(startup_index(0, 10), 0);
/// assert_eq!(startup_index(3, 10), 4); // 4 + 3 × 2 = 10 ≡ 0
/// assert_eq!(startup_index(7, 10), 6); // 6 + 14 = 20 ≡ 0
/// ```
pub fn startup_index(n_tr: usize, n2: usize) -> usize {
    (n2 - (2 * n_tr) % n2) % n2
}

/// One classical RK4 step of q'' = a(t, q, q') of length `dt` [s] from fine index `j` of a
/// periodic forcing grid of `n2` samples at spacing `dt`/2, updating `q` and `v` in place.
///
/// `first(index, q, v)` is the acceleration of stage 1 (the step's starting state, at fine
/// index j) and `accel(stage, index, q, v)` that of stage `stage` (1 to 3) from the state
/// (q, v) of that stage and the forcing at fine index `index` (j + 1, j + 1, j + 2 modulo n2);
/// `None` stops the step (and leaves `q`, `v` unchanged). (Stage 1 has its own callback: a
/// model usually has parts of it already, from the output sample it just wrote.)
///
/// ```
/// use tlp_surge::sea::stepping::rk4_step;
/// // x'' = -x from x = 1, x' = 0: after one step of 0.1 s, x = cos 0.1 to O(dt⁵).
/// let (mut q, mut v) = ([1.0], [0.0]);
/// rk4_step(0, 4, 0.1, &mut q, &mut v, |_, q, _| Some([-q[0]]), |_, _, q, _| Some([-q[0]]))
///     .unwrap();
/// assert!((q[0] - 0.1f64.cos()).abs() < 1e-7 && (v[0] + 0.1f64.sin()).abs() < 1e-7);
/// ```
#[inline(always)]
pub fn rk4_step<const D: usize>(
    j: usize,
    n2: usize,
    dt: f64,
    q: &mut [f64; D],
    v: &mut [f64; D],
    first: impl FnOnce(usize, &[f64; D], &[f64; D]) -> Option<[f64; D]>,
    mut accel: impl FnMut(usize, usize, &[f64; D], &[f64; D]) -> Option<[f64; D]>,
) -> Option<()> {
    let j1 = (j + 1) % n2;
    let j2 = (j + 2) % n2;
    let (q1, v1) = (*q, *v);
    let lin = |x: &[f64; D], d: &[f64; D], h: f64| -> [f64; D] {
        std::array::from_fn(|i| x[i] + h * d[i])
    };
    let a1 = first(j, &q1, &v1)?;
    let q2 = lin(&q1, &v1, 0.5 * dt);
    let v2 = lin(&v1, &a1, 0.5 * dt);
    let a2 = accel(1, j1, &q2, &v2)?;
    let q3 = lin(&q1, &v2, 0.5 * dt);
    let v3 = lin(&v1, &a2, 0.5 * dt);
    let a3 = accel(2, j1, &q3, &v3)?;
    let q4 = lin(&q1, &v3, dt);
    let v4 = lin(&v1, &a3, dt);
    let a4 = accel(3, j2, &q4, &v4)?;
    for d in 0..D {
        q[d] = q1[d] + dt / 6.0 * (v1[d] + 2.0 * v2[d] + 2.0 * v3[d] + v4[d]);
        v[d] = v1[d] + dt / 6.0 * (a1[d] + 2.0 * a2[d] + 2.0 * a3[d] + a4[d]);
    }
    Some(())
}
