//! Large-angle ride limits (issue 21): suspension travel stops, the tyre's
//! vertical damping and bottoming on its rim, the exact roll of an axle on
//! its tyres, and tip-over judged by statics (the whole vehicle's centre of
//! gravity against the line of its outer contact patches), not by an angle.
//!
//! Everything here is a pure function of positions and rates: the ride
//! equations (`ride/equations.rs`, assembled in `vehicle/derivative.rs`) call it. Sign
//! conventions are the model's (ISO 8855, docs/model.md section 1).
//! The formulation and the validity range of each equation are in
//! docs/model.md, section 3 ("Large angles").

use crate::model::fastmath::{Libm, Math};
use crate::model::params::{check_specs, param_struct, ParamError};

/// NHTSA's two-wheel-lift criterion: both wheels of one side at least
/// 2 in (50.8 mm) off the ground (NHTSA's dynamic rollover test, the
/// fishhook manoeuvre of its NCAP rollover rating).
pub const TWO_WHEEL_LIFT_HEIGHT_M: f64 = 0.0508;

param_struct! {
    /// Travel stops, tyre damping and rim contact: not in the paper, values
    /// for a 4.4 t 4x4 on 37x12.5R16.5 tyres (sources in docs/model.md).
    #[derive(Clone, Debug, PartialEq)]
    pub struct LimitParams in "limits", specs limits_param {
        plain {}
        /// Wheel travel from the static position to the bump stop, m.
        bump_travel_m: Metre = 0.096, Between(0.01, 1.0),
            "Wheel travel from the static position to the bump stop (not in the paper: half the free stroke of a HMMWV-class shock, see the model documentation)";
        /// Wheel travel from the static position to the rebound stop, m.
        rebound_travel_m: Metre = 0.096, Between(0.01, 1.0),
            "Wheel travel from the static position to the rebound stop (not in the paper: half the free stroke of a HMMWV-class shock)";
        /// Stiffness of the bump and rebound stops at the wheel, N/m.
        stop_stiffness_n_m: NewtonPerMetre = 500_000.0, Between(1e3, 1e9),
            "Stiffness of the bump and rebound stops at the wheel (not in the paper: secant of the ADAMS/Car elastomer stop at the wheel)";
        /// Vertical damping of each tyre, N s/m.
        tyre_damping_n_s_m: NewtonSecondPerMetre = 3_480.0, Between(0.0, 1e5),
            "Vertical damping of each tyre (not in the paper: a 37x12.5R16.5 tyre)";
        /// Tyre section height: the deflection at which the rim bottoms, m.
        tyre_section_height_m: Metre = 0.26, Between(0.02, 1.0),
            "Tyre section height, the deflection at which the rim reaches the road (not in the paper: 37x12.5R16.5, 0.470 m free radius on a 0.210 m rim)";
        /// Stiffness of the rim (with the crushed tyre between it and the road), N/m.
        rim_stiffness_n_m: NewtonPerMetre = 2e6, Between(1e4, 1e9),
            "Stiffness of the rim on the road once the tyre is deflected by its section height (not in the paper)";
    }
}

/// Compression of a stop at which it is solid, m at the wheel: the last
/// point of the elastomer stop curve of the sources (docs/model.md). Past it
/// the stop could not follow: `tests/rollover.rs` checks that no case gets
/// there.
pub const STOP_SOLID_COMPRESSION_M: f64 = 0.122;

