use autorotor_core::airfoil::*;
use autorotor_core::fastmath;
use std::hint::black_box;
fn main() {
    let n = 10_000_000;
    let ys: Vec<f64> = (0..1000)
        .map(|i| ((i as f64) * 0.37).sin() * 20.0)
        .collect();
    let xs: Vec<f64> = (0..1000)
        .map(|i| 100.0 + ((i as f64) * 0.71).cos() * 80.0)
        .collect();
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    for k in 0..n {
        let i = k % 1000;
        acc += fastmath::atan2(black_box(ys[i]), black_box(xs[i]));
    }
    println!(
        "fast atan2 {:.2} ns ({acc})",
        t.elapsed().as_nanos() as f64 / n as f64
    );
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    for k in 0..n {
        let i = k % 1000;
        acc += black_box(ys[i]).atan2(black_box(xs[i]));
    }
    println!(
        "libm atan2 {:.2} ns ({acc})",
        t.elapsed().as_nanos() as f64 / n as f64
    );
    let t = std::time::Instant::now();
    let mut out = [0.0f64; 1000];
    for _ in 0..n / 1000 {
        for i in 0..1000 {
            out[i] = fastmath::atan2_branchless(ys[i], xs[i]);
        }
        black_box(&out);
    }
    println!(
        "branchless atan2 (vector loop) {:.2} ns",
        t.elapsed().as_nanos() as f64 / n as f64
    );
    let p = ParametricAirfoil::default();
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    for k in 0..n {
        let i = k % 1000;
        let a = AngleOfAttack {
            rad: ys[i] * 0.01,
            sin_pitch: 0.1,
            cos_pitch: 0.99,
            u_t: xs[i],
            u_p: ys[i],
            u: 100.0,
        };
        acc += p.coefficients_at(black_box(&a)).cl;
    }
    println!(
        "parametric {:.2} ns ({acc})",
        t.elapsed().as_nanos() as f64 / n as f64
    );
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    for k in 0..n {
        let i = k % 1000;
        acc += black_box(ys[i] * ys[i] + xs[i] * xs[i]).sqrt();
    }
    println!(
        "sqrt {:.2} ns ({acc})",
        t.elapsed().as_nanos() as f64 / n as f64
    );
}
#[allow(dead_code)]
fn chunk() {}
