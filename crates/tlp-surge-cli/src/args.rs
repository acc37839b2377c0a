//! Command-line flags in their raw form; `commands` validates them into library types.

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
    /// Steady-state frequency-response curve by harmonic balance: stability, folds, jumps, peak,
    /// backbone, and time-domain sweeps.
    Response(ResponseArgs),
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
    /// Replace an existing non-empty output folder.
    #[arg(long, alias = "overwrite")]
    pub force: bool,
    /// Print results.json on stdout instead of a summary.
    #[arg(long)]
    pub json: bool,
}

/// Flags of `frequency`.
#[derive(Debug, Args)]
pub struct FrequencyArgs {
    /// Linear natural frequency wn [rad/s], > 0.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub wn: f64,
    /// Cubic coefficient eps [1/(m^2 s^2)] (negative: softening).
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    pub eps: f64,
    /// Initial amplitude A [m] (x(0) = A, x'(0) = 0).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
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
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub dt: f64,
    /// Relative tolerance of dop853.
    #[arg(long, default_value = "1e-10", allow_negative_numbers = true)]
    pub rtol: f64,
    /// Absolute tolerance of dop853 [m, m/s].
    #[arg(long, default_value = "1e-12", allow_negative_numbers = true)]
    pub atol: f64,
    /// Length of the record [s] [default: 1000, or the case file's duration_s].
    #[arg(long, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Spacing of the output samples [s], independent of the integration step [default: 0.01,
    /// or the case file's output_dt_s].
    #[arg(long, allow_negative_numbers = true)]
    pub output_dt: Option<f64>,
    /// Spectral procedure: `accurate` (Hann, interpolated, least-squares refined) or `paper`
    /// (rectangular window, largest bin, v and a peaks as omega and omega^2 times x's).
    #[arg(long, default_value = "accurate")]
    pub spectrum: String,
    /// Number of spectral peaks reported per quantity.
    #[arg(long, default_value_t = 3)]
    pub peaks: usize,
    /// Times [s] at which samples are reported, comma-separated, within [0, duration].
    #[arg(
        long,
        value_delimiter = ',',
        allow_negative_numbers = true,
        value_name = "T,..."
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
}

/// Flags of `free`.
#[derive(Debug, Args)]
pub struct FreeArgs {
    /// Linear natural frequency wn [rad/s], > 0 [default: 1, the paper's case].
    #[arg(long, allow_negative_numbers = true)]
    pub wn: Option<f64>,
    /// Cubic coefficient eps [1/(m^2 s^2)] [default: 0.5].
    #[arg(long, allow_negative_numbers = true)]
    pub eps: Option<f64>,
    /// Initial amplitude A [m] [default: 1, or the case file's amplitude_m with --case].
    #[arg(long, allow_negative_numbers = true)]
    pub amplitude: Option<f64>,
    /// Damping ratio zeta in [0, 1) [default: 0, or the case file's damping with --case].
    #[arg(long, allow_negative_numbers = true)]
    pub zeta: Option<f64>,
    /// A platform case file (TOML) instead of --wn/--eps: physical units (m, s, N).
    #[arg(long, value_name = "CASE.toml", conflicts_with_all = ["wn", "eps"])]
    pub case: Option<PathBuf>,
    /// Tendon model for --case: paper, geometric or setdown.
    #[arg(long, default_value = "paper", requires = "case")]
    pub tendon: String,
    /// Method, integration, sampling and output flags.
    #[command(flatten)]
    pub run: RunArgs,
}

