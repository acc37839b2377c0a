//! Pixel-space geometry: decimation and clipping of polylines.
//!
//! All coordinates here are backend pixels as `f64` (y grows downwards).

/// A pixel-space rectangle `[x0, x1] x [y0, y1]` with `x0 <= x1`, `y0 <= y1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
}

impl Rect {
    pub fn contains(&self, (x, y): (f64, f64)) -> bool {
        x >= self.x0 && x <= self.x1 && y >= self.y0 && y <= self.y1
    }
}

/// True if the x coordinates never decrease.
pub(crate) fn is_monotone_x(points: &[(f64, f64)]) -> bool {
    points.windows(2).all(|w| w[1].0 >= w[0].0)
}

/// The pixel column of an x coordinate.
fn column(x: f64) -> i64 {
    x.floor() as i64
}

/// Min/max decimation of a polyline whose x never decreases.
///
/// Within each pixel column only the first, the lowest, the highest and the last point are
/// kept, in their original order: the drawn envelope is the same as that of the full
/// polyline at pixel resolution, and a column holds at most 4 points whatever the input
/// length.
pub(crate) fn decimate_min_max(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let n = points.len();
    let mut out = Vec::with_capacity(n.min(4 * 4096));
    let mut i = 0;
    while i < n {
        let col = column(points[i].0);
        let start = i;
        let (mut imin, mut imax) = (i, i);
        while i < n && column(points[i].0) == col {
            if points[i].1 < points[imin].1 {
                imin = i;
            }
            if points[i].1 > points[imax].1 {
                imax = i;
            }
            i += 1;
        }
        let mut idx = [start, imin, imax, i - 1];
        idx.sort_unstable();
        let mut last = usize::MAX;
        for k in idx {
            if k != last {
                out.push(points[k]);
                last = k;
            }
        }
    }
    out
}

/// Drops consecutive points that fall on the same pixel (for polylines whose x goes back and
/// forth, e.g. phase portraits, where column decimation does not apply).
pub(crate) fn dedup_pixels(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(points.len());
    let mut last: Option<(i64, i64)> = None;
    for (k, &p) in points.iter().enumerate() {
        let key = (p.0.round() as i64, p.1.round() as i64);
        if last != Some(key) || k + 1 == points.len() {
            out.push(p);
            last = Some(key);
        }
    }
    out
}

/// A clipped segment: its visible start and end, and whether the start is the original one.
type Clipped = ((f64, f64), (f64, f64), bool);

/// Liang-Barsky clipping of the segment `a -> b`; returns the visible part and whether it
/// starts at `a` itself.
fn clip_segment(a: (f64, f64), b: (f64, f64), r: &Rect) -> Option<Clipped> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p.abs() < f64::EPSILON * (1.0 + q.abs()) {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let pa = (a.0 + t0 * dx, a.1 + t0 * dy);
    let pb = (a.0 + t1 * dx, a.1 + t1 * dy);
    Some((pa, pb, t0 <= 0.0))
}

/// Clips a polyline to a rectangle; the result is the visible pieces, each with >= 2 points.
pub(crate) fn clip_polyline(points: &[(f64, f64)], r: &Rect) -> Vec<Vec<(f64, f64)>> {
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    let mut connected = false;
    for w in points.windows(2) {
        match clip_segment(w[0], w[1], r) {
            Some((pa, pb, starts_at_a)) => {
                if !(connected && starts_at_a) {
                    if current.len() >= 2 {
                        pieces.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(pa);
                }
                current.push(pb);
                // The next segment continues this piece only if this one ended at w[1].
                connected = (pb.0 - w[1].0).abs() < 1e-9 && (pb.1 - w[1].1).abs() < 1e-9;
            }
            None => connected = false,
        }
    }
    if current.len() >= 2 {
        pieces.push(current);
    }
    if points.len() == 1 && r.contains(points[0]) {
        pieces.push(vec![points[0], points[0]]);
    }
    pieces
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn min_max_keeps_envelope_and_bounds_size() {
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|i| {
                let t = i as f64 / 100_000.0;
                (t * 800.0, (t * 2000.0).sin() * 100.0)
            })
            .collect();
        let d = decimate_min_max(&pts);
        assert!(d.len() <= 4 * 801, "{}", d.len());
        let max_in = pts.iter().fold(f64::MIN, |a, p| a.max(p.1));
        let max_out = d.iter().fold(f64::MIN, |a, p| a.max(p.1));
        assert!((max_in - max_out).abs() < 1e-12);
        assert_eq!(d.first(), pts.first());
        assert_eq!(d.last(), pts.last());
    }

    #[test]
    fn clipping_splits_pieces() {
        let r = Rect {
            x0: 0.0,
            x1: 10.0,
            y0: 0.0,
            y1: 10.0,
        };
        let pts = [(1.0, 5.0), (5.0, 20.0), (9.0, 5.0), (9.5, 6.0)];
        let pieces = clip_polyline(&pts, &r);
        assert_eq!(pieces.len(), 2);
        assert!(pieces.iter().flatten().all(|p| r.contains(*p)));
        assert_eq!(pieces[1].len(), 3);
    }
}
