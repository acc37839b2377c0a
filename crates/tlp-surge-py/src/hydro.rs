//! `tlp_surge.Hydro`: potential-flow coefficients read from WAMIT-format files
//! ([`tlp_surge::planar::potential::PotentialFlow`]), dimensional, for surge, heave and pitch.

use crate::errors::invalid;
use numpy::Complex64 as NpComplex;
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods};
use pyo3::prelude::*;
use std::path::PathBuf;
use tlp_surge::planar::linalg::Mat3;
use tlp_surge::planar::potential::PotentialFlow;

/// Potential-flow hydrodynamics from WAMIT-format files (`root.1`, `root.3`, `root.hst`).
#[pyclass(frozen, module = "tlp_surge._native")]
pub struct Hydro {
    inner: PotentialFlow,
}

fn stack<'py>(py: Python<'py>, m: &[Mat3]) -> PyResult<Bound<'py, PyArray3<f64>>> {
    let flat: Vec<f64> = m.iter().flat_map(|a| a.iter().flatten().copied()).collect();
    PyArray1::from_vec(py, flat).reshape([m.len(), 3, 3])
}

fn mat<'py>(py: Python<'py>, m: &Mat3) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = m.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([3, 3])
}

#[pymethods]
impl Hydro {
    /// Reads `root.1`, `root.3` and `root.hst` with the length scale `ulen` [m], water density
    /// `rho` [kg/m^3] and gravity `g` [m/s^2] (WAMIT's non-dimensional values made dimensional
    /// by the powers of ULEN of the `planar::potential` module).
    #[staticmethod]
    #[pyo3(signature = (root, ulen=1.0, rho=1025.0, g=9.81))]
    fn from_wamit(root: PathBuf, ulen: f64, rho: f64, g: f64) -> PyResult<Self> {
        let inner =
            PotentialFlow::from_wamit(&root, ulen, rho, g).map_err(|e| invalid(e.to_string()))?;
        Ok(Self { inner })
    }
    fn __repr__(&self) -> String {
        let (lo, hi) = self.inner.omega_range();
        format!(
            "Hydro({:?}, ulen={}, omega {lo:.4}..{hi:.4} rad/s, {} frequencies)",
            self.inner.root().display().to_string(),
            self.inner.ulen_m(),
            self.inner.radiation().omega.len()
        )
    }
    /// The files' length scale ULEN [m].
    #[getter]
    fn ulen(&self) -> f64 {
        self.inner.ulen_m()
    }
    /// The frequencies of the `.1` file [rad/s], ascending.
    #[getter]
    fn omega<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.radiation().omega.clone())
    }
    /// A(omega) [kg, kg m, kg m^2], shape (n, 3, 3), DOFs surge, heave, pitch.
    #[getter]
    fn added_mass<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        stack(py, &self.inner.radiation().added_mass)
    }
    /// B(omega) [N s/m, N s, N m s], shape (n, 3, 3).
    #[getter]
    fn radiation_damping<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        stack(py, &self.inner.radiation().damping)
    }
    /// A(inf), shape (3, 3).
    #[getter]
    fn added_mass_infinite<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        mat(py, self.inner.added_mass_infinite())
    }
    /// A(0), shape (3, 3), or None when the file has no zero-frequency limit.
    #[getter]
    fn added_mass_zero<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        self.inner
            .radiation()
            .added_mass_zero
            .as_ref()
            .map(|a| mat(py, a))
            .transpose()
    }
    /// The frequencies of the `.3` file [rad/s], ascending.
    #[getter]
    fn excitation_omega<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.excitation().omega.clone())
    }
    /// X(omega) per metre of wave amplitude (surge N/m, heave N/m, pitch N m/m), complex,
    /// e^{i omega t} relative to the wave elevation at the origin, shape (n, 3).
    #[getter]
    fn excitation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<NpComplex>>> {
        let x = &self.inner.excitation().force;
        let flat: Vec<NpComplex> = x
            .iter()
            .flat_map(|r| r.iter().map(|c| NpComplex::new(c.re, c.im)))
            .collect();
        PyArray1::from_vec(py, flat).reshape([x.len(), 3])
    }
    /// The `.hst` restoring [N/m, N/rad, N m/rad], shape (3, 3).
    #[getter]
    fn hydrostatic_stiffness<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        mat(py, self.inner.hydrostatic())
    }
}
