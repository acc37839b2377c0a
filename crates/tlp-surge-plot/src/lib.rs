//! Figures for tlp-surge: SVG and PNG with a bundled font (no system fonts).
//!
//! Plain data in, bytes out: this crate knows nothing of the tlp-surge library. Describe a
//! [`Figure`] (title, axis labels with units, [`Series`], vertical [`Marker`]s, optional
//! ranges, linear or [`Scale::Log10`] y axis) and call [`render_svg`] or [`render_png`].
//!
//! # Quick start
//! ```
//! use tlp_surge_plot::{render_svg, Figure, LineStyle, Marker, Scale, Series};
//! let spectrum: Vec<(f64, f64)> = vec![(0.8, 1.0), (1.6, 2e-2), (2.4, 1e-3)];
//! let fig = Figure::new("Surge spectrum", "frequency [rad/s]", "amplitude [m]")
//!     .with_series(Series::for_method("rk4", LineStyle::Stems, spectrum))
//!     .with_marker(Marker::new(0.8, "Ω"))
//!     .with_y_scale(Scale::Log10);
//! let svg = render_svg(&fig)?;
//! assert!(svg.contains("Surge spectrum") && svg.contains("rk4"));
//! # Ok::<(), tlp_surge_plot::PlotError>(())
//! ```
//!
//! # Conventions
//! - **Colours**: [`method_color`] gives every method name a fixed colour-blind-friendly
//!   colour (Okabe-Ito, extended with Tol's muted scheme), the same in every figure.
//! - **Non-finite data are rejected** with [`PlotError::NonFinite`] naming the series and the
//!   point index, never silently dropped.
//! - **Log axes**: points with y <= 0 are skipped (lines are broken there, stems start at the
//!   bottom of the axis); an explicit range must be positive. Decades are labelled `10ᵏ`.
//!   The automatic range spans at most [`LOG_AUTO_MAX_DECADES`] decades.
//! - **Automatic ranges**: the data (and markers, on x) plus 2 % (x) and 5 % (y) margins;
//!   stems on a linear axis always include y = 0.
//! - **Decimation**: polylines are mapped to pixels and, when their x never decreases,
//!   reduced per pixel column to the first, lowest, highest and last point (min/max
//!   decimation: the drawn envelope is unchanged at pixel resolution, at most 4 points per
//!   column). Polylines whose x goes back and forth (phase portraits) drop consecutive
//!   points on the same pixel instead; points are drawn once per pixel and stems once per
//!   pixel column (the tallest). A 10⁵-point time history gives an SVG of a few tens of kB.
//! - **Sub-pixel lines**: SVG data lines are written with two-decimal coordinates and round
//!   joins (curves whose x goes back and forth with whole pixels); PNG lines are drawn segment
//!   by segment, so a sharp spike has no miter join reaching past the plot frame.
//! - **Layout**: title 22 px, axis labels 18.5 px, tick labels and legend 17 px, marker
//!   labels 16 px (SVG font-size), 2 px lines, light major/minor grid, a frame around the
//!   plot area. The legend (semi-transparent white box) goes to the corner of the plot area that hides the fewest
//!   drawn data pixels, preferring upper right ([`Legend::InsideOrRight`]: to a column right
//!   of the plot when every place inside covers data); marker labels sit in a band above the
//!   plot area, touching their lines, so they never hide data. Labels too close to sit side by
//!   side over their lines are spread into one row, each joined to its line by a thin leader
//!   (lines and labels in the same order, so leaders never cross a label or each other); only
//!   when one row is too narrow for them do they stack into rows.
//! - **Fonts**: DejaVu Sans is bundled (`include_bytes!`); system fonts are never used.
//!   All text is laid out by this crate with `ab_glyph` (advance widths, `kern` table
//!   kerning, fractional pen positions) at the em size of the SVG `font-size`; the same
//!   layout sizes the legend and label boxes. The SVG names [`FONT_FAMILY`]; the PNG
//!   rasterises the glyph outlines (side bearings kept, sub-pixel positioned,
//!   anti-aliased) itself, anchored as the SVG is, rather than through plotters' bitmap
//!   text, whose letter spacing is uneven.
//! - **Determinism**: the same figure renders to the same bytes.

#![forbid(unsafe_code)]

mod color;
mod error;
mod figure;
pub mod frc;
pub mod frc_compare;
mod geometry;
mod render;
pub mod sea;
mod text;
mod ticks;

pub use color::{method_color, Color, FALLBACK_COLORS, METHOD_COLORS};
pub use error::{Axis, PlotError};
pub use figure::{Figure, Legend, LineStyle, Marker, Scale, Series};
pub use render::{render_png, render_png_scaled, render_svg, FONT_FAMILY, LOG_AUTO_MAX_DECADES};
