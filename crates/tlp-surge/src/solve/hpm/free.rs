//! HPM for free vibration (eqs 5-18).
