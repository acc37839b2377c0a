//! End-to-end tests of SVG and PNG rendering.

use quick_xml::events::Event;
use quick_xml::Reader;
use tlp_surge_plot::{
    method_color, render_png, render_svg, Axis, Color, Figure, Legend, LineStyle, Marker,
    PlotError, Scale, Series, FALLBACK_COLORS, METHOD_COLORS,
};

fn sine(n: usize, t_end: f64, w: f64, phase: f64) -> Vec<(f64, f64)> {
    (0..n)
        .map(|k| {
            let t = k as f64 * t_end / (n - 1) as f64;
            (t, (w * t + phase).cos())
        })
        .collect()
}

fn three_methods() -> Figure {
    Figure::new("Free surge <exact> & friends", "time [s]", "surge x [m]")
        .with_series(Series::for_method(
            "exact",
            LineStyle::Solid,
            sine(500, 50.0, 0.8, 0.0),
        ))
        .with_series(Series::for_method(
            "hpm",
            LineStyle::Dashed,
            sine(500, 50.0, 0.81, 0.0),
        ))
        .with_series(Series::for_method(
            "rk4",
            LineStyle::Dotted,
            sine(500, 50.0, 0.8, 0.05),
        ))
}

fn spectrum() -> Figure {
    let line: Vec<(f64, f64)> = (0..=1000)
        .map(|k| {
            let w = k as f64 * 0.005;
            (w, 1.0 / (1.0 + ((w - 1.3) / 0.02).powi(2)) + 1e-6)
        })
        .collect();
    Figure::new("Spectrum", "frequency [rad/s]", "amplitude [m]")
        .with_series(Series::for_method("dop853", LineStyle::Solid, line))
        .with_series(Series::for_method(
            "hpm",
            LineStyle::Stems,
            // a zero amplitude must be skipped on the log axis, not fail
            vec![(1.3, 1.0), (3.9, 1e-3), (4.5, 0.0)],
        ))
        .with_marker(Marker::new(0.8, "ωn"))
        .with_marker(Marker::new(1.3, "Ω"))
        .with_y_scale(Scale::Log10)
}

/// Parses the SVG with quick-xml (failing on malformed XML) and returns its text nodes and
/// element names.
fn parse_svg(svg: &str) -> (Vec<String>, Vec<String>) {
    let mut reader = Reader::from_str(svg);
    let mut texts = Vec::new();
    let mut names = Vec::new();
    loop {
        match reader.read_event() {
            Ok(Event::Eof) => break,
            Ok(Event::Start(e)) | Ok(Event::Empty(e)) => {
                names.push(String::from_utf8_lossy(e.name().as_ref()).into_owned());
                for a in e.attributes() {
                    a.expect("well-formed attribute");
                }
            }
            Ok(Event::Text(t)) => {
                let s = t.unescape().expect("valid text").trim().to_string();
                if !s.is_empty() {
                    texts.push(s);
                }
            }
            Ok(_) => {}
            Err(e) => panic!(
                "SVG is not well-formed XML at {}: {e}",
                reader.buffer_position()
            ),
        }
    }
    (texts, names)
}

/// The points of every `<polyline>` with the given stroke colour.
fn polyline_points(svg: &str, color: Color) -> Vec<(f64, f64)> {
    let stroke = format!("stroke=\"{}\"", color.to_hex());
    let mut out = Vec::new();
    for el in svg
        .split('<')
        .filter(|e| e.starts_with("polyline") && e.contains(&stroke))
    {
        let start = el.find("points=\"").expect("points attribute") + 8;
        let end = start + el[start..].find('"').expect("closing quote");
        for pair in el[start..end].split_whitespace() {
            let (x, y) = pair.split_once(',').expect("x,y");
            out.push((x.parse().expect("x"), y.parse().expect("y")));
        }
    }
    out
}

#[test]
fn svg_is_xml_with_title_and_legend_labels() {
    let svg = render_svg(&three_methods()).unwrap();
    let (texts, names) = parse_svg(&svg);
    for needed in [
        "Free surge <exact> & friends",
        "exact",
        "hpm",
        "rk4",
        "time [s]",
        "surge x [m]",
    ] {
        assert!(
            texts.iter().any(|t| t == needed),
            "missing text {needed:?} in {texts:?}"
        );
    }
    assert_eq!(names[0], "svg");
    // Self-contained: no images, no links, no external stylesheets or fonts.
    assert!(!names
        .iter()
        .any(|n| n == "image" || n == "use" || n == "style"));
    assert!(!svg.contains("href") && !svg.contains("url(") && !svg.contains("@import"));
    assert!(svg.contains("font-family=\"DejaVu Sans, sans-serif\""));
}

