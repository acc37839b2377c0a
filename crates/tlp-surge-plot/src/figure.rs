//! The figure description: plain data, no drawing.

use crate::color::{method_color, Color};
use crate::error::PlotError;

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum LineStyle {
    /// A continuous 2 px line through the points.
    #[default]
    Solid,
    /// A dashed 2 px line (10 px dashes, 6 px gaps).
    Dashed,
    /// A dotted 2 px line (3 px dots, 4 px gaps).
    Dotted,
    /// One filled circle (radius 4 px) per point, no line.
    Points,
    /// One hollow circle (radius 5 px, 2 px ring) per point, no line: for points drawn
    /// beneath a curve whose line style must stay visible through them (time-domain sweeps
    /// under a frequency-response curve).
    Rings,
    /// A vertical 2 px line from the base to each point, topped by a dot: for spectral peaks.
    /// The base is y = 0 on a linear axis (clamped into the visible range) and the bottom of
    /// the axis on a log axis.
    Stems,
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum Legend {
    /// Inside the plot area, at the place (corners first, upper right preferred) that covers
    /// the fewest drawn data pixels and marker lines.
    #[default]
    Inside,
    /// Inside the plot area where it covers no data and no marker line; when every place
    /// inside covers something, in a column right of the plot area (the plot narrows to
    /// make room), unless that would leave the plot less than half the figure's width.
    InsideOrRight,
}

/// The scale of the y axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum Scale {
    /// A linear axis.
    #[default]
    Linear,
    /// A base-10 logarithmic axis; points with y <= 0 are skipped (a line is broken there).
    Log10,
}

/// One labelled data series.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend text; an empty label keeps the series out of the legend.
    pub label: String,
    /// The colour; see [`method_color`] for the fixed per-method colours.
    pub color: Color,
    /// How the points are drawn.
    pub style: LineStyle,
    /// The points `(x, y)` in the units of the figure's axis labels. Every coordinate must be
    /// finite (see [`PlotError::NonFinite`]).
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A series from its parts.
    ///
    /// ```
    /// use tlp_surge_plot::{Color, LineStyle, Series};
    /// let s = Series::new("rk4", Color(86, 180, 233), LineStyle::Dashed, [(0.0, 1.0), (1.0, 0.5)]);
    /// assert_eq!(s.points.len(), 2);
    /// ```
    pub fn new(
        label: impl Into<String>,
        color: Color,
        style: LineStyle,
        points: impl IntoIterator<Item = (f64, f64)>,
    ) -> Self {
        Series {
            label: label.into(),
            color,
            style,
            points: points.into_iter().collect(),
        }
    }

    /// A solid line.
    pub fn line(
        label: impl Into<String>,
        color: Color,
        points: impl IntoIterator<Item = (f64, f64)>,
    ) -> Self {
        Series::new(label, color, LineStyle::Solid, points)
    }

    /// A series of a method, labelled with the method name and coloured by [`method_color`].
    ///
    /// ```
    /// use tlp_surge_plot::{method_color, LineStyle, Series};
    /// let s = Series::for_method("hpm", LineStyle::Solid, [(0.0, 1.0)]);
    /// assert_eq!(s.label, "hpm");
    /// assert_eq!(s.color, method_color("hpm"));
    /// ```
    pub fn for_method(
        method: &str,
        style: LineStyle,
        points: impl IntoIterator<Item = (f64, f64)>,
    ) -> Self {
        Series::new(method, method_color(method), style, points)
    }

    /// A series from two columns of equal length, e.g. the `t` and `x` of a trajectory.
    ///
    /// # Errors
    /// [`PlotError::LengthMismatch`] if `x.len() != y.len()`.
    ///
    /// ```
    /// use tlp_surge_plot::{Color, LineStyle, Series};
    /// let s = Series::from_columns("x", Color(0, 0, 0), LineStyle::Solid, &[0.0, 1.0], &[2.0, 3.0])?;
    /// assert_eq!(s.points, vec![(0.0, 2.0), (1.0, 3.0)]);
    /// assert!(Series::from_columns("x", Color(0, 0, 0), LineStyle::Solid, &[0.0], &[]).is_err());
    /// # Ok::<(), tlp_surge_plot::PlotError>(())
    /// ```
    pub fn from_columns(
        label: impl Into<String>,
        color: Color,
        style: LineStyle,
        x: &[f64],
        y: &[f64],
    ) -> Result<Self, PlotError> {
        let label = label.into();
        if x.len() != y.len() {
            return Err(PlotError::LengthMismatch {
                series: label,
                x_len: x.len(),
                y_len: y.len(),
            });
        }
        Ok(Series::new(
            label,
            color,
            style,
            x.iter().copied().zip(y.iter().copied()),
        ))
    }

    /// The same series with another style.
    pub fn with_style(mut self, style: LineStyle) -> Self {
        self.style = style;
        self
    }
}

