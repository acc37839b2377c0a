//! SVG data lines keep sub-pixel positions (no stair steps on slowly varying curves) and stay
//! inside the plot area.
#![allow(missing_docs)]

use tlp_surge_plot::{render_svg, Figure, LineStyle, Series};

/// The points of the longest data polyline (the legend's sample line is another, short one).
fn data_points(svg: &str) -> Vec<(f64, f64)> {
    let mut best: Vec<(f64, f64)> = Vec::new();
    for part in svg.split("<polyline").skip(1) {
        if !part.contains("stroke-linejoin=\"round\"") {
            continue;
        }
        let pts = part
            .split("points=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap();
        let line: Vec<(f64, f64)> = pts
            .split_whitespace()
            .map(|p| {
                let (x, y) = p.split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect();
        if line.len() > best.len() {
            best = line;
        }
    }
    best
}

#[test]
fn slowly_varying_curve_has_sub_pixel_coordinates() {
    // A curve rising 30 px over 700 px: whole pixels would draw 30 steps.
    let pts: Vec<(f64, f64)> = (0..=200)
        .map(|i| (i as f64, 1.0 + 0.0005 * i as f64))
        .collect();
    let fig = Figure::new("slope", "x [-]", "y [-]")
        .with_series(Series::for_method("exact", LineStyle::Solid, pts))
        .with_y_range(0.9, 1.2);
    let svg = render_svg(&fig).unwrap();
    let drawn = data_points(&svg);
    assert!(drawn.len() > 100, "{}", drawn.len());
    let fractional = drawn.iter().filter(|p| p.1.fract().abs() > 1e-9).count();
    assert!(
        fractional > drawn.len() / 2,
        "{fractional} of {}",
        drawn.len()
    );
    // Consecutive y values move by a fraction of a pixel, never by whole-pixel jumps only.
    let steps: Vec<f64> = drawn.windows(2).map(|w| (w[1].1 - w[0].1).abs()).collect();
    assert!(steps.iter().all(|d| *d < 1.0), "{steps:?}");
}

#[test]
fn lines_stay_inside_the_plot_area_with_a_clipped_range() {
    let pts: Vec<(f64, f64)> = (0..=400)
        .map(|i| {
            let x = i as f64 / 40.0;
            (x, (3.0 * x).sin() * 2.0)
        })
        .collect();
    let fig = Figure::new("clip", "x [-]", "y [-]")
        .with_series(Series::for_method("heun", LineStyle::Solid, pts))
        .with_y_range(-1.0, 1.0);
    let svg = render_svg(&fig).unwrap();
    let drawn = data_points(&svg);
    let (ymin, ymax) = drawn
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    // The frame: the horizontal axis lines bound the data exactly.
    assert!(ymax - ymin > 300.0);
    let frame_bottom = svg
        .split("<polyline")
        .filter(|p| p.contains("stroke=\"#3C3C3C\""))
        .filter_map(|p| p.split("points=\"").nth(1))
        .filter_map(|p| p.split_whitespace().next())
        .filter_map(|p| p.split_once(','))
        .map(|(_, y)| y.parse::<f64>().unwrap())
        .fold(f64::MIN, f64::max);
    assert!(
        ymax <= frame_bottom + 1e-9,
        "{ymax} below the frame at {frame_bottom}"
    );
}

#[test]
fn scaled_png_is_twice_the_size_and_refuses_bad_scales() {
    use tlp_surge_plot::{render_png_scaled, PlotError};
    let fig = Figure::new("scaled", "x [-]", "y [-]").with_series(Series::for_method(
        "hpm",
        LineStyle::Dashed,
        (0..50).map(|i| (i as f64, (i as f64 / 5.0).sin())),
    ));
    let png = render_png_scaled(&fig, 2.0).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(&png));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (2 * fig.width, 2 * fig.height));
    // Not blank: dark text pixels and the method's colour are both present.
    let px: Vec<&[u8]> = buf[..info.buffer_size()].chunks(4).collect();
    assert!(px.iter().any(|p| p[0] < 60 && p[1] < 60 && p[2] < 60));
    assert!(
        px.iter().any(|p| p[0] > 180 && p[1] < 120 && p[2] < 40),
        "no HPM orange"
    );
    // Deterministic.
    assert_eq!(png, render_png_scaled(&fig, 2.0).unwrap());
    for bad in [0.0, -1.0, 100.0, f64::NAN] {
        let e = render_png_scaled(&fig, bad).unwrap_err();
        assert!(matches!(e, PlotError::InvalidScale { .. }), "{bad}: {e}");
        assert!(e.to_string().contains("0.25..=8"));
    }
}