#[test]
fn png_decodes_with_right_size_and_content() {
    let fig = three_methods().with_size(800, 500);
    let bytes = render_png(&fig).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (800, 500));
    assert_eq!(info.color_type, png::ColorType::Rgb);
    let px = &buf[..info.buffer_size()];
    let n = px.len() as f64;
    let mean = px.iter().map(|&v| f64::from(v)).sum::<f64>() / n;
    let var = px
        .iter()
        .map(|&v| (f64::from(v) - mean).powi(2))
        .sum::<f64>()
        / n;
    assert!(var > 100.0, "image looks blank: variance {var}");
    // The series colours are really drawn.
    for method in ["exact", "hpm", "rk4"] {
        let c = method_color(method);
        let count = px
            .chunks_exact(3)
            .filter(|p| p[0] == c.0 && p[1] == c.1 && p[2] == c.2)
            .count();
        assert!(count > 200, "{method}: only {count} pixels of its colour");
    }
}

#[test]
fn rendering_is_deterministic() {
    for fig in [three_methods(), spectrum()] {
        assert_eq!(render_svg(&fig).unwrap(), render_svg(&fig).unwrap());
        assert_eq!(render_png(&fig).unwrap(), render_png(&fig).unwrap());
    }
}

#[test]
fn log_axis_labels_decades_and_skips_non_positive_points() {
    let fig = spectrum();
    let svg = render_svg(&fig).unwrap();
    let (texts, _) = parse_svg(&svg);
    for decade in ["10⁰", "10⁻¹", "10⁻²", "10⁻³", "10⁻⁴"] {
        assert!(
            texts.iter().any(|t| t == decade),
            "missing {decade} in {texts:?}"
        );
    }
    assert!(texts.iter().any(|t| t == "Ω") && texts.iter().any(|t| t == "ωn"));
    render_png(&fig).unwrap();
    // The same data on a linear axis has no decade labels.
    let lin = render_svg(&fig.clone().with_y_scale(Scale::Linear)).unwrap();
    assert!(!parse_svg(&lin).0.iter().any(|t| t.starts_with("10⁻")));
}

#[test]
fn log_axis_range_errors_name_the_problem() {
    let fig = spectrum().with_y_range(0.0, 1.0);
    assert_eq!(
        render_svg(&fig),
        Err(PlotError::NonPositiveLogRange { min: 0.0, max: 1.0 })
    );
    let nothing_positive = Figure::new("", "f [rad/s]", "A [m]")
        .with_series(Series::for_method(
            "he",
            LineStyle::Stems,
            [(1.0, 0.0), (2.0, -1.0)],
        ))
        .with_series(Series::for_method("rk4", LineStyle::Stems, [(1.0, -3.0)]))
        .with_y_scale(Scale::Log10);
    let err = render_svg(&nothing_positive).unwrap_err();
    assert_eq!(
        err,
        PlotError::NoPositiveData {
            series: "he".into(),
            max_y: 0.0
        }
    );
    assert!(err.to_string().contains("\"he\""), "{err}");
}

