//! atan, sin, cos and exp for the model's hot path, to about 1 ulp.
//!
//! The platform's libm entry points cost 50-120 instructions each and cannot
//! be inlined; the tyres call them about 20 times per evaluation. These
//! kernels are short, branch-free polynomials (a branch only for arguments
//! far outside the model's range, which fall back to libm), inlined into the
//! callers so that the four wheels' evaluations can share vector registers.
//!
//! The coefficients are interpolants at Chebyshev nodes fitted in 50-digit
//! arithmetic by `scripts/fit_fastmath.py`, which prints them with their
//! truncation error (below 2e-17 relative, well under the f64 rounding);
//! `tests` below bound the error of each function against libm over its
//! whole range.
//!
//! [`Math`] selects the implementation at compile time, so that one formula
//! serves the reference path ([`Libm`]) and the fast path ([`Fast`]).

use std::ops::{Add, Mul};

use crate::model::lanes::{F64x4, Mask4, U64x4};

/// The elementary functions a formula needs.
pub trait Math {
    /// True for the reference implementation ([`Libm`]).
    const REFERENCE: bool;
    fn atan(x: f64) -> f64;
    fn sin(x: f64) -> f64;
    fn sin_cos(x: f64) -> (f64, f64);
    /// [`Math::sin_cos`] of four arguments: (sines, cosines), each lane
    /// the bits of `sin_cos` of its argument.
    #[inline(always)]
    fn sin_cos4(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
        let v = x.map(Self::sin_cos);
        (v.map(|v| v.0), v.map(|v| v.1))
    }
    fn exp(x: f64) -> f64;
    fn tanh(x: f64) -> f64;
    /// atan2(y, x), the angle of (x, y) in (-pi, pi].
    fn atan2(y: f64, x: f64) -> f64;
    /// sqrt(x^2 + y^2).
    fn hypot(x: f64, y: f64) -> f64;
}

/// The platform's libm, as `f64`'s methods call it: the reference.
pub struct Libm;

impl Math for Libm {
    const REFERENCE: bool = true;
    #[inline(always)]
    fn atan(x: f64) -> f64 {
        x.atan()
    }
    #[inline(always)]
    fn sin(x: f64) -> f64 {
        x.sin()
    }
    #[inline(always)]
    fn sin_cos(x: f64) -> (f64, f64) {
        x.sin_cos()
    }
    #[inline(always)]
    fn exp(x: f64) -> f64 {
        x.exp()
    }
    #[inline(always)]
    fn tanh(x: f64) -> f64 {
        x.tanh()
    }
    #[inline(always)]
    fn atan2(y: f64, x: f64) -> f64 {
        y.atan2(x)
    }
    #[inline(always)]
    fn hypot(x: f64, y: f64) -> f64 {
        x.hypot(y)
    }
}

/// The polynomial kernels of this module.
pub struct Fast;

impl Math for Fast {
    const REFERENCE: bool = false;
    #[inline(always)]
    fn atan(x: f64) -> f64 {
        atan(x)
    }
    #[inline(always)]
    fn sin(x: f64) -> f64 {
        sin(x)
    }
    #[inline(always)]
    fn sin_cos(x: f64) -> (f64, f64) {
        sin_cos(x)
    }
    #[inline(always)]
    fn sin_cos4(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
        let (s, c) = sin_cos4(F64x4(x));
        (s.0, c.0)
    }
    #[inline(always)]
    fn exp(x: f64) -> f64 {
        exp(x)
    }
    #[inline(always)]
    fn tanh(x: f64) -> f64 {
        tanh(x)
    }
    /// atan(y / x) in the right half-plane, libm's atan2 elsewhere.
    #[inline(always)]
    fn atan2(y: f64, x: f64) -> f64 {
        if x > 0.0 {
            atan(y / x)
        } else {
            y.atan2(x)
        }
    }
    /// Without hypot's rescaling: overflows only beyond 1e154, far from any
    /// slip or velocity of the model.
    #[inline(always)]
    fn hypot(x: f64, y: f64) -> f64 {
        (x * x + y * y).sqrt()
    }
}

