//! The fast Magic Formula: the formula of `reference.rs` in four lanes
//! ([`F64x4`], one per wheel) with the polynomial kernels of `fastmath`
//! and the peak slips tabulated at construction (from the reference's
//! Newton solve, checked against it), what the model steps with.
//!
//! The tables depend on two coefficient sets and the fitted load range
//! only, and cost about 160 us to build and check: they are built once per
//! distinct set and shared (`PeakSlipTables`, a small process-wide cache),
//! so that a reset, a re-initialization or a deserialization with the same
//! tyre pays a look-up, not the build.

use std::sync::{Arc, Mutex};

use super::reference::{peak_u, tyre_forces, tyre_forces_on};
use super::{MagicFormulaCoefficients, Stiffness, TyreForces, TyreParams};
use crate::model::fastmath::{self, Math};
use crate::model::lanes::{F64x4, Mask4};

/// Intervals of the peak-slip tables over [0, max_fit_load_kn].
const PEAK_TABLE_INTERVALS: usize = 256;
/// Largest relative error of a table's peak slip against Newton's, checked
/// at construction between the nodes; a table that misses it is not used.
const PEAK_TABLE_TOLERANCE: f64 = 1e-13;

/// The peak slip u*(Fz) of one channel, tabulated at construction from the
/// channel's coefficients: a cubic Hermite interpolant of 1/u* (values and
/// exact slopes at the nodes; 1/u* stays smooth where u* grows steeply as E
/// nears 1) followed by one Newton step, whose quadratic convergence takes
/// the interpolant's error (up to 1.2e-7 at light loads for the lateral set)
/// to the f64 rounding. Channels where the curve has no peak somewhere in
/// the load range (E >= 1), or whose table misses [`PEAK_TABLE_TOLERANCE`],
/// keep the full Newton solve.
#[derive(Clone, Debug)]
struct PeakSlipTable {
    /// tan(pi / (2 C)), the value of phi at the peak.
    target: f64,
    step_kn: f64,
    /// 1 / step_kn: the table's index is a product, not a division.
    inv_step_kn: f64,
    /// (1/u*, d(1/u*)/dFz per kN) at the nodes; `None`: Newton at every call.
    nodes: Option<[[f64; 2]; PEAK_TABLE_INTERVALS + 1]>,
}

impl PeakSlipTable {
    fn new(set: &MagicFormulaCoefficients, max_fit_load_kn: f64) -> Self {
        let target = (std::f64::consts::PI / (2.0 * set.shape_c)).tan();
        let step_kn = max_fit_load_kn / PEAK_TABLE_INTERVALS as f64;
        let a = &set.a;
        let e_at = |fz: f64| a[5] * fz * fz + a[6] * fz + a[7];
        let mut table = Self {
            target,
            step_kn,
            inv_step_kn: 1.0 / step_kn,
            nodes: None,
        };
        // E is a quadratic in Fz: its largest value on the range is at an
        // end or at the vertex.
        let mut e_max = e_at(0.0).max(e_at(max_fit_load_kn));
        if a[5] != 0.0 {
            let vertex = -a[6] / (2.0 * a[5]);
            if (0.0..=max_fit_load_kn).contains(&vertex) {
                e_max = e_max.max(e_at(vertex));
            }
        }
        if !(target.is_finite() && target > 0.0 && e_max < 1.0) {
            return table;
        }
        let mut nodes = [[0.0; 2]; PEAK_TABLE_INTERVALS + 1];
        for (i, node) in nodes.iter_mut().enumerate() {
            let fz = i as f64 * step_kn;
            let e = e_at(fz);
            let u = peak_u(e, target);
            // Implicit differentiation of phi(u, E) = target.
            let du_de = (u - u.atan()) / (1.0 - e * u * u / (1.0 + u * u));
            *node = [1.0 / u, -du_de * (2.0 * a[5] * fz + a[6]) / (u * u)];
        }
        table.nodes = Some(nodes);
        // Checked at the middle of each interval, where a cubic Hermite
        // interpolant's error peaks, through the lanes the model steps
        // with: this runs at every instantiation.
        let accurate = (0..PEAK_TABLE_INTERVALS / 4).all(|k| {
            let fz: [f64; 4] = std::array::from_fn(|l| ((4 * k + l) as f64 + 0.5) * step_kn);
            let e = fz.map(e_at);
            let rows = table.rows(F64x4(fz));
            let u = table.tabulated_u4(&nodes, &rows, F64x4(e), F64x4(e.map(|e| 1.0 - e)));
            (0..4).all(|l| {
                let exact = peak_u(e[l], target);
                (u.0[l] - exact).abs() <= PEAK_TABLE_TOLERANCE * exact
            })
        });
        if !accurate {
            table.nodes = None;
        }
        table
    }

