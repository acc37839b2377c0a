//! Command-line flags in their raw form; `commands` validates them into library types.

use crate::numeric::{count, number, Range};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// Nonlinear surge dynamics of tension leg platforms (TLPs): the Duffing model of Tabeshpour &
/// Shoghi (2014), its exact elliptic solution, HPM, linear and numerical solutions, spectra and
/// real platforms.
///
/// Frequencies are angular (rad/s) everywhere. Human-readable tables by default; --json prints one
/// JSON document on stdout instead. Exit status: 0 success, 2 usage error, 1 failure.
#[derive(Debug, Parser)]
#[command(name = "tlp-surge", version, about, long_about, max_term_width = 100)]
pub struct Cli {
    /// The command to run.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Reproduce the whole paper (tables, figures, findings) as an HTML/Markdown report.
    Paper(PaperArgs),
    /// Free-vibration frequency: exact (elliptic), HPM eq (17), He's HPM and Lindstedt-Poincare.
    Frequency(FrequencyArgs),
    /// The paper's Table 1 (wn = 1 rad/s), recomputed, with the exact frequency beside it.
    Table1(JsonArg),
    /// Free vibration x(0) = A, x'(0) = 0 by every method, with spectra and comparisons.
    Free(FreeArgs),
    /// Forced vibration x'' + ... = f cos(W t) from (x0, v0) by every method, with spectra.
    Forced(ForcedArgs),
    /// A physical platform from a case file: stiffness, natural period, tendon models side by side.
    Platform(PlatformArgs),
    /// Rainflow cycle counting (ASTM E1049-85) of a series in a CSV or .npy file.
    Rainflow(crate::commands::rainflow::RainflowArgs),
    /// Cycles to failure of stress ranges on an S-N curve (DNV-RP-C203:2016 or custom).
    Sn(crate::commands::rainflow::SnArgs),
    /// Spectral fatigue damage of a stress PSD: narrow band, Dirlik, Jiao-Moan.
    Damage(crate::commands::rainflow::DamageArgs),
    /// Long-term tendon fatigue over sea states and seeds (irregular seas), sharded for a
    /// cluster; `fatigue merge` combines the shards.
    Fatigue(crate::commands::fatigue::FatigueArgs),
    /// Regular-wave Morison loads on the fixed hull of a case with a [hydro] table.
    Loads(LoadsArgs),
    /// An irregular sea state: spectrum, synthesised record, loads, surge, set-down and tension.
    Sea(SeaArgs),
    /// Planar (surge-heave-pitch) case: equilibrium, mass, added mass, stiffness, natural modes.
    Modes(crate::commands::modes::ModesArgs),
    /// Planar case: linear RAOs of surge, heave, pitch and tendon tension, drag linearised for a
    /// sea state, response standard deviations.
    Rao(crate::commands::rao::RaoArgs),
    /// Steady-state frequency-response curve by harmonic balance: stability, folds, jumps, peak,
    /// backbone, and time-domain sweeps.
    Response(ResponseArgs),
    /// An environmental contour (IFORM or ISORM) of the DNV-RP-C205 Hs-Tz model: built in,
    /// given, or fitted to a scatter diagram.
    Contour(crate::commands::contour::ContourArgs),
    /// Short-term extremes of surge and tendon tension in one sea state: spectral and
    /// simulated (Gumbel, peaks over threshold) side by side, and the slack probability.
    Extremes(crate::commands::extremes::ExtremesArgs),
    /// Design assessment: natural periods, contour and design point, response extremes,
    /// fatigue life per tendon and the design checks ([checks]) as one report.
    Assess(crate::commands::assess::AssessArgs),
}

