//! Variables and expressions that read like the math: `Var` is a `Copy` index,
//! `Expr` is a constant plus linear plus bilinear terms. The MIP uses the
//! linear part only; the NLP uses all of it (every NLP constraint here is at
//! most bilinear), which gives exact sparse derivatives for free.

use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

/// A decision variable: an index into the model that created it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Var(pub u32);

impl Var {
    /// Position of the variable in the model's vectors.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// c + Σ aᵢ·xᵢ + Σ qₖ·xᵢ·xⱼ.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Expr {
    /// Constant term.
    pub constant: f64,
    /// Linear terms (may repeat a variable; duplicates add up).
    pub linear: Vec<(Var, f64)>,
    /// Bilinear / square terms (i may equal j).
    pub quadratic: Vec<(Var, Var, f64)>,
}

impl Expr {
    /// The zero expression.
    pub fn zero() -> Expr {
        Expr::default()
    }

    /// A constant.
    pub fn constant(c: f64) -> Expr {
        Expr {
            constant: c,
            ..Expr::default()
        }
    }

    /// c·x·y.
    pub fn product(x: Var, y: Var, c: f64) -> Expr {
        Expr {
            quadratic: vec![(x, y, c)],
            ..Expr::default()
        }
    }

    /// Σ cᵢ·xᵢ.
    pub fn sum<I: IntoIterator<Item = (Var, f64)>>(terms: I) -> Expr {
        Expr {
            linear: terms.into_iter().collect(),
            ..Expr::default()
        }
    }

    /// Whether there are no quadratic terms.
    pub fn is_linear(&self) -> bool {
        self.quadratic.is_empty()
    }

    /// Product of two linear expressions (panics on a quadratic factor: that
    /// would be a cubic term, which no formulation here has).
    pub fn times(&self, other: &Expr) -> Expr {
        assert!(
            self.is_linear() && other.is_linear(),
            "product of non-linear expressions"
        );
        let mut out = Expr::constant(self.constant * other.constant);
        for &(v, a) in &self.linear {
            out.linear.push((v, a * other.constant));
        }
        for &(v, a) in &other.linear {
            out.linear.push((v, a * self.constant));
        }
        for &(v, a) in &self.linear {
            for &(w, b) in &other.linear {
                out.quadratic.push((v, w, a * b));
            }
        }
        out
    }

    /// Value at `x`.
    pub fn eval(&self, x: &[f64]) -> f64 {
        let mut s = self.constant;
        for &(v, a) in &self.linear {
            s += a * x[v.index()];
        }
        for &(v, w, q) in &self.quadratic {
            s += q * x[v.index()] * x[w.index()];
        }
        s
    }

    /// Merges repeated terms and drops zero coefficients; quadratic pairs are
    /// stored with i ≤ j.
    pub fn simplified(&self) -> Expr {
        let mut lin = std::collections::BTreeMap::<Var, f64>::new();
        for &(v, a) in &self.linear {
            *lin.entry(v).or_default() += a;
        }
        let mut quad = std::collections::BTreeMap::<(Var, Var), f64>::new();
        for &(v, w, q) in &self.quadratic {
            let key = if v <= w { (v, w) } else { (w, v) };
            *quad.entry(key).or_default() += q;
        }
        Expr {
            constant: self.constant,
            linear: lin.into_iter().filter(|&(_, a)| a != 0.0).collect(),
            quadratic: quad
                .into_iter()
                .filter(|&(_, q)| q != 0.0)
                .map(|((v, w), q)| (v, w, q))
                .collect(),
        }
    }
}

impl From<Var> for Expr {
    fn from(v: Var) -> Expr {
        Expr::sum([(v, 1.0)])
    }
}

impl From<f64> for Expr {
    fn from(c: f64) -> Expr {
        Expr::constant(c)
    }
}

