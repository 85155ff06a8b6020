//! A small text parser for IR expressions (`"ks * (zs - zu)"`), so that tests and tools
//! can build models without the macro. The macro converts `syn` expressions instead.
//!
//! Grammar (usual precedence, `^` right-associative and above unary minus):
//! `expr := term (('+'|'-') term)*`, `term := unary (('*'|'/') unary)*`,
//! `unary := '-' unary | power`, `power := atom ('^' unary)?`,
//! `atom := number | name | name '[' name ']' | name '(' args ')' | '(' expr ')'
//!        | 'if' expr cmp expr '{' expr '}' 'else' '{' expr '}'`.

use super::{BinOp, Expr, ExprKind};
use crate::diag::Diagnostic;
use crate::expr::Cmp;

/// Parses `text` into an [`Expr`] without spans.
pub fn parse_expr(text: &str) -> Result<Expr, Diagnostic> {
    let tokens = tokenize(text)?;
    let mut parser = Parser { tokens, pos: 0 };
    let expr = parser.expr()?;
    match parser.peek() {
        None => Ok(expr),
        Some(t) => Err(Diagnostic::error(format!(
            "unexpected `{}` after the end of the expression `{text}`",
            t.text()
        ))),
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Token {
    Num(f64),
    Ident(String),
    Punct(&'static str),
}

impl Token {
    fn text(&self) -> String {
        match self {
            Token::Num(x) => x.to_string(),
            Token::Ident(s) => s.clone(),
            Token::Punct(p) => (*p).to_owned(),
        }
    }
}

const PUNCTS: [&str; 16] = [
    "<=", ">=", "+", "-", "*", "/", "^", "(", ")", "[", "]", "{", "}", ",", "<", ">",
];

fn tokenize(text: &str) -> Result<Vec<Token>, Diagnostic> {
    let mut tokens = Vec::new();
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i] as char;
        if c.is_whitespace() {
            i += 1;
        } else if c.is_ascii_digit() || c == '.' {
            let start = i;
            while i < bytes.len() {
                let d = bytes[i] as char;
                let exponent_sign =
                    (d == '-' || d == '+') && matches!(bytes[i - 1] as char, 'e' | 'E');
                if d.is_ascii_digit()
                    || d == '.'
                    || d == 'e'
                    || d == 'E'
                    || d == '_'
                    || exponent_sign
                {
                    i += 1;
                } else {
                    break;
                }
            }
            let literal: String = text[start..i].chars().filter(|&c| c != '_').collect();
            let value = literal
                .parse::<f64>()
                .map_err(|_| Diagnostic::error(format!("`{literal}` is not a number")))?;
            tokens.push(Token::Num(value));
        } else if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < bytes.len() && ((bytes[i] as char).is_alphanumeric() || bytes[i] == b'_') {
                i += 1;
            }
            tokens.push(Token::Ident(text[start..i].to_owned()));
        } else {
            let punct = PUNCTS
                .iter()
                .find(|p| text[i..].starts_with(**p))
                .ok_or_else(|| Diagnostic::error(format!("unexpected character `{c}`")))?;
            tokens.push(Token::Punct(punct));
            i += punct.len();
        }
    }
    Ok(tokens)
}

struct Parser {
    tokens: Vec<Token>,
    pos: usize,
}

impl Parser {
    fn peek(&self) -> Option<&Token> {
        self.tokens.get(self.pos)
    }

