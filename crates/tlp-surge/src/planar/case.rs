//! Reading the planar keys of a case file: `[body]` (or `[[body.parts]]`), `[[tendon]]`,
//! `[[hydro.members]]`, `[hydro] additional_linear_damping`, `radiation_damping`,
//! `mean_drift` (`"maccamy-fuchs"`, the default without a `[drift]` table, or `"none"`),
//! `potential_flow` and `ulen_m` ([`super::potential`]), `[wind] hub_height_m` /
//! `aero_damping_n_s_m`.
//!
//! [`split`] takes the parsed TOML table, removes the planar keys, validates them into a
//! [`Planar`] model and writes the surge model's equivalent keys in their place, so that the
//! surge commands (`platform`, `free`, `forced`, `response`, `sea`) run on a planar case:
//!
//! - `tendons` = the number of lines; `pretension_n` and `tendon_length_m` = their
//!   count-weighted mean tension and stretched length at the equilibrium without wind, current
//!   or drift; `ea_n` = the mean EA l / L0 (the surge model measures strain on the stretched
//!   length, T = T0 + EA' (l − l0) / l0, which equals EA/L0 (l − L0) for EA' = EA l0 / L0);
//! - `hull_mass_kg` = the body's mass; `added_mass_kg` = the strips' surge added mass A11;
//!   `waterplane_area_m2` = the members' waterplane area;
//! - `[[hydro.columns]]` = the vertical surface-piercing members (diameter, draft, Ca, Cd, x);
//!   other members (pontoons, braces) have no surge-model equivalent and are left out of it.
//!
//! Mixing the planar keys with the surge form's (`tendons`, `pretension_n`, `tendon_length_m`,
//! `ea_n`, `tendon_area_m2`, `youngs_modulus_pa`, `hull_mass_kg`, `added_mass_kg`,
//! `waterplane_area_m2`, `[[hydro.columns]]`) is an error naming both keys.

use super::body::{Body, BodySpec};
use super::members::{Member, MemberSpec, Wind, WindExtra};
use super::tendon::{Tendon, TendonSpec};
use super::{Planar, PlanarError};
use crate::sea::{Airy, DriftSpec, DriftTable};
use serde::de::DeserializeOwned;
use std::path::Path;
use toml::{Table, Value};

/// The planar model read from a case (what [`crate::case::Case::planar`] returns).
pub type PlanarCase = Planar;

const SURGE_KEYS: [&str; 9] = [
    "tendons",
    "pretension_n",
    "tendon_length_m",
    "ea_n",
    "tendon_area_m2",
    "youngs_modulus_pa",
    "hull_mass_kg",
    "added_mass_kg",
    "waterplane_area_m2",
];

/// Whether the table uses any planar key.
pub fn is_planar(table: &Table) -> bool {
    table.contains_key("body")
        || table.contains_key("tendon")
        || table
            .get("hydro")
            .and_then(Value::as_table)
            .is_some_and(|h| h.contains_key("members"))
}

fn take<T: DeserializeOwned>(value: Value, what: &str) -> Result<T, PlanarError> {
    value.try_into().map_err(|e: toml::de::Error| {
        PlanarError::Table(format!("{what}: {}", e.message().trim_end()))
    })
}

fn number(table: &Table, key: &str) -> Result<Option<f64>, PlanarError> {
    match table.get(key) {
        None => Ok(None),
        Some(Value::Float(f)) => Ok(Some(*f)),
        Some(Value::Integer(i)) => Ok(Some(*i as f64)),
        Some(_) => Err(PlanarError::Table(format!("`{key}` must be a number"))),
    }
}