// atan(t) = t + t z P(z), z = t^2, |t| <= tan(pi/8).
const ATAN_P: [f64; 12] = [
    -0.3333333333333333,
    0.19999999999999804,
    -0.14285714285659828,
    0.11111111105155447,
    -0.09090908753500877,
    0.07692296375032143,
    -0.06666424885738255,
    0.05878928997834775,
    -0.05230454270650244,
    0.04551593220626549,
    -0.034570561981427744,
    0.016285756855221028,
];
// sin(r) = r + r z S(z), z = r^2, |r| <= pi/4.
const SIN_S: [f64; 6] = [
    -0.16666666666666666,
    0.008333333333330948,
    -0.00019841269836758574,
    2.755731610255244e-06,
    -2.5051131845003624e-08,
    1.5918129294866608e-10,
];
// cos(r) = 1 - z/2 + z^2 K(z), z = r^2, |r| <= pi/4.
const COS_K: [f64; 6] = [
    0.041666666666666664,
    -0.0013888888888887398,
    2.480158729876569e-05,
    -2.7557317271729793e-07,
    2.08761462684032e-09,
    -1.1382632425521717e-11,
];
// exp(r) = 1 + r + r^2 X(r), |r| <= ln(2)/2.
const EXP_X: [f64; 10] = [
    0.5000000000000001,
    0.16666666666666669,
    0.041666666666624164,
    0.008333333333330065,
    0.0013888888917196719,
    0.00019841269863040545,
    2.4801521322368692e-05,
    2.7557268480310024e-06,
    2.7620075879983367e-07,
    2.5100375832561234e-08,
];

const TAN_PI_8: f64 = 0.41421356237309503;
const TAN_3PI_8: f64 = 2.414213562373095;
/// pi/2 and pi/4 as f64 and the remainders pi/2 - PI_2_HI, pi/4 - PI_4_HI.
const PI_2_HI: f64 = std::f64::consts::FRAC_PI_2;
const PI_2_LO: f64 = 6.123233995736766e-17;
const PI_4_HI: f64 = std::f64::consts::FRAC_PI_4;
const PI_4_LO: f64 = 3.061616997868383e-17;
/// pi/2 in three parts, the first two of 33 bits so that k * part is exact
/// for |k| < 2^20 (Cody and Waite's reduction).
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_3: f64 = 2.0222662487959506e-21;
/// ln 2 in two parts, the first of 32 bits.
const LN2_HI: f64 = 0.6931471806019545;
const LN2_LO: f64 = -4.2009150726810846e-11;
/// 1.5 * 2^52: adding it rounds a number below 2^51 to an integer in the
/// low bits of the sum's mantissa.
const ROUNDER: f64 = 6755399441055744.0;
/// Arguments of sin/cos beyond which the three-part reduction loses bits.
const TRIG_FAST_LIMIT: f64 = 1.0e5;
/// Below this |x| exp4 runs its kernel (libm beyond).
const EXP_FAST_LIMIT: f64 = 700.0;
/// From this |x| on tanh4 is +-1 exactly.
const TANH_LIMIT: f64 = 22.0;

/// What the polynomial schemes below need: f64 and its four lanes.
/// The four-lane kernels' constants, each stored in four lanes. AVX2's
/// arithmetic takes a full-width memory operand but no broadcast one, and
/// LLVM lowers a constant splat to a broadcast into a register at every
/// use (about a third of a tyre evaluation's instructions); read through
/// [`lanes4`], whose pointer the optimiser cannot see through, these are
/// ordinary memory operands of the arithmetic. The same values, so the
/// same bits.
#[repr(C)]
struct Lanes4Constants {
    atan_p: [F64x4; 12],
    sin_s: [F64x4; 6],
    cos_k: [F64x4; 6],
    exp_x: [F64x4; 10],
    tan_pi_8: F64x4,
    tan_3pi_8: F64x4,
    pi_2_hi: F64x4,
    pi_2_lo: F64x4,
    pi_4_hi: F64x4,
    pi_4_lo: F64x4,
    pio2_1: F64x4,
    pio2_2: F64x4,
    pio2_3: F64x4,
    frac_2_pi: F64x4,
    log2_e: F64x4,
    ln2_hi: F64x4,
    ln2_lo: F64x4,
    rounder: F64x4,
    one: F64x4,
    half: F64x4,
    two: F64x4,
    trig_fast_limit: F64x4,
    exp_fast_limit: F64x4,
    tanh_limit: F64x4,
}

const fn splat_each<const N: usize>(c: [f64; N]) -> [F64x4; N] {
    let mut out = [F64x4([0.0; 4]); N];
    let mut i = 0;
    while i < N {
        out[i] = F64x4([c[i]; 4]);
        i += 1;
    }
    out
}

