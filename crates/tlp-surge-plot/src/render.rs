//! Validation, layout and drawing of a [`Figure`] with plotters.

use std::collections::HashSet;
use std::sync::OnceLock;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::Color as _;
use plotters::style::FontTransform;

use crate::color::Color;
use crate::error::{Axis, PlotError};
use crate::figure::{Figure, Legend, LineStyle, Scale, Series};
use crate::geometry::{clip_polyline, decimate_min_max, dedup_pixels, is_monotone_x, Rect};
use crate::text::{self, TextOp, FONT_BYTES};
use crate::ticks::{linear_ticks, log_ticks, Ticks};

/// The font family under which the bundled DejaVu Sans is registered with plotters. It is
/// also written verbatim into the SVG `font-family` attribute, where it reads as a CSS font
/// list: DejaVu Sans if the viewer has it (same metrics as the layout), else its sans-serif.
pub const FONT_FAMILY: &str = "DejaVu Sans, sans-serif";

/// On a log axis without an explicit y range, the automatic range reaches at most this many
/// decades below the largest value, so that round-off noise (1e-16) does not squash the
/// harmonics of interest; smaller values are clipped at the bottom of the axis.
pub const LOG_AUTO_MAX_DECADES: f64 = 10.0;

/// Font sizes, in plotters units (the SVG `font-size`, in px, is this / 1.24).
const TITLE_SIZE: f64 = 27.0;
const AXIS_DESC_SIZE: f64 = 23.0;
const TICK_SIZE: f64 = 21.0;
const LEGEND_SIZE: f64 = 21.0;
const MARKER_SIZE: f64 = 20.0;

const LINE_WIDTH: u32 = 2;
const TEXT_COLOR: RGBColor = RGBColor(20, 20, 20);
const AXIS_COLOR: RGBColor = RGBColor(60, 60, 60);
const GRID_MAJOR: RGBColor = RGBColor(218, 218, 218);
const GRID_MINOR: RGBColor = RGBColor(240, 240, 240);
const MARKER_COLOR: RGBColor = RGBColor(90, 90, 90);

/// Parses the bundled font for our own text layout and registers it with plotters, once per
/// process.
fn ensure_font() -> Result<(), PlotError> {
    text::font()?;
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font(FONT_FAMILY, FontStyle::Normal, FONT_BYTES).is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(PlotError::Font)
    }
}

fn font(size: f64) -> TextStyle<'static> {
    TextStyle::from((FONT_FAMILY, size).into_font()).color(&TEXT_COLOR)
}

fn backend_err<E: std::error::Error + Send + Sync>(
    e: plotters::drawing::DrawingAreaErrorKind<E>,
) -> PlotError {
    PlotError::Backend(e.to_string())
}

/// A series in axis coordinates (x, y or log10 y), split at skipped points.
struct Prepared<'a> {
    series: &'a Series,
    runs: Vec<Vec<(f64, f64)>>,
}

/// A validated figure: visible ranges in axis coordinates and the prepared series.
struct Plan<'a> {
    x: (f64, f64),
    y: (f64, f64),
    log: bool,
    series: Vec<Prepared<'a>>,
}

fn check_range(axis: Axis, r: Option<(f64, f64)>) -> Result<(), PlotError> {
    if let Some((min, max)) = r {
        if !(min.is_finite() && max.is_finite() && min < max) {
            return Err(PlotError::InvalidRange { axis, min, max });
        }
    }
    Ok(())
}

/// Widens a degenerate range and adds a relative margin.
fn pad(lo: f64, hi: f64, margin: f64, degenerate_half_width: f64) -> (f64, f64) {
    if hi - lo <= f64::EPSILON * (lo.abs() + hi.abs()).max(f64::MIN_POSITIVE) {
        let h = if lo.abs() > 0.0 {
            0.1 * lo.abs()
        } else {
            degenerate_half_width
        };
        (lo - h, hi + h)
    } else {
        let m = margin * (hi - lo);
        (lo - m, hi + m)
    }
}

fn plan(fig: &Figure) -> Result<Plan<'_>, PlotError> {
    if !(200..=8192).contains(&fig.width) || !(150..=8192).contains(&fig.height) {
        return Err(PlotError::InvalidSize {
            width: fig.width,
            height: fig.height,
        });
    }
    check_range(Axis::X, fig.x_range)?;
    check_range(Axis::Y, fig.y_range)?;
    let log = matches!(fig.y_scale, Scale::Log10);
    if let (true, Some((min, max))) = (log, fig.y_range) {
        if min <= 0.0 || max <= 0.0 {
            return Err(PlotError::NonPositiveLogRange { min, max });
        }
    }
    for m in &fig.markers {
        if !m.x.is_finite() {
            return Err(PlotError::NonFiniteMarker {
                label: m.label.clone(),
                x: m.x,
            });
        }
    }
    let mut total = 0usize;
    let mut max_y: Option<(f64, &str)> = None;
    for s in &fig.series {
        for (index, &(x, y)) in s.points.iter().enumerate() {
            if !(x.is_finite() && y.is_finite()) {
                return Err(PlotError::NonFinite {
                    series: s.label.clone(),
                    index,
                    x,
                    y,
                });
            }
            if max_y.map_or(true, |(m, _)| y > m) {
                max_y = Some((y, &s.label));
            }
        }
        total += s.points.len();
    }
    if total == 0 {
        return Err(PlotError::Empty {
            title: fig.title.clone(),
        });
    }

    // Axis coordinates, split at points a log axis cannot show.
    let series: Vec<Prepared<'_>> = fig
        .series
        .iter()
        .map(|s| {
            let mut runs = vec![];
            let mut run = vec![];
            for &(x, y) in &s.points {
                if log && y <= 0.0 {
                    if !run.is_empty() {
                        runs.push(std::mem::take(&mut run));
                    }
                } else {
                    run.push((x, if log { y.log10() } else { y }));
                }
            }
            if !run.is_empty() {
                runs.push(run);
            }
            Prepared { series: s, runs }
        })
        .collect();

    let x = match fig.x_range {
        Some(r) => r,
        None => {
            let xs = fig
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p.0))
                .chain(fig.markers.iter().map(|m| m.x));
            let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
            pad(lo, hi, 0.02, 1.0)
        }
    };
    let y = match fig.y_range {
        Some((a, b)) if log => (a.log10(), b.log10()),
        Some(r) => r,
        None => {
            let (mut lo, hi) = series
                .iter()
                .flat_map(|p| p.runs.iter().flatten().map(|q| q.1))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                    (a.min(v), b.max(v))
                });
            if lo > hi {
                // Only possible on a log axis: nothing positive.
                let (max_y, series) = max_y.unwrap_or((0.0, ""));
                return Err(PlotError::NoPositiveData {
                    series: series.to_string(),
                    max_y,
                });
            }
            if log {
                lo = lo.max(hi - LOG_AUTO_MAX_DECADES);
                pad(lo, hi, 0.05, 0.5)
            } else {
                let stems = series
                    .iter()
                    .any(|p| p.series.style == LineStyle::Stems && !p.runs.is_empty());
                let (lo, hi) = if stems {
                    (lo.min(0.0), hi.max(0.0))
                } else {
                    (lo, hi)
                };
                pad(lo, hi, 0.05, 1.0)
            }
        }
    };
    Ok(Plan { x, y, log, series })
}

