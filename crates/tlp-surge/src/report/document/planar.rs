//! The planar (surge-heave-pitch) documents: `modes`, `rao` and the planar keys of
//! `sea --model planar`.

use super::DocError;
use crate::case::Case;
use crate::planar::modes::{iterated_modes, modes};
use crate::planar::rao::{diagonal_damping, Damping, Linear};
use crate::planar::sea::{PlanarSimulator, WaveSet};
use crate::planar::{linalg, Equilibrium, Planar, PlanarError};
use crate::sea::{
    Complex64, Components, Gamma, Renormalise, SeaState, Spectrum, SpectrumKind, SpectrumSpec,
    Stats, Transient,
};
use serde_json::{json, Value};

/// A planar case and the name its messages give it (the file, or `<input>`).
#[derive(Debug, Clone, Copy)]
pub struct PlanarRun<'a> {
    case: &'a Case,
    origin: &'a str,
}

impl<'a> PlanarRun<'a> {
    /// The case, when it has the planar keys ([body], [[tendon]], [[hydro.members]]); a
    /// usage error naming `origin` otherwise.
    pub fn new(case: &'a Case, origin: &'a str) -> Result<Self, DocError> {
        if case.planar().is_none() {
            return Err(DocError::Usage(format!(
                "{origin}: not a planar case: give [body], [[tendon]] and [[hydro.members]] (see \
                 cases/mit-nrel-5mw-tlp-planar.toml)"
            )));
        }
        Ok(Self { case, origin })
    }

    /// The planar model.
    pub fn model(&self) -> &'a Planar {
        self.case.planar().expect("checked in new")
    }

    /// The name in messages.
    pub fn origin(&self) -> &'a str {
        self.origin
    }

    fn failure(&self, e: PlanarError) -> DocError {
        DocError::Failure(format!("{}: {e}", self.origin))
    }

    /// The sea-state spectrum of Hs, Tp (the case's spectrum kind and gamma when it has a
    /// [sea]).
    pub fn spectrum(&self, hs: f64, tp: f64) -> Result<Spectrum, DocError> {
        let (kind, gamma) = match self.case.sea_case() {
            Ok(sc) => (sc.settings().kind, sc.settings().gamma),
            Err(_) => (SpectrumKind::Jonswap, Gamma::Dnv),
        };
        Spectrum::new(SpectrumSpec {
            kind,
            hs_m: hs,
            tp_s: tp,
            gamma,
            renormalise: Renormalise::No,
        })
        .map_err(|e| DocError::Usage(format!("{}: {e}", self.origin)))
    }

    /// The case's [sea] Hs and Tp, when both are given.
    pub fn case_sea(&self) -> Option<(f64, f64)> {
        let s = self.case.sea_sections().sea.as_ref()?;
        Some((s.hs_m?, s.tp_s?))
    }

    /// Mean drift [N] in the sea state `sea` ([`Planar::mean_drift_n`]; 0 without a sea state
    /// or drift coefficients).
    pub fn mean_drift(&self, sea: Option<(f64, f64)>) -> Result<f64, DocError> {
        let (Some(_), Some((hs, tp))) = (self.model().drift(), sea) else {
            return Ok(0.0);
        };
        Ok(self.model().mean_drift_n(&self.spectrum(hs, tp)?))
    }

    /// Equilibrium and linearisation under the case's mean loads.
    pub fn linearise(&self, drift_n: f64) -> Result<Linear, DocError> {
        let p = self.model();
        let eq = p.equilibrium(drift_n).map_err(|e| self.failure(e))?;
        Ok(p.linearise(eq))
    }
}

fn matrix(m: &[[f64; 3]; 3]) -> Value {
    json!(m.iter().map(|r| r.to_vec()).collect::<Vec<_>>())
}

/// The model's simplifications ([`Planar::warnings`]) followed by `extra`.
pub fn warnings(p: &Planar, extra: &[String]) -> Value {
    let mut w = p.warnings();
    w.extend(extra.iter().cloned());
    json!(w)
}

