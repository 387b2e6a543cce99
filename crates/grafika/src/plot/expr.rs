//! Expressions in x and z, the functions `y = f(x, z)` that [`crate::plot`] draws: numbers,
//! `+ − * / ^`, parentheses, unary minus, the functions `sin cos tan asin acos atan exp ln log
//! sqrt abs floor` (one argument; `log` is base 10) and `min max` (two), the constants `pi` and
//! `e`, and the variables `x` and `z`.
//!
//! `^` binds tighter than unary minus and groups to the right (`-2^2` is −4, `2^3^2` is 512);
//! `*` and `/` tighter than `+` and `−`, both left to right. A malformed expression is refused
//! with [`Error::Expression`] naming the column. Values follow f64: `ln(-1)` is NaN and `1/0` is
//! infinite, which the plot treats as a gap in the line.

use crate::error::{Error, Result};

/// How deeply parentheses and function calls may nest (a bound on the parser's recursion).
const MAX_DEPTH: usize = 200;

/// A parsed expression.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A number (the constants `pi` and `e` included).
    Number(f64),
    /// The variable x.
    X,
    /// The variable z.
    Z,
    /// −a.
    Neg(Box<Expr>),
    /// A binary operation.
    Binary(Op, Box<Expr>, Box<Expr>),
    /// A function of one argument.
    Call(Func, Box<Expr>),
    /// `min` or `max` of two.
    Pair(bool, Box<Expr>, Box<Expr>),
}

/// The binary operators.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    /// `+`.
    Add,
    /// `−`.
    Sub,
    /// `*`.
    Mul,
    /// `/`.
    Div,
    /// `^`.
    Pow,
}

/// The functions of one argument.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    /// sin.
    Sin,
    /// cos.
    Cos,
    /// tan.
    Tan,
    /// asin.
    Asin,
    /// acos.
    Acos,
    /// atan.
    Atan,
    /// exp.
    Exp,
    /// ln, the natural logarithm.
    Ln,
    /// log, base 10.
    Log,
    /// sqrt.
    Sqrt,
    /// abs.
    Abs,
    /// floor.
    Floor,
}

const FUNCS: [(&str, Func); 12] = [
    ("sin", Func::Sin),
    ("cos", Func::Cos),
    ("tan", Func::Tan),
    ("asin", Func::Asin),
    ("acos", Func::Acos),
    ("atan", Func::Atan),
    ("exp", Func::Exp),
    ("ln", Func::Ln),
    ("log", Func::Log),
    ("sqrt", Func::Sqrt),
    ("abs", Func::Abs),
    ("floor", Func::Floor),
];

impl Expr {
    /// Reads `text`.
    pub fn parse(text: &str) -> Result<Expr> {
        let mut p = Parser {
            chars: text.chars().collect(),
            pos: 0,
            depth: 0,
        };
        let e = p.sum()?;
        p.blank();
        if p.pos < p.chars.len() {
            return Err(p.error(format!("unexpected \"{}\"", p.chars[p.pos])));
        }
        Ok(e)
    }

    /// The value at (x, z).
    pub fn eval(&self, x: f64, z: f64) -> f64 {
        match self {
            Expr::Number(v) => *v,
            Expr::X => x,
            Expr::Z => z,
            Expr::Neg(a) => -a.eval(x, z),
            Expr::Binary(op, a, b) => {
                let (a, b) = (a.eval(x, z), b.eval(x, z));
                match op {
                    Op::Add => a + b,
                    Op::Sub => a - b,
                    Op::Mul => a * b,
                    Op::Div => a / b,
                    Op::Pow => a.powf(b),
                }
            }
            Expr::Call(f, a) => {
                let a = a.eval(x, z);
                match f {
                    Func::Sin => a.sin(),
                    Func::Cos => a.cos(),
                    Func::Tan => a.tan(),
                    Func::Asin => a.asin(),
                    Func::Acos => a.acos(),
                    Func::Atan => a.atan(),
                    Func::Exp => a.exp(),
                    Func::Ln => a.ln(),
                    Func::Log => a.log10(),
                    Func::Sqrt => a.sqrt(),
                    Func::Abs => a.abs(),
                    Func::Floor => a.floor(),
                }
            }
            Expr::Pair(max, a, b) => {
                let (a, b) = (a.eval(x, z), b.eval(x, z));
                if a.is_nan() || b.is_nan() {
                    f64::NAN
                } else if *max {
                    a.max(b)
                } else {
                    a.min(b)
                }
            }
        }
    }
}

