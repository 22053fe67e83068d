//! Fixed-step classical Runge–Kutta (RK4) over an [`OdeSystem`] (equations.md §8).
//!
//! The integrator never sees any physics; buffers are allocated once, so a
//! step allocates nothing.

/// A first-order system $\dot x = f(t, x)$.
pub trait OdeSystem {
    fn dim(&self) -> usize;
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

    /// As [`Rk4::step`], with the derivative at the start already known
    /// (`dxdt0 = f(t, x)`, e.g. the end derivative of the previous step), so a
    /// step costs three new evaluations; on return `dxdt0` holds f(t + h, x).
    pub fn step_known_start<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        h: f64,
        x: &mut [f64],
        dxdt0: &mut [f64],
    ) {
        self.k1.copy_from_slice(dxdt0);
        self.stages_2_to_4(sys, t, h, x);
        sys.rhs(t + h, x, dxdt0);
    }

    fn stages_2_to_4<S: OdeSystem + ?Sized>(&mut self, sys: &S, t: f64, h: f64, x: &mut [f64]) {
        let n = x.len();
        for i in 0..n {
            self.tmp[i] = x[i] + 0.5 * h * self.k1[i];
        }
        sys.rhs(t + 0.5 * h, &self.tmp, &mut self.k2);
        for i in 0..n {
            self.tmp[i] = x[i] + 0.5 * h * self.k2[i];
        }
        sys.rhs(t + 0.5 * h, &self.tmp, &mut self.k3);
        for i in 0..n {
            self.tmp[i] = x[i] + h * self.k3[i];
        }
        sys.rhs(t + h, &self.tmp, &mut self.k4);
        let h6 = h / 6.0;
        for i in 0..n {
            x[i] += h6 * (self.k1[i] + 2.0 * (self.k2[i] + self.k3[i]) + self.k4[i]);
        }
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