/// Just `--json`.
#[derive(Debug, Args)]
pub struct JsonArg {
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// Flags of `paper`.
#[derive(Debug, Args)]
pub struct PaperArgs {
    /// Output folder of the report (built in a temporary folder, then renamed into place).
    #[arg(long, value_name = "DIR", default_value = "tlp-surge-paper")]
    pub out: PathBuf,
    /// Replace an existing output folder of `paper` (one that holds only what it wrote).
    #[arg(long)]
    pub overwrite: bool,
    /// Deprecated spelling of --overwrite (kept for scripts; prints a note).
    #[arg(long = "force", hide = true)]
    pub force_deprecated: bool,
    /// Print results.json on stdout instead of a summary.
    #[arg(long)]
    pub json: bool,
}

/// Flags of `frequency`.
#[derive(Debug, Args)]
pub struct FrequencyArgs {
    /// Linear natural frequency wn [rad/s], > 0.
    #[arg(long, default_value_t = tlp_surge::defaults::WN, allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")))]
    pub wn: f64,
    /// Cubic coefficient eps [1/(m^2 s^2)] (negative: softening).
    #[arg(long, default_value_t = tlp_surge::defaults::EPS, allow_hyphen_values = true, value_parser = number(Range::finite("1/(m^2 s^2)")))]
    pub eps: f64,
    /// Initial amplitude A [m] (x(0) = A, x'(0) = 0). (`--amplitude` is a deprecated spelling.)
    #[arg(long = "initial-amplitude", alias = "amplitude", value_name = "A", default_value_t = tlp_surge::defaults::AMPLITUDE, allow_hyphen_values = true, value_parser = number(Range::finite("m")))]
    pub amplitude: f64,
    /// Print one JSON document on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Flags shared by `free` and `forced`: methods, integration, sampling, spectra and output.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Methods to run, comma-separated: exact, hpm, linear, heun, rk4, dop853, symplectic,
    /// yoshida4 [default: all that apply to the case: exact only for free vibration; exact, hpm,
    /// symplectic and yoshida4 only without damping].
    #[arg(long, value_delimiter = ',', value_name = "M,...")]
    pub method: Vec<String>,
    /// Fixed step of heun, rk4, symplectic and yoshida4 [s].
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub dt: f64,
    /// Relative tolerance of dop853.
    #[arg(long, default_value = "1e-10", allow_hyphen_values = true, value_parser = number(Range::half_open(1e-14, 1.0, "")))]
    pub rtol: f64,
    /// Absolute tolerance of dop853 [m, m/s].
    #[arg(long, default_value = "1e-12", allow_hyphen_values = true, value_parser = number(Range::non_negative("m, m/s")))]
    pub atol: f64,
    /// Length of the record [s] [default: 1000, or the case file's duration_s].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub duration: Option<f64>,
    /// Spacing of the output samples [s], independent of the integration step [default: 0.01,
    /// or the case file's output_dt_s].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub output_dt: Option<f64>,
    /// Spectral procedure: `accurate` (Hann, interpolated, least-squares refined) or `paper`
    /// (rectangular window, largest bin, v and a peaks as omega and omega^2 times x's).
    #[arg(long, default_value = "accurate")]
    pub spectrum: String,
    /// Number of spectral peaks reported per quantity.
    #[arg(long, default_value_t = 3, allow_hyphen_values = true, value_parser = count(1, 1000))]
    pub peaks: u64,
    /// Times [s] at which samples are reported, comma-separated, within [0, duration].
    #[arg(
        long,
        value_delimiter = ',',
        value_name = "T,...",
        allow_hyphen_values = true,
        value_parser = number(Range::non_negative("s"))
    )]
    pub at: Vec<f64>,
    /// Reference method for the percent differences [default: exact if run, else dop853].
    #[arg(long)]
    pub reference: Option<String>,
    /// Write series (CSV), spectra (CSV) and summary.json into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace an existing non-empty --out folder.
    #[arg(long)]
    pub overwrite: bool,
    /// Run exact and HPM on a damped case anyway, ignoring the damping (they cannot carry it).
    #[arg(long)]
    pub ignore_damping: bool,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Largest record (output samples per method) to run; a longer one is refused before it
    /// starts [default: whatever keeps the estimated memory within half the physical memory].
    #[arg(long, value_name = "N", allow_hyphen_values = true,
          value_parser = count(1, u64::MAX))]
    pub max_samples: Option<u64>,
    /// Refuse runs whose fixed-step methods would take more steps than this (duration / dt per
    /// method; raise it for long runs: 1e7 RK4 steps take about half a second).
    #[arg(long, default_value_t = DEFAULT_MAX_STEPS, value_name = "N",
          allow_hyphen_values = true, value_parser = count(1, 1_000_000_000_000))]
    pub max_steps: u64,
}