/// The `modes --json` document: equilibrium, mass, added mass, stiffness, natural modes,
/// tendons, mean loads, hydrostatics and body of a planar case.
pub fn modes_document(run: &PlanarRun<'_>) -> Result<Value, DocError> {
    let p = run.model();
    let drift = run.mean_drift(run.case_sea())?;
    let lin = run.linearise(drift)?;
    let total = linalg::add(&lin.mass, &lin.added_mass);
    let iterated = match p.potential() {
        Some(_) => Some(
            iterated_modes(
                &lin.mass,
                &lin.added_mass,
                &lin.stiffness,
                p.lever_m(),
                &|w| p.added_mass_at(w),
            )
            .map_err(|e| run.failure(e))?,
        ),
        None => None,
    };
    let md = match &iterated {
        Some(it) => it.iter().map(|m| m.mode.clone()).collect(),
        None => modes(&total, &lin.stiffness, p.lever_m()).map_err(|e| run.failure(e))?,
    };
    let eq = lin.equilibrium;
    let tendons: Vec<Value> = p
        .tendons()
        .iter()
        .zip(&lin.pretension_n)
        .map(|(t, t0)| {
            json!({
                "name": t.name,
                "x_m": t.fairlead_m[0],
                "y_m": t.fairlead_m[1],
                "count": t.count,
                "pretension_n": t0,
                "axial_stiffness_n_per_m": t.axial_stiffness_n_per_m(),
                "steel_area_m2": t.steel_area_m2,
                "stress_mpa": t0 / t.steel_area_m2 / 1e6,
                "slack": *t0 == 0.0,
            })
        })
        .collect();
    let w = p.waterplane();
    let mut doc = json!({
        "case": run.origin(),
        "dofs": ["surge", "heave", "pitch"],
        "units": {"surge": "m", "heave": "m", "pitch": "rad", "mass": "kg, kg m, kg m^2",
                  "stiffness": "N/m, N/rad, N m/rad"},
        "mass": matrix(&lin.mass),
        "added_mass": matrix(&lin.added_mass),
        "stiffness": matrix(&lin.stiffness),
        "modes": md.iter().map(|m| json!({
            "name": m.name, "period_s": m.period_s, "omega_rad_s": m.omega_rad_s,
            "shape": m.shape.to_vec(),
        })).collect::<Vec<_>>(),
        "tendons": tendons,
        "equilibrium": {"surge_m": eq.surge_m, "heave_m": eq.heave_m, "pitch_rad": eq.pitch_rad},
        "mean_loads": {
            "wind_thrust_n": p.wind().thrust_n, "hub_height_m": p.wind().hub_height_m,
            "current_m_s": p.current_m_s(), "mean_drift_n": drift,
            "mean_drift_source": p.drift_source().name(),
        },
        "hydrostatics": {
            "waterplane_area_m2": w.area_m2, "waterplane_second_moment_m4": w.second_moment_m4,
            "displaced_volume_m3": w.volume_m3, "centre_of_buoyancy_z_m": w.cb_z_m,
        },
        "body": {"mass_kg": p.body().mass_kg, "cg_x_m": p.body().cg_x_m,
                 "cg_z_m": p.body().cg_z_m, "iyy_cg_kg_m2": p.body().iyy_cg_kg_m2},
        "linear_damping": matrix(p.linear_damping()),
        "warnings": warnings(p, &[]),
    });
    if let (Some(pf), Some(it)) = (p.potential(), &iterated) {
        doc["hydro"] = json!("potential-flow");
        for (m, i) in doc["modes"]
            .as_array_mut()
            .expect("array")
            .iter_mut()
            .zip(it)
        {
            m["added_mass"] = matrix(&i.added_mass);
            m["radiation_damping"] = matrix(&p.radiation_damping_at(i.mode.omega_rad_s));
            m["iterations"] = json!(i.iterations);
            m["converged"] = json!(i.converged);
        }
        doc["potential_flow"] = potential_json(p, pf);
    }
    if !p.radiation().is_empty() {
        doc["radiation_damping"] = json!({
            "method": "Haskind relation on the potential-flow excitation, as modal damping at \
                       the natural frequencies (planar::radiation)",
            "modes": p.radiation().iter().map(|m| json!({
                "name": m.name, "omega_rad_s": m.omega_rad_s, "damping_ratio": m.damping_ratio,
            })).collect::<Vec<_>>(),
        });
    }
    Ok(doc)
}

