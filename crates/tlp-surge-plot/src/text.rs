//! Text layout and rasterisation with ab_glyph and the bundled DejaVu Sans.
//!
//! plotters' own ab_glyph text drawing drops every glyph's left side bearing and truncates
//! glyph positions to whole pixels, which makes letter spacing uneven, and it scales the
//! font differently from the `font-size` it writes into SVG. Here text is laid out once, with
//! advance widths, `kern` table kerning and fractional (sub-pixel) pen positions, at the
//! same em size as the SVG `font-size`; the same layout gives the width used for placement
//! ([`measure`]) and the anti-aliased coverage drawn into the PNG ([`rasterize`]).
//!
//! Anchoring follows plotters' SVG backend, so PNG and SVG (viewed with DejaVu Sans) place
//! text alike: horizontally `text-anchor` start / middle / end on the advance width;
//! vertically the baseline is 0.76 em below a top anchor, 0.5 ex below a centre anchor and
//! 0.5 ex above a bottom anchor (ex = the font's x-height).

use std::sync::OnceLock;

use ab_glyph::{point, Font, FontRef, Glyph, PxScale, ScaleFont};
use plotters::style::text_anchor::{HPos, VPos};

use crate::error::PlotError;

/// The bundled font: DejaVu Sans (see `assets/DejaVuSans-LICENSE.txt`).
pub(crate) static FONT_BYTES: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// The ratio of a plotters font size to the em size in pixels; plotters' SVG backend writes
/// `font-size = size / 1.24`, and the PNG uses the same em.
const SIZE_PER_EM: f64 = 1.24;

/// The parsed bundled font, parsed once per process.
pub(crate) fn font() -> Result<&'static FontRef<'static>, PlotError> {
    static FONT: OnceLock<Option<FontRef<'static>>> = OnceLock::new();
    FONT.get_or_init(|| FontRef::try_from_slice(FONT_BYTES).ok())
        .as_ref()
        .ok_or(PlotError::Font)
}

/// The em size in pixels of a plotters font size (the SVG `font-size`).
pub(crate) fn em_px(size: f64) -> f64 {
    size / SIZE_PER_EM
}

/// The ab_glyph scale whose em is `em` pixels (ab_glyph scales by ascent - descent).
fn px_scale(font: &FontRef<'_>, em: f64) -> PxScale {
    let upem = font.units_per_em().unwrap_or(2048.0);
    PxScale::from((em * f64::from(font.height_unscaled()) / f64::from(upem)) as f32)
}

/// A line of text laid out on a baseline through y = 0, pen starting at x = 0.
pub(crate) struct Layout {
    /// The glyphs, positioned at their pen positions on the baseline (fractional pixels).
    pub glyphs: Vec<Glyph>,
    /// The advance width: the final pen position, pixels.
    pub width: f64,
    /// The em size, pixels.
    pub em: f64,
}

/// Lays out `text` at em size `em` pixels: advance widths plus `kern` table pairs, pen
/// positions kept fractional.
pub(crate) fn layout(font: &FontRef<'_>, text: &str, em: f64) -> Layout {
    let scaled = font.as_scaled(px_scale(font, em));
    let mut glyphs = Vec::with_capacity(text.len());
    let mut pen = 0.0f32;
    let mut prev = None;
    for c in text.chars() {
        let id = scaled.glyph_id(c);
        if let Some(p) = prev {
            pen += scaled.kern(p, id);
        }
        glyphs.push(id.with_scale_and_position(scaled.scale(), point(pen, 0.0)));
        pen += scaled.h_advance(id);
        prev = Some(id);
    }
    Layout {
        glyphs,
        width: f64::from(pen),
        em,
    }
}

/// The width (advance) and height (one em) in pixels of `text` at plotters font size `size`;
/// `(0, 0)` for an empty string. This is the layout [`rasterize`] draws.
pub(crate) fn measure(text: &str, size: f64) -> Result<(f64, f64), PlotError> {
    if text.is_empty() {
        return Ok((0.0, 0.0));
    }
    let em = em_px(size);
    Ok((layout(font()?, text, em).width, em))
}

