//! `tlp-surge frequency`: free-vibration frequencies by every formula.

use super::{fmt, pct, print_json};
use crate::args::FrequencyArgs;
use crate::numeric::show;
use crate::output::TextTable;
use anyhow::Result;
use serde_json::json;
use tlp_surge::report::FrequencyComparison;

pub fn run(a: FrequencyArgs) -> Result<()> {
    let c = FrequencyComparison::new(a.wn, a.eps, a.amplitude)?;
    let e = c.relative_errors();
    if a.json {
        let doc = json!({
            "wn": c.wn, "eps": c.eps, "amplitude": c.amplitude,
            "nonlinearity": c.nonlinearity(),
            "units": "rad/s",
            "frequencies": {"exact": c.exact, "hpm": c.hpm, "he": c.he, "lindstedt": c.lindstedt},
            "relative_errors": {"exact": 0.0, "hpm": e.hpm, "he": e.he, "lindstedt": e.lindstedt},
        });
        crate::numeric::no_null(
            &doc,
            &[
                ("--wn", a.wn),
                ("--eps", a.eps),
                ("--initial-amplitude", a.amplitude),
            ],
        )?;
        return print_json(&doc);
    }
    println!(
        "Free vibration x'' + wn^2 x + eps x^3 = 0, x(0) = A, x'(0) = 0: wn = {} rad/s, eps = {}, A = {} m (eps A^2/wn^2 = {})\n",
        show(c.wn), show(c.eps), show(c.amplitude), fmt(c.nonlinearity(), 4)
    );
    let mut t = TextTable::new(&[
        "method",
        "frequency [rad/s]",
        "period [s]",
        "error vs exact",
    ]);
    let rows = [
        ("exact (elliptic, 2 pi / T)", c.exact, 0.0),
        ("hpm (paper eq 17)", c.hpm, e.hpm),
        ("he (sqrt(wn^2 + 3 eps A^2/4))", c.he, e.he),
        (
            "lindstedt (wn + 3 eps A^2/(8 wn))",
            c.lindstedt,
            e.lindstedt,
        ),
    ];
    for (name, w, err) in rows {
        t.row(vec![
            name.to_string(),
            fmt(w, 10),
            fmt(2.0 * std::f64::consts::PI / w, 8),
            pct(err),
        ]);
    }
    print!("{}", t.render());
    Ok(())
}