fn potential_json(p: &Planar, pf: &crate::planar::potential::PotentialFlow) -> Value {
    let (lo, hi) = pf.omega_range();
    let (xl, xh) = pf.excitation_range();
    let r = pf.radiation();
    let mut doc = json!({
        "root": pf.root().display().to_string(),
        "ulen_m": pf.ulen_m(),
        "members": p.members().iter().filter(|m| m.potential_flow).map(|m| m.name.clone())
            .collect::<Vec<_>>(),
        "omega_rad_s": [lo, hi],
        "frequencies": r.omega.len(),
        "excitation_omega_rad_s": [xl, xh],
        "excitation_headings_deg": [pf.excitation().headings_deg.0, pf.excitation().headings_deg.1],
        "added_mass_infinite": matrix(pf.added_mass_infinite()),
        "hydrostatic_stiffness_file": matrix(pf.hydrostatic()),
        "description": "A(omega), B(omega), X(omega) of the members with potential_flow = true \
                        from the WAMIT-format files (their drag stays strip theory); natural \
                        periods iterated on A(omega_n); the .hst restoring is reported, not used",
    });
    if let Some(a0) = &r.added_mass_zero {
        doc["added_mass_zero"] = matrix(a0);
    }
    doc
}

/// The frequencies and sea state of an RAO computation (the flags of `rao`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RaoRequest {
    /// Frequencies [rad/s] instead of a grid (`--omega`; not with `from`, `to`, `points`).
    pub omega: Option<Vec<f64>>,
    /// Lowest grid frequency [rad/s] (`--omega-from`, default 0.05).
    pub from: Option<f64>,
    /// Highest grid frequency [rad/s] (`--omega-to`, default 4).
    pub to: Option<f64>,
    /// Grid frequencies, from 2 to 100000 (`--points`, default 200).
    pub points: Option<u64>,
    /// Hs [m] of the drag linearisation and the statistics (`--hs`, default the case's).
    pub hs: Option<f64>,
    /// Tp [s] (`--tp`, default the case's).
    pub tp: Option<f64>,
    /// Linear damping ratio in [0, 1) instead of the drag (`--linear-damping`).
    pub linear_damping: Option<f64>,
}

fn check(flag: &str, v: Option<f64>, ok: fn(f64) -> bool, range: &str) -> Result<(), DocError> {
    match v {
        Some(x) if !ok(x) => Err(DocError::Usage(format!(
            "invalid {flag} = {}: must be {range}",
            crate::validate::display_value(x)
        ))),
        _ => Ok(()),
    }
}

fn positive(x: f64) -> bool {
    x.is_finite() && x > 0.0
}

/// A wave frequency of linear gravity-wave theory, as `loads`: [1e-3, 20] rad/s.
fn wave_omega(x: f64) -> bool {
    use crate::sea::morison::{MAX_WAVE_OMEGA_RAD_S, MIN_WAVE_OMEGA_RAD_S};
    (MIN_WAVE_OMEGA_RAD_S..=MAX_WAVE_OMEGA_RAD_S).contains(&x)
}

const WAVE_OMEGA: &str = "a wave frequency in [0.001, 20] rad/s";

impl RaoRequest {
    /// The checks the CLI's parser makes on each flag and between them (the CLI's parser
    /// refuses these first, with its own wording).
    pub fn validate(&self) -> Result<(), DocError> {
        let grid = self.from.is_some() || self.to.is_some() || self.points.is_some();
        if self.omega.is_some() && grid {
            return Err(DocError::Usage(
                "--omega cannot be given with --omega-from, --omega-to or --points".into(),
            ));
        }
        if self.linear_damping.is_some() && (self.hs.is_some() || self.tp.is_some()) {
            return Err(DocError::Usage(
                "--linear-damping cannot be given with --hs or --tp".into(),
            ));
        }
        if let Some(list) = &self.omega {
            if list.is_empty() {
                return Err(DocError::Usage(
                    "invalid --omega: give at least one frequency".into(),
                ));
            }
            if let Some(w) = list.iter().find(|w| !wave_omega(**w)) {
                return Err(DocError::Usage(format!(
                    "invalid --omega = {}: must be {WAVE_OMEGA}",
                    crate::validate::display_value(*w)
                )));
            }
        }
        check("--omega-from", self.from, wave_omega, WAVE_OMEGA)?;
        check("--omega-to", self.to, wave_omega, WAVE_OMEGA)?;
        if let Some(n) = self.points {
            if !(2..=100_000).contains(&n) {
                return Err(DocError::Usage(format!(
                    "invalid --points = {n}: must be an integer from 2 to 100000"
                )));
            }
        }
        check("--hs", self.hs, positive, "a finite number > 0 m")?;
        check("--tp", self.tp, positive, "a finite number > 0 s")?;
        check(
            "--linear-damping",
            self.linear_damping,
            |z| z.is_finite() && z >= 0.0,
            "a finite number >= 0",
        )?;
        Ok(())
    }
}

