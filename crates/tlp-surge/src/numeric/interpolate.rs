//! Linear interpolation in a table, zero outside it: the drift coefficients T(ω) of
//! [`crate::sea::DriftTable`] and the tabulated densities of [`crate::sea::Components::from_table`]
//! (the stress PSDs of the fatigue tests and benchmarks) are read with it, and the
//! potential-flow coefficient tables ([`crate::planar`]) find their interval with [`bracket`].

/// The interval of `x` in the increasing table `xs` (at least two points): (i, t) with
/// x = xs[i] + t (xs[i + 1] − xs[i]); t is in [0, 1] for x inside [xs[0], xs[last]].
///
/// ```
/// use tlp_surge::numeric::interpolate::bracket;
/// assert_eq!(bracket(&[0.0, 1.0, 3.0], 2.0), (1, 0.5));
/// assert_eq!(bracket(&[0.0, 1.0, 3.0], 3.0), (1, 1.0));
/// ```
#[inline]
pub fn bracket(xs: &[f64], x: f64) -> (usize, f64) {
    let i = xs.partition_point(|&v| v <= x).clamp(1, xs.len() - 1) - 1;
    (i, (x - xs[i]) / (xs[i + 1] - xs[i]))
}

/// y(x) by linear interpolation between the table's points `(xs[i], ys[i])`, 0 outside
/// [xs[0], xs[last]].
///
/// `xs` must be increasing and as long as `ys`, with at least two points (the callers'
/// constructors check it).
///
/// ```
/// use tlp_surge::numeric::interpolate::linear;
/// let (x, y) = ([0.0, 1.0, 3.0], [0.0, 2.0, 0.0]);
/// assert_eq!(linear(&x, &y, 0.5), 1.0);
/// assert_eq!(linear(&x, &y, 2.0), 1.0);
/// assert_eq!(linear(&x, &y, 3.5), 0.0);
/// ```
#[inline]
pub fn linear(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    if x < xs[0] || x > xs[xs.len() - 1] {
        return 0.0;
    }
    let (i, t) = bracket(xs, x);
    ys[i] + t * (ys[i + 1] - ys[i])
}
