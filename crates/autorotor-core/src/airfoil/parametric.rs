//! Parametric 360° section (the fallback when no table is given).
//!
//! Attached flow, $|\alpha|\le\alpha_{stall}$:
//! $c_l = a\\,\alpha$, $c_d = c_{d0} + c_{d1}|\alpha| + c_{d2}\alpha^2$.
//! Beyond stall, flat plate (normal force $c_n = c_{d,90}\sin\alpha$):
//! $c_l = c_{d,90}\sin\alpha\cos\alpha$, $c_d = c_{d0} + c_{d,90}\sin^2\alpha$,
//! which also covers reverse flow ($|\alpha|\to\pi$). No moment ($c_m = 0$).
//!
//! The defaults are the NACA 0015-like section of docs/theory.md §12:
//! $a = 5.73$/rad, stall at 0.26 rad, $c_d = 0.0087 - 0.0216|\alpha| + 0.4\alpha^2$.
//! The lift drop at stall is a discontinuity, as in that reference model.

use super::{AngleOfAttack, ChunkAngles, Coefficients};
use crate::aero::CHUNK;
use crate::model::units::wrap_pi;

/// Linear lift, quadratic drag polar, flat plate beyond stall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParametricAirfoil {
    /// Lift-curve slope, 1/rad.
    pub lift_slope_per_rad: f64,
    /// Stall angle, rad (positive; symmetric section).
    pub stall_rad: f64,
    /// Drag polar: constant term.
    pub cd0: f64,
    /// Drag polar: coefficient of |α| (1/rad).
    pub cd1_per_rad: f64,
    /// Drag polar: coefficient of α² (1/rad²).
    pub cd2_per_rad2: f64,
    /// Flat-plate drag coefficient broadside (α = 90°).
    pub cd90: f64,
}

impl Default for ParametricAirfoil {
    fn default() -> Self {
        ParametricAirfoil {
            lift_slope_per_rad: 5.73,
            stall_rad: 0.26,
            cd0: 0.0087,
            cd1_per_rad: -0.0216,
            cd2_per_rad2: 0.4,
            cd90: 2.0,
        }
    }
}

impl ParametricAirfoil {
    /// Coefficients at any finite angle of attack.
    pub fn coefficients(&self, alpha_rad: f64) -> Coefficients {
        self.coefficients_at(&AngleOfAttack::new(alpha_rad))
    }

    /// Coefficients with sin α, cos α supplied.
    #[inline]
    pub fn coefficients_at(&self, alpha: &AngleOfAttack) -> Coefficients {
        let (cl, cd) = self.lift_drag(wrap_pi(alpha.rad), || alpha.sin_cos());
        Coefficients { cl, cd, cm: 0.0 }
    }

    /// Lift and drag coefficients of a chunk of blade elements: what
    /// [`ParametricAirfoil::coefficients_at`] gives each.
    #[inline(always)]
    pub(crate) fn coefficients_chunk(
        &self,
        alpha: &ChunkAngles,
        cl: &mut [f64; CHUNK],
        cd: &mut [f64; CHUNK],
    ) {
        let wrapped = alpha.wrapped_rad();
        for j in 0..CHUNK {
            (cl[j], cd[j]) = self.lift_drag(wrapped[j], || (alpha.sin[j], alpha.cos[j]));
        }
    }

    /// The polar (the module's formulas): $(c_l, c_d)$ at α wrapped into
    /// (−π, π], with `sin_cos` giving sin α and cos α for the flat plate
    /// beyond stall. Both regimes are cheap and free of side effects, so the
    /// chunk loop can form both and select (it vectorises).
    #[inline(always)]
    fn lift_drag(&self, a: f64, sin_cos: impl FnOnce() -> (f64, f64)) -> (f64, f64) {
        let abs_a = a.abs();
        if abs_a <= self.stall_rad {
            (
                self.lift_slope_per_rad * a,
                self.cd0 + self.cd1_per_rad * abs_a + self.cd2_per_rad2 * a * a,
            )
        } else {
            let (s, c) = sin_cos();
            (self.cd90 * s * c, self.cd0 + self.cd90 * s * s)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn attached_post_stall_and_reverse() {
        let p = ParametricAirfoil::default();
        let c = p.coefficients(0.1);
        assert!((c.cl - 0.573).abs() < 1e-12);
        assert!((c.cd - (0.0087 - 0.00216 + 0.004)).abs() < 1e-12);
        let c90 = p.coefficients(PI / 2.0);
        assert!(c90.cl.abs() < 1e-12 && (c90.cd - 2.0087).abs() < 1e-12);
        // Symmetric: cl odd, cd even, continuous across the ±180° seam.
        for a in [0.05, 0.3, 1.0, 2.0, 3.1] {
            let (cp, cn) = (p.coefficients(a), p.coefficients(-a));
            assert!((cp.cl + cn.cl).abs() < 1e-12 && (cp.cd - cn.cd).abs() < 1e-12);
        }
        let (l, r) = (p.coefficients(PI - 1e-9), p.coefficients(-PI + 1e-9));
        assert!((l.cl - r.cl).abs() < 1e-8 && (l.cd - r.cd).abs() < 1e-8);
    }
}
