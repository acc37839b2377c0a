//! `tlp-surge paper`: the whole paper reproduced as a report (HTML, Markdown, SVG/PNG figures,
//! CSV tables and results.json), built in a temporary folder and renamed into place.

mod frc;

use super::print_json;
use crate::args::PaperArgs;
use crate::output::{Csv, OutputDir};
use anyhow::{Context, Result};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::time::Duration;
use tlp_surge::report::paper::{paper_results, PaperResults, Percentage, HISTORY, PRINTED};
use tlp_surge::report::paper_search::{reproduces, Derivatives, Setting};
use tlp_surge::report::Solver;
use tlp_surge_plot::{
    method_color, render_png_scaled, render_svg, Color, Figure, LineStyle, Marker, Scale, Series,
};

/// Scale of the report's PNG figures relative to their SVG size.
const PNG_SCALE: f64 = 2.0;

/// A finding: a headline and the sentences that back it, with numbers.
struct Finding {
    key: &'static str,
    title: String,
    text: String,
    numbers: Value,
}

/// One figure of the report.
struct Fig {
    file: String,
    caption: String,
    figure: Figure,
}

pub fn run(a: PaperArgs) -> Result<()> {
    let out = OutputDir::create(
        &a.out,
        "paper",
        crate::output::Replace::SameCommand {
            flag: "--force",
            given: a.force,
        },
    )?;
    let bar = ProgressBar::new_spinner();
    bar.set_style(ProgressStyle::with_template("{spinner} {msg} ({elapsed})").expect("template"));
    bar.enable_steady_tick(Duration::from_millis(120));
    let results = paper_results(|step| bar.set_message(format!("computing {step}")))?;
    bar.set_message("computing frequency-response curves");
    let section = tlp_surge::report::paper_response::paper_response(&results.forced)
        .context("the frequency-response section")?;
    bar.set_message("drawing figures");
    let mut findings = findings(&results);
    findings.extend(frc::findings(&section));
    let mut figures = figures(&results);
    figures.extend(frc::figures(&section));
    for f in &figures {
        let svg = render_svg(&f.figure).with_context(|| format!("drawing {}", f.file))?;
        out.write(&format!("figures/{}.svg", f.file), svg)?;
        // PNGs at twice the SVG size, for print (1800 x 1120 px for the default figure).
        let png = render_png_scaled(&f.figure, PNG_SCALE)
            .with_context(|| format!("drawing {}", f.file))?;
        out.write(&format!("figures/{}.png", f.file), png)?;
    }
    bar.set_message("writing tables and report");
    for (name, csv) in tables(&results).into_iter().chain(frc::tables(&section)) {
        out.write(&format!("tables/{name}.csv"), csv)?;
    }
    let mut doc = results_json(&results, &findings)?;
    doc["frequency_response"] = serde_json::to_value(&section)?;
    let json_text = serde_json::to_string_pretty(&doc)? + "\n";
    out.write("results.json", &json_text)?;
    let (md, html) = documents(
        &results,
        &findings,
        &figures,
        frc::blocks(&section, &figures),
    );
    out.write("report.md", md)?;
    out.write("index.html", html)?;
    let path = out.commit()?;
    bar.finish_and_clear();
    if a.json {
        return print_json(&doc);
    }
    println!(
        "Reproduction of Tabeshpour & Shoghi (2014) written to {}",
        path.display()
    );
    println!(
        "  open {}/index.html in a browser (or read report.md)",
        path.display()
    );
    println!("\nFindings:");
    for f in &findings {
        println!("- {}", f.title);
    }
    Ok(())
}

fn results_json(r: &PaperResults, findings: &[Finding]) -> Result<Value> {
    let mut doc = serde_json::to_value(r)?;
    let mut f = serde_json::Map::new();
    for x in findings {
        f.insert(
            x.key.to_string(),
            json!({"title": x.title, "text": x.text, "numbers": x.numbers}),
        );
    }
    doc["findings"] = Value::Object(f);
    doc["paper"] = json!({
        "citation": "Tabeshpour, M.R. & Shoghi, R. (2014). Nonlinear dynamic analysis of TLP surge motion using homotopy perturbation method. Ships and Offshore Structures 9(6), 569-577. doi:10.1080/17445302.2014.912045",
    });
    doc["units"] = json!({"frequency": "rad/s", "time": "s", "x": "m", "v": "m/s", "a": "m/s^2"});
    Ok(doc)
}

fn label(s: Solver) -> &'static str {
    match s {
        Solver::Exact => "exact (elliptic)",
        Solver::Hpm => "HPM",
        Solver::Linear => "linear (ODM)",
        Solver::Heun => "modified Euler (Heun)",
        Solver::Rk4 => "RK4",
        Solver::Dop853 => "DOP853 (converged)",
        Solver::Symplectic => "Störmer-Verlet",
        Solver::Yoshida4 => "Yoshida 4",
        _ => "other",
    }
}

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