/// Flags of `forced`.
#[derive(Debug, Args)]
pub struct ForcedArgs {
    /// Linear natural frequency wn [rad/s], > 0 [default: 1, the paper's case].
    #[arg(long, allow_negative_numbers = true)]
    pub wn: Option<f64>,
    /// Cubic coefficient eps [1/(m^2 s^2)] [default: 0.5].
    #[arg(long, allow_negative_numbers = true)]
    pub eps: Option<f64>,
    /// Forcing amplitude per unit mass f [m/s^2] [default: 1].
    #[arg(long, allow_negative_numbers = true)]
    pub force: Option<f64>,
    /// Forcing frequency W [rad/s], > 0 [default: 2].
    #[arg(long, allow_negative_numbers = true)]
    pub omega: Option<f64>,
    /// Initial displacement [m] [default: 0].
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub x0: f64,
    /// Initial velocity [m/s] [default: 0].
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub v0: f64,
    /// Damping ratio zeta in [0, 1) [default: 0, or the case file's damping with --case].
    #[arg(long, allow_negative_numbers = true)]
    pub zeta: Option<f64>,
    /// Lower end of the HPM root search for alpha [rad/s].
    #[arg(long, allow_negative_numbers = true)]
    pub alpha_min: Option<f64>,
    /// Upper end of the HPM root search for alpha [rad/s].
    #[arg(long, allow_negative_numbers = true)]
    pub alpha_max: Option<f64>,
    /// A platform case file (TOML) instead of --wn/--eps/--force/--omega (m, s, N).
    #[arg(long, value_name = "CASE.toml", conflicts_with_all = ["wn", "eps", "force", "omega"])]
    pub case: Option<PathBuf>,
    /// Tendon model for --case: paper, geometric or setdown.
    #[arg(long, default_value = "paper", requires = "case")]
    pub tendon: String,
    /// Method, integration, sampling and output flags.
    #[command(flatten)]
    pub run: RunArgs,
}

/// Flags of `platform`.
#[derive(Debug, Args)]
pub struct PlatformArgs {
    /// The case file (TOML; keys documented in cases/README.md).
    #[arg(value_name = "CASE.toml")]
    pub case: PathBuf,
    /// Tendon model marked as the headline (all the case supports are tabulated): paper,
    /// geometric or setdown [default: setdown when the case gives waterplane_area_m2, else paper].
    #[arg(long)]
    pub tendon: Option<String>,
    /// Surge offsets [m] for the force / tension / set-down tables, comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        allow_negative_numbers = true,
        value_name = "X,..."
    )]
    pub offsets: Vec<f64>,
    /// Amplitude [m] at which eps A^2 / wn^2 is reported [default: the case's, else 10 m].
    #[arg(long, allow_negative_numbers = true)]
    pub amplitude: Option<f64>,
    /// Print one JSON document on stdout instead of tables.
    #[arg(long)]
    pub json: bool,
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
    /// Tendon model for --case: paper, geometric or setdown (the exact forces go through AFT).
    #[arg(long, default_value = "paper", requires = "case")]
    pub tendon: String,
    /// Damping ratio zeta in [0, 1) [default: 0, or the case file's damping with --case].
    #[arg(long, allow_hyphen_values = true)]
    pub zeta: Option<f64>,
    /// Forcing amplitude: f [m/s^2] of the normalised equation [default: 1], or with --case the
    /// force F [N] [default: the case's wave force_n].
    #[arg(long, allow_hyphen_values = true)]
    pub force: Option<f64>,
    /// Start of the frequency range W0 [rad/s], > 0.
    #[arg(
        long,
        allow_hyphen_values = true,
        required_unless_present = "backbone_only"
    )]
    pub from: Option<f64>,
    /// End of the frequency range W1 [rad/s], > W0.
    #[arg(
        long,
        allow_hyphen_values = true,
        required_unless_present = "backbone_only"
    )]
    pub to: Option<f64>,
    /// Number of harmonics H (odd unless --all-harmonics), or `auto`: raise H until the
    /// amplitudes change by less than --tol from H - 2.
    #[arg(long, default_value = "auto")]
    pub harmonics: String,
    /// Tolerance of --harmonics auto [m], absolute up to a peak of 1 m, relative to the peak above.
    #[arg(long, default_value = "1e-10", allow_hyphen_values = true)]
    pub tol: f64,
    /// Use every harmonic 0..H (with the mean) instead of the odd ones only.
    #[arg(long)]
    pub all_harmonics: bool,
    /// Also run quasi-static up and down sweeps in the time domain (DOP853) and report the jumps.
    #[arg(long)]
    pub sweep: bool,
    /// Only the backbone (free, undamped frequency against amplitude) up to --amplitude.
    #[arg(long)]
    pub backbone_only: bool,
    /// Largest backbone amplitude [m] for --backbone-only [default: 1, or the case file's
    /// amplitude_m].
    #[arg(long, allow_hyphen_values = true)]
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
