//! Integration tests of autorotor-core: one binary, one module per tier.

mod support;

mod airfoils;
mod equilibria;
mod extension;
mod harmonic_inflow;
mod hub;
mod lagrangian;
mod lift;
mod map;
mod oracles;
mod pca2;
mod pilot;
mod properties;
mod safety;
mod sanity;
mod teeter;
mod yawed;

/// Counts heap allocations per thread, to prove the step loop allocates nothing.
mod alloc_count {
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::cell::Cell;

    thread_local! {
        static COUNT: Cell<usize> = const { Cell::new(0) };
    }

    pub struct Counting;

    // SAFETY: forwards to the system allocator; only counts.
    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            let _ = COUNT.try_with(|c| c.set(c.get() + 1));
            unsafe { System.alloc(layout) }
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            unsafe { System.dealloc(ptr, layout) }
        }
    }

    /// Allocations made so far by the calling thread.
    pub fn allocations() -> usize {
        COUNT.try_with(|c| c.get()).unwrap_or(0)
    }
}

#[global_allocator]
static ALLOCATOR: alloc_count::Counting = alloc_count::Counting;

/// The performance requirement: no allocation in the step loop. A run
/// twice as long (twice the steps) makes exactly as many allocations, for each
/// inflow model.
#[test]
fn step_loop_does_not_allocate() {
    use autorotor_core::inflow::InflowModel;
    use autorotor_core::model::units::{deg_to_rad, rpm_to_rad_s};
    use autorotor_core::rotor_system::{Maneuver, ModelOptions};
    use autorotor_core::simulate::*;
    for inflow in [InflowModel::PittPeters, InflowModel::QuasiStatic] {
        let model = support::prototype_model(ModelOptions {
            inflow,
            ..ModelOptions::default()
        });
        let man = Maneuver::steady(deg_to_rad(4.0), 36.48, deg_to_rad(6.0));
        let om0 = rpm_to_rad_s(380.0);
        let init = InitialConditions::uniform(3, om0, 0.06);
        let count = |duration: f64| {
            let spec = SimulationSpec::for_rotor_speed(duration, om0);
            let before = alloc_count::allocations();
            let s = simulate(&model, &man, &init, &spec, &mut NullRecorder).unwrap();
            (alloc_count::allocations() - before, s.steps)
        };
        let (short, n1) = count(0.2);
        let (long, n2) = count(0.4);
        assert!(n2 > n1 + 100);
        assert_eq!(
            short, long,
            "{inflow:?}: {short} allocations for {n1} steps, {long} for {n2}"
        );
    }
}