impl LimitParams {
    /// Checks every parameter against its declared range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_specs(Self::SPECS, self)
    }

    /// The static deflection of a tyre of stiffness `stiffness_n_m` under
    /// `load_n`, m: the inverse of [`Self::tyre_normal_force_n`] at rest. A
    /// tyre too soft for its load sags past its section height and the rim
    /// carries the rest (a flat tyre on its rim).
    pub fn static_deflection_m(&self, stiffness_n_m: f64, load_n: f64) -> f64 {
        let free = load_n / stiffness_n_m;
        if free <= self.tyre_section_height_m {
            free
        } else {
            let h = self.tyre_section_height_m;
            h + (load_n - stiffness_n_m * h) / (stiffness_n_m + self.rim_stiffness_n_m)
        }
    }

    /// Force of the travel stops at `travel_m` of suspension compression
    /// from the static position (+ towards bump), N: + pushes body and
    /// wheel apart (bump stop), - pulls them together (rebound stop), zero
    /// between the stops. Elastic: the work it does is -[`Self::stop_energy_j`].
    #[inline(always)]
    pub fn stop_force_n(&self, travel_m: f64) -> f64 {
        let bump = (travel_m - self.bump_travel_m).max(0.0);
        let rebound = (-travel_m - self.rebound_travel_m).max(0.0);
        self.stop_stiffness_n_m * (bump - rebound)
    }

    /// Elastic energy stored in the stops at `travel_m`, J.
    pub fn stop_energy_j(&self, travel_m: f64) -> f64 {
        let bump = (travel_m - self.bump_travel_m).max(0.0);
        let rebound = (-travel_m - self.rebound_travel_m).max(0.0);
        0.5 * self.stop_stiffness_n_m * (bump * bump + rebound * rebound)
    }

    /// How far a stop is compressed at `travel_m`, m (0 between the stops).
    pub fn stop_compression_m(&self, travel_m: f64) -> f64 {
        (travel_m - self.bump_travel_m)
            .max(-travel_m - self.rebound_travel_m)
            .max(0.0)
    }

    /// Normal force of a tyre of stiffness `stiffness_n_m` deflected by
    /// `deflection_m` (+ = compressed) at `deflection_rate_m_s`, N: spring
    /// and damper in parallel, plus the rim once the deflection passes the
    /// section height. Zero off the ground, and never negative: the road
    /// only pushes (a damper retreating faster than the spring relaxes
    /// leaves the tyre unloaded, not pulling).
    #[inline(always)]
    pub fn tyre_normal_force_n(
        &self,
        stiffness_n_m: f64,
        deflection_m: f64,
        deflection_rate_m_s: f64,
    ) -> f64 {
        if deflection_m <= 0.0 {
            return 0.0;
        }
        let rim = (deflection_m - self.tyre_section_height_m).max(0.0);
        (stiffness_n_m * deflection_m
            + self.rim_stiffness_n_m * rim
            + self.tyre_damping_n_s_m * deflection_rate_m_s)
            .max(0.0)
    }

    /// [`Self::tyre_normal_force_n`] written about the tyre's rest, where it
    /// carries `static_load_n` at `static_deflection_m`
    /// ([`Self::static_deflection_m`]): the same force, the static load to
    /// the last bit at rest whatever the stiffness.
    #[inline(always)]
    pub fn tyre_normal_force_from_rest_n(
        &self,
        stiffness_n_m: f64,
        static_load_n: f64,
        static_deflection_m: f64,
        deflection_m: f64,
        deflection_rate_m_s: f64,
    ) -> f64 {
        if deflection_m <= 0.0 {
            return 0.0;
        }
        let h = self.tyre_section_height_m;
        let rim = (deflection_m - h).max(0.0) - (static_deflection_m - h).max(0.0);
        (static_load_n
            + stiffness_n_m * (deflection_m - static_deflection_m)
            + self.rim_stiffness_n_m * rim
            + self.tyre_damping_n_s_m * deflection_rate_m_s)
            .max(0.0)
    }

    /// Elastic energy of a tyre (and the rim) deflected by `deflection_m`, J.
    pub fn tyre_energy_j(&self, stiffness_n_m: f64, deflection_m: f64) -> f64 {
        let d = deflection_m.max(0.0);
        let rim = (d - self.tyre_section_height_m).max(0.0);
        0.5 * (stiffness_n_m * d * d + self.rim_stiffness_n_m * rim * rim)
    }

    /// Whether the rim bears on the road at `deflection_m`.
    pub fn rim_contact(&self, deflection_m: f64) -> bool {
        deflection_m >= self.tyre_section_height_m
    }
}