/// Default of `--max-steps`.
pub const DEFAULT_MAX_STEPS: u64 = 10_000_000;

/// Flags of `free`.
#[derive(Debug, Args)]
pub struct FreeArgs {
    /// Linear natural frequency wn [rad/s], > 0 [default: 1, the paper's case].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")))]
    pub wn: Option<f64>,
    /// Cubic coefficient eps [1/(m^2 s^2)] [default: 0.5].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::finite("1/(m^2 s^2)")))]
    pub eps: Option<f64>,
    /// Initial amplitude A [m], x(0) = A, x'(0) = 0 [default: 1, or the case file's amplitude_m
    /// with --case]. (`--amplitude` is a deprecated spelling.)
    #[arg(long = "initial-amplitude", alias = "amplitude", value_name = "A", allow_hyphen_values = true, value_parser = number(Range::finite("m")))]
    pub amplitude: Option<f64>,
    /// Damping ratio zeta in [0, 1) [default: 0, or the case file's damping with --case].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::half_open(0.0, 1.0, "")))]
    pub zeta: Option<f64>,
    /// A platform case file (TOML) instead of --wn/--eps: physical units (m, s, N).
    #[arg(long, value_name = "CASE.toml", conflicts_with_all = ["wn", "eps"])]
    pub case: Option<PathBuf>,
    /// Tendon model for --case: paper, geometric or setdown
    /// [default: setdown when the case gives waterplane_area_m2, else geometric].
    #[arg(long, requires = "case")]
    pub tendon: Option<String>,
    /// Method, integration, sampling and output flags.
    #[command(flatten)]
    pub run: RunArgs,
}

/// Flags of `forced`.
#[derive(Debug, Args)]
pub struct ForcedArgs {
    /// Linear natural frequency wn [rad/s], > 0 [default: 1, the paper's case].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")))]
    pub wn: Option<f64>,
    /// Cubic coefficient eps [1/(m^2 s^2)] [default: 0.5].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::finite("1/(m^2 s^2)")))]
    pub eps: Option<f64>,
    /// Forcing amplitude per unit mass f [m/s^2] [default: 1].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::finite("m/s^2")))]
    pub force: Option<f64>,
    /// Forcing frequency W [rad/s], > 0 [default: 2].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")))]
    pub omega: Option<f64>,
    /// Initial displacement [m].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = number(Range::finite("m")))]
    pub x0: f64,
    /// Initial velocity [m/s].
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true, value_parser = number(Range::finite("m/s")))]
    pub v0: f64,
    /// Damping ratio zeta in [0, 1) [default: 0, or the case file's damping with --case].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::half_open(0.0, 1.0, "")))]
    pub zeta: Option<f64>,
    /// Lower end of the HPM root search for alpha [rad/s].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")))]
    pub alpha_min: Option<f64>,
    /// Upper end of the HPM root search for alpha [rad/s].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")))]
    pub alpha_max: Option<f64>,
    /// A platform case file (TOML) instead of --wn/--eps/--force/--omega (m, s, N).
    #[arg(long, value_name = "CASE.toml", conflicts_with_all = ["wn", "eps", "force", "omega"])]
    pub case: Option<PathBuf>,
    /// Tendon model for --case: paper, geometric or setdown
    /// [default: setdown when the case gives waterplane_area_m2, else geometric].
    #[arg(long, requires = "case")]
    pub tendon: Option<String>,
    /// Method, integration, sampling and output flags.
    #[command(flatten)]
    pub run: RunArgs,
}

