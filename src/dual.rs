//! Forward-mode dual numbers and a dual-number evaluator of expression graphs: an
//! independent route to derivatives (no symbolic differentiation involved) for checking
//! generated Jacobians.

use std::ops::{Add, Div, Mul, Neg, Sub};

use model_dsl::{ExprId, Func1, Func2, Graph, Node, SymId};

/// `re + eps·ε` with `ε² = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual {
    pub re: f64,
    pub eps: f64,
}

impl Dual {
    pub fn constant(re: f64) -> Dual {
        Dual { re, eps: 0.0 }
    }

    pub fn variable(re: f64) -> Dual {
        Dual { re, eps: 1.0 }
    }

    fn chain(self, value: f64, slope: f64) -> Dual {
        Dual {
            re: value,
            eps: slope * self.eps,
        }
    }

    pub fn sin(self) -> Dual {
        self.chain(self.re.sin(), self.re.cos())
    }

    pub fn cos(self) -> Dual {
        self.chain(self.re.cos(), -self.re.sin())
    }

    pub fn tan(self) -> Dual {
        let t = self.re.tan();
        self.chain(t, 1.0 + t * t)
    }

    pub fn atan(self) -> Dual {
        self.chain(self.re.atan(), 1.0 / (1.0 + self.re * self.re))
    }

    pub fn exp(self) -> Dual {
        let e = self.re.exp();
        self.chain(e, e)
    }

    pub fn ln(self) -> Dual {
        self.chain(self.re.ln(), 1.0 / self.re)
    }

    pub fn tanh(self) -> Dual {
        let t = self.re.tanh();
        self.chain(t, 1.0 - t * t)
    }

    pub fn abs(self) -> Dual {
        let s = model_dsl::eval::sign(self.re);
        self.chain(self.re.abs(), s)
    }

    pub fn sqrt(self) -> Dual {
        let r = self.re.sqrt();
        self.chain(r, 0.5 / r)
    }

    pub fn powf(self, e: Dual) -> Dual {
        if e.eps == 0.0 {
            let value = self.re.powf(e.re);
            let slope = e.re * self.re.powf(e.re - 1.0);
            return self.chain(value, slope);
        }
        (e * self.ln()).exp()
    }

    pub fn atan2(self, x: Dual) -> Dual {
        let r2 = x.re * x.re + self.re * self.re;
        Dual {
            re: self.re.atan2(x.re),
            eps: (x.re * self.eps - self.re * x.eps) / r2,
        }
    }
}

impl Add for Dual {
    type Output = Dual;
    fn add(self, o: Dual) -> Dual {
        Dual {
            re: self.re + o.re,
            eps: self.eps + o.eps,
        }
    }
}

impl Sub for Dual {
    type Output = Dual;
    fn sub(self, o: Dual) -> Dual {
        Dual {
            re: self.re - o.re,
            eps: self.eps - o.eps,
        }
    }
}

impl Mul for Dual {
    type Output = Dual;
    fn mul(self, o: Dual) -> Dual {
        Dual {
            re: self.re * o.re,
            eps: self.re * o.eps + self.eps * o.re,
        }
    }
}

impl Div for Dual {
    type Output = Dual;
    fn div(self, o: Dual) -> Dual {
        Dual {
            re: self.re / o.re,
            eps: (self.eps * o.re - self.re * o.eps) / (o.re * o.re),
        }
    }
}

impl Neg for Dual {
    type Output = Dual;
    fn neg(self) -> Dual {
        Dual {
            re: -self.re,
            eps: -self.eps,
        }
    }
}

/// Arithmetic with plain numbers (constants) on the right.
macro_rules! with_constant {
    ($($op:ident $method:ident),*) => {$(
        impl $op<f64> for Dual {
            type Output = Dual;
            fn $method(self, o: f64) -> Dual {
                self.$method(Dual::constant(o))
            }
        }
    )*};
}

with_constant!(Add add, Sub sub, Mul mul, Div div);

/// Evaluates `roots` over dual numbers (`value_of` seeds each symbol).
pub fn eval_dual(graph: &Graph, roots: &[ExprId], value_of: impl Fn(SymId) -> Dual) -> Vec<Dual> {
    let Some(max) = roots.iter().max() else {
        return Vec::new();
    };
    let seen = graph.reachable(roots);
    let mut values = vec![Dual::constant(f64::NAN); max.index() + 1];
    for index in 0..=max.index() {
        if !seen[index] {
            continue;
        }
        let v = |c: &ExprId| values[c.index()];
        let id = graph.id_at(index);
        values[index] = match graph.node(id) {
            Node::Const(c) => Dual::constant(c.to_f64()),
            Node::Sym(s) => value_of(*s),
            Node::Add(xs) => xs.iter().map(v).fold(Dual::constant(0.0), Add::add),
            Node::Mul(xs) => xs.iter().map(v).fold(Dual::constant(1.0), Mul::mul),
            Node::Pow(b, e) => v(b).powf(v(e)),
            Node::Fn1(f, x) => {
                let x = v(x);
                match f {
                    Func1::Sin => x.sin(),
                    Func1::Cos => x.cos(),
                    Func1::Tan => x.tan(),
                    Func1::Atan => x.atan(),
                    Func1::Exp => x.exp(),
                    Func1::Ln => x.ln(),
                    Func1::Abs => x.abs(),
                    Func1::Tanh => x.tanh(),
                    Func1::Sign => Dual::constant(model_dsl::eval::sign(x.re)),
                }
            }
            Node::Fn2(f, a, b) => {
                let (a, b) = (v(a), v(b));
                match f {
                    Func2::Atan2 => a.atan2(b),
                    Func2::Min => {
                        if a.re <= b.re {
                            a
                        } else {
                            b
                        }
                    }
                    Func2::Max => {
                        if a.re >= b.re {
                            a
                        } else {
                            b
                        }
                    }
                }
            }
            Node::Select(cmp, [l, r, t, e]) => {
                if cmp.holds(v(l).re, v(r).re) {
                    v(t)
                } else {
                    v(e)
                }
            }
        };
    }
    roots.iter().map(|r| values[r.index()]).collect()
}