    /// Where four loads `fz_kn` (0 <= fz_kn <= max_fit_load_kn, kN) fall
    /// in the table: each lane's interval and the cubic Hermite basis at
    /// its place in it. The same for every table of the same load range
    /// (the lateral and the longitudinal one): computed once for both.
    #[inline(always)]
    fn rows(&self, fz_kn: F64x4) -> TableRows {
        let s = fz_kn * F64x4::splat(self.inv_step_kn);
        let mut t = F64x4::splat(0.0);
        let mut k = [0; 4];
        // Indexed: the iterator form costs 18 instructions per step more.
        #[allow(clippy::needless_range_loop)]
        for i in 0..4 {
            k[i] = (s.0[i] as usize).min(PEAK_TABLE_INTERVALS - 1);
            t.0[i] = s.0[i] - k[i] as f64;
        }
        let h = F64x4::splat(self.step_kn);
        let (one, two, three) = (F64x4::splat(1.0), F64x4::splat(2.0), F64x4::splat(3.0));
        let t2 = t * t;
        let t3 = t2 * t;
        TableRows {
            k,
            basis: [
                two * t3 - three * t2 + one,
                (t3 - two * t2 + t) * h,
                three * t2 - two * t3,
                (t3 - t2) * h,
            ],
        }
    }

    /// u* from the table at the four loads of `rows`, where the channel's
    /// curvature factor is `e` and `one_minus_e` = 1 - e: the interpolant
    /// of 1/u* and one Newton step.
    #[inline(always)]
    fn tabulated_u4(
        &self,
        nodes: &[[f64; 2]; PEAK_TABLE_INTERVALS + 1],
        rows: &TableRows,
        e: F64x4,
        one_minus_e: F64x4,
    ) -> F64x4 {
        // The four lanes' table rows, then the interpolation and the Newton
        // step in lanes.
        let zero = F64x4::splat(0.0);
        let (mut w0, mut m0, mut w1, mut m1) = (zero, zero, zero, zero);
        for (i, &k) in rows.k.iter().enumerate() {
            [w0.0[i], m0.0[i]] = nodes[k];
            [w1.0[i], m1.0[i]] = nodes[k + 1];
        }
        let [b0, b1, b2, b3] = rows.basis;
        let w = b0 * w0 + b1 * m0 + b2 * w1 + b3 * m1;
        let one = F64x4::splat(1.0);
        // atan(1 / w) from w itself: the reciprocal and the kernel's
        // reduction run side by side, not in series.
        let u = one / w;
        let atan_u = fastmath::atan_ratio4(one, w);
        // phi = u - E (u - atan u) - target as E (atan u - u) + (u - target).
        let phi = e.mul_plus(atan_u - u, u - F64x4::splat(self.target));
        // Newton's step phi / phi' with phi' = (1 + (1 - E) u^2) / (1 + u^2)
        // as one quotient.
        let u2 = u * u;
        u - phi * (one + u2) / one_minus_e.mul_plus(u2, one)
    }