static LANES4: Lanes4Constants = Lanes4Constants {
    atan_p: splat_each(ATAN_P),
    sin_s: splat_each(SIN_S),
    cos_k: splat_each(COS_K),
    exp_x: splat_each(EXP_X),
    tan_pi_8: F64x4([TAN_PI_8; 4]),
    tan_3pi_8: F64x4([TAN_3PI_8; 4]),
    pi_2_hi: F64x4([PI_2_HI; 4]),
    pi_2_lo: F64x4([PI_2_LO; 4]),
    pi_4_hi: F64x4([PI_4_HI; 4]),
    pi_4_lo: F64x4([PI_4_LO; 4]),
    pio2_1: F64x4([PIO2_1; 4]),
    pio2_2: F64x4([PIO2_2; 4]),
    pio2_3: F64x4([PIO2_3; 4]),
    frac_2_pi: F64x4([std::f64::consts::FRAC_2_PI; 4]),
    log2_e: F64x4([std::f64::consts::LOG2_E; 4]),
    ln2_hi: F64x4([LN2_HI; 4]),
    ln2_lo: F64x4([LN2_LO; 4]),
    rounder: F64x4([ROUNDER; 4]),
    one: F64x4([1.0; 4]),
    half: F64x4([0.5; 4]),
    two: F64x4([2.0; 4]),
    trig_fast_limit: F64x4([TRIG_FAST_LIMIT; 4]),
    exp_fast_limit: F64x4([EXP_FAST_LIMIT; 4]),
    tanh_limit: F64x4([TANH_LIMIT; 4]),
};

/// [`LANES4`] through a pointer the optimiser cannot trace back to the
/// static (an empty `asm!` hands it back), so that it cannot fold the
/// values into broadcast constants. Not `pure`: each call is a pointer of
/// its own, so that the loads of one kernel are not merged with
/// another's into registers held (and spilled) across the whole caller;
/// each constant stays a memory operand at its use.
// The pointer is handed through, never read in the assembly: `nomem` holds.
#[allow(clippy::pointers_in_nomem_asm_block)]
#[inline(always)]
fn lanes4() -> &'static Lanes4Constants {
    #[allow(unused_mut)]
    let mut p: *const Lanes4Constants = &LANES4;
    #[cfg(any(target_arch = "x86_64", target_arch = "aarch64"))]
    // SAFETY: the assembly is empty: it reads and writes nothing, and `p`
    // comes back as it went in.
    unsafe {
        std::arch::asm!("/* {0} */", inout(reg) p, options(nomem, nostack, preserves_flags));
    }
    // SAFETY: `p` points at the static LANES4, which nothing writes.
    unsafe { &*p }
}

trait Ring: Copy + Add<Output = Self> + Mul<Output = Self> {
    /// self * a + b, rounded after the product and after the sum: not a
    /// fused multiply-add, so that the SSE2 baseline (what CPUs without
    /// AVX2 and FMA run) computes the AVX2 copy's bits at full speed
    /// instead of through libm's `fma`, which is a software routine on
    /// exactly those CPUs.
    fn mul_plus(self, a: Self, b: Self) -> Self;
}

impl Ring for f64 {
    #[inline(always)]
    fn mul_plus(self, a: Self, b: Self) -> Self {
        self * a + b
    }
}

impl Ring for F64x4 {
    #[inline(always)]
    fn mul_plus(self, a: Self, b: Self) -> Self {
        F64x4::mul_plus(self, a, b)
    }
}

// The polynomials with coefficients `k` (constant term first) by Estrin's
// scheme: adjacent terms paired with x, the pairs with x^2, then x^4 and
// x^8. The chain of dependent operations is log2(N) multiply-adds long
// where Horner's is N - 1: the kernels are bound by latency, not by the
// few extra multiplications. Written out, so that nothing is left to the
// optimiser's unrolling.

#[inline(always)]
fn estrin6<T: Ring>(k: &[T; 6], x: T) -> T {
    let x2 = x * x;
    let x4 = x2 * x2;
    let p0 = k[1].mul_plus(x, k[0]);
    let p1 = k[3].mul_plus(x, k[2]);
    let p2 = k[5].mul_plus(x, k[4]);
    p2.mul_plus(x4, p1.mul_plus(x2, p0))
}

#[inline(always)]
fn estrin10<T: Ring>(k: &[T; 10], x: T) -> T {
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let p0 = k[1].mul_plus(x, k[0]);
    let p1 = k[3].mul_plus(x, k[2]);
    let p2 = k[5].mul_plus(x, k[4]);
    let p3 = k[7].mul_plus(x, k[6]);
    let p4 = k[9].mul_plus(x, k[8]);
    let q0 = p1.mul_plus(x2, p0);
    let q1 = p3.mul_plus(x2, p2);
    p4.mul_plus(x8, q1.mul_plus(x4, q0))
}

#[inline(always)]
fn estrin12<T: Ring>(k: &[T; 12], x: T) -> T {
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let p0 = k[1].mul_plus(x, k[0]);
    let p1 = k[3].mul_plus(x, k[2]);
    let p2 = k[5].mul_plus(x, k[4]);
    let p3 = k[7].mul_plus(x, k[6]);
    let p4 = k[9].mul_plus(x, k[8]);
    let p5 = k[11].mul_plus(x, k[10]);
    let q0 = p1.mul_plus(x2, p0);
    let q1 = p3.mul_plus(x2, p2);
    let q2 = p5.mul_plus(x2, p4);
    q2.mul_plus(x8, q1.mul_plus(x4, q0))
}

