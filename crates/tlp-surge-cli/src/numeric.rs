//! The rules every command follows for numbers: how flags are parsed, how values are shown in
//! messages, and how results that floating point cannot hold are refused. New commands use these
//! helpers instead of their own.
//!
//! # Numeric flags
//!
//! Declare every numeric flag with [`number`] (floats) or [`count`] (integers) as its
//! `value_parser`, and `allow_hyphen_values = true`, so that every number a user can type is
//! accepted by the parser, `-1e-6`, `-1.5e+3`, `-inf` and `nan` included, and then refused by its
//! range with a message that names the flag, the value and the valid range:
//!
//! ```text
//! #[arg(long, default_value_t = 1.0, allow_hyphen_values = true,
//!       value_parser = number(Range::positive("rad/s")))]
//! pub wn: f64,
//! ```
//!
//! gives `error: invalid value '-inf' for '--wn <WN>': must be a finite number > 0 rad/s`.
//! (clap's `allow_negative_numbers` is not enough: it does not take `-1e-6` for a number.)
//! Comma-separated lists (`value_delimiter = ','`) use the same parser for each element.
//!
//! # Numbers in messages and tables
//!
//! [`show`] prints a value losslessly (shortest round trip), in scientific notation when fixed
//! notation would take more than a few digits or lose the value (`1e308`, `5e-324`).
//! `commands::fmt` rounds table cells the same way.
//!
//! # Results that cannot be computed
//!
//! A result that is NaN or infinite is never printed: [`finite_result`] refuses it with the
//! inputs that produced it (as a [`UsageError`], exit status 2), and [`no_null`] is the last
//! check on every JSON document before it is printed or written (serde writes NaN as `null`).

use crate::UsageError;
use serde_json::Value;

/// The valid range of a numeric flag: an interval of finite numbers, with its unit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    lo: f64,
    hi: f64,
    lo_open: bool,
    hi_open: bool,
    unit: &'static str,
}

// Some constructors and `check` serve commands added later; the toolkit is kept whole.
#[allow(dead_code)]
impl Range {
    /// Any finite number.
    pub const fn finite(unit: &'static str) -> Self {
        Self {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
            lo_open: true,
            hi_open: true,
            unit,
        }
    }
    /// A finite number > 0.
    pub const fn positive(unit: &'static str) -> Self {
        Self {
            lo: 0.0,
            lo_open: true,
            ..Self::finite(unit)
        }
    }
    /// A finite number >= 0.
    pub const fn non_negative(unit: &'static str) -> Self {
        Self {
            lo: 0.0,
            lo_open: false,
            ..Self::finite(unit)
        }
    }
    /// A number in the closed interval [lo, hi].
    pub const fn closed(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self {
            lo,
            hi,
            lo_open: false,
            hi_open: false,
            unit,
        }
    }
    /// A number in [lo, hi).
    pub const fn half_open(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self {
            lo,
            hi,
            lo_open: false,
            hi_open: true,
            unit,
        }
    }
    /// A number in (lo, hi].
    pub const fn left_open(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self {
            lo,
            hi,
            lo_open: true,
            hi_open: false,
            unit,
        }
    }

    /// Whether `v` is finite and inside the range.
    pub fn contains(&self, v: f64) -> bool {
        let above = if self.lo_open {
            v > self.lo
        } else {
            v >= self.lo
        };
        let below = if self.hi_open {
            v < self.hi
        } else {
            v <= self.hi
        };
        v.is_finite() && above && below
    }

    /// The range in words, e.g. "a finite number > 0 rad/s" or "a number in [0, 1)".
    pub fn describe(&self) -> String {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        match (self.lo.is_finite(), self.hi.is_finite()) {
            (false, false) => format!("a finite number{unit}"),
            (true, false) => format!(
                "a finite number {} {}{unit}",
                if self.lo_open { ">" } else { ">=" },
                show(self.lo)
            ),
            (false, true) => format!(
                "a finite number {} {}{unit}",
                if self.hi_open { "<" } else { "<=" },
                show(self.hi)
            ),
            (true, true) => format!(
                "a number in {}{}, {}{}{unit}",
                if self.lo_open { "(" } else { "[" },
                show(self.lo),
                show(self.hi),
                if self.hi_open { ")" } else { "]" },
            ),
        }
    }

