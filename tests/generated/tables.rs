//! `table` items in generated code: the lookups equal an independent implementation of
//! linear, PCHIP (SciPy's `PchipInterpolator` algorithm) and bilinear interpolation with
//! the declared extrapolation, the Jacobians carry each segment's exact slope (the right
//! segment's at a breakpoint), and values replaced at run time take effect.

use vehicle::nalgebra::SVector;
use vehicle::Model;
use vehicle_dynamics::rng::Rng;

use super::models::TableCar;

const NX: usize = TableCar::NX;
const NU: usize = TableCar::NU;

const SPRING_S: [f64; 4] = [-0.1, 0.0, 0.08, 0.1];
const SPRING_F: [f64; 4] = [-3000.0, 0.0, 1600.0, 4000.0];
const DAMPER_V: [f64; 7] = [-1.0, -0.3, -0.1, 0.0, 0.1, 0.3, 1.0];
const DAMPER_F: [f64; 7] = [-2400.0, -1200.0, -600.0, 0.0, 900.0, 1800.0, 3600.0];
const MAP_S: [f64; 3] = [-0.1, 0.0, 0.1];
const MAP_V: [f64; 2] = [-0.5, 0.5];
const MAP: [[f64; 2]; 3] = [[1.0, 2.0], [3.0, 5.0], [4.0, 9.0]];

/// The segment of `x` (a breakpoint belongs to the segment on its right), clamped to
/// the end segments.
fn segment(b: &[f64], x: f64) -> usize {
    let right = b.iter().filter(|&&bk| bk <= x).count();
    right.clamp(1, b.len() - 1) - 1
}

/// Linear interpolation, `linear` below and `hold` above (the spring's declaration):
/// value and slope.
fn spring(x: f64) -> (f64, f64) {
    let (b, y) = (&SPRING_S, &SPRING_F);
    if x >= b[3] {
        return (y[3], 0.0);
    }
    let k = segment(b, x);
    let slope = (y[k + 1] - y[k]) / (b[k + 1] - b[k]);
    (y[k] + slope * (x - b[k]), slope)
}

/// SciPy's PCHIP slopes (`PchipInterpolator._find_derivatives`).
fn pchip_slopes(b: &[f64], y: &[f64]) -> Vec<f64> {
    let n = b.len();
    let h: Vec<f64> = (0..n - 1).map(|k| b[k + 1] - b[k]).collect();
    let m: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
    let mut d = vec![0.0; n];
    for k in 1..n - 1 {
        if m[k - 1].signum() != m[k].signum() || m[k - 1] == 0.0 || m[k] == 0.0 {
            continue;
        }
        let (w1, w2) = (2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]);
        d[k] = (w1 + w2) / (w1 / m[k - 1] + w2 / m[k]);
    }
    let edge = |h0: f64, h1: f64, m0: f64, m1: f64| {
        let d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
        if d.signum() != m0.signum() {
            0.0
        } else if m0.signum() != m1.signum() && d.abs() > 3.0 * m0.abs() {
            3.0 * m0
        } else {
            d
        }
    };
    d[0] = edge(h[0], h[1], m[0], m[1]);
    d[n - 1] = edge(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
    d
}

/// PCHIP with `linear` at both ends (the damper's declaration): value and slope.
fn damper(x: f64, y: &[f64]) -> (f64, f64) {
    let b = &DAMPER_V;
    let d = pchip_slopes(b, y);
    let n = b.len();
    if x < b[0] {
        return (y[0] + d[0] * (x - b[0]), d[0]);
    }
    if x >= b[n - 1] {
        return (y[n - 1] + d[n - 1] * (x - b[n - 1]), d[n - 1]);
    }
    let k = segment(b, x);
    let h = b[k + 1] - b[k];
    let t = (x - b[k]) / h;
    let (h00, h10, h01, h11) = (
        2.0 * t.powi(3) - 3.0 * t.powi(2) + 1.0,
        t.powi(3) - 2.0 * t.powi(2) + t,
        -2.0 * t.powi(3) + 3.0 * t.powi(2),
        t.powi(3) - t.powi(2),
    );
    let value = h00 * y[k] + h10 * h * d[k] + h01 * y[k + 1] + h11 * h * d[k + 1];
    let (dh00, dh10, dh01, dh11) = (
        6.0 * t * t - 6.0 * t,
        3.0 * t * t - 4.0 * t + 1.0,
        -6.0 * t * t + 6.0 * t,
        3.0 * t * t - 2.0 * t,
    );
    let slope = (dh00 * y[k] + dh01 * y[k + 1]) / h + dh10 * d[k] + dh11 * d[k + 1];
    (value, slope)
}