    /// The roots u* = B x* of four lanes (infinite where the curve has no
    /// peak): [`MagicFormulaFactors::peak_slip`] is u* / |B|.
    #[inline(always)]
    fn peak_u4(&self, f: &Factors4, rows: &TableRows) -> F64x4 {
        match &self.nodes {
            Some(nodes) => self.tabulated_u4(nodes, rows, f.e, f.one_minus_e),
            None => F64x4(f.e.0.map(|e| peak_u(e, self.target))),
        }
    }
}

/// A coefficient set's a1..a8 and C, each in four lanes, stored with the
/// tyre: the lanes' arithmetic reads them as memory operands, where
/// splatting them from the parameters at every evaluation costs a
/// broadcast per use (a9..a11, the camber terms, do not enter).
#[derive(Clone, Debug)]
struct SetLanes {
    a: [F64x4; 8],
    shape_c: f64,
    shape_c4: F64x4,
}

impl SetLanes {
    fn new(set: &MagicFormulaCoefficients) -> Self {
        Self {
            a: std::array::from_fn(|i| F64x4::splat(set.a[i])),
            shape_c: set.shape_c,
            shape_c4: F64x4::splat(set.shape_c),
        }
    }
}

/// Four loads' places in a peak-slip table ([`PeakSlipTable::rows`]):
/// each lane's interval and the cubic Hermite basis (value at the left
/// node, slope there times the step, value and slope times the step at the
/// right node).
struct TableRows {
    k: [usize; 4],
    basis: [F64x4; 4],
}

/// B, C, D, E of one channel at four loads (lane i = wheel i).
#[derive(Clone, Copy, Debug)]
struct Factors4 {
    b: F64x4,
    c: f64,
    d: F64x4,
    e: F64x4,
    /// 1 - E, for eq. 8's argument as (1 - E) B x + E atan(B x).
    one_minus_e: F64x4,
}

impl Factors4 {
    /// [`MagicFormulaFactors::new`] with the kernels of [`fastmath`], lane by lane.
    #[inline(always)]
    fn new(set: &SetLanes, law: Stiffness, fz: F64x4, mu: F64x4, stiffness_scale: f64) -> Self {
        let a = &set.a;
        let c = set.shape_c;
        let bcd = F64x4::splat(stiffness_scale)
            * match law {
                Stiffness::Lateral => a[2] * fastmath::sin4(a[3] * fastmath::atan4(a[4] * fz)),
                Stiffness::Exponential => (a[2] * fz * fz + a[3] * fz) * fastmath::exp4(-a[4] * fz),
            };
        let d = (a[0] * fz * fz + a[1] * fz) * mu;
        let e = a[5] * fz * fz + a[6] * fz + a[7];
        // 1 / (C D) is ready long before BCD's transcendental chain ends.
        let inv_cd = F64x4::splat(1.0) / (set.shape_c4 * d);
        let b = d
            .abs()
            .gt(F64x4::splat(1e-12))
            .select(bcd * inv_cd, F64x4::splat(0.0));
        let one_minus_e = F64x4::splat(1.0) - e;
        Self {
            b,
            c,
            d,
            e,
            one_minus_e,
        }
    }

    /// [`MagicFormulaFactors::eval`] at B x = `bx`, with the kernels of
    /// [`fastmath`], lane by lane.
    #[inline(always)]
    fn eval_at_bx(&self, bx: F64x4) -> F64x4 {
        let inner = self.e.mul_plus(fastmath::atan4(bx), self.one_minus_e * bx);
        self.d * fastmath::sin4(F64x4::splat(self.c) * fastmath::atan4(inner))
    }
}

/// The forces and moments of four tyres (index i = wheel i), each quantity
/// in its own array: four lanes stored side by side are what lets the
/// compiler keep the tyre computation in full-width vector registers.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TyreForces4 {
    /// Longitudinal forces, N.
    pub fx_n: [f64; 4],
    /// Lateral forces, N.
    pub fy_n: [f64; 4],
    /// Aligning moments, N m.
    pub mz_nm: [f64; 4],
}

impl TyreForces4 {
    /// The forces of wheel `i`.
    #[inline(always)]
    pub fn wheel(&self, i: usize) -> TyreForces {
        TyreForces {
            fx_n: self.fx_n[i],
            fy_n: self.fy_n[i],
            mz_nm: self.mz_nm[i],
        }
    }
}

