//! Tick positions and labels, in axis coordinates (y or log10 y).

/// Ticks of one axis: labelled (major) positions with their labels, and unlabelled minor ones.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Ticks {
    pub major: Vec<f64>,
    pub labels: Vec<String>,
    pub minor: Vec<f64>,
}

impl Ticks {
    /// The label of the major tick nearest to `v` (the mesh formatter's callback).
    pub fn label_for(&self, v: f64) -> String {
        let mut best = None;
        let mut best_d = f64::INFINITY;
        for (i, m) in self.major.iter().enumerate() {
            let d = (m - v).abs();
            if d < best_d {
                best_d = d;
                best = Some(i);
            }
        }
        best.map(|i| self.labels[i].clone()).unwrap_or_default()
    }
}

/// A "nice" step (1, 2 or 5 times a power of ten) giving about `target` intervals.
fn nice_step(span: f64, target: usize) -> f64 {
    let raw = span / target.max(1) as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let norm = raw / mag;
    let m = if norm < 1.5 {
        1.0
    } else if norm < 3.0 {
        2.0
    } else if norm < 7.0 {
        5.0
    } else {
        10.0
    };
    m * mag
}

/// Replaces the ASCII hyphen by the typographic minus sign U+2212.
fn typographic_minus(s: String) -> String {
    s.replace('-', "\u{2212}")
}

/// Linear ticks over `[lo, hi]` with about `target` intervals; minor ticks subdivide each
/// interval in 5 (steps 1 and 5) or 4 (step 2).
pub(crate) fn linear_ticks(lo: f64, hi: f64, target: usize) -> Ticks {
    let span = hi - lo;
    let step = nice_step(span, target);
    let mantissa = (step / 10f64.powf(step.log10().floor())).round();
    let nsub = if (mantissa - 2.0).abs() < 0.5 { 4 } else { 5 };
    let eps = step * 1e-9;
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    let mut major = Vec::new();
    for k in first..=last {
        let v = k as f64 * step;
        major.push(if v.abs() < eps { 0.0 } else { v });
    }
    let mut minor = Vec::new();
    for k in (first - 1)..=last {
        for j in 1..nsub {
            let v = (k as f64 + j as f64 / nsub as f64) * step;
            if v >= lo - eps && v <= hi + eps {
                minor.push(v);
            }
        }
    }
    let max_abs = major.iter().fold(0f64, |a, v| a.max(v.abs()));
    let step_exp = step.log10().floor() as i32;
    let scientific = max_abs >= 1e5 || (max_abs > 0.0 && max_abs < 1e-3);
    let labels = major
        .iter()
        .map(|&v| {
            let s = if scientific && v == 0.0 {
                "0".to_string()
            } else if scientific {
                let digits = (v.abs().log10().floor() as i32 - step_exp).max(0) as usize;
                format!("{v:.digits$e}")
            } else {
                let decimals = (-step_exp).max(0) as usize;
                format!("{v:.decimals$}")
            };
            typographic_minus(s)
        })
        .collect();
    Ticks {
        major,
        labels,
        minor,
    }
}

/// `10` with the exponent `k` in Unicode superscripts, e.g. `10⁻³`.
pub(crate) fn pow10_label(k: i32) -> String {
    let sup: String = k
        .to_string()
        .chars()
        .map(|c| match c {
            '-' => '\u{207B}',
            '0' => '\u{2070}',
            '1' => '\u{00B9}',
            '2' => '\u{00B2}',
            '3' => '\u{00B3}',
            d => char::from_u32(0x2070 + d.to_digit(10).unwrap_or(0)).unwrap_or(d),
        })
        .collect();
    format!("10{sup}")
}

/// Ticks of a log10 axis over the exponents `[lo, hi]` (axis coordinates are log10 y).
///
/// Decades are labelled `10ᵏ` (every n-th decade when more than 8 are shown); below two
/// decades, 2 and 5 times a decade are labelled too (`2×10ᵏ`). Minor ticks at 2..9 times each
/// decade when at most 6 decades are shown, else at the unlabelled decades.
pub(crate) fn log_ticks(lo: f64, hi: f64) -> Ticks {
    let eps = 1e-9;
    let k0 = (lo - eps).ceil() as i32;
    let k1 = (hi + eps).floor() as i32;
    let decades: Vec<i32> = if k1 >= k0 {
        (k0..=k1).collect()
    } else {
        vec![]
    };
    let span = hi - lo;
    let mut major = Vec::new();
    let mut labels = Vec::new();
    let mut minor = Vec::new();
    let in_range = |v: f64| v >= lo - eps && v <= hi + eps;
    if decades.len() >= 2 && span >= 2.0 {
        let stride = decades.len().div_ceil(8) as i32;
        for &k in &decades {
            if k.rem_euclid(stride) == 0 {
                major.push(f64::from(k));
                labels.push(pow10_label(k));
            } else {
                minor.push(f64::from(k));
            }
        }
    } else {
        let mut mults: &[u32] = &[1, 2, 5];
        let count = |mults: &[u32]| {
            ((lo.floor() as i32 - 1)..=(hi.ceil() as i32))
                .flat_map(|k| {
                    mults
                        .iter()
                        .map(move |&m| f64::from(m).log10() + f64::from(k))
                })
                .filter(|&v| in_range(v))
                .count()
        };
        if count(mults) < 3 {
            mults = &[1, 2, 3, 4, 5, 6, 7, 8, 9];
        }
        for k in (lo.floor() as i32 - 1)..=(hi.ceil() as i32) {
            for &m in mults {
                let v = f64::from(m).log10() + f64::from(k);
                if in_range(v) {
                    major.push(v);
                    labels.push(if m == 1 {
                        pow10_label(k)
                    } else {
                        format!("{m}\u{00D7}{}", pow10_label(k))
                    });
                }
            }
        }
    }
    if span <= 6.0 {
        for k in (lo.floor() as i32 - 1)..=(hi.ceil() as i32) {
            for m in 2..=9u32 {
                let v = f64::from(m).log10() + f64::from(k);
                if in_range(v) && !major.iter().any(|&t| (t - v).abs() < 1e-9) {
                    minor.push(v);
                }
            }
        }
    }
    Ticks {
        major,
        labels,
        minor,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_ticks_are_nice() {
        let t = linear_ticks(-0.03, 1.03, 6);
        assert_eq!(t.labels, vec!["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]);
        let t = linear_ticks(-1.2, 1.2, 6);
        assert_eq!(t.labels[0], "\u{2212}1.0");
        assert!(t.labels.contains(&"0.0".to_string()));
        let t = linear_ticks(-3.0, 62.0, 6);
        assert_eq!(t.labels, vec!["0", "10", "20", "30", "40", "50", "60"]);
        let t = linear_ticks(0.0, 3.0e-4, 6);
        assert_eq!(t.labels[1], "5e-5".replace('-', "\u{2212}"));
    }

    #[test]
    fn log_ticks_label_decades() {
        let t = log_ticks(-4.2, 0.3);
        assert_eq!(t.labels, vec!["10⁻⁴", "10⁻³", "10⁻²", "10⁻¹", "10⁰"]);
        assert!(!t.minor.is_empty());
        let t = log_ticks(-20.0, 0.0);
        assert!(t.labels.len() <= 11, "{:?}", t.labels);
        let t = log_ticks(-0.5, 0.5);
        assert!(t.labels.len() >= 3, "{:?}", t.labels);
        assert_eq!(pow10_label(-12), "10⁻¹²");
    }
}