/// Removes the planar keys from `table`, validates them into a model and writes the surge
/// model's equivalent keys (module doc).
///
/// # Errors
/// [`PlanarError`] naming the key: mixed forms, missing `[body]`/`[[tendon]]`/
/// `[[hydro.members]]`/`[hydro] water_depth_m`, invalid values, no equilibrium at rest,
/// unreadable or malformed potential-flow files. A relative `[hydro] potential_flow` root is
/// taken relative to `base` (the case file's folder; the current folder when None).
pub fn split(table: &mut Table, base: Option<&Path>) -> Result<Planar, PlanarError> {
    for key in SURGE_KEYS {
        if table.contains_key(key) {
            return Err(PlanarError::Conflict(format!(
                "both `{key}` and the planar keys ([body], [[tendon]], [[hydro.members]]) given: \
                 a planar case derives `{key}` from [body], [[tendon]] and [[hydro.members]]; \
                 remove it"
            )));
        }
    }
    let body_value = table
        .remove("body")
        .ok_or_else(|| PlanarError::Missing("`[body]`: a planar case needs [body] (mass_kg, cg_z_m, iyy_cg_kg_m2) or [[body.parts]]".into()))?;
    let body: BodySpec = take(body_value, "[body]")?;
    let body = Body::new(&body)?;
    let tendon_value = table.remove("tendon").ok_or_else(|| {
        PlanarError::Missing(
            "`[[tendon]]`: a planar case needs at least one [[tendon]] entry".into(),
        )
    })?;
    let tendon_specs: Vec<TendonSpec> = take(tendon_value, "[[tendon]]")?;
    let hydro = table
        .get_mut("hydro")
        .and_then(Value::as_table_mut)
        .ok_or_else(|| {
            PlanarError::Missing(
                "`[hydro]`: a planar case needs [hydro] with water_depth_m and [[hydro.members]]"
                    .into(),
            )
        })?;
    if hydro.contains_key("columns") {
        return Err(PlanarError::Conflict(
            "both `[[hydro.columns]]` and the planar keys given: a planar case describes its \
             hull by [[hydro.members]]; remove [[hydro.columns]]"
                .into(),
        ));
    }
    let member_value = hydro.remove("members").ok_or_else(|| {
        PlanarError::Missing("`[[hydro.members]]`: the hull members of a planar case".into())
    })?;
    let member_specs: Vec<MemberSpec> = take(member_value, "[[hydro.members]]")?;
    let depth = number(hydro, "water_depth_m")?
        .ok_or_else(|| PlanarError::Missing("`[hydro] water_depth_m`".into()))?;
    let additional_damping = match hydro.remove("additional_linear_damping") {
        Some(v) => Some(additional_damping(v)?),
        None => None,
    };
    let radiation = match hydro.remove("radiation_damping") {
        None => false,
        Some(Value::String(s)) if s == "none" => false,
        Some(Value::String(s)) if s == "haskind" => true,
        Some(v) => {
            return Err(PlanarError::Table(format!(
                "invalid [hydro] radiation_damping = {v}: expected \"none\" or \"haskind\""
            )))
        }
    };
    let far_field_drift = match hydro.remove("mean_drift") {
        None => None,
        Some(Value::String(s)) if s == "none" => Some(false),
        Some(Value::String(s)) if s == "maccamy-fuchs" => Some(true),
        Some(v) => {
            return Err(PlanarError::Table(format!(
                "invalid [hydro] mean_drift = {v}: expected \"maccamy-fuchs\" (the far-field \
                 estimate for the columns, the default without a [drift] table) or \"none\""
            )))
        }
    };
    let potential_root = match hydro.remove("potential_flow") {
        None => None,
        Some(Value::String(s)) if !s.is_empty() => Some(s),
        Some(v) => {
            return Err(PlanarError::Table(format!(
                "invalid [hydro] potential_flow = {v}: expected the root of the WAMIT-format \
                 files as a string (\"path/root\" for root.1, root.3, root.hst)"
            )))
        }
    };
    let ulen = number(hydro, "ulen_m")?;
    hydro.remove("ulen_m");
    if ulen.is_some() && potential_root.is_none() {
        return Err(PlanarError::Conflict(
            "[hydro] ulen_m given without [hydro] potential_flow (ULEN is the potential-flow \
             files' length scale)"
                .into(),
        ));
    }
    if potential_root.is_some() && radiation {
        return Err(PlanarError::Conflict(
            "both [hydro] potential_flow and radiation_damping = \"haskind\" given: the \
             potential-flow files carry the radiation damping; remove radiation_damping"
                .into(),
        ));
    }
    let rho =
        number(table, "water_density_kg_m3")?.unwrap_or(crate::model::DEFAULT_WATER_DENSITY_KG_M3);
    let g = number(table, "gravity_m_s2")?.unwrap_or(crate::model::DEFAULT_GRAVITY_M_S2);
    for (k, v) in [
        ("water_density_kg_m3", rho),
        ("gravity_m_s2", g),
        ("[hydro] water_depth_m", depth),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(PlanarError::invalid(k, v, "a finite number > 0"));
        }
    }
    let airy = Airy::new(depth, g).map_err(|e| PlanarError::Table(e.to_string()))?;
    let members = member_specs
        .iter()
        .enumerate()
        .map(|(i, s)| Member::new(i, s, depth))
        .collect::<Result<Vec<_>, _>>()?;
    let tendons = tendon_specs
        .iter()
        .enumerate()
        .map(|(i, s)| Tendon::new(i, s))
        .collect::<Result<Vec<_>, _>>()?;
    for t in &tendons {
        if t.anchor_m[2] < -depth - 1e-9 {
            return Err(PlanarError::invalid(
                &format!("[[tendon]] {} anchor_m[2]", t.name),
                t.anchor_m[2],
                "at or above the sea bed, z >= -water_depth_m",
            ));
        }
    }
    let mut extra = WindExtra::default();
    let mut thrust = 0.0;
    if let Some(w) = table.get_mut("wind").and_then(Value::as_table_mut) {
        extra.hub_height_m = number(w, "hub_height_m")?;
        extra.aero_damping_n_s_m = number(w, "aero_damping_n_s_m")?;
        w.remove("hub_height_m");
        w.remove("aero_damping_n_s_m");
        thrust = number(w, "thrust_n")?.unwrap_or(0.0);
    }
    let wind = Wind::new(thrust, extra)?;
    let current = table
        .get("current")
        .and_then(Value::as_table)
        .map(|c| number(c, "speed_m_s"))
        .transpose()?
        .flatten()
        .unwrap_or(0.0);
    if !current.is_finite() {
        return Err(PlanarError::invalid(
            "[current] speed_m_s",
            current,
            "a finite number (m/s)",
        ));
    }
    let drift = match table.get("drift") {
        Some(v) => {
            let spec: DriftSpec = take(v.clone(), "[drift]")?;
            Some(DriftTable::new(&spec).map_err(|e| PlanarError::Table(e.to_string()))?)
        }
        None => None,
    };
    if drift.is_some() && far_field_drift.is_some() {
        return Err(PlanarError::Conflict(
            "both `[drift]` and `[hydro] mean_drift` given: the [drift] table decides the drift; \
             remove mean_drift"
                .into(),
        ));
    }
    let mut planar = Planar::new(body, tendons, members, rho, g, airy, current, wind, drift)?;
    if far_field_drift != Some(false) {
        planar = planar.with_far_field_drift()?;
    }
    if let Some(b) = additional_damping {
        planar = planar.with_linear_damping(b);
    }
    if radiation {
        planar = planar.with_radiation_damping()?;
    }
    match potential_root {
        Some(root) => {
            let path = Path::new(&root);
            let path = match base {
                Some(b) if path.is_relative() => b.join(path),
                _ => path.to_path_buf(),
            };
            let pf =
                super::potential::PotentialFlow::from_wamit(&path, ulen.unwrap_or(1.0), rho, g)?;
            planar = planar.with_potential_flow(pf)?;
        }
        None => {
            if let Some(m) = planar.members().iter().find(|m| m.potential_flow) {
                return Err(PlanarError::Conflict(format!(
                    "[[hydro.members]] {} has potential_flow = true but [hydro] has no \
                     potential_flow = \"path/root\" naming the files",
                    m.name
                )));
            }
        }
    }
    write_surge_keys(&planar, table)?;
    Ok(planar)
}