/// What the forces of four tyres take from their normal loads alone
/// ([`Tyre::loads4`]): the same for every slip at those loads.
#[derive(Clone, Copy, Debug)]
pub struct TyreLoads4 {
    loaded: Mask4,
    load_scale: F64x4,
    lat: Factors4,
    lon: Factors4,
    ali: Factors4,
    /// 1 / peak slip angle, 1/deg, and 1 / peak slip ratio, 1/%: the
    /// normalised slips are products.
    inv_alpha_peak: F64x4,
    inv_kappa_peak: F64x4,
    /// B times the peak slip of each channel's axis (the lateral one for
    /// the aligning moment): B x at the combined slip s is s times these.
    bx_peak_lat: F64x4,
    bx_peak_lon: F64x4,
    bx_peak_ali: F64x4,
}

impl TyreLoads4 {
    /// Cornering stiffness, N/deg, and longitudinal slip stiffness, N/%, of
    /// the four tyres (BCD of the lateral and longitudinal channels, the
    /// load scaling applied; zero where unloaded): what the relaxation
    /// lengths follow.
    #[inline(always)]
    pub fn slip_stiffness4(&self) -> ([f64; 4], [f64; 4]) {
        let lat = self.lat.b * F64x4::splat(self.lat.c) * self.lat.d * self.load_scale;
        let lon = self.lon.b * F64x4::splat(self.lon.c) * self.lon.d * self.load_scale;
        let zero = F64x4::splat(0.0);
        (
            self.loaded.select(lat, zero).0,
            self.loaded.select(lon, zero).0,
        )
    }
}

/// The tyre the model steps with: [`TyreParams`] and what depends on them
/// alone (the peak-slip tables), computed once. Its forces are those of
/// [`tyre_forces`] with the polynomial kernels of
/// [`crate::model::fastmath`] and tabulated peak slips, within about 1e-15
/// relative (tests/tyre.rs bounds the difference).
#[derive(Clone, Debug)]
pub struct Tyre {
    params: TyreParams,
    /// 1 / [`TyreParams::load_scale`].
    inv_load_scale: f64,
    /// Shared with every tyre of the same coefficient sets and load range.
    peaks: Arc<PeakSlipTables>,
    /// The lateral, longitudinal and aligning sets in lanes.
    lateral: SetLanes,
    longitudinal: SetLanes,
    aligning: SetLanes,
}

/// The lateral and longitudinal peak-slip tables of one tyre: immutable
/// once built, shared through an [`Arc`] by every [`Tyre`] whose
/// [`PeakSlipKey`] is the same (threads included: nothing in it changes).
#[derive(Debug)]
struct PeakSlipTables {
    lateral: PeakSlipTable,
    longitudinal: PeakSlipTable,
}

/// What the peak-slip tables depend on, as bits: the lateral and the
/// longitudinal coefficient sets (a1..a11, C) and `max_fit_load_kn`.
/// Friction and stiffness scales, the rated load and the aligning set do
/// not enter the tables, so a sweep over them shares one.
type PeakSlipKey = [u64; 2 * 12 + 1];

fn peak_slip_key(p: &TyreParams) -> PeakSlipKey {
    let mut key = [0; 2 * 12 + 1];
    let values = p.lateral.a.iter().chain([&p.lateral.shape_c]);
    let values = values.chain(p.longitudinal.a.iter().chain([&p.longitudinal.shape_c]));
    for (k, v) in key.iter_mut().zip(values.chain([&p.max_fit_load_kn])) {
        *k = v.to_bits();
    }
    key
}

/// Distinct tyres whose tables the cache keeps: the model's vehicles and a
/// few fits at once (each about 8 KiB). A sweep over more coefficient sets
/// than this rebuilds, as every construction did before the cache; the
/// least recently used set goes first, so the cache never grows.
pub const PEAK_SLIP_CACHE_CAPACITY: usize = 16;