/// A linear plotters coordinate with our own major (labelled) and minor tick positions.
struct TickAxis {
    inner: RangedCoordf64,
    major: Vec<f64>,
    minor: Vec<f64>,
}

impl TickAxis {
    fn new((lo, hi): (f64, f64), ticks: &Ticks) -> Self {
        TickAxis {
            inner: (lo..hi).into(),
            major: ticks.major.clone(),
            minor: ticks.minor.clone(),
        }
    }
}

impl Ranged for TickAxis {
    type FormatOption = plotters::coord::ranged1d::DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<Hint: plotters::coord::ranged1d::KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.minor.clone()
        } else {
            self.major.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.inner.range()
    }
}

/// Maps axis coordinates to backend pixels (f64) for one chart.
#[derive(Clone, Copy)]
struct PixelMap {
    x: (f64, f64),
    y: (f64, f64),
    px: (f64, f64),
    py: (f64, f64),
}

impl PixelMap {
    fn map(&self, (x, y): (f64, f64)) -> (f64, f64) {
        (
            self.px.0 + (x - self.x.0) / (self.x.1 - self.x.0) * (self.px.1 - self.px.0),
            self.py.0 + (y - self.y.0) / (self.y.1 - self.y.0) * (self.py.1 - self.py.0),
        )
    }

    fn rect(&self) -> Rect {
        Rect {
            x0: self.px.0.min(self.px.1),
            x1: self.px.0.max(self.px.1),
            y0: self.py.0.min(self.py.1),
            y1: self.py.0.max(self.py.1),
        }
    }
}

fn ipt((x, y): (f64, f64)) -> (i32, i32) {
    (x.round() as i32, y.round() as i32)
}

/// Radius [px] of a [`LineStyle::Rings`] circle.
const RING_RADIUS: u32 = 5;

/// The stroke of a [`LineStyle::Rings`] circle: a 2 px ring, no fill.
fn ring_style(c: Color) -> ShapeStyle {
    ShapeStyle {
        color: c.rgb().to_rgba(),
        filled: false,
        stroke_width: 2,
    }
}

fn line_style(c: Color) -> ShapeStyle {
    ShapeStyle {
        color: c.rgb().to_rgba(),
        filled: false,
        stroke_width: LINE_WIDTH,
    }
}

/// Placeholder text of the `idx`-th sub-pixel SVG polyline, replaced by the polyline itself
/// once plotters has written the document (see [`render_svg`]).
fn placeholder(idx: usize) -> String {
    format!("tlpsurgepolyline{idx}end")
}

std::thread_local! {
    /// The sub-pixel polylines of the SVG being rendered on this thread (`None` when drawing
    /// a PNG).
    static SVG_POLYLINES: std::cell::RefCell<Option<Vec<String>>> =
        const { std::cell::RefCell::new(None) };
}

/// Draws a polyline in one of the line styles.
///
/// SVG: written with sub-pixel coordinates (two decimals) and round joins, in drawing order,
/// rather than through plotters, whose backend rounds to whole pixels. PNG: solid lines segment
/// by segment, so that a sharp turn has no miter join reaching beyond the clipped points.
fn draw_path<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    pts: &[(f64, f64)],
    style: LineStyle,
    color: Color,
) -> Result<(), PlotError> {
    let svg = SVG_POLYLINES.with(|c| c.borrow().is_some());
    if svg {
        let (bx, by) = root.get_base_pixel();
        let points = pts
            .iter()
            .map(|&(x, y)| format!("{},{}", coord(x + f64::from(bx)), coord(y + f64::from(by))))
            .collect::<Vec<_>>()
            .join(" ");
        let dash = match style {
            LineStyle::Dashed => " stroke-dasharray=\"10 6\"",
            LineStyle::Dotted => " stroke-dasharray=\"3 4\"",
            _ => "",
        };
        let element = format!(
            "<polyline fill=\"none\" stroke=\"#{:02X}{:02X}{:02X}\" stroke-width=\"{LINE_WIDTH}\" stroke-linejoin=\"round\"{dash} points=\"{points}\"/>",
            color.0, color.1, color.2
        );
        let idx = SVG_POLYLINES.with(|c| {
            let mut c = c.borrow_mut();
            let v = c.as_mut().expect("collecting");
            v.push(element);
            v.len() - 1
        });
        return root
            .draw(&Text::new(placeholder(idx), (0, 0), font(10.0)))
            .map_err(backend_err);
    }
    let ipts: Vec<(i32, i32)> = pts.iter().map(|&p| ipt(p)).collect();
    let st = line_style(color);
    match style {
        LineStyle::Dashed => root
            .draw(&DashedPathElement::new(ipts, 10, 6, st))
            .map_err(backend_err),
        LineStyle::Dotted => root
            .draw(&DashedPathElement::new(ipts, 3, 4, st))
            .map_err(backend_err),
        _ => {
            for w in ipts.windows(2) {
                root.draw(&PathElement::new(vec![w[0], w[1]], st))
                    .map_err(backend_err)?;
            }
            Ok(())
        }
    }
}