/// The exact roll of a rigid beam axle, its hubs `track_m` apart, from the
/// heights of its left and right hubs: sin(phi_a) = (z_l - z_r) / t.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxleRoll {
    pub sin: f64,
    pub cos: f64,
}

impl AxleRoll {
    /// From the left and right hub heights (any common datum), m. The
    /// difference is clamped to the track (an axle standing on end).
    #[inline(always)]
    pub fn from_hubs(left_m: f64, right_m: f64, inv_track_1_m: f64) -> Self {
        let sin = ((left_m - right_m) * inv_track_1_m).clamp(-1.0, 1.0);
        Self {
            sin,
            cos: (1.0 - sin * sin).sqrt(),
        }
    }

    /// The roll angle, rad (ISO: + = right side down).
    pub fn angle_rad(&self) -> f64 {
        self.sin.atan2(self.cos)
    }

    /// Rate of the roll angle from the rates of the hub heights, rad/s.
    #[inline(always)]
    pub fn rate_rad_s(&self, left_rate_m_s: f64, right_rate_m_s: f64, inv_track_1_m: f64) -> f64 {
        (left_rate_m_s - right_rate_m_s) * inv_track_1_m / self.cos.max(1e-9)
    }

    /// Deflection of a tyre whose hub has moved `hub_m` up from its static
    /// height `hub_height_m`, with static deflection `static_m`, m: its
    /// contact point is the point of the axle that touches the road at rest,
    /// `hub_height_m` below the hub in the wheel plane, which the axle's
    /// roll lifts by hub_height (1 - cos phi_a).
    #[inline(always)]
    pub fn tyre_deflection_m(&self, static_m: f64, hub_m: f64, hub_height_m: f64) -> f64 {
        static_m - hub_m - hub_height_m * (1.0 - self.cos)
    }

    /// Its rate, m/s, for a hub rising at `hub_rate_m_s` while the axle
    /// rolls at `roll_rate_rad_s`.
    #[inline(always)]
    pub fn tyre_deflection_rate_m_s(
        &self,
        hub_rate_m_s: f64,
        roll_rate_rad_s: f64,
        hub_height_m: f64,
    ) -> f64 {
        -hub_rate_m_s - hub_height_m * self.sin * roll_rate_rad_s
    }

    /// Lateral position of a contact point relative to the axle's centre,
    /// m: `side` +1 left, -1 right; the hub sits t/2 cos phi_a out, the
    /// contact `hub_height_m` sin phi_a further to the left (ISO).
    #[inline(always)]
    pub fn contact_y_m(&self, side: f64, half_track_m: f64, hub_height_m: f64) -> f64 {
        side * half_track_m * self.cos + hub_height_m * self.sin
    }
}

/// Height above the road of the lowest point of each wheel, m: how far it
/// is lifted (0 on the ground), from its tyre deflections.
pub fn lift_heights_m(deflection_m: &[f64; 4]) -> [f64; 4] {
    std::array::from_fn(|i| (-deflection_m[i]).max(0.0))
}

/// NHTSA two-wheel lift: both wheels of one side (FL and RL, or FR and
/// RR) at least [`TWO_WHEEL_LIFT_HEIGHT_M`] off the ground.
pub fn two_wheel_lift(lift_m: &[f64; 4]) -> bool {
    let up = |i: usize| lift_m[i] >= TWO_WHEEL_LIFT_HEIGHT_M;
    (up(0) && up(2)) || (up(1) && up(3))
}

/// Where the whole vehicle stands: the ground-plane positions of its four
/// contact points and of its centre of gravity, in the hull's heading frame
/// (x forward, y left), m.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Support {
    /// Contact points FL, FR, RL, RR: (x, y).
    pub contact_m: [(f64, f64); 4],
    /// The whole vehicle's centre of gravity projected on the road: (x, y).
    pub cg_m: (f64, f64),
}

/// The static stability of the vehicle: the gravity lever of the whole
/// vehicle about each edge of its support (positive: the weight holds it
/// down on that side), m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stability {
    /// About the line of the left contacts (FL-RL), the right ones (FR-RR),
    /// the front ones (FL-FR) and the rear ones (RL-RR).
    pub lever_m: [f64; 4],
}