/// Bilinear with the map's extrapolation: stretch `hold` below, `linear` above; rate
/// `linear` below, `hold` above. Value and the slopes along both arguments.
fn map(s: f64, v: f64) -> (f64, f64, f64) {
    let (se, s_held) = if s < MAP_S[0] {
        (MAP_S[0], true)
    } else {
        (s, false)
    };
    let (ve, v_held) = if v >= MAP_V[1] {
        (MAP_V[1], true)
    } else {
        (v, false)
    };
    let (i, j) = (segment(&MAP_S, se), segment(&MAP_V, ve));
    let (hs, hv) = (MAP_S[i + 1] - MAP_S[i], MAP_V[j + 1] - MAP_V[j]);
    let (p, q) = ((se - MAP_S[i]) / hs, (ve - MAP_V[j]) / hv);
    let (v00, v10, v01, v11) = (MAP[i][j], MAP[i + 1][j], MAP[i][j + 1], MAP[i + 1][j + 1]);
    let value =
        v00 * (1.0 - p) * (1.0 - q) + v10 * p * (1.0 - q) + v01 * (1.0 - p) * q + v11 * p * q;
    let ds = ((v10 - v00) * (1.0 - q) + (v11 - v01) * q) / hs;
    let dv = ((v01 - v00) * (1.0 - p) + (v11 - v10) * p) / hv;
    (
        value,
        if s_held { 0.0 } else { ds },
        if v_held { 0.0 } else { dv },
    )
}