impl AddAssign<Expr> for Expr {
    fn add_assign(&mut self, rhs: Expr) {
        self.constant += rhs.constant;
        self.linear.extend(rhs.linear);
        self.quadratic.extend(rhs.quadratic);
    }
}

impl SubAssign<Expr> for Expr {
    fn sub_assign(&mut self, rhs: Expr) {
        *self += -rhs;
    }
}

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        self * -1.0
    }
}

impl Mul<f64> for Expr {
    type Output = Expr;
    fn mul(mut self, c: f64) -> Expr {
        self.constant *= c;
        self.linear.iter_mut().for_each(|t| t.1 *= c);
        self.quadratic.iter_mut().for_each(|t| t.2 *= c);
        self
    }
}

impl Mul<f64> for Var {
    type Output = Expr;
    fn mul(self, c: f64) -> Expr {
        Expr::sum([(self, c)])
    }
}

impl Mul<Var> for f64 {
    type Output = Expr;
    fn mul(self, v: Var) -> Expr {
        Expr::sum([(v, self)])
    }
}

impl Mul<Expr> for f64 {
    type Output = Expr;
    fn mul(self, e: Expr) -> Expr {
        e * self
    }
}

macro_rules! additive {
    ($lhs:ty, $rhs:ty) => {
        impl Add<$rhs> for $lhs {
            type Output = Expr;
            fn add(self, rhs: $rhs) -> Expr {
                let mut e: Expr = self.into();
                e += Expr::from(rhs);
                e
            }
        }
        impl Sub<$rhs> for $lhs {
            type Output = Expr;
            fn sub(self, rhs: $rhs) -> Expr {
                let mut e: Expr = self.into();
                e -= Expr::from(rhs);
                e
            }
        }
    };
}

additive!(Expr, Expr);
additive!(Expr, Var);
additive!(Expr, f64);
additive!(Var, Expr);
additive!(Var, Var);
additive!(Var, f64);
additive!(f64, Expr);
additive!(f64, Var);

/// A 3-vector of expressions.
pub type Vec3 = [Expr; 3];

/// Three variables as a vector of expressions.
pub fn vec3(v: [Var; 3]) -> Vec3 {
    [v[0].into(), v[1].into(), v[2].into()]
}

/// Constant vector.
pub fn const3(c: [f64; 3]) -> Vec3 {
    [c[0].into(), c[1].into(), c[2].into()]
}

/// a·b of two linear 3-vectors (bilinear result).
pub fn dot3(a: &Vec3, b: &Vec3) -> Expr {
    let mut e = a[0].times(&b[0]);
    e += a[1].times(&b[1]);
    e += a[2].times(&b[2]);
    e
}

/// a × b of two linear 3-vectors (bilinear result).
pub fn cross3(a: &Vec3, b: &Vec3) -> Vec3 {
    [
        a[1].times(&b[2]) - a[2].times(&b[1]),
        a[2].times(&b[0]) - a[0].times(&b[2]),
        a[0].times(&b[1]) - a[1].times(&b[0]),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expressions_evaluate_like_the_math() {
        let (x, y) = (Var(0), Var(1));
        let e = 2.0 * x + y * 3.0 - 1.0;
        assert_eq!(e.eval(&[1.0, 2.0]), 7.0);
        let q = Expr::from(x).times(&(y + 1.0));
        assert_eq!(q.eval(&[3.0, 2.0]), 9.0);
        let c = cross3(&vec3([x, y, x]), &const3([0.0, 0.0, 1.0]));
        assert_eq!(c[0].eval(&[1.0, 2.0]), 2.0);
        assert_eq!(c[1].eval(&[1.0, 2.0]), -1.0);
        let s =
            (x + x - x * 2.0 + Expr::product(x, y, 1.0) + Expr::product(y, x, 1.0)).simplified();
        assert!(s.linear.is_empty());
        assert_eq!(s.quadratic, vec![(x, y, 2.0)]);
    }
}
