//! Writes a gallery of example figures (SVG and PNG) to the directory given as argument.
//!
//! ```text
//! cargo run -p tlp-surge-plot --example gallery -- /tmp/gallery
//! ```
//!
//! The data are synthetic (closed-form curves), so the example needs only this crate.

use std::error::Error;
use std::path::{Path, PathBuf};

use tlp_surge_plot::{render_png, render_svg, Figure, LineStyle, Marker, Scale, Series};

fn write(dir: &Path, name: &str, fig: &Figure) -> Result<(), Box<dyn Error>> {
    let svg = render_svg(fig)?;
    std::fs::write(dir.join(format!("{name}.svg")), &svg)?;
    let png = render_png(fig)?;
    std::fs::write(dir.join(format!("{name}.png")), &png)?;
    println!("{name}: svg {} bytes, png {} bytes", svg.len(), png.len());
    Ok(())
}

/// A damped response with a small frequency error, standing in for an approximate method.
fn response(t: f64, w: f64, phase: f64) -> f64 {
    (-0.02 * t).exp() * (w * t + phase).cos() + 0.04 * (3.0 * w * t).cos() * (-0.02 * t).exp()
}

fn time_history() -> Figure {
    let n = 2000;
    let t: Vec<f64> = (0..=n).map(|k| k as f64 * 60.0 / n as f64).collect();
    let exact: Vec<(f64, f64)> = t.iter().map(|&t| (t, response(t, 0.80, 0.0))).collect();
    let hpm: Vec<(f64, f64)> = t.iter().map(|&t| (t, response(t, 0.805, 0.0))).collect();
    let rk4: Vec<(f64, f64)> = t.iter().map(|&t| (t, response(t, 0.80, 0.02))).collect();
    Figure::new(
        "Free surge: exact vs approximations",
        "time [s]",
        "surge x [m]",
    )
    .with_series(Series::for_method("exact", LineStyle::Solid, exact))
    .with_series(Series::for_method("hpm", LineStyle::Dashed, hpm))
    .with_series(Series::for_method("rk4", LineStyle::Dotted, rk4))
}

fn spectrum() -> Figure {
    let (wn, big_w) = (0.8, 1.3);
    // A continuous amplitude spectrum: Lorentzian peaks on a noise floor.
    let peak = |w: f64, w0: f64, a: f64| a / (1.0 + ((w - w0) / 0.01).powi(2));
    let line: Vec<(f64, f64)> = (1..=3000)
        .map(|k| {
            let w = k as f64 * 0.002;
            let a = peak(w, big_w, 1.0)
                + peak(w, wn, 0.08)
                + peak(w, 3.0 * big_w, 2e-3)
                + peak(w, 2.0 * big_w + wn, 1e-4)
                + 1e-7;
            (w, a)
        })
        .collect();
    let stems = vec![
        (big_w, 1.0),
        (wn, 0.08),
        (3.0 * big_w, 2e-3),
        (2.0 * big_w + wn, 1e-4),
        (5.0 * big_w, 3e-6),
    ];
    Figure::new(
        "Surge amplitude spectrum",
        "frequency [rad/s]",
        "amplitude [m]",
    )
    .with_series(Series::for_method("dop853", LineStyle::Solid, line).with_style(LineStyle::Solid))
    .with_series(Series::for_method("hpm", LineStyle::Stems, stems))
    .with_marker(Marker::new(wn, "ωₙ = 0.80 rad/s"))
    .with_marker(Marker::new(big_w, "Ω = 1.30 rad/s"))
    .with_marker(Marker::new(3.0 * big_w, "3Ω"))
    .with_y_scale(Scale::Log10)
}

fn long_series() -> Figure {
    let n = 100_000;
    let pts: Vec<(f64, f64)> = (0..n)
        .map(|k| {
            let t = k as f64 * 0.01;
            (
                t,
                (0.8 * t).sin() * (1.0 + 0.3 * (0.01 * t).sin()) + 0.05 * (7.3 * t).sin(),
            )
        })
        .collect();
    Figure::new("Long run: 10⁵ samples", "time [s]", "surge x [m]").with_series(Series::for_method(
        "symplectic",
        LineStyle::Solid,
        pts,
    ))
}

fn comparison_with_paper() -> Figure {
    let amp: Vec<f64> = (1..=20).map(|k| k as f64 * 0.5).collect();
    let freq = |a: f64| (0.64 + 0.75 * 0.02 * a * a).sqrt();
    let curve: Vec<(f64, f64)> = (0..=400)
        .map(|k| {
            let a = 0.5 + k as f64 * 9.5 / 400.0;
            (a, freq(a))
        })
        .collect();
    let lindstedt: Vec<(f64, f64)> = curve
        .iter()
        .map(|&(a, _)| (a, 0.8 + 0.75 * 0.02 * a * a / 1.6))
        .collect();
    let paper: Vec<(f64, f64)> = amp
        .iter()
        .map(|&a| (a, freq(a) * (1.0 + 0.01 * (a * 3.0).sin())))
        .collect();
    Figure::new("Backbone curve", "amplitude A [m]", "frequency ω [rad/s]")
        .with_series(Series::for_method("exact", LineStyle::Solid, curve))
        .with_series(Series::for_method(
            "lindstedt",
            LineStyle::Dashed,
            lindstedt,
        ))
        .with_series(Series::for_method("paper", LineStyle::Points, paper))
}

fn phase_portrait() -> Figure {
    let pts: Vec<(f64, f64)> = (0..=20_000)
        .map(|k| {
            let t = k as f64 * 0.005;
            let r = (-0.01 * t).exp();
            (r * (0.8 * t).cos(), -0.8 * r * (0.8 * t).sin())
        })
        .collect();
    Figure::new("Phase portrait", "surge x [m]", "velocity v [m/s]")
        .with_series(Series::for_method("heun", LineStyle::Solid, pts))
        .with_size(640, 560)
}

/// A small figure with crowded markers: labels stack in rows instead of overlapping.
fn small_crowded() -> Figure {
    let line: Vec<(f64, f64)> = (0..=600)
        .map(|k| {
            let w = k as f64 * 0.005;
            (w, 1.0 / (1.0 + ((w - 1.0) / 0.03).powi(2)) + 1e-3)
        })
        .collect();
    Figure::new("Crowded markers", "frequency [rad/s]", "amplitude [m]")
        .with_series(Series::for_method("he", LineStyle::Solid, line))
        .with_marker(Marker::new(0.9, "ω₁"))
        .with_marker(Marker::new(1.0, "Ω"))
        .with_marker(Marker::new(1.05, "ω₂"))
        .with_marker(Marker::new(1.1, "ω₃"))
        .with_y_scale(Scale::Log10)
        .with_size(520, 360)
}

fn main() -> Result<(), Box<dyn Error>> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .ok_or("usage: gallery <output directory>")?,
    );
    std::fs::create_dir_all(&dir)?;
    write(&dir, "time_history", &time_history())?;
    write(&dir, "spectrum_log", &spectrum())?;
    write(&dir, "long_series", &long_series())?;
    write(&dir, "backbone_paper", &comparison_with_paper())?;
    write(&dir, "phase_portrait", &phase_portrait())?;
    write(&dir, "small_crowded", &small_crowded())?;
    Ok(())
}
