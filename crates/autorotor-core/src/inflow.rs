//! Uniform induced velocity by Glauert momentum theory (equations.md §6).
//!
//! $v_i$ is positive **down** the shaft (opposing positive thrust). With the
//! hub-relative air velocity in-plane $u = V\cos\alpha_s - lq$ and axial
//! $w = V\sin\alpha_s$ (up through the disk),
//! $$T = 2\rho A\,v_i V',\qquad V' = \sqrt{u^2 + (w-v_i)^2}.$$
//! The sign of $T$ is kept: negative thrust (a pushover) gives upwash $v_i<0$.
//!
//! Models:
//! - **Pitt–Peters** lag state (default): $\frac{4R}{3\pi}\dot v_i = \frac{T}{2\rho A} - v_iV'$,
//!   with the instantaneous blade-element thrust; its steady state is Glauert.
//! - **Quasi-static**: Glauert solved between time steps with the thrust
//!   averaged over the last 1/b revolution (no algebraic loop).
//! - **Prescribed**: a constant $v_i$ (oracle tests, the paper's λ-given cases).
//!
//! The Newton iteration of §6 on $f(v) = vV'(v) - T/(2\rho A)$, with
//! $f'(v) = [u^2 + (w-v)(w-2v)]/V'$, is safeguarded by a bracket so that it
//! also converges where $f'$ changes sign (near-vertical descent, outside
//! momentum theory: flagged by [`momentum_theory_valid`]).

use crate::roots::{brent, RootError};

/// Inflow model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InflowModel {
    /// Nonlinear Pitt–Peters uniform-mode lag (state $v_i$).
    PittPeters,
    /// Glauert with the thrust averaged over the last 1/b revolution.
    QuasiStatic,
    /// Fixed induced velocity, m/s (positive down).
    Prescribed { induced_velocity_m_s: f64 },
}

/// Hub-relative free-stream components seen by the momentum theory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiskFlow {
    /// In-plane component $u = V\cos\alpha_s - lq$, m/s.
    pub in_plane_m_s: f64,
    /// Axial component up through the disk $w = V\sin\alpha_s$, m/s.
    pub axial_up_m_s: f64,
}

impl DiskFlow {
    /// Resultant velocity at the disk $V' = \sqrt{u^2 + (w - v_i)^2}$, m/s.
    #[inline]
    pub fn resultant_m_s(&self, induced_m_s: f64) -> f64 {
        let w = self.axial_up_m_s - induced_m_s;
        (self.in_plane_m_s * self.in_plane_m_s + w * w).sqrt()
    }

    /// Glauert residual $f(v) = vV'(v) - T/(2\rho A)$, m²/s².
    #[inline]
    pub fn glauert_residual(&self, induced_m_s: f64, thrust_per_2rho_a: f64) -> f64 {
        induced_m_s * self.resultant_m_s(induced_m_s) - thrust_per_2rho_a
    }

    /// $df/dv = [u^2 + (w-v)(w-2v)]/V'$ (the Pitt–Peters mass-flow velocity).
    #[inline]
    pub fn glauert_slope(&self, induced_m_s: f64) -> f64 {
        let vp = self.resultant_m_s(induced_m_s);
        if vp == 0.0 {
            // Hover with no induced velocity: f ≈ v|v|, slope 0 at v = 0.
            return 0.0;
        }
        let (u, w, v) = (self.in_plane_m_s, self.axial_up_m_s, induced_m_s);
        (u * u + (w - v) * (w - 2.0 * v)) / vp
    }
}

/// Whether momentum theory has a unique root: $u^2 > w^2/8$
/// (shaft angle below about 70.5°) or non-positive thrust with $w \ge 0$.
pub fn momentum_theory_valid(flow: &DiskFlow, thrust_n: f64) -> bool {
    let (u, w) = (flow.in_plane_m_s, flow.axial_up_m_s);
    u * u > w * w / 8.0 || (thrust_n <= 0.0 && w >= 0.0)
}