fn amp_phase(v: &[Complex64]) -> Value {
    json!({
        "amplitude": v.iter().map(|c| c.norm()).collect::<Vec<_>>(),
        "phase_rad": v.iter().map(|c| c.arg()).collect::<Vec<_>>(),
    })
}

/// The `rao --json` document: linear RAOs of surge, heave, pitch and tendon tension of a
/// planar case, with the drag linearised for a sea state (or a stated linear damping), and the
/// response standard deviations and spectra in that sea state.
pub fn rao_document(run: &PlanarRun<'_>, a: &RaoRequest) -> Result<Value, DocError> {
    a.validate()?;
    let p: &Planar = run.model();
    let omega: Vec<f64> = match &a.omega {
        Some(list) => list.clone(),
        None => {
            let from = a.from.unwrap_or(0.05);
            let to = a.to.unwrap_or(4.0);
            if to <= from {
                return Err(DocError::Usage(format!(
                    "invalid --omega-to = {to}: must be above --omega-from = {from} rad/s"
                )));
            }
            let n = a.points.unwrap_or(200) as usize;
            (0..n)
                .map(|i| from + (to - from) * i as f64 / (n - 1) as f64)
                .collect()
        }
    };
    let sea = match (a.hs, a.tp, run.case_sea()) {
        (Some(h), Some(t), _) => Some((h, t)),
        (None, None, s) => s,
        (Some(h), None, Some((_, t))) => Some((h, t)),
        (None, Some(t), Some((h, _))) => Some((h, t)),
        _ => {
            return Err(DocError::Usage(
                "give both --hs and --tp (the case has no [sea] hs_m / tp_s)".into(),
            ))
        }
    };
    if let Some(z) = a.linear_damping {
        if z >= 1.0 {
            return Err(DocError::Usage(format!(
                "invalid --linear-damping = {z}: must be in [0, 1) (fraction of critical)"
            )));
        }
    }
    let sea_for_loads = if a.linear_damping.is_some() {
        run.case_sea()
    } else {
        sea
    };
    let drift = run.mean_drift(sea_for_loads)?;
    let mut lin = run.linearise(drift)?;
    let spec = match sea {
        Some((hs, tp)) => Some(run.spectrum(hs, tp)?),
        None => None,
    };
    let (damping, method) = match (a.linear_damping, &spec) {
        (Some(z), _) => {
            let b = diagonal_damping(&lin, z);
            lin.damping = linalg::add(&lin.damping, &b);
            (Damping::Linear, "linear")
        }
        (None, Some(s)) => (Damping::Stochastic(*s), "stochastic"),
        (None, None) => {
            return Err(DocError::Usage(
                "give --hs and --tp for the drag linearisation, or --linear-damping (the case \
                 has no [sea] hs_m / tp_s)"
                    .into(),
            ))
        }
    };
    let fail = |e| run.failure(e);
    // the sea state's variance grid, prepared once for the linearisation and the std
    let grid = match &spec {
        Some(s) => Some(p.sea_grid(&lin, s).map_err(fail)?),
        None => None,
    };
    let drag = match (&damping, &grid) {
        (Damping::Stochastic(_), Some(g)) => p.linearise_drag_on(&lin, g).map_err(fail)?,
        _ => p.linearise_drag(&lin, &damping).map_err(fail)?,
    };
    let mut motion: [Vec<Complex64>; 3] = Default::default();
    let mut exc: [Vec<Complex64>; 3] = Default::default();
    let mut tension: Vec<Vec<Complex64>> = vec![Vec::new(); p.tendons().len()];
    let mut added: Vec<Value> = Vec::new();
    let mut radiation: Vec<Value> = Vec::new();
    for &w in &omega {
        added.push(matrix(&p.added_mass_at(w)));
        radiation.push(matrix(&p.radiation_damping_at(w)));
        let r = p.response(&lin, &drag.strip_damping, w).map_err(fail)?;
        for i in 0..3 {
            motion[i].push(r.motion[i]);
            exc[i].push(r.excitation[i]);
        }
        for (i, t) in tension.iter_mut().enumerate() {
            t.push(Planar::tension_response(&lin, i, &r.motion));
        }
    }
    let tendons: Vec<Value> = p
        .tendons()
        .iter()
        .zip(&tension)
        .map(|(t, v)| {
            json!({
                "name": t.name,
                "amplitude_n_per_m": v.iter().map(|c| c.norm()).collect::<Vec<_>>(),
                "phase_rad": v.iter().map(|c| c.arg()).collect::<Vec<_>>(),
            })
        })
        .collect();
    let mut doc = json!({
        "case": run.origin(),
        "omega": omega,
        "surge": amp_phase(&motion[0]),
        "heave": amp_phase(&motion[1]),
        "pitch": amp_phase(&motion[2]),
        "tendons": tendons,
        "excitation": {
            "surge": amp_phase(&exc[0]),
            "heave": amp_phase(&exc[1]),
            "pitch": amp_phase(&exc[2]),
        },
        "units": "per metre of wave amplitude: surge, heave m/m; pitch rad/m; tension N/m (per \
                  line); excitation N/m, N m/m; phases relative to the wave elevation at x = 0, \
                  e^{i omega t} convention (positive = leads)",
        "damping": {
            "method": method,
            "description": if method == "linear" {
                "drag dropped; B_ii = 2 zeta sqrt(K_ii (M + A)_ii) plus the aerodynamic damping"
            } else {
                "drag linearised stochastically per strip (Borgman): c = 1/2 rho Cd D dl \
                 sqrt(8/pi) sigma_vn, sigma_vn the std of the strip's normal relative velocity \
                 in the sea state, iterated from the fixed hull to a relative change < 1e-8"
            },
            "linear_damping_ratio": a.linear_damping,
            "hs_m": sea.map(|s| s.0),
            "tp_s": sea.map(|s| s.1),
            "iterations": drag.iterations,
            "converged": drag.converged,
            "drag_matrix": matrix(&drag.matrix),
            "linear_matrix": matrix(&lin.damping),
        },
        "equilibrium": {
            "surge_m": lin.equilibrium.surge_m,
            "heave_m": lin.equilibrium.heave_m,
            "pitch_rad": lin.equilibrium.pitch_rad,
        },
        "hydro": p.hydro_kind(),
        "added_mass": added,
        "radiation_damping": radiation,
        "warnings": warnings(p, &[]),
    });
    if let Some(pf) = p.potential() {
        doc["potential_flow"] = potential_json(p, pf);
    }
    if doc["damping"]["linear_damping_ratio"].is_null() {
        doc["damping"]
            .as_object_mut()
            .map(|m| m.remove("linear_damping_ratio"));
    }
    if doc["damping"]["hs_m"].is_null() {
        let m = doc["damping"].as_object_mut().expect("object");
        m.remove("hs_m");
        m.remove("tp_s");
    }
    if let (Some(s), Some(g)) = (&spec, &grid) {
        let (std, tstd) = p
            .response_std_on(&lin, &drag.strip_damping, g)
            .map_err(fail)?;
        let spectra = |v: &[Complex64]| -> Vec<f64> {
            v.iter()
                .zip(&omega)
                .map(|(c, &w)| c.norm_sqr() * s.density(w))
                .collect()
        };
        doc["std"] = json!({
            "hs_m": s.hs(), "tp_s": s.tp(),
            "surge_m": std[0], "heave_m": std[1], "pitch_rad": std[2],
            "tendons": p.tendons().iter().zip(&tstd).map(|(t, v)| json!({
                "name": t.name, "std": v, "stress_std_mpa": v / t.steel_area_m2 / 1e6,
            })).collect::<Vec<_>>(),
        });
        doc["spectra"] = json!({
            "wave": omega.iter().map(|&w| s.density(w)).collect::<Vec<_>>(),
            "surge": spectra(&motion[0]),
            "heave": spectra(&motion[1]),
            "pitch": spectra(&motion[2]),
            "units": "one-sided, per rad/s: m^2 s/rad (wave, surge, heave), rad^2 s/rad (pitch)",
        });
    }
    Ok(doc)
}

