//! Generated models never allocate: a counting global allocator (a wrapper around
//! `System`) sees no allocation while `rhs`, the Jacobians and the outputs of the
//! quarter car and of the 28-state HMMWV model run. In its own test binary because the
//! global allocator is the whole binary's.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::hint::black_box;

use vehicle::hmmwv::Hmmwv14Published;
use vehicle::nalgebra::SVector;
use vehicle::Model;

/// `System`, counting the allocations (and reallocations) of each thread.
struct Counting;

thread_local! {
    /// Allocations made by this thread: other threads (the test harness's) do not count.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    ALLOCATIONS.with(|n| n.set(n.get() + 1));
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

// SAFETY: every call is forwarded unchanged to `System`.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

include!("models/quarter_car.rs");

/// Allocations made by the four functions and the two parameter sensitivities of `model`
/// at a fixed state (the sensitivities into a buffer on the stack).
fn allocations_of<M, const NX: usize, const NU: usize, const NY: usize>(model: &M) -> usize
where
    M: Model<NX, NU, NY>,
{
    let x = SVector::<f64, NX>::from_fn(|i, _| 0.01 * (i as f64 + 1.0));
    let u = SVector::<f64, NU>::from_fn(|i, _| 0.1 * (i as f64 + 1.0));
    let before = allocations();
    black_box(model.rhs(0.0, black_box(&x), black_box(&u)));
    black_box(model.jacobian_x(0.0, black_box(&x), black_box(&u)));
    black_box(model.jacobian_u(0.0, black_box(&x), black_box(&u)));
    black_box(model.outputs(0.0, black_box(&x), black_box(&u)));
    let mut sensitivities = [0.0; 64 * 64];
    let n = M::PARAMS.len();
    assert!(
        NX.max(NY) * n <= sensitivities.len(),
        "the buffer holds the sensitivities"
    );
    let res = &mut sensitivities[..NX * n];
    black_box(model.jacobian_p(0.0, black_box(&x), black_box(&u), res)).expect("NX × NP");
    let res = &mut sensitivities[..NY * n];
    black_box(model.output_jacobian_p(0.0, black_box(&x), black_box(&u), res)).expect("NY × NP");
    allocations() - before
}

#[test]
fn generated_models_do_not_allocate() {
    let quarter_car = QuarterCar::default();
    let hmmwv = Hmmwv14Published::default();
    // The counter must see allocations at all.
    let before = allocations();
    black_box(vec![1u8; 16]);
    assert!(allocations() > before);
    assert_eq!(allocations_of(&quarter_car), 0, "quarter car");
    assert_eq!(allocations_of(&hmmwv), 0, "HMMWV");
    let mut values = [0.0; Hmmwv14Published::JACOBIAN_X_NNZ];
    let (x, u) = (SVector::from_element(0.1), SVector::from_element(0.01));
    let before = allocations();
    hmmwv.jacobian_x_values(0.0, &x, &u, &mut values);
    black_box(&values);
    assert_eq!(allocations() - before, 0, "HMMWV jacobian_x_values");
}
