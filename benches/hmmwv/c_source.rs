//! The generated C (`Model::C_SOURCE`) beside the generated Rust, in the same run:
//! `rhs` and `jacobian_x` of the published HMMWV at the evaluation point. The C is
//! compiled here by `$CC` (default `cc`) `-std=c99 -O2 -ffp-contract=off
//! -fno-math-errno` into a shared library and
//! called through a function pointer (libloading); the Rust is the inlined `Model`
//! call on a model behind `black_box` (as the C's is behind a pointer, so that neither
//! reads its parameters once for all calls). Both return bitwise the same values
//! (checked before timing), so the ratio is the cost of the same operations in the two
//! compilers. Besides criterion's figures, the fastest of alternating batches of each
//! is printed: on a shared machine the least disturbed comparison.

use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use criterion::Criterion;
use libloading::{Library, Symbol};
use vehicle::Model;
use vehicle_dynamics::reference::model_order::{Hmmwv, NX};

use crate::setting::evaluation_point;

/// `<stem>_rhs`, `<stem>_jacobian_x`: model, t, x, u, result.
type Evaluate = unsafe extern "C" fn(*const u8, f64, *const f64, *const f64, *mut f64);

/// Compiles the model's C source with a shim that initialises one model with the
/// declared parameters; the shared library's path.
fn compile(dir: &Path) -> PathBuf {
    let c = Hmmwv::C_SOURCE.expect("a model! model has C source");
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(dir.join(format!("{}.h", c.stem)), c.header).unwrap();
    std::fs::write(dir.join(format!("{}.c", c.stem)), c.source).unwrap();
    let shim = format!(
        "#include \"{0}.h\"\nstatic {1}Model model;\nconst void *bench_model(void) {{\n    (void){0}_init(&model, &{0}_default_params);\n    return &model;\n}}\n",
        c.stem,
        Hmmwv::NAME
    );
    std::fs::write(dir.join("shim.c"), shim).unwrap();
    let library = dir.join("libmodel.so");
    let compiler = std::env::var("CC").unwrap_or_else(|_| "cc".to_owned());
    // -fno-math-errno: sqrt of a negative number need not set errno, so the compiler
    // need not guard each sqrt with a call for that case (the values are the same)
    let status = Command::new(&compiler)
        .args(["-std=c99", "-O2", "-ffp-contract=off", "-fno-math-errno"])
        .args(["-fPIC", "-shared", "-o"])
        .arg(&library)
        .arg(dir.join(format!("{}.c", c.stem)))
        .arg(dir.join("shim.c"))
        .arg("-lm")
        .status()
        .expect("the C compiler runs");
    assert!(status.success(), "{compiler} failed");
    library
}

/// Calls per timed batch of [`paired_ratio`], and batches of each.
const BATCH: u32 = 2_000;
const ROUNDS: u32 = 300;

/// The fastest batch of `c` over the fastest batch of `rust`, the two alternating batch
/// by batch: on a shared machine the minimum is the least disturbed estimate, and
/// alternating exposes both to the same load.
fn paired_ratio(mut rust: impl FnMut(), mut c: impl FnMut()) -> (f64, f64) {
    let time = |f: &mut dyn FnMut()| {
        let start = Instant::now();
        for _ in 0..BATCH {
            f();
        }
        start.elapsed().as_secs_f64() / f64::from(BATCH)
    };
    let (mut best_rust, mut best_c) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..ROUNDS {
        best_rust = best_rust.min(time(&mut rust));
        best_c = best_c.min(time(&mut c));
    }
    (best_rust, best_c)
}

pub fn bench(c: &mut Criterion) {
    let stem = Hmmwv::C_SOURCE.expect("C source").stem;
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("bench-c-source");
    // SAFETY: the library was just compiled from the generated source and the shim; its
    // functions have the signatures the header declares
    let library = unsafe { Library::new(compile(&dir)) }.expect("the C model loads");
    let (model_ptr, rhs, jacobian_x) = unsafe {
        let model: Symbol<unsafe extern "C" fn() -> *const u8> =
            library.get(b"bench_model").unwrap();
        let rhs: Symbol<Evaluate> = library.get(format!("{stem}_rhs").as_bytes()).unwrap();
        let jacobian_x: Symbol<Evaluate> = library
            .get(format!("{stem}_jacobian_x").as_bytes())
            .unwrap();
        (model(), *rhs, *jacobian_x)
    };
    let model = Hmmwv::default();
    let (x, u) = evaluation_point();
    let call = |f: Evaluate, out: &mut [f64], x: &[f64], u: &[f64]| {
        // SAFETY: the lengths are the model's NX, NU and NX (or NX · NX)
        unsafe { f(model_ptr, 0.0, x.as_ptr(), u.as_ptr(), out.as_mut_ptr()) }
    };
    let mut dx = [0.0; NX];
    let mut jac = vec![0.0; NX * NX];
    call(rhs, &mut dx, x.as_slice(), u.as_slice());
    call(jacobian_x, &mut jac, x.as_slice(), u.as_slice());
    let rust_rhs = model.rhs(0.0, &x, &u);
    let rust_jac = model.jacobian_x(0.0, &x, &u);
    assert!(dx
        .iter()
        .zip(rust_rhs.iter())
        .all(|(a, b)| a.to_bits() == b.to_bits()));
    let row_major = (0..NX).flat_map(|i| (0..NX).map(move |j| (i, j)));
    assert!(row_major
        .zip(&jac)
        .all(|((i, j), v)| v.to_bits() == rust_jac[(i, j)].to_bits()));

    let (rust, c_time) = paired_ratio(
        || {
            black_box(black_box(&model).rhs(0.0, black_box(&x), black_box(&u)));
        },
        || {
            call(
                rhs,
                black_box(&mut dx),
                black_box(x.as_slice()),
                black_box(u.as_slice()),
            )
        },
    );
    eprintln!(
        "rhs, fastest of {ROUNDS} alternating batches: Rust {:.1} ns, C {:.1} ns, C/Rust {:.3}",
        rust * 1e9,
        c_time * 1e9,
        c_time / rust
    );
    let (rust, c_time) = paired_ratio(
        || {
            black_box(black_box(&model).jacobian_x(0.0, black_box(&x), black_box(&u)));
        },
        || {
            call(
                jacobian_x,
                black_box(&mut jac),
                black_box(x.as_slice()),
                black_box(u.as_slice()),
            )
        },
    );
    eprintln!(
        "jacobian_x, fastest of {ROUNDS} alternating batches: Rust {:.1} ns, C {:.1} ns, C/Rust {:.3}",
        rust * 1e9,
        c_time * 1e9,
        c_time / rust
    );

    let mut group = c.benchmark_group("c-source");
    group.bench_function("rhs/Rust", |b| {
        b.iter(|| black_box(&model).rhs(0.0, black_box(&x), black_box(&u)))
    });
    group.bench_function("rhs/C", |b| {
        b.iter(|| {
            call(
                rhs,
                black_box(&mut dx),
                black_box(x.as_slice()),
                black_box(u.as_slice()),
            );
            dx[0]
        })
    });
    group.bench_function("jacobian_x/Rust", |b| {
        b.iter(|| black_box(&model).jacobian_x(0.0, black_box(&x), black_box(&u)))
    });
    group.bench_function("jacobian_x/C", |b| {
        b.iter(|| {
            call(
                jacobian_x,
                black_box(&mut jac),
                black_box(x.as_slice()),
                black_box(u.as_slice()),
            );
            jac[0]
        })
    });
    group.finish();
}
