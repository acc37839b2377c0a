//! Frequency-response figures: the curve with stable branches solid and unstable ones dashed,
//! folds, the peak, the backbone and sweep points; and the Floquet multipliers along the curve.
//!
//! Plain data in ([`FrcData`]), [`Figure`]s out; the caller renders them with
//! [`crate::render_svg`] / [`crate::render_png`].

use crate::color::Color;
use crate::figure::{Figure, Legend, LineStyle, Marker, Series};

/// Colour of the curve (Okabe-Ito blue).
pub const CURVE_COLOR: Color = Color(0, 114, 178);
/// Colour of the folds (Okabe-Ito vermillion).
pub const FOLD_COLOR: Color = Color(213, 94, 0);
/// Colour of the peak (black).
pub const PEAK_COLOR: Color = Color(0, 0, 0);
/// Colour of the backbone (Okabe-Ito bluish green).
pub const BACKBONE_COLOR: Color = Color(0, 158, 115);
/// Colour of the up-sweep points (Okabe-Ito orange).
pub const SWEEP_UP_COLOR: Color = Color(230, 159, 0);
/// Colour of the down-sweep points (Okabe-Ito reddish purple).
pub const SWEEP_DOWN_COLOR: Color = Color(204, 121, 167);

/// One point of a curve: frequency [rad/s], value, and whether the response there is stable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurveSample {
    /// Forcing frequency [rad/s].
    pub omega: f64,
    /// The plotted value (an amplitude [m], or a multiplier modulus).
    pub value: f64,
    /// Stable response.
    pub stable: bool,
}

/// What an FRC figure shows. Points are (W [rad/s], amplitude [m]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FrcData {
    /// Title.
    pub title: String,
    /// y-axis label with its unit.
    pub y_label: String,
    /// The continuation curve in order.
    pub curve: Vec<CurveSample>,
    /// Folds.
    pub folds: Vec<(f64, f64)>,
    /// The peak, when shown.
    pub peak: Option<(f64, f64)>,
    /// The backbone (free frequency, amplitude).
    pub backbone: Vec<(f64, f64)>,
    /// Up-sweep steady states.
    pub sweep_up: Vec<(f64, f64)>,
    /// Down-sweep steady states.
    pub sweep_down: Vec<(f64, f64)>,
}

/// The curve split into runs of equal stability, each run sharing its end points with its
/// neighbours so the line is unbroken; labelled once per kind.
pub(crate) fn stability_runs(curve: &[CurveSample], color: Color, what: &str) -> Vec<Series> {
    let mut out: Vec<Series> = Vec::new();
    let (mut stable_done, mut unstable_done) = (false, false);
    let mut i = 0;
    while i < curve.len() {
        let kind = curve[i].stable;
        let mut j = i;
        while j + 1 < curve.len() && curve[j + 1].stable == kind {
            j += 1;
        }
        let end = (j + 1).min(curve.len() - 1);
        let pts: Vec<(f64, f64)> = curve[i..=end].iter().map(|p| (p.omega, p.value)).collect();
        let (style, label) = if kind {
            let l = if stable_done {
                String::new()
            } else {
                format!("{what} stable")
            };
            stable_done = true;
            (LineStyle::Solid, l)
        } else {
            let l = if unstable_done {
                String::new()
            } else {
                format!("{what} unstable")
            };
            unstable_done = true;
            (LineStyle::Dashed, l)
        };
        out.push(Series::new(label, color, style, pts));
        i = j + 1;
    }
    out
}