/// The edges of the support in [`Stability::lever_m`]'s order, each from
/// one contact to the next counter-clockwise seen from above (FL, RL, RR,
/// FR), so that the support lies to its left.
const EDGES: [(usize, usize); 4] = [(0, 2), (3, 1), (1, 0), (2, 3)];

/// Which way the vehicle tips over an edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TipEdge {
    /// Rolling over its left wheels (roll < 0 in ISO).
    Left,
    /// Rolling over its right wheels.
    Right,
    /// Pitching over its front wheels (nose down).
    Front,
    /// Pitching over its rear wheels (nose up).
    Rear,
}

impl TipEdge {
    pub const ALL: [TipEdge; 4] = [TipEdge::Left, TipEdge::Right, TipEdge::Front, TipEdge::Rear];

    pub fn name(self) -> &'static str {
        match self {
            TipEdge::Left => "roll over the left wheels",
            TipEdge::Right => "roll over the right wheels",
            TipEdge::Front => "pitch over the front wheels",
            TipEdge::Rear => "pitch over the rear wheels",
        }
    }

    /// Whether it is a roll (not a pitch).
    pub fn is_roll(self) -> bool {
        matches!(self, TipEdge::Left | TipEdge::Right)
    }
}

impl Support {
    /// The signed distance of the centre of gravity inside each edge of
    /// the support quadrilateral. An edge from contact a to contact b,
    /// walked counter-clockwise seen from above, has the support to its
    /// left: lever = cross(b - a, cg - a) / |b - a|.
    pub fn stability(&self) -> Stability {
        self.stability_with::<Libm>()
    }

    /// [`Support::stability`] with the square root of `M` (the fast one
    /// without hypot's rescaling: the edges are metres long).
    #[inline(always)]
    pub fn stability_with<M: Math>(&self) -> Stability {
        let mut lever_m = [0.0; 4];
        for (k, &(a, b)) in EDGES.iter().enumerate() {
            let (ax, ay) = self.contact_m[a];
            let (bx, by) = self.contact_m[b];
            let (ex, ey) = (bx - ax, by - ay);
            let (cx, cy) = (self.cg_m.0 - ax, self.cg_m.1 - ay);
            lever_m[k] = (ex * cy - ey * cx) / M::hypot(ex, ey);
        }
        Stability { lever_m }
    }
}

impl Stability {
    /// The smallest gravity lever, m, and its edge: the stability margin.
    pub fn margin(&self) -> (f64, TipEdge) {
        let mut best = (self.lever_m[0], TipEdge::ALL[0]);
        for (l, e) in self.lever_m.iter().zip(TipEdge::ALL).skip(1) {
            if *l < best.0 {
                best = (*l, e);
            }
        }
        best
    }

