//! Restoring forces per unit mass.

/// A restoring force per unit mass g(x) [m/s²], odd in x for every model shipped here.
///
/// Implemented by [`Cubic`] (the paper's Duffing stiffness) and by the tendon models of
/// [`crate::model`]; the integrators take any implementation.
pub trait RestoringForce: Send + Sync {
    /// Restoring acceleration g(x) [m/s²] at displacement `x` [m]: the force divided by the mass.
    fn restoring(&self, x: f64) -> f64;

    /// Tangent stiffness per unit mass dg/dx [1/s²] at `x` [m].
    fn tangent(&self, x: f64) -> f64;

    /// Potential per unit mass V(x) = ∫₀ˣ g(s) ds [m²/s²].
    fn potential(&self, x: f64) -> f64;
}

/// The paper's cubic restoring force g(x) = wn² x + eps x³ (eq 4).
///
/// ```
/// use tlp_surge::eom::{Cubic, RestoringForce};
/// let g = Cubic::new(1.0, 0.5);
/// assert_eq!(g.restoring(2.0), 2.0 + 0.5 * 8.0);
/// assert_eq!(g.potential(2.0), 2.0 + 0.5 * 16.0 / 4.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Cubic {
    /// Linear stiffness per unit mass wn² [1/s²].
    pub wn2: f64,
    /// Cubic stiffness per unit mass eps [1/(m² s²)].
    pub eps: f64,
}

impl Cubic {
    /// g(x) = `wn2` x + `eps` x³; `wn2` in 1/s², `eps` in 1/(m² s²).
    pub fn new(wn2: f64, eps: f64) -> Self {
        Self { wn2, eps }
    }
}

impl RestoringForce for Cubic {
    #[inline]
    fn restoring(&self, x: f64) -> f64 {
        x * (self.wn2 + self.eps * x * x)
    }
    #[inline]
    fn tangent(&self, x: f64) -> f64 {
        self.wn2 + 3.0 * self.eps * x * x
    }
    #[inline]
    fn potential(&self, x: f64) -> f64 {
        let x2 = x * x;
        x2 * (0.5 * self.wn2 + 0.25 * self.eps * x2)
    }
}
