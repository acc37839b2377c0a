//! HPM for forced vibration (eqs 19-31).
