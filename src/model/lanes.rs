//! Four f64 lanes, one per wheel, with lane-wise arithmetic and bitwise
//! selects: straight-line code on [`F64x4`] is what the compiler turns into
//! one vector instruction per operation (two SSE2 or one AVX register),
//! where loops over arrays with branches in their bodies stay scalar.
//!
//! Every operation is the lane-wise IEEE operation, so a computation on
//! lanes gives, lane by lane, the bits of the same computation on scalars.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// Four f64 values, lane i = wheel i where it holds per-wheel quantities.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub struct F64x4(pub [f64; 4]);

/// A lane mask: all ones (true) or all zeros (false) in each lane.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(C, align(32))]
pub struct Mask4(pub [u64; 4]);

/// Four u64 lanes, for the bit manipulations of the kernels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(C, align(32))]
pub struct U64x4(pub [u64; 4]);

macro_rules! lanes {
    ($f:expr) => {
        [$f(0), $f(1), $f(2), $f(3)]
    };
}

macro_rules! binop {
    ($t:ident, $tr:ident, $m:ident, $op:tt) => {
        impl $tr for $t {
            type Output = $t;
            #[inline(always)]
            fn $m(self, o: $t) -> $t {
                $t(lanes!(|i: usize| self.0[i] $op o.0[i]))
            }
        }
    };
}

binop!(F64x4, Add, add, +);
binop!(F64x4, Sub, sub, -);
binop!(F64x4, Mul, mul, *);
binop!(F64x4, Div, div, /);
binop!(Mask4, BitAnd, bitand, &);
binop!(Mask4, BitOr, bitor, |);
binop!(U64x4, BitAnd, bitand, &);

impl Neg for F64x4 {
    type Output = F64x4;
    #[inline(always)]
    fn neg(self) -> F64x4 {
        F64x4(lanes!(|i: usize| -self.0[i]))
    }
}

impl Not for Mask4 {
    type Output = Mask4;
    #[inline(always)]
    fn not(self) -> Mask4 {
        Mask4(lanes!(|i: usize| !self.0[i]))
    }
}

#[inline(always)]
fn mask(b: bool) -> u64 {
    0u64.wrapping_sub(u64::from(b))
}

impl F64x4 {
    #[inline(always)]
    pub fn splat(v: f64) -> Self {
        F64x4([v; 4])
    }

    #[inline(always)]
    pub fn abs(self) -> Self {
        F64x4(lanes!(|i: usize| self.0[i].abs()))
    }

    #[inline(always)]
    pub fn sqrt(self) -> Self {
        F64x4(lanes!(|i: usize| self.0[i].sqrt()))
    }

    /// Lane-wise `f64::min` (the other lane where one is NaN).
    #[inline(always)]
    pub fn min(self, o: Self) -> Self {
        F64x4(lanes!(|i: usize| self.0[i].min(o.0[i])))
    }

    /// self * a + b lane-wise, rounded after the product and after the sum
    /// (not fused: see `fastmath`'s `Ring::mul_plus`).
    #[inline(always)]
    pub fn mul_plus(self, a: Self, b: Self) -> Self {
        F64x4(lanes!(|i: usize| self.0[i] * a.0[i] + b.0[i]))
    }

    /// Lane-wise `f64::max` (the other lane where one is NaN).
    #[inline(always)]
    pub fn max(self, o: Self) -> Self {
        F64x4(lanes!(|i: usize| self.0[i].max(o.0[i])))
    }

    /// The magnitude of `self` with the sign of `sign`, lane-wise.
    #[inline(always)]
    pub fn copysign(self, sign: Self) -> Self {
        F64x4(lanes!(|i: usize| self.0[i].copysign(sign.0[i])))
    }

    #[inline(always)]
    pub fn gt(self, o: Self) -> Mask4 {
        Mask4(lanes!(|i: usize| mask(self.0[i] > o.0[i])))
    }

    #[inline(always)]
    pub fn ge(self, o: Self) -> Mask4 {
        Mask4(lanes!(|i: usize| mask(self.0[i] >= o.0[i])))
    }

    #[inline(always)]
    pub fn lt(self, o: Self) -> Mask4 {
        Mask4(lanes!(|i: usize| mask(self.0[i] < o.0[i])))
    }

    #[inline(always)]
    pub fn to_bits(self) -> U64x4 {
        U64x4(lanes!(|i: usize| self.0[i].to_bits()))
    }

    #[inline(always)]
    pub fn from_bits(b: U64x4) -> Self {
        F64x4(lanes!(|i: usize| f64::from_bits(b.0[i])))
    }

    /// Horner's scheme with the coefficients `c` (constant term first).
    #[inline(always)]
    pub fn horner<const N: usize>(self, c: &[f64; N]) -> Self {
        let mut s = F64x4::splat(c[N - 1]);
        for k in (0..N - 1).rev() {
            s = s * self + F64x4::splat(c[k]);
        }
        s
    }
}

impl Mask4 {
    /// `a` where the mask is set, else `b`, lane-wise.
    #[inline(always)]
    pub fn select(self, a: F64x4, b: F64x4) -> F64x4 {
        let (a, b) = (a.to_bits(), b.to_bits());
        F64x4::from_bits(U64x4(lanes!(
            |i: usize| (a.0[i] & self.0[i]) | (b.0[i] & !self.0[i])
        )))
    }

    /// A mask from the low bit of each lane (1: set).
    #[inline(always)]
    pub fn from_low_bit(b: U64x4) -> Self {
        Mask4(lanes!(|i: usize| 0u64.wrapping_sub(b.0[i] & 1)))
    }

    #[inline(always)]
    pub fn all(self) -> bool {
        self.0.iter().all(|&m| m != 0)
    }
}

impl U64x4 {
    #[inline(always)]
    pub fn splat(v: u64) -> Self {
        U64x4([v; 4])
    }

    #[inline(always)]
    pub fn shift_left(self, n: u32) -> Self {
        U64x4(lanes!(|i: usize| self.0[i] << n))
    }

    #[inline(always)]
    pub fn wrapping_add(self, o: Self) -> Self {
        U64x4(lanes!(|i: usize| self.0[i].wrapping_add(o.0[i])))
    }

    #[inline(always)]
    pub fn wrapping_sub(self, o: Self) -> Self {
        U64x4(lanes!(|i: usize| self.0[i].wrapping_sub(o.0[i])))
    }

    #[inline(always)]
    pub fn xor(self, o: Self) -> Self {
        U64x4(lanes!(|i: usize| self.0[i] ^ o.0[i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lanes_are_the_scalar_operations() {
        let a = F64x4([1.5, -2.0, 0.0, f64::NAN]);
        let b = F64x4([0.5, 3.0, -0.0, 1.0]);
        let sum = a + b;
        assert_eq!(&sum.0[..3], &[2.0, 1.0, 0.0]);
        assert!(sum.0[3].is_nan());
        assert_eq!((a * b).0[1], -6.0);
        assert_eq!(a.gt(b), Mask4([u64::MAX, 0, 0, 0]));
        let s = a.gt(b).select(F64x4::splat(1.0), F64x4::splat(2.0));
        assert_eq!(s, F64x4([1.0, 2.0, 2.0, 2.0]));
        assert_eq!(F64x4::splat(-3.0).abs().sqrt().0[0], 3f64.sqrt());
        assert_eq!(
            Mask4::from_low_bit(U64x4([0, 1, 2, 3])),
            Mask4([0, u64::MAX, 0, u64::MAX])
        );
        assert!((!Mask4([0; 4])).all() && !Mask4([u64::MAX, 0, 0, 0]).all());
    }
}
