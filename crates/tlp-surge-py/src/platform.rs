//! `Platform` (a case file) and `Tendons` (one tendon model), vectorised over offset arrays.

use crate::errors::{invalid, to_py};
use numpy::{AllowTypeChange, PyArrayDyn, PyArrayLikeDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyInt, PyTuple};
use tlp_surge::case::Case;
use tlp_surge::error::InvalidParameter;
use tlp_surge::model::{TendonModel, Tendons as CoreTendons};

/// A platform case file: the validated platform and its `[analysis]` settings.
#[pyclass(frozen, module = "tlp_surge._native")]
pub struct Platform {
    case: Case,
    text: String,
    origin: String,
}

impl Platform {
    /// The validated case.
    pub fn case(&self) -> &Case {
        &self.case
    }
    /// The file name (or `<input>`) named in messages.
    pub fn origin(&self) -> &str {
        &self.origin
    }
    /// Validates a case from TOML `text`; `origin` is named in error messages and, when it is
    /// a file name, its folder is where relative file names in the case (the `[hydro]
    /// potential_flow` root) are taken from, as the CLI takes them from the case file's folder.
    fn parse(text: String, origin: String) -> PyResult<Self> {
        // Every case-file failure is the user's input (the CLI's exit status 2).
        let base = (origin != "<input>").then(|| std::path::Path::new(&origin));
        let case = Case::from_toml_in(&text, &origin, base.and_then(|p| p.parent()))
            .map_err(|e| invalid(e.to_string()))?;
        Ok(Self { case, text, origin })
    }
}

/// `model` ("paper" when None).
/// The model named, or the one default rule ([`TendonModel::default_for`] the platform).
fn parse_model(
    model: Option<&Bound<'_, PyAny>>,
    platform: &tlp_surge::model::Platform,
) -> PyResult<TendonModel> {
    let model: String = match model {
        Some(m) if !m.is_none() => crate::errors::check("string", "model", m)?.extract()?,
        _ => TendonModel::default_for(platform).name().to_string(),
    };
    model
        .parse()
        .map_err(|e| invalid(format!("invalid model = {model:?}: {e}")))
}

#[pymethods]
impl Platform {
    /// Reads and validates a case file (TOML; keys in cases/README.md).
    #[staticmethod]
    fn from_toml(path: std::path::PathBuf) -> PyResult<Self> {
        let origin = path.display().to_string();
        // A missing or unreadable file is an OSError (FileNotFoundError, ...), not a bad value.
        let text =
            std::fs::read_to_string(&path).map_err(|e| crate::errors::io_error(&e, &origin))?;
        Self::parse(text, origin)
    }

    /// Parses and validates a case from TOML text; `origin` is named in error messages.
    #[staticmethod]
    #[pyo3(signature = (text, origin=None))]
    fn from_toml_str(text: &Bound<'_, PyAny>, origin: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let text: String = crate::errors::check("string", "text", text)?.extract()?;
        let origin: String = match origin {
            Some(o) if !o.is_none() => crate::errors::check("string", "origin", o)?.extract()?,
            _ => "<input>".to_string(),
        };
        Self::parse(text, origin)
    }