    fn eat(&mut self, punct: &'static str) -> bool {
        if self.peek() == Some(&Token::Punct(punct)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn expect(&mut self, punct: &'static str) -> Result<(), Diagnostic> {
        if self.eat(punct) {
            Ok(())
        } else {
            let found = self.peek().map_or("the end".to_owned(), Token::text);
            Err(Diagnostic::error(format!(
                "expected `{punct}`, found `{found}`"
            )))
        }
    }

    fn expr(&mut self) -> Result<Expr, Diagnostic> {
        let mut lhs = self.term()?;
        loop {
            let op = if self.eat("+") {
                BinOp::Add
            } else if self.eat("-") {
                BinOp::Sub
            } else {
                return Ok(lhs);
            };
            let rhs = self.term()?;
            lhs = binary(op, lhs, rhs);
        }
    }

    fn term(&mut self) -> Result<Expr, Diagnostic> {
        let mut lhs = self.unary()?;
        loop {
            let op = if self.eat("*") {
                BinOp::Mul
            } else if self.eat("/") {
                BinOp::Div
            } else {
                return Ok(lhs);
            };
            let rhs = self.unary()?;
            lhs = binary(op, lhs, rhs);
        }
    }

    fn unary(&mut self) -> Result<Expr, Diagnostic> {
        if self.eat("-") {
            let inner = self.unary()?;
            return Ok(Expr::new(ExprKind::Neg(Box::new(inner)), None));
        }
        let base = self.atom()?;
        if self.eat("^") {
            let exponent = self.unary()?;
            return Ok(binary(BinOp::Pow, base, exponent));
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Expr, Diagnostic> {
        match self.peek().cloned() {
            Some(Token::Num(x)) => {
                self.pos += 1;
                Ok(Expr::num(x))
            }
            Some(Token::Ident(name)) if name == "if" => {
                self.pos += 1;
                self.if_expr()
            }
            Some(Token::Ident(name)) => {
                self.pos += 1;
                if self.eat("(") {
                    let mut args = Vec::new();
                    if !self.eat(")") {
                        loop {
                            args.push(self.expr()?);
                            if self.eat(")") {
                                break;
                            }
                            self.expect(",")?;
                        }
                    }
                    Ok(Expr::new(ExprKind::Call(name, args), None))
                } else if self.eat("[") {
                    let index = match self.peek().cloned() {
                        Some(Token::Ident(i)) => i,
                        _ => return Err(Diagnostic::error("expected an index name after `[`")),
                    };
                    self.pos += 1;
                    self.expect("]")?;
                    Ok(Expr::new(ExprKind::Index(name, index), None))
                } else {
                    Ok(Expr::name(&name))
                }
            }
            Some(Token::Punct("(")) => {
                self.pos += 1;
                let inner = self.expr()?;
                self.expect(")")?;
                Ok(inner)
            }
            other => Err(Diagnostic::error(format!(
                "expected an expression, found `{}`",
                other.map_or("the end".to_owned(), |t| t.text())
            ))),
        }
    }

    fn if_expr(&mut self) -> Result<Expr, Diagnostic> {
        let lhs = self.expr()?;
        let cmp = [
            ("<=", Cmp::Le),
            (">=", Cmp::Ge),
            ("<", Cmp::Lt),
            (">", Cmp::Gt),
        ]
        .into_iter()
        .find(|(p, _)| self.eat(p))
        .map(|(_, c)| c)
        .ok_or_else(|| Diagnostic::error("expected a comparison (`<`, `<=`, `>`, `>=`)"))?;
        let rhs = self.expr()?;
        self.expect("{")?;
        let then = self.expr()?;
        self.expect("}")?;
        match self.peek() {
            Some(Token::Ident(e)) if e == "else" => self.pos += 1,
            _ => return Err(Diagnostic::error("expected `else` after the `if` branch")),
        }
        self.expect("{")?;
        let otherwise = self.expr()?;
        self.expect("}")?;
        Ok(Expr::new(
            ExprKind::If {
                cmp,
                lhs: Box::new(lhs),
                rhs: Box::new(rhs),
                then: Box::new(then),
                otherwise: Box::new(otherwise),
            },
            None,
        ))
    }
}

fn binary(op: BinOp, lhs: Expr, rhs: Expr) -> Expr {
    Expr::new(ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)), None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn precedence_and_forms() {
        let e = parse_expr("-a^2 + b*c[fl] / sin(x, 1e-3)").unwrap();
        let ExprKind::Binary(BinOp::Add, lhs, rhs) = e.kind else {
            panic!("expected a sum")
        };
        assert!(matches!(lhs.kind, ExprKind::Neg(_)));
        assert!(matches!(rhs.kind, ExprKind::Binary(BinOp::Div, _, _)));
        let e = parse_expr("if s > 0 { k*s } else { 0 }").unwrap();
        assert!(matches!(e.kind, ExprKind::If { cmp: Cmp::Gt, .. }));
    }

    #[test]
    fn errors_name_the_problem() {
        assert!(parse_expr("a +")
            .unwrap_err()
            .message
            .contains("expected an expression"));
        assert!(parse_expr("a b")
            .unwrap_err()
            .message
            .contains("unexpected `b`"));
        assert!(parse_expr("f(a")
            .unwrap_err()
            .message
            .contains("expected `,`"));
    }
}
