//! Constants derived once from the parameters: each subsystem's (ride
//! geometry and static forces, tyre tables, kingpin geometry, steering
//! constants, the coupled body's constants), the cruise torque, and the
//! reciprocals the derivative multiplies by
//! (on the RK4 stages' chain a product takes 3-4 cycles where a division
//! takes 13).

use super::body::BodyConstants;
use super::derivative::four;
use super::evaluation::cpu_has_avx2;
use super::{idx, Evaluation, State, VehicleParams};
use crate::model::fastmath::{Fast, Libm, Math};
use crate::model::ground::Ground;
use crate::model::handling::{aero_drag_n, rolling_resistance_n};
use crate::model::kingpin::KingpinGeometry;
use crate::model::ride::{self, RideConstants};
use crate::model::rollover::Stability;
use crate::model::steering::SteeringConstants;
use crate::model::tyre::{self, Tyre};
use crate::model::tyre_relaxation::Relaxation;
use crate::model::GRAVITY_M_S2;

/// Geometry, static loads and tyre tables derived once from the parameters.
#[derive(Clone, Debug)]
pub(super) struct Derived {
    pub(super) ride: RideConstants,
    pub(super) body: BodyConstants,
    pub(super) tyre: Tyre,
    /// The tyres' relaxation (inactive at zero lengths).
    pub(super) relaxation: Relaxation,
    pub(super) kingpin: KingpinGeometry,
    pub(super) steering: SteeringConstants,
    /// Whether the kernels run their AVX2 copies: [`Evaluation::Fast`] on
    /// a CPU with AVX2.
    pub(super) use_avx2: bool,
    pub(super) total_mass_kg: f64,
    /// Hull yaw inertia without the turret, kg m^2.
    pub(super) hull_yaw_inertia_kg_m2: f64,
    /// Steady-state drive torque at the initial speed, N m.
    pub(super) cruise_torque_nm: f64,
    pub(super) inv: Reciprocals,
}

/// 1 / the constant inertias the derivative divides by (the ride's are in
/// [`RideConstants`], the coupled body's in [`BodyConstants`]).
#[derive(Clone, Copy, Debug)]
pub(super) struct Reciprocals {
    /// 1 / hull yaw inertia, 1/(kg m^2).
    pub(super) hull_yaw_inertia_1_kg_m2: f64,
    /// 1 / turret inertia, 1/(kg m^2).
    pub(super) turret_inertia_1_kg_m2: f64,
    /// 1 / wheel spin inertia, 1/(kg m^2).
    pub(super) wheel_inertia_1_kg_m2: f64,
}

impl Derived {
    /// Tyre normal loads at state `x` on `ground`, N
    /// ([`ride::tyre_normal_loads_n`]).
    #[inline(always)]
    pub(super) fn normal_loads_n(&self, p: &VehicleParams, x: &State, ground: &Ground) -> [f64; 4] {
        let (wheel_z_m, wheel_z_rate_m_s) = (four(x, idx::WHEEL_Z), four(x, idx::WHEEL_Z_RATE));
        ride::tyre_normal_loads_n(
            &p.ride,
            &p.limits,
            &self.ride,
            (wheel_z_m, wheel_z_rate_m_s),
            (
                &ground.hub_above_road_m(wheel_z_m),
                &ground.hub_above_road_rate_m_s(wheel_z_rate_m_s),
            ),
        )
    }

    /// Tyre deflections at state `x` on `ground`, m (+ compressed, - lifted).
    pub(super) fn tyre_deflections_m(&self, x: &State, ground: &Ground) -> [f64; 4] {
        let (axles, _) = ride::axle_rolls(
            &self.ride,
            four(x, idx::WHEEL_Z),
            four(x, idx::WHEEL_Z_RATE),
        );
        ride::tyre_deflections_m(
            &self.ride,
            &axles,
            &ground.hub_above_road_m(four(x, idx::WHEEL_Z)),
        )
    }

