//! Special functions: complete elliptic integrals and Jacobi elliptic functions.
