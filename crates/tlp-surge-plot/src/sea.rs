//! Figures of an irregular-sea run: spectra, record excerpts, response histories and spectra.
//!
//! Plain columns in, [`Figure`]s out (this crate knows nothing of the library's types).
//!
//! ```
//! use tlp_surge_plot::sea::{history, spectrum};
//! let w = [0.4, 0.6, 0.8];
//! let fig = spectrum("Wave spectrum", "S [m² s/rad]", &w, &[("target", &[0.5, 3.0, 1.0][..])])?;
//! assert!(tlp_surge_plot::render_svg(&fig)?.contains("Wave spectrum"));
//! let h = history("Surge", "x [m]", &[0.0, 1.0], &[("surge", &[0.1, 0.2][..])])?;
//! assert_eq!(h.series.len(), 1);
//! # Ok::<(), tlp_surge_plot::PlotError>(())
//! ```

use crate::{Color, Figure, LineStyle, PlotError, Scale, Series, FALLBACK_COLORS};

fn color(i: usize) -> Color {
    FALLBACK_COLORS[i % FALLBACK_COLORS.len()]
}

/// Time histories sharing the time axis t [s].
///
/// # Errors
/// [`PlotError::LengthMismatch`] when a series' length differs from `t`'s.
pub fn history(
    title: &str,
    y_label: &str,
    t: &[f64],
    series: &[(&str, &[f64])],
) -> Result<Figure, PlotError> {
    let mut fig = Figure::new(title, "time [s]", y_label);
    for (i, (label, y)) in series.iter().enumerate() {
        fig = fig.with_series(Series::from_columns(
            *label,
            color(i),
            LineStyle::Solid,
            t,
            y,
        )?);
    }
    Ok(fig)
}

/// One-sided spectra against ω [rad/s] on a log y axis (zeros are skipped by the log axis).
///
/// # Errors
/// [`PlotError::LengthMismatch`] when a series' length differs from `omega`'s.
pub fn spectrum(
    title: &str,
    y_label: &str,
    omega: &[f64],
    series: &[(&str, &[f64])],
) -> Result<Figure, PlotError> {
    let mut fig = Figure::new(title, "frequency ω [rad/s]", y_label).with_y_scale(Scale::Log10);
    for (i, (label, y)) in series.iter().enumerate() {
        fig = fig.with_series(Series::from_columns(
            *label,
            color(i),
            LineStyle::Solid,
            omega,
            y,
        )?);
    }
    Ok(fig)
}
