//! Figures for tlp-surge: SVG and PNG with a bundled font (no system fonts).
