//! `tlp-surge loads`: regular-wave Morison loads on the fixed hull of a case.

use super::sea::load_sea_case;
use super::{fmt, print_json};
use crate::args::LoadsArgs;
use crate::output::TextTable;
use anyhow::{Context, Result};
use serde_json::json;
use tlp_surge::sea::regular_loads;

/// Runs `loads`.
pub fn run(a: LoadsArgs) -> Result<()> {
    let sc = load_sea_case(&a.case)?;
    let env = sc.environment();
    let l = regular_loads(&env.hydro, a.omega, a.amplitude, env.current_m_s)
        .map_err(tlp_surge::Error::from)
        .context("regular-wave loads")?;
    {
        let columns: Vec<_> = env
            .hydro
            .columns()
            .iter()
            .zip(&l.columns)
            .map(|(c, r)| {
                json!({
                    "diameter_m": c.diameter_m,
                    "draft_m": c.draft_m,
                    "x_m": c.x_m,
                    "ca": c.ca,
                    "cd": c.cd,
                    "inertia_n": r.inertia_n,
                    "drag_n": r.drag_n,
                    "cm_morison": r.cm_morison,
                    "cm_maccamy_fuchs": r.cm_maccamy_fuchs,
                    "diameter_over_wavelength": r.diameter_over_wavelength,
                })
            })
            .collect();
        let doc = json!({
            "case": a.case.display().to_string(),
            "omega_rad_s": l.omega,
            "amplitude_m": l.amplitude,
            "water_depth_m": env.hydro.airy().depth(),
            "current_m_s": env.current_m_s,
            "wave": {"k": l.k, "wavelength": l.wavelength, "kh": l.kh},
            "total": {
                "inertia_n": l.inertia_n,
                "drag_n": l.drag_n,
                "max_force_n": l.max_force_n,
            },
            "columns": columns,
            "warnings": l.warnings,
        });
        // The one null check, for the text output too (it prints the same numbers).
        super::checked(&doc)?;
        if a.json {
            return print_json(&doc);
        }
    }
    println!(
        "Regular wave a = {} m, omega = {} rad/s on the fixed hull of {} (depth {} m, current {} m/s)",
        a.amplitude,
        a.omega,
        a.case.display(),
        env.hydro.airy().depth(),
        env.current_m_s
    );
    println!(
        "k = {} rad/m, wavelength = {} m, kh = {}\n",
        fmt(l.k, 6),
        fmt(l.wavelength, 3),
        fmt(l.kh, 4)
    );
    let mut t = TextTable::new(&[
        "column",
        "D [m]",
        "draft [m]",
        "inertia [N]",
        "drag [N]",
        "Cm",
        "Cm MacCamy-Fuchs",
        "D/L",
    ]);
    for (i, (c, r)) in env.hydro.columns().iter().zip(&l.columns).enumerate() {
        t.row(vec![
            (i + 1).to_string(),
            fmt(c.diameter_m, 2),
            fmt(c.draft_m, 2),
            crate::output::format_sig(r.inertia_n, 5),
            crate::output::format_sig(r.drag_n, 5),
            fmt(r.cm_morison, 3),
            fmt(r.cm_maccamy_fuchs, 4),
            fmt(r.diameter_over_wavelength, 4),
        ]);
    }
    print!("{}", t.render());
    println!(
        "\ntotal: inertia amplitude {} N, largest drag {} N, largest total {} N",
        crate::output::format_sig(l.inertia_n, 5),
        crate::output::format_sig(l.drag_n, 5),
        crate::output::format_sig(l.max_force_n, 5)
    );
    for w in &l.warnings {
        eprintln!("warning: {w}");
    }
    Ok(())
}
