//! Colours: a fixed, colour-blind-friendly colour per method name.

/// An opaque sRGB colour, 8 bits per channel.
///
/// ```
/// use tlp_surge_plot::Color;
/// let c = Color(0, 114, 178);
/// assert_eq!(c.to_hex(), "#0072B2");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Color(pub u8, pub u8, pub u8);

impl Color {
    /// Black, used for the exact (reference) solution.
    pub const BLACK: Color = Color(0, 0, 0);
    /// The dark grey used for markers, axes and frames.
    pub const DARK_GREY: Color = Color(80, 80, 80);

    /// The colour as `#RRGGBB` (upper-case hexadecimal).
    pub fn to_hex(self) -> String {
        format!("#{:02X}{:02X}{:02X}", self.0, self.1, self.2)
    }

    pub(crate) fn rgb(self) -> plotters::style::RGBColor {
        plotters::style::RGBColor(self.0, self.1, self.2)
    }
}

/// The colours of the known methods, as `(method name, colour)`.
///
/// Based on the Okabe & Ito (2008) colour-blind-safe palette, extended with three colours of
/// Paul Tol's "muted" scheme (indigo, wine, olive) for the methods beyond its seven
/// non-yellow colours. Yellow is left out: 2 px lines in yellow are unreadable on white.
pub const METHOD_COLORS: [(&str, Color); 10] = [
    ("exact", Color(0, 0, 0)),          // black: the reference solution
    ("hpm", Color(213, 94, 0)),         // Okabe-Ito vermillion
    ("he", Color(0, 114, 178)),         // Okabe-Ito blue
    ("lindstedt", Color(0, 158, 115)),  // Okabe-Ito bluish green
    ("linear", Color(204, 121, 167)),   // Okabe-Ito reddish purple
    ("heun", Color(230, 159, 0)),       // Okabe-Ito orange
    ("rk4", Color(86, 180, 233)),       // Okabe-Ito sky blue
    ("dop853", Color(51, 34, 136)),     // Tol muted indigo
    ("symplectic", Color(136, 34, 85)), // Tol muted wine
    ("paper", Color(153, 153, 51)),     // Tol muted olive: values printed in the paper
];

/// The fallback palette for unknown method names (Paul Tol's "bright" scheme without its
/// yellow and grey, darkened slightly where needed for contrast on white).
pub const FALLBACK_COLORS: [Color; 5] = [
    Color(68, 119, 170),  // blue
    Color(238, 102, 119), // red
    Color(34, 136, 51),   // green
    Color(102, 204, 238), // cyan
    Color(170, 51, 119),  // purple
];

/// The fixed colour of a method, the same in every figure.
///
/// The name is matched case-insensitively after trimming white space against
/// [`METHOD_COLORS`]: `"exact"`, `"hpm"`, `"he"`, `"lindstedt"`, `"linear"`, `"heun"`, `"rk4"`,
/// `"dop853"`, `"symplectic"`, `"paper"` (values printed in the paper). Any other name gets a
/// colour of [`FALLBACK_COLORS`] chosen by a fixed hash (FNV-1a) of the normalised name, so
/// an unknown name also gets the same colour in every figure and every run.
///
/// ```
/// use tlp_surge_plot::{method_color, Color};
/// assert_eq!(method_color("exact"), Color(0, 0, 0));
/// assert_eq!(method_color(" RK4 "), method_color("rk4"));
/// assert_eq!(method_color("my-method"), method_color("My-Method"));
/// ```
pub fn method_color(method: &str) -> Color {
    let name = method.trim().to_ascii_lowercase();
    if let Some((_, c)) = METHOD_COLORS.iter().find(|(m, _)| *m == name) {
        return *c;
    }
    // FNV-1a, 64 bit: fixed across platforms, runs and compiler versions.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in name.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    FALLBACK_COLORS[(h % FALLBACK_COLORS.len() as u64) as usize]
}