/// atan(x), |error| below 2 ulp; NaN for NaN, +-pi/2 at +-infinity: the
/// argument reduction of [`atan_ratio`] at x = 1 (t = -1/x beyond
/// tan(3pi/8), (x - 1)/(x + 1) between, x itself below), whose products
/// and quotient by 1 are exact.
#[inline(always)]
pub fn atan(x: f64) -> f64 {
    atan_ratio(x, 1.0)
}

/// atan(y / x) for x > 0 with the one division of the argument reduction
/// (a lane of [`atan_ratio4`], lane by lane its bits): atan off the
/// quotient would divide twice in series. Within 2 ulp of atan2(y, x).
#[inline(always)]
pub fn atan_ratio(y: f64, x: f64) -> f64 {
    let ay = y.abs();
    let big = ay > TAN_3PI_8 * x;
    let mid = ay > TAN_PI_8 * x;
    let (num, den, off_hi, off_lo) = if big {
        (-x, ay, PI_2_HI, PI_2_LO)
    } else if mid {
        (ay - x, ay + x, PI_4_HI, PI_4_LO)
    } else {
        (ay, x, 0.0, 0.0)
    };
    let t = num / den;
    let z = t * t;
    let r = off_hi + (t + Ring::mul_plus(t * z, estrin12(&ATAN_P, z), off_lo));
    r.copysign(y)
}

/// sin and cos of r, |r| <= pi/4.
#[inline(always)]
fn sin_cos_kernel(r: f64) -> (f64, f64) {
    let z = r * r;
    let s = Ring::mul_plus(r * z, estrin6(&SIN_S, z), r);
    let c = Ring::mul_plus(z * z, estrin6(&COS_K, z), 1.0 - 0.5 * z);
    (s, c)
}

/// (k mod 4, x - k pi/2) with k the nearest integer to x 2/pi.
#[inline(always)]
fn quadrant(x: f64) -> (u64, f64) {
    let shifted = x * std::f64::consts::FRAC_2_PI + ROUNDER;
    let k = shifted - ROUNDER;
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    (shifted.to_bits() & 3, r)
}

/// sin(x) and cos(x), each within 2 ulp for |x| < 1e5 (libm beyond).
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    // NaN and infinities take this branch too.
    if x.is_nan() || x.abs() >= TRIG_FAST_LIMIT {
        return x.sin_cos();
    }
    let (q, r) = quadrant(x);
    let (s, c) = sin_cos_kernel(r);
    // sin(r + k pi/2) cycles through s, c, -s, -c; cos through c, -s, -c, s.
    let (sin_abs, cos_abs) = if q & 1 == 0 { (s, c) } else { (c, s) };
    let sin = if q & 2 == 0 { sin_abs } else { -sin_abs };
    let cos = if (q + 1) & 2 == 0 { cos_abs } else { -cos_abs };
    (sin, cos)
}

/// sin(x), within 2 ulp for |x| < 1e5 (libm beyond).
#[inline(always)]
pub fn sin(x: f64) -> f64 {
    sin_cos(x).0
}

/// exp(x), within 2 ulp for |x| < 700 (libm beyond, where it overflows,
/// underflows to subnormals or is NaN).
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    if x.is_nan() || x.abs() >= 700.0 {
        return x.exp();
    }
    exp_kernel(x)
}

/// tanh(x), within 3 ulp of libm; +-1 exactly from |x| = 22 on, where the
/// true value rounds to it.
#[inline(always)]
pub fn tanh(x: f64) -> f64 {
    let ax = x.abs();
    if ax.is_nan() {
        return x;
    }
    if ax >= 22.0 {
        return 1.0f64.copysign(x);
    }
    // tanh |x| = e / (e + 2) with e = expm1(2 |x|): no cancellation near 0.
    let e = expm1_small_positive(2.0 * ax);
    (e / (e + 2.0)).copysign(x)
}

/// [`tanh`] of four lanes, lane by lane the same bits: four smooth
/// signs in one evaluation.
#[inline(always)]
pub fn tanh4(x: F64x4) -> F64x4 {
    let l = lanes4();
    let ax = x.abs();
    let limit = l.tanh_limit;
    let saturated = ax.ge(limit);
    let one = l.one.copysign(x);
    if saturated.all() {
        return one;
    }
    // NaN lanes are neither inside nor saturated: they return x.
    let inside = ax.lt(limit);
    let a = l.two * inside.select(ax, F64x4::splat(0.0));
    // expm1_small_positive without its branch at k = 0, where the scale
    // is exactly 1 and the general formula gives the same bits.
    let rounder = l.rounder;
    let shifted = a * l.log2_e + rounder;
    let k = shifted - rounder;
    let r = (a - k * l.ln2_hi) - k * l.ln2_lo;
    let expm1_r = Ring::mul_plus(r * r, estrin10(&l.exp_x, r), r);
    let k_int = shifted
        .to_bits()
        .wrapping_sub(U64x4::splat(ROUNDER.to_bits()));
    let scale = F64x4::from_bits(k_int.wrapping_add(U64x4::splat(1023)).shift_left(52));
    let e = scale * expm1_r + (scale - l.one);
    let t = (e / (e + l.two)).copysign(x);
    inside.select(t, saturated.select(one, x))
}