/// The cache: most recently used first. A lock held only to look up or to
/// insert, never while a table is built (two threads that miss at once
/// both build the same bits; the second insert finds the first).
static PEAK_SLIP_CACHE: Mutex<Vec<(PeakSlipKey, Arc<PeakSlipTables>)>> = Mutex::new(Vec::new());

fn peak_slip_cache() -> std::sync::MutexGuard<'static, Vec<(PeakSlipKey, Arc<PeakSlipTables>)>> {
    // A panic while the lock was held cannot leave a half-written entry
    // (entries are pushed whole): go on with the list.
    PEAK_SLIP_CACHE.lock().unwrap_or_else(|e| e.into_inner())
}

impl PeakSlipTables {
    fn build(p: &TyreParams) -> Self {
        // One load range for both: Tyre::loads4_on shares their rows.
        let tables = Self {
            lateral: PeakSlipTable::new(&p.lateral, p.max_fit_load_kn),
            longitudinal: PeakSlipTable::new(&p.longitudinal, p.max_fit_load_kn),
        };
        debug_assert_eq!(
            tables.lateral.inv_step_kn.to_bits(),
            tables.longitudinal.inv_step_kn.to_bits()
        );
        tables
    }

    /// The tables of `p`, from the cache or built (and then cached).
    fn shared(p: &TyreParams) -> Arc<Self> {
        let key = peak_slip_key(p);
        let hit = |cache: &mut Vec<(PeakSlipKey, Arc<Self>)>| {
            let i = cache.iter().position(|(k, _)| *k == key)?;
            let entry = cache.remove(i);
            let tables = Arc::clone(&entry.1);
            cache.insert(0, entry);
            Some(tables)
        };
        if let Some(tables) = hit(&mut peak_slip_cache()) {
            return tables;
        }
        let built = Arc::new(Self::build(p));
        let mut cache = peak_slip_cache();
        if let Some(tables) = hit(&mut cache) {
            return tables;
        }
        cache.truncate(PEAK_SLIP_CACHE_CAPACITY - 1);
        cache.insert(0, (key, Arc::clone(&built)));
        built
    }
}

/// Empties the peak-slip cache: the next [`Tyre::new`] of every tyre builds
/// its tables again (for the benchmark of a cold construction and the
/// cache's tests). Tyres alive keep theirs.
pub fn clear_peak_slip_cache() {
    // The list's own buffer goes too, not only its entries: an importer
    // that unloads the library next would otherwise lose it (valgrind's
    // "definitely lost" after dlclose).
    drop(std::mem::take(&mut *peak_slip_cache()));
}

/// The number of tyres whose tables are cached (at most
/// [`PEAK_SLIP_CACHE_CAPACITY`]).
pub fn peak_slip_cache_len() -> usize {
    peak_slip_cache().len()
}

impl Tyre {
    /// The tyre of `params`, its peak-slip tables from the cache when a
    /// tyre of the same coefficient sets was built before.
    pub fn new(params: &TyreParams) -> Self {
        Self::with_tables(params, PeakSlipTables::shared(params))
    }

    /// [`Tyre::new`] with tables built here, bypassing the cache (and
    /// leaving it as it is): the same bits, at the full cost.
    pub fn new_uncached(params: &TyreParams) -> Self {
        Self::with_tables(params, Arc::new(PeakSlipTables::build(params)))
    }

    fn with_tables(params: &TyreParams, peaks: Arc<PeakSlipTables>) -> Self {
        Self {
            inv_load_scale: 1.0 / params.load_scale(),
            peaks,
            lateral: SetLanes::new(&params.lateral),
            longitudinal: SetLanes::new(&params.longitudinal),
            aligning: SetLanes::new(&params.aligning),
            params: params.clone(),
        }
    }

    pub fn params(&self) -> &TyreParams {
        &self.params
    }

    /// Whether this tyre and `other` use the same peak-slip tables in
    /// memory (a cache hit), not merely equal ones.
    pub fn shares_peak_slip_tables(&self, other: &Tyre) -> bool {
        Arc::ptr_eq(&self.peaks, &other.peaks)
    }

