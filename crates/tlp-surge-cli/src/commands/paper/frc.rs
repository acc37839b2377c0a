//! The report's frequency-response section: its figures, tables, findings and text, rendered
//! from [`ResponseSection`] (every number computed by the library at run time).

use super::figures::fig;
use super::markup::Block;
use super::{Fig, Finding};
use crate::output::Csv;
use serde_json::json;
use tlp_surge::report::paper_response::{
    BranchPoint, HarmonicsStep, PaperFrc, ResponseSection, TlpFrc, HARMONICS_TOL,
};
use tlp_surge::response::FrequencyResponse;
use tlp_surge_plot::frc::{
    frc_figure, CurveSample, FrcData, BACKBONE_COLOR, CURVE_COLOR, FOLD_COLOR,
};
use tlp_surge_plot::frc_compare::{frc_comparison_figure, NamedCurve};
use tlp_surge_plot::{Color, LineStyle, Marker, Series};

/// Colour of the set-down model's curve (Okabe-Ito reddish purple).
const SETDOWN_COLOR: Color = Color(204, 121, 167);
/// Half-width of the zoom on the paper's point [rad/s].
const ZOOM: f64 = tlp_surge::report::paper_response::ZOOM_HALF_WIDTH;

/// Figure names of the section.
pub(super) const FIGURES: [&str; 3] = [
    "frc-paper-forced",
    "frc-paper-forced-w2",
    "frc-tlp-tendon-models",
];

/// The curve's max|x| (with its backbone, folds and peak) as [`FrcData`].
fn max_abs_data(frc: &FrequencyResponse, title: String) -> FrcData {
    FrcData {
        title,
        y_label: "max|x| [m]".into(),
        curve: frc
            .curve
            .iter()
            .map(|p| CurveSample {
                omega: p.omega,
                value: p.max_abs_x,
                stable: p.stable,
            })
            .collect(),
        folds: frc.folds.iter().map(|f| (f.omega, f.max_abs_x)).collect(),
        peak: Some((frc.peak.omega, frc.peak.max_abs_x)),
        backbone: frc
            .backbone
            .iter()
            .map(|b| (b.omega, b.amplitude))
            .collect(),
        ..Default::default()
    }
}

fn branch_name(b: &BranchPoint) -> String {
    let d = b.branch.describe();
    d.trim_start_matches("the ").to_string()
}