/// exp(x) - 1 for 0 <= x < 45, without the cancellation of exp(x) - 1.
#[inline(always)]
fn expm1_small_positive(x: f64) -> f64 {
    let shifted = x * std::f64::consts::LOG2_E + ROUNDER;
    let k = shifted - ROUNDER;
    let r = (x - k * LN2_HI) - k * LN2_LO;
    let expm1_r = Ring::mul_plus(r * r, estrin10(&EXP_X, r), r);
    let k_int = shifted.to_bits().wrapping_sub(ROUNDER.to_bits()) as i64;
    if k_int == 0 {
        return expm1_r;
    }
    let scale = f64::from_bits(((k_int + 1023) as u64) << 52);
    scale * expm1_r + (scale - 1.0)
}

/// exp(x) for |x| < 700.
#[inline(always)]
fn exp_kernel(x: f64) -> f64 {
    let shifted = x * std::f64::consts::LOG2_E + ROUNDER;
    let k = shifted - ROUNDER;
    let r = (x - k * LN2_HI) - k * LN2_LO;
    let p = 1.0 + Ring::mul_plus(r * r, estrin10(&EXP_X, r), r);
    // 2^k from the integer k in the low bits of `shifted`.
    let k_int = shifted.to_bits().wrapping_sub(ROUNDER.to_bits()) as i64;
    let scale = f64::from_bits(((k_int + 1023) as u64) << 52);
    p * scale
}

/// [`atan`] of four lanes, lane by lane the same bits.
#[inline(always)]
pub fn atan4(x: F64x4) -> F64x4 {
    atan_ratio4(x, lanes4().one)
}

/// atan(y / x) of four lanes for x > 0, from y and x with the one division
/// of the argument reduction: t = y / x, (y - x) / (y + x) or -x / y in
/// place of the reduction of the quotient, which would divide twice in
/// series. Within 2 ulp of atan2(y, x), as [`atan`].
#[inline(always)]
pub fn atan_ratio4(y: F64x4, x: F64x4) -> F64x4 {
    let l = lanes4();
    let ay = y.abs();
    let big = ay.gt(l.tan_3pi_8 * x);
    let mid = ay.gt(l.tan_pi_8 * x);
    let num = big.select(-x, mid.select(ay - x, ay));
    let den = big.select(ay, mid.select(ay + x, x));
    let zero = F64x4::splat(0.0);
    let off_hi = big.select(l.pi_2_hi, mid.select(l.pi_4_hi, zero));
    let off_lo = big.select(l.pi_2_lo, mid.select(l.pi_4_lo, zero));
    let t = num / den;
    let z = t * t;
    let r = off_hi + (t + Ring::mul_plus(t * z, estrin12(&l.atan_p, z), off_lo));
    r.copysign(y)
}

/// The quadrant bits q (k mod 4 in the low bits) and sin, cos of the
/// reduced argument, four lanes: [`quadrant`] and [`sin_cos_kernel`]'s
/// operations lane by lane.
#[inline(always)]
fn sin_cos_kernel4(l: &Lanes4Constants, x: F64x4) -> (U64x4, F64x4, F64x4) {
    let rounder = l.rounder;
    let shifted = x * l.frac_2_pi + rounder;
    let k = shifted - rounder;
    let r = ((x - k * l.pio2_1) - k * l.pio2_2) - k * l.pio2_3;
    let z = r * r;
    let s = Ring::mul_plus(r * z, estrin6(&l.sin_s, z), r);
    let c = Ring::mul_plus(z * z, estrin6(&l.cos_k, z), l.one - l.half * z);
    let q = shifted.to_bits();
    (q, s, c)
}

/// [`sin`] of four lanes, lane by lane the same bits: the kernel for all
/// four when every lane is in its range, else [`sin`] lane by lane.
#[inline(always)]
pub fn sin4(x: F64x4) -> F64x4 {
    let l = lanes4();
    if !x.abs().lt(l.trig_fast_limit).all() {
        return F64x4(x.0.map(sin));
    }
    let (q, s, c) = sin_cos_kernel4(l, x);
    let v = Mask4::from_low_bit(q).select(c, s);
    // Quadrants 2 and 3 negate: bit 1 of q into the sign bit.
    let sign = (q & U64x4::splat(2)).shift_left(62);
    F64x4::from_bits(v.to_bits().xor(sign))
}

