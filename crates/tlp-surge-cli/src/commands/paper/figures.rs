//! The report's figures: the paper's Figs 2-12 redrawn from our numbers, and the zooms beside them.

use super::format::{label, sci};
use super::Fig;
use tlp_surge::report::paper::{PaperResults, HISTORY};
use tlp_surge::report::Solver;
use tlp_surge_plot::{method_color, Color, Figure, LineStyle, Marker, Scale, Series};

fn style(s: Solver) -> LineStyle {
    match s {
        Solver::Exact => LineStyle::Solid,
        Solver::Hpm => LineStyle::Dashed,
        Solver::Linear => LineStyle::Dotted,
        Solver::Dop853 => LineStyle::Dotted,
        _ => LineStyle::Solid,
    }
}

fn series(name: &str, color_key: &str, style: LineStyle, xs: &[f64], ys: &[f64]) -> Series {
    Series {
        label: name.to_string(),
        color: method_color(color_key),
        style,
        points: xs.iter().copied().zip(ys.iter().copied()).collect(),
    }
}

fn figure(title: &str, x_label: &str, y_label: &str) -> Figure {
    Figure::new(title, x_label, y_label)
}

/// A log-scale amplitude spectrum of HPM, the numerical method (Heun) and the linear solution, as
/// the paper's Figs 6-12 show them. `pick`: 0 displacement, 1 velocity, 2 acceleration, 3 velocity
/// as omega times the displacement spectrum (Fig 7).
fn spectrum_figure(
    title: &str,
    y_label: &str,
    markers: &[Marker],
    spectra: &[tlp_surge::report::paper::MethodSpectra],
    pick: usize,
    floor: f64,
) -> Figure {
    let mut f = figure(title, "frequency ω [rad/s]", y_label);
    f.y_scale = Scale::Log10;
    f.markers = markers.to_vec();
    for s in spectra {
        if !matches!(s.method, Solver::Hpm | Solver::Heun | Solver::Linear) {
            continue;
        }
        let ys = match pick {
            0 => &s.displacement,
            1 => &s.velocity,
            2 => &s.acceleration,
            _ => &s.velocity_from_displacement,
        };
        f.series.push(series(
            label(s.method),
            s.method.name(),
            style(s.method),
            &s.omega,
            ys,
        ));
    }
    f.y_range = Some((floor, 3.0));
    f
}

pub(super) fn fig(file: &str, caption: String, figure: Figure) -> Fig {
    Fig {
        file: file.to_string(),
        caption,
        figure,
    }
}

/// A linear-axis zoom of spectra on [lo, hi] rad/s: the points inside, y from 0 to 115 % of the
/// largest (head-room for the legend), with `markers`.
#[allow(clippy::too_many_arguments)]
fn zoom_figure(
    title: &str,
    y_label: &str,
    markers: &[Marker],
    spectra: &[tlp_surge::report::paper::MethodSpectra],
    methods: &[Solver],
    pick: usize,
    (lo, hi): (f64, f64),
    stems: bool,
) -> Figure {
    let mut f = figure(title, "frequency ω [rad/s]", y_label);
    f.markers = markers.to_vec();
    // stems at the ends of the range keep a 2 % margin from the frame
    f.x_range = Some(if stems {
        (lo - 0.02 * (hi - lo), hi + 0.02 * (hi - lo))
    } else {
        (lo, hi)
    });
    let mut top = 0.0f64;
    for &m in methods {
        let Some(s) = spectra.iter().find(|s| s.method == m) else {
            continue;
        };
        let ys = match pick {
            0 => &s.displacement,
            1 => &s.velocity,
            2 => &s.acceleration,
            _ => &s.velocity_from_displacement,
        };
        let (xs, ys): (Vec<f64>, Vec<f64>) = s
            .omega
            .iter()
            .zip(ys)
            .filter(|(w, _)| **w >= lo && **w <= hi)
            .map(|(w, y)| (*w, *y))
            .unzip();
        top = ys.iter().fold(top, |t, y| t.max(*y));
        let st = if stems {
            if m == Solver::Exact {
                LineStyle::Stems
            } else {
                LineStyle::Points
            }
        } else {
            style(m)
        };
        f.series.push(series(label(m), m.name(), st, &xs, &ys));
    }
    f.y_range = Some((0.0, 1.3 * top.max(1e-12)));
    f
}