fn stats_json(s: &Stats) -> Value {
    json!({"mean": s.mean, "std": s.std, "min": s.min, "max": s.max})
}

/// The warning `sea --model planar` adds after the planar model's simplifications.
pub const SEA_PLANAR_WARNING: &str = "sea --model planar: response.surge, heave, pitch, tendons \
     and frequency_domain are the planar model's; response.velocity, setdown, \
     tension_per_tendon, force and the static offset are the surge model's (set-down tendons), \
     and --out writes only the surge model's records";

/// The planar record of the sea `comps` (`sea --model planar`): the keys it writes into the
/// surge model's `response` object (model, surge, heave, pitch, tendons, frequency_domain,
/// planar) and the warnings it appends to the document's.
pub fn sea_planar_keys(
    run: &PlanarRun<'_>,
    sea: &SeaState,
    comps: &Components,
    transient: Transient,
) -> Result<(serde_json::Map<String, Value>, Vec<String>), DocError> {
    let p = run.model().clone();
    let sim = PlanarSimulator::new(p.clone(), sea.clone(), transient);
    let wave = WaveSet::of(comps);
    let fail = |e| run.failure(e);
    let s = sim.stream(&wave, Some(comps), &mut |_| {}).map_err(fail)?;
    let [x, z, th] = s.static_position;
    let lin = p.linearise(Equilibrium {
        surge_m: x,
        heave_m: z,
        pitch_rad: th,
        iterations: 0,
    });
    let fd = sim.frequency_domain(&lin, &wave).map_err(fail)?;
    let mut r = serde_json::Map::new();
    r.insert("model".into(), json!("planar"));
    r.insert("surge".into(), stats_json(&s.surge));
    r.insert("heave".into(), stats_json(&s.heave));
    r.insert("pitch".into(), stats_json(&s.pitch));
    r.insert(
        "tendons".into(),
        json!(s
            .tendons
            .iter()
            .map(|t| json!({
                "name": t.name,
                "mean": t.tension.mean, "std": t.tension.std,
                "min": t.tension.min, "max": t.tension.max,
                "slack_s": t.slack_s, "stress_std_mpa": t.stress_std_mpa,
            }))
            .collect::<Vec<_>>()),
    );
    r.insert(
        "frequency_domain".into(),
        json!({
            "surge_std": fd.surge_std, "heave_std": fd.heave_std, "pitch_std": fd.pitch_std,
            "tendons": fd.tendons.iter().map(|(n, v)| json!({"name": n, "std": v})).collect::<Vec<_>>(),
            "method": "linear RAOs at the static equilibrium, drag linearised stochastically \
                       (Borgman) for the sea state, summed over the record's own components",
        }),
    );
    r.insert(
        "planar".into(),
        json!({
            "static_position": {"surge_m": x, "heave_m": z, "pitch_rad": th},
            "mean_drag": s.mean_drag.to_vec(),
            "mean_drift_n": s.mean_drift_n,
            "mean_drift_source": p.drift_source().name(),
            "transient_s": s.transient_s,
            "zeta_effective": s.zeta_effective,
            "steps": s.steps,
            "integrator": "classical RK4, fixed step = the output step dt; wave quantities on the \
                           dt/2 grid",
        }),
    );
    let mut w = p.warnings();
    w.push(SEA_PLANAR_WARNING.to_string());
    // (the potential-flow data's own warnings are among the model's)
    if let (Some(_), Some(fit)) = (p.potential(), sim.memory()) {
        r.insert("hydro".into(), json!("potential-flow"));
        r.insert("radiation_memory".into(), memory_json(fit));
        w.push(MEMORY_WARNING.to_string());
    }
    Ok((r, w))
}