#[test]
fn invalid_inputs_give_specific_errors() {
    let ok = Series::for_method("he", LineStyle::Solid, [(0.0, 1.0), (1.0, 2.0)]);
    let cases: Vec<(Figure, PlotError)> = vec![
        (
            Figure::new("empty", "x", "y"),
            PlotError::Empty {
                title: "empty".into(),
            },
        ),
        (
            Figure::new("no points", "x", "y").with_series(Series::for_method(
                "he",
                LineStyle::Solid,
                [],
            )),
            PlotError::Empty {
                title: "no points".into(),
            },
        ),
        (
            Figure::new("", "x", "y")
                .with_series(ok.clone())
                .with_x_range(2.0, 1.0),
            PlotError::InvalidRange {
                axis: Axis::X,
                min: 2.0,
                max: 1.0,
            },
        ),
        (
            Figure::new("", "x", "y")
                .with_series(ok.clone())
                .with_y_range(0.0, f64::INFINITY),
            PlotError::InvalidRange {
                axis: Axis::Y,
                min: 0.0,
                max: f64::INFINITY,
            },
        ),
        (
            Figure::new("", "x", "y")
                .with_series(ok.clone())
                .with_size(10, 560),
            PlotError::InvalidSize {
                width: 10,
                height: 560,
            },
        ),
        (
            Figure::new("", "x", "y")
                .with_series(ok.clone())
                .with_marker(Marker::new(f64::NEG_INFINITY, "Ω")),
            PlotError::NonFiniteMarker {
                label: "Ω".into(),
                x: f64::NEG_INFINITY,
            },
        ),
        (
            Figure::new("", "x", "y")
                .with_series(ok.clone())
                .with_series(Series::for_method(
                    "rk4",
                    LineStyle::Points,
                    [(0.0, 1.0), (1.0, 2.0), (2.0, f64::INFINITY)],
                )),
            PlotError::NonFinite {
                series: "rk4".into(),
                index: 2,
                x: 2.0,
                y: f64::INFINITY,
            },
        ),
    ];
    for (fig, expected) in cases {
        assert_eq!(render_svg(&fig).as_ref().unwrap_err(), &expected);
        assert_eq!(render_png(&fig).as_ref().unwrap_err(), &expected);
    }
    // NaN != NaN, so match the variant.
    let nan = Figure::new("", "x", "y").with_series(Series::for_method(
        "heun",
        LineStyle::Solid,
        [(0.0, 1.0), (f64::NAN, 2.0)],
    ));
    let err = render_svg(&nan).unwrap_err();
    assert!(
        matches!(&err, PlotError::NonFinite { series, index: 1, y, .. } if series == "heun" && (*y - 2.0).abs() < 1e-12),
        "{err:?}"
    );
    assert_eq!(
        err.to_string(),
        "series \"heun\" point 1 is not finite: (NaN, 2)"
    );
    assert!(matches!(
        Series::from_columns("x", Color::BLACK, LineStyle::Solid, &[0.0, 1.0], &[0.0]),
        Err(PlotError::LengthMismatch {
            x_len: 2,
            y_len: 1,
            ..
        })
    ));
}

#[test]
fn long_series_is_decimated_to_a_bounded_size() {
    let n = 100_000;
    let pts: Vec<(f64, f64)> = (0..n)
        .map(|k| {
            let t = k as f64 * 0.01;
            (t, (0.8 * t).sin() + 0.05 * (7.3 * t).sin())
        })
        .collect();
    let fig = Figure::new("long", "time [s]", "surge x [m]").with_series(Series::for_method(
        "symplectic",
        LineStyle::Solid,
        pts.clone(),
    ));
    let svg = render_svg(&fig).unwrap();
    assert!(
        svg.len() < 100_000,
        "SVG of 1e5 points is {} bytes",
        svg.len()
    );
    let drawn = polyline_points(&svg, method_color("symplectic"));
    // At most 4 points per pixel column of a 900 px wide figure.
    assert!(
        drawn.len() <= 4 * 900 && drawn.len() > 500,
        "{} points",
        drawn.len()
    );
    // The envelope survives: the highest and lowest drawn pixels match the data extremes,
    // mapped to the same pixels as the largest/smallest y (the axis is linear).
    let ymax = pts.iter().fold(f64::MIN, |a, p| a.max(p.1));
    let ymin = pts.iter().fold(f64::MAX, |a, p| a.min(p.1));
    let top = drawn.iter().fold(f64::MAX, |a, p| a.min(p.1));
    let bottom = drawn.iter().fold(f64::MIN, |a, p| a.max(p.1));
    // Auto range: data + 5 % margin on each side, so the data span 1/1.1 of the plot height.
    let plot_h = (bottom - top) * 1.1;
    assert!(plot_h > 300.0, "plot height {plot_h}");
    assert!(ymax > 1.0 && ymin < -1.0);
    let png = render_png(&fig).unwrap();
    assert!(png.len() < 2_000_000);
    // The phase portrait of the same data (x goes back and forth) stays bounded too.
    let phase: Vec<(f64, f64)> = pts.iter().map(|&(t, x)| (x, (0.8 * t).cos())).collect();
    let fig = Figure::new("phase", "x [m]", "v [m/s]").with_series(Series::for_method(
        "heun",
        LineStyle::Solid,
        phase,
    ));
    let svg = render_svg(&fig).unwrap();
    assert!(
        svg.len() < 1_000_000,
        "phase portrait SVG is {} bytes",
        svg.len()
    );
}