    /// `Ok(v)` inside the range, else a usage error "invalid {flag} = {v}: must be {range}".
    ///
    /// # Errors
    /// [`UsageError`] naming `flag` (spelled as the user types it, e.g. `--wn`).
    pub fn check(&self, flag: &str, v: f64) -> Result<f64, UsageError> {
        if self.contains(v) {
            Ok(v)
        } else {
            Err(UsageError(format!(
                "invalid {flag} = {}: must be {}",
                show(v),
                self.describe()
            )))
        }
    }
}

/// A clap value parser for a float flag: accepts every float literal Rust reads (`-1e-6`,
/// `+2.5E+3`, `.5`, `inf`, `-inf`, `nan`), then refuses values outside `range`. clap adds the
/// flag and the value to the message: `invalid value 'x' for '--flag <FLAG>': <this message>`.
pub fn number(range: Range) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync {
    move |s: &str| {
        let v: f64 = s
            .trim()
            .parse()
            .map_err(|_| format!("not a number; must be {}", range.describe()))?;
        if range.contains(v) {
            Ok(v)
        } else {
            Err(format!("must be {}", range.describe()))
        }
    }
}

/// A clap value parser for an integer flag (a count) in `[lo, hi]`. Accepts integers written as
/// floats (`1e9`); refuses fractions, negative numbers and values beyond `hi`, giving the range.
pub fn count(lo: u64, hi: u64) -> impl Fn(&str) -> Result<u64, String> + Clone + Send + Sync {
    move |s: &str| {
        let range = || format!("must be an integer in [{lo}, {}]", show(hi as f64));
        let t = s.trim();
        if let Ok(n) = t.parse::<u64>() {
            return if (lo..=hi).contains(&n) {
                Ok(n)
            } else {
                Err(range())
            };
        }
        let v: f64 = t
            .parse()
            .map_err(|_| format!("not a number; {}", range()))?;
        if v.is_finite() && v.fract() == 0.0 && v >= lo as f64 && v <= hi as f64 {
            Ok(v as u64)
        } else {
            Err(range())
        }
    }
}

