//! One file per subcommand; each validates its flags into library types, runs, prints, exports.

mod frequency;
mod paper;
mod platform;
mod run;
mod table1;

use crate::args::{Cli, Command};
use anyhow::Result;

/// Runs the parsed command line.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Paper(a) => paper::run(a),
        Command::Frequency(a) => frequency::run(a),
        Command::Table1(a) => table1::run(a),
        Command::Free(a) => run::free(a),
        Command::Forced(a) => run::forced(a),
        Command::Platform(a) => platform::run(a),
    }
}

/// True when a library error is caused by what the user asked for (exit status 2).
pub fn is_usage(e: &tlp_surge::Error) -> bool {
    use tlp_surge::solve::exact::ExactError;
    use tlp_surge::solve::hpm::HpmError;
    use tlp_surge::solve::integrate::IntegrateError;
    use tlp_surge::Error as E;
    match e {
        E::Invalid(_) | E::Model(_) => true,
        E::Exact(ExactError::Invalid(_))
        | E::Exact(ExactError::Forced { .. })
        | E::Exact(ExactError::Damped { .. })
        | E::Exact(ExactError::Unbounded { .. }) => true,
        E::Hpm(HpmError::Invalid(_))
        | E::Hpm(HpmError::Forced { .. })
        | E::Hpm(HpmError::Damped { .. })
        | E::Hpm(HpmError::NotForced { .. }) => true,
        E::Integrate(IntegrateError::Invalid(_))
        | E::Integrate(IntegrateError::SymplecticNeedsUndamped { .. }) => true,
        E::Linear(_) | E::Spectral(_) => matches!(
            e,
            E::Linear(tlp_surge::solve::linear::LinearError::Invalid(_))
        ),
        _ => false,
    }
}

/// Prints a JSON document on stdout.
pub fn print_json(value: &serde_json::Value) -> Result<()> {
    println!("{}", serde_json::to_string_pretty(value)?);
    Ok(())
}

/// Formats a number for tables with `digits` significant decimals.
pub fn fmt(v: f64, digits: usize) -> String {
    if v.is_finite() {
        format!("{v:.digits$}")
    } else {
        "-".to_string()
    }
}

/// Formats a relative error in percent with a sign.
pub fn pct(rel: f64) -> String {
    if rel.is_finite() {
        format!("{:+.4}%", 100.0 * rel)
    } else {
        "-".to_string()
    }
}
