//! The `tlp-surge` command-line tool: a thin layer over the `tlp-surge` library.
//!
//! Exit status: 0 on success, 2 for usage errors (bad flags, invalid values, refused output
//! folders), 1 for failures of a computation or of the file system.

mod args;
mod commands;
mod numeric;
mod output;

use clap::Parser;
use std::process::ExitCode;

/// An error in what the user asked for (exit status 2), as opposed to a failure (exit status 1).
#[derive(Debug)]
pub struct UsageError(pub String);

impl std::fmt::Display for UsageError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UsageError {}

fn main() -> ExitCode {
    // Output piped into a reader that stops early (`| head`): end quietly instead of panicking.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let message = info
            .payload()
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| info.payload().downcast_ref::<&str>().copied())
            .unwrap_or("");
        if message.contains("failed printing to stdout") {
            std::process::exit(0);
        }
        default_hook(info);
    }));
    args::note_deprecated_spellings(&std::env::args().collect::<Vec<_>>());
    let cli = match args::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            // clap prints help/version to stdout (exit 0) and usage errors to stderr (exit 2).
            let code = e.exit_code();
            match invalid_value_message(&e) {
                Some(message) => {
                    eprintln!("error: {message}\n\nFor more information, try '--help'.")
                }
                None => {
                    let _ = e.print();
                }
            }
            return ExitCode::from(code.clamp(0, 255) as u8);
        }
    };
    match commands::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            let code = exit_code(&err);
            eprintln!("error: {}", message(&err));
            ExitCode::from(code)
        }
    }
}

/// A value refused by a flag's parser, in the same words as every other refusal:
/// `invalid --wn = -1: must be a finite number > 0 rad/s` (clap's own wording puts the flag's
/// value name and quotes around it).
fn invalid_value_message(e: &clap::Error) -> Option<String> {
    use clap::error::{ContextKind, ContextValue, ErrorKind};
    if e.kind() != ErrorKind::ValueValidation {
        return None;
    }
    let flag = match e.get(ContextKind::InvalidArg)? {
        ContextValue::String(s) => s.split_whitespace().next()?.to_string(),
        _ => return None,
    };
    let value = match e.get(ContextKind::InvalidValue)? {
        ContextValue::String(s) => s.clone(),
        _ => return None,
    };
    let why = std::error::Error::source(e)?.to_string();
    if why.is_empty() {
        return None;
    }
    Some(format!("invalid {flag} = {value}: {why}"))
}

/// The error and its causes, joined by ": " as `{:#}` does, without a cause whose text the
/// message already holds: a library error whose `Display` includes its `source()` (a case
/// file's location wrapper, say) would otherwise print its reason twice.
fn message(err: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in err.chain() {
        let part = cause.to_string();
        if text.contains(&part) {
            continue;
        }
        if !text.is_empty() {
            text.push_str(": ");
        }
        text.push_str(&part);
    }
    text
}

/// 2 when the error chain holds a usage error or a library error caused by invalid input,
/// 1 otherwise.
fn exit_code(err: &anyhow::Error) -> u8 {
    for cause in err.chain() {
        if cause.downcast_ref::<UsageError>().is_some() {
            return 2;
        }
        if let Some(usage) = commands::classify(cause) {
            return if usage { 2 } else { 1 };
        }
    }
    1
}