/// Flags of `platform`.
#[derive(Debug, Args)]
pub struct PlatformArgs {
    /// The case file (TOML; keys documented in cases/README.md), as --case or positional.
    #[arg(
        long = "case",
        value_name = "CASE.toml",
        required_unless_present = "case_positional",
        conflicts_with = "case_positional"
    )]
    pub case: Option<PathBuf>,
    /// The case file as a positional argument (the older spelling of --case).
    #[arg(value_name = "CASE.toml", hide = true)]
    pub case_positional: Option<PathBuf>,
    /// Tendon model marked as the headline (all the case supports are tabulated): paper,
    /// geometric or setdown [default: setdown when the case gives waterplane_area_m2, else geometric].
    #[arg(long)]
    pub tendon: Option<String>,
    /// Surge offsets [m] for the force / tension / set-down tables, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        value_name = "X,...",
        allow_hyphen_values = true,
        value_parser = number(Range::finite("m"))
    )]
    pub offsets: Vec<f64>,
    /// Surge amplitude A [m] at which eps A^2 / wn^2 and the tension rise are reported
    /// [default: the case's amplitude_m, else 10 m]. (`--amplitude` is a deprecated spelling.)
    #[arg(long = "surge-amplitude", alias = "amplitude", value_name = "A", allow_hyphen_values = true, value_parser = number(Range::finite("m")))]
    pub amplitude: Option<f64>,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// Flags of `loads`.
#[derive(Debug, Args)]
pub struct LoadsArgs {
    /// The case file (TOML) with a [hydro] table.
    #[arg(long, value_name = "CASE.toml")]
    pub case: PathBuf,
    /// Wave frequency W [rad/s], > 0.
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")))]
    pub omega: f64,
    /// Wave amplitude a [m] (half the wave height), > 0. (`--amplitude` is a deprecated spelling.)
    #[arg(long = "wave-amplitude", alias = "amplitude", value_name = "a", allow_hyphen_values = true, value_parser = number(Range::positive("m")))]
    pub amplitude: f64,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// Flags of `sea` (sea-state defaults from the case's [sea] table).
#[derive(Debug, Args)]
pub struct SeaArgs {
    /// The case file (TOML) with [hydro] and usually [sea] tables.
    #[arg(long, value_name = "CASE.toml")]
    pub case: PathBuf,
    /// Platform model: surge (today's surge equation) or planar (surge, heave and pitch with
    /// elastic tendons; needs a planar case) [default: surge].
    #[arg(long)]
    pub model: Option<String>,
    /// Tendon model: paper, geometric or setdown [default: setdown when the case gives
    /// waterplane_area_m2, else geometric].
    #[arg(long)]
    pub tendon: Option<String>,
    /// Significant wave height Hs [m], > 0 [default: the case's hs_m].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("m")))]
    pub hs: Option<f64>,
    /// Peak period Tp [s], > 0 [default: the case's tp_s].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub tp: Option<f64>,
    /// Spectrum: jonswap or pm [default: the case's, else jonswap].
    #[arg(long)]
    pub spectrum: Option<String>,
    /// JONSWAP peak enhancement factor: a number from 1 to 20, or dnv (the DNV-RP-C205 rule
    /// from Tp / sqrt(Hs)) [default: the case's, else dnv].
    #[arg(long, allow_hyphen_values = true)]
    pub gamma: Option<String>,
    /// Rescale the spectrum so that 4 sqrt(m0) equals Hs exactly (off by default: the DNV form
    /// with A_gamma as written).
    #[arg(long)]
    pub renormalise: bool,
    /// Record length T [s] (the record's period) [default: the case's, else 10800].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub duration: Option<f64>,
    /// Output step [s]; duration / dt must be an integer [default: the case's, else 0.1].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("s")))]
    pub dt: Option<f64>,
    /// Highest component frequency [rad/s], at most pi/dt [default: the case's, else pi/dt].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::positive("rad/s")))]
    pub omega_max: Option<f64>,
    /// Phase seed (ChaCha20) of the wave components [default: the case's, else 1]. (`--seed` is
    /// a deprecated spelling.)
    #[arg(
        long = "phase-seed",
        alias = "seed",
        value_name = "S",
        conflicts_with = "phases"
    )]
    pub seed: Option<u64>,
    /// Phases file: K phases in radians for k = 1..K, a 1-D float64 .npy or a one-column CSV.
    #[arg(long, value_name = "FILE")]
    pub phases: Option<PathBuf>,
    /// Component amplitudes: deterministic or rayleigh [default: the case's, else
    /// deterministic].
    #[arg(long)]
    pub amplitudes: Option<String>,
    /// Start-up window before the record [s] [default: the case's transient_s, else the surge
    /// mode's 1 % decay time, 5 to 40 natural periods].
    #[arg(long, allow_hyphen_values = true, value_parser = number(Range::non_negative("s")))]
    pub transient: Option<f64>,
    /// Skip the platform response (spectrum, record and loads only).
    #[arg(long)]
    pub no_response: bool,
    /// Time stepping of the surge record: output-step (RK4 steps of the output dt on forcing
    /// at dt/2) or double-step (RK4 steps of 2 dt on forcing at dt, odd samples by cubic
    /// Hermite interpolation; what `fatigue` runs) [default: output-step].
    #[arg(long, value_name = "STEPPING")]
    pub stepping: Option<String>,
    /// Times [s] at which to report eta and the fixed-hull wave force, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true, value_parser = number(Range::non_negative("s")),
        value_name = "T,..."
    )]
    pub at: Vec<f64>,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Write the records (CSV) and figures (SVG, PNG) into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace an existing --out folder written by `sea`.
    #[arg(long)]
    pub overwrite: bool,
    /// Deprecated spelling of --overwrite (kept for scripts; prints a note).
    #[arg(long = "force", hide = true)]
    pub force_deprecated: bool,
}