pub(super) fn figures(s: &ResponseSection) -> Vec<Fig> {
    let p = &s.paper;
    let w = p.point.omega;
    let mut out = Vec::new();

    // 1. The whole curve with the responses at W = 2 rad/s.
    let mut f = frc_figure(&max_abs_data(
        &p.frc,
        format!(
            "Paper's forced case with zeta = {}: frequency response, HB H = {}",
            p.zeta, p.harmonics
        ),
    ));
    // the peak sits next to the upper fold: one marker line for both
    let folds: Vec<f64> = p.folds.iter().map(|f| f.omega).collect();
    let span = p.omega_range.1 - p.omega_range.0;
    if let Some(k) = folds
        .iter()
        .position(|fw| (fw - p.peak.omega).abs() < 0.02 * span)
    {
        f.markers.retain(|m| m.label != "peak");
        let label = format!("fold {}", k + 1);
        if let Some(m) = f.markers.iter_mut().find(|m| m.label == label) {
            m.label = format!("{label}, peak");
        }
    }
    f = f
        .with_series(Series::new(
            "responses at W = 2 rad/s",
            SETDOWN_COLOR,
            LineStyle::Points,
            p.at_paper_omega.iter().map(|b| (b.omega, b.max_abs_x)),
        ))
        .with_marker(Marker::new(w, "paper's W"));
    out.push(fig(
        FIGURES[0],
        format!(
            "The paper's forced case (wn = {} rad/s, eps = {}, f = {} m/s²) with a damping ratio zeta = {} added: max|x| of the steady state against the forcing frequency by harmonic balance (H = {}, chosen automatically), stable solid, unstable dashed (Hill's method), folds (Moore-Spence) and the peak as points, the backbone (free vibration, exact to {:.0e}) dotted. At the paper's W = {} rad/s the curve has {} responses (purple points).",
            p.wn, p.eps, p.force, p.zeta, p.harmonics, p.backbone_error.max(1e-16), w, p.at_paper_omega.len()
        ),
        f,
    ));

    // 2. Zoom on the paper's point: the lower branch's amp1 with the report's other answers.
    let zoom: Vec<CurveSample> = p
        .zoom
        .iter()
        .map(|q| CurveSample {
            omega: q.omega,
            value: q.amp1,
            stable: p.point.stable,
        })
        .collect();
    let lin: Vec<(f64, f64)> = (0..=80)
        .map(|k| {
            let x = w - ZOOM + 2.0 * ZOOM * k as f64 / 80.0;
            (x, p.force / (x * x - p.wn * p.wn).abs())
        })
        .collect();
    let pt = &p.point;
    let mut z = frc_figure(&FrcData {
        title: format!("The paper's point W = {w} rad/s on the lower branch"),
        y_label: "first-harmonic amplitude [m]".into(),
        curve: zoom,
        ..Default::default()
    })
    // the undamped curve lies on the damped one: its own colour, dotted on top, and the
    // legend says by how much they differ, or its entry would name a line nobody sees
    .with_series(Series::new(
        format!(
            "HB without damping (dotted, on the damped curve to {}%)",
            crate::output::format_sig(
                100.0
                    * p.zoom
                        .iter()
                        .map(|q| ((q.amp1_undamped - q.amp1) / q.amp1).abs())
                        .fold(0.0, f64::max),
                2
            )
        ),
        tlp_surge_plot::frc::SWEEP_UP_COLOR,
        LineStyle::Dotted,
        p.zoom.iter().map(|q| (q.omega, q.amp1_undamped)),
    ))
    .with_series(Series::new(
        "linear steady state f/|wn² − W²|",
        Color::DARK_GREY,
        LineStyle::Dotted,
        lin,
    ))
    .with_series(Series::new(
        format!("HB at W, zeta = {}", p.zeta),
        Color::BLACK,
        LineStyle::Points,
        [(w, pt.hb_amplitude)],
    ))
    .with_series(Series::new(
        "DOP853 from rest, undamped: amplitude at W",
        FOLD_COLOR,
        LineStyle::Points,
        [(w, pt.dop853_amplitude)],
    ))
    .with_series(Series::new(
        "HPM |R| = f/|alpha² − W²|",
        BACKBONE_COLOR,
        LineStyle::Points,
        [(w, pt.hpm_r)],
    ));
    z.x_range = Some((w - ZOOM, w + ZOOM));
    // the data in the upper half, the legend in the lower left
    let (lo, hi) = z
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|q| q.1))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y), b.max(y))
        });
    if hi > lo {
        z.y_range = Some((lo - 1.1 * (hi - lo), hi + 0.05 * (hi - lo)));
    }
    out.push(fig(
        FIGURES[1],
        format!(
            "Zoom on W = {w} rad/s: the first-harmonic amplitude of the lower branch (HB, zeta = {}; {:.4} m at W, {:.4} m without damping), the amplitude at W of the paper's undamped response from rest (DOP853, 1000 s, {:.4} m), the amplitude |R| of cos(W t) in the paper's HPM solution ({:.4} m) and the linear steady state ({:.4} m).",
            p.zeta, pt.hb_amplitude, pt.hb_amplitude_undamped, pt.dop853_amplitude, pt.hpm_r, pt.linear
        ),
        z,
    ));

    // 3. The TLP, both tendon models in one figure.
    let t = &s.tlp;
    let (c, sd) = (&t.models[0], &t.models[1]);
    let dc = max_abs_data(&c.frc, String::new());
    let ds = max_abs_data(&sd.frc, String::new());
    let mut f = frc_comparison_figure(
        &format!(
            "MIT/NREL 5-MW TLP, F = {:.0e} N, zeta = {}: surge frequency response",
            t.force_n, t.zeta
        ),
        "max|x| [m]",
        &[
            NamedCurve {
                name: "cubic (paper)",
                color: CURVE_COLOR,
                data: &dc,
            },
            NamedCurve {
                name: "set-down",
                color: SETDOWN_COLOR,
                data: &ds,
            },
        ],
    );
    f = f.with_marker(Marker::new(t.wn, "wn"));
    // head-room above the curves for the legend (top right, over the cubic's peak otherwise)
    let top = f
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|q| q.1))
        .fold(0.0, f64::max);
    f.y_range = Some((-0.03 * top, 1.4 * top));
    out.push(fig(
        FIGURES[2],
        format!(
            "MIT/NREL 5-MW TLP (M = {:.4e} kg, wn = {:.4} rad/s, wave force F = {:.0e} N from the case, damping ratio zeta = {} chosen): max|x| of the surge steady state in metres against W in rad/s, for the paper's cubic tendon model (H = {}) and the set-down model (H = {}), stable solid, unstable dashed, backbones dotted, folds and peaks as points.",
            t.mass_kg, t.wn, t.force_n, t.zeta, c.harmonics, sd.harmonics
        ),
        f,
    ));
    out
}