/// The x-height of the font as a fraction of the em (the top of the glyph "x").
fn x_height(font: &FontRef<'_>) -> f64 {
    let upem = f64::from(font.units_per_em().unwrap_or(2048.0));
    // ab_glyph's outline bounds keep font units but put the top (y_max) in `min.y`.
    font.outline(font.glyph_id('x')).map_or(0.5, |o| {
        f64::from(o.bounds.min.y.max(o.bounds.max.y)) / upem
    })
}

/// The offset from the anchor to the pen start on the baseline, in the text's own
/// (unrotated) frame.
fn anchor_offset(font: &FontRef<'_>, l: &Layout, h: HPos, v: VPos) -> (f64, f64) {
    let dx = match h {
        HPos::Left => 0.0,
        HPos::Center => -0.5 * l.width,
        HPos::Right => -l.width,
    };
    let ex = x_height(font) * l.em;
    let dy = match v {
        VPos::Top => 0.76 * l.em,
        VPos::Center => 0.5 * ex,
        VPos::Bottom => -0.5 * ex,
    };
    (dx, dy)
}

/// Anti-aliased coverage of a line of text on the pixel grid of its own frame.
///
/// Pixel `(i, j)` of the buffer covers `[x0 + i, x0 + i + 1] x [y0 + j, y0 + j + 1]` in
/// the frame whose origin is the anchor point.
pub(crate) struct Coverage {
    pub x0: i32,
    pub y0: i32,
    pub w: usize,
    pub h: usize,
    /// Row-major coverage in [0, 1].
    pub data: Vec<f32>,
}

/// Rasterises `text` at plotters font size `size`, anchored with `(h, v)` at the point
/// `shift` of its own frame (a sub-pixel offset of the anchor).
pub(crate) fn rasterize(
    text: &str,
    size: f64,
    h: HPos,
    v: VPos,
    shift: (f64, f64),
) -> Result<Coverage, PlotError> {
    let font = font()?;
    let mut l = layout(font, text, em_px(size));
    let (dx, dy) = anchor_offset(font, &l, h, v);
    let (dx, dy) = (dx + shift.0, dy + shift.1);
    for g in &mut l.glyphs {
        g.position = point(g.position.x + dx as f32, g.position.y + dy as f32);
    }
    let outlined: Vec<_> = l
        .glyphs
        .into_iter()
        .filter_map(|g| font.outline_glyph(g))
        .collect();
    let (mut x0, mut y0, mut x1, mut y1) = (i32::MAX, i32::MAX, i32::MIN, i32::MIN);
    for o in &outlined {
        let b = o.px_bounds();
        x0 = x0.min(b.min.x.floor() as i32);
        y0 = y0.min(b.min.y.floor() as i32);
        x1 = x1.max(b.max.x.ceil() as i32);
        y1 = y1.max(b.max.y.ceil() as i32);
    }
    if outlined.is_empty() || x1 <= x0 || y1 <= y0 {
        return Ok(Coverage {
            x0: 0,
            y0: 0,
            w: 0,
            h: 0,
            data: Vec::new(),
        });
    }
    let (w, hh) = ((x1 - x0) as usize, (y1 - y0) as usize);
    let mut data = vec![0.0f32; w * hh];
    for o in &outlined {
        let b = o.px_bounds();
        let (bx, by) = (b.min.x.floor() as i32 - x0, b.min.y.floor() as i32 - y0);
        o.draw(|x, y, c| {
            let (i, j) = (bx + x as i32, by + y as i32);
            if i >= 0 && j >= 0 && (i as usize) < w && (j as usize) < hh {
                let cell = &mut data[j as usize * w + i as usize];
                *cell = (*cell + c).min(1.0);
            }
        });
    }
    Ok(Coverage {
        x0,
        y0,
        w,
        h: hh,
        data,
    })
}

impl Coverage {
    /// Calls `f(x, y, coverage)` for every covered pixel, mapped to the target image: the
    /// frame origin at pixel corner `pos`, and if `rotated` the frame turned by 270 degrees
    /// clockwise (y down, as SVG's `rotate(270)`: the text reads bottom to top). Pixels are
    /// visited in a fixed order.
    pub fn for_each(&self, pos: (i32, i32), rotated: bool, mut f: impl FnMut(i32, i32, f32)) {
        for j in 0..self.h {
            for i in 0..self.w {
                let c = self.data[j * self.w + i];
                if c <= 0.0 {
                    continue;
                }
                let (u, v) = (self.x0 + i as i32, self.y0 + j as i32);
                // (x, y) -> (y, -x) maps the cell [u, u+1] x [v, v+1] to [v, v+1] x [-u-1, -u].
                let (x, y) = if rotated { (v, -u - 1) } else { (u, v) };
                f(pos.0 + x, pos.1 + y, c);
            }
        }
    }
}

