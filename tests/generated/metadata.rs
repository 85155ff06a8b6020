//! What every generated model says about itself: the parameter table with its ranges
//! and choices (and the refusals of `set_param`), the units and docs of states, inputs
//! and outputs, the exact output Jacobians (against central differences and their
//! declared sparsity), the declaration's hash, and the same model behind `DynModel`.

use vehicle::hmmwv::Hmmwv14Published;
use vehicle::meta::{ParamError, Range};
use vehicle::nalgebra::{SMatrix, SVector};
use vehicle::{DynModel, Model, SizeError};

vehicle::model! {
    /// Two carts on springs, pushed by a force, with a law switch and an output that
    /// feeds the input through.
    pub TwoCarts {
        index cart in [front, rear];

        /// Cart mass.
        param m[cart]: kg = [10.0, 12.0] in 1.0..100.0;
        /// Coupling spring.
        param k: N/m = 400.0 in 10.0..10000.0;
        /// Cubic stiffening of the coupling spring.
        param k3: N/m^3 = 2000.0 in 0.0..1000000.0;
        /// Damping of each cart to ground.
        param c: N*s/m = 3.0 in 0.0..;
        /// How the coupling acts: a linear or a stiffening spring.
        param law: choice { linear, cubic } = linear;

        /// Push on the front cart.
        input push: N;

        /// Cart position.
        coord x[cart]: m;

        point p[cart] in ground at [x[cart], 0, 0];
        body carts[cart] in ground { mass: m[cart], at: [x[cart], 0, 0] }
        let gap = x[front] - x[rear];
        let coupling = if law < 0.5 { k * gap } else { k * gap + k3 * gap.powi(3) };
        force push_front at p[front] in ground = [push - coupling, 0, 0];
        force pull_rear at p[rear] in ground = [coupling, 0, 0];
        damper ground_damper[cart] { c: c, stretch: x[cart] }

        /// Acceleration of the front cart (feeds the push through).
        output front_accel = der(x_front_dot);
        /// Force in the coupling.
        output coupling_force = coupling;
        /// Speed difference.
        output closing_speed = x_dot[front] - x_dot[rear];
    }
}

const NX: usize = 4;
const NU: usize = 1;
const NY: usize = 3;

fn state() -> (SVector<f64, NX>, SVector<f64, NU>) {
    (
        SVector::from([0.12, -0.05, 0.7, -0.3]),
        SVector::from([25.0]),
    )
}

#[test]
fn the_parameter_table_holds_every_declared_range_and_choice() {
    let table = TwoCarts::PARAMS;
    let names: Vec<&str> = table.iter().map(|p| p.name).collect();
    assert_eq!(names, ["m_front", "m_rear", "k", "k3", "c", "law"]);
    assert_eq!(
        table[0].range,
        Range {
            min: 1.0,
            max: 100.0
        }
    );
    assert_eq!((table[1].default, table[1].unit), (12.0, "kg"));
    assert_eq!(table[1].doc, "Cart mass.");
    assert_eq!(table[4].range.min, 0.0);
    assert_eq!(table[4].range.max, f64::INFINITY);
    assert_eq!(table[5].choices, ["linear", "cubic"]);
    assert_eq!((table[5].default, table[5].unit), (0.0, "1"));
    for row in table {
        assert_eq!(row.check(row.default), Ok(()), "{}", row.name);
    }
}

#[test]
fn set_param_refuses_what_the_table_does_not_allow_and_changes_nothing() {
    let mut model = TwoCarts::default();
    let before = model.clone();
    assert_eq!(model.set_param("mass", 1.0), Err(ParamError::Unknown));
    for (name, value) in [
        ("k", 5.0),
        ("k", f64::NAN),
        ("c", -1.0),
        ("law", 0.5),
        ("law", 2.0),
    ] {
        let refused = model.set_param(name, value).expect_err(name);
        assert_eq!(refused.param().map(|p| p.name), Some(name));
    }
    assert_eq!(model, before);
    let message = model.set_param("k", 5.0).unwrap_err().to_string();
    assert_eq!(message, "`k` = 5 is outside its range [10, 10000] N/m");
    // a value that is allowed is taken, and the cached invariants follow it
    model.set_param("law", 1.0).unwrap();
    model.set_param("k", 800.0).unwrap();
    let (x, u) = state();
    let mut fresh = TwoCarts::default();
    fresh.update_params(|p| {
        p.law = 1.0;
        p.k = 800.0;
    });
    assert_eq!(model.rhs(0.0, &x, &u), fresh.rhs(0.0, &x, &u));
    assert_eq!(Model::param(&model, "k"), Some(800.0));
}