fn fold_label(sweep: &str) -> &'static str {
    if sweep == "up" {
        "fold where the up-sweep jumps"
    } else {
        "fold where the down-sweep jumps"
    }
}

fn pct(v: f64) -> String {
    format!("{:+.1}%", 100.0 * v)
}

pub(super) fn findings(s: &ResponseSection) -> Vec<Finding> {
    let p = &s.paper;
    let pt = &p.point;
    let others: Vec<String> = p
        .at_paper_omega
        .iter()
        .filter(|b| b.branch != pt.branch)
        .map(|b| {
            format!(
                "{} {:.4} m ({})",
                branch_name(b),
                b.amp1,
                if b.stable { "stable" } else { "unstable" }
            )
        })
        .collect();
    let t = &s.tlp;
    let (c, sd) = (&t.models[0], &t.models[1]);
    vec![
        Finding {
            key: "frc_paper_point",
            title: format!(
                "On its steady-state curve (zeta = {}), the paper's forced case W = {} rad/s is the {} {} response, first harmonic {:.4} m",
                p.zeta,
                pt.omega,
                if pt.stable { "stable" } else { "unstable" },
                match pt.branch {
                    tlp_surge::report::paper_response::Branch::Lower => "non-resonant".to_string(),
                    b => b.describe(),
                },
                pt.hb_amplitude
            ),
            text: format!(
                "Harmonic balance (H = {}) finds {} responses at W = {} rad/s; the paper's is {} (undamped: {:.4} m), the others are {}. The paper's response from rest, undamped, has {:.4} m at W (DOP853, 1000 s), {:+.1}% off the undamped steady state (without damping its free oscillation never decays, and the cubic couples it to the forced one); the HPM's |R| = f/|alpha² − W²| is {:.4} m. The curve folds at W = {:.4} rad/s (up-sweep jump) and {:.4} rad/s, peak max|x| {:.4} m at {:.4} rad/s. Figures: frc-paper-forced, frc-paper-forced-w2.",
                p.harmonics,
                p.at_paper_omega.len(),
                pt.omega,
                pt.branch.describe(),
                pt.hb_amplitude_undamped,
                others.join(", "),
                pt.dop853_amplitude,
                100.0 * (pt.dop853_amplitude / pt.hb_amplitude_undamped - 1.0),
                pt.hpm_r,
                p.folds.first().map_or(f64::NAN, |f| f.omega),
                p.folds.get(1).map_or(f64::NAN, |f| f.omega),
                p.peak.max_abs_x,
                p.peak.omega,
            ),
            numbers: json!({"branch": pt.branch, "stable": pt.stable, "amp1": pt.hb_amplitude,
                            "amp1_undamped": pt.hb_amplitude_undamped,
                            "dop853": pt.dop853_amplitude, "hpm_r": pt.hpm_r,
                            "zeta": p.zeta, "harmonics": p.harmonics}),
        },
        Finding {
            key: "frc_tlp_setdown",
            title: format!(
                "For the MIT/NREL TLP the set-down tendon model shifts the resonance peak {:.1} times less than the paper's cubic: W = {:.4} rad/s ({}) against {:.4} rad/s ({})",
                1.0 / t.shift_ratio,
                sd.peak.omega,
                pct(sd.peak_shift),
                c.peak.omega,
                pct(c.peak_shift)
            ),
            text: sentence(s),
            numbers: json!({"shift_ratio": t.shift_ratio, "amplitude_ratio": t.amplitude_ratio,
                            "cubic_peak": c.peak, "setdown_peak": sd.peak, "zeta": t.zeta,
                            "force_n": t.force_n}),
        },
    ]
}