/// One piece of text to draw: its string, plotters font size, colour, anchor point (pixels,
/// fractional), anchor kind and orientation.
pub(crate) struct TextOp {
    pub text: String,
    pub size: f64,
    pub color: (u8, u8, u8),
    pub pos: (f64, f64),
    pub h: HPos,
    pub v: VPos,
    /// Turned 270 degrees clockwise (reads bottom to top), as a y axis label.
    pub rotated: bool,
}

/// Draws `op` into an 8-bit RGB buffer of `width` x `height` pixels, blending the text
/// colour over the background with the glyph coverage as alpha.
pub(crate) fn blend(buf: &mut [u8], width: u32, height: u32, op: &TextOp) -> Result<(), PlotError> {
    if op.text.is_empty() {
        return Ok(());
    }
    let (ix, iy) = (op.pos.0.floor(), op.pos.1.floor());
    let (fx, fy) = (op.pos.0 - ix, op.pos.1 - iy);
    // The sub-pixel part of the anchor, in the text's own frame.
    let shift = if op.rotated { (-fy, fx) } else { (fx, fy) };
    let cov = rasterize(&op.text, op.size, op.h, op.v, shift)?;
    let (w, h) = (width as i32, height as i32);
    let fg = [op.color.0, op.color.1, op.color.2];
    cov.for_each((ix as i32, iy as i32), op.rotated, |x, y, a| {
        if x >= 0 && y >= 0 && x < w && y < h {
            let k = 3 * (y as usize * width as usize + x as usize);
            for (dst, &src) in buf[k..k + 3].iter_mut().zip(&fg) {
                let v = f32::from(*dst) * (1.0 - a) + f32::from(src) * a;
                *dst = v.round().clamp(0.0, 255.0) as u8;
            }
        }
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn x_height_is_dejavus() {
        // DejaVu Sans: x-height 1120 of 2048 units per em.
        let xh = x_height(font().unwrap());
        assert!((xh - 1120.0 / 2048.0).abs() < 2.0 / 2048.0, "{xh}");
    }

    /// Column sums of a coverage buffer.
    fn columns(c: &Coverage) -> Vec<f64> {
        (0..c.w)
            .map(|i| (0..c.h).map(|j| f64::from(c.data[j * c.w + i])).sum())
            .collect()
    }

    /// The ink extent [first, last + 1) of columns with coverage above a threshold, in the
    /// anchor frame.
    fn ink_extent(c: &Coverage) -> (f64, f64) {
        let cols = columns(c);
        let first = cols.iter().position(|&s| s > 0.05).unwrap();
        let last = cols.iter().rposition(|&s| s > 0.05).unwrap();
        (
            f64::from(c.x0) + first as f64,
            f64::from(c.x0) + last as f64 + 1.0,
        )
    }

    /// The font's own outline extent of a glyph, in em: (left side bearing, right ink edge).
    fn glyph_ink_em(ch: char) -> (f64, f64) {
        let f = font().unwrap();
        let upem = f64::from(f.units_per_em().unwrap());
        let b = f.outline(f.glyph_id(ch)).unwrap().bounds;
        (f64::from(b.min.x) / upem, f64::from(b.max.x) / upem)
    }

    #[test]
    fn drawn_ink_matches_layout_width() {
        // At 100 px per em a lost side bearing is ~10 px, far outside the tolerance.
        let text = "Happroximations";
        let size = 100.0 * SIZE_PER_EM;
        let f = font().unwrap();
        let l = layout(f, text, 100.0);
        let c = rasterize(text, size, HPos::Left, VPos::Center, (0.0, 0.0)).unwrap();
        let (left, right) = ink_extent(&c);
        // Expected from the font tables directly: first glyph's left side bearing, and the
        // last glyph's right ink edge at its pen position.
        let (lsb_h, _) = glyph_ink_em('H');
        let (_, right_s) = glyph_ink_em('s');
        let last_pen = f64::from(l.glyphs.last().unwrap().position.x);
        assert!(
            (left - 100.0 * lsb_h).abs() <= 1.0,
            "left ink {left} vs {}",
            100.0 * lsb_h
        );
        assert!(
            (right - (last_pen + 100.0 * right_s)).abs() <= 1.0,
            "right ink {right} vs {}",
            last_pen + 100.0 * right_s
        );
        // The measured width is the pen position after the last advance, the number the
        // layout (legend boxes, centring) uses.
        let adv_s =
            f64::from(f.h_advance_unscaled(f.glyph_id('s'))) / f64::from(f.units_per_em().unwrap());
        assert!((l.width - (last_pen + 100.0 * adv_s)).abs() < 1e-3);
        let (w, h) = measure(text, size).unwrap();
        assert!((w - l.width).abs() < 1e-9 && (h - 100.0).abs() < 1e-9);
    }

    #[test]
    fn letter_spacing_is_uniform_at_small_sizes() {
        // A row of "l" (one vertical stem each) at 17 px per em: the ink centroids must step
        // by exactly one advance; whole-pixel truncation of pen positions shows up as
        // steps alternating between 4 and 5 px.
        let em = 17.0;
        let c = rasterize(
            "llllllllll",
            em * SIZE_PER_EM,
            HPos::Left,
            VPos::Center,
            (0.0, 0.0),
        )
        .unwrap();
        let cols = columns(&c);
        let mut centroids = vec![];
        let mut i = 0;
        while i < cols.len() {
            if cols[i] > 0.0 {
                let (mut m0, mut m1) = (0.0, 0.0);
                while i < cols.len() && cols[i] > 0.0 {
                    m0 += cols[i];
                    m1 += cols[i] * (i as f64 + 0.5);
                    i += 1;
                }
                centroids.push(m1 / m0);
            } else {
                i += 1;
            }
        }
        assert_eq!(centroids.len(), 10);
        let f = font().unwrap();
        let adv = em * f64::from(f.h_advance_unscaled(f.glyph_id('l')))
            / f64::from(f.units_per_em().unwrap());
        for d in centroids.windows(2) {
            assert!(
                (d[1] - d[0] - adv).abs() < 0.1,
                "step {} vs {adv}",
                d[1] - d[0]
            );
        }
    }

    #[test]
    fn anchors_and_rotation_place_the_box() {
        let size = 40.0 * SIZE_PER_EM;
        let (w, _) = measure("Mm", size).unwrap();
        let c = rasterize("Mm", size, HPos::Center, VPos::Center, (0.0, 0.0)).unwrap();
        let (l, r) = ink_extent(&c);
        assert!((0.5 * (l + r)).abs() < 0.15 * w, "centre {}", 0.5 * (l + r));
        // Vertically centred on the x-height: an "x" spans -0.5 ex .. +0.5 ex.
        let cx = rasterize("x", size, HPos::Center, VPos::Center, (0.0, 0.0)).unwrap();
        let ex = 40.0 * 1120.0 / 2048.0;
        let rows: Vec<usize> = (0..cx.h)
            .filter(|&j| (0..cx.w).any(|i| cx.data[j * cx.w + i] > 0.05))
            .collect();
        let top = f64::from(cx.y0) + rows[0] as f64;
        let bottom = f64::from(cx.y0) + *rows.last().unwrap() as f64 + 1.0;
        assert!(
            (top + 0.5 * ex).abs() <= 1.0 && (bottom - 0.5 * ex).abs() <= 1.0,
            "{top} {bottom}"
        );
        // Rotated by 270 degrees (reads bottom to top): the text runs along -y.
        let mut ys = vec![];
        c.for_each((100, 100), true, |_, y, _| ys.push(y));
        let (lo, hi) = (*ys.iter().min().unwrap(), *ys.iter().max().unwrap());
        assert!((f64::from(lo) - (100.0 - r)).abs() <= 1.0, "{lo} {r}");
        assert!((f64::from(hi) + 1.0 - (100.0 - l)).abs() <= 1.0, "{hi} {l}");
    }
}