#[test]
fn names_units_and_docs_come_from_the_declaration() {
    assert_eq!(
        TwoCarts::STATE_NAMES,
        ["x_front", "x_rear", "x_front_dot", "x_rear_dot"]
    );
    assert_eq!(TwoCarts::STATE_DOCS[0], "Cart position.");
    assert_eq!(TwoCarts::INPUT_DOCS, ["Push on the front cart."]);
    assert_eq!(TwoCarts::OUTPUT_UNITS, ["m/s^2", "N", "m/s"]);
    assert_eq!(TwoCarts::OUTPUT_DOCS[1], "Force in the coupling.");
    let hmmwv_units = <Hmmwv14Published as Model<
        { Hmmwv14Published::NX },
        { Hmmwv14Published::NU },
        { Hmmwv14Published::NY },
    >>::OUTPUT_UNITS;
    let yaw_rate = Hmmwv14Published::OUT_YAW_RATE;
    assert_eq!(hmmwv_units[yaw_rate], "rad/s");
    assert_eq!(
        hmmwv_units[Hmmwv14Published::OUT_TIRE_LOAD_FL],
        "N",
        "{hmmwv_units:?}"
    );
}

/// Central differences of the outputs along `x` (or `u`), step scaled per entry.
fn output_differences<const N: usize>(
    model: &TwoCarts,
    x: &SVector<f64, NX>,
    u: &SVector<f64, NU>,
    along_x: bool,
) -> SMatrix<f64, NY, N> {
    let mut res = SMatrix::<f64, NY, N>::zeros();
    for j in 0..N {
        let (mut xp, mut xm, mut up, mut um) = (*x, *x, *u, *u);
        let base = if along_x { x[j] } else { u[j] };
        let h = 1e-6 * (1.0 + base.abs());
        if along_x {
            xp[j] += h;
            xm[j] -= h;
        } else {
            up[j] += h;
            um[j] -= h;
        }
        let column = (model.outputs(0.0, &xp, &up) - model.outputs(0.0, &xm, &um)) / (2.0 * h);
        res.set_column(j, &column);
    }
    res
}

#[test]
fn indexed_items_get_arrays_of_their_indices() {
    assert_eq!(
        TwoCarts::IDX_X,
        [TwoCarts::IDX_X_FRONT, TwoCarts::IDX_X_REAR]
    );
    assert_eq!(
        TwoCarts::IDX_X_DOT,
        [TwoCarts::IDX_X_FRONT_DOT, TwoCarts::IDX_X_REAR_DOT]
    );
    type H = Hmmwv14Published;
    assert_eq!(
        H::IDX_ZU,
        [H::IDX_ZU_FL, H::IDX_ZU_FR, H::IDX_ZU_RL, H::IDX_ZU_RR]
    );
    assert_eq!(H::IDX_OMEGA[3], H::IDX_OMEGA_RR);
    assert_eq!(
        H::IN_ROAD,
        [H::IN_ROAD_FL, H::IN_ROAD_FR, H::IN_ROAD_RL, H::IN_ROAD_RR]
    );
    assert_eq!(H::OUT_TIRE_LOAD[1], H::OUT_TIRE_LOAD_FR);
}

#[test]
fn output_jacobians_are_exact_and_match_their_sparsity() {
    for law in [0.0, 1.0] {
        let mut model = TwoCarts::default();
        model.set_param("law", law).unwrap();
        let (x, u) = state();
        let cx = model.output_jacobian_x(0.0, &x, &u);
        let du = model.output_jacobian_u(0.0, &x, &u);
        let cx_fd: SMatrix<f64, NY, NX> = output_differences(&model, &x, &u, true);
        let du_fd: SMatrix<f64, NY, NU> = output_differences(&model, &x, &u, false);
        approx::assert_relative_eq!(cx, cx_fd, epsilon = 1e-6, max_relative = 1e-7);
        approx::assert_relative_eq!(du, du_fd, epsilon = 1e-6, max_relative = 1e-7);
        // the push feeds through to the front acceleration only
        assert_eq!(
            TwoCarts::OUTPUT_JACOBIAN_U_SPARSITY,
            &[(TwoCarts::OUT_FRONT_ACCEL, TwoCarts::IN_PUSH)]
        );
        assert_eq!(du[(0, 0)], 1.0 / 10.0);
        for (i, j) in (0..NY).flat_map(|i| (0..NX).map(move |j| (i, j))) {
            if !TwoCarts::OUTPUT_JACOBIAN_X_SPARSITY.contains(&(i, j)) {
                assert_eq!(cx[(i, j)], 0.0, "({i}, {j})");
            }
        }
        let ju = model.jacobian_u(0.0, &x, &u);
        for i in 0..NX {
            let listed = TwoCarts::JACOBIAN_U_SPARSITY.contains(&(i, 0));
            assert_eq!(listed, ju[(i, 0)] != 0.0, "row {i}");
        }
    }
}

