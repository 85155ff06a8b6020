//! Printers for people: infix text, LaTeX and Markdown.

use model_dsl::{to_latex, to_markdown, to_text, Cmp, Equation, ExprId, Graph, Num, SymKind};

/// `(text, latex)` of `expr`.
fn both(g: &Graph, expr: ExprId) -> (String, String) {
    (to_text(g, expr), to_latex(g, expr))
}

#[test]
fn sums_products_and_fractions() {
    let mut g = Graph::new();
    let [m, grav, k, z, z0, x, a] =
        ["m", "g", "k", "z", "z0", "x", "a"].map(|n| g.symbol(n, SymKind::Param));
    let weight = g.mul2(m, grav);
    let stretch = g.sub(z, z0);
    let spring = g.mul2(k, stretch);
    let net = g.sub(weight, spring);
    assert_eq!(
        both(&g, net),
        (
            "m * g - k * (z - z0)".into(),
            r"m g - k \left(z - z_{0}\right)".into()
        )
    );
    let x2 = g.powi(x, 2);
    let two = g.int(2);
    let two_a = g.mul2(two, a);
    let ratio = g.div(x2, two_a);
    assert_eq!(
        both(&g, ratio),
        ("x^2 / (2 * a)".into(), r"\frac{x^{2}}{2 a}".into())
    );
    let minus_three = g.int(-3);
    let negative_first = g.sub(minus_three, x);
    assert_eq!(to_text(&g, negative_first), "-3 - x");
    let tenths = g.num(Num::rational(7, 20));
    let scaled = g.mul2(tenths, x);
    assert_eq!(both(&g, scaled), ("0.35 * x".into(), "0.35 x".into()));
    let third = g.num(Num::rational(1, 3));
    let third_x = g.mul2(third, x);
    assert_eq!(both(&g, third_x), ("x / 3".into(), r"\frac{x}{3}".into()));
}

#[test]
fn parentheses_are_the_fewest_that_keep_the_meaning() {
    let mut g = Graph::new();
    let [a, b, c] = ["a", "b", "c"].map(|n| g.symbol(n, SymKind::Coord));
    let sum = g.add2(a, b);
    let squared_sum = g.powi(sum, 2);
    assert_eq!(to_text(&g, squared_sum), "(a + b)^2");
    let a2 = g.powi(a, 2);
    let minus_a2 = g.neg(a2);
    assert_eq!(to_text(&g, minus_a2), "-a^2");
    let minus_a = g.neg(a);
    let third = g.num(Num::rational(1, 3));
    let root_of_negative = g.pow(minus_a, third);
    assert_eq!(to_text(&g, root_of_negative), "(-a)^(1/3)");
    let b_over_c = g.div(b, c);
    let nested = g.div(a, b_over_c);
    assert_eq!(to_text(&g, nested), "a * c / b");
    let inverse_square = g.powi(sum, -2);
    assert_eq!(
        both(&g, inverse_square),
        (
            "1 / (a + b)^2".into(),
            r"\frac{1}{\left(a + b\right)^{2}}".into()
        )
    );
    let half = g.num(Num::rational(-1, 2));
    let inverse_root = g.pow(sum, half);
    assert_eq!(to_text(&g, inverse_root), "1 / sqrt(a + b)");
    let branch = g.select(Cmp::Le, a, b, sum, minus_a);
    let scaled_branch = g.mul2(branch, c);
    assert_eq!(
        to_text(&g, scaled_branch),
        "c * (if a <= b { a + b } else { -a })"
    );
    let exponent = g.pow(a, sum);
    assert_eq!(both(&g, exponent), ("a^(a + b)".into(), "a^{a + b}".into()));
}