/// [`sin_cos`] of four lanes, lane by lane the same bits: the kernel for
/// all four when every lane is in its range, else [`sin_cos`] lane by lane
/// (out of line: the rare case must not crowd the common one's registers).
#[inline(always)]
pub fn sin_cos4(x: F64x4) -> (F64x4, F64x4) {
    let l = lanes4();
    if !x.abs().lt(l.trig_fast_limit).all() {
        return sin_cos4_by_lane(x);
    }
    let (q, s, c) = sin_cos_kernel4(l, x);
    let odd = Mask4::from_low_bit(q);
    let (sin_abs, cos_abs) = (odd.select(c, s), odd.select(s, c));
    // As sin_cos: sin negated in quadrants 2 and 3, cos in 1 and 2, by
    // the sign bit.
    let two = U64x4::splat(2);
    let sin_sign = (q & two).shift_left(62);
    let cos_sign = (q.wrapping_add(U64x4::splat(1)) & two).shift_left(62);
    (
        F64x4::from_bits(sin_abs.to_bits().xor(sin_sign)),
        F64x4::from_bits(cos_abs.to_bits().xor(cos_sign)),
    )
}

#[cold]
#[inline(never)]
fn sin_cos4_by_lane(x: F64x4) -> (F64x4, F64x4) {
    let v = x.0.map(sin_cos);
    (F64x4(v.map(|v| v.0)), F64x4(v.map(|v| v.1)))
}