#[test]
fn the_source_hash_names_the_declaration() {
    assert_eq!(
        TwoCarts::SOURCE_HASH,
        vehicle::meta::source_hash(TwoCarts::SOURCE)
    );
    assert_ne!(
        TwoCarts::SOURCE_HASH,
        <Hmmwv14Published as Model<
            { Hmmwv14Published::NX },
            { Hmmwv14Published::NU },
            { Hmmwv14Published::NY },
        >>::SOURCE_HASH
    );
    assert!(!TwoCarts::GENERATOR_VERSION.is_empty());
}

#[test]
fn the_dyn_view_reaches_every_function_row_major() {
    let mut model = TwoCarts::default();
    let dynamic: &mut dyn DynModel = &mut model;
    assert_eq!((dynamic.nx(), dynamic.nu(), dynamic.ny()), (NX, NU, NY));
    assert_eq!(dynamic.name(), "TwoCarts");
    assert_eq!(dynamic.output_units()[1], "N");
    assert_eq!(dynamic.param_table().len(), 6);
    assert!(matches!(
        dynamic.set_param_value("k", -1.0),
        Err(ParamError::OutOfRange { .. })
    ));
    dynamic.set_param_value("k", 900.0).unwrap();
    assert_eq!(dynamic.param_value("k"), Some(900.0));

    let (x, u) = state();
    let mut rhs = [0.0; NX];
    dynamic
        .rhs_into(0.0, x.as_slice(), u.as_slice(), &mut rhs)
        .unwrap();
    let mut jacobian = [0.0; NX * NX];
    dynamic
        .jacobian_x_into(0.0, x.as_slice(), u.as_slice(), &mut jacobian)
        .unwrap();
    let mut c = [0.0; NY * NX];
    dynamic
        .output_jacobian_x_into(0.0, x.as_slice(), u.as_slice(), &mut c)
        .unwrap();
    assert_eq!(
        dynamic.rhs_into(0.0, &[0.0; 3], u.as_slice(), &mut rhs),
        Err(SizeError {
            argument: "x",
            expected: NX,
            found: 3
        })
    );

    let generic = model.rhs(0.0, &x, &u);
    assert_eq!(rhs.as_slice(), generic.as_slice());
    let exact = model.jacobian_x(0.0, &x, &u);
    let exact_c = model.output_jacobian_x(0.0, &x, &u);
    for (i, j) in (0..NX).flat_map(|i| (0..NX).map(move |j| (i, j))) {
        assert_eq!(jacobian[i * NX + j], exact[(i, j)]);
    }
    for (i, j) in (0..NY).flat_map(|i| (0..NX).map(move |j| (i, j))) {
        assert_eq!(c[i * NX + j], exact_c[(i, j)]);
    }
}

#[test]
fn the_hmmwv_declares_a_physical_range_for_every_parameter() {
    let table = <Hmmwv14Published as Model<
        { Hmmwv14Published::NX },
        { Hmmwv14Published::NU },
        { Hmmwv14Published::NY },
    >>::PARAMS;
    for row in table {
        assert!(
            row.range.min.is_finite() && row.range.max.is_finite(),
            "`{}` has the range {}",
            row.name,
            row.range
        );
        assert_eq!(row.check(row.default), Ok(()), "{}", row.name);
    }
    let mut model = Hmmwv14Published::default();
    for (name, value) in [
        ("ms", -2000.0),
        ("ms", 1e100),
        ("kt", 0.0),
        ("steering_ratio", 1e-9),
        ("speed_guard", 1e9),
        ("tire_law", 0.3),
        ("tire_law", -7.0),
        ("tire_law", 42.0),
    ] {
        assert!(model.set_param(name, value).is_err(), "{name} = {value}");
    }
    let law = table.iter().find(|p| p.name == "tire_law").unwrap();
    assert_eq!(law.parse_value("dugoff"), Ok(1.0));
}