/// Flags of `response`.
#[derive(Debug, Args)]
pub struct ResponseArgs {
    /// Linear natural frequency wn [rad/s], > 0 [default: 1, the paper's case].
    #[arg(long, allow_hyphen_values = true)]
    pub wn: Option<f64>,
    /// Cubic coefficient eps [1/(m^2 s^2)] [default: 0.5, the paper's case].
    #[arg(long, allow_hyphen_values = true)]
    pub eps: Option<f64>,
    /// A platform case file (TOML) instead of --wn/--eps: physical units (m, s, N).
    #[arg(long, value_name = "CASE.toml", conflicts_with_all = ["wn", "eps"])]
    pub case: Option<PathBuf>,
    /// Tendon model for --case: paper, geometric or setdown (the exact forces go through AFT)
    /// [default: setdown when the case gives waterplane_area_m2, else geometric].
    #[arg(long, requires = "case")]
    pub tendon: Option<String>,
    /// Damping ratio zeta in [0, 1) [default: 0, or the case file's damping with --case].
    #[arg(long, allow_hyphen_values = true)]
    pub zeta: Option<f64>,
    /// Forcing amplitude: f [m/s^2] of the normalised equation [default: 1], or with --case the
    /// force F [N] [default: the case's wave force_n].
    #[arg(long, allow_hyphen_values = true)]
    pub force: Option<f64>,
    /// Start of the frequency range W0 [rad/s], > 0. (`--from` is a deprecated spelling.)
    #[arg(
        long = "omega-from",
        alias = "from",
        value_name = "W0",
        allow_hyphen_values = true,
        required_unless_present = "backbone_only"
    )]
    pub from: Option<f64>,
    /// End of the frequency range W1 [rad/s], > W0. (`--to` is a deprecated spelling.)
    #[arg(
        long = "omega-to",
        alias = "to",
        value_name = "W1",
        allow_hyphen_values = true,
        required_unless_present = "backbone_only"
    )]
    pub to: Option<f64>,
    /// Number of harmonics H (odd unless --all-harmonics), or `auto`: raise H until the
    /// amplitudes change by less than --tol from H - 2.
    #[arg(long, default_value = tlp_surge::defaults::RESPONSE_HARMONICS, allow_hyphen_values = true)]
    pub harmonics: String,
    /// Tolerance of --harmonics auto [m], absolute up to a peak of 1 m, relative to the peak above.
    #[arg(long, default_value = tlp_surge::defaults::RESPONSE_TOL_TEXT, allow_hyphen_values = true)]
    pub tol: f64,
    /// Use every harmonic 0..H (with the mean) instead of the odd ones only.
    #[arg(long)]
    pub all_harmonics: bool,
    /// How Hill's method finds the two multipliers of each point: `newton` (Hill's determinant
    /// predicts, Newton on the quadratic eigenproblem corrects to the Hill eigenvalue; falls back
    /// on the eigenvalues when in doubt) or `eigenvalues` (every eigenvalue of the Hill matrix,
    /// the two with the smallest |Im| kept: the reference, about 10 times slower per point).
    #[arg(long, default_value = "newton", value_parser = ["newton", "eigenvalues"])]
    pub hill: String,
    /// Also run quasi-static up and down sweeps in the time domain (DOP853) and report the jumps.
    #[arg(long)]
    pub sweep: bool,
    /// Only the backbone (free, undamped frequency against amplitude) up to
    /// --backbone-amplitude.
    #[arg(long)]
    pub backbone_only: bool,
    /// Largest backbone amplitude [m] for --backbone-only [default: 1, or the case file's
    /// amplitude_m]. (`--amplitude` is a deprecated spelling.)
    #[arg(
        long = "backbone-amplitude",
        alias = "amplitude",
        value_name = "A",
        allow_hyphen_values = true
    )]
    pub amplitude: Option<f64>,
    /// Write curve.csv, folds.csv, backbone.csv, sweeps.csv, response.json and the figures (SVG
    /// and PNG) into this folder.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace an existing non-empty --out folder.
    #[arg(long, alias = "force-out")]
    pub overwrite: bool,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
}