fn fig(file: &str, caption: String, figure: Figure) -> Fig {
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
    f.x_range = Some((lo, hi));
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

fn figures(r: &PaperResults) -> Vec<Fig> {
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
            format!("{title}, linear zoom on the perturbed peak: the HPM peak at its alpha = {:.4} rad/s and the numerical one at {:.4} rad/s (measured on the converged response) are {:.4} rad/s apart, {:.0} bins of the 1000 s record.", r.forced.hpm_alpha, r.forced.measured_perturbed, r.forced.hpm_alpha - r.forced.measured_perturbed, (r.forced.hpm_alpha - r.forced.measured_perturbed) / r.accurate_settings.resolution),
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

/// A setting of the search in words.
fn setting_text(s: &Setting) -> String {
    format!(
        "a {} s record from t = {} s sampled every {} s (N = {} samples, bins {:.4} rad/s apart), {} window, Heun dt = {} s, velocity and acceleration {}",
        s.record,
        s.start,
        s.sampling,
        s.samples,
        s.resolution,
        s.window,
        s.heun_dt,
        match s.derivatives {
            Derivatives::FromDisplacement => "as ω and ω² times the displacement peak",
            _ => "read off their own spectra",
        }
    )
}

fn findings(r: &PaperResults) -> Vec<Finding> {
    let mut out = Vec::new();
    let t1_dev = r
        .table1
        .iter()
        .map(|e| (e.alpha - e.printed).abs())
        .fold(0.0, f64::max);
    let printed_ok = t1_dev <= 0.5e-4 + 1e-12;
    out.push(Finding {
        key: "table1",
        title: if printed_ok {
            "Eq (17), read with an outer square root, reproduces all nine values of Table 1".into()
        } else {
            "Eq (17) does not reproduce Table 1".into()
        },
        text: format!(
            "Largest |ours − printed| over the nine entries: {} rad/s (the table prints 4 decimals). Read without the outer square root (misprint 1), eq (17) gives alpha² instead, off the printed values by up to {} rad/s.",
            sci(t1_dev),
            sci(r
                .table1
                .iter()
                .map(|e| (e.alpha * e.alpha - e.printed).abs())
                .fold(0.0, f64::max))
        ),
        numbers: json!({"table1_reproduced": printed_ok, "max_deviation": t1_dev}),
    });

    let acc = &r.accuracy;
    let paper_case = r.free.hpm_alpha / r.free.exact_frequency - 1.0;
    let he_case = r.free.he_frequency / r.free.exact_frequency - 1.0;
    out.push(Finding {
        key: "eq17_vs_he",
        title: format!(
            "Eq (17) is about twice as inaccurate as He's classic formula at every amplitude (error ratio {:.2} to {:.2})",
            acc.ratio_range.0, acc.ratio_range.1
        ),
        text: format!(
            "Error of eq (17) divided by the error of He's √(wn² + 3 eps A²/4), both against the exact elliptic frequency, over eps A²/wn² from 1e-3 to 100 ({} points): between {:.3} and {:.3}. Free case (eps A²/wn² = 0.5): eq (17) {:+.3}%, He {:+.3}%. Largest errors over the range: {:+.3}% and {:+.3}%; limits as eps A²/wn² → ∞: {:+.3}% and {:+.3}%. Figure: frequency-accuracy.",
            acc.ratio.len(),
            acc.ratio_range.0,
            acc.ratio_range.1,
            100.0 * paper_case,
            100.0 * he_case,
            100.0 * acc.hpm_max.0,
            100.0 * acc.he_max.0,
            100.0 * acc.large_limit.0,
            100.0 * acc.large_limit.1,
        ),
        numbers: json!({"ratio_range": acc.ratio_range, "paper_case_error": paper_case,
                        "he_paper_case_error": he_case, "hpm_max": acc.hpm_max,
                        "he_max": acc.he_max, "large_limit": acc.large_limit}),
    });

    let heun_acc = r
        .free
        .peaks
        .iter()
        .find(|p| p.method == Solver::Heun)
        .and_then(|p| p.accurate[0].first().copied())
        .map_or(f64::NAN, |p| p.frequency);
    out.push(Finding {
        key: "hpm_frequency_sign",
        title: format!(
            "The paper's “HPM frequency 1.68% less than numerical” is wrong in substance: eq (17) is {:+.2}% above the exact frequency",
            100.0 * paper_case
        ),
        text: format!(
            "alpha = {:.6} rad/s, exact {:.6} rad/s, Heun (dt = {} s, accurate procedure over 1000 s) {:.6} rad/s, so HPM is {:+.2}% against the numerical method. The printed −1.68% is 1.17/1.19 − 1 of two FFT-bin readings (finding on bins below), not a property of HPM.",
            r.free.hpm_alpha,
            r.free.exact_frequency,
            r.accurate_settings.heun_dt,
            heun_acc,
            100.0 * (r.free.hpm_alpha / heun_acc - 1.0)
        ),
        numbers: json!({"alpha": r.free.hpm_alpha, "exact": r.free.exact_frequency,
                        "heun": heun_acc, "relative_to_exact": paper_case}),
    });

    let rel = r.forced.hpm_alpha / r.forced.measured_perturbed - 1.0;
    out.push(Finding {
        key: "forced_alpha",
        title: format!(
            "The forced HPM frequency alpha = {:.4} rad/s is {:+.2}% off the perturbed frequency of the converged response",
            r.forced.hpm_alpha,
            100.0 * rel
        ),
        text: format!(
            "Forced case (wn = 1, eps = 0.5, f = 1, W = 2 rad/s, from rest): continuation in eps from alpha(0) = wn picks the root {:.6} rad/s of eq (29a) (real roots in the search interval: {}); the DOP853 response (rtol 1e-10), accurate procedure over 1000 s, has its perturbed peak at {:.6} rad/s. Figs 10b-12b show the two apart.",
            r.forced.hpm_alpha,
            r.forced.hpm_roots.iter().map(|x| format!("{x:.6}")).collect::<Vec<_>>().join(", "),
            r.forced.measured_perturbed,
        ),
        numbers: json!({"alpha": r.forced.hpm_alpha, "roots": r.forced.hpm_roots,
                        "measured": r.forced.measured_perturbed, "relative_difference": rel}),
    });

    let wn = 1.0;
    let nearest = |v: &[f64]| {
        v.iter()
            .copied()
            .min_by(|a, b| (a - wn).abs().total_cmp(&(b - wn).abs()))
    };
    let mis = nearest(&r.forced.misprint_roots);
    let cor = nearest(&r.forced.corrected_roots);
    out.push(Finding {
        key: "misprint_29b",
        title: match mis {
            Some(m) => format!(
                "With eps missing from eq (29b), as printed, the forced root would be {m:.4} rad/s, not {:.4}: the paper computed with the corrected formula",
                r.forced.hpm_alpha
            ),
            None => "Eq (29b) as printed (eps missing) has no root near wn: the paper computed with the corrected formula".into(),
        },
        text: format!(
            "Summed term by term as printed (9R³/4 without eps in the second term), eq (29b) has the roots {} in (0.5, 1.9) rad/s; with the eps restored the same summation gives {} (the cancellation-free polynomial form: {:.6}). The paper's Figs 10-12 show the perturbed peak near 1.07 rad/s, i.e. the corrected root.",
            list(&r.forced.misprint_roots),
            list(&r.forced.corrected_roots),
            r.forced.hpm_alpha,
        ),
        numbers: json!({"as_printed": r.forced.misprint_roots, "corrected": r.forced.corrected_roots,
                        "nearest_as_printed": mis, "nearest_corrected": cor}),
    });

    let decoded_ok = r.decoded.iter().filter(|d| d.readings.is_some()).count();
    let example = r.decoded.iter().find(|d| d.sentence == 5);
    out.push(Finding {
        key: "percent_arithmetic",
        title: format!(
            "{decoded_ok} of the 13 printed sentences are 100 (m/n − 1) of two-decimal readings, cut to two decimals"
        ),
        text: format!(
            "For each sentence the decoder looks for two-decimal readings n (numerical) and m (HPM, ODM) within 15% of our values whose ratio, cut (not rounded) to two decimals, gives both printed numbers. E.g. the forced displacement amplitude at the perturbed peak, +3.03% and −3.03%, is {}. The percentages therefore carry the rounding of readings to 0.01 (up to 3% at 0.33 m); sentences that do not decode: {} (next finding). ODM, the paper's “ordinary differential method”, is the linear solution (eps = 0).",
            example
                .and_then(|d| d.readings)
                .map_or("not decodable".into(), |(n, h, o)| format!("HPM {h:.2} and ODM {o:.2} against numerical {n:.2}")),
            13 - decoded_ok
        ),
        numbers: serde_json::to_value(&r.decoded).unwrap_or(Value::Null),
    });

    let flagged = r
        .percentages
        .iter()
        .filter(|p| p.contradiction.is_some())
        .count();
    let printed_pair = |q: &str| {
        PRINTED
            .iter()
            .find(|row| row.0 == "forced" && row.1 == q && row.2 == "frequency")
            .map_or((f64::NAN, f64::NAN), |row| (row.4, row.5))
    };
    let (xh, xo) = printed_pair("displacement");
    let (vh, vo) = printed_pair("velocity");
    let (ah, ao) = printed_pair("acceleration");
    let joined = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.2}"))
            .collect::<Vec<_>>()
            .join(" or ")
    };
    let undecoded: Vec<String> = r
        .decoded
        .iter()
        .filter(|d| d.readings.is_none())
        .map(|d| {
            let row = PRINTED[d.sentence];
            format!(
                "The {} {} sentence pairs HPM {:+}% (numerical reading {}) with ODM {:+}% (numerical reading {})",
                row.1,
                row.2,
                row.4,
                joined(&d.hpm_alone),
                row.5,
                joined(&d.odm_alone)
            )
        })
        .collect();
    let free_amp = |q: &str| {
        PRINTED
            .iter()
            .position(|row| row.0 == "free" && row.1 == q && row.2 == "amplitude")
            .and_then(|i| r.decoded[i].readings)
            .map_or(f64::NAN, |d| d.1)
    };
    out.push(Finding {
        key: "contradictions",
        title: format!(
            "{flagged} of the 26 printed percentages contradict another printed number (marked ⚠ in the table)"
        ),
        text: format!(
            "The forced perturbed frequency is one peak, yet HPM is printed {xh:+}% (displacement), {vh:+}% (velocity) and {ah:+}% (acceleration), ODM {xo:+}%, {vo:+}% and {ao:+}%. {}. The free velocity and acceleration amplitudes decode to HPM {:.2} m/s and {:.2} m/s², against the paper's own 1.13 and 1.32.",
            undecoded.join(". "),
            free_amp("velocity"),
            free_amp("acceleration"),
        ),
        numbers: json!(r
            .percentages
            .iter()
            .filter_map(|p| p.contradiction.as_ref().map(|c| {
                json!({"number": percentage_label(p), "printed": p.printed, "why": c})
            }))
            .collect::<Vec<_>>()),
    });

    let s = &r.search;
    let n_targets = s.outcomes.len();
    if let Some(b) = s.best.first() {
        let hit: Vec<String> = s
            .outcomes
            .iter()
            .zip(&b.values)
            .filter(|(o, v)| reproduces(**v, &o.target))
            .map(|(o, _)| o.target.name.replace(" [%]", "").replace(" [rad/s]", ""))
            .collect();
        out.push(Finding {
            key: "search_best",
            title: format!(
                "No reading setting reproduces more than {} of the {n_targets} printed numbers together",
                b.score
            ),
            text: format!(
                "The search tried {} settings (record 20-1000 s, start, sampling step, window, Heun step, how v and a are read). The best, {}, reads HPM {:.4} and Heun {:.4} rad/s and an HPM displacement peak of {:.4} m, and reproduces {}: {}. Every value of the best five is in the search table below.",
                s.settings,
                setting_text(&b.setting),
                b.values[0],
                b.values[1],
                b.values[2],
                b.score,
                hit.join(", ")
            ),
            numbers: json!({"best": s.best}),
        });
    }
    let never: Vec<&str> = s
        .outcomes
        .iter()
        .filter(|o| o.reproduced_by == 0)
        .map(|o| o.target.name)
        .collect();
    let rarest = s.outcomes.iter().min_by_key(|o| o.reproduced_by);
    out.push(Finding {
        key: "search_never",
        title: match never.as_slice() {
            [] => format!(
                "Each printed number alone is reproduced by one of the {} settings, but never all together",
                s.settings
            ),
            [one] => format!(
                "One printed number is reproduced by none of the {} settings: {}",
                s.settings,
                one.replace(" [%]", "")
            ),
            many => format!(
                "{} printed numbers are reproduced by none of the {} settings",
                many.len(),
                s.settings
            ),
        },
        text: format!(
            "{}{} The contradictory pairs cannot be reproduced together by any reading: one numerical reading cannot be both {} and {}.",
            if never.is_empty() {
                String::new()
            } else {
                format!("Never reproduced: {}. ", never.join(", "))
            },
            rarest.map_or(String::new(), |o| format!(
                "The rarest is {} (printed {}), reproduced by {} of the {} settings, the closest of which is {}.",
                o.target.name,
                o.target.printed,
                o.reproduced_by,
                s.settings,
                setting_text(&o.closest_setting)
            )),
            "1.05 rad/s (HPM +1.9%)",
            "1.08 rad/s (ODM −7.4%)"
        ),
        numbers: json!({"never": never, "outcomes": s.outcomes}),
    });

    let (f1, a1) = r.free.exact_harmonics[0];
    let b100 = r.free.bins.iter().find(|b| (b.record - 100.0).abs() < 1e-9);
    out.push(Finding {
        key: "fft_bins",
        title: "The printed 1.17 and 1.19 rad/s and the 0.97 m peak are FFT-bin readings".into(),
        text: format!(
            "The exact response has its fundamental at {f1:.6} rad/s with amplitude {a1:.6} m. A rectangular-window FFT reports bins k·2π/(N dt) and loses up to 36% of an off-bin tone's amplitude (scalloping); the printed 0.97 m is what a bin {:.3} bin-widths from the tone reads. {}Two methods 0.3% apart in frequency fall into the same or neighbouring bins, so 1.17 against 1.19 (1.7%) is a bin reading, not a frequency difference. Figure: fig-bins-100s.",
            sinc_offset(0.97 / a1),
            b100.map_or(String::new(), |b| format!(
                "The 100 s record (10001 samples at 0.01 s; the FFT takes the first N = {}, bins {:.4} rad/s apart) reads {:.4} rad/s and {:.4} m for the exact response and {:.4} rad/s for HPM. ",
                tlp_surge::spectral::fft_length(10_001), b.resolution, b.frequency, b.amplitude, b.hpm_frequency
            )),
        ),
        numbers: json!({"bins": r.free.bins, "exact_fundamental": [f1, a1]}),
    });

    let steps = &r.free.heun_steps;
    let (first, last) = (&steps[0], &steps[steps.len() - 1]);
    let order = (steps[1].energy_change_1000 / first.energy_change_1000).ln()
        / (steps[1].dt / first.dt).ln();
    out.push(Finding {
        key: "heun_step",
        title: format!(
            "The modified Euler method gains energy as dt^{order:.1}, but its frequency over the first 100 s stays within {:.2}% of exact up to dt = {} s",
            r.free
                .heun_steps
                .iter()
                .map(|h| 100.0 * (h.frequency_accurate / r.free.exact_frequency - 1.0).abs())
                .fold(0.0, f64::max),
            last.dt
        ),
        text: format!(
            "Relative energy change over 1000 s: {} at dt = {} s, {} at dt = {} s (slope between the two smallest steps {order:.2}). Frequency, accurate procedure over the first 100 s (N = 10001): {:.6} to {:.6} rad/s against the exact {:.6}. The paper does not state its step.",
            sci(first.energy_change_1000),
            first.dt,
            sci(last.energy_change_1000),
            last.dt,
            first.frequency_accurate,
            last.frequency_accurate,
            r.free.exact_frequency
        ),
        numbers: serde_json::to_value(&r.free.heun_steps).unwrap_or(Value::Null),
    });

    out.push(Finding {
        key: "misprints",
        title: "The paper's equations carry five misprints".into(),
        text: MISPRINTS
            .iter()
            .enumerate()
            .map(|(i, m)| format!("{}. {m}", i + 1))
            .collect::<Vec<_>>()
            .join(" "),
        numbers: json!(MISPRINTS),
    });
    out
}