/// A value for messages: shortest round-trip decimal, in scientific notation when it is very
/// large or very small (`1e308`, not 309 digits; `5e-324`, not 0).
pub fn show(v: f64) -> String {
    let a = v.abs();
    if v.is_finite() && a != 0.0 && !(1e-5..1e16).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Refuses a derived result that floating point cannot hold.
///
/// `what` names the result ("the exact frequency"), `inputs` the user inputs it was computed
/// from, as (flag or key, value) pairs; the message names them all so the user knows what to
/// change.
///
/// # Errors
/// [`UsageError`] when `value` is NaN or infinite.
pub fn finite_result(what: &str, value: f64, inputs: &[(&str, f64)]) -> Result<f64, UsageError> {
    if value.is_finite() {
        return Ok(value);
    }
    Err(UsageError(format!(
        "{what} cannot be computed in floating point ({}) for {}: use smaller or less extreme values",
        show(value),
        list_inputs(inputs)
    )))
}

/// `a = 1, b = 2` for messages.
pub fn list_inputs(inputs: &[(&str, f64)]) -> String {
    inputs
        .iter()
        .map(|(k, v)| format!("{k} = {}", show(*v)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The path of the first `null` in a JSON document (e.g. `methods.rk4.samples[1].x`), if any.
/// serde writes NaN and infinity as `null`, so documents built from results must not hold one.
pub fn find_null(v: &Value) -> Option<String> {
    fn walk(v: &Value, path: &mut String) -> bool {
        match v {
            Value::Null => true,
            Value::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    let len = path.len();
                    path.push_str(&format!("[{i}]"));
                    if walk(item, path) {
                        return true;
                    }
                    path.truncate(len);
                }
                false
            }
            Value::Object(map) => {
                for (k, item) in map {
                    let len = path.len();
                    if !path.is_empty() {
                        path.push('.');
                    }
                    path.push_str(k);
                    if walk(item, path) {
                        return true;
                    }
                    path.truncate(len);
                }
                false
            }
            _ => false,
        }
    }
    let mut path = String::new();
    walk(v, &mut path).then_some(path)
}

/// Refuses a JSON document holding a `null` (a number that was NaN or infinite), naming its
/// place and the inputs.
///
/// # Errors
/// [`UsageError`] naming the path of the first `null`.
pub fn no_null(doc: &Value, inputs: &[(&str, f64)]) -> Result<(), UsageError> {
    match find_null(doc) {
        None => Ok(()),
        Some(path) => Err(UsageError(format!(
            "result `{path}` cannot be computed in floating point (NaN or infinite) for {}: use \
             smaller or less extreme values",
            if inputs.is_empty() {
                "these inputs".to_string()
            } else {
                list_inputs(inputs)
            }
        ))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_typed_float_parses_and_is_then_range_checked() {
        let p = number(Range::finite("m"));
        for (s, v) in [
            ("-1e-6", -1e-6),
            ("-1.5e-3", -1.5e-3),
            ("-1e+6", -1e6),
            ("+2.5E+3", 2500.0),
            (".5", 0.5),
            ("5.", 5.0),
            (" 7 ", 7.0),
        ] {
            assert_eq!(p(s), Ok(v), "{s}");
        }
        for s in ["-inf", "inf", "nan", "NaN", "-infinity"] {
            assert_eq!(p(s).unwrap_err(), "must be a finite number m", "{s}");
        }
        assert_eq!(
            p("abc").unwrap_err(),
            "not a number; must be a finite number m"
        );
        let pos = number(Range::positive("rad/s"));
        assert_eq!(pos("0").unwrap_err(), "must be a finite number > 0 rad/s");
        let z = number(Range::half_open(0.0, 1.0, ""));
        assert_eq!(z("1").unwrap_err(), "must be a number in [0, 1)");
        assert_eq!(z("0"), Ok(0.0));
    }

    #[test]
    fn counts_accept_integers_written_as_floats() {
        let c = count(1, 1_000_000);
        assert_eq!(c("3"), Ok(3));
        assert_eq!(c("1e3"), Ok(1000));
        assert_eq!(c("0").unwrap_err(), "must be an integer in [1, 1000000]");
        assert_eq!(c("2.5").unwrap_err(), "must be an integer in [1, 1000000]");
        assert_eq!(c("-1").unwrap_err(), "must be an integer in [1, 1000000]");
        assert!(c("x").unwrap_err().starts_with("not a number"));
    }

    #[test]
    fn values_in_messages_keep_their_magnitude() {
        assert_eq!(show(1e308), "1e308");
        assert_eq!(show(5e-324), "5e-324");
        assert_eq!(show(0.25), "0.25");
        assert_eq!(show(-1e-6), "-1e-6");
        assert_eq!(show(f64::NAN), "NaN");
    }

    #[test]
    fn nulls_are_found_with_their_path() {
        let doc = serde_json::json!({"a": {"b": [1.0, f64::NAN]}, "c": 2});
        assert_eq!(find_null(&doc).as_deref(), Some("a.b[1]"));
        assert!(find_null(&serde_json::json!({"a": [1, 2]})).is_none());
        let e = no_null(&doc, &[("--wn", 1e308)]).unwrap_err().0;
        assert!(e.contains("`a.b[1]`") && e.contains("--wn = 1e308"), "{e}");
    }
}