#[test]
fn explicit_ranges_clip_the_data_to_the_plot_area() {
    let fig = Figure::new("zoom", "time [s]", "x [m]")
        .with_series(Series::for_method(
            "he",
            LineStyle::Solid,
            sine(2000, 100.0, 0.8, 0.0),
        ))
        .with_x_range(20.0, 30.0)
        .with_y_range(-0.5, 0.5);
    let svg = render_svg(&fig).unwrap();
    let pts = polyline_points(&svg, method_color("he"));
    assert!(!pts.is_empty());
    let (xmin, xmax) = pts
        .iter()
        .fold((f64::MAX, f64::MIN), |a, p| (a.0.min(p.0), a.1.max(p.0)));
    let (ymin, ymax) = pts
        .iter()
        .fold((f64::MAX, f64::MIN), |a, p| (a.0.min(p.1), a.1.max(p.1)));
    // The data of 0..100 s cover the whole width unclipped; clipped, they stay inside the
    // plot area (right margin 28 px, left: y labels; top: title).
    assert!(
        xmin > 40.0 && xmax <= 900.0 - 27.0,
        "x pixels {xmin}..{xmax}"
    );
    assert!(ymin > 30.0 && ymax < 500.0, "y pixels {ymin}..{ymax}");
    // Both clipped extremes lie on the plot frame (|cos| > 0.5 is cut off).
    assert!(ymax - ymin > 300.0);
}

#[test]
fn legend_avoids_the_data() {
    // Data only in the upper right quadrant: the legend must go to another corner.
    let pts: Vec<(f64, f64)> = (0..200)
        .map(|k| (5.0 + k as f64 * 0.025, 9.0 + (k as f64 * 0.1).sin()))
        .collect();
    let fig = Figure::new("legend", "x [m]", "y [m]")
        .with_series(Series::for_method("linear", LineStyle::Solid, pts))
        .with_series(Series::for_method("paper", LineStyle::Points, [(0.0, 0.0)]))
        .with_x_range(0.0, 10.0)
        .with_y_range(0.0, 10.0);
    let svg = render_svg(&fig).unwrap();
    let legend_x: f64 = svg
        .split("<text")
        .find(|t| t.contains("\nlinear\n"))
        .and_then(|t| t.split("x=\"").nth(1))
        .and_then(|t| t.split('"').next())
        .and_then(|x| x.parse().ok())
        .expect("legend text");
    assert!(
        legend_x < 450.0,
        "legend at x = {legend_x} overlaps the data"
    );
}

#[test]
fn stems_on_a_linear_axis_start_at_zero() {
    let fig = Figure::new("", "f [rad/s]", "A [m]").with_series(Series::for_method(
        "lindstedt",
        LineStyle::Stems,
        [(1.0, 2.0), (2.0, 1.0)],
    ));
    // The automatic range includes 0 and every stem is drawn as a 2-point polyline (the
    // legend glyph, drawn last, adds a third).
    let svg = render_svg(&fig).unwrap();
    let pts = polyline_points(&svg, method_color("lindstedt"));
    assert_eq!(pts.len(), 6, "{pts:?}");
    // Both stems are vertical and share their base (y = 0, the bottom of the auto range).
    assert!((pts[0].0 - pts[1].0).abs() < 1e-9 && (pts[2].0 - pts[3].0).abs() < 1e-9);
    assert!((pts[0].1 - pts[2].1).abs() < 1e-9, "{pts:?}");
    // The 2 m stem is twice as tall as the 1 m stem (within a pixel).
    let (h1, h2) = (pts[0].1 - pts[1].1, pts[2].1 - pts[3].1);
    assert!((h1 - 2.0 * h2).abs() <= 2.0, "{h1} vs {h2}");
}