/// `--overwrite` given, or its deprecated spelling `--force` (with a note on stderr): the one
/// flag that lets a command replace its earlier output, on every command.
pub fn overwrite_flag(overwrite: bool, force_deprecated: bool) -> bool {
    if force_deprecated {
        eprintln!("note: --force is deprecated here; use --overwrite (the same meaning)");
    }
    overwrite || force_deprecated
}

/// Older spellings of a flag that still work, as (command, old, new): each prints a note. The
/// table of flags (one name per meaning) is in cases/README.md.
const DEPRECATED_SPELLINGS: &[(&str, &str, &str)] = &[
    ("sn", "--curve", "--sn"),
    ("frequency", "--amplitude", "--initial-amplitude"),
    ("free", "--amplitude", "--initial-amplitude"),
    ("platform", "--amplitude", "--surge-amplitude"),
    ("response", "--amplitude", "--backbone-amplitude"),
    ("loads", "--amplitude", "--wave-amplitude"),
    ("response", "--from", "--omega-from"),
    ("response", "--to", "--omega-to"),
    ("rao", "--from", "--omega-from"),
    ("rao", "--to", "--omega-to"),
    ("sea", "--seed", "--phase-seed"),
    ("extremes", "--seed", "--phase-seed"),
    ("assess", "--seed", "--phase-seed"),
    ("fatigue", "--seed", "--study-seed"),
    ("paper", "--force", "--overwrite"),
    ("sea", "--force", "--overwrite"),
];

/// Notes on stderr for the deprecated spellings in `args` (the program name, the command, its
/// flags), except `--force`, whose note [`overwrite_flag`] prints.
pub fn note_deprecated_spellings(args: &[String]) {
    let Some(command) = args.get(1) else {
        return;
    };
    for (cmd, old, new) in DEPRECATED_SPELLINGS {
        if cmd != command || *old == "--force" {
            continue;
        }
        let used = args[2..]
            .iter()
            .take_while(|a| *a != "--")
            .any(|a| a == old || a.starts_with(&format!("{old}=")));
        if used {
            eprintln!("note: {old} is deprecated on `{cmd}`; use {new} (the same meaning)");
        }
    }
}
