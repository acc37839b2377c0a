//! Comparison tables and export.
