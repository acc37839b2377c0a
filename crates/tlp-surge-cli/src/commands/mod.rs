//! One file per subcommand; each validates its flags into library types, runs, prints, exports.

pub mod assess;
pub mod checks;
pub mod contour;
pub mod extremes;
pub mod fatigue;
mod frequency;
mod loads;
pub mod modes;
mod paper;
mod platform;
pub mod rainflow;
pub mod rao;
mod response;
mod response_figures;
mod run;
mod sea;
mod sea_planar;
mod series;
mod table1;

use crate::args::{Cli, Command};
use anyhow::Result;

/// `--model surge|planar` (default surge): whether the planar model is asked for.
///
/// # Errors
/// A usage error (exit 2) naming the value for anything else.
pub(crate) fn planar_model(model: Option<&str>) -> Result<bool> {
    match model {
        None | Some("surge") => Ok(false),
        Some("planar") => Ok(true),
        Some(m) => Err(crate::UsageError(format!(
            "invalid --model = {m:?}: expected surge or planar"
        ))
        .into()),
    }
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Paper(a) => paper::run(a),
        Command::Frequency(a) => frequency::run(a),
        Command::Table1(a) => table1::run(a),
        Command::Free(a) => run::free(a),
        Command::Forced(a) => run::forced(a),
        Command::Platform(a) => platform::run(a),
        Command::Rainflow(a) => rainflow::run_rainflow(a),
        Command::Sn(a) => rainflow::run_sn(a),
        Command::Damage(a) => rainflow::run_damage(a),
        Command::Fatigue(a) => fatigue::run(a),
        Command::Loads(a) => loads::run(a),
        Command::Sea(a) => sea::run(a),
        Command::Response(a) => response::run(a),
        Command::Modes(a) => modes::run(a),
        Command::Rao(a) => rao::run(a),
        Command::Contour(a) => contour::run(a),
        Command::Extremes(a) => extremes::run(a),
        Command::Assess(a) => assess::run(a),
    }
}

/// Whether a library error in an error chain is caused by what the user asked for (Some(true):
/// exit status 2) or is a failure of the computation (Some(false): 1); None for other errors.
pub fn classify(cause: &(dyn std::error::Error + 'static)) -> Option<bool> {
    use tlp_surge::model::ModelError;
    use tlp_surge::solve::exact::ExactError;
    use tlp_surge::solve::hpm::HpmError;
    use tlp_surge::solve::integrate::IntegrateError;
    use tlp_surge::solve::linear::LinearError;
    use tlp_surge::spectral::SpectralError;
    use tlp_surge::Error as E;
    if let Some(d) = cause.downcast_ref::<tlp_surge::report::document::DocError>() {
        return Some(d.is_usage());
    }
    let integrate = |e: &IntegrateError| {
        matches!(
            e,
            IntegrateError::Invalid(_) | IntegrateError::SymplecticNeedsUndamped
        )
    };
    let hpm = |e: &HpmError| {
        !matches!(
            e,
            HpmError::NoContinuation { .. }
                | HpmError::ResonantTerm { .. }
                | HpmError::OutsideSearch { .. }
        )
    };
    let model = |e: &ModelError| !matches!(e, ModelError::SetDownNoConvergence { .. });
    if let Some(e) = cause.downcast_ref::<E>() {
        return Some(e.is_usage());
    }
    if cause
        .downcast_ref::<tlp_surge::InvalidParameter>()
        .is_some()
    {
        return Some(true);
    }
    if let Some(e) = cause.downcast_ref::<IntegrateError>() {
        return Some(integrate(e));
    }
    if let Some(e) = cause.downcast_ref::<HpmError>() {
        return Some(hpm(e));
    }
    if let Some(e) = cause.downcast_ref::<tlp_surge::sea::SeaError>() {
        return Some(e.is_usage());
    }
    if let Some(e) = cause.downcast_ref::<tlp_surge::response::ResponseError>() {
        return Some(e.is_usage());
    }
    if let Some(e) = cause.downcast_ref::<tlp_surge::extremes::ExtremesError>() {
        return Some(e.is_usage());
    }
    if let Some(e) = cause.downcast_ref::<ModelError>() {
        return Some(model(e));
    }
    if let Some(e) = cause.downcast_ref::<tlp_surge::case::CaseError>() {
        return Some(e.is_usage());
    }
    if cause.downcast_ref::<ExactError>().is_some() || cause.downcast_ref::<LinearError>().is_some()
    {
        return Some(true);
    }
    if let Some(e) = cause.downcast_ref::<tlp_surge::fatigue::FatigueError>() {
        return Some(e.is_usage());
    }
    if cause
        .downcast_ref::<tlp_surge::fatigue::rainflow::RainflowError>()
        .is_some()
    {
        return Some(true);
    }
    if cause
        .downcast_ref::<tlp_surge::files::FileError>()
        .is_some()
    {
        return Some(true);
    }
    if let Some(e) = cause.downcast_ref::<SpectralError>() {
        return Some(matches!(
            e,
            SpectralError::Invalid(_) | SpectralError::UnknownName { .. }
        ));
    }
    None
}

/// Prints a JSON document on stdout, after [`checked`].
///
/// # Errors
/// As [`checked`].
pub fn print_json(value: &serde_json::Value) -> Result<()> {
    println!("{}", json_text(value)?);
    Ok(())
}

/// The one check on every command's results before anything is printed or written, as JSON
/// or as text: a result that is NaN or infinite (serde writes it as `null`) is refused, naming
/// its place in the document (exit status 2). Text output is printed from the same numbers
/// after the command has checked the document.
///
/// # Errors
/// [`crate::UsageError`] naming the first `null`.
pub fn checked(value: &serde_json::Value) -> Result<()> {
    crate::numeric::no_null(value, &[])?;
    Ok(())
}

/// A JSON document as pretty text for a file, after [`checked`].
///
/// # Errors
/// As [`checked`].
pub fn json_text(value: &serde_json::Value) -> Result<String> {
    checked(value)?;
    Ok(serde_json::to_string_pretty(value)?)
}

/// Formats a number for tables with `digits` decimals, in scientific notation (`digits`
/// significant decimals) when fixed notation would lose it (|v| < 10^-digits) or take more than
/// a dozen digits (|v| >= 1e9).
pub fn fmt(v: f64, digits: usize) -> String {
    let a = v.abs();
    if !v.is_finite() {
        "-".to_string()
    } else if a != 0.0 && (a >= 1e9 || a < 0.5 * 10f64.powi(-(digits as i32))) {
        format!("{v:.digits$e}")
    } else {
        format!("{v:.digits$}")
    }
}

/// A suggested upper limit for messages: `v` rounded down to two significant digits, so that
/// the printed value itself passes the check it suggests.
pub fn fmt_down(v: f64) -> String {
    if !(v.is_finite() && v > 0.0) {
        return crate::numeric::show(v);
    }
    let e = v.log10().floor() as i32 - 1;
    let scale = 10f64.powi(e);
    let r = (v / scale).floor() * scale;
    crate::numeric::show(
        format!("{r:.prec$}", prec = (-e).max(0) as usize)
            .parse()
            .unwrap_or(r),
    )
}

/// Formats a relative error in percent with a sign.
pub fn pct(rel: f64) -> String {
    if rel.is_finite() {
        format!("{:+.4}%", 100.0 * rel)
    } else {
        "-".to_string()
    }
}
