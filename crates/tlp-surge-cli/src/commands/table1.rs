//! `tlp-surge table1`: the paper's Table 1 recomputed.

use super::{fmt, pct, print_json};
use crate::args::JsonArg;
use crate::output::TextTable;
use anyhow::Result;
use serde_json::json;
use tlp_surge::report::table1;

pub fn run(a: JsonArg) -> Result<()> {
    let rows = table1()?;
    if a.json {
        return print_json(&json!({
            "wn": tlp_surge::samples::TABLE1_WN,
            "units": "rad/s",
            "rows": rows,
        }));
    }
    println!("Table 1 of Tabeshpour & Shoghi (2014), wn = 1 rad/s: alpha from eq (17) [rad/s]\n");
    let mut t = TextTable::new(&[
        "eps",
        "A [m]",
        "printed",
        "eq (17)",
        "exact",
        "eq (17) vs exact",
        "He",
        "He vs exact",
    ]);
    for r in rows {
        t.row(vec![
            r.eps.to_string(),
            r.amplitude.to_string(),
            fmt(r.printed, 4),
            fmt(r.alpha, 6),
            fmt(r.exact, 6),
            pct(r.alpha_error),
            fmt(r.he, 6),
            pct(r.he_error),
        ]);
    }
    print!("{}", t.render());
    Ok(())
}