    /// Pickles as the TOML text it was read from.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let ctor = py.get_type::<Platform>().getattr("from_toml_str")?;
        let args = PyTuple::new(py, [self.text.clone(), self.origin.clone()])?;
        PyTuple::new(py, [ctor, args.into_any()])
    }

    fn __repr__(&self) -> String {
        format!(
            "Platform(name={:?}, origin={:?}, mass_kg={})",
            self.case.name().unwrap_or(""),
            self.origin,
            self.case.platform().mass_kg()
        )
    }

    /// The case's `name`, if given.
    #[getter]
    fn name(&self) -> Option<String> {
        self.case.name().map(str::to_string)
    }
    /// The file name (or `<input>`).
    #[getter(origin)]
    fn origin_py(&self) -> String {
        self.origin.clone()
    }
    /// Mass used in the equation of motion Mst = hull + added [kg].
    #[getter]
    fn mass_kg(&self) -> f64 {
        self.case.platform().mass_kg()
    }
    /// Hull (structural) mass [kg].
    #[getter]
    fn hull_mass_kg(&self) -> f64 {
        self.case.platform().hull_mass_kg()
    }
    /// Surge added mass [kg].
    #[getter]
    fn added_mass_kg(&self) -> f64 {
        self.case.platform().added_mass_kg()
    }
    /// Number of tendons n.
    #[getter]
    fn tendon_count(&self) -> u32 {
        self.case.platform().tendon_count()
    }
    /// Pretension per tendon T0 [N].
    #[getter]
    fn pretension_n(&self) -> f64 {
        self.case.platform().pretension_n()
    }
    /// Tendon length l0 [m].
    #[getter]
    fn tendon_length_m(&self) -> f64 {
        self.case.platform().tendon_length_m()
    }
    /// Axial stiffness EA of one tendon [N].
    #[getter]
    fn ea_n(&self) -> f64 {
        self.case.platform().ea_n()
    }
    /// Waterplane (heave) stiffness rho g Awp [N/m], when the case gives the waterplane area.
    #[getter]
    fn waterplane_stiffness_n_m(&self) -> Option<f64> {
        self.case.platform().waterplane_stiffness_n_m()
    }
    /// Linear surge natural frequency sqrt(k1 / Mst) [rad/s].
    #[getter]
    fn natural_frequency_rad_s(&self) -> f64 {
        self.case.platform().natural_frequency_rad_s()
    }
    /// Linear surge natural period [s].
    #[getter]
    fn natural_period_s(&self) -> f64 {
        self.case.platform().natural_period_s()
    }
    /// Damping ratio zeta (dimensionless).
    #[getter]
    fn damping_ratio(&self) -> f64 {
        self.case.platform().damping_ratio()
    }
    /// `[analysis] amplitude_m` [m], if given.
    #[getter]
    fn amplitude_m(&self) -> Option<f64> {
        self.case.analysis().amplitude_m()
    }
    /// `[analysis] duration_s` [s], if given.
    #[getter]
    fn duration_s(&self) -> Option<f64> {
        self.case.analysis().duration_s()
    }
    /// `[analysis] output_dt_s` [s], if given.
    #[getter]
    fn output_dt_s(&self) -> Option<f64> {
        self.case.analysis().output_dt_s()
    }
    /// The tendon models this case supports (`setdown` needs the waterplane area).
    fn models(&self) -> Vec<&'static str> {
        TendonModel::ALL
            .into_iter()
            .filter(|m| self.case.platform().tendons(*m).is_ok())
            .map(TendonModel::name)
            .collect()
    }
    /// The tendons under `model` ("paper", "geometric" or "setdown"; default: setdown when the
    /// case gives `waterplane_area_m2`, else geometric).
    #[pyo3(signature = (model=None))]
    fn tendons(&self, model: Option<&Bound<'_, PyAny>>) -> PyResult<Tendons> {
        let m = parse_model(model, self.case.platform())?;
        let t = self.case.platform().tendons(m).map_err(|e| {
            invalid(format!(
                "{}: {}",
                self.origin,
                tlp_surge::Error::from(e.clone())
            ))
        })?;
        Ok(Tendons { inner: t })
    }
    /// The normalised Duffing parameters (wn [rad/s], eps [1/(m² s²)], zeta, force [m/s²],
    /// omega [rad/s]) of `model`'s cubic expansion, as a dict.
    #[pyo3(signature = (model=None))]
    fn duffing<'py>(
        &self,
        py: Python<'py>,
        model: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let m = parse_model(model, self.case.platform())?;
        let d = self
            .case
            .platform()
            .duffing(m)
            .map_err(|e| invalid(format!("{}: {}", self.origin, tlp_surge::Error::from(e))))?;
        let out = PyDict::new(py);
        out.set_item("wn", d.wn())?;
        out.set_item("eps", d.eps())?;
        out.set_item("zeta", d.zeta())?;
        out.set_item("force", d.force())?;
        out.set_item("omega", d.omega())?;
        Ok(out)
    }
}

/// A platform's tendons under one model; forces in N, offsets in m.
#[pyclass(frozen, module = "tlp_surge._native")]
pub struct Tendons {
    inner: CoreTendons,
}