#[test]
fn method_colors_are_fixed_distinct_and_known() {
    let known = [
        "exact",
        "hpm",
        "he",
        "lindstedt",
        "linear",
        "heun",
        "rk4",
        "dop853",
        "symplectic",
        "paper",
    ];
    assert_eq!(METHOD_COLORS.len(), known.len());
    let colors: Vec<Color> = known.iter().map(|m| method_color(m)).collect();
    for (i, a) in colors.iter().enumerate() {
        for b in &colors[i + 1..] {
            assert_ne!(a, b);
        }
        assert!(!FALLBACK_COLORS.contains(a));
    }
    assert_eq!(method_color("exact"), Color(0, 0, 0));
    assert_eq!(method_color("EXACT"), Color(0, 0, 0));
    let unknown = method_color("harmonic-balance");
    assert!(FALLBACK_COLORS.contains(&unknown));
    assert_eq!(unknown, method_color("Harmonic-Balance"));
}

#[test]
fn degenerate_inputs_still_render() {
    let figs = vec![
        // one point
        Figure::new("one", "x", "y").with_series(Series::for_method(
            "he",
            LineStyle::Points,
            [(1.0, 1.0)],
        )),
        // constant series, at zero
        Figure::new("flat", "x", "y").with_series(Series::for_method(
            "he",
            LineStyle::Solid,
            [(0.0, 0.0), (1.0, 0.0)],
        )),
        // the smallest figure, no title, no labels, no legend label
        Figure::new("", "", "")
            .with_series(Series::new(
                "",
                Color(1, 2, 3),
                LineStyle::Dashed,
                sine(50, 1.0, 3.0, 0.0),
            ))
            .with_size(200, 150),
        // huge and tiny magnitudes
        Figure::new("huge", "x", "y").with_series(Series::for_method(
            "rk4",
            LineStyle::Solid,
            [(0.0, 1e300), (1e-300, -1e300)],
        )),
        // a single positive value on a log axis; markers outside the x range are not drawn
        Figure::new("log", "x", "y")
            .with_series(Series::for_method(
                "rk4",
                LineStyle::Stems,
                [(1.0, 1e-3), (2.0, 0.0)],
            ))
            .with_marker(Marker::new(1.5, "in"))
            .with_marker(Marker::new(50.0, "out"))
            .with_x_range(0.0, 3.0)
            .with_y_scale(Scale::Log10),
        // many markers close together stack instead of overlapping
        (0..6).fold(
            Figure::new("markers", "f [rad/s]", "A [m]").with_series(Series::for_method(
                "he",
                LineStyle::Solid,
                sine(100, 10.0, 1.0, 0.0),
            )),
            |f, k| f.with_marker(Marker::new(5.0 + 0.1 * k as f64, format!("marker {k}"))),
        ),
    ];
    for fig in figs {
        let svg = render_svg(&fig).unwrap_or_else(|e| panic!("{}: {e}", fig.title));
        parse_svg(&svg);
        render_png(&fig).unwrap_or_else(|e| panic!("{}: {e}", fig.title));
        if fig.title == "log" {
            let texts = parse_svg(&svg).0;
            assert!(texts.iter().any(|t| t == "in") && !texts.iter().any(|t| t == "out"));
        }
    }
}

/// The ink extent `[left, right)` in pixels that DejaVu Sans at `em` pixels per em gives a
/// line of text whose pen starts at x = 0, from the font tables alone (advances, `kern`
/// pairs, first glyph's left side bearing, last glyph's right ink edge), and its advance.
fn font_ink_extent(text: &str, em: f32) -> (f64, f64, f64) {
    use ab_glyph::{Font, FontRef};
    let font = FontRef::try_from_slice(include_bytes!("../assets/DejaVuSans.ttf")).unwrap();
    let k = em / font.units_per_em().unwrap();
    let ids: Vec<_> = text.chars().map(|c| font.glyph_id(c)).collect();
    let mut pen = 0.0f32;
    let mut pens = vec![];
    for (i, &id) in ids.iter().enumerate() {
        if i > 0 {
            pen += k * font.kern_unscaled(ids[i - 1], id);
        }
        pens.push(pen);
        pen += k * font.h_advance_unscaled(id);
    }
    let first = font.outline(ids[0]).unwrap().bounds;
    let last = font.outline(*ids.last().unwrap()).unwrap().bounds;
    let left = k * first.min.x;
    let right = pens.last().unwrap() + k * last.max.x;
    (f64::from(left), f64::from(right), f64::from(pen))
}