/// What the time domain does with potential flow.
pub const MEMORY_WARNING: &str = "potential flow in the time domain: Cummins equation with \
    (M + A(inf)) and the radiation memory as a state-space fit of the retardation kernel of the \
    file's B(omega) (planar::potential::retardation); its added mass is the fit's own \
    Kramers-Kronig A(omega), which differs from the file's A(omega) by the data's own \
    inconsistency (about 1 % for the shipped Capytaine data); the frequency-domain estimate uses \
    the file's A(omega), B(omega)";

/// The `radiation_memory` object of a record with potential flow.
pub fn memory_json(fit: &crate::planar::potential::retardation::Fit) -> Value {
    const DOF: [&str; 3] = ["surge", "heave", "pitch"];
    json!({
        "method": "state-space fit of K(t) = (2/pi) int B(omega) cos(omega t) domega: fixed \
                   poles -sigma + i omega_r, linear least squares on the kernel (the diagonal \
                   pairs subject to B(omega) >= 0, proven for every omega: passivity >= 0), \
                   order doubled until the kernel error is below the tolerance",
        "tolerance": fit.tolerance,
        "kernel_error": fit.error(),
        "states": fit.states(),
        "passivity": fit.passivity,
        "pairs": fit.pairs.iter().map(|p| json!({
            "dofs": [DOF[p.i], DOF[p.j]],
            "order": p.coef.len(), "error": p.error, "kernel_peak": p.peak,
            "converged": p.converged,
        })).collect::<Vec<_>>(),
    })
}