/// The FRC figure: stable solid, unstable dashed, folds and peak as points with vertical markers,
/// the backbone dotted, sweep points as hollow rings beneath the curve (its line styles show
/// through them; the legend says so). The legend goes inside where it hides nothing, else
/// right of the plot ([`Legend::InsideOrRight`]).
///
/// ```
/// use tlp_surge_plot::frc::{frc_figure, CurveSample, FrcData};
/// let data = FrcData {
///     title: "FRC".into(),
///     y_label: "max|x| [m]".into(),
///     curve: vec![
///         CurveSample { omega: 1.0, value: 1.0, stable: true },
///         CurveSample { omega: 1.2, value: 2.0, stable: false },
///     ],
///     folds: vec![(1.2, 2.0)],
///     ..Default::default()
/// };
/// let fig = frc_figure(&data);
/// assert_eq!(fig.series.len(), 3); // stable run, unstable run, folds
/// assert!(tlp_surge_plot::render_svg(&fig).unwrap().contains("unstable"));
/// ```
pub fn frc_figure(d: &FrcData) -> Figure {
    let mut fig = Figure::new(&d.title, "forcing frequency W [rad/s]", &d.y_label)
        .with_legend(Legend::InsideOrRight);
    // sweep points first, so the curve is drawn over them, as hollow rings, through which the
    // curve's solid or dashed line shows; thinned to about SWEEP_MARKS across the range, or
    // their rings would still form a band along the curve
    let span = d
        .curve
        .iter()
        .map(|p| p.omega)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), w| {
            (lo.min(w), hi.max(w))
        });
    let min_step = if span.1 > span.0 {
        (span.1 - span.0) / SWEEP_MARKS
    } else {
        0.0
    };
    if !d.sweep_up.is_empty() {
        fig = fig.with_series(Series::new(
            SWEEP_UP_LABEL,
            SWEEP_UP_COLOR,
            LineStyle::Rings,
            thinned(&d.sweep_up, min_step),
        ));
    }
    if !d.sweep_down.is_empty() {
        fig = fig.with_series(Series::new(
            SWEEP_DOWN_LABEL,
            SWEEP_DOWN_COLOR,
            LineStyle::Rings,
            thinned(&d.sweep_down, min_step),
        ));
    }
    for s in stability_runs(&d.curve, CURVE_COLOR, "HB") {
        fig = fig.with_series(s);
    }
    if !d.backbone.is_empty() {
        fig = fig.with_series(Series::new(
            "backbone",
            BACKBONE_COLOR,
            LineStyle::Dotted,
            d.backbone.iter().copied(),
        ));
    }
    if !d.folds.is_empty() {
        fig = fig.with_series(Series::new(
            "folds",
            FOLD_COLOR,
            LineStyle::Points,
            d.folds.iter().copied(),
        ));
        for (k, (w, _)) in d.folds.iter().enumerate() {
            fig = fig.with_marker(Marker::new(*w, format!("fold {}", k + 1)));
        }
    }
    if let Some(p) = d.peak {
        fig = fig.with_series(Series::new("peak", PEAK_COLOR, LineStyle::Points, [p]));
        fig = fig.with_marker(Marker::new(p.0, "peak"));
    }
    // the x range is the curve's (the backbone may run further)
    if let (Some(lo), Some(hi)) = (
        d.curve.iter().map(|p| p.omega).reduce(f64::min),
        d.curve.iter().map(|p| p.omega).reduce(f64::max),
    ) {
        if hi > lo {
            fig = fig.with_x_range(lo, hi);
        }
    }
    fig
}

/// Legend entry of the up-sweep in [`frc_figure`].
pub const SWEEP_UP_LABEL: &str = "up-sweep (under the curve)";
/// Legend entry of the down-sweep in [`frc_figure`].
pub const SWEEP_DOWN_LABEL: &str = "down-sweep (under the curve)";

/// Markers per frequency range of a sweep in [`frc_figure`].
const SWEEP_MARKS: f64 = 24.0;

/// The points at least `min_step` apart in omega from the previous one kept (the first kept).
fn thinned(points: &[(f64, f64)], min_step: f64) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for &p in points {
        if out.last().map_or(true, |q| (p.0 - q.0).abs() >= min_step) {
            out.push(p);
        }
    }
    out
}

/// The multipliers figure: |mu| of both multipliers along the curve (stable solid, unstable
/// dashed) and the stability limit |mu| = 1; a complex pair has equal moduli (one line).
///
/// `mu1` and `mu2` are the curve samples of the larger and the smaller modulus.
pub fn multipliers_figure(
    title: &str,
    mu1: &[CurveSample],
    mu2: &[CurveSample],
    folds: &[f64],
) -> Figure {
    let mut fig = Figure::new(
        title,
        "forcing frequency W [rad/s]",
        "Floquet multiplier |mu| [-]",
    );
    // |mu2| first: where the multipliers are a complex pair their moduli are equal, and |mu1|
    // is drawn on top
    // ... and the legend says so, or the |mu2| entry would name a line nobody sees
    let equal = mu1
        .iter()
        .zip(mu2)
        .any(|(a, b)| (a.value - b.value).abs() <= 1e-9 * a.value.abs());
    for mut s in stability_runs(mu2, BACKBONE_COLOR, "|mu2|") {
        if equal && s.style == LineStyle::Solid && !s.label.is_empty() {
            s.label.push_str(", under |mu1|");
        }
        fig = fig.with_series(s);
    }
    for s in stability_runs(mu1, CURVE_COLOR, "|mu1|") {
        fig = fig.with_series(s);
    }
    if let (Some(lo), Some(hi)) = (
        mu1.iter().map(|p| p.omega).reduce(f64::min),
        mu1.iter().map(|p| p.omega).reduce(f64::max),
    ) {
        fig = fig.with_series(Series::new(
            "|mu| = 1",
            Color::DARK_GREY,
            LineStyle::Dotted,
            [(lo, 1.0), (hi, 1.0)],
        ));
    }
    for (k, w) in folds.iter().enumerate() {
        fig = fig.with_marker(Marker::new(*w, format!("fold {}", k + 1)));
    }
    fig
}
