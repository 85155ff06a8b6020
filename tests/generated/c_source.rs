//! The C99 source `model!` prints (`Model::C_SOURCE`) returns bitwise what the
//! generated Rust returns: for the published and the coupled HMMWV, the bicycle, the
//! 7-DOF ride car and the template's quarter car, on random parameter sets, states and
//! inputs, for `rhs`, both Jacobians (dense and values-only), the outputs, both output
//! Jacobians and one RK4 step. The source is compiled by the machine's `cc` at
//! `-std=c99 -O2 -ffp-contract=off` with every warning an error, together with
//! `c/driver.c`, which reads the cases and prints the results as IEEE bits.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use vehicle::hmmwv::{Hmmwv14, Hmmwv14Published};
use vehicle::integrate::{rk4_step, Driven};
use vehicle::nalgebra::SVector;
use vehicle::Model;
use vehicle_dynamics::rng::Rng;

mod template {
    include!("../../templates/my-vehicle/src/model.rs");
}
mod bicycle {
    include!("../models/bicycle.rs");
}
mod oscillator {
    vehicle::model! {
        /// A mass on a spring without inputs or outputs: the C's empty arrays.
        pub Oscillator {
            param m: kg = 1.0 in 0.1..10.0;
            param k: N/m = 100.0;
            coord z: m;
            body mass in ground { mass: m, at: [0, 0, z] }
            spring s { k: k, stretch: z }
        }
    }
}

/// Random cases per model.
const CASES: usize = 40;

/// The flags of the bitwise comparison: C99, optimised, no contraction into fused
/// multiply-adds (Rust never contracts), every warning an error.
const CFLAGS: &[&str] = &[
    "-std=c99",
    "-O2",
    "-ffp-contract=off",
    "-Wall",
    "-Wextra",
    "-Wpedantic",
    "-Werror",
];

/// Writes `M`'s C source and the driver into a directory of their own and compiles them
/// with `cc`; the driver's path.
fn compile<M: Model<NX, NU, NY>, const NX: usize, const NU: usize, const NY: usize>() -> PathBuf {
    let c = M::C_SOURCE.expect("a model! model has C source");
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("c-source")
        .join(c.stem);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(format!("{}.h", c.stem)), c.header).unwrap();
    std::fs::write(dir.join(format!("{}.c", c.stem)), c.source).unwrap();
    let driver = dir.join("driver");
    let status = Command::new("cc")
        .args(CFLAGS)
        .arg(format!("-DMODEL_HEADER=\"{}.h\"", c.stem))
        .arg(format!("-DP={}", c.stem))
        .arg(format!("-DUP={}", c.stem.to_uppercase()))
        .arg(format!("-DCAMEL={}", M::NAME))
        .arg("-I")
        .arg(&dir)
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/generated/c/driver.c"
        ))
        .arg(dir.join(format!("{}.c", c.stem)))
        .args(["-lm", "-o"])
        .arg(&driver)
        .status()
        .expect("cc runs");
    assert!(status.success(), "cc failed on {}", c.stem);
    driver
}

fn hex(value: f64) -> String {
    format!("{:016x}", value.to_bits())
}

/// One random case: a parameter set near the defaults (within the declared ranges, a
/// random choice), a state and inputs in `[-1, 1]` with `offsets` added by name.
struct Case<M> {
    model: M,
    params: Vec<f64>,
    t: f64,
}

fn random_model<M: Model<NX, NU, NY> + Clone, const NX: usize, const NU: usize, const NY: usize>(
    base: &M,
    rng: &mut Rng,
) -> Case<M> {
    let mut model = base.clone();
    for info in M::PARAMS {
        let value = if info.choices.is_empty() {
            let scaled = info.default * rng.uniform(0.9, 1.1);
            scaled.clamp(info.range.min, info.range.max)
        } else {
            (rng.unit() * info.choices.len() as f64).floor()
        };
        model.set_param(info.name, value).expect("a value in range");
    }
    let params = M::PARAMS
        .iter()
        .map(|info| model.param(info.name).expect("a declared parameter"))
        .collect();
    Case {
        model,
        params,
        t: rng.uniform(0.0, 10.0),
    }
}

/// Every value the driver prints for one case, computed by the generated Rust.
fn rust_values<M: Model<NX, NU, NY>, const NX: usize, const NU: usize, const NY: usize>(
    model: &M,
    t: f64,
    x: &SVector<f64, NX>,
    u: &SVector<f64, NU>,
) -> Vec<Vec<f64>> {
    let row_major = |rows: usize, cols: usize, at: &dyn Fn(usize, usize) -> f64| {
        (0..rows)
            .flat_map(|i| (0..cols).map(move |j| (i, j)))
            .map(|(i, j)| at(i, j))
            .collect::<Vec<f64>>()
    };
    let jx = model.jacobian_x(t, x, u);
    let ju = model.jacobian_u(t, x, u);
    let yx = model.output_jacobian_x(t, x, u);
    let yu = model.output_jacobian_u(t, x, u);
    let values = |sparsity: &[(usize, usize)], at: &dyn Fn(usize, usize) -> f64| {
        let mut entries = sparsity.to_vec();
        entries.sort();
        entries.iter().map(|&(i, j)| at(i, j)).collect::<Vec<f64>>()
    };
    vec![
        model.rhs(t, x, u).iter().copied().collect(),
        row_major(NX, NX, &|i, j| jx[(i, j)]),
        values(M::JACOBIAN_X_SPARSITY, &|i, j| jx[(i, j)]),
        row_major(NX, NU, &|i, j| ju[(i, j)]),
        values(M::JACOBIAN_U_SPARSITY, &|i, j| ju[(i, j)]),
        model.outputs(t, x, u).iter().copied().collect(),
        row_major(NY, NX, &|i, j| yx[(i, j)]),
        row_major(NY, NU, &|i, j| yu[(i, j)]),
        rk4_step(&Driven::new(model, u), t, x, 1e-3)
            .iter()
            .copied()
            .collect(),
    ]
}