/// `y`, the value at offset `x` [m], refused when it overflows a float64 (an offset far beyond
/// any the tendons reach).
fn finite_out(x: f64, y: f64) -> PyResult<f64> {
    if y.is_finite() {
        Ok(y)
    } else {
        Err(invalid(format!(
            "invalid x = {x} m: the result is {y} (overflows a float64; the offset is beyond any \
             the tendon model represents)"
        )))
    }
}

/// Applies `f` to a float (returning a float) or elementwise to an array-like of offsets [m]
/// (returning a float64 array of the same shape). The offsets are copied into an owned buffer
/// and evaluated with the GIL released.
fn map_offsets<'py>(
    x: &Bound<'py, PyAny>,
    f: impl Fn(f64) -> f64 + Send + Sync,
) -> PyResult<Bound<'py, PyAny>> {
    let py = x.py();
    let check = |v: f64| -> PyResult<f64> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(to_py(InvalidParameter::new("x", v, "finite numbers [m]")))
        }
    };
    if x.is_instance_of::<PyFloat>() || x.is_instance_of::<PyInt>() {
        let v = check(crate::errors::check("real", "x", x)?.extract::<f64>()?)?;
        return Ok(PyFloat::new(py, finite_out(v, f(v))?).into_any());
    }
    // Refused by type, size and dtype before any copy (TypeError / InvalidParameterError).
    let checked = crate::errors::check("array", "x", x)?;
    let arr: PyArrayLikeDyn<'py, f64, AllowTypeChange> = checked.extract()?;
    let shape = arr.shape().to_vec();
    let owned: Vec<f64> = arr.as_array().iter().copied().collect();
    for &v in &owned {
        check(v)?;
    }
    let out = py.detach(|| {
        owned
            .iter()
            .map(|&v| finite_out(v, f(v)))
            .collect::<PyResult<Vec<f64>>>()
    })?;
    let flat = numpy::PyArray1::from_vec(py, out);
    let shaped: Bound<'py, PyArrayDyn<f64>> = flat.reshape(shape)?;
    Ok(shaped.into_any())
}

#[pymethods]
impl Tendons {
    fn __repr__(&self) -> String {
        let (k1, k3) = self.inner.cubic();
        format!(
            "Tendons(model={:?}, k1={k1:e}, k3={k3:e})",
            self.inner.model().name()
        )
    }
    /// The model's name: "paper", "geometric" or "setdown".
    #[getter]
    fn model(&self) -> &'static str {
        self.inner.model().name()
    }
    /// Linear stiffness k1 = n T0 / l0 [N/m] of the cubic expansion.
    #[getter]
    fn k1(&self) -> f64 {
        self.inner.cubic().0
    }
    /// Cubic stiffness k3 [N/m³] of the expansion F = k1 x + k3 x³ + O(x⁵).
    #[getter]
    fn k3(&self) -> f64 {
        self.inner.cubic().1
    }
    /// Small-offset set-down coefficient a [1/m] in s = a x² + O(x⁴) (0 for constant heave).
    #[getter]
    fn setdown_coefficient(&self) -> f64 {
        self.inner.setdown_coefficient()
    }
    /// Horizontal restoring force F(x) [N] of all tendons at offsets `x` [m].
    fn force<'py>(&self, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let t = self.inner;
        map_offsets(x, move |v| t.force(v))
    }
    /// Tension per tendon T(x) [N] at offsets `x` [m].
    fn tension<'py>(&self, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let t = self.inner;
        map_offsets(x, move |v| t.tension_per_tendon(v))
    }
    /// Set-down s(x) [m] (positive down; 0 for the constant-heave models) at offsets `x` [m].
    fn setdown<'py>(&self, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let t = self.inner;
        map_offsets(x, move |v| t.setdown(v))
    }
    /// Tangent stiffness dF/dx [N/m] at offsets `x` [m].
    fn stiffness<'py>(&self, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let t = self.inner;
        map_offsets(x, move |v| t.stiffness(v))
    }
    /// Potential of the restoring force [J] at offsets `x` [m].
    fn potential<'py>(&self, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let t = self.inner;
        map_offsets(x, move |v| t.potential(v))
    }
}