#[test]
fn functions() {
    let mut g = Graph::new();
    let phi = g.symbol("phi", SymKind::Coord);
    let [a, b] = ["a", "b"].map(|n| g.symbol(n, SymKind::Coord));
    let sin = g.sin(phi);
    let sin2 = g.powi(sin, 2);
    assert_eq!(
        both(&g, sin2),
        ("sin(phi)^2".into(), r"\sin\left(\phi\right)^{2}".into())
    );
    let minus_a = g.neg(a);
    let decay = g.exp(minus_a);
    assert_eq!(both(&g, decay), ("exp(-a)".into(), "e^{-a}".into()));
    let difference = g.sub(a, b);
    let magnitude = g.abs(difference);
    assert_eq!(to_latex(&g, magnitude), r"\left|a - b\right|");
    let angle = g.atan2(a, b);
    assert_eq!(
        both(&g, angle),
        (
            "atan2(a, b)".into(),
            r"\operatorname{atan2}\left(a, b\right)".into()
        )
    );
    let sum = g.add2(a, b);
    let root = g.sqrt(sum);
    assert_eq!(
        both(&g, root),
        ("sqrt(a + b)".into(), r"\sqrt{a + b}".into())
    );
    let branch = g.select(Cmp::Lt, a, b, a, b);
    assert_eq!(
        to_latex(&g, branch),
        r"\begin{cases} a & \text{if } a < b \\ b & \text{otherwise} \end{cases}"
    );
}

#[test]
fn latex_names_of_symbols() {
    let mut g = Graph::new();
    let cases = [
        ("z_s", "z_{s}"),
        ("zu_fl", "z_{u,fl}"),
        ("phi", r"\phi"),
        ("Omega", r"\Omega"),
        ("delta_fl", r"\delta_{fl}"),
        ("omega1", r"\omega_{1}"),
        ("ms", "m_{s}"),
        ("Fz0", "F_{z0}"),
        ("phi_dot", r"\dot{\phi}"),
        ("zs_ddot", r"\ddot{z}_{s}"),
        ("zs_dot'", r"\ddot{z}_{s}"),
        ("r'", r"\dot{r}"),
        ("mass_rear", r"\mathrm{mass}_{\mathrm{rear}}"),
        ("g", "g"),
    ];
    for (name, latex) in cases {
        let symbol = g.symbol(name, SymKind::Param);
        assert_eq!(to_latex(&g, symbol), latex, "{name}");
    }
}

#[test]
fn markdown_of_labelled_equations() {
    let mut g = Graph::new();
    let [f, k, x] = ["F", "k", "x"].map(|n| g.symbol(n, SymKind::Param));
    let spring = g.mul2(k, x);
    let minus_spring = g.neg(spring);
    let markdown = to_markdown(
        &g,
        &[
            Equation {
                label: "spring",
                lhs: f,
                rhs: minus_spring,
            },
            Equation {
                label: "stiffness",
                lhs: k,
                rhs: k,
            },
        ],
    );
    assert_eq!(
        markdown,
        "**spring**\n\n$$\nF = -k x\n$$\n\n**stiffness**\n\n$$\nk = k\n$$\n"
    );
}

#[test]
fn deep_expressions_print_without_recursion() {
    let mut g = Graph::new();
    let depth = 10_000;
    let mut expr = g.symbol("x", SymKind::Coord);
    for _ in 0..depth {
        expr = g.sin(expr);
    }
    let expected = format!("{}x{}", "sin(".repeat(depth), ")".repeat(depth));
    assert!(to_text(&g, expr) == expected);
}

#[test]
fn named_subexpressions_are_defined_once_and_read_by_name() {
    let mut g = Graph::new();
    let [x, y] = ["x", "y"].map(|n| g.symbol(n, SymKind::Coord));
    let sum = g.add2(x, y);
    let square = g.powi(sum, 2);
    let sine = g.sin(sum);
    let root = g.add2(square, sine);
    let product = g.mul2(x, y);
    let other = g.cos(product);
    // `s` names two different nodes (like a `fn`'s local `let` in two calls); `x` is a
    // symbol, never a definition
    let names = [
        ("s".to_owned(), sum),
        ("s".to_owned(), product),
        ("x_alias".to_owned(), x),
    ];
    let (roots, definitions) =
        model_dsl::print::named_subexpressions(&mut g, &[root, other], &names);
    let shown: Vec<(String, String)> = definitions
        .iter()
        .map(|(n, e)| (n.clone(), model_dsl::to_text(&g, *e)))
        .collect();
    assert_eq!(
        shown,
        [
            ("s_1".to_owned(), "x + y".to_owned()),
            ("s_2".to_owned(), "x * y".to_owned())
        ]
    );
    assert_eq!(model_dsl::to_text(&g, roots[0]), "s_1^2 + sin(s_1)");
    assert_eq!(model_dsl::to_text(&g, roots[1]), "cos(s_2)");
}