/// An SVG coordinate: two decimals, trailing zeros dropped (whole pixels print as integers).
fn coord(v: f64) -> String {
    let s = format!("{v:.2}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

/// Replaces each placeholder `<text>` element of `svg` by its polyline.
fn insert_polylines(svg: &str, polylines: &[String]) -> String {
    let mut out =
        String::with_capacity(svg.len() + polylines.iter().map(String::len).sum::<usize>());
    let mut rest = svg;
    for (idx, element) in polylines.iter().enumerate() {
        let key = placeholder(idx);
        let Some(at) = rest.find(&key) else { continue };
        let (Some(open), Some(close)) = (rest[..at].rfind("<text"), rest[at..].find("</text>"))
        else {
            continue;
        };
        out.push_str(&rest[..open]);
        out.push_str(element);
        rest = &rest[at + close + "</text>".len()..];
    }
    out.push_str(rest);
    out
}

/// Samples of pixels covered by drawn data, to place the legend away from them.
#[derive(Default)]
struct Occupancy {
    points: Vec<(f64, f64)>,
}

impl Occupancy {
    fn add_segment(&mut self, a: (f64, f64), b: (f64, f64)) {
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let n = (len / 4.0).ceil().max(1.0) as usize;
        for k in 0..=n {
            let t = k as f64 / n as f64;
            self.points
                .push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
        }
    }

    fn count_in(&self, r: &Rect) -> usize {
        self.points.iter().filter(|p| r.contains(**p)).count()
    }
}

/// Draws one series; returns nothing but records the drawn pixels.
fn draw_series<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    p: &Prepared<'_>,
    map: &PixelMap,
    log: bool,
    occ: &mut Occupancy,
) -> Result<(), PlotError> {
    let rect = map.rect();
    let s = p.series;
    match s.style {
        LineStyle::Solid | LineStyle::Dashed | LineStyle::Dotted => {
            for run in &p.runs {
                let px: Vec<(f64, f64)> = run.iter().map(|&q| map.map(q)).collect();
                // Time histories and spectra keep sub-pixel positions (at most four points per
                // pixel column); a curve that goes back and forth is reduced to whole pixels.
                let px = if is_monotone_x(&px) {
                    decimate_min_max(&px)
                } else {
                    dedup_pixels(&px)
                        .into_iter()
                        .map(|(x, y)| (x.round(), y.round()))
                        .collect()
                };
                for piece in clip_polyline(&px, &rect) {
                    for w in piece.windows(2) {
                        occ.add_segment(w[0], w[1]);
                    }
                    draw_path(root, &piece, s.style, s.color)?;
                }
            }
        }
        LineStyle::Points => {
            let mut seen = HashSet::new();
            let fill = s.color.rgb().filled();
            for q in p.runs.iter().flatten() {
                let q = map.map(*q);
                if rect.contains(q) && seen.insert(ipt(q)) {
                    occ.points.push(q);
                    root.draw(&Circle::new(ipt(q), 4, fill))
                        .map_err(backend_err)?;
                }
            }
        }
        LineStyle::Rings => {
            let mut seen = HashSet::new();
            let ring = ring_style(s.color);
            for q in p.runs.iter().flatten() {
                let q = map.map(*q);
                if rect.contains(q) && seen.insert(ipt(q)) {
                    occ.points.push(q);
                    root.draw(&Circle::new(ipt(q), RING_RADIUS, ring))
                        .map_err(backend_err)?;
                }
            }
        }
        LineStyle::Stems => {
            let base = if log {
                rect.y1
            } else {
                map.map((0.0, 0.0)).1.clamp(rect.y0, rect.y1)
            };
            // One stem per pixel column: the one reaching farthest from the base.
            let mut stems: Vec<(f64, f64)> = p
                .runs
                .iter()
                .flatten()
                .map(|&q| map.map(q))
                .filter(|q| q.0 >= rect.x0 && q.0 <= rect.x1)
                .collect();
            stems.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut kept: Vec<(f64, f64)> = Vec::new();
            for q in stems {
                match kept.last_mut() {
                    Some(last) if last.0.round() as i64 == q.0.round() as i64 => {
                        if (q.1 - base).abs() > (last.1 - base).abs() {
                            *last = q;
                        }
                    }
                    _ => kept.push(q),
                }
            }
            let fill = s.color.rgb().filled();
            for q in kept {
                let top = q.1.clamp(rect.y0, rect.y1);
                if (top - base).abs() >= 0.5 {
                    let a = (q.0, base);
                    let b = (q.0, top);
                    occ.add_segment(a, b);
                    draw_path(root, &[a, b], LineStyle::Solid, s.color)?;
                }
                if rect.contains(q) && !(log && (q.1 - rect.y1).abs() < 0.5) {
                    root.draw(&Circle::new(ipt(q), 4, fill))
                        .map_err(backend_err)?;
                }
            }
        }
    }
    Ok(())
}

/// A small sample of the series style, for the legend, centred at `(cx, cy)`.
fn draw_legend_glyph<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Series,
    (x0, x1): (f64, f64),
    cy: f64,
) -> Result<(), PlotError> {
    let cx = 0.5 * (x0 + x1);
    let fill = s.color.rgb().filled();
    match s.style {
        LineStyle::Points => root
            .draw(&Circle::new(ipt((cx, cy)), 4, fill))
            .map_err(backend_err),
        LineStyle::Rings => root
            .draw(&Circle::new(
                ipt((cx, cy)),
                RING_RADIUS,
                ring_style(s.color),
            ))
            .map_err(backend_err),
        LineStyle::Stems => {
            draw_path(
                root,
                &[(cx, cy + 9.0), (cx, cy - 6.0)],
                LineStyle::Solid,
                s.color,
            )?;
            root.draw(&Circle::new(ipt((cx, cy - 6.0)), 4, fill))
                .map_err(backend_err)
        }
        style => draw_path(root, &[(x0, cy), (x1, cy)], style, s.color),
    }
}

/// Where the text of a figure goes.
///
/// SVG: straight to plotters as `<text>` elements, in drawing order. PNG: collected, then
/// rasterised by [`text::blend`] into the finished bitmap (plotters' own bitmap text has
/// uneven letter spacing). Text is drawn after everything it overlaps (legend and marker
/// label boxes), so the later blending keeps the stacking order.
struct Texts {
    svg: bool,
    ops: Vec<TextOp>,
}

impl Texts {
    #[allow(clippy::too_many_arguments)]
    fn put<DB: DrawingBackend>(
        &mut self,
        root: &DrawingArea<DB, Shift>,
        text: &str,
        size: f64,
        color: RGBColor,
        pos: (f64, f64),
        (h, v): (HPos, VPos),
        rotated: bool,
    ) -> Result<(), PlotError> {
        if text.is_empty() {
            return Ok(());
        }
        if self.svg {
            let mut style = font(size).color(&color).pos(Pos::new(h, v));
            if rotated {
                style = style.transform(FontTransform::Rotate270);
            }
            root.draw(&Text::new(text.to_string(), ipt(pos), style))
                .map_err(backend_err)
        } else {
            self.ops.push(TextOp {
                text: text.to_string(),
                size,
                color: (color.0, color.1, color.2),
                pos,
                h,
                v,
                rotated,
            });
            Ok(())
        }
    }
}

/// Width and height (one em) of `text` in the font size of `style`, pixels: the layout the
/// PNG draws and the advance width SVG's `text-anchor` uses.
/// `title` split at spaces into lines no wider than `max_w` pixels (a single word wider than
/// that stays on its own line); `name = value` is never split.
fn wrap_title(
    title: &str,
    max_w: f64,
    size: impl Fn(&str) -> Result<(f64, f64), PlotError>,
) -> Result<Vec<String>, PlotError> {
    let mut words: Vec<String> = Vec::new();
    let mut glue = false;
    for word in title.split(' ') {
        match words.last_mut() {
            Some(last) if glue || word == "=" => {
                last.push(' ');
                last.push_str(word);
            }
            _ => words.push(word.to_string()),
        }
        glue = word == "=";
    }
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in &words {
        let candidate = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if !line.is_empty() && size(&candidate)?.0 > max_w {
            lines.push(std::mem::replace(&mut line, word.to_string()));
        } else {
            line = candidate;
        }
    }
    lines.push(line);
    Ok(lines)
}