    /// Whether the lateral and longitudinal peak slips come from their
    /// tables (false: Newton's method at every call).
    pub fn peak_slip_tabulated(&self) -> [bool; 2] {
        [
            self.peaks.lateral.nodes.is_some(),
            self.peaks.longitudinal.nodes.is_some(),
        ]
    }

    /// [`tyre_forces`] of this tyre, fast (one lane of [`Tyre::forces4`]).
    pub fn forces(&self, fz_n: f64, slip_angle_rad: f64, slip_ratio: f64) -> TyreForces {
        self.forces4(&[fz_n; 4], &[slip_angle_rad; 4], &[slip_ratio; 4])
            .wheel(0)
    }

    /// The forces of four tyres (lane i = wheel i) from their normal loads,
    /// N, slip angles, rad, and slip ratios: the formula of [`tyre_forces`]
    /// with the kernels of [`fastmath`] and the tabulated peak slips, in
    /// [`F64x4`] lanes so that the four wheels share vector registers.
    #[inline(always)]
    pub fn forces4(
        &self,
        fz_n: &[f64; 4],
        slip_angle_rad: &[f64; 4],
        slip_ratio: &[f64; 4],
    ) -> TyreForces4 {
        self.forces4_at(&self.loads4(fz_n), slip_angle_rad, slip_ratio)
    }

    /// What [`Tyre::forces4`] takes from the normal loads `fz_n` alone (N):
    /// the Magic Formula factors of the three channels and the peak slips.
    #[inline(always)]
    pub fn loads4(&self, fz_n: &[f64; 4]) -> TyreLoads4 {
        self.loads4_on(fz_n, &[1.0; 4])
    }

    /// [`Tyre::loads4`] on a road whose friction under wheel i is
    /// `friction[i]` times the tyre data's: a scale on the peak factors D
    /// (Pacejka's lambda_mu), the slip stiffnesses BCD kept.
    #[inline(always)]
    pub fn loads4_on(&self, fz_n: &[f64; 4], friction: &[f64; 4]) -> TyreLoads4 {
        let p = &self.params;
        let zero = F64x4::splat(0.0);
        let fz_n = F64x4(*fz_n);
        // An unloaded (or NaN) lane is computed at 1 N and zeroed below.
        let loaded = fz_n.gt(zero);
        let fz_kn_raw = loaded.select(fz_n, F64x4::splat(1.0)) * F64x4::splat(1e-3);
        // The 1987 tyre's load (similarity), as in tyre_forces.
        let fz_kn =
            (fz_kn_raw * F64x4::splat(self.inv_load_scale)).min(F64x4::splat(p.max_fit_load_kn));
        let load_scale = fz_kn_raw / fz_kn;
        let friction = F64x4(*friction);
        let (mu_y, mu_x, k) = (
            F64x4::splat(p.mu_lateral()) * friction,
            F64x4::splat(p.mu_longitudinal()) * friction,
            p.cornering_stiffness_scale,
        );
        let lat = Factors4::new(&self.lateral, Stiffness::Lateral, fz_kn, mu_y, k);
        let lon = Factors4::new(
            &self.longitudinal,
            Stiffness::Exponential,
            fz_kn,
            mu_x,
            p.longitudinal_stiffness_scale,
        );
        let ali = Factors4::new(&self.aligning, Stiffness::Exponential, fz_kn, mu_y, k);
        // Both tables span the same loads in as many intervals
        // (PeakSlipTables::build): the lateral one's rows are theirs.
        let rows = self.peaks.lateral.rows(fz_kn);
        let u_lat = self.peaks.lateral.peak_u4(&lat, &rows);
        let u_lon = self.peaks.longitudinal.peak_u4(&lon, &rows);
        // Peak slip u* / |B|, infinite where |B| < 1e-12 (as peak_slip):
        // there the normalised slip is 0 and B x = B s inf.
        let inf = F64x4::splat(f64::INFINITY);
        let (abs_b_lat, abs_b_lon) = (lat.b.abs(), lon.b.abs());
        let (flat_lat, flat_lon) = (
            abs_b_lat.lt(F64x4::splat(1e-12)),
            abs_b_lon.lt(F64x4::splat(1e-12)),
        );
        let inv_abs_b_lat = F64x4::splat(1.0) / abs_b_lat;
        TyreLoads4 {
            loaded,
            load_scale,
            inv_alpha_peak: flat_lat.select(zero, abs_b_lat / u_lat),
            inv_kappa_peak: flat_lon.select(zero, abs_b_lon / u_lon),
            bx_peak_lat: flat_lat.select(lat.b * inf, u_lat.copysign(lat.b)),
            bx_peak_lon: flat_lon.select(lon.b * inf, u_lon.copysign(lon.b)),
            bx_peak_ali: flat_lat.select(ali.b * inf, ali.b * (u_lat * inv_abs_b_lat)),
            lat,
            lon,
            ali,
        }
    }

