//! The ground under the vehicle: the road's bank and grade, the height of
//! the road under each wheel and its rate, and the friction under each
//! wheel (docs/model.md, "Ground").
//!
//! The equations of motion are written in the road's axes (x forward along
//! the road, y to the left in its plane, z along its normal): body roll and
//! pitch are relative to the road. A banked or graded road tilts those axes
//! against the earth, so gravity, constant in the earth's axes, has
//! components in the road's. With the road's attitude R_z(psi) R_y(-grade)
//! R_x(bank) (ISO signs: bank + = left side higher, i.e. a positive roll of
//! the road; grade + = uphill ahead, a negative pitch) the gravity vector in
//! the road's axes is exactly
//!
//! ```text
//! g_road = g (-sin(grade), -cos(grade) sin(bank), -cos(grade) cos(bank))
//! ```
//!
//! at any angle. The road heights enter each tyre's deflection and their
//! rates its damping; the friction scales the tyre's peak factors.

use crate::model::GRAVITY_M_S2;

/// What the vehicle stands on over a step, FL FR RL RR per wheel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ground {
    /// The road's bank and grade angles, rad (signs in the module's doc).
    pub bank_rad: f64,
    pub grade_rad: f64,
    /// Gravity in the road's axes (x forward, y left, z along the normal),
    /// m/s^2: (0, 0, -g) on a level road.
    pub gravity_m_s2: [f64; 3],
    /// Height of the road under each wheel above the level road the
    /// vehicle stood on at rest, m (+ = up, raising the wheel).
    pub road_height_m: [f64; 4],
    /// Its rate, m/s.
    pub road_height_rate_m_s: [f64; 4],
    /// Friction under each wheel as a scale on the tyre's peak friction,
    /// - (1 = the tyre data's road).
    pub friction_scale: [f64; 4],
}

impl Default for Ground {
    /// A level, flat, uniform road.
    fn default() -> Self {
        Self::new(0.0, 0.0, [0.0; 4], [0.0; 4], [1.0; 4])
    }
}

impl Ground {
    /// The ground of a road banked by `bank_rad` and graded by `grade_rad`
    /// (signs in the module's doc), with the given per-wheel heights, rates
    /// and friction scales. A level road's gravity is (-0, -0, -g) to the
    /// bit: the terms it adds to the equations vanish exactly.
    pub fn new(
        bank_rad: f64,
        grade_rad: f64,
        road_height_m: [f64; 4],
        road_height_rate_m_s: [f64; 4],
        friction_scale: [f64; 4],
    ) -> Self {
        let g = GRAVITY_M_S2;
        let (sin_bank, cos_bank) = bank_rad.sin_cos();
        let (sin_grade, cos_grade) = grade_rad.sin_cos();
        Self {
            bank_rad,
            grade_rad,
            gravity_m_s2: [
                -g * sin_grade,
                -g * cos_grade * sin_bank,
                -g * cos_grade * cos_bank,
            ],
            road_height_m,
            road_height_rate_m_s,
            friction_scale,
        }
    }

    /// The component of gravity into the road, m/s^2 (g on a level road):
    /// what the road's normal carries of the weight per unit mass.
    #[inline(always)]
    pub fn normal_gravity_m_s2(&self) -> f64 {
        -self.gravity_m_s2[2]
    }

    /// Each hub's height above the road under it, measured from where it
    /// stood at rest, m: the hub's displacement less the road's height.
    #[inline(always)]
    pub fn hub_above_road_m(&self, wheel_z_m: &[f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| wheel_z_m[i] - self.road_height_m[i])
    }

    /// Its rate, m/s.
    #[inline(always)]
    pub fn hub_above_road_rate_m_s(&self, wheel_z_rate_m_s: &[f64; 4]) -> [f64; 4] {
        std::array::from_fn(|i| wheel_z_rate_m_s[i] - self.road_height_rate_m_s[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_level_road_has_exact_vertical_gravity() {
        let g = Ground::default();
        assert_eq!(g.gravity_m_s2[2], -GRAVITY_M_S2);
        assert_eq!(g.gravity_m_s2[0], 0.0);
        assert_eq!(g.gravity_m_s2[1], 0.0);
        // x - 0 is x to the bit, signed zeros included.
        let z = [-0.0, 0.0, 1e-300, -3.5];
        assert_eq!(
            g.hub_above_road_m(&z).map(f64::to_bits),
            z.map(f64::to_bits)
        );
    }

    #[test]
    fn gravity_keeps_its_magnitude_and_points_down_the_slopes() {
        let g = Ground::new(0.3, 0.2, [0.0; 4], [0.0; 4], [1.0; 4]);
        let [x, y, z] = g.gravity_m_s2;
        assert!(((x * x + y * y + z * z).sqrt() - GRAVITY_M_S2).abs() < 1e-12);
        // Uphill ahead pulls back; left side higher pulls to the right.
        assert!(x < 0.0 && y < 0.0 && z < 0.0);
        // On a 90 deg bank all of it is sideways.
        let wall = Ground::new(
            std::f64::consts::FRAC_PI_2,
            0.0,
            [0.0; 4],
            [0.0; 4],
            [1.0; 4],
        );
        assert!((wall.gravity_m_s2[1] + GRAVITY_M_S2).abs() < 1e-12);
        assert!(wall.gravity_m_s2[2].abs() < 1e-12);
    }
}