/// Solve Glauert's relation for $v_i$ given the thrust: safeguarded Newton from
/// `guess_m_s`, falling back to Brent on an expanding bracket.
pub fn solve_glauert(
    flow: &DiskFlow,
    thrust_per_2rho_a: f64,
    guess_m_s: f64,
) -> Result<f64, RootError> {
    let f = |v: f64| flow.glauert_residual(v, thrust_per_2rho_a);
    let scale = flow.in_plane_m_s.abs() + flow.axial_up_m_s.abs() + thrust_per_2rho_a.abs().sqrt();
    if scale == 0.0 {
        return Ok(0.0);
    }
    let tol = 1e-13 * scale;
    // Newton, accepted only while it reduces |f|.
    let mut v = if guess_m_s.is_finite() {
        guess_m_s
    } else {
        0.0
    };
    let mut fv = f(v);
    for _ in 0..30 {
        if fv.abs() <= 1e-14 * scale * scale {
            return Ok(v);
        }
        let d = flow.glauert_slope(v);
        if d <= 0.0 {
            break;
        }
        let v_new = v - fv / d;
        let f_new = f(v_new);
        if f_new.abs() >= fv.abs() {
            break;
        }
        let converged = (v_new - v).abs() <= tol;
        v = v_new;
        fv = f_new;
        if converged {
            return Ok(v);
        }
    }
    // f(v) ~ v|v| for large |v|: expand a bracket around v and use Brent.
    let mut step = scale.max(1e-6);
    let (mut lo, mut hi) = (v - step, v + step);
    for _ in 0..200 {
        if f(lo) <= 0.0 && f(hi) >= 0.0 {
            break;
        }
        step *= 2.0;
        if f(lo) > 0.0 {
            lo -= step;
        }
        if f(hi) < 0.0 {
            hi += step;
        }
    }
    brent(f, lo, hi, tol, 200).map(|r| r.x)
}

/// Time derivative of $v_i$ in the Pitt–Peters model, m/s².
#[inline]
pub fn pitt_peters_rate(
    flow: &DiskFlow,
    induced_m_s: f64,
    thrust_per_2rho_a: f64,
    radius_m: f64,
) -> f64 {
    -flow.glauert_residual(induced_m_s, thrust_per_2rho_a) * 3.0 * std::f64::consts::PI
        / (4.0 * radius_m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hover_and_forward_flight() {
        // Hover: v = sqrt(T/(2ρA)).
        let hover = DiskFlow {
            in_plane_m_s: 0.0,
            axial_up_m_s: 0.0,
        };
        let v = solve_glauert(&hover, 100.0, 0.0).unwrap();
        assert!((v - 10.0).abs() < 1e-10);
        // High speed: v ≈ T/(2ρA V).
        let fast = DiskFlow {
            in_plane_m_s: 100.0,
            axial_up_m_s: 0.0,
        };
        let v = solve_glauert(&fast, 50.0, 3.0).unwrap();
        assert!(fast.glauert_residual(v, 50.0).abs() < 1e-10);
        assert!((v - 0.5).abs() < 1e-3);
        // Negative thrust gives upwash.
        let v = solve_glauert(&fast, -50.0, 0.0).unwrap();
        assert!(v < 0.0 && fast.glauert_residual(v, -50.0).abs() < 1e-10);
    }

    #[test]
    fn autogyro_upflow_unique_root() {
        let flow = DiskFlow {
            in_plane_m_s: 36.4,
            axial_up_m_s: 2.54,
        };
        assert!(momentum_theory_valid(&flow, 13_000.0));
        for guess in [-50.0, 0.0, 1.0, 80.0] {
            let v = solve_glauert(&flow, 13_000.0 / (2.0 * 1.225 * 65.67), guess).unwrap();
            assert!(
                flow.glauert_residual(v, 13_000.0 / (2.0 * 1.225 * 65.67))
                    .abs()
                    < 1e-9
            );
        }
    }
}