pub(super) fn figures(r: &PaperResults) -> Vec<Fig> {
    let mut figs = Vec::new();
    // Figures 2 and 3: the paper's range with Table 1's printed values, and a wide range.
    let t1 = |pick: &dyn Fn(&tlp_surge::report::Table1Entry) -> Option<f64>| -> Vec<(f64, f64)> {
        r.table1
            .iter()
            .filter_map(|e| pick(e).map(|x| (x, e.printed)))
            .collect()
    };
    let fig2_points = t1(&|e| ((e.eps - 0.1).abs() < 1e-12).then_some(e.amplitude));
    let fig3_points = t1(&|e| ((e.amplitude - 1.0).abs() < 1e-12).then_some(e.eps));
    for (curve, file, title, xl, paper_range, points) in [
        (
            &r.figure2,
            "fig2-alpha-vs-amplitude",
            "Fig. 2: perturbed frequency against initial amplitude (wn = 1 rad/s, eps = 0.1)",
            "initial amplitude A [m]",
            (0.0, 3.2),
            &fig2_points,
        ),
        (
            &r.figure3,
            "fig3-alpha-vs-eps",
            "Fig. 3: perturbed frequency against eps (wn = 1 rad/s, A = 1 m)",
            "eps [1/(m² s²)]",
            (0.0, 0.105),
            &fig3_points,
        ),
    ] {
        for wide in [false, true] {
            let mut f = figure(
                &format!("{title}{}", if wide { ", wide range" } else { "" }),
                xl,
                "frequency [rad/s]",
            );
            // The paper's range: curves sampled afresh on it (the stored curve is coarse there).
            let (xs, keep): (Vec<f64>, Vec<usize>) = curve
                .values
                .iter()
                .enumerate()
                .filter(|(_, v)| wide || **v <= paper_range.1 + 1e-12)
                .map(|(i, v)| (*v, i))
                .unzip();
            let col = |c: &[f64]| keep.iter().map(|&i| c[i]).collect::<Vec<f64>>();
            f.series = vec![
                series(
                    "exact (elliptic)",
                    "exact",
                    LineStyle::Solid,
                    &xs,
                    &col(&curve.exact),
                ),
                series(
                    "HPM, eq (17)",
                    "hpm",
                    LineStyle::Dashed,
                    &xs,
                    &col(&curve.hpm),
                ),
                series(
                    "He's HPM √(wn² + 3εA²/4)",
                    "he",
                    LineStyle::Dotted,
                    &xs,
                    &col(&curve.he),
                ),
            ];
            if wide {
                f.series.push(Series {
                    label: "printed Table 1".into(),
                    color: Color(0, 0, 0),
                    style: LineStyle::Points,
                    points: points.clone(),
                });
                figs.push(fig(
                    &format!("{}b{}-wide", &file[..4], &file[4..]),
                    format!(
                        "{title}, wide range (eps A²/wn² up to 100) where the formulas part; the Table 1 region is the first tenth of the axis."
                    ),
                    f,
                ));
            } else {
                f.x_range = Some(paper_range);
                f.series.push(Series {
                    label: "printed Table 1".into(),
                    color: Color(0, 0, 0),
                    style: LineStyle::Points,
                    points: points.clone(),
                });
                figs.push(fig(
                    file,
                    format!(
                        "{title}, over the paper's range, with the values printed in Table 1 as points. At this scale eq (17), He's formula and the exact frequency differ by at most {:.2}%.",
                        100.0 * r.table1.iter().map(|e| e.alpha_error.abs()).fold(0.0, f64::max)
                    ),
                    f,
                ));
            }
        }
    }
    let acc = &r.accuracy;
    let mut f = figure(
        "Accuracy of the frequency formulas against the exact frequency",
        "log10(eps A² / wn²)",
        "|relative error|",
    );
    f.y_scale = Scale::Log10;
    let abs = |v: &[f64]| v.iter().map(|e| e.abs()).collect::<Vec<_>>();
    let lx: Vec<f64> = acc.nonlinearity.iter().map(|l| l.log10()).collect();
    f.series = vec![
        series(
            "HPM, eq (17)",
            "hpm",
            LineStyle::Dashed,
            &lx,
            &abs(&acc.hpm),
        ),
        series("He's HPM", "he", LineStyle::Dotted, &lx, &abs(&acc.he)),
        series(
            "Lindstedt-Poincaré, 1st order",
            "lindstedt",
            LineStyle::Solid,
            &lx,
            &abs(&acc.lindstedt),
        ),
    ];
    figs.push(fig(
        "frequency-accuracy",
        format!(
            "Relative error of each frequency formula against the exact elliptic frequency, over five decades of the nonlinearity eps A²/wn². The eq (17) curve lies a factor {:.2}-{:.2} above He's everywhere.",
            acc.ratio_range.0, acc.ratio_range.1
        ),
        f,
    ));

    // Free vibration.
    let mut f = figure(
        "Free vibration x(t): wn = 1 rad/s, eps = 0.5, A = 1 m",
        "time t [s]",
        "displacement x [m]",
    );
    for (s, tr) in &r.free.histories {
        f.series
            .push(series(label(*s), s.name(), style(*s), &tr.t, &tr.x));
    }
    f.y_range = Some((-1.15, 2.2));
    figs.push(fig(
        "free-history",
        format!(
            "Free vibration, first {HISTORY} s of the 1000 s records: the linear solution runs at wn = 1 rad/s and is soon out of phase; HPM runs {:+.2}% fast (alpha against the exact frequency) and drifts ahead slowly; Heun (dt = 0.01 s) and DOP853 lie on the exact solution.",
            100.0 * (r.free.hpm_alpha / r.free.exact_frequency - 1.0)
        ),
        f,
    ));
    let markers_free = vec![Marker {
        x: r.free.exact_frequency,
        label: format!("exact {:.4} rad/s", r.free.exact_frequency),
    }];
    let markers_zoom = vec![
        Marker {
            x: r.free.exact_frequency,
            label: format!("exact {:.4}", r.free.exact_frequency),
        },
        Marker {
            x: r.free.hpm_alpha,
            label: format!("HPM α {:.4}", r.free.hpm_alpha),
        },
        Marker {
            x: 1.17,
            label: "printed 1.17".into(),
        },
        Marker {
            x: 1.19,
            label: "printed 1.19".into(),
        },
    ];
    let coincide = format!(
        " Figs 7 and 8 coincide by construction (v = dx/dt, so the velocity spectrum is ω times the displacement spectrum up to leakage): at the fundamental they differ by {} relative.",
        sci(r.free.fig7_fig8_peak_difference)
    );
    for (file, title, yl, pick) in [
        (
            "fig6-free-displacement-fft",
            "Fig. 6: FFT of displacement, free vibration",
            "amplitude [m]",
            0,
        ),
        (
            "fig7-free-velocity-from-displacement",
            "Fig. 7: velocity spectrum as ω × displacement FFT, free vibration",
            "amplitude [m/s]",
            3,
        ),
        (
            "fig8-free-velocity-fft",
            "Fig. 8: FFT of velocity, free vibration",
            "amplitude [m/s]",
            1,
        ),
        (
            "fig9-free-acceleration-fft",
            "Fig. 9: FFT of acceleration, free vibration",
            "amplitude [m/s²]",
            2,
        ),
    ] {
        let extra = if pick == 1 || pick == 3 {
            coincide.as_str()
        } else {
            ""
        };
        figs.push(fig(
            file,
            format!("{title}: HPM, the numerical method (modified Euler) and the linear solution; 1000 s record sampled at 0.01 s (100001 samples, the FFT over the first N = 100000), Hann window, amplitude spectrum (a sinusoid of amplitude A reads A).{extra}"),
            spectrum_figure(title, yl, &markers_free, &r.free.spectra, pick, 1e-7),
        ));
        figs.push(fig(
            &format!("{file}-zoom"),
            format!("{title}, linear zoom on the fundamental: HPM's peak sits at alpha, {:+.2}% above the exact frequency, with Heun's on the exact one; the paper's 1.17 and 1.19 are marked. Same spectra as above (1000 s, Hann, bins {:.4} rad/s apart).", 100.0 * (r.free.hpm_alpha / r.free.exact_frequency - 1.0), r.accurate_settings.resolution),
            zoom_figure(
                &format!("{title}: zoom"),
                yl,
                &markers_zoom,
                &r.free.spectra,
                &[Solver::Exact, Solver::Heun, Solver::Hpm],
                pick,
                (1.135, 1.205),
                false,
            ),
        ));
    }
    figs.push(fig(
        "fig-bins-100s",
        format!(
            "The rectangular-window bin spectrum the FFT-bin finding rests on: the displacement of the exact, HPM and Heun responses over the 100 s record sampled every 0.01 s (10001 samples, the FFT over the first N = 10000, bins {:.4} rad/s apart). Every method's largest bin is the same bin at {:.4} rad/s, and its amplitude is {:.0}% below the tone's (scalloping).",
            r.paper_settings.resolution,
            r.free.bins.iter().find(|b| (b.record - 100.0).abs() < 1e-9).map_or(f64::NAN, |b| b.frequency),
            r.free.bins.iter().find(|b| (b.record - 100.0).abs() < 1e-9).map_or(f64::NAN, |b| 100.0 * (1.0 - b.amplitude / r.free.exact_harmonics[0].1)),
        ),
        zoom_figure(
            "Displacement bins of the 100 s record (rectangular window, FFT over N = 10000 samples)",
            "bin amplitude [m]",
            &markers_zoom,
            &r.free.bin_spectra,
            &[Solver::Exact, Solver::Heun, Solver::Hpm],
            0,
            (0.95, 1.45),
            true,
        ),
    ));

    // Forced vibration.
    let mut f = figure(
        "Forced vibration x(t): wn = 1, eps = 0.5, f = 1, W = 2 rad/s, from rest",
        "time t [s]",
        "displacement x [m]",
    );
    let mut top = 0.0f64;
    for (s, tr) in &r.forced.histories {
        top = tr.x.iter().fold(top, |m, x| m.max(x.abs()));
        f.series
            .push(series(label(*s), s.name(), style(*s), &tr.t, &tr.x));
    }
    f.y_range = Some((-1.1 * top, 2.0 * top));
    let x_of = |m: Solver| {
        r.forced
            .histories
            .iter()
            .find(|(s, _)| *s == m)
            .map(|(_, tr)| tr)
    };
    let gap = |until: f64| match (x_of(Solver::Hpm), x_of(Solver::Dop853)) {
        (Some(h), Some(d)) => {
            h.t.iter()
                .zip(h.x.iter().zip(&d.x))
                .take_while(|(t, _)| **t <= until)
                .map(|(_, (a, b))| (a - b).abs())
                .fold(0.0, f64::max)
        }
        _ => f64::NAN,
    };
    figs.push(fig(
        "forced-history",
        format!(
            "Forced vibration, first {HISTORY} s. The first-order HPM response stays within {:.3} m of the converged one over the first 10 s and within {:.3} m over {HISTORY} s; the linear solution misses the nonlinear frequency shift.",
            gap(10.0),
            gap(HISTORY)
        ),
        f,
    ));
    let markers_forced = vec![Marker {
        x: r.forced.excitation,
        label: format!("excitation Ω = {}", r.forced.excitation),
    }];
    let markers_forced_zoom = vec![
        Marker {
            x: r.forced.hpm_alpha,
            label: format!("HPM α = {:.4}", r.forced.hpm_alpha),
        },
        Marker {
            x: r.forced.measured_perturbed,
            label: format!("measured {:.4}", r.forced.measured_perturbed),
        },
    ];
    for (file, title, yl, pick) in [
        (
            "fig10-forced-displacement-fft",
            "Fig. 10: FFT of displacement, forced vibration",
            "amplitude [m]",
            0,
        ),
        (
            "fig11-forced-velocity-fft",
            "Fig. 11: FFT of velocity, forced vibration",
            "amplitude [m/s]",
            1,
        ),
        (
            "fig12-forced-acceleration-fft",
            "Fig. 12: FFT of acceleration, forced vibration",
            "amplitude [m/s²]",
            2,
        ),
    ] {
        figs.push(fig(
            file,
            format!("{title}: HPM, the numerical method (modified Euler) and the linear solution, excitation frequency marked; 1000 s record (100001 samples, the FFT over the first N = 100000), Hann window. The perturbed peak near 1.07 rad/s is zoomed below."),
            spectrum_figure(title, yl, &markers_forced, &r.forced.spectra, pick, 1e-6),
        ));
        figs.push(fig(
            &format!("{file}-zoom"),
            format!("{title}, linear zoom on the perturbed peak: the HPM peak at its alpha = {:.4} rad/s and the numerical one at {:.4} rad/s (measured on the converged response) are {:.4} rad/s apart, {} of the 1000 s record.", r.forced.hpm_alpha, r.forced.measured_perturbed, r.forced.hpm_alpha - r.forced.measured_perturbed, bins_apart((r.forced.hpm_alpha - r.forced.measured_perturbed) / r.accurate_settings.resolution)),
            zoom_figure(
                &format!("{title}: perturbed peak"),
                yl,
                &markers_forced_zoom,
                &r.forced.spectra,
                &[Solver::Linear, Solver::Heun, Solver::Hpm],
                pick,
                (0.985, 1.115),
                false,
            ),
        ));
    }
    figs
}

/// "1 bin", "3 bins": a distance in FFT bins, rounded to a whole number, with its noun agreeing.
fn bins_apart(bins: f64) -> String {
    let n = bins.round() as i64;
    if n.abs() == 1 {
        format!("{n} bin")
    } else {
        format!("{n} bins")
    }
}

#[cfg(test)]
mod caption_tests {
    #[test]
    fn bin_counts_agree_with_their_noun() {
        assert_eq!(super::bins_apart(0.97), "1 bin");
        assert_eq!(super::bins_apart(-1.2), "-1 bin");
        assert_eq!(super::bins_apart(2.6), "3 bins");
        assert_eq!(super::bins_apart(0.2), "0 bins");
    }
}
