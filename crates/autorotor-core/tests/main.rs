//! Integration tests of autorotor-core: one binary, one module per tier.

mod support;

mod oracles;
mod properties;
mod lagrangian;
mod sanity;