struct Parser {
    chars: Vec<char>,
    pos: usize,
    depth: usize,
}

impl Parser {
    fn error(&self, detail: impl Into<String>) -> Error {
        Error::Expression {
            at: self.pos + 1,
            detail: detail.into(),
        }
    }

    fn blank(&mut self) {
        while self.pos < self.chars.len() && self.chars[self.pos].is_whitespace() {
            self.pos += 1;
        }
    }

    /// The next non-blank character, not taken.
    fn peek(&mut self) -> Option<char> {
        self.blank();
        self.chars.get(self.pos).copied()
    }

    fn expect(&mut self, c: char) -> Result<()> {
        if self.peek() == Some(c) {
            self.pos += 1;
            Ok(())
        } else {
            Err(self.error(match self.chars.get(self.pos) {
                Some(found) => format!("expected \"{c}\", found \"{found}\""),
                None => format!("expected \"{c}\" at the end"),
            }))
        }
    }

    fn nest<T>(&mut self, f: impl FnOnce(&mut Parser) -> Result<T>) -> Result<T> {
        if self.depth >= MAX_DEPTH {
            return Err(self.error(format!("nested more than {MAX_DEPTH} deep")));
        }
        self.depth += 1;
        let r = f(self);
        self.depth -= 1;
        r
    }

    /// sum := product (("+" | "-") product)*
    fn sum(&mut self) -> Result<Expr> {
        let mut e = self.product()?;
        while let Some(c @ ('+' | '-')) = self.peek() {
            self.pos += 1;
            let op = if c == '+' { Op::Add } else { Op::Sub };
            e = Expr::Binary(op, Box::new(e), Box::new(self.product()?));
        }
        Ok(e)
    }

    /// product := unary (("*" | "/") unary)*
    fn product(&mut self) -> Result<Expr> {
        let mut e = self.unary()?;
        while let Some(c @ ('*' | '/')) = self.peek() {
            self.pos += 1;
            let op = if c == '*' { Op::Mul } else { Op::Div };
            e = Expr::Binary(op, Box::new(e), Box::new(self.unary()?));
        }
        Ok(e)
    }

    /// unary := "-" unary | power
    fn unary(&mut self) -> Result<Expr> {
        if self.peek() == Some('-') {
            self.pos += 1;
            return self.nest(|p| Ok(Expr::Neg(Box::new(p.unary()?))));
        }
        self.power()
    }

    /// power := atom ("^" unary)?
    fn power(&mut self) -> Result<Expr> {
        let base = self.atom()?;
        if self.peek() == Some('^') {
            self.pos += 1;
            let exponent = self.nest(|p| p.unary())?;
            return Ok(Expr::Binary(Op::Pow, Box::new(base), Box::new(exponent)));
        }
        Ok(base)
    }

    /// atom := number | "x" | "z" | "pi" | "e" | name "(" sum ("," sum)? ")" | "(" sum ")"
    fn atom(&mut self) -> Result<Expr> {
        let Some(c) = self.peek() else {
            return Err(self.error("expected a number, a name or \"(\" at the end"));
        };
        if c == '(' {
            self.pos += 1;
            let e = self.nest(|p| p.sum())?;
            self.expect(')')?;
            return Ok(e);
        }
        if c.is_ascii_digit() || c == '.' {
            return self.number();
        }
        if c.is_ascii_alphabetic() {
            let start = self.pos;
            while self.pos < self.chars.len() && self.chars[self.pos].is_ascii_alphanumeric() {
                self.pos += 1;
            }
            let name: String = self.chars[start..self.pos].iter().collect();
            let unknown = |p: &mut Parser| {
                p.pos = start;
                p.error(format!("unknown name \"{name}\""))
            };
            return match name.as_str() {
                "x" => Ok(Expr::X),
                "z" => Ok(Expr::Z),
                "pi" => Ok(Expr::Number(std::f64::consts::PI)),
                "e" => Ok(Expr::Number(std::f64::consts::E)),
                "min" | "max" => {
                    self.expect('(')?;
                    let (a, b) = self.nest(|p| {
                        let a = p.sum()?;
                        p.expect(',')?;
                        Ok((a, p.sum()?))
                    })?;
                    self.expect(')')?;
                    Ok(Expr::Pair(name == "max", Box::new(a), Box::new(b)))
                }
                _ => match FUNCS.iter().find(|(n, _)| *n == name) {
                    Some(&(_, f)) => {
                        self.expect('(')?;
                        let a = self.nest(|p| p.sum())?;
                        self.expect(')')?;
                        Ok(Expr::Call(f, Box::new(a)))
                    }
                    None => Err(unknown(self)),
                },
            };
        }
        Err(self.error(format!("unexpected \"{c}\"")))
    }