/// A vertical dashed line across the plot with a text label at its top, e.g. to mark the
/// natural and the excitation frequency in a spectrum.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// The position on the x axis, in the x axis units; must be finite.
    pub x: f64,
    /// The text shown beside the top of the line (may be empty).
    pub label: String,
}

impl Marker {
    /// A marker at `x` with a label.
    ///
    /// ```
    /// let m = tlp_surge_plot::Marker::new(0.8, "Ω");
    /// assert_eq!(m.label, "Ω");
    /// ```
    pub fn new(x: f64, label: impl Into<String>) -> Self {
        Marker {
            x,
            label: label.into(),
        }
    }
}

/// A 2-D figure: title, axis labels, series, markers, ranges, scale and size.
///
/// Build one with [`Figure::new`] and the `with_*` methods (or set the public fields), then
/// draw it with [`render_svg`](crate::render_svg) or [`render_png`](crate::render_png).
///
/// Defaults (of [`Figure::new`] and [`Default`]): no series, no markers, automatic ranges
/// (`None`), linear y axis, [`Figure::DEFAULT_WIDTH`] x [`Figure::DEFAULT_HEIGHT`] pixels,
/// the legend [`Legend::Inside`].
///
/// ```
/// use tlp_surge_plot::{Figure, LineStyle, Scale, Series};
/// let fig = Figure::new("Free surge", "time [s]", "surge x [m]")
///     .with_series(Series::for_method("exact", LineStyle::Solid, [(0.0, 1.0), (1.0, 0.0)]))
///     .with_y_scale(Scale::Linear);
/// assert_eq!((fig.width, fig.height), (900, 560));
/// let svg = tlp_surge_plot::render_svg(&fig)?;
/// assert!(svg.contains("Free surge"));
/// # Ok::<(), tlp_surge_plot::PlotError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The title above the plot (may be empty).
    pub title: String,
    /// The x axis label, with its unit, e.g. `"frequency [rad/s]"`.
    pub x_label: String,
    /// The y axis label, with its unit, e.g. `"surge x [m]"`.
    pub y_label: String,
    /// The series, drawn in order (later ones on top).
    pub series: Vec<Series>,
    /// Vertical marker lines.
    pub markers: Vec<Marker>,
    /// The visible x range `(min, max)`; `None`: the data (and markers) plus a 2 % margin.
    pub x_range: Option<(f64, f64)>,
    /// The visible y range `(min, max)`; `None`: the data plus a 5 % margin (on a log axis:
    /// 5 % of the decades shown, and at most [`LOG_AUTO_MAX_DECADES`](crate::LOG_AUTO_MAX_DECADES)
    /// decades below the largest value).
    pub y_range: Option<(f64, f64)>,
    /// The y axis scale.
    pub y_scale: Scale,
    /// The width in pixels (SVG user units), 200..=8192.
    pub width: u32,
    /// The height in pixels (SVG user units), 150..=8192.
    pub height: u32,
    /// Where the legend goes.
    pub legend: Legend,
}

impl Default for Figure {
    fn default() -> Self {
        Figure {
            title: String::new(),
            x_label: String::new(),
            y_label: String::new(),
            series: Vec::new(),
            markers: Vec::new(),
            x_range: None,
            y_range: None,
            y_scale: Scale::Linear,
            width: Figure::DEFAULT_WIDTH,
            height: Figure::DEFAULT_HEIGHT,
            legend: Legend::Inside,
        }
    }
}

impl Figure {
    /// The default width, pixels.
    pub const DEFAULT_WIDTH: u32 = 900;
    /// The default height, pixels.
    pub const DEFAULT_HEIGHT: u32 = 560;

    /// An empty figure with a title and axis labels (with units) and the defaults listed on
    /// [`Figure`].
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Figure {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            ..Figure::default()
        }
    }

    /// Adds a series.
    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Adds a vertical marker line.
    pub fn with_marker(mut self, marker: Marker) -> Self {
        self.markers.push(marker);
        self
    }

    /// Fixes the visible x range.
    pub fn with_x_range(mut self, min: f64, max: f64) -> Self {
        self.x_range = Some((min, max));
        self
    }

    /// Fixes the visible y range (both bounds > 0 on a log axis).
    pub fn with_y_range(mut self, min: f64, max: f64) -> Self {
        self.y_range = Some((min, max));
        self
    }

    /// Sets the y axis scale.
    pub fn with_y_scale(mut self, scale: Scale) -> Self {
        self.y_scale = scale;
        self
    }

    /// Sets where the legend goes.
    pub fn with_legend(mut self, legend: Legend) -> Self {
        self.legend = legend;
        self
    }

    /// Sets the size in pixels.
    pub fn with_size(mut self, width: u32, height: u32) -> Self {
        self.width = width;
        self.height = height;
        self
    }
}
