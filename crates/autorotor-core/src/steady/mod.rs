//! Steady analyses of a rotor held at its inputs at t = 0: the periodic trim
//! at a fixed rotor speed ([`trim`]); the net-torque curve, its equilibria,
//! their stability, the hump speed and what a released rotor does
//! ([`equilibria`]); the input at which the free autorotation carries a
//! given lift, e.g. the aircraft's weight ([`lift`]); equilibria over the shaft angle ([`map`]).
//! Each searches a range of rotor speeds, a [`SpeedRange`] ([`speeds`]).

pub mod equilibria;
pub mod lift;
pub mod map;
pub mod speeds;
pub mod trim;

pub use speeds::{SpeedRange, SpeedRangeError};