/// Roots as a list, 6 decimals.
fn list(v: &[f64]) -> String {
    if v.is_empty() {
        return "none".into();
    }
    v.iter()
        .map(|x| format!("{x:.6}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A number in readable notation: plain with 4 significant digits between 1e-3 and 1e4,
/// otherwise a × 10^k.
fn sci(v: f64) -> String {
    if !v.is_finite() {
        return "–".into();
    }
    let a = v.abs();
    if a == 0.0 || (1e-3..1e4).contains(&a) {
        let digits = if a == 0.0 {
            3
        } else {
            (3 - a.log10().floor() as i32).max(0) as usize
        };
        return format!("{v:.digits$}");
    }
    let k = a.log10().floor() as i32;
    let m = v / 10f64.powi(k);
    format!("{m:.3}×10^{k}")
}

/// The offset d in bin widths, 0 <= d <= 1/2, at which a rectangular window reads a fraction
/// `ratio` of a tone's amplitude: |sin(pi d) / (pi d)| = ratio (bisection; sinc falls on [0, 1/2]).
fn sinc_offset(ratio: f64) -> f64 {
    let sinc = |d: f64| {
        if d == 0.0 {
            1.0
        } else {
            (std::f64::consts::PI * d).sin() / (std::f64::consts::PI * d)
        }
    };
    let (mut lo, mut hi) = (0.0, 0.5);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if sinc(mid) > ratio {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

const MISPRINTS: [&str; 5] = [
    "Eq (17): the outer square root over the whole bracket is needed; Table 1 is only reproduced with it: alpha = sqrt((20 wn² + 14 eps A² + 2 sqrt(64 wn⁴ + 104 wn² eps A² + 49 eps² A⁴)) / 36).",
    "Eq (18): A cos(alpha) should read A cos(alpha t).",
    "Eq (18): the denominator 4 wn² − 40 alpha² wn² + 36 alpha⁴ should read 4 wn⁴ − 40 alpha² wn² + 36 alpha⁴ (the printed form is dimensionally wrong and differs whenever wn ≠ 1).",
    "Eqs (29b), (30), (31): the second term's 9R³/4 lacks its eps: 9 eps R³/4 (compare eq 25b).",
    "Eqs (30), (31) omit C2 cos(wn t); that is consistent only at a root of eq (29).",
];

fn derivatives_name(d: Derivatives) -> &'static str {
    match d {
        Derivatives::FromDisplacement => "ω, ω² × x peak",
        _ => "own spectra",
    }
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("–".to_string(), |x| format!("{x:+.digits$}"))
}

fn percentage_label(p: &Percentage) -> String {
    format!(
        "{} {}, {} {} peak, {}",
        p.case,
        p.quantity,
        p.measure,
        p.peak,
        if p.method == Solver::Hpm {
            "HPM"
        } else {
            "ODM (linear)"
        }
    )
}

fn tables(r: &PaperResults) -> Vec<(&'static str, String)> {
    let mut out = Vec::new();
    let mut t = Csv::new(&[
        "eps [1/(m^2 s^2)]",
        "A [m]",
        "printed alpha [rad/s]",
        "eq17 alpha [rad/s]",
        "exact [rad/s]",
        "he [rad/s]",
        "eq17 relative error",
        "he relative error",
    ]);
    for e in &r.table1 {
        t.row(&[
            e.eps,
            e.amplitude,
            e.printed,
            e.alpha,
            e.exact,
            e.he,
            e.alpha_error,
            e.he_error,
        ]);
    }
    out.push(("table1", t.into_string()));
    for (name, c) in [("figure2", &r.figure2), ("figure3", &r.figure3)] {
        let unit = if c.parameter == "amplitude" {
            "A [m]"
        } else {
            "eps [1/(m^2 s^2)]"
        };
        let mut t = Csv::new(&[
            unit,
            "exact [rad/s]",
            "eq17 [rad/s]",
            "he [rad/s]",
            "lindstedt [rad/s]",
        ]);
        for i in 0..c.values.len() {
            t.row(&[c.values[i], c.exact[i], c.hpm[i], c.he[i], c.lindstedt[i]]);
        }
        out.push((name, t.into_string()));
    }
    let mut t = Csv::new(&[
        "eps A^2/wn^2",
        "eq17 relative error",
        "he relative error",
        "lindstedt relative error",
    ]);
    for i in 0..r.accuracy.nonlinearity.len() {
        t.row(&[
            r.accuracy.nonlinearity[i],
            r.accuracy.hpm[i],
            r.accuracy.he[i],
            r.accuracy.lindstedt[i],
        ]);
    }
    out.push(("frequency_accuracy", t.into_string()));
    let mut t = Csv::new(&[
        "case",
        "quantity",
        "measure",
        "peak",
        "method",
        "printed [%]",
        "best search setting [%]",
        "accurate procedure [%]",
        "exact [%]",
        "decoded numerical reading",
        "decoded method reading",
        "contradiction",
    ]);
    for p in &r.percentages {
        let f = |v: Option<f64>| v.map_or(String::new(), |x| x.to_string());
        t.row_text(&[
            p.case.into(),
            p.quantity.into(),
            p.measure.into(),
            p.peak.into(),
            p.method.name().into(),
            p.printed.to_string(),
            f(p.best_setting),
            f(p.accurate_procedure),
            f(p.exact),
            f(p.decoded.map(|d| d.0)),
            f(p.decoded.map(|d| d.1)),
            p.contradiction.clone().unwrap_or_default(),
        ]);
    }
    out.push(("percentages", t.into_string()));
    let mut t = Csv::new(&[
        "dt [s]",
        "energy change at 100 s",
        "energy change at 1000 s",
        "frequency accurate [rad/s]",
        "frequency paper [rad/s]",
        "amplitude paper [m]",
        "frequency paper 200 s [rad/s]",
    ]);
    for h in &r.free.heun_steps {
        t.row(&[
            h.dt,
            h.energy_change_100,
            h.energy_change_1000,
            h.frequency_accurate,
            h.frequency_paper,
            h.amplitude_paper,
            h.frequency_paper_200,
        ]);
    }
    out.push(("heun_steps", t.into_string()));
    let mut t = Csv::new(&[
        "record [s]",
        "bin spacing [rad/s]",
        "largest bin [rad/s]",
        "amplitude [m]",
        "hpm largest bin [rad/s]",
    ]);
    for b in &r.free.bins {
        t.row(&[
            b.record,
            b.resolution,
            b.frequency,
            b.amplitude,
            b.hpm_frequency,
        ]);
    }
    out.push(("fft_bins", t.into_string()));
    for (name, peaks) in [
        ("free_peaks", &r.free.peaks),
        ("forced_peaks", &r.forced.peaks),
    ] {
        let mut t = Csv::new(&[
            "method",
            "procedure",
            "quantity",
            "rank",
            "frequency [rad/s]",
            "amplitude [m, m/s, m/s^2]",
        ]);
        for p in peaks {
            for (proc_name, set) in [("paper", &p.paper), ("accurate", &p.accurate)] {
                for (q, list) in ["displacement", "velocity", "acceleration"]
                    .iter()
                    .zip(set.iter())
                {
                    for (k, pk) in list.iter().enumerate() {
                        t.row_text(&[
                            p.method.name().into(),
                            proc_name.into(),
                            (*q).into(),
                            k.to_string(),
                            pk.frequency.to_string(),
                            pk.amplitude.to_string(),
                        ]);
                    }
                }
            }
        }
        out.push((name, t.into_string()));
    }
    for (case, histories, spectra) in [
        ("free", &r.free.histories, &r.free.spectra),
        ("forced", &r.forced.histories, &r.forced.spectra),
    ] {
        out.push((
            if case == "free" {
                "free_histories"
            } else {
                "forced_histories"
            },
            histories_csv(histories),
        ));
        out.push((
            if case == "free" {
                "free_spectra"
            } else {
                "forced_spectra"
            },
            spectra_csv(spectra),
        ));
    }
    let mut t = Csv::new(&[
        "method",
        "max |x - x_exact| over the first 5 periods [m]",
        "5 periods [s]",
        "fundamental amplitude error [m]",
        "fundamental frequency error [rad/s]",
        "phase drift after 1000 s [rad]",
    ]);
    for e in &r.free.errors {
        t.row_text(&[
            e.method.name().into(),
            e.first_periods.to_string(),
            e.periods_span.to_string(),
            e.amplitude.to_string(),
            e.frequency.to_string(),
            e.phase_drift_1000.to_string(),
        ]);
    }
    out.push(("free_errors", t.into_string()));
    let mut t = Csv::new(&[
        "rank",
        "score",
        "misfit",
        "record [s]",
        "start [s]",
        "sampling [s]",
        "samples",
        "bin spacing [rad/s]",
        "heun dt [s]",
        "window",
        "derivatives",
    ]);
    for (k, b) in r.search.best.iter().enumerate() {
        let st = &b.setting;
        t.row_text(&[
            (k + 1).to_string(),
            b.score.to_string(),
            b.misfit.to_string(),
            st.record.to_string(),
            st.start.to_string(),
            st.sampling.to_string(),
            st.samples.to_string(),
            st.resolution.to_string(),
            st.heun_dt.to_string(),
            st.window.name().into(),
            derivatives_name(st.derivatives).into(),
        ]);
    }
    out.push(("search_best", t.into_string()));
    let mut header = vec!["target".to_string(), "printed".to_string()];
    for k in 0..r.search.best.len() {
        header.push(format!("setting {}", k + 1));
    }
    header.extend(["settings reproducing it".into(), "closest value".into()]);
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Csv::new(&refs);
    for (i, o) in r.search.outcomes.iter().enumerate() {
        let mut row = vec![o.target.name.to_string(), o.target.printed.to_string()];
        for b in &r.search.best {
            row.push(b.values[i].to_string());
        }
        row.push(o.reproduced_by.to_string());
        row.push(o.closest.to_string());
        t.row_text(&row);
    }
    out.push(("search_targets", t.into_string()));
    out.push(("bin_spectra_100s", spectra_csv(&r.free.bin_spectra)));
    out
}

/// The time histories of the figures: t, then x, v, a of each method.
fn histories_csv(histories: &[(Solver, tlp_surge::solve::Trajectory)]) -> String {
    let mut header = vec!["t [s]".to_string()];
    for (s, _) in histories {
        let n = s.name();
        header.extend([
            format!("{n} x [m]"),
            format!("{n} v [m/s]"),
            format!("{n} a [m/s^2]"),
        ]);
    }
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Csv::new(&refs);
    let n = histories.iter().map(|(_, h)| h.len()).min().unwrap_or(0);
    let mut row = Vec::with_capacity(header.len());
    for k in 0..n {
        row.clear();
        row.push(histories[0].1.t[k]);
        for (_, h) in histories {
            row.extend([h.x[k], h.v[k], h.a[k]]);
        }
        t.row(&row);
    }
    t.into_string()
}

/// The spectra of the figures: omega, then the x, v, a amplitude spectra of each method.
fn spectra_csv(spectra: &[tlp_surge::report::paper::MethodSpectra]) -> String {
    let mut header = vec!["omega [rad/s]".to_string()];
    for s in spectra {
        let n = s.method.name();
        header.extend([
            format!("{n} x amplitude [m]"),
            format!("{n} v amplitude [m/s]"),
            format!("{n} a amplitude [m/s^2]"),
            format!("{n} omega times x amplitude [m/s]"),
        ]);
    }
    let refs: Vec<&str> = header.iter().map(String::as_str).collect();
    let mut t = Csv::new(&refs);
    let n = spectra.iter().map(|s| s.omega.len()).min().unwrap_or(0);
    let mut row = Vec::with_capacity(header.len());
    for k in 0..n {
        row.clear();
        row.push(spectra[0].omega[k]);
        for s in spectra {
            row.extend([
                s.displacement[k],
                s.velocity[k],
                s.acceleration[k],
                s.velocity_from_displacement[k],
            ]);
        }
        t.row(&row);
    }
    t.into_string()
}

/// A piece of the report, rendered both to Markdown and to HTML.
enum Block {
    Heading(u8, String),
    Para(String),
    Table(Vec<String>, Vec<Vec<String>>),
    Figure(String, String),
    List(Vec<String>),
}

fn blocks(r: &PaperResults, findings: &[Finding], figs: &[Fig]) -> Vec<Block> {
    use Block::*;
    let fig = |file: &str| {
        let f = figs.iter().find(|f| f.file == file).expect("figure exists");
        Figure(f.file.clone(), f.caption.clone())
    };
    let mut b = vec![
        Heading(1, "Tabeshpour & Shoghi (2014), reproduced by tlp-surge".into()),
        Para("M.R. Tabeshpour and R. Shoghi, “Nonlinear dynamic analysis of TLP surge motion using homotopy perturbation method”, Ships and Offshore Structures 9(6), 569–577 (2014). The paper reduces TLP surge to the Duffing oscillator x'' + wn² x + eps x³ = f cos(W t). Every number below is recomputed by the tlp-surge library and shown beside what the paper printed and the exact (elliptic) or converged (DOP853, rtol 1e-10) answer. Frequencies are angular, in rad/s.".into()),
        Heading(2, "Findings".into()),
        List(findings.iter().map(|f| format!("**{}.** {}", f.title, f.text)).collect()),
        Heading(2, "Table 1: perturbed frequency alpha (wn = 1 rad/s)".into()),
    ];
    b.push(Table(
        [
            "eps",
            "A [m]",
            "printed",
            "eq (17), ours",
            "exact",
            "He's HPM",
            "eq (17) vs exact",
            "He vs exact",
        ]
        .map(String::from)
        .to_vec(),
        r.table1
            .iter()
            .map(|e| {
                vec![
                    e.eps.to_string(),
                    e.amplitude.to_string(),
                    format!("{:.4}", e.printed),
                    format!("{:.6}", e.alpha),
                    format!("{:.6}", e.exact),
                    format!("{:.6}", e.he),
                    format!("{:+.4}%", 100.0 * e.alpha_error),
                    format!("{:+.4}%", 100.0 * e.he_error),
                ]
            })
            .collect(),
    ));
    b.push(Heading(
        2,
        "Figures 2 and 3: frequency against amplitude and against eps".into(),
    ));
    b.push(fig("fig2-alpha-vs-amplitude"));
    b.push(fig("fig2b-alpha-vs-amplitude-wide"));
    b.push(fig("fig3-alpha-vs-eps"));
    b.push(fig("fig3b-alpha-vs-eps-wide"));
    b.push(fig("frequency-accuracy"));
    b.push(Heading(
        2,
        "Free vibration (wn = 1 rad/s, eps = 0.5, A = 1 m)".into(),
    ));
    b.push(Para(format!(
        "Exact frequency {:.6} rad/s; eq (17) alpha {:.6} rad/s; He {:.6} rad/s. Errors against the exact solution, amplitude and phase apart (accurate procedure over 1000 s; the largest deviation from the exact x over the first five periods, {:.1} s):",
        r.free.exact_frequency, r.free.hpm_alpha, r.free.he_frequency,
        r.free.errors.first().map_or(0.0, |e| e.periods_span)
    )));
    b.push(Table(
        [
            "method",
            "largest deviation from exact, first 5 periods [m]",
            "amplitude error [m]",
            "frequency error [rad/s]",
            "phase drift after 1000 s [rad]",
        ]
        .map(String::from)
        .to_vec(),
        r.free
            .errors
            .iter()
            .map(|e| {
                vec![
                    label(e.method).to_string(),
                    sci(e.first_periods),
                    sci(e.amplitude),
                    sci(e.frequency),
                    sci(e.phase_drift_1000),
                ]
            })
            .collect(),
    ));
    b.push(fig("free-history"));
    for f in [
        "fig6-free-displacement-fft",
        "fig7-free-velocity-from-displacement",
        "fig8-free-velocity-fft",
        "fig9-free-acceleration-fft",
    ] {
        b.push(fig(f));
        b.push(fig(&format!("{f}-zoom")));
    }
    b.push(fig("fig-bins-100s"));
    b.push(peaks_table(&r.free.peaks));
    b.push(Heading(
        2,
        "Forced vibration (wn = 1, eps = 0.5, f = 1, W = 2 rad/s, from rest)".into(),
    ));
    b.push(Para(format!(
        "HPM alpha = {:.6} rad/s (roots of eq 29a in the search interval: {}); perturbed frequency of the converged response {:.6} rad/s; excitation {} rad/s.",
        r.forced.hpm_alpha,
        r.forced.hpm_roots.iter().map(|x| format!("{x:.6}")).collect::<Vec<_>>().join(", "),
        r.forced.measured_perturbed,
        r.forced.excitation
    )));
    b.push(fig("forced-history"));
    for f in [
        "fig10-forced-displacement-fft",
        "fig11-forced-velocity-fft",
        "fig12-forced-acceleration-fft",
    ] {
        b.push(fig(f));
        b.push(fig(&format!("{f}-zoom")));
    }
    b.push(peaks_table(&r.forced.peaks));
    b.push(Heading(2, "The paper's 26 percentages, re-measured".into()));
    let acs = &r.accurate_settings;
    let best = r.search.best.first();
    b.push(Para(format!(
        "Each printed number of the paper's sentences “the … from HPM and ODM is x% and y% less than numerical”, 13 sentences, 26 numbers. The numerical method is the modified Euler (Heun) method; ODM (“ordinary differential method”) is the linear solution. Percent difference = 100 (method − numerical) / numerical. Columns: printed; the search's best setting ({}), computed as the paper did (two-decimal readings, result cut to two decimals); accurate procedure ({} s records (N = {} samples at {} s), Heun dt = {} s, Hann window, interpolated peak refined by a least-squares sinusoid fit, each quantity's own spectrum); exact (free case only: against the exact solution's fundamental harmonic instead of Heun); decoded: the two-decimal readings (numerical → method) that give the printed number; contradiction: where the paper's numbers disagree with each other.",
        best.map_or("none".into(), |b| setting_text(&b.setting)),
        acs.record, (acs.record / acs.output_dt).round() as u64 + 1, acs.output_dt, acs.heun_dt
    )));
    b.push(Table(
        [
            "printed number",
            "printed",
            "best setting",
            "accurate procedure",
            "exact",
            "decoded readings",
            "contradiction",
        ]
        .map(String::from)
        .to_vec(),
        r.percentages
            .iter()
            .map(|p| {
                vec![
                    percentage_label(p),
                    format!("{:+.2}%", p.printed),
                    opt(p.best_setting, 2) + "%",
                    opt(p.accurate_procedure, 2) + "%",
                    p.exact.map_or("–".into(), |v| format!("{v:+.2}%")),
                    p.decoded
                        .map_or("–".into(), |(n, m)| format!("{n:.2} → {m:.2}")),
                    p.contradiction
                        .clone()
                        .map_or("–".into(), |c| format!("⚠ {c}")),
                ]
            })
            .collect(),
    ));
    b.push(Heading(
        2,
        "No single reading reproduces the printed numbers: the search".into(),
    ));
    let s = &r.search;
    b.push(Para(format!(
        "Settings tried: {} = record lengths ({} values: {}-{} s in 0.5 s steps, then to {} s in 50 s steps) × starts {:?} s × sampling steps {:?} s × Heun steps {:?} s (sampling a whole multiple of the step) × window (rectangular, Hann) × velocity/acceleration read as ω, ω² times the displacement peak or off their own spectra. Each method's largest bin near its own peak is read; a printed reading counts when ours rounds to it, a printed percentage when ours, computed as the paper did, equals it. Score: how many of the {} printed numbers (5 readings and 26 percentages) a setting reproduces. Best settings:",
        s.settings,
        s.records.len(),
        s.records.first().copied().unwrap_or(0.0),
        300,
        s.records.last().copied().unwrap_or(0.0),
        s.starts,
        s.sampling,
        s.heun_steps,
        s.outcomes.len()
    )));
    b.push(Table(
        [
            "rank",
            "score",
            "record T [s]",
            "start [s]",
            "ds [s]",
            "N",
            "bin spacing [rad/s]",
            "Heun dt [s]",
            "window",
            "v, a",
        ]
        .map(String::from)
        .to_vec(),
        s.best
            .iter()
            .enumerate()
            .map(|(k, b)| {
                let st = &b.setting;
                vec![
                    (k + 1).to_string(),
                    format!("{} / {}", b.score, s.outcomes.len()),
                    st.record.to_string(),
                    st.start.to_string(),
                    st.sampling.to_string(),
                    st.samples.to_string(),
                    format!("{:.5}", st.resolution),
                    st.heun_dt.to_string(),
                    st.window.name().to_string(),
                    derivatives_name(st.derivatives).to_string(),
                ]
            })
            .collect(),
    ));
    let mut header = vec!["printed number".to_string(), "printed".to_string()];
    for k in 0..s.best.len() {
        header.push(format!("#{}", k + 1));
    }
    header.push("settings reproducing it".into());
    b.push(Table(
        header,
        s.outcomes
            .iter()
            .enumerate()
            .map(|(i, o)| {
                let mut row = vec![o.target.name.to_string(), o.target.printed.to_string()];
                for bst in &s.best {
                    let v = bst.values[i];
                    let mark = if reproduces(v, &o.target) { " ✓" } else { "" };
                    row.push(format!("{v:.4}{mark}"));
                }
                row.push(o.reproduced_by.to_string());
                row
            })
            .collect(),
    ));
    b.push(Heading(2, "Modified Euler step size and FFT bins".into()));
    b.push(Table(
        [
            "dt [s]",
            "energy change at 100 s",
            "at 1000 s",
            "frequency, accurate procedure, first 100 s (N = 10001) [rad/s]",
            "largest bin, 100 s record (FFT over N = 10000) [rad/s]",
            "its amplitude [m]",
            "largest bin, 200 s record (N = 20001) [rad/s]",
        ]
        .map(String::from)
        .to_vec(),
        r.free
            .heun_steps
            .iter()
            .map(|h| {
                vec![
                    h.dt.to_string(),
                    sci(h.energy_change_100),
                    sci(h.energy_change_1000),
                    format!("{:.6}", h.frequency_accurate),
                    format!("{:.4}", h.frequency_paper),
                    format!("{:.4}", h.amplitude_paper),
                    format!("{:.4}", h.frequency_paper_200),
                ]
            })
            .collect(),
    ));
    b.push(Table(
        [
            "record T [s]",
            "bin spacing [rad/s]",
            "exact: largest bin [rad/s]",
            "its amplitude [m]",
            "HPM: largest bin [rad/s]",
        ]
        .map(String::from)
        .to_vec(),
        r.free
            .bins
            .iter()
            .map(|x| {
                vec![
                    x.record.to_string(),
                    format!("{:.5}", x.resolution),
                    format!("{:.5}", x.frequency),
                    format!("{:.5}", x.amplitude),
                    format!("{:.5}", x.hpm_frequency),
                ]
            })
            .collect(),
    ));
    b.push(Heading(2, "Files".into()));
    b.push(Para("figures/*.svg and *.png (each figure), tables/*.csv (each table, and the time histories and spectra drawn in the figures), results.json (every number above), report.md (this report in Markdown). Regenerate with `tlp-surge paper --force`.".into()));
    b
}

fn peaks_table(peaks: &[tlp_surge::report::paper::PeakTable]) -> Block {
    let mut rows = Vec::new();
    for p in peaks {
        for (name, set) in [
            ("100 s rectangular, FFT N = 10000", &p.paper),
            ("1000 s accurate, N = 100001", &p.accurate),
        ] {
            let cell = |k: usize| {
                set[k]
                    .iter()
                    .take(3)
                    .map(|pk| format!("{:.4} @ {:.4}", pk.amplitude, pk.frequency))
                    .collect::<Vec<_>>()
                    .join("; ")
            };
            rows.push(vec![
                label(p.method).to_string(),
                name.to_string(),
                cell(0),
                cell(1),
                cell(2),
            ]);
        }
    }
    Block::Table(
        [
            "method",
            "procedure",
            "x peaks: amplitude [m] @ rad/s",
            "v peaks [m/s]",
            "a peaks [m/s²]",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    )
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Minimal inline Markdown for HTML: **bold** and `code`.
fn inline_html(s: &str) -> String {
    let mut out = String::new();
    let e = escape(s);
    let mut bold = false;
    let mut code = false;
    let mut chars = e.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '*' && chars.peek() == Some(&'*') {
            chars.next();
            out.push_str(if bold { "</strong>" } else { "<strong>" });
            bold = !bold;
        } else if c == '`' {
            out.push_str(if code { "</code>" } else { "<code>" });
            code = !code;
        } else {
            out.push(c);
        }
    }
    out
}

const CSS: &str = "body{font-family:-apple-system,Segoe UI,Helvetica,Arial,sans-serif;max-width:1000px;margin:2em auto;padding:0 1em;color:#222;line-height:1.5}\
h1{font-size:1.7em;border-bottom:2px solid #ccc}h2{margin-top:2em;border-bottom:1px solid #ddd}\
table{border-collapse:collapse;margin:1em 0;font-size:0.9em}th,td{border:1px solid #ccc;padding:4px 8px;text-align:right}\
td{white-space:nowrap}td.text{white-space:normal;text-align:left;min-width:16em}.scroll{overflow-x:auto}\
th{background:#f3f3f3}td:first-child{text-align:left}figure{margin:1.5em 0}figure img{width:100%;max-width:900px;border:1px solid #eee}\
figcaption{font-size:0.9em;color:#555}code{background:#f4f4f4;padding:0 3px}li{margin:0.5em 0}";

/// The report's Markdown and HTML; `section` (the frequency-response blocks) goes before the
/// closing "Files" heading.
fn documents(
    r: &PaperResults,
    findings: &[Finding],
    figs: &[Fig],
    section: Vec<Block>,
) -> (String, String) {
    let mut md = String::new();
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>tlp-surge: Tabeshpour &amp; Shoghi (2014) reproduced</title><style>{CSS}</style></head><body>\n"
    );
    let mut all = blocks(r, findings, figs);
    let at = all
        .iter()
        .position(|b| matches!(b, Block::Heading(2, t) if t == "Files"))
        .unwrap_or(all.len());
    all.splice(at..at, section);
    for block in all {
        match block {
            Block::Heading(level, text) => {
                let _ = writeln!(md, "{} {text}\n", "#".repeat(level as usize));
                let _ = writeln!(html, "<h{level}>{}</h{level}>", escape(&text));
            }
            Block::Para(text) => {
                let _ = writeln!(md, "{text}\n");
                let _ = writeln!(html, "<p>{}</p>", inline_html(&text));
            }
            Block::List(items) => {
                html.push_str("<ul>\n");
                for i in items {
                    let _ = writeln!(md, "- {i}");
                    let _ = writeln!(html, "<li>{}</li>", inline_html(&i));
                }
                md.push('\n');
                html.push_str("</ul>\n");
            }
            Block::Table(header, rows) => {
                let _ = writeln!(md, "| {} |", header.join(" | "));
                let _ = writeln!(md, "|{}", "---|".repeat(header.len()));
                html.push_str("<div class=\"scroll\"><table><thead><tr>");
                for h in &header {
                    let _ = write!(html, "<th>{}</th>", escape(h));
                }
                html.push_str("</tr></thead><tbody>\n");
                for row in rows {
                    let _ = writeln!(md, "| {} |", row.join(" | "));
                    html.push_str("<tr>");
                    for c in &row {
                        // Numbers never wrap; only prose cells (long, with spaces) do.
                        let class = if c.chars().count() > 40 && c.contains(' ') {
                            " class=\"text\""
                        } else {
                            ""
                        };
                        let _ = write!(html, "<td{class}>{}</td>", escape(c));
                    }
                    html.push_str("</tr>\n");
                }
                md.push('\n');
                html.push_str("</tbody></table></div>\n");
            }
            Block::Figure(file, caption) => {
                let _ = writeln!(
                    md,
                    "![{}](figures/{file}.svg)\n\n*{}*\n",
                    escape(&caption),
                    caption
                );
                let _ = writeln!(
                    html,
                    "<figure><img src=\"figures/{file}.svg\" alt=\"{0}\"><figcaption>{0} (<a href=\"figures/{file}.png\">PNG, 2×</a>)</figcaption></figure>",
                    escape(&caption)
                );
            }
        }
    }
    html.push_str("<hr><p><small>Generated by tlp-surge. Every number is also in results.json.</small></p></body></html>\n");
    (md, html)
}
