//! Errors of figure rendering.

/// An axis of a figure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The horizontal axis.
    X,
    /// The vertical axis.
    Y,
}

impl std::fmt::Display for Axis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Axis::X => "x",
            Axis::Y => "y",
        })
    }
}

/// Why a figure could not be rendered.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// No series has any point.
    #[error("figure \"{title}\" has nothing to draw: no series with points")]
    Empty {
        /// The figure title.
        title: String,
    },
    /// A data point has a NaN or infinite coordinate (non-finite data are rejected, not
    /// skipped: a diverged solver must not produce a plausible-looking figure).
    #[error("series \"{series}\" point {index} is not finite: ({x}, {y})")]
    NonFinite {
        /// The series label.
        series: String,
        /// The index of the point in the series.
        index: usize,
        /// Its x coordinate.
        x: f64,
        /// Its y coordinate.
        y: f64,
    },
    /// A marker position is NaN or infinite.
    #[error("marker \"{label}\" position x = {x} is not finite")]
    NonFiniteMarker {
        /// The marker label.
        label: String,
        /// Its position.
        x: f64,
    },
    /// Two columns given to [`Series::from_columns`](crate::Series::from_columns) differ in
    /// length.
    #[error("series \"{series}\": x has {x_len} values but y has {y_len}")]
    LengthMismatch {
        /// The series label.
        series: String,
        /// Length of the x column.
        x_len: usize,
        /// Length of the y column.
        y_len: usize,
    },
    /// An explicit range is not finite or not increasing.
    #[error("invalid {axis} range ({min}, {max}): bounds must be finite with min < max")]
    InvalidRange {
        /// Which axis.
        axis: Axis,
        /// The lower bound given.
        min: f64,
        /// The upper bound given.
        max: f64,
    },
    /// An explicit y range of a log axis has a bound <= 0.
    #[error("invalid y range ({min}, {max}) on a log10 axis: both bounds must be > 0")]
    NonPositiveLogRange {
        /// The lower bound given.
        min: f64,
        /// The upper bound given.
        max: f64,
    },
    /// A log axis without an explicit y range, but no point has y > 0.
    #[error(
        "no point with y > 0 to show on the log10 y axis (largest y = {max_y} in series \"{series}\")"
    )]
    NoPositiveData {
        /// The series holding the largest y.
        series: String,
        /// The largest y of all series.
        max_y: f64,
    },
    /// The width or height is out of range.
    #[error(
        "invalid figure size {width} x {height} px: width must be in 200..=8192 and height in 150..=8192"
    )]
    InvalidSize {
        /// The width given.
        width: u32,
        /// The height given.
        height: u32,
    },
    /// The scale of [`render_png_scaled`](crate::render_png_scaled) is out of range.
    #[error("invalid PNG scale {scale}: must be a finite number in 0.25..=8")]
    InvalidScale {
        /// The scale given.
        scale: f64,
    },
    /// The bundled font could not be loaded (a build problem, not a user error).

    #[error("the bundled font could not be registered")]
    Font,
    /// The plotters drawing backend failed.
    #[error("drawing failed: {0}")]
    Backend(String),
    /// PNG encoding failed.
    #[error("PNG encoding failed: {0}")]
    Png(String),
}
