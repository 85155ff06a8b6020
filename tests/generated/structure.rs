//! The structural facts behind the generated HMMWV's speed (its allocation-freedom is
//! `tests/allocation.rs`): the generated `jacobian_x` computes exactly the entries of its
//! sparsity pattern (an entry known to be zero is never computed: the values-only form
//! never writes it, the dense form clears the matrix once), and the operation counts after common-subexpression elimination
//! (written, and done on every call) stay below committed bounds, so that an engine
//! change that loses sharing or computes both tire laws again fails here before it
//! shows in a benchmark.

use std::collections::BTreeSet;
use std::sync::OnceLock;

use model_dsl::generate::{figures, model_items, Runtime, Surface};
use model_dsl::{Derivation, Method};
use quote::quote;
use vehicle::hmmwv::study::{NU, NX, NY};
use vehicle::hmmwv::Hmmwv14Published;
use vehicle::Model;

type Hmmwv = Hmmwv14Published;

/// Committed upper bounds of the operation counts (calls included) per function, a
/// little above the counts reached (rhs 762, jacobian_x 2816, jacobian_u 1672 with the
/// four road-friction inputs, outputs 650 for the 35 outputs, with the ride outputs:
/// pitch and roll accelerations, suspension travel per corner, and the tire channels),
/// parameter invariants hoisted into the cache. These
/// are the operations the code is written with, both sides of every `tire_law` branch
/// included: a loss of sharing makes the code longer whichever side a call takes, so it
/// shows here. Most of the Jacobians' sharing is that of factor pairs and common
/// factors of sums (`model_dsl::factor_sharing`): without them, jacobian_x is 5258.
const RHS_BOUND: u64 = 780;
const JACOBIAN_X_BOUND: u64 = 2880;
const JACOBIAN_U_BOUND: u64 = 1710;
const OUTPUTS_BOUND: u64 = 670;

/// Committed upper bounds of the operations every call performs, outside every branch
/// (reached: rhs 446, jacobian_x 822, jacobian_u 584, outputs 334). The tire laws are
/// computed only on the side of `tire_law < 0.5` a call takes; a schedule that computed
/// a law's temporaries before the branch again (rhs about 850) fails here. (A factor
/// pair that products on both sides share is computed before the branch: jacobian_u
/// does 20 more operations outside its branches than without factor sharing, and 500
/// fewer on its longest path.)
const RHS_UNCONDITIONAL_BOUND: u64 = 460;
const JACOBIAN_X_UNCONDITIONAL_BOUND: u64 = 840;
const JACOBIAN_U_UNCONDITIONAL_BOUND: u64 = 600;
const OUTPUTS_UNCONDITIONAL_BOUND: u64 = 345;

/// The run-time derivation of the published HMMWV's declaration, shared by the tests.
pub(crate) fn derivation() -> &'static Derivation {
    static DERIVATION: OnceLock<Derivation> = OnceLock::new();
    DERIVATION.get_or_init(|| {
        let source = <Hmmwv as Model<NX, NU, NY>>::SOURCE;
        let parsed = model_syntax::parse_model_text(source).expect("the model parses");
        model_dsl::derive(&parsed.model, Method::Kane).expect("the model derives")
    })
}

/// The generated code of the model, pretty-printed.
fn generated_code() -> String {
    let surface = Surface {
        ident: quote::format_ident!("Hmmwv14Published"),
        vis: quote!(pub),
        attrs: quote!(),
        source: String::new(),
    };
    let runtime = Runtime {
        path: quote!(::vehicle),
    };
    let items = model_items(derivation(), &surface, &runtime);
    model_dsl::to_pretty_string(&items).expect("the generated code is valid Rust")
}

/// The lines of the body of function `name` in `code`.
fn body<'c>(code: &'c str, name: &str) -> impl Iterator<Item = &'c str> {
    let signature = format!("fn {name}(");
    let mut lines = code.lines().skip_while(move |line| {
        let line = line.trim();
        !line
            .strip_prefix("pub ")
            .unwrap_or(line)
            .starts_with(&signature)
    });
    let first = lines
        .next()
        .unwrap_or_else(|| panic!("no `fn {name}` in the generated code"));
    // the body ends where the next item at the same indentation starts
    let indent = &first[..first.len() - first.trim_start().len()];
    let next_item = format!("{indent}fn ");
    lines.take_while(move |line| !line.starts_with(&next_item))
}

/// The `(row, column)` entries that the dense `jacobian_x` and `jacobian_x_into` assign (through `jacobian_x_pattern`), `res[(i, j)]`.
fn assigned_entries(code: &str) -> BTreeSet<(usize, usize)> {
    body(code, "jacobian_x_pattern")
        .filter_map(|line| line.trim().strip_prefix("res[("))
        .map(|rest| {
            let index = rest.split(")]").next().expect("an index");
            let (row, column) = index.split_once(", ").expect("a (row, column) pair");
            (
                row.parse().expect("a row"),
                column.parse().expect("a column"),
            )
        })
        .collect()
}

/// The positions in the pattern that `jacobian_x_values` assigns, `values[k]`.
fn assigned_values(code: &str) -> BTreeSet<usize> {
    body(code, "jacobian_x_values")
        .filter_map(|line| line.trim().strip_prefix("values["))
        .map(|rest| {
            rest.split(']')
                .next()
                .expect("a position")
                .parse()
                .expect("a number")
        })
        .collect()
}

#[test]
fn jacobian_x_computes_exactly_its_sparsity_pattern() {
    let code = generated_code();
    let pattern: Vec<(usize, usize)> = <Hmmwv as Model<NX, NU, NY>>::JACOBIAN_X_SPARSITY.to_vec();
    let entries: BTreeSet<(usize, usize)> = pattern.iter().copied().collect();
    assert_eq!(
        entries.len(),
        pattern.len(),
        "the pattern names each entry once"
    );
    assert_eq!(
        assigned_entries(&code),
        entries,
        "dense: assigned entries against the pattern"
    );
    assert_eq!(
        assigned_values(&code),
        (0..pattern.len()).collect(),
        "values only: one value per entry of the pattern, nothing else"
    );
    assert!(
        pattern.len() < NX * NX / 2,
        "the pattern is sparse: {} of {} entries",
        pattern.len(),
        NX * NX
    );
}

#[test]
fn operation_counts_stay_below_their_bounds() {
    let counts = figures(derivation());
    let unconditional = &counts.unconditional;
    for (function, count, bound) in [
        ("rhs", &counts.rhs, RHS_BOUND),
        ("jacobian_x", &counts.jacobian_x, JACOBIAN_X_BOUND),
        ("jacobian_u", &counts.jacobian_u, JACOBIAN_U_BOUND),
        ("outputs", &counts.outputs, OUTPUTS_BOUND),
        (
            "rhs unconditionally",
            &unconditional.rhs,
            RHS_UNCONDITIONAL_BOUND,
        ),
        (
            "jacobian_x unconditionally",
            &unconditional.jacobian_x,
            JACOBIAN_X_UNCONDITIONAL_BOUND,
        ),
        (
            "jacobian_u unconditionally",
            &unconditional.jacobian_u,
            JACOBIAN_U_UNCONDITIONAL_BOUND,
        ),
        (
            "outputs unconditionally",
            &unconditional.outputs,
            OUTPUTS_UNCONDITIONAL_BOUND,
        ),
    ] {
        assert!(
            count.total() <= bound,
            "{function}: {count} (bound {bound})"
        );
    }
}