/// `[hydro] additional_linear_damping`: a 3×3 matrix (rows and columns surge, heave, pitch;
/// N s/m, N s/rad, N m s/m, N m s/rad as HydroDyn's `AddBLin`), each entry finite, the diagonal
/// ≥ 0 and the matrix symmetric (a damping that cannot feed energy in: B_ij = B_ji and
/// B_ii B_jj ≥ B_ij²).
fn additional_damping(v: Value) -> Result<[[f64; 3]; 3], PlanarError> {
    const KEY: &str = "[hydro] additional_linear_damping";
    let b: [[f64; 3]; 3] = take(v, KEY)?;
    for i in 0..3 {
        for j in 0..3 {
            let x = b[i][j];
            if !x.is_finite() || (i == j && x < 0.0) {
                return Err(PlanarError::invalid(
                    &format!("{KEY}[{i}][{j}]"),
                    x,
                    if i == j {
                        "a finite number >= 0 (a diagonal damping)"
                    } else {
                        "a finite number"
                    },
                ));
            }
        }
    }
    for i in 0..3 {
        for j in (i + 1)..3 {
            let (x, y) = (b[i][j], b[j][i]);
            if (x - y).abs() > 1e-12 * x.abs().max(y.abs()) {
                return Err(PlanarError::invalid(
                    &format!("{KEY}[{i}][{j}]"),
                    x,
                    &format!("equal to [{j}][{i}] = {y} (a symmetric matrix)"),
                ));
            }
            if x * x > b[i][i] * b[j][j] {
                return Err(PlanarError::invalid(
                    &format!("{KEY}[{i}][{j}]"),
                    x,
                    &format!(
                        "at most sqrt([{i}][{i}] [{j}][{j}]) = {} in magnitude (a damping that \
                         takes energy out)",
                        (b[i][i] * b[j][j]).sqrt()
                    ),
                ));
            }
        }
    }
    Ok(b)
}