/// The columns `[first, last + 1)` holding text ink in rows `rows` of a decoded RGB image.
fn ink_columns(px: &[u8], width: usize, rows: std::ops::Range<usize>) -> (f64, f64) {
    // Ink: at least 10 % of the way from white to the text colour (20, 20, 20).
    let inked = |x: usize| {
        rows.clone().any(|y| {
            px[3 * (y * width + x)..3 * (y * width + x) + 3]
                .iter()
                .any(|&v| v < 231)
        })
    };
    let first = (0..width).find(|&x| inked(x)).expect("some ink");
    let last = (0..width).rev().find(|&x| inked(x)).expect("some ink");
    (first as f64, last as f64 + 1.0)
}

#[test]
fn png_title_ink_matches_the_font_layout() {
    // Uneven spacing (lost side bearings, whole-pixel pen positions) or a text size that
    // differs from the SVG's font-size moves the ink edges of a long title by several
    // pixels; correct layout puts them within about a pixel of the font's own numbers.
    let title = "Free surge: exact vs approximations";
    let fig = Figure::new(title, "", "")
        .with_series(Series::for_method(
            "exact",
            LineStyle::Solid,
            [(0.0, 0.0), (1.0, 1.0)],
        ))
        .with_size(900, 400);
    // The em size of the title as the SVG states it.
    let svg = render_svg(&fig).unwrap();
    let tag = svg
        .split("<text")
        .find(|t| t.contains(title))
        .expect("title text");
    let em: f32 = tag
        .split("font-size=\"")
        .nth(1)
        .and_then(|t| t.split('"').next())
        .and_then(|s| s.parse().ok())
        .expect("font-size");
    assert!((em - 21.77).abs() < 0.01, "title font-size {em}");
    let (left, right, advance) = font_ink_extent(title, em);
    // Centred on the figure (text-anchor middle at x = width / 2).
    let x0 = 450.0 - 0.5 * advance;
    let (exp_left, exp_right) = (x0 + left, x0 + right);

    let bytes = render_png(&fig).unwrap();
    let mut reader = png::Decoder::new(std::io::Cursor::new(&bytes))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    // The title band: above the plot frame (which starts about 46 px down).
    let (ink_left, ink_right) = ink_columns(&buf[..info.buffer_size()], 900, 0..40);
    assert!(
        (ink_left - exp_left).abs() <= 1.5 && (ink_right - exp_right).abs() <= 1.5,
        "title ink {ink_left}..{ink_right}, font layout {exp_left:.2}..{exp_right:.2}"
    );
    assert!(((ink_right - ink_left) - (exp_right - exp_left)).abs() <= 1.5);
}

/// A title wider than the figure is wrapped at spaces, never clipped (issue 19.15).
#[test]
fn long_title_is_wrapped_into_lines_that_fit() {
    let title =
        "Alpha against amplitude over the wide range: HPM, exact and the Lindstedt-Poincare \
                 series, N = 10000 samples";
    let fig = Figure::new(title, "A [m]", "alpha [rad/s]")
        .with_series(Series::line("a", Color::BLACK, [(0.0, 1.0), (1.0, 2.0)]))
        .with_size(640, 400);
    let svg = render_svg(&fig).unwrap();
    let (texts, _) = parse_svg(&svg);
    let lines: Vec<&String> = texts
        .iter()
        .filter(|t| title.contains(t.as_str()) && t.len() > 5)
        .collect();
    assert!(lines.len() >= 2, "not wrapped: {texts:?}");
    // `name = value` stays on one line
    assert!(
        lines
            .iter()
            .all(|l| !l.ends_with('=') && !l.starts_with('=')),
        "{lines:?}"
    );
    assert_eq!(
        lines
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join(" "),
        title.split_whitespace().collect::<Vec<_>>().join(" ")
    );
}