fn text_size(text: &str, style: &TextStyle<'_>) -> Result<(f64, f64), PlotError> {
    text::measure(text, style.font.get_size())
}

fn box_element(r: &Rect, fill: RGBAColor) -> Rectangle<(i32, i32)> {
    Rectangle::new([ipt((r.x0, r.y0)), ipt((r.x1, r.y1))], fill.filled())
}

/// Draws the whole figure on a backend, the legend in a column right of the plot area when
/// `legend_right` (and the plot keeps at least half the width), else inside. Returns how much
/// drawn data the legend covers when placed inside (`None`: no legend, or placed right).
fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    plan: &Plan<'_>,
    texts: &mut Texts,
    legend_right: bool,
) -> Result<Option<usize>, PlotError> {
    root.fill(&WHITE).map_err(backend_err)?;
    let (w, h) = (f64::from(fig.width), f64::from(fig.height));

    let tick_font = font(TICK_SIZE);
    let desc_font = font(AXIS_DESC_SIZE);
    let (_, tick_h) = text_size("0123456789", &tick_font)?;
    let (_, desc_h) = text_size("Ag", &desc_font)?;

    // Ticks: about one label per 110 px horizontally and per 70 px vertically.
    let x_ticks = linear_ticks(plan.x.0, plan.x.1, ((w - 160.0) / 110.0).max(3.0) as usize);
    let y_ticks: Ticks = if plan.log {
        log_ticks(plan.y.0, plan.y.1)
    } else {
        linear_ticks(plan.y.0, plan.y.1, ((h - 160.0) / 70.0).max(3.0) as usize)
    };
    let mut y_label_w: f64 = 0.0;
    for l in &y_ticks.labels {
        y_label_w = y_label_w.max(text_size(l, &tick_font)?.0);
    }
    let y_area = y_label_w
        + 14.0
        + if fig.y_label.is_empty() {
            0.0
        } else {
            desc_h + 12.0
        };
    let x_area = tick_h
        + 14.0
        + if fig.x_label.is_empty() {
            0.0
        } else {
            desc_h + 14.0
        };

    // The legend's size, known before the layout: a legend right of the plot narrows it.
    let legend_font = font(LEGEND_SIZE);
    let entries: Vec<&Series> = fig.series.iter().filter(|s| !s.label.is_empty()).collect();
    let (mut text_w, mut text_h): (f64, f64) = (0.0, 0.0);
    for s in &entries {
        let (tw, th) = text_size(&s.label, &legend_font)?;
        text_w = text_w.max(tw);
        text_h = text_h.max(th);
    }
    let (pad_x, pad_y, glyph_w, glyph_gap) = (12.0, 8.0, 40.0, 10.0);
    let legend_row_h = text_h.max(16.0) + 8.0;
    let legend_w = pad_x + glyph_w + glyph_gap + text_w + pad_x;
    let legend_h = 2.0 * pad_y + legend_row_h * entries.len() as f64;
    let legend_gap = 14.0;

    // Marker labels go in a band above the plot area, centred on their lines; labels too close
    // for that are spread into one row with leaders to their lines, or else stacked in rows
    // (see `layout_marker_labels`). The plot's horizontal pixel extent is known before the
    // chart is built (ChartBuilder: left margin + y label area .. width - right margin).
    let margin_left = 12.0;
    let plot_x0 = margin_left + y_area.ceil();
    let right = legend_right
        && !entries.is_empty()
        && (w - 28.0 - legend_gap - legend_w) - plot_x0 >= 0.5 * w;
    let margin_right = if right {
        (28.0 + legend_gap + legend_w).ceil()
    } else {
        28.0
    };
    let plot_x1 = w - margin_right;
    let marker_font = font(MARKER_SIZE).color(&MARKER_COLOR);
    let visible_markers: Vec<_> = fig
        .markers
        .iter()
        .filter(|m| m.x >= plan.x.0 && m.x <= plan.x.1)
        .collect();
    let mut sorted = visible_markers.clone();
    sorted.sort_by(|a, b| a.x.total_cmp(&b.x));
    let (_, marker_h) = text_size("Ag", &marker_font)?;
    let row_h = marker_h + 6.0;
    let mut texts_of: Vec<&str> = Vec::new();
    let mut items: Vec<(f64, f64)> = Vec::new();
    for m in sorted.iter().filter(|m| !m.label.is_empty()) {
        let x = plot_x0 + (m.x - plan.x.0) / (plan.x.1 - plan.x.0) * (plot_x1 - plot_x0);
        let (tw, _) = text_size(&m.label, &marker_font)?;
        texts_of.push(&m.label);
        items.push((x, tw + 8.0));
    }
    let (places, leaders) = layout_marker_labels(&items, (2.0, w - 2.0));
    let rows = places.iter().map(|l| l.row + 1).max().unwrap_or(0);
    let leader_h = if leaders { LEADER_HEIGHT } else { 0.0 };
    let margin_top = 6.0 + rows as f64 * row_h + (if rows > 0 { 4.0 } else { 0.0 }) + leader_h;

    // The title band: as plotters' `titled` (5 px above and below the text, one em high).
    // A title wider than the figure is wrapped at spaces into lines that fit (none clipped).
    let area = if fig.title.is_empty() {
        root.clone()
    } else {
        let title_font = font(TITLE_SIZE);
        let lines = wrap_title(&fig.title, w - 24.0, |t| text_size(t, &title_font))?;
        let (_, title_h) = text_size(&fig.title, &title_font)?;
        let (top, pad, leading) = (8.0, 5.0, 4.0);
        for (k, line) in lines.iter().enumerate() {
            texts.put(
                root,
                line,
                TITLE_SIZE,
                TEXT_COLOR,
                (0.5 * w, top + pad + k as f64 * (title_h.round() + leading)),
                (HPos::Center, VPos::Top),
                false,
            )?;
        }
        let n = lines.len() as f64;
        let band = top + 2.0 * pad + n * title_h.round() + (n - 1.0) * leading;
        root.margin(band as i32, 0, 0, 0)
    };
    let mut builder = ChartBuilder::on(&area);
    builder
        .margin_left(margin_left as u32)
        .margin_top(margin_top as u32)
        .margin_bottom(8)
        .margin_right(margin_right as u32)
        .x_label_area_size(x_area.ceil() as u32)
        .y_label_area_size(y_area.ceil() as u32);
    let mut chart = builder
        .build_cartesian_2d(
            TickAxis::new(plan.x, &x_ticks),
            TickAxis::new(plan.y, &y_ticks),
        )
        .map_err(backend_err)?;

    // plotters draws grid, axes and tick marks; the labels are ours (see `Texts`), so its
    // own are made transparent (its backends skip fully transparent text).
    chart
        .configure_mesh()
        .label_style(font(TICK_SIZE).color(&TRANSPARENT))
        .bold_line_style(GRID_MAJOR.stroke_width(1))
        .light_line_style(GRID_MINOR.stroke_width(1))
        .axis_style(AXIS_COLOR.stroke_width(1))
        .set_all_tick_mark_size(6)
        .draw()
        .map_err(backend_err)?;

    let (ax, ay) = chart.backend_coord(&(plan.x.0, plan.y.0));
    let (bx, by) = chart.backend_coord(&(plan.x.1, plan.y.1));
    let map = PixelMap {
        x: plan.x,
        y: plan.y,
        px: (f64::from(ax), f64::from(bx)),
        py: (f64::from(ay), f64::from(by)),
    };
    let rect = map.rect();

    // Tick labels and axis descriptions where plotters' mesh puts them: 12 px (twice the
    // tick mark) from the axis; the x description at the bottom of the x label area, the y
    // description (turned to read bottom to top) at the left edge of the y label area.
    let in_range = |v: f64, (a, b): (f64, f64)| {
        let tol = 1e-9 * (b - a);
        v >= a - tol && v <= b + tol
    };
    for &v in x_ticks.major.iter().filter(|&&v| in_range(v, plan.x)) {
        let p = (map.map((v, plan.y.0)).0.round(), rect.y1 + 1.0 + 12.0);
        let l = x_ticks.label_for(v);
        texts.put(
            root,
            &l,
            TICK_SIZE,
            TEXT_COLOR,
            p,
            (HPos::Center, VPos::Top),
            false,
        )?;
    }
    for &v in y_ticks.major.iter().filter(|&&v| in_range(v, plan.y)) {
        let p = (rect.x0 - 12.0, map.map((plan.x.0, v)).1.round());
        let l = y_ticks.label_for(v);
        texts.put(
            root,
            &l,
            TICK_SIZE,
            TEXT_COLOR,
            p,
            (HPos::Right, VPos::Center),
            false,
        )?;
    }
    texts.put(
        root,
        &fig.x_label,
        AXIS_DESC_SIZE,
        TEXT_COLOR,
        (
            (0.5 * (rect.x0 + rect.x1)).round(),
            rect.y1 + 1.0 + x_area.ceil(),
        ),
        (HPos::Center, VPos::Bottom),
        false,
    )?;
    texts.put(
        root,
        &fig.y_label,
        AXIS_DESC_SIZE,
        TEXT_COLOR,
        (margin_left, (0.5 * (rect.y0 + rect.y1)).round()),
        (HPos::Center, VPos::Top),
        true,
    )?;

    // Marker lines under the data: 2 px, or 1 px where another marker line is within
    // MARKER_NEAR_PX (two 2 px lines that close would merge into one bar).
    let marker_px: Vec<f64> = visible_markers
        .iter()
        .map(|m| map.map((m.x, 0.0)).0)
        .collect();
    for (i, &x) in marker_px.iter().enumerate() {
        let crowded = marker_px
            .iter()
            .enumerate()
            .any(|(j, &o)| j != i && (o - x).abs() >= 0.5 && (o - x).abs() < MARKER_NEAR_PX);
        root.draw(&DashedPathElement::new(
            vec![ipt((x, rect.y0)), ipt((x, rect.y1))],
            7,
            5,
            MARKER_COLOR.stroke_width(if crowded { 1 } else { 2 }),
        ))
        .map_err(backend_err)?;
    }

    let mut occ = Occupancy::default();
    for p in &plan.series {
        draw_series(root, p, &map, plan.log, &mut occ)?;
    }
    // the legend keeps off the marker lines too (they mark what the figure is about)
    for m in &visible_markers {
        let x = map.map((m.x, 0.0)).0;
        occ.add_segment((x, rect.y0), (x, rect.y1));
    }

    // Frame around the plot area.
    root.draw(&Rectangle::new(
        [ipt((rect.x0, rect.y0)), ipt((rect.x1, rect.y1))],
        AXIS_COLOR.stroke_width(1),
    ))
    .map_err(backend_err)?;

    // Marker labels above the plot area: in one spread row, each joined to its line by a
    // leader (straight, to the nearest point of its box's lower edge); stacked, labels of
    // higher rows joined to their lines by a thin connector (drawn first, so lower labels
    // cover it).
    let label_bottom = |row: usize| rect.y0 - 4.0 - leader_h - row as f64 * row_h;
    for l in &places {
        let (a, b) = if leaders {
            (
                (l.line, rect.y0),
                (l.line.clamp(l.x0 + 4.0, l.x1 - 4.0), label_bottom(0)),
            )
        } else if l.row > 0 {
            ((l.line, rect.y0), (l.line, label_bottom(l.row)))
        } else {
            continue;
        };
        root.draw(&PathElement::new(
            vec![ipt(a), ipt(b)],
            RGBColor(170, 170, 170).stroke_width(1),
        ))
        .map_err(backend_err)?;
    }
    for (l, label) in places.iter().zip(&texts_of) {
        let y1 = label_bottom(l.row);
        let b = Rect {
            x0: l.x0,
            x1: l.x1,
            y0: y1 - marker_h - 2.0,
            y1,
        };
        root.draw(&box_element(&b, WHITE.mix(1.0)))
            .map_err(backend_err)?;
        texts.put(
            root,
            label,
            MARKER_SIZE,
            MARKER_COLOR,
            (0.5 * (b.x0 + b.x1), 0.5 * (b.y0 + b.y1)),
            (HPos::Center, VPos::Center),
            false,
        )?;
    }

    // Legend in the corner of the plot area with the least data under it, or right of it.
    let mut covered = None;
    if !entries.is_empty() {
        let (bw, bh) = (legend_w, legend_h);
        let inset = 10.0;
        let best = if right {
            (rect.x1 + legend_gap, rect.y0)
        } else {
            // the four corners first (a tie keeps the earlier), then a grid of places inside
            // the plot area, for a figure whose corners all hold data
            let mut candidates = vec![
                (rect.x1 - inset - bw, rect.y0 + inset),
                (rect.x0 + inset, rect.y0 + inset),
                (rect.x1 - inset - bw, rect.y1 - inset - bh),
                (rect.x0 + inset, rect.y1 - inset - bh),
            ];
            let free_w = rect.x1 - rect.x0 - 2.0 * inset - bw;
            let free_h = rect.y1 - rect.y0 - 2.0 * inset - bh;
            if free_w > 0.0 && free_h > 0.0 {
                for ky in 0..=4 {
                    for kx in 0..=8 {
                        candidates.push((
                            rect.x0 + inset + free_w * f64::from(kx) / 8.0,
                            rect.y0 + inset + free_h * f64::from(ky) / 4.0,
                        ));
                    }
                }
            }
            let score = |(x0, y0): (f64, f64)| {
                let r = Rect {
                    x0,
                    x1: x0 + bw,
                    y0,
                    y1: y0 + bh,
                };
                occ.count_in(&r)
            };
            let mut best = candidates[0];
            let mut best_score = score(best);
            for &c in &candidates[1..] {
                let sc = score(c);
                if sc < best_score {
                    best = c;
                    best_score = sc;
                }
            }
            covered = Some(best_score);
            best
        };
        let r = Rect {
            x0: best.0,
            x1: best.0 + bw,
            y0: best.1,
            y1: best.1 + bh,
        };
        root.draw(&box_element(&r, WHITE.mix(0.85)))
            .map_err(backend_err)?;
        root.draw(&Rectangle::new(
            [ipt((r.x0, r.y0)), ipt((r.x1, r.y1))],
            RGBColor(170, 170, 170).stroke_width(1),
        ))
        .map_err(backend_err)?;
        for (i, s) in entries.iter().enumerate() {
            let cy = r.y0 + pad_y + (i as f64 + 0.5) * legend_row_h;
            draw_legend_glyph(root, s, (r.x0 + pad_x, r.x0 + pad_x + glyph_w), cy)?;
            texts.put(
                root,
                &s.label,
                LEGEND_SIZE,
                TEXT_COLOR,
                (r.x0 + pad_x + glyph_w + glyph_gap, cy),
                (HPos::Left, VPos::Center),
                false,
            )?;
        }
    }
    let _ = (w, h);
    Ok(covered)
}

