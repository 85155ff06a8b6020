//! Lazy selects: the selects of one condition form one `if` block, a temporary only one
//! side needs is computed inside that side, what both sides or the rest need stays
//! outside, and the schedule evaluates like the graph, to rounding, on either side.

use model_dsl::{emit, to_pretty_string, Cmp, ExprId, Graph, Schedule, Step, SymId, SymKind};
use quote::quote;

/// Two tire laws chosen by a parameter, like the HMMWV's `tire_law`: the first side
/// shares `sqrt(x^2 + y^2)` between both forces, the second `1 / (1 + y^2)`; `sin(x)` is
/// used by both sides and by the outputs. Returns the outputs `fx + fy`, `fx sin(x)`,
/// `fy - sin(x)`.
fn two_laws(g: &mut Graph) -> Vec<ExprId> {
    let [x, y] = ["x", "y"].map(|n| g.symbol(n, SymKind::Coord));
    let law = g.symbol("law", SymKind::Param);
    let half = g.constant(0.5);
    let one = g.int(1);
    let sin = g.sin(x);
    let [x2, y2] = [x, y].map(|v| g.powi(v, 2));
    let radius_squared = g.add2(x2, y2);
    let radius = g.sqrt(radius_squared);
    let first_x = {
        let scaled = g.mul2(x, sin);
        g.div(scaled, radius)
    };
    let first_y = g.div(y, radius);
    let damping = {
        let denominator = g.add2(one, y2);
        g.div(one, denominator)
    };
    let second_x = g.mul(&[damping, x, sin]);
    let second_y = {
        let two = g.int(2);
        g.mul(&[two, damping, y])
    };
    let fx = g.select(Cmp::Lt, law, half, first_x, second_x);
    let fy = g.select(Cmp::Lt, law, half, first_y, second_y);
    let sum = g.add2(fx, fy);
    let moment = g.mul2(fx, sin);
    let difference = g.sub(fy, sin);
    vec![sum, moment, difference]
}

/// The blocks at the top of `schedule`'s body.
fn branches(schedule: &Schedule) -> Vec<&model_dsl::Branch> {
    schedule
        .body()
        .iter()
        .filter_map(|step| match step {
            Step::Branch(branch) => Some(branch),
            Step::Let(_) => None,
        })
        .collect()
}

/// The temporaries a list of steps computes, by name (blocks' sides included).
fn computed(schedule: &Schedule, steps: &[Step]) -> Vec<String> {
    let mut names = Vec::new();
    for step in steps {
        match step {
            Step::Let(i) => names.push(schedule.temporaries()[*i].name.clone()),
            Step::Branch(branch) => {
                names.extend(computed(schedule, &branch.then));
                names.extend(computed(schedule, &branch.otherwise));
                for r in &branch.results {
                    names.push(schedule.temporaries()[r.temporary].name.clone());
                }
            }
        }
    }
    names
}

/// `schedule` evaluates like the graph, to rounding, at `x = 0.8`, `y = -1.3` and each
/// `law`.
#[track_caller]
fn assert_both_sides_agree_with_the_graph(g: &Graph, schedule: &Schedule, roots: &[ExprId]) {
    for law in [0.0, 1.0] {
        let value_of = |s: SymId| match g.symbol_info(s).name.as_str() {
            "x" => 0.8,
            "y" => -1.3,
            "law" => law,
            _ => 0.3,
        };
        assert_agrees(g, schedule, roots, value_of);
    }
}

#[test]
fn selects_of_one_condition_share_a_block_with_their_one_sided_temporaries() {
    let mut g = Graph::new();
    let roots = two_laws(&mut g);
    let schedule = Schedule::from_roots(&g, &roots);
    let blocks = branches(&schedule);
    assert_eq!(blocks.len(), 1, "one block for the condition");
    let block = blocks[0];
    assert_eq!(block.results.len(), 2, "fx and fy");
    assert_eq!(
        computed(&schedule, &block.then),
        ["t2_rsqrt"],
        "1 / sqrt(x^2 + y^2) only on the first side"
    );
    assert_eq!(
        computed(&schedule, &block.otherwise),
        ["t3_inv"],
        "1 / (1 + y^2) only on the second"
    );
    let outside = computed(&schedule, schedule.body());
    assert!(
        outside.iter().any(|n| n == "t0_sin_x") && outside.iter().any(|n| n == "t1_sq_y"),
        "sin(x) and y^2 (used by both sides) are computed before the block: {outside:?}"
    );
    let costs = schedule.costs();
    assert!(
        costs.unconditional.total() < costs.longest_path.total()
            && costs.longest_path.total() < costs.total.total(),
        "{costs}"
    );
    assert_eq!(costs.total.selects, 1, "one comparison for both selects");
    assert_both_sides_agree_with_the_graph(&g, &schedule, &roots);
}