/// The C source of `base` against its Rust on [`CASES`] random cases; `offsets` moves
/// named states away from zero (a running vehicle).
fn check<M: Model<NX, NU, NY> + Clone, const NX: usize, const NU: usize, const NY: usize>(
    base: M,
    offsets: &[(&str, f64)],
    seed: u64,
) {
    let driver = compile::<M, NX, NU, NY>();
    let mut rng = Rng::new(seed);
    let mut input = format!("{CASES}\n");
    let mut expected = Vec::new();
    for index in 0..CASES {
        let case = random_model(&base, &mut rng);
        // every fourth case at rest in what is not offset, with zero inputs: the ties
        // of selects, `sign`, `min` and `max` at zero
        let at_rest = index % 4 == 3;
        let x = SVector::<f64, NX>::from_fn(|i, _| {
            let offset = offsets
                .iter()
                .find(|(name, _)| *name == M::STATE_NAMES[i])
                .map_or(0.0, |(_, offset)| *offset);
            offset + if at_rest { 0.0 } else { rng.uniform(-1.0, 1.0) }
        });
        let u =
            SVector::<f64, NU>::from_fn(|_, _| if at_rest { 0.0 } else { rng.uniform(-1.0, 1.0) });
        let words: Vec<String> = case
            .params
            .iter()
            .chain(x.iter())
            .chain(u.iter())
            .chain([case.t].iter())
            .map(|&v| hex(v))
            .collect();
        let _ = writeln!(input, "{}", words.join(" "));
        expected.push(rust_values(&case.model, case.t, &x, &u));
    }
    let mut child = Command::new(&driver)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("the driver runs");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let output = child.wait_with_output().unwrap();
    assert!(output.status.success(), "the driver of {} failed", M::NAME);
    let text = String::from_utf8(output.stdout).unwrap();
    let mut lines = text.lines();
    let names = [
        "rhs",
        "jacobian_x",
        "jacobian_x_values",
        "jacobian_u",
        "jacobian_u_values",
        "outputs",
        "output_jacobian_x",
        "output_jacobian_u",
        "rk4_step",
    ];
    let (mut compared, mut finite) = (0usize, 0usize);
    for (case, rust) in expected.iter().enumerate() {
        assert_eq!(
            lines.next(),
            Some("-1"),
            "{} case {case}: init refused",
            M::NAME
        );
        for (name, rust) in names.iter().zip(rust) {
            let c: Vec<f64> = lines
                .next()
                .unwrap_or_default()
                .split_whitespace()
                .map(|w| f64::from_bits(u64::from_str_radix(w, 16).unwrap()))
                .collect();
            assert_eq!(c.len(), rust.len(), "{} {name}: length", M::NAME);
            for (k, (&c, &r)) in c.iter().zip(rust).enumerate() {
                let same = c.to_bits() == r.to_bits() || (c.is_nan() && r.is_nan());
                assert!(
                    same,
                    "{} case {case} {name}[{k}]: C {c:e} ({}) vs Rust {r:e} ({})",
                    M::NAME,
                    hex(c),
                    hex(r)
                );
                compared += 1;
                finite += usize::from(r.is_finite());
            }
        }
    }
    assert!(
        finite * 100 >= compared * 99,
        "{}: only {finite} of {compared} values finite, the cases test little",
        M::NAME
    );
}

#[test]
fn published_hmmwv_c_equals_rust_bitwise() {
    check(Hmmwv14Published::default(), &[("vx", 20.0)], 1);
}

#[test]
fn coupled_hmmwv_c_equals_rust_bitwise() {
    check(Hmmwv14::default(), &[("vx", 20.0)], 2);
}

#[test]
fn bicycle_c_equals_rust_bitwise() {
    check(bicycle::Bicycle::default(), &[("vx", 20.0)], 3);
}

#[test]
fn ride7_c_equals_rust_bitwise() {
    check(super::models::Ride7::default(), &[], 4);
}

#[test]
fn a_model_without_inputs_and_outputs_compiles_and_equals_rust_bitwise() {
    check(oscillator::Oscillator::default(), &[], 6);
}

#[test]
fn template_c_equals_rust_bitwise() {
    check(template::MyQuarterCar::default(), &[], 5);
}

#[test]
fn table_car_c_equals_rust_bitwise() {
    check(super::models::TableCar::default(), &[], 7);
}

#[test]
fn first_order_states_c_equals_rust_bitwise() {
    check(super::models::LagCar::default(), &[], 8);
}
