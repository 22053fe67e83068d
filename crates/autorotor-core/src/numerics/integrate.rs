//! Fixed-step classical Runge–Kutta (RK4) over an [`OdeSystem`] (docs/theory.md §8).
//!
//! The integrator never sees any physics; buffers are allocated once, so a
//! step allocates nothing.

/// A first-order system $\dot x = f(t, x)$.
pub trait OdeSystem {
    /// Number of states, the length of `x` and `dxdt`.
    fn dim(&self) -> usize;
    /// Write the derivative $f(t, x)$ at time `t_s` (s) into `dxdt`.
    fn rhs(&self, t_s: f64, x: &[f64], dxdt: &mut [f64]);
}

/// RK4 with preallocated stage buffers.
pub struct Rk4 {
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    tmp: Vec<f64>,
}

impl Rk4 {
    /// Stage buffers for a system of `dim` states.
    pub fn new(dim: usize) -> Rk4 {
        Rk4 {
            k1: vec![0.0; dim],
            k2: vec![0.0; dim],
            k3: vec![0.0; dim],
            k4: vec![0.0; dim],
            tmp: vec![0.0; dim],
        }
    }

    /// Advance `x` from `t` to `t + h` in place.
    pub fn step<S: OdeSystem + ?Sized>(&mut self, sys: &S, t: f64, h: f64, x: &mut [f64]) {
        sys.rhs(t, x, &mut self.k1);
        self.stages_2_to_4(sys, t, h, x);
    }

    /// Advance `x` from `t` to `t + h` with the derivative at the start
    /// known (`dxdt0 = f(t, x)`, e.g. the end derivative of the previous
    /// step): three stage evaluations and no end derivative, which the
    /// caller forms itself (the simulation driver forms it together with the
    /// step's record, from one evaluation of the loads, and uses it for the
    /// Hermite interpolation of azimuth crossings and the next step).
    pub fn step_stages<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        h: f64,
        x: &mut [f64],
        dxdt0: &[f64],
    ) {
        self.k1.copy_from_slice(dxdt0);
        self.stages_2_to_4(sys, t, h, x);
    }

    fn stages_2_to_4<S: OdeSystem + ?Sized>(&mut self, sys: &S, t: f64, h: f64, x: &mut [f64]) {
        axpy(&mut self.tmp, x, 0.5 * h, &self.k1);
        sys.rhs(t + 0.5 * h, &self.tmp, &mut self.k2);
        axpy(&mut self.tmp, x, 0.5 * h, &self.k2);
        sys.rhs(t + 0.5 * h, &self.tmp, &mut self.k3);
        axpy(&mut self.tmp, x, h, &self.k3);
        sys.rhs(t + h, &self.tmp, &mut self.k4);
        let h6 = h / 6.0;
        for (((xi, a), (b, c)), d) in x
            .iter_mut()
            .zip(&self.k1)
            .zip(self.k2.iter().zip(&self.k3))
            .zip(&self.k4)
        {
            *xi += h6 * (a + 2.0 * (b + c) + d);
        }
    }
}

/// out = x + a·k
#[inline]
fn axpy(out: &mut [f64], x: &[f64], a: f64, k: &[f64]) {
    for ((o, xi), ki) in out.iter_mut().zip(x).zip(k) {
        *o = xi + a * ki;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Oscillator;
    impl OdeSystem for Oscillator {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, _t: f64, x: &[f64], d: &mut [f64]) {
            d[0] = x[1];
            d[1] = -x[0];
        }
    }

    #[test]
    fn fourth_order() {
        let err = |n: usize| {
            let mut x = [1.0, 0.0];
            let mut rk = Rk4::new(2);
            let h = 2.0 * std::f64::consts::PI / n as f64;
            for k in 0..n {
                rk.step(&Oscillator, k as f64 * h, h, &mut x);
            }
            (x[0] - 1.0).hypot(x[1])
        };
        let ratio = err(50) / err(100);
        assert!((ratio - 16.0).abs() < 0.5, "ratio {ratio}");
    }
}