#[test]
fn the_emitted_block_binds_the_selects_as_a_tuple() {
    let mut g = Graph::new();
    let roots = two_laws(&mut g);
    let schedule = Schedule::from_roots(&g, &roots);
    let symbol = |s| {
        let name = proc_macro2::Ident::new(&g.symbol_info(s).name, proc_macro2::Span::call_site());
        quote!(#name)
    };
    let code = emit(&schedule, &quote!(m), symbol, |_, _, v| quote!(out = #v;));
    let pretty = to_pretty_string(&code).expect("valid Rust");
    let expected = "\
fn generated() {
    let t0_sin_x: f64 = m::sin(x);
    let t1_sq_y: f64 = y * y;
    let (t4_select, t5_select) = if law < 0.5 {
        let t2_rsqrt: f64 = 1.0 / m::sqrt((x * x) + t1_sq_y);
        (x * t0_sin_x * t2_rsqrt, y * t2_rsqrt)
    } else {
        let t3_inv: f64 = 1.0 / (1.0 + t1_sq_y);
        (x * t0_sin_x * t3_inv, 2.0 * y * t3_inv)
    };
    out = t4_select + t5_select;
    out = t0_sin_x * t4_select;
    out = t5_select - t0_sin_x;
}
";
    assert_eq!(pretty, expected);
}

#[test]
fn selects_that_depend_on_each_other_through_the_rest_get_separate_blocks() {
    // s2's first side reads t = s1 + z, which the outputs read too: s1's block must be
    // complete before t, and t before s2's block
    let mut g = Graph::new();
    let [x, y, z, w] = ["x", "y", "z", "w"].map(|n| g.symbol(n, SymKind::Coord));
    let p = g.add2(x, z);
    let p2 = g.powi(p, 2);
    let s1 = g.select(Cmp::Lt, x, y, p2, w);
    let t = g.add2(s1, z);
    let q = g.sub(y, w);
    let q2 = g.powi(q, 2);
    let tq = g.mul2(t, q2);
    let s2 = g.select(Cmp::Lt, x, y, tq, z);
    let roots = [t, s2];
    let schedule = Schedule::from_roots(&g, &roots);
    let blocks = branches(&schedule);
    assert_eq!(blocks.len(), 2, "{:?}", schedule.body());
    assert!(
        matches!(&schedule.body()[1], Step::Let(i) if schedule.temporaries()[*i].node == t),
        "t between the blocks: {:?}",
        schedule.body()
    );
    for (x, y) in [(0.5, 1.5), (1.5, 0.5)] {
        let value_of = |s: SymId| match g.symbol_info(s).name.as_str() {
            "x" => x,
            "y" => y,
            "z" => 0.7,
            _ => -0.4,
        };
        assert_agrees(&g, &schedule, &roots, value_of);
    }
}

#[test]
fn a_select_inside_a_side_forms_its_own_block_there() {
    // the inner select (condition y < z) is only used on the first side of x < w, and
    // has a temporary of its own side
    let mut g = Graph::new();
    let [x, y, z, w] = ["x", "y", "z", "w"].map(|n| g.symbol(n, SymKind::Coord));
    let inner_base = g.add2(y, w);
    let inner_square = g.powi(inner_base, 2);
    let inner = g.select(Cmp::Lt, y, z, inner_square, z);
    let outer_base = g.add2(inner, x);
    let outer_square = g.powi(outer_base, 2);
    let outer = g.select(Cmp::Lt, x, w, outer_square, y);
    let roots = [outer];
    let schedule = Schedule::from_roots(&g, &roots);
    let blocks = branches(&schedule);
    assert_eq!(blocks.len(), 1);
    assert!(
        blocks[0]
            .then
            .iter()
            .any(|step| matches!(step, Step::Branch(_))),
        "the inner block is inside the outer one's first side: {:?}",
        blocks[0]
    );
    for values in [
        [0.1, 0.2, 0.3, 0.4],
        [0.1, 0.3, 0.2, 0.4],
        [0.5, 0.2, 0.3, 0.4],
    ] {
        let value_of = |s: SymId| values[s.index()];
        assert_agrees(&g, &schedule, &roots, value_of);
    }
}

#[test]
fn selects_without_one_sided_temporaries_stay_inlined() {
    let mut g = Graph::new();
    let [x, y] = ["x", "y"].map(|n| g.symbol(n, SymKind::Coord));
    let difference = g.sub(x, y);
    let select = g.select(Cmp::Gt, x, y, difference, y);
    let product = g.mul2(select, difference);
    let schedule = Schedule::from_roots(&g, &[product]);
    assert!(branches(&schedule).is_empty());
    assert_eq!(schedule.temporaries().len(), 1, "only x - y is named");
}

/// `schedule` (of `roots`) evaluates like the graph to rounding.
#[track_caller]
fn assert_agrees(
    g: &Graph,
    schedule: &Schedule,
    roots: &[ExprId],
    value_of: impl Fn(SymId) -> f64,
) {
    if let Some(wrong) = g.disagreement(roots, &value_of, &schedule.eval(&value_of)) {
        panic!("{wrong}");
    }
}