/// Height [px] of the band between the plot area and a spread row of marker labels, where the
/// leaders run.
const LEADER_HEIGHT: f64 = 16.0;

/// Marker lines closer than this [px] (but not on the same pixel) are drawn 1 px wide.
const MARKER_NEAR_PX: f64 = 6.0;

/// Least space [px] between two marker labels in a row.
const LABEL_GAP: f64 = 8.0;

/// Where a marker label's box goes above the plot area.
#[derive(Debug, Clone, Copy, PartialEq)]
struct LabelPlace {
    /// The marker line's x [px].
    line: f64,
    /// The box's left edge [px].
    x0: f64,
    /// The box's right edge [px].
    x1: f64,
    /// The row, 0 nearest the plot area.
    row: usize,
}

/// Lays out marker labels, given as (line x, box width) [px] sorted by line x, within
/// `bounds`: each centred on its line where they all fit in one row so (shifted along its line
/// while the box still touches it); otherwise spread into one row without overlaps, as close
/// to their lines as the row allows (returns `true`: draw leaders); only when one row is
/// too narrow for all of them, stacked in rows over their lines.
fn layout_marker_labels(items: &[(f64, f64)], bounds: (f64, f64)) -> (Vec<LabelPlace>, bool) {
    let stacked = stack_labels(items, bounds);
    if stacked.iter().all(|l| l.row == 0) {
        return (stacked, false);
    }
    match spread_labels(items, bounds, LABEL_GAP) {
        Some(row) => (row, true),
        None => (stacked, false),
    }
}