/// [`exp`] of four lanes, as [`sin4`].
#[inline(always)]
pub fn exp4(x: F64x4) -> F64x4 {
    let l = lanes4();
    if !x.abs().lt(l.exp_fast_limit).all() {
        return F64x4(x.0.map(exp));
    }
    let rounder = l.rounder;
    let shifted = x * l.log2_e + rounder;
    let k = shifted - rounder;
    let r = (x - k * l.ln2_hi) - k * l.ln2_lo;
    let p = l.one + Ring::mul_plus(r * r, estrin10(&l.exp_x, r), r);
    let k_int = shifted
        .to_bits()
        .wrapping_sub(U64x4::splat(ROUNDER.to_bits()));
    let scale = F64x4::from_bits(k_int.wrapping_add(U64x4::splat(1023)).shift_left(52));
    p * scale
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance of `a` from `b` in units in the last place of `b`.
    fn ulps(a: f64, b: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        let ulp = (b.abs() * f64::EPSILON).max(f64::MIN_POSITIVE);
        (a - b).abs() / ulp
    }

    /// Largest error in ulp of `f` against `reference` over `n` points
    /// spread geometrically over [lo, hi] (both signs) and a uniform sweep.
    fn worst(f: fn(f64) -> f64, reference: fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> f64 {
        let ratio = (hi / lo).powf(1.0 / n as f64);
        let mut x = lo;
        let mut w: f64 = 0.0;
        for i in 0..n {
            for v in [x, -x, hi * i as f64 / n as f64] {
                w = w.max(ulps(f(v), reference(v)));
            }
            x *= ratio;
        }
        w
    }

    #[test]
    fn atan_is_within_two_ulp_everywhere() {
        assert!(worst(atan, f64::atan, 1e-300, 1e300, 2_000_000) <= 2.0);
        assert!(worst(atan, f64::atan, 1e-3, 10.0, 2_000_000) <= 2.0);
        assert_eq!(atan(0.0), 0.0);
        assert_eq!(atan(f64::INFINITY), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan(f64::NEG_INFINITY), -std::f64::consts::FRAC_PI_2);
        assert!(atan(f64::NAN).is_nan());
    }

    #[test]
    fn sin_and_cos_are_within_two_ulp_of_libm() {
        // Near the zeros of sin and cos the ulp of the result shrinks, so
        // the error is measured against max(|value|, 2^-30).
        let mut w: f64 = 0.0;
        let n = 2_000_000;
        for i in 0..=n {
            let x = -50.0 + 100.0 * i as f64 / n as f64;
            let (s, c) = sin_cos(x);
            let (rs, rc) = x.sin_cos();
            let scale = |v: f64| v.abs().max(1.0 / (1u64 << 30) as f64) * f64::EPSILON;
            w = w
                .max((s - rs).abs() / scale(rs))
                .max((c - rc).abs() / scale(rc));
            assert_eq!(sin(x), s);
        }
        assert!(w <= 2.0, "sin/cos error {w} ulp");
        assert!(worst(sin, f64::sin, 1e-300, 0.7, 1_000_000) <= 2.0);
        assert_eq!(sin_cos(1e6), 1e6f64.sin_cos());
        assert!(sin(f64::NAN).is_nan() && sin(f64::INFINITY).is_nan());
    }

    #[test]
    fn four_lane_sin_cos_gives_the_scalar_bits() {
        let check = |x: [f64; 4]| {
            let (s, c) = sin_cos4(F64x4(x));
            let (fs, fc) = Fast::sin_cos4(x);
            let (ls, lc) = Libm::sin_cos4(x);
            for l in 0..4 {
                let (es, ec) = sin_cos(x[l]);
                let bits = |v: f64| v.to_bits();
                assert_eq!(
                    (bits(s.0[l]), bits(c.0[l])),
                    (bits(es), bits(ec)),
                    "{}",
                    x[l]
                );
                assert_eq!((bits(fs[l]), bits(fc[l])), (bits(es), bits(ec)), "{}", x[l]);
                let (rs, rc) = x[l].sin_cos();
                assert_eq!((bits(ls[l]), bits(lc[l])), (bits(rs), bits(rc)), "{}", x[l]);
            }
        };
        // Every quadrant, both signs, zeros, and the libm fallbacks.
        for k in -40..40 {
            let a = k as f64 * 0.4 + 0.013;
            check([a, -a, a * 0.5, a + std::f64::consts::FRAC_PI_2]);
        }
        check([0.0, -0.0, 1e-300, -3.0]);
        check([0.3, 2e5, -1.0, 4.0]);
        check([f64::NAN, 0.1, f64::INFINITY, -0.2]);
    }

    #[test]
    fn four_lane_versions_give_the_scalar_bits() {
        let xs = [
            -1e300,
            -3.7,
            -2.5,
            -0.7,
            -0.2,
            -0.0,
            0.0,
            1e-9,
            0.3,
            0.5,
            0.9,
            2.9,
            40.0,
            1e4,
            6.5,
            f64::INFINITY,
        ];
        for w in xs.windows(4) {
            let x = F64x4([w[0], w[1], w[2], w[3]]);
            let (s, e, a) = (sin4(x), exp4(x), atan4(x));
            for i in 0..4 {
                let xi = x.0[i];
                assert_eq!(s.0[i].to_bits(), sin(xi).to_bits(), "sin({xi})");
                assert_eq!(e.0[i].to_bits(), exp(xi).to_bits(), "exp({xi})");
                assert_eq!(a.0[i].to_bits(), atan(xi).to_bits(), "atan({xi})");
            }
        }
        let mut x = -20.0;
        while x < 20.0 {
            let v = F64x4([x, x + 0.001, -x * 0.37, x * 3.1]);
            let (s, e, a) = (sin4(v), exp4(v), atan4(v));
            for i in 0..4 {
                assert_eq!(s.0[i].to_bits(), sin(v.0[i]).to_bits());
                assert_eq!(e.0[i].to_bits(), exp(v.0[i]).to_bits());
                assert_eq!(a.0[i].to_bits(), atan(v.0[i]).to_bits());
            }
            x += 0.0137;
        }
        // A lane out of the kernels' range sends all four to the scalar path.
        let x = F64x4([0.3, 2e5, f64::NAN, -800.0]);
        let (s, e) = (sin4(x), exp4(x));
        assert_eq!((s.0[0], s.0[1]), (sin(0.3), 2e5f64.sin()));
        assert!(s.0[2].is_nan() && e.0[2].is_nan());
        assert_eq!((e.0[0], e.0[3]), (exp(0.3), 0.0));
    }

    #[test]
    fn atan_of_a_ratio_is_within_two_ulp_of_atan2() {
        // Every reduction branch, both signs, and x across the magnitudes
        // of the slip denominators and peak-slip reciprocals.
        let mut w: f64 = 0.0;
        let n = 200_000;
        for x in [1e-3, 0.07, 1.0, 3.0, 41.0, 1e4] {
            for i in 0..n {
                let q = 1e-6 * (1e8f64).powf(i as f64 / n as f64);
                let y = F64x4([q * x, -q * x, 0.5 * q * x, -2.0 * q * x]);
                let a = atan_ratio4(y, F64x4::splat(x));
                for k in 0..4 {
                    w = w.max(ulps(a.0[k], y.0[k].atan2(x)));
                }
            }
        }
        assert!(w <= 2.0, "atan(y / x) error {w} ulp");
        let a = atan_ratio4(F64x4([0.0, -0.0, 1e300, -1e300]), F64x4::splat(2.0));
        assert_eq!(a.0[0].to_bits(), 0f64.to_bits());
        assert_eq!(a.0[1].to_bits(), (-0f64).to_bits());
        assert_eq!(a.0[2], std::f64::consts::FRAC_PI_2);
        assert_eq!(a.0[3], -std::f64::consts::FRAC_PI_2);
    }

    #[test]
    fn tanh_is_within_three_ulp_and_saturates_exactly() {
        let mut w: f64 = 0.0;
        let n = 2_000_000;
        for i in 0..=n {
            let x = -25.0 + 50.0 * i as f64 / n as f64;
            w = w.max(ulps(tanh(x), x.tanh()));
        }
        assert!(w <= 3.0, "tanh error {w} ulp");
        assert!(worst(tanh, f64::tanh, 1e-300, 30.0, 1_000_000) <= 3.0);
        assert_eq!(tanh(0.0), 0.0);
        assert_eq!(tanh(-22.0), -1.0);
        assert_eq!(tanh(f64::INFINITY), 1.0);
        assert!(tanh(f64::NAN).is_nan());
    }

    #[test]
    fn atan2_of_fast_agrees_with_libm() {
        let mut w: f64 = 0.0;
        for i in 0..2000 {
            let a = std::f64::consts::PI * (i as f64 / 1000.0 - 1.0);
            for r in [1e-3, 1.0, 7.0] {
                let (y, x) = (r * a.sin(), r * a.cos());
                w = w.max(ulps(Fast::atan2(y, x), y.atan2(x)));
            }
        }
        assert!(w <= 3.0, "atan2 error {w} ulp");
    }

    #[test]
    fn exp_is_within_two_ulp_and_falls_back_at_the_ends() {
        let mut w: f64 = 0.0;
        let n = 2_000_000;
        for i in 0..=n {
            let x = -699.0 + 1398.0 * i as f64 / n as f64;
            w = w.max(ulps(exp(x), x.exp()));
        }
        assert!(w <= 2.0, "exp error {w} ulp");
        assert!(worst(exp, f64::exp, 1e-300, 1.0, 1_000_000) <= 2.0);
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(800.0), f64::INFINITY);
        assert_eq!(exp(-800.0), 0.0);
        assert!(exp(f64::NAN).is_nan());
    }

    /// Arguments with the edge cases: signed zeros, subnormals, the
    /// saturation at +-22 and either side of it, infinities, NaN.
    const EDGES: [f64; 25] = [
        f64::NAN,
        f64::NEG_INFINITY,
        -1e300,
        -22.0,
        -21.999999999999996,
        -3.7,
        -0.5,
        -1e-9,
        -5e-324,
        -0.0,
        0.0,
        5e-324,
        2.2250738585072014e-308,
        1e-300,
        1e-9,
        0.3,
        0.34657359027997264,
        1.0,
        2.9,
        19.5,
        21.999999999999996,
        22.0,
        40.0,
        f64::INFINITY,
        -f64::NAN,
    ];

    #[test]
    fn tanh4_gives_the_scalar_bits() {
        let check = |v: F64x4| {
            let t = tanh4(v);
            for i in 0..4 {
                let s = tanh(v.0[i]);
                assert_eq!(t.0[i].to_bits(), s.to_bits(), "tanh({})", v.0[i]);
            }
        };
        for w in EDGES.windows(4) {
            check(F64x4([w[0], w[1], w[2], w[3]]));
        }
        // All four saturated (the early return), and mixed with NaN.
        check(F64x4([22.0, -30.0, f64::INFINITY, -1e300]));
        check(F64x4([22.0, f64::NAN, 30.0, -22.0]));
        let mut x = -25.0;
        while x < 25.0 {
            check(F64x4([x, x + 1e-3, -x * 0.37, x * 3.1e-5]));
            x += 0.0137;
        }
    }

    #[test]
    fn atan_ratio_is_a_lane_of_atan_ratio4_and_within_two_ulp() {
        let mut w: f64 = 0.0;
        for i in 0..20_000 {
            // Angles over the right half-plane, radii from 1e-3 to 7.
            let a = std::f64::consts::PI * (i as f64 / 20_000.0 - 0.5) * 0.9999;
            for r in [1e-3, 1.0, 7.0] {
                let (y, x) = (r * a.sin(), r * a.cos());
                let v = atan_ratio(y, x);
                let lanes = atan_ratio4(F64x4([y, -y, y * 0.5, 0.0]), F64x4::splat(x));
                assert_eq!(v.to_bits(), lanes.0[0].to_bits(), "({y}, {x})");
                assert_eq!(atan_ratio(-y, x).to_bits(), lanes.0[1].to_bits());
                assert_eq!(atan_ratio(y * 0.5, x).to_bits(), lanes.0[2].to_bits());
                w = w.max(ulps(v, y.atan2(x)));
            }
        }
        assert!(w <= 2.0, "atan_ratio error {w} ulp");
        for y in EDGES {
            let lanes = atan_ratio4(F64x4([y, y, y, y]), F64x4::splat(1.0));
            assert_eq!(atan_ratio(y, 1.0).to_bits(), lanes.0[0].to_bits(), "{y}");
        }
        assert_eq!(atan_ratio(0.0, 1.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(atan_ratio(-0.0, 1.0).to_bits(), (-0.0f64).to_bits());
    }
}
