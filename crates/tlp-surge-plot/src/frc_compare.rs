//! Several frequency-response curves in one figure (e.g. one platform with two tendon models):
//! each curve in its own colour, stable solid and unstable dashed, its backbone dotted in the
//! same colour; the folds and the peaks of all curves as points.

use crate::color::Color;
use crate::figure::{Figure, LineStyle, Series};
use crate::frc::{stability_runs, FrcData, FOLD_COLOR, PEAK_COLOR};

/// One curve of a comparison: its legend name, its colour and its data (the `title` and
/// `y_label` of the data are not used; sweep points are not drawn).
#[derive(Debug, Clone, PartialEq)]
pub struct NamedCurve<'a> {
    /// Legend name, e.g. "cubic (paper) tendons".
    pub name: &'a str,
    /// Colour of the curve and of its backbone.
    pub color: Color,
    /// The curve, folds, peak and backbone.
    pub data: &'a FrcData,
}

/// The comparison figure: for each curve its stable runs (solid, "NAME stable"), unstable runs
/// (dashed, "NAME unstable") and backbone (dotted, "NAME backbone"); then one point series
/// "folds" and one "peaks" over all curves. The x range is the union of the curves' ranges.
///
/// ```
/// use tlp_surge_plot::frc::{CurveSample, FrcData};
/// use tlp_surge_plot::frc_compare::{frc_comparison_figure, NamedCurve};
/// use tlp_surge_plot::Color;
/// let a = FrcData {
///     curve: vec![
///         CurveSample { omega: 1.0, value: 1.0, stable: true },
///         CurveSample { omega: 1.2, value: 2.0, stable: false },
///     ],
///     folds: vec![(1.2, 2.0)],
///     peak: Some((1.2, 2.0)),
///     ..Default::default()
/// };
/// let b = FrcData { backbone: vec![(1.0, 0.5), (1.1, 1.5)], ..a.clone() };
/// let fig = frc_comparison_figure(
///     "two models",
///     "max|x| [m]",
///     &[
///         NamedCurve { name: "A", color: Color(0, 114, 178), data: &a },
///         NamedCurve { name: "B", color: Color(204, 121, 167), data: &b },
///     ],
/// );
/// // A: stable, unstable; B: stable, unstable, backbone; folds; peaks
/// assert_eq!(fig.series.len(), 7);
/// assert_eq!(fig.series[5].points.len(), 2); // both curves' folds
/// assert!(tlp_surge_plot::render_svg(&fig).unwrap().contains("B backbone"));
/// ```
pub fn frc_comparison_figure(title: &str, y_label: &str, curves: &[NamedCurve<'_>]) -> Figure {
    let mut fig = Figure::new(title, "forcing frequency W [rad/s]", y_label);
    let mut folds = Vec::new();
    let mut peaks = Vec::new();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for c in curves {
        for s in stability_runs(&c.data.curve, c.color, c.name) {
            fig = fig.with_series(s);
        }
        if !c.data.backbone.is_empty() {
            fig = fig.with_series(Series::new(
                format!("{} backbone", c.name),
                c.color,
                LineStyle::Dotted,
                c.data.backbone.iter().copied(),
            ));
        }
        folds.extend(c.data.folds.iter().copied());
        peaks.extend(c.data.peak);
        for p in &c.data.curve {
            lo = lo.min(p.omega);
            hi = hi.max(p.omega);
        }
    }
    if !folds.is_empty() {
        fig = fig.with_series(Series::new("folds", FOLD_COLOR, LineStyle::Points, folds));
    }
    if !peaks.is_empty() {
        fig = fig.with_series(Series::new("peaks", PEAK_COLOR, LineStyle::Points, peaks));
    }
    if hi > lo {
        fig = fig.with_x_range(lo, hi);
    }
    fig
}