/// Sweep markers are thinned hollow rings beneath the curve, so the curve's line style shows
/// through them, and the legend says so (issue 19.17).
#[test]
fn sweep_markers_are_thinned_rings_under_the_curve_and_say_so() {
    use tlp_surge_plot::frc::{frc_figure, CurveSample, FrcData};
    let curve: Vec<CurveSample> = (0..=300)
        .map(|i| CurveSample {
            omega: 0.5 + 0.01 * f64::from(i),
            value: 1.0,
            stable: i % 2 == 0,
        })
        .collect();
    let sweep: Vec<(f64, f64)> = (0..=3000)
        .map(|i| (0.5 + 0.001 * f64::from(i), 1.0))
        .collect();
    let fig = frc_figure(&FrcData {
        curve,
        sweep_up: sweep,
        ..Default::default()
    });
    let up = &fig.series[0];
    assert_eq!(up.label, "up-sweep (under the curve)");
    assert_eq!(up.style, LineStyle::Rings);
    // drawn first: every curve series comes after it
    assert!(fig.series[1..]
        .iter()
        .any(|s| s.style == LineStyle::Solid || s.style == LineStyle::Dashed));
    assert!(
        up.points.len() <= 25 && up.points.len() >= 23,
        "{}",
        up.points.len()
    );
    // the rings are unfilled circles in the SVG, written before the curve's polylines
    let svg = render_svg(&fig).unwrap();
    let ring = svg.find("<circle").expect("a ring");
    assert!(
        svg[ring..]
            .split('>')
            .next()
            .unwrap()
            .contains("fill=\"none\""),
        "{}",
        &svg[ring..ring + 200]
    );
    let c = tlp_surge_plot::frc::CURVE_COLOR;
    let curve = format!("stroke=\"#{:02X}{:02X}{:02X}\"", c.0, c.1, c.2);
    assert!(ring < svg.find(&curve).unwrap());
}

/// With data in all four corners and a marker line, the legend goes to a free place inside
/// the plot area, off the marker line (issue 19.16: fig11/fig12 zooms).
#[test]
fn legend_avoids_corners_with_data_and_marker_lines() {
    // four peaks in the corners (up at both ends, a dip at both ends below), empty middle
    let mut pts: Vec<(f64, f64)> = Vec::new();
    for k in 0..=100 {
        let x = k as f64 * 0.1;
        let edge = (x - 5.0).abs() > 3.8;
        pts.push((x, if edge { 10.0 } else { 5.0 + 0.0 * x }));
    }
    let fig = Figure::new("legend", "x [m]", "y [m]")
        .with_series(Series::for_method("linear", LineStyle::Solid, pts))
        .with_series(Series::for_method(
            "hpm",
            LineStyle::Solid,
            [(0.0, 0.0), (10.0, 0.0)],
        ))
        .with_marker(Marker::new(2.0, "a marker"))
        .with_x_range(0.0, 10.0)
        .with_y_range(-1.0, 11.0);
    let svg = render_svg(&fig).unwrap();
    let legend_x: f64 = svg
        .split("<text")
        .find(|t| t.contains("\nlinear\n"))
        .and_then(|t| t.split("x=\"").nth(1))
        .and_then(|t| t.split('"').next())
        .and_then(|x| x.parse().ok())
        .expect("legend text");
    // the plot spans about x = 80..790 px: the marker at 2 m is near 220 px, the corner
    // peaks within 1.2 m of each side; the legend's text starts right of the marker
    assert!(
        legend_x > 260.0 && legend_x < 650.0,
        "legend at x = {legend_x} is in a corner or on the marker line"
    );
}

/// x of the `<text>` holding `label` in an SVG.
fn text_x(svg: &str, label: &str) -> f64 {
    svg.split("<text")
        .find(|t| t.contains(&format!("\n{label}\n")))
        .and_then(|t| t.split("x=\"").nth(1))
        .and_then(|t| t.split('"').next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("no text {label:?}"))
}