    /// The edge the vehicle tipped over between `before` and `self` (the
    /// two ends of a step), if any: the centre of gravity has crossed it
    /// (lever <= 0) and moved outwards over the step (the lever fell).
    pub fn tipped_since(&self, before: &Stability) -> Option<TipEdge> {
        TipEdge::ALL
            .into_iter()
            .zip(self.lever_m.iter().zip(&before.lever_m))
            .find(|(_, (now, then))| **now <= 0.0 && **now < **then)
            .map(|(e, _)| e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stops_are_elastic_and_act_only_past_their_travel() {
        let p = LimitParams::default();
        assert_eq!(p.stop_force_n(0.0), 0.0);
        assert_eq!(p.stop_force_n(0.9 * p.bump_travel_m), 0.0);
        assert_eq!(p.stop_force_n(-0.9 * p.rebound_travel_m), 0.0);
        assert!(p.stop_force_n(p.bump_travel_m + 0.01) > 0.0);
        assert!(p.stop_force_n(-p.rebound_travel_m - 0.01) < 0.0);
        // The force is minus the derivative of the energy (a conservative stop).
        for x in [-0.2, -0.12, 0.05, 0.11, 0.2] {
            let h = 1e-7;
            let de = (p.stop_energy_j(x + h) - p.stop_energy_j(x - h)) / (2.0 * h);
            assert!(
                (de - p.stop_force_n(x)).abs() < 1e-3 * (1.0 + de.abs()),
                "{x}"
            );
        }
    }

    #[test]
    fn a_tyre_never_pulls_and_bottoms_at_its_section_height() {
        let p = LimitParams::default();
        let k = 100_000.0;
        assert_eq!(p.tyre_normal_force_n(k, -0.01, -5.0), 0.0);
        assert_eq!(
            p.tyre_normal_force_n(k, 0.05, -10.0),
            0.0,
            "damper never pulls"
        );
        assert_eq!(p.tyre_normal_force_n(k, 0.1, 0.0), 10_000.0);
        assert!(!p.rim_contact(0.25));
        assert!(p.rim_contact(0.26));
        let below = p.tyre_normal_force_n(k, 0.259, 0.0);
        let above = p.tyre_normal_force_n(k, 0.27, 0.0);
        assert!((above - below - k * 0.011 - p.rim_stiffness_n_m * 0.01).abs() < 1e-6);
        let h = 1e-7;
        let de = (p.tyre_energy_j(k, 0.3 + h) - p.tyre_energy_j(k, 0.3 - h)) / (2.0 * h);
        assert!((de - p.tyre_normal_force_n(k, 0.3, 0.0)).abs() < 1e-2);
    }

    #[test]
    fn the_static_deflection_carries_the_load_with_or_without_the_rim() {
        let p = LimitParams::default();
        let k = 100_000.0;
        for load in [5_000.0, 14_440.0, 26_000.0, 60_000.0] {
            let d = p.static_deflection_m(k, load);
            let f = p.tyre_normal_force_n(k, d, 0.0);
            assert!((f - load).abs() < 1e-6 * load, "{load}: {f}");
            assert_eq!(p.tyre_normal_force_from_rest_n(k, load, d, d, 0.0), load);
            for (x, v) in [(0.9 * d, 0.3), (1.2 * d + 0.05, -0.2), (-0.01, 0.0)] {
                let a = p.tyre_normal_force_from_rest_n(k, load, d, x, v);
                let b = p.tyre_normal_force_n(k, x, v);
                assert!((a - b).abs() < 1e-6 * load, "{load} {x}: {a} vs {b}");
            }
            assert_eq!(p.rim_contact(d), load >= k * p.tyre_section_height_m);
        }
    }

    #[test]
    fn an_axle_rolled_about_its_right_contact_keeps_that_tyre_as_it_was() {
        // Rigid rotation by phi about the right contact point (y = -t/2, z = 0):
        // the right hub (at height R above it) goes to (-t/2 - R sin, R cos),
        // the left hub to the right one plus t (cos, sin).
        let (t, r, d0) = (1.9, 0.47, 0.14);
        for phi in [0.05f64, 0.3, 0.7] {
            let right = r * phi.cos();
            let left = right + t * phi.sin();
            let a = AxleRoll::from_hubs(left, right, 1.0 / t);
            assert!((a.angle_rad() - phi).abs() < 1e-12);
            // The right tyre's deflection is the static one.
            let dr = a.tyre_deflection_m(d0, right - r, r);
            assert!((dr - d0).abs() < 1e-12, "{phi}: {dr}");
            // The left tyre is lifted by t sin phi.
            let dl = a.tyre_deflection_m(d0, left - r, r);
            assert!((dl - (d0 - t * phi.sin())).abs() < 1e-12);
            // The right contact has not moved: the centre is at
            // y = -t/2 - R sin + t/2 cos, and centre + contact_y = -t/2.
            let centre_y = -0.5 * t - r * phi.sin() + 0.5 * t * phi.cos();
            let y = centre_y + a.contact_y_m(-1.0, 0.5 * t, r);
            assert!((y + 0.5 * t).abs() < 1e-12, "{phi}: {y}");
        }
    }

    #[test]
    fn the_deflection_rate_is_the_derivative_of_the_deflection() {
        let (t, r, d0) = (1.9, 0.47, 0.14);
        let hubs = |s: f64| (0.3 * s, -0.1 * s.sin());
        let deflection = |s: f64| {
            let (l, rr) = hubs(s);
            let a = AxleRoll::from_hubs(l, rr, 1.0 / t);
            a.tyre_deflection_m(d0, l, r)
        };
        let s = 0.4;
        let h = 1e-6;
        let numeric = (deflection(s + h) - deflection(s - h)) / (2.0 * h);
        let (l, rr) = hubs(s);
        let (ld, rd) = (0.3, -0.1 * s.cos());
        let a = AxleRoll::from_hubs(l, rr, 1.0 / t);
        let rate = a.tyre_deflection_rate_m_s(ld, a.rate_rad_s(ld, rd, 1.0 / t), r);
        assert!((numeric - rate).abs() < 1e-8, "{numeric} vs {rate}");
    }

    #[test]
    fn nhtsa_two_wheel_lift_needs_both_wheels_of_one_side() {
        let lift = lift_heights_m(&[-0.06, 0.1, -0.051, 0.1]);
        assert_eq!(lift, [0.06, 0.0, 0.051, 0.0]);
        assert!(two_wheel_lift(&lift));
        assert!(!two_wheel_lift(&[0.06, 0.0, 0.05, 0.0]));
        assert!(
            !two_wheel_lift(&[0.06, 0.06, 0.0, 0.0]),
            "a front axle is not a side"
        );
        assert!(two_wheel_lift(&[0.0, 0.0508, 0.0, 0.0508]));
    }

    fn standing(b: f64, lf: f64, lr: f64) -> Support {
        Support {
            contact_m: [(lf, b), (lf, -b), (-lr, b), (-lr, -b)],
            cg_m: (0.0, 0.0),
        }
    }

    #[test]
    fn the_levers_of_a_vehicle_at_rest_are_its_half_track_and_axle_distances() {
        let s = standing(0.95, 1.07, 2.23).stability();
        assert_eq!(s.lever_m, [0.95, 0.95, 1.07, 2.23]);
        assert_eq!(s.margin(), (0.95, TipEdge::Left));
        assert_eq!(s.tipped_since(&s), None);
    }

    #[test]
    fn tipping_needs_the_centre_of_gravity_past_the_edge_and_moving_out() {
        let at = |x: f64, y: f64| {
            let mut s = standing(0.95, 1.07, 2.23);
            s.cg_m = (x, y);
            s.stability()
        };
        let (past, further, inside) = (at(0.0, -0.96), at(0.0, -0.97), at(0.0, -0.94));
        assert_eq!(
            past.tipped_since(&further),
            None,
            "past the edge but coming back"
        );
        assert_eq!(past.tipped_since(&inside), Some(TipEdge::Right));
        assert_eq!(further.tipped_since(&past), Some(TipEdge::Right));
        assert!((past.margin().0 + 0.01).abs() < 1e-12);
        assert_eq!(
            at(1.08, 0.0).tipped_since(&at(1.0, 0.0)),
            Some(TipEdge::Front)
        );
        assert_eq!(
            at(-2.3, 0.0).tipped_since(&at(-2.2, 0.0)),
            Some(TipEdge::Rear)
        );
        assert_eq!(
            at(0.0, 0.97).tipped_since(&at(0.0, 0.9)),
            Some(TipEdge::Left)
        );
    }

    #[test]
    fn a_skewed_support_measures_the_perpendicular_lever() {
        // The right contacts at different y: the lever is the distance to
        // the line through them, not to either point.
        let mut s = standing(0.95, 1.0, 1.0);
        s.contact_m[1] = (1.0, -1.05);
        s.contact_m[3] = (-1.0, -0.85);
        let l = s.stability().lever_m[1];
        // Line through (1, -1.05) and (-1, -0.85): distance of the origin.
        let expected = 0.95 / (1.0f64 + 0.01).sqrt();
        assert!((l - expected).abs() < 1e-12, "{l} vs {expected}");
    }
}