/// A state with the given stretch `zs - zu` and stretch rate (exactly: the wheel at
/// rest at 0).
fn state(stretch: f64, rate: f64) -> SVector<f64, NX> {
    let mut x = SVector::<f64, NX>::zeros();
    x[TableCar::IDX_ZS] = stretch;
    x[TableCar::IDX_ZS_DOT] = rate;
    x
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

/// Stretches and rates over every segment and beyond both ends, with the breakpoints
/// themselves.
fn arguments(rng: &mut Rng) -> Vec<(f64, f64)> {
    let mut res: Vec<(f64, f64)> = (0..400)
        .map(|_| (rng.uniform(-0.2, 0.2), rng.uniform(-1.5, 1.5)))
        .collect();
    res.extend(SPRING_S.iter().map(|&s| (s, 0.05)));
    res.extend(DAMPER_V.iter().map(|&v| (0.01, v)));
    res.extend(
        MAP_S
            .iter()
            .flat_map(|&s| MAP_V.iter().map(move |&v| (s, v))),
    );
    res
}

#[test]
fn lookups_and_their_slopes_equal_an_independent_interpolation() {
    let model = TableCar::default();
    let u = SVector::<f64, NU>::zeros();
    let mut rng = Rng::new(19);
    for (s, v) in arguments(&mut rng) {
        let x = state(s, v);
        let y = model.outputs(0.0, &x, &u);
        let dy = model.output_jacobian_x(0.0, &x, &u);
        let (spring_force, spring_slope) = spring(s);
        let (damper_force, damper_slope) = damper(v, &DAMPER_F);
        let (map_value, map_ds, map_dv) = map(s, v);
        let checks = [
            ("spring", y[TableCar::OUT_SPRING_FORCE], spring_force),
            (
                "spring slope",
                dy[(TableCar::OUT_SPRING_FORCE, TableCar::IDX_ZS)],
                spring_slope,
            ),
            ("damper", y[TableCar::OUT_DAMPER_FORCE], damper_force),
            (
                "damper slope",
                dy[(TableCar::OUT_DAMPER_FORCE, TableCar::IDX_ZS_DOT)],
                damper_slope,
            ),
            ("map", y[TableCar::OUT_MAP], map_value),
            (
                "map slope s",
                dy[(TableCar::OUT_MAP, TableCar::IDX_ZS)],
                map_ds,
            ),
            (
                "map slope v",
                dy[(TableCar::OUT_MAP, TableCar::IDX_ZS_DOT)],
                map_dv,
            ),
        ];
        for (what, generated, expected) in checks {
            assert!(
                close(generated, expected),
                "{what} at stretch {s}, rate {v}: generated {generated}, expected {expected}"
            );
        }
    }
}

#[test]
fn the_pchip_curve_is_continuous_with_its_slope_at_the_breakpoints() {
    let model = TableCar::default();
    let u = SVector::<f64, NU>::zeros();
    let eps = 1e-7;
    for &b in &DAMPER_V {
        let value = |v: f64| model.outputs(0.0, &state(0.0, v), &u)[TableCar::OUT_DAMPER_FORCE];
        let slope = |v: f64| {
            model.output_jacobian_x(0.0, &state(0.0, v), &u)
                [(TableCar::OUT_DAMPER_FORCE, TableCar::IDX_ZS_DOT)]
        };
        assert!(
            (value(b - eps) - value(b + eps)).abs() < 1e-6 * 3600.0,
            "value jumps at {b}"
        );
        assert!(
            (slope(b - eps) - slope(b)).abs() < 1e-3 * slope(b).abs().max(1.0),
            "slope jumps at {b}"
        );
    }
}

#[test]
fn a_linear_table_has_the_right_segments_slope_at_a_breakpoint() {
    let model = TableCar::default();
    let u = SVector::<f64, NU>::zeros();
    let slope = |s: f64| {
        model.output_jacobian_x(0.0, &state(s, 0.0), &u)
            [(TableCar::OUT_SPRING_FORCE, TableCar::IDX_ZS)]
    };
    // 0 → 0.08: 20 000 N/m; 0.08 → 0.1: 120 000 N/m; held above 0.1
    assert!(close(slope(0.0), 20_000.0));
    assert!(close(slope(0.08), 120_000.0));
    assert!(close(slope(0.1), 0.0));
    assert!(close(slope(-0.1), 30_000.0));
    assert!(
        close(slope(-0.5), 30_000.0),
        "linear below the first breakpoint"
    );
}

#[test]
fn table_values_are_parameters_replaced_at_run_time() {
    let mut model = TableCar::default();
    let names: Vec<&str> = TableCar::PARAMS
        .iter()
        .map(|p| p.name)
        .filter(|n| n.starts_with("damper_curve_"))
        .collect();
    assert_eq!(names.len(), DAMPER_F.len(), "one parameter per value");
    let info = TableCar::PARAMS
        .iter()
        .find(|p| p.name == "damper_curve_6")
        .unwrap();
    assert_eq!((info.unit, info.default), ("N", 3600.0));
    let stiffer: Vec<f64> = DAMPER_F.iter().map(|f| 1.5 * f).collect();
    for (k, value) in stiffer.iter().enumerate() {
        model
            .set_param(&format!("damper_curve_{k}"), *value)
            .unwrap();
    }
    assert!(
        model.set_param("damper_curve_7", 1.0).is_err(),
        "the table keeps its size"
    );
    let u = SVector::<f64, NU>::zeros();
    for v in [-1.2, -0.2, 0.05, 0.7, 1.4] {
        let x = state(0.0, v);
        let generated = model.outputs(0.0, &x, &u)[TableCar::OUT_DAMPER_FORCE];
        let slope = model.output_jacobian_x(0.0, &x, &u)
            [(TableCar::OUT_DAMPER_FORCE, TableCar::IDX_ZS_DOT)];
        let (force, expected_slope) = damper(v, &stiffer);
        assert!(close(generated, force), "at {v}: {generated} vs {force}");
        assert!(
            close(slope, expected_slope),
            "slope at {v}: {slope} vs {expected_slope}"
        );
    }
}

#[test]
fn the_equations_use_the_tables() {
    let model = TableCar::default();
    let u = SVector::<f64, NU>::zeros();
    let (s, v) = (0.09, 0.2);
    let x = state(s, v);
    let rhs = model.rhs(0.0, &x, &u);
    let tension = spring(s).0 + damper(v, &DAMPER_F).0;
    let ms = model.params().ms;
    assert!(
        close(rhs[TableCar::IDX_ZS_DOT], -tension / ms - 0.0),
        "{}",
        rhs[TableCar::IDX_ZS_DOT]
    );
}