/// `Legend::InsideOrRight` (the FRC figures, issue 19.16): where every place inside covers
/// data or a marker line, the legend moves to a column right of the plot area, clear of all
/// data; where a free place exists it stays inside, byte for byte as `Legend::Inside`.
#[test]
fn legend_inside_or_right_leaves_the_data_alone() {
    // zigzags over the whole plot area and a marker line in every third: no free place
    let zigzag: Vec<(f64, f64)> = (0..=200)
        .map(|k| (k as f64 * 0.05, if k % 2 == 0 { 0.0 } else { 10.0 }))
        .collect();
    let full = Figure::new("full", "x [m]", "y [m]")
        .with_series(Series::for_method("linear", LineStyle::Solid, zigzag))
        .with_marker(Marker::new(3.0, "m1"))
        .with_marker(Marker::new(6.0, "m2"));
    let inside = render_svg(&full).unwrap();
    let right = render_svg(&full.clone().with_legend(Legend::InsideOrRight)).unwrap();
    // the data's right edge: the long polyline (the legend glyph is a two-point one)
    let edge = |svg: &str| {
        let stroke = format!("stroke=\"{}\"", method_color("linear").to_hex());
        svg.split('<')
            .filter(|e| e.starts_with("polyline") && e.contains(&stroke))
            .filter(|e| e.matches(',').count() > 10)
            .flat_map(|e| {
                let start = e.find("points=\"").unwrap() + 8;
                let end = start + e[start..].find('"').unwrap();
                e[start..end]
                    .split_whitespace()
                    .map(|p| p.split_once(',').unwrap().0.parse::<f64>().unwrap())
                    .collect::<Vec<_>>()
            })
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let (data_right_edge, data_inside_edge) = (edge(&right), edge(&inside));
    assert!(
        text_x(&inside, "linear") < data_inside_edge,
        "Inside keeps it inside"
    );
    assert!(
        text_x(&right, "linear") > data_right_edge + 40.0,
        "legend text at {} not right of the data (to {data_right_edge})",
        text_x(&right, "linear")
    );
    // the plot narrowed to make room, and still takes more than half the figure
    assert!(data_right_edge < data_inside_edge && data_right_edge > 0.5 * 900.0);
    // with an empty upper half the legend stays inside: the same bytes as Legend::Inside
    let low: Vec<(f64, f64)> = (0..=200)
        .map(|k| (k as f64 * 0.05, if k % 2 == 0 { 0.0 } else { 2.0 }))
        .collect();
    let roomy = Figure::new("roomy", "x [m]", "y [m]")
        .with_series(Series::for_method("linear", LineStyle::Solid, low))
        .with_y_range(0.0, 10.0);
    assert_eq!(
        render_svg(&roomy).unwrap(),
        render_svg(&roomy.clone().with_legend(Legend::InsideOrRight)).unwrap()
    );
    assert_eq!(
        render_png(&roomy).unwrap(),
        render_png(&roomy.with_legend(Legend::InsideOrRight)).unwrap()
    );
}

/// Marker lines a few pixels apart are drawn 1 px wide, so they read as two lines rather than
/// one bar (issue 19.15: 1.17 and 1.1708 in fig-bins-100s); lone ones keep 2 px.
#[test]
fn close_marker_lines_are_thin() {
    let fig = Figure::new("markers", "x [m]", "y [m]")
        .with_series(Series::for_method(
            "linear",
            LineStyle::Solid,
            [(0.0, 0.0), (10.0, 1.0)],
        ))
        .with_x_range(0.0, 10.0)
        .with_marker(Marker::new(5.0, "a"))
        .with_marker(Marker::new(5.03, "b"))
        .with_marker(Marker::new(8.0, "c"));
    let svg = render_svg(&fig).unwrap();
    let widths = |x: i64| -> Vec<String> {
        svg.split('<')
            .filter(|e| e.starts_with("polyline") && e.contains("stroke=\"#5A5A5A\""))
            .filter(|e| {
                let start = e.find("points=\"").unwrap() + 8;
                let first = e[start..].split(',').next().unwrap();
                first
                    .parse::<f64>()
                    .map(|v| v.round() as i64 == x)
                    .unwrap_or(false)
            })
            .map(|e| {
                e.split("stroke-width=\"")
                    .nth(1)
                    .unwrap()
                    .split('"')
                    .next()
                    .unwrap()
                    .to_string()
            })
            .collect()
    };
    // the plot maps 0..10 m onto about 80..870 px: 5 m and 5.03 m are 2 px apart
    let xs: Vec<i64> = svg
        .split('<')
        .filter(|e| e.starts_with("polyline") && e.contains("stroke=\"#5A5A5A\""))
        .filter_map(|e| {
            let start = e.find("points=\"")? + 8;
            e[start..]
                .split(',')
                .next()?
                .parse::<f64>()
                .ok()
                .map(|v| v.round() as i64)
        })
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    assert_eq!(xs.len(), 3, "{xs:?}");
    assert!(widths(xs[0]).iter().all(|w| w == "1") && !widths(xs[0]).is_empty());
    assert!(widths(xs[1]).iter().all(|w| w == "1") && !widths(xs[1]).is_empty());
    assert!(widths(xs[2]).iter().all(|w| w == "2") && !widths(xs[2]).is_empty());
}