    /// A decimal number: digits, an optional fraction, an optional exponent.
    fn number(&mut self) -> Result<Expr> {
        let start = self.pos;
        let digits = |p: &mut Parser| {
            while p.pos < p.chars.len() && p.chars[p.pos].is_ascii_digit() {
                p.pos += 1;
            }
        };
        digits(self);
        if self.chars.get(self.pos) == Some(&'.') {
            self.pos += 1;
            digits(self);
        }
        if matches!(self.chars.get(self.pos), Some('e' | 'E'))
            && self
                .chars
                .get(self.pos + 1)
                .is_some_and(|c| c.is_ascii_digit() || *c == '+' || *c == '-')
        {
            self.pos += 2;
            digits(self);
        }
        let text: String = self.chars[start..self.pos].iter().collect();
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Expr::Number(v)),
            _ => {
                self.pos = start;
                Err(self.error(format!("\"{text}\" is not a finite number")))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(text: &str, x: f64, z: f64) -> f64 {
        Expr::parse(text).unwrap().eval(x, z)
    }

    fn refusal(text: &str) -> (usize, String) {
        match Expr::parse(text) {
            Err(Error::Expression { at, detail }) => (at, detail),
            other => panic!("{text}: expected an error, got {other:?}"),
        }
    }

    #[test]
    fn precedence_and_grouping() {
        assert_eq!(value("1 + 2 * 3", 0.0, 0.0), 7.0);
        assert_eq!(value("(1 + 2) * 3", 0.0, 0.0), 9.0);
        assert_eq!(value("-2^2", 0.0, 0.0), -4.0);
        assert_eq!(value("2^3^2", 0.0, 0.0), 512.0);
        assert_eq!(value("2^-1", 0.0, 0.0), 0.5);
        assert_eq!(value("8 / 4 / 2", 0.0, 0.0), 1.0);
        assert_eq!(value("10 - 4 - 3", 0.0, 0.0), 3.0);
        assert_eq!(value("--3", 0.0, 0.0), 3.0);
        assert_eq!(value("1.5e2 + .5", 0.0, 0.0), 150.5);
    }

    #[test]
    fn variables_constants_and_functions() {
        assert_eq!(value("x*x + z", 3.0, 1.0), 10.0);
        assert!((value("sin(pi/2) + cos(0) + ln(e) + log(1000)", 0.0, 0.0) - 6.0).abs() < 1e-12);
        assert_eq!(value("sqrt(abs(-16)) + floor(2.7)", 0.0, 0.0), 6.0);
        assert_eq!(value("max(x, z) - min(x, z)", 2.0, 5.0), 3.0);
        assert!((value("atan(1)*4", 0.0, 0.0) - std::f64::consts::PI).abs() < 1e-15);
        assert!((value("exp(ln(7))", 0.0, 0.0) - 7.0).abs() < 1e-12);
        assert!(
            (value("asin(1) + acos(1) + tan(0)", 0.0, 0.0) - std::f64::consts::FRAC_PI_2).abs()
                < 1e-15
        );
        // Outside their domains: NaN and infinity, for the plot to break the line at.
        assert!(value("ln(x)", -1.0, 0.0).is_nan());
        assert!(value("1/x", 0.0, 0.0).is_infinite());
        assert!(value("max(ln(x), 1)", -1.0, 0.0).is_nan());
    }

    #[test]
    fn errors_name_the_column() {
        assert_eq!(
            refusal("1 + "),
            (5, "expected a number, a name or \"(\" at the end".into())
        );
        assert_eq!(refusal("sin(x"), (6, "expected \")\" at the end".into()));
        assert_eq!(refusal("2 * y"), (5, "unknown name \"y\"".into()));
        assert_eq!(refusal("x $ 2"), (3, "unexpected \"$\"".into()));
        assert_eq!(refusal("max(x)"), (6, "expected \",\", found \")\"".into()));
        assert_eq!(
            refusal("1e999"),
            (1, "\"1e999\" is not a finite number".into())
        );
        assert_eq!(refusal("").0, 1);
        assert_eq!(refusal("(1))").1, "unexpected \")\"");
        // Deep nesting is refused, not a stack overflow.
        let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
        assert!(refusal(&deep).1.contains("nested more than"));
        let minus = format!("{}1", "-".repeat(10_000));
        assert!(refusal(&minus).1.contains("nested more than"));
    }
}