/// The one sentence on how far the set-down model moves the peak.
fn sentence(s: &ResponseSection) -> String {
    let t = &s.tlp;
    let (c, sd) = (&t.models[0], &t.models[1]);
    format!(
        "With the case's wave force F = {:.0e} N and zeta = {}, the set-down model's peak is at W = {:.4} rad/s, {} above wn = {:.4} rad/s, against {:.4} rad/s ({}) for the cubic: {:.3} times the cubic's shift; its peak max|x| is {:.2} m against {:.2} m ({:.2} times), and its multivalued band [{:.4}, {:.4}] rad/s is {:.4} rad/s wide against [{:.4}, {:.4}] rad/s ({:.4} rad/s).",
        t.force_n,
        t.zeta,
        sd.peak.omega,
        pct(sd.peak_shift),
        t.wn,
        c.peak.omega,
        pct(c.peak_shift),
        t.shift_ratio,
        sd.peak.max_abs_x,
        c.peak.max_abs_x,
        t.amplitude_ratio,
        band(sd).0,
        band(sd).1,
        band(sd).1 - band(sd).0,
        band(c).0,
        band(c).1,
        band(c).1 - band(c).0,
    )
}

/// (lowest, highest) fold frequency [rad/s].
fn band(m: &TlpFrc) -> (f64, f64) {
    let lo = m
        .folds
        .iter()
        .map(|f| f.omega)
        .fold(f64::INFINITY, f64::min);
    let hi = m
        .folds
        .iter()
        .map(|f| f.omega)
        .fold(f64::NEG_INFINITY, f64::max);
    (lo, hi)
}