/// Labels over their lines, in rows where they would overlap (each box touching its line).
fn stack_labels(items: &[(f64, f64)], (lo_bound, hi_bound): (f64, f64)) -> Vec<LabelPlace> {
    let mut labels: Vec<LabelPlace> = Vec::new();
    let gap = LABEL_GAP;
    for &(x, bw) in items {
        let centred = (x - 0.5 * bw).clamp(lo_bound, (hi_bound - bw).max(lo_bound));
        let mut row = 0;
        let x0 = loop {
            // Labels are placed left to right: the last one of a row is its rightmost.
            let Some(i) = labels.iter().rposition(|l| l.row == row) else {
                break centred;
            };
            let x0 = centred.max(labels[i].x1 + gap);
            if x0 <= x - 4.0 && x0 + bw <= hi_bound {
                break x0;
            }
            // Shift the previous label left, as far as it still touches its own line and
            // clears its own left neighbour.
            let d = x0 - (x - 4.0).min(hi_bound - bw);
            let LabelPlace {
                line: px,
                x0: p0,
                x1: p1,
                ..
            } = labels[i];
            let floor = labels[..i]
                .iter()
                .rev()
                .find(|l| l.row == row)
                .map_or(lo_bound, |l| l.x1 + gap);
            if d > 0.0 && p0 - d >= (px + 4.0 - (p1 - p0)).max(floor) {
                labels[i].x0 -= d;
                labels[i].x1 -= d;
                break x0 - d;
            }
            row += 1;
        };
        labels.push(LabelPlace {
            line: x,
            x0,
            x1: x0 + bw,
            row,
        });
    }
    labels
}

/// Labels in one row, in the order of their lines, at least `gap` apart and within `bounds`,
/// each as near its line as the others allow: a run of labels that would overlap is set
/// side by side, centred on the mean of its labels' ideal positions (least squares), and runs
/// are merged until none overlap (pool-adjacent-violators). `None` when the row is too
/// narrow for all of them.
fn spread_labels(items: &[(f64, f64)], (lo, hi): (f64, f64), gap: f64) -> Option<Vec<LabelPlace>> {
    let n = items.len();
    // offset of each label's left edge from the first's when set side by side
    let mut offset = Vec::with_capacity(n);
    let mut acc = 0.0;
    for &(_, bw) in items {
        offset.push(acc);
        acc += bw + gap;
    }
    let total = acc - gap;
    if n == 0 || total > hi - lo {
        return (n == 0).then(Vec::new);
    }
    let width = |a: usize, b: usize| offset[b - 1] - offset[a] + items[b - 1].1;
    // the best left edge of labels a..b set side by side, within the bounds
    let left = |a: usize, b: usize| {
        let mean = (a..b)
            .map(|k| items[k].0 - 0.5 * items[k].1 - (offset[k] - offset[a]))
            .sum::<f64>()
            / (b - a) as f64;
        mean.clamp(lo, hi - width(a, b))
    };
    // runs as (first, end, left edge)
    let mut runs: Vec<(usize, usize, f64)> = Vec::new();
    for k in 0..n {
        runs.push((k, k + 1, left(k, k + 1)));
        while runs.len() >= 2 {
            let (a0, a1, al) = runs[runs.len() - 2];
            let (_, b1, bl) = runs[runs.len() - 1];
            if al + width(a0, a1) + gap <= bl + 1e-9 {
                break;
            }
            runs.pop();
            let last = runs.len() - 1;
            runs[last] = (a0, b1, left(a0, b1));
        }
    }
    let mut out = Vec::with_capacity(n);
    for (a, b, l) in runs {
        for k in a..b {
            let x0 = l + offset[k] - offset[a];
            out.push(LabelPlace {
                line: items[k].0,
                x0,
                x1: x0 + items[k].1,
                row: 0,
            });
        }
    }
    Some(out)
}