#[allow(clippy::float_cmp)] // exact equality of the given coordinates defines "vertical"
fn write_surge_keys(p: &Planar, table: &mut Table) -> Result<(), PlanarError> {
    let eq = p.equilibrium_under([0.0; 3], false)?;
    let q = eq.q();
    let n = f64::from(p.line_count());
    let (mut t0, mut l, mut ea) = (0.0, 0.0, 0.0);
    for t in p.tendons() {
        let f = t.at(q);
        let c = f64::from(t.count);
        t0 += c * f.tension_n;
        l += c * f.length_m;
        ea += c * t.ea_n * f.length_m / t.unstretched_length_m;
    }
    if !(t0 > 0.0) {
        return Err(PlanarError::NoEquilibrium(
            "every tendon is slack at rest: the surge model needs a pretension".into(),
        ));
    }
    let w = p.waterplane();
    table.insert("tendons".into(), Value::Integer(i64::from(p.line_count())));
    table.insert("pretension_n".into(), Value::Float(t0 / n));
    table.insert("tendon_length_m".into(), Value::Float(l / n));
    table.insert("ea_n".into(), Value::Float(ea / n));
    table.insert("hull_mass_kg".into(), Value::Float(p.body().mass_kg));
    // the surge model has no memory: with potential flow it gets the low-frequency surge
    // added mass (the slow surge mode's), A11 at the files' lowest frequency or A(0)
    let a11 = match p.potential() {
        Some(pf) => {
            let strips = super::members::added_mass(p.strips(), p.rho())[0][0];
            strips + pf.added_mass(0.0)[0][0]
        }
        None => p.added_mass()[0][0],
    };
    table.insert("added_mass_kg".into(), Value::Float(a11));
    if w.area_m2 > 0.0 {
        table.insert("waterplane_area_m2".into(), Value::Float(w.area_m2));
    }
    let mut columns = Vec::new();
    for m in p.members() {
        let vertical = m.from_m[0] == m.to_m[0] && m.from_m[1] == m.to_m[1];
        let (lo, hi) = (m.from_m[2].min(m.to_m[2]), m.from_m[2].max(m.to_m[2]));
        if vertical && lo < 0.0 && hi >= 0.0 {
            let mut c = Table::new();
            c.insert("diameter_m".into(), Value::Float(m.diameter_m));
            c.insert("draft_m".into(), Value::Float(-lo));
            c.insert("ca".into(), Value::Float(m.ca));
            c.insert("cd".into(), Value::Float(m.cd));
            c.insert("x_m".into(), Value::Float(m.from_m[0]));
            columns.push(Value::Table(c));
        }
    }
    if let Some(h) = table.get_mut("hydro").and_then(Value::as_table_mut) {
        h.insert("columns".into(), Value::Array(columns));
    }
    Ok(())
}