    /// [`Tyre::forces4`] at the loads whose [`Tyre::loads4`] is `l`.
    #[inline(always)]
    pub fn forces4_at(
        &self,
        l: &TyreLoads4,
        slip_angle_rad: &[f64; 4],
        slip_ratio: &[f64; 4],
    ) -> TyreForces4 {
        let p = &self.params;
        let zero = F64x4::splat(0.0);
        let l = *l;
        let alpha_deg = F64x4(slip_angle_rad.map(f64::to_degrees));
        let sy = alpha_deg * l.inv_alpha_peak;
        let sx = F64x4(*slip_ratio) * F64x4::splat(100.0) * l.inv_kappa_peak;
        let s = (sx * sx + sy * sy).sqrt();
        // The direction cosines and scales, computed while the curves are.
        let scale_over_s = l.load_scale / s;
        let (wx, wy) = (sx * scale_over_s, -sy * scale_over_s);
        let wz = wy * F64x4::splat(p.trail_scale);
        let fx0 = l.lon.eval_at_bx(s * l.bx_peak_lon);
        let fy0 = l.lat.eval_at_bx(s * l.bx_peak_lat);
        let mz0 = l.ali.eval_at_bx(s * l.bx_peak_ali);
        let live = l.loaded & s.ge(F64x4::splat(1e-12));
        let fx = live.select(fx0 * wx, zero);
        let fy = live.select(fy0 * wy, zero);
        let mz = live.select(mz0 * wz, zero);
        TyreForces4 {
            fx_n: fx.0,
            fy_n: fy.0,
            mz_nm: mz.0,
        }
    }

    /// [`Tyre::forces4`] for `M` = [`fastmath::Fast`], [`tyre_forces`] lane
    /// by lane for [`fastmath::Libm`].
    #[inline(always)]
    pub fn forces4_with<M: Math>(
        &self,
        fz_n: &[f64; 4],
        slip_angle_rad: &[f64; 4],
        slip_ratio: &[f64; 4],
        friction: &[f64; 4],
    ) -> TyreForces4 {
        if M::REFERENCE {
            let t: [TyreForces; 4] = std::array::from_fn(|i| {
                tyre_forces_on(
                    &self.params,
                    fz_n[i],
                    slip_angle_rad[i],
                    slip_ratio[i],
                    friction[i],
                )
            });
            TyreForces4 {
                fx_n: t.map(|t| t.fx_n),
                fy_n: t.map(|t| t.fy_n),
                mz_nm: t.map(|t| t.mz_nm),
            }
        } else {
            self.forces4_at(&self.loads4_on(fz_n, friction), slip_angle_rad, slip_ratio)
        }
    }

    /// [`tyre_forces`] of this tyre (libm and Newton: the reference).
    pub fn reference_forces(&self, fz_n: f64, slip_angle_rad: f64, slip_ratio: f64) -> TyreForces {
        tyre_forces(&self.params, fz_n, slip_angle_rad, slip_ratio)
    }
}