/// Whether the legend goes right of the plot area: for [`Legend::InsideOrRight`], when its best
/// place inside covers drawn data or a marker line (a trial layout, drawn into a discarded SVG,
/// tells; the pixel layout is the same for SVG and PNG).
fn legend_right(fig: &Figure, plan: &Plan<'_>) -> Result<bool, PlotError> {
    if fig.legend != Legend::InsideOrRight {
        return Ok(false);
    }
    let mut scratch = String::new();
    let previous = SVG_POLYLINES.with(|c| c.borrow_mut().replace(Vec::new()));
    let covered = {
        let root =
            SVGBackend::with_string(&mut scratch, (fig.width, fig.height)).into_drawing_area();
        let mut texts = Texts {
            svg: true,
            ops: Vec::new(),
        };
        draw_figure(&root, fig, plan, &mut texts, false)
    };
    SVG_POLYLINES.with(|c| *c.borrow_mut() = previous);
    Ok(covered?.is_some_and(|n| n > 0))
}

/// Renders a figure as a self-contained SVG document.
///
/// The SVG references nothing external: text is SVG `<text>` in the font family
/// [`FONT_FAMILY`] (laid out with the metrics of the bundled DejaVu Sans), lines are
/// `<polyline>`s. Long line series are decimated per pixel column (see the crate docs), so a
/// 10⁵-point time history stays far below 1 MB. Identical figures give identical bytes.
///
/// # Errors
/// [`PlotError::Empty`] if no series has a point; [`PlotError::NonFinite`] /
/// [`PlotError::NonFiniteMarker`] for NaN or infinite data; [`PlotError::InvalidRange`],
/// [`PlotError::NonPositiveLogRange`], [`PlotError::NoPositiveData`] for ranges;
/// [`PlotError::InvalidSize`]; [`PlotError::Backend`] if plotters fails.
///
/// ```
/// use tlp_surge_plot::{render_svg, Figure, LineStyle, Series};
/// let fig = Figure::new("t", "time [s]", "x [m]")
///     .with_series(Series::for_method("rk4", LineStyle::Solid, [(0.0, 0.0), (1.0, 1.0)]));
/// let svg = render_svg(&fig)?;
/// assert!(svg.starts_with("<svg"));
/// # Ok::<(), tlp_surge_plot::PlotError>(())
/// ```
pub fn render_svg(fig: &Figure) -> Result<String, PlotError> {
    ensure_font()?;
    let plan = plan(fig)?;
    let right = legend_right(fig, &plan)?;
    let mut out = String::new();
    SVG_POLYLINES.with(|c| *c.borrow_mut() = Some(Vec::new()));
    let drawn = (|| {
        let root = SVGBackend::with_string(&mut out, (fig.width, fig.height)).into_drawing_area();
        let mut texts = Texts {
            svg: true,
            ops: Vec::new(),
        };
        draw_figure(&root, fig, &plan, &mut texts, right)?;
        root.present().map_err(backend_err)
    })();
    let polylines = SVG_POLYLINES
        .with(|c| c.borrow_mut().take())
        .unwrap_or_default();
    drawn?;
    Ok(insert_polylines(&out, &polylines))
}

/// Renders a figure as an 8-bit RGB PNG of `fig.width` x `fig.height` pixels.
///
/// Text is rasterised from the bundled DejaVu Sans (no system fonts) by this crate: glyph
/// outlines at sub-pixel pen positions (advances and kerning of the font), anti-aliased
/// and blended into the image, at the same size and anchoring as the SVG text.
/// Deterministic: the same figure gives the same bytes.
///
/// # Errors
/// As [`render_svg`], plus [`PlotError::Png`] if encoding fails.
///
/// ```
/// use tlp_surge_plot::{render_png, Figure, LineStyle, Series};
/// let fig = Figure::new("t", "time [s]", "x [m]")
///     .with_series(Series::for_method("rk4", LineStyle::Solid, [(0.0, 0.0), (1.0, 1.0)]));
/// let png = render_png(&fig)?;
/// assert_eq!(&png[1..4], b"PNG");
/// # Ok::<(), tlp_surge_plot::PlotError>(())
/// ```
pub fn render_png(fig: &Figure) -> Result<Vec<u8>, PlotError> {
    ensure_font()?;
    let plan = plan(fig)?;
    let right = legend_right(fig, &plan)?;
    let (w, h) = (fig.width, fig.height);
    let mut buf = vec![255u8; w as usize * h as usize * 3];
    let mut texts = Texts {
        svg: false,
        ops: Vec::new(),
    };
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        draw_figure(&root, fig, &plan, &mut texts, right)?;
        root.present().map_err(backend_err)?;
    }
    for op in &texts.ops {
        text::blend(&mut buf, w, h, op)?;
    }
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc
            .write_header()
            .map_err(|e| PlotError::Png(e.to_string()))?;
        writer
            .write_image_data(&buf)
            .map_err(|e| PlotError::Png(e.to_string()))?;
        writer.finish().map_err(|e| PlotError::Png(e.to_string()))?;
    }
    Ok(out)
}