fn convergence_text(rows: &[HarmonicsStep]) -> String {
    rows.iter()
        .map(|r| {
            format!(
                "H = {}: {}",
                r.harmonics,
                r.change
                    .map_or("fold count differs".into(), |c| format!("{c:.1e} m"))
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

fn paper_tables(p: &PaperFrc) -> Vec<Block> {
    let mut rows = Vec::new();
    for f in &p.folds {
        rows.push(vec![
            fold_label(f.sweep).to_string(),
            format!("{:.8}", f.omega),
            format!("{:.6}", f.amp1),
            format!("{:.6}", f.max_abs_x),
            f.jump_to.map_or("–".into(), |j| {
                format!("{:.6} / {:.6}", j.amp1, j.max_abs_x)
            }),
        ]);
    }
    rows.push(vec![
        "peak of xmax".into(),
        format!("{:.8}", p.peak.omega),
        format!("{:.6}", p.peak.amp1),
        format!("{:.6}", p.peak.max_abs_x),
        "–".into(),
    ]);
    rows.push(vec![
        "peak of amp1".into(),
        format!("{:.8}", p.peak_amp1.omega),
        format!("{:.6}", p.peak_amp1.amp1),
        format!("{:.6}", p.peak_amp1.max_abs_x),
        "–".into(),
    ]);
    let at = p
        .at_paper_omega
        .iter()
        .map(|b| {
            let m = |k: usize| b.multipliers[k][0].hypot(b.multipliers[k][1]);
            vec![
                branch_name(b),
                format!("{:.6}", b.amp1),
                format!("{:.4}", b.phase),
                format!("{:.6}", b.max_abs_x),
                if b.stable { "stable" } else { "unstable" }.to_string(),
                format!("{:.6}, {:.6}", m(0), m(1)),
            ]
        })
        .collect();
    vec![
        Block::Table(
            [
                "point",
                "W [rad/s]",
                "amp1 [m]",
                "xmax [m]",
                "jumps to amp1 / xmax [m]",
            ]
            .map(String::from)
            .to_vec(),
            rows,
        ),
        Block::Table(
            [
                "response at W = 2 rad/s",
                "amp1 [m]",
                "phase behind cos(W t) [rad]",
                "xmax [m]",
                "stability (Hill)",
                "multiplier moduli",
            ]
            .map(String::from)
            .to_vec(),
            at,
        ),
    ]
}

pub(super) fn blocks(s: &ResponseSection, figs: &[Fig]) -> Vec<Block> {
    use Block::*;
    let figure = |file: &str| {
        let f = figs.iter().find(|f| f.file == file).expect("figure exists");
        Figure(f.file.clone(), f.caption.clone())
    };
    let p = &s.paper;
    let pt = &p.point;
    let t = &s.tlp;
    let (c, sd) = (&t.models[0], &t.models[1]);
    let mut b = vec![
        Heading(2, "Frequency-response curves (harmonic balance)".into()),
        Para(format!(
            "The paper integrates its forced case from rest without damping, so the response keeps its free oscillation and never settles. Its steady state is a periodic orbit on the frequency-response curve, computed here as `tlp-surge response` does: harmonic balance with odd harmonics (H raised by 2 until the amplitudes along the curve, at the folds and at the peaks change by less than {HARMONICS_TOL:.0e} × max(1 m, peak) from H − 2), pseudo-arclength continuation in W, stability by Hill's method with all harmonics (every point checked against the Floquet multipliers of a DOP853 integration), folds by Moore-Spence, the backbone by harmonic balance of the free system. In the tables amp1 is the first-harmonic amplitude and xmax = max over t of |x(t)|, both in metres. A small damping ratio zeta = {} is added (the paper has none; an undamped curve has no finite peak)."
            , p.zeta
        )),
        Heading(
            3,
            format!(
                "The paper's forced case on its curve (wn = {} rad/s, eps = {}, f = {} m/s², zeta = {})",
                p.wn, p.eps, p.force, p.zeta
            ),
        ),
        Para(format!(
            "H = {} ({}); {} continuation points over [{}, {}] rad/s, {} unstable; largest Hill − Floquet multiplier difference {:.1e}; backbone against the exact elliptic frequency: largest relative difference {:.1e}.",
            p.harmonics,
            convergence_text(&p.convergence),
            p.points,
            p.omega_range.0,
            p.omega_range.1,
            p.unstable_points,
            p.max_floquet_difference.unwrap_or(0.0),
            p.backbone_error
        )),
        figure(FIGURES[0]),
    ];
    b.extend(paper_tables(p));
    b.push(Para(format!(
        "The paper's point: at W = {} rad/s the undamped response from rest has the amplitude {:.6} m at W (DOP853, accurate procedure over 1000 s; the HPM response's spectrum gives {:.6} m and its |R| = f/|alpha² − W²| with alpha = {:.6} rad/s is {:.6} m). The nearest response of the curve is {}, {}: first harmonic {:.6} m at zeta = {} and {:.6} m on the same branch without damping (Newton at fixed W); the linear steady state is {:.6} m. The response from rest is {:+.2}% off the undamped steady state: it is not periodic, and its free oscillation interacts with the forced one through the cubic.",
        pt.omega,
        pt.dop853_amplitude,
        pt.hpm_spectral,
        p.reference.hpm_alpha,
        pt.hpm_r,
        pt.branch.describe(),
        if pt.stable { "stable" } else { "unstable" },
        pt.hb_amplitude,
        p.zeta,
        pt.hb_amplitude_undamped,
        pt.linear,
        100.0 * (pt.dop853_amplitude / pt.hb_amplitude_undamped - 1.0),
    )));
    b.push(figure(FIGURES[1]));
    b.push(Heading(
        3,
        "MIT/NREL 5-MW TLP: the paper's cubic and the set-down tendon models".into(),
    ));
    b.push(Para(format!(
        "Case cases/mit-nrel-5mw-tlp.toml: M = {:.6e} kg, wn = {:.6} rad/s (both models have the same linear stiffness), the case's wave force F = {:.0e} N (illustrative, as `tlp-surge response --case` takes it), damping ratio zeta = {} (a choice: the case has none), W over [{:.4}, {:.4}] rad/s. The cubic model is the paper's eq (3e) with the tendon data; the set-down model lets the hull heave against its waterplane stiffness (AFT oversampled {}×, {} samples per period). {}",
        t.mass_kg,
        t.wn,
        t.force_n,
        t.zeta,
        t.omega_range.0,
        t.omega_range.1,
        tlp_surge::report::paper_response::SETDOWN_OVERSAMPLING,
        sd.samples_per_period,
        sentence(s)
    )));
    b.push(figure(FIGURES[2]));
    let mut rows = Vec::new();
    for m in [c, sd] {
        let name = if m.model == "paper" {
            "cubic (paper)"
        } else {
            "set-down"
        };
        for f in &m.folds {
            rows.push(vec![
                name.to_string(),
                fold_label(f.sweep).to_string(),
                format!("{:.6}", f.omega),
                format!("{:.4}", f.amp1),
                format!("{:.4}", f.max_abs_x),
                f.jump_to
                    .map_or("–".into(), |j| format!("{:.4}", j.max_abs_x)),
            ]);
        }
        rows.push(vec![
            name.to_string(),
            format!("peak of xmax (W/wn − 1 = {})", pct(m.peak_shift)),
            format!("{:.6}", m.peak.omega),
            format!("{:.4}", m.peak.amp1),
            format!("{:.4}", m.peak.max_abs_x),
            "–".into(),
        ]);
    }
    b.push(Table(
        [
            "tendon model",
            "point",
            "W [rad/s]",
            "amp1 [m]",
            "xmax [m]",
            "jumps to xmax [m]",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    ));
    b.push(Para(format!(
        "Harmonics: cubic H = {} ({}); set-down H = {} ({}). Unstable points: {} of {} and {} of {}; largest Hill − Floquet difference {:.1e} and {:.1e}.",
        c.harmonics,
        convergence_text(&c.convergence),
        sd.harmonics,
        convergence_text(&sd.convergence),
        c.unstable_points,
        c.points,
        sd.unstable_points,
        sd.points,
        c.max_floquet_difference.unwrap_or(0.0),
        sd.max_floquet_difference.unwrap_or(0.0),
    )));
    b
}

fn curve_csv(frc: &FrequencyResponse) -> String {
    let mut t = Csv::new(&[
        "omega [rad/s]",
        "amp1 [m]",
        "max|x| [m]",
        "stable",
        "|mu1|",
        "|mu2|",
    ]);
    for p in &frc.curve {
        t.row(&[
            p.omega,
            p.amp1,
            p.max_abs_x,
            f64::from(u8::from(p.stable)),
            p.multipliers[0][0].hypot(p.multipliers[0][1]),
            p.multipliers[1][0].hypot(p.multipliers[1][1]),
        ]);
    }
    t.into_string()
}

fn backbone_csv(frc: &FrequencyResponse) -> String {
    let mut t = Csv::new(&[
        "amplitude max|x| [m]",
        "omega HB [rad/s]",
        "omega exact [rad/s]",
    ]);
    for b in &frc.backbone {
        t.row(&[b.amplitude, b.omega, b.omega_exact]);
    }
    t.into_string()
}

pub(super) fn tables(s: &ResponseSection) -> Vec<(&'static str, String)> {
    let mut folds = Csv::new(&["case", "kind", "omega [rad/s]", "amp1 [m]", "max|x| [m]"]);
    let mut add = |case: &str, frc: &FrequencyResponse| {
        for f in &frc.folds {
            folds.row_text(&[
                case.to_string(),
                format!("{}-sweep fold", f.sweep),
                f.omega.to_string(),
                f.amp1.to_string(),
                f.max_abs_x.to_string(),
            ]);
        }
        folds.row_text(&[
            case.to_string(),
            "peak".into(),
            frc.peak.omega.to_string(),
            frc.peak.amp1.to_string(),
            frc.peak.max_abs_x.to_string(),
        ]);
    };
    add("paper", &s.paper.frc);
    add("tlp cubic", &s.tlp.models[0].frc);
    add("tlp setdown", &s.tlp.models[1].frc);
    vec![
        ("frc_paper_curve", curve_csv(&s.paper.frc)),
        ("frc_paper_backbone", backbone_csv(&s.paper.frc)),
        ("frc_tlp_cubic_curve", curve_csv(&s.tlp.models[0].frc)),
        ("frc_tlp_setdown_curve", curve_csv(&s.tlp.models[1].frc)),
        ("frc_folds_peaks", folds.into_string()),
    ]
}