    /// Tyre deflections at state `x` on `ground`, m (+ compressed), and
    /// their rates, m/s: the switching functions of the tyres' contact
    /// (events.rs).
    pub(super) fn tyre_deflections_and_rates(
        &self,
        x: &State,
        ground: &Ground,
    ) -> ([f64; 4], [f64; 4]) {
        let (wheel_z_m, wheel_z_rate_m_s) = (four(x, idx::WHEEL_Z), four(x, idx::WHEEL_Z_RATE));
        let (axles, axle_rate) = ride::axle_rolls(&self.ride, wheel_z_m, wheel_z_rate_m_s);
        let deflection =
            ride::tyre_deflections_m(&self.ride, &axles, &ground.hub_above_road_m(wheel_z_m));
        let hub_rate = ground.hub_above_road_rate_m_s(wheel_z_rate_m_s);
        let rate = std::array::from_fn(|i| {
            axles[i / 2].tyre_deflection_rate_m_s(
                hub_rate[i],
                axle_rate[i / 2],
                self.ride.hub_height_m,
            )
        });
        (deflection, rate)
    }

    /// [`Derived::stability_with`] by the functions of `p.sim.evaluation`,
    /// as the step computes it.
    pub(super) fn stability(&self, p: &VehicleParams, x: &State, ground: &Ground) -> Stability {
        match p.sim.evaluation {
            Evaluation::Reference => self.stability_with::<Libm>(p, x, ground),
            Evaluation::Fast | Evaluation::FastBaseline => {
                self.stability_with::<Fast>(p, x, ground)
            }
        }
    }

    /// The gravity levers of the whole vehicle about the edges of its
    /// support at state `x` on `ground` ([`ride::support`]), with the
    /// sines and square roots of `M`.
    #[inline(always)]
    pub(super) fn stability_with<M: Math>(
        &self,
        p: &VehicleParams,
        x: &State,
        ground: &Ground,
    ) -> Stability {
        let (axles, _) = ride::axle_rolls(
            &self.ride,
            four(x, idx::WHEEL_Z),
            four(x, idx::WHEEL_Z_RATE),
        );
        ride::support::<M>(
            &p.ride,
            &self.ride,
            &axles,
            (x[idx::ROLL], x[idx::PITCH]),
            &ground.gravity_m_s2,
        )
        .stability_with::<M>()
    }

    pub(super) fn new(p: &VehicleParams) -> Self {
        let r = &p.ride;
        let total_mass_kg = r.total_mass_kg();
        let h = &p.handling;
        let v0 = p.sim.initial_speed_m_s;
        let resist = aero_drag_n(h, v0) + rolling_resistance_n(h, total_mass_kg, GRAVITY_M_S2, v0);
        let cruise_torque_nm =
            resist * h.tyre_radius_m + 4.0 * h.wheel_viscous_friction_n_m_s * v0 / h.tyre_radius_m;
        let hull_yaw_inertia_kg_m2 = h.yaw_inertia_kg_m2 - p.gun.turret_inertia_kg_m2;
        Self {
            inv: Reciprocals {
                hull_yaw_inertia_1_kg_m2: 1.0 / hull_yaw_inertia_kg_m2,
                turret_inertia_1_kg_m2: 1.0 / p.gun.turret_inertia_kg_m2,
                wheel_inertia_1_kg_m2: 1.0 / p.handling.wheel_inertia_kg_m2,
            },
            ride: RideConstants::new(r, &p.limits, h.tyre_radius_m),
            body: BodyConstants::new(r, total_mass_kg),
            tyre: Tyre::new(&p.tyre),
            relaxation: {
                let t = &p.tyre;
                let (ky, kx) = tyre::slip_stiffness(t, t.rated_load_n);
                Relaxation {
                    lateral_m: t.lateral_relaxation_length_m,
                    longitudinal_m: t.longitudinal_relaxation_length_m,
                    rated_lateral_stiffness: ky,
                    rated_longitudinal_stiffness: kx,
                    step_s: p.sim.step_s,
                }
            },
            kingpin: KingpinGeometry::new(&p.kingpin, h.tyre_radius_m),
            steering: SteeringConstants::new(&p.steering),
            use_avx2: p.sim.evaluation == Evaluation::Fast && cpu_has_avx2(),
            total_mass_kg,
            hull_yaw_inertia_kg_m2,
            cruise_torque_nm,
        }
    }
}