/// Renders a figure as an 8-bit RGBA PNG at `scale` times its size (e.g. 2 for print: a
/// 900 x 560 figure gives 1800 x 1120 pixels), by rasterising the SVG of [`render_svg`] with
/// resvg. Text uses the bundled DejaVu Sans only (no system fonts); lines and text stay sharp
/// at any scale. Deterministic: the same figure and scale give the same bytes.
///
/// # Errors
/// As [`render_svg`]; [`PlotError::InvalidScale`] when `scale` is not finite or outside
/// [0.25, 8]; [`PlotError::Png`] if the SVG cannot be rasterised or the PNG encoded.
///
/// ```
/// use tlp_surge_plot::{render_png_scaled, Figure, LineStyle, Series};
/// let fig = Figure::new("t", "time [s]", "x [m]")
///     .with_series(Series::for_method("rk4", LineStyle::Solid, [(0.0, 0.0), (1.0, 1.0)]));
/// let png = render_png_scaled(&fig, 2.0)?;
/// assert_eq!(&png[1..4], b"PNG");
/// // The width in the IHDR chunk is twice the figure's.
/// assert_eq!(u32::from_be_bytes([png[16], png[17], png[18], png[19]]), 2 * fig.width);
/// # Ok::<(), tlp_surge_plot::PlotError>(())
/// ```
pub fn render_png_scaled(fig: &Figure, scale: f64) -> Result<Vec<u8>, PlotError> {
    if !(scale.is_finite() && (0.25..=8.0).contains(&scale)) {
        return Err(PlotError::InvalidScale { scale });
    }
    let svg = render_svg(fig)?;
    let mut options = resvg::usvg::Options::default();
    {
        let db = options.fontdb_mut();
        db.load_font_data(FONT_BYTES.to_vec());
        db.set_sans_serif_family("DejaVu Sans");
    }
    let tree = resvg::usvg::Tree::from_str(&svg, &options)
        .map_err(|e| PlotError::Png(format!("SVG not understood by the rasteriser: {e}")))?;
    let w = (f64::from(fig.width) * scale).round() as u32;
    let h = (f64::from(fig.height) * scale).round() as u32;
    let mut pixmap = resvg::tiny_skia::Pixmap::new(w, h)
        .ok_or_else(|| PlotError::Png(format!("cannot allocate {w} x {h} pixels")))?;
    pixmap.fill(resvg::tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::from_scale(scale as f32, scale as f32),
        &mut pixmap.as_mut(),
    );
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc
            .write_header()
            .map_err(|e| PlotError::Png(e.to_string()))?;
        writer
            .write_image_data(pixmap.data())
            .map_err(|e| PlotError::Png(e.to_string()))?;
        writer.finish().map_err(|e| PlotError::Png(e.to_string()))?;
    }
    Ok(out)
}

#[cfg(test)]
mod label_layout_tests {
    use super::*;

    /// Every pair of boxes is at least `LABEL_GAP` apart, inside the bounds, in line order;
    /// with leaders, each leader runs from its line at the plot's top edge (y = 1) to its box's
    /// lower edge (y = 0) and no two leaders cross, so no leader passes through another label.
    fn check(items: &[(f64, f64)], bounds: (f64, f64), places: &[LabelPlace], leaders: bool) {
        assert_eq!(places.len(), items.len());
        for (p, &(line, bw)) in places.iter().zip(items) {
            assert!((p.line - line).abs() < 1e-12);
            assert!((p.x1 - p.x0 - bw).abs() < 1e-9, "{p:?} width {bw}");
            assert!(
                p.x0 >= bounds.0 - 1e-9 && p.x1 <= bounds.1 + 1e-9,
                "{p:?} out of {bounds:?}"
            );
        }
        for (i, a) in places.iter().enumerate() {
            for b in &places[i + 1..] {
                if a.row == b.row {
                    let apart = if a.x0 <= b.x0 {
                        b.x0 - a.x1
                    } else {
                        a.x0 - b.x1
                    };
                    assert!(apart >= LABEL_GAP - 1e-9, "{a:?} and {b:?} overlap");
                }
            }
        }
        if leaders {
            assert!(places.iter().all(|p| p.row == 0));
            let foot = |p: &LabelPlace| p.line.clamp(p.x0 + 4.0, p.x1 - 4.0);
            for w in places.windows(2) {
                assert!(w[0].x1 < w[1].x0, "boxes out of line order: {w:?}");
                // two segments between y = 0 and y = 1 cross iff their order swaps
                assert!(w[0].line <= w[1].line && foot(&w[0]) < foot(&w[1]), "{w:?}");
            }
            // a leader's foot is inside its own box, so it meets no other box
            for p in places {
                assert!(foot(p) >= p.x0 && foot(p) <= p.x1);
            }
        }
    }

    /// fig-bins-100s: printed 1.17, exact 1.1708, HPM alpha 1.1744 and printed 1.19 within 25 px
    /// of each other (issue 19.15): one row, side by side, leaders, each label near its line.
    #[test]
    fn crowded_labels_spread_into_one_row_with_leaders() {
        let items = [
            (535.0, 132.0),
            (537.0, 134.0),
            (546.0, 136.0),
            (558.0, 132.0),
        ];
        let bounds = (2.0, 898.0);
        let (places, leaders) = layout_marker_labels(&items, bounds);
        assert!(leaders);
        check(&items, bounds, &places, leaders);
        // the run is centred on its lines: the mean box centre is the mean line (least squares)
        let mean_line = items.iter().map(|i| i.0).sum::<f64>() / 4.0;
        let mean_centre = places.iter().map(|p| 0.5 * (p.x0 + p.x1)).sum::<f64>() / 4.0;
        assert!(
            (mean_line - mean_centre).abs() < 1e-9,
            "{mean_line} {mean_centre}"
        );
        // and packed: no wider than the labels and gaps
        let span = places[3].x1 - places[0].x0;
        assert!((span - (534.0 + 3.0 * LABEL_GAP)).abs() < 1e-9, "{span}");
    }

    /// Labels far apart stay centred on their lines, without leaders (figures without crowded
    /// markers draw as before).
    #[test]
    fn sparse_labels_stay_centred_on_their_lines() {
        let items = [(100.0, 60.0), (400.0, 80.0), (700.0, 60.0)];
        let (places, leaders) = layout_marker_labels(&items, (2.0, 898.0));
        assert!(!leaders);
        check(&items, (2.0, 898.0), &places, leaders);
        for (p, i) in places.iter().zip(&items) {
            assert_eq!(p.row, 0);
            assert!((0.5 * (p.x0 + p.x1) - i.0).abs() < 1e-12);
        }
    }

    /// A crowd at the right edge is pushed left inside the bounds; a row too narrow for all
    /// labels falls back to stacked rows.
    #[test]
    fn bounds_are_kept_and_a_full_row_stacks() {
        let items = [(880.0, 120.0), (884.0, 120.0), (890.0, 120.0)];
        let (places, leaders) = layout_marker_labels(&items, (2.0, 898.0));
        assert!(leaders);
        check(&items, (2.0, 898.0), &places, leaders);
        assert!((places[2].x1 - 898.0).abs() < 1e-9);
        let many: Vec<(f64, f64)> = (0..8).map(|k| (400.0 + k as f64, 150.0)).collect();
        let (places, leaders) = layout_marker_labels(&many, (2.0, 898.0));
        assert!(!leaders);
        check(&many, (2.0, 898.0), &places, leaders);
        assert!(places.iter().any(|p| p.row > 0));
    }

    /// Many random crowds (a fixed-seed generator): every layout keeps the invariants.
    #[test]
    fn random_crowds_keep_the_invariants() {
        let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..2000 {
            let n = 1 + (next() * 6.0) as usize;
            let mut items: Vec<(f64, f64)> = (0..n)
                .map(|_| (2.0 + next() * 896.0, 30.0 + next() * 170.0))
                .collect();
            items.sort_by(|a, b| a.0.total_cmp(&b.0));
            let (places, leaders) = layout_marker_labels(&items, (2.0, 898.0));
            check(&items, (2.0, 898.0), &places, leaders);
        }
    }
}
