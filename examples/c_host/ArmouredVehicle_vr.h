/* Value references of the ArmouredVehicle FMU.
 *
 * Generated from the variable table (src/fmi/variables.rs) by
 *     cargo run -p fmu-build -- --print-c-header > examples/c_host/ArmouredVehicle_vr.h
 * Do not edit: fmu-build/tests/c_header.rs fails when this file and the
 * table differ. A tool that reads modelDescription.xml needs none of this.
 */
#ifndef ARMOUREDVEHICLE_VR_H
#define ARMOUREDVEHICLE_VR_H

#define ARMOUREDVEHICLE_MODEL_IDENTIFIER "ArmouredVehicle"
#define ARMOUREDVEHICLE_GUID "{7b9cc998-13da-4fc3-ba47-68086d6a9fad}"

#define VR_TIME 0u /* independent Real, s: Simulation time */
#define VR_STEERING_WHEEL_ANGLE 1u /* input Real, rad: Steering-wheel angle theta_sw (positive turns left, ISO 8855) */
#define VR_FIRE_TRIGGER 2u /* input Boolean: Fire trigger: a shot on the rising edge, a burst (one shot per functional cycle) while held */
#define VR_TURRET_BEARING 3u /* input Real, rad: Commanded turret bearing relative to the hull's x axis (positive to the left); the turret starts laid on its initial value */
#define VR_STEERING_WHEEL_TORQUE 9u /* input Real, N.m: Driver's hand torque on the free steering wheel in hands-off mode (parameter steering.hands_off = 1; positive turns left) */
#define VR_AFS_ROAD_WHEEL_ANGLE 4u /* input Real, rad: Additional front road-wheel angle from an active front steering actuator, added at the linkage */
#define VR_BRAKE_TORQUE_FL 5u /* input Real, N.m: Brake torque on the front-left wheel */
#define VR_BRAKE_TORQUE_FR 6u /* input Real, N.m: Brake torque on the front-right wheel */
#define VR_BRAKE_TORQUE_RL 7u /* input Real, N.m: Brake torque on the rear-left wheel */
#define VR_BRAKE_TORQUE_RR 8u /* input Real, N.m: Brake torque on the rear-right wheel */
#define VR_ROAD_BANK_ANGLE 10u /* input Real, rad: Road bank angle under the vehicle (positive = the road's left side higher); tilts gravity in the road's axes exactly */
#define VR_ROAD_GRADE_ANGLE 11u /* input Real, rad: Road grade angle under the vehicle (positive = uphill ahead); tilts gravity in the road's axes exactly */
#define VR_ROAD_HEIGHT_FL 12u /* input Real, m: Road height under the tyre above the level road of rest (positive up; it compresses the tyre), on the front-left wheel */
#define VR_ROAD_HEIGHT_FR 13u /* input Real, m: Road height under the tyre above the level road of rest (positive up; it compresses the tyre), on the front-right wheel */
#define VR_ROAD_HEIGHT_RL 14u /* input Real, m: Road height under the tyre above the level road of rest (positive up; it compresses the tyre), on the rear-left wheel */
#define VR_ROAD_HEIGHT_RR 15u /* input Real, m: Road height under the tyre above the level road of rest (positive up; it compresses the tyre), on the rear-right wheel */
#define VR_ROAD_HEIGHT_RATE_FL 16u /* input Real, m/s: Rate of the road height under the tyre (positive rising; the tyre's damper sees it), on the front-left wheel */
#define VR_ROAD_HEIGHT_RATE_FR 17u /* input Real, m/s: Rate of the road height under the tyre (positive rising; the tyre's damper sees it), on the front-right wheel */
#define VR_ROAD_HEIGHT_RATE_RL 18u /* input Real, m/s: Rate of the road height under the tyre (positive rising; the tyre's damper sees it), on the rear-left wheel */
#define VR_ROAD_HEIGHT_RATE_RR 19u /* input Real, m/s: Rate of the road height under the tyre (positive rising; the tyre's damper sees it), on the rear-right wheel */
#define VR_ROAD_FRICTION_SCALE_FL 20u /* input Real, 1: Road friction as a scale on the tyre's peak friction (Pacejka's lambda_mu on the peak factors D; 1 = the tyre data's road), on the front-left wheel */
#define VR_ROAD_FRICTION_SCALE_FR 21u /* input Real, 1: Road friction as a scale on the tyre's peak friction (Pacejka's lambda_mu on the peak factors D; 1 = the tyre data's road), on the front-right wheel */
#define VR_ROAD_FRICTION_SCALE_RL 22u /* input Real, 1: Road friction as a scale on the tyre's peak friction (Pacejka's lambda_mu on the peak factors D; 1 = the tyre data's road), on the rear-left wheel */
#define VR_ROAD_FRICTION_SCALE_RR 23u /* input Real, 1: Road friction as a scale on the tyre's peak friction (Pacejka's lambda_mu on the peak factors D; 1 = the tyre data's road), on the rear-right wheel */
#define VR_YAW_RATE 100u /* output Real, rad/s: Yaw rate r of the hull */
#define VR_LATERAL_DISPLACEMENT 101u /* output Real, m: Earth-frame lateral position Y of the centre of gravity (departure from the initial path) */
#define VR_YAW_ANGLE 102u /* output Real, rad: Yaw (heading) angle psi of the hull */
#define VR_SIDESLIP_ANGLE 103u /* output Real, rad: Vehicle sideslip angle beta = atan2(v_y, v_x) at the centre of gravity */
#define VR_LATERAL_ACCELERATION 104u /* output Real, m/s2: Lateral acceleration a_y of the centre of gravity, body y axis */
#define VR_LONGITUDINAL_SPEED 105u /* output Real, m/s: Longitudinal speed v_x, body x axis */
#define VR_LONGITUDINAL_POSITION 106u /* output Real, m: Earth-frame longitudinal position X of the centre of gravity */
#define VR_ROLL_ANGLE 107u /* output Real, rad: Roll angle of the sprung body */
#define VR_PITCH_ANGLE 108u /* output Real, rad: Pitch angle of the sprung body (positive nose down, ISO) */
#define VR_ROAD_WHEEL_ANGLE 109u /* output Real, rad: Front road-wheel steer angle delta_f (steering linkage plus active front steering) */
#define VR_TURRET_ANGLE 110u /* output Real, rad: Actual turret angle relative to the hull's x axis */
#define VR_RECOIL_FORCE 111u /* output Real, N: Recoil force on the hull, mean over the last internal step */
#define VR_NORMAL_LOAD_FL 112u /* output Real, N: Tyre normal load, front left */
#define VR_NORMAL_LOAD_FR 113u /* output Real, N: Tyre normal load, front right */
#define VR_NORMAL_LOAD_RL 114u /* output Real, N: Tyre normal load, rear left */
#define VR_NORMAL_LOAD_RR 115u /* output Real, N: Tyre normal load, rear right */
#define VR_WHEEL_LIFT_OFF 116u /* output Boolean: True while any tyre's normal load is zero (a wheel has left the ground) */
#define VR_LATERAL_SPEED 117u /* output Real, m/s: Lateral speed v_y, body y axis */
#define VR_LONGITUDINAL_ACCELERATION 118u /* output Real, m/s2: Longitudinal acceleration a_x of the centre of gravity, body x axis */
#define VR_SHOTS_FIRED 119u /* output Integer: Number of shots fired since the start */
#define VR_DRIVE_TORQUE 120u /* output Real, N.m: Total drive torque on the front axle (held throttle, plus the optional governor) */
#define VR_HEAVE 121u /* output Real, m: Heave of the sprung body from its static equilibrium (positive up) */
#define VR_WHEEL_SPEED_FL 122u /* output Real, rad/s: Wheel spin speed, front left */
#define VR_WHEEL_SPEED_FR 123u /* output Real, rad/s: Wheel spin speed, front right */
#define VR_WHEEL_SPEED_RL 124u /* output Real, rad/s: Wheel spin speed, rear left */
#define VR_WHEEL_SPEED_RR 125u /* output Real, rad/s: Wheel spin speed, rear right */
#define VR_SLIP_ANGLE_FL 126u /* output Real, rad: Tyre slip angle alpha (eq. 22), front left: the angle of the wheel centre's velocity from the wheel heading, positive sliding to the left */
#define VR_SLIP_ANGLE_FR 127u /* output Real, rad: Tyre slip angle alpha (eq. 22), front right: the angle of the wheel centre's velocity from the wheel heading, positive sliding to the left */
#define VR_SLIP_ANGLE_RL 128u /* output Real, rad: Tyre slip angle alpha (eq. 22), rear left: the angle of the wheel centre's velocity from the wheel heading, positive sliding to the left */
#define VR_SLIP_ANGLE_RR 129u /* output Real, rad: Tyre slip angle alpha (eq. 22), rear right: the angle of the wheel centre's velocity from the wheel heading, positive sliding to the left */
#define VR_SLIP_RATIO_FL 130u /* output Real, 1: Longitudinal slip ratio kappa (eq. 23), front left: positive when driving */
#define VR_SLIP_RATIO_FR 131u /* output Real, 1: Longitudinal slip ratio kappa (eq. 23), front right: positive when driving */
#define VR_SLIP_RATIO_RL 132u /* output Real, 1: Longitudinal slip ratio kappa (eq. 23), rear left: positive when driving */
#define VR_SLIP_RATIO_RR 133u /* output Real, 1: Longitudinal slip ratio kappa (eq. 23), rear right: positive when driving */
#define VR_STEERING_WHEEL_ANGLE_ACTUAL 134u /* output Real, rad: Steering-wheel angle: the held input, or the free wheel's angle in hands-off mode */
#define VR_STEERING_WHEEL_REACTION_TORQUE 135u /* output Real, N.m: Reaction torque of the steering system on the steering wheel, K_sc (theta_sc - theta_sw), positive turning it left: the driver's feel, for force feedback */
#define VR_PEAK_ABS_YAW_RATE 136u /* output Real, rad/s: Largest |yaw rate| since the start, over every internal step */
#define VR_PEAK_ABS_YAW_ANGLE 137u /* output Real, rad: Largest |yaw angle| since the start, over every internal step */
#define VR_PEAK_ABS_ROLL_ANGLE 138u /* output Real, rad: Largest |roll angle| since the start, over every internal step */
#define VR_MIN_NORMAL_LOAD 139u /* output Real, N: Smallest normal load of the four tyres since the start, over every internal step */
#define VR_FIRST_LIFT_OFF_TIME 140u /* output Real, s: End of the first internal step with a wheel off the ground; -1 before any */
#define VR_LIFT_OFF_DURATION 141u /* output Real, s: Total time with any wheel off the ground since the start (internal steps ending lifted) */
#define VR_TIPPED_OVER 180u /* output Boolean: True once a step has taken the whole centre of gravity over the line of the outer contact points, moving out (in roll or pitch): the vehicle turns over and the simulation has ended (the step was discarded) */
#define VR_TIP_OVER_TIME 181u /* output Real, s: Time at which the vehicle tipped over (the end of the step whose centre of gravity crossed the outer contact line); -1 while it has not */
#define VR_WHEEL_LIFT_FL 142u /* output Real, m: Height above the road of the contact point of the tyre, front left (0 on the ground) */
#define VR_WHEEL_LIFT_FR 143u /* output Real, m: Height above the road of the contact point of the tyre, front right (0 on the ground) */
#define VR_WHEEL_LIFT_RL 144u /* output Real, m: Height above the road of the contact point of the tyre, rear left (0 on the ground) */
#define VR_WHEEL_LIFT_RR 145u /* output Real, m: Height above the road of the contact point of the tyre, rear right (0 on the ground) */
#define VR_TWO_WHEEL_LIFT 146u /* output Boolean: True while both wheels of one side are at least 50.8 mm off the road (NHTSA's two-wheel lift) */
#define VR_STABILITY_MARGIN 147u /* output Real, m: Stability margin: the smallest gravity lever of the whole vehicle about the lines of its left, right, front and rear contact points (the vehicle tips over where it crosses zero moving out) */
#define VR_GUN_AZIMUTH 160u /* output Real, rad: Earth-frame azimuth of the gun barrel from the X axis (the hull's initial heading), positive to the left; continuous (yaw + turret angle on a level hull, not wrapped) */
#define VR_GUN_ELEVATION 161u /* output Real, rad: Earth-frame elevation of the gun barrel above the horizontal, positive up (the barrel is level in the hull: the hull's roll and pitch tilt it) */
#define VR_GUN_AZIMUTH_RATE 162u /* output Real, rad/s: Rate of the barrel's earth-frame azimuth, from the hull's yaw, roll and pitch rates and the turret rate */
#define VR_GUN_ELEVATION_RATE 163u /* output Real, rad/s: Rate of the barrel's earth-frame elevation, from the hull's yaw, roll and pitch rates and the turret rate */
#define VR_AIM_ERROR_AZIMUTH 164u /* output Real, rad: Aim error in azimuth: barrel azimuth less that of the commanded line of fire (the commanded turret bearing laid from the hull's initial heading), wrapped to (-pi, pi], positive to the left */
#define VR_AIM_ERROR_ELEVATION 165u /* output Real, rad: Aim error in elevation: barrel elevation less that of the commanded line of fire (level), positive up */
#define VR_MUZZLE_X 166u /* output Real, m: Earth-frame position X of the muzzle */
#define VR_MUZZLE_Y 167u /* output Real, m: Earth-frame position Y of the muzzle */
#define VR_MUZZLE_Z 168u /* output Real, m: Height of the muzzle above the road plane (earth Z, up) */
#define VR_INITIAL_SPEED 200u /* parameter Real, m/s: Initial forward speed; the throttle is held at its cruise torque, the set speed of the optional governor (paper: 40 or 60 km/h) */
#define VR_AMMUNITION 201u /* parameter Integer: Ammunition: 1 = 57 mm S-60, 2 = 75 mm KwK 42 (Table 2), 3 = custom (the custom_* parameters) */
#define VR_AMMUNITION_NUMBER 300u /* parameter Integer: The round as an Integer, for importers that ignore Enumeration parameters (libcosim, ecos): 0 = as ammunition says, 1 = 57 mm S-60, 2 = 75 mm KwK 42, 3 = custom; other than 0 it overrides ammunition */
#define VR_CUSTOM_PROJECTILE_MASS 202u /* parameter Real, kg: Projectile mass m_m of the custom round (used when ammunition = 3) */
#define VR_CUSTOM_CHARGE_MASS 203u /* parameter Real, kg: Propellant charge mass m_w of the custom round (used when ammunition = 3) */
#define VR_CUSTOM_MUZZLE_VELOCITY 204u /* parameter Real, m/s: Muzzle velocity v_0 of the custom round (used when ammunition = 3) */
#define VR_CUSTOM_CYCLE_TIME 205u /* parameter Real, s: Functional cycle time t_FC of the custom round: recoil pulse length and burst interval (used when ammunition = 3) */
#define VR_ROAD_FRICTION 206u /* parameter Real, 1: Road friction scale factor mu on the tyres' peak forces (1 = the dry asphalt of the tyre data) */
#define VR_SPRUNG_MASS 207u /* parameter Real, kg: Sprung (body) mass m_b (Table 1) */
#define VR_WHEEL_MASS 208u /* parameter Real, kg: Mass of each wheel (Table 1) */
#define VR_YAW_INERTIA 209u /* parameter Real, kg.m2: Yaw inertia I_z of the vehicle, turret included (Table 1) */
#define VR_ROLL_INERTIA 210u /* parameter Real, kg.m2: Roll inertia of the sprung body (Table 1, 'Roll Inertia') */
#define VR_PITCH_INERTIA 211u /* parameter Real, kg.m2: Pitch inertia of the sprung body (Table 1, 'Pitch Inertia') */
#define VR_WHEEL_INERTIA 212u /* parameter Real, kg.m2: Spin inertia of each wheel (Table 1) */
#define VR_TYRE_RADIUS 213u /* parameter Real, m: Tyre rolling radius R_w (Table 1, printed 0.47 mm) */
#define VR_CG_TO_FRONT_AXLE 214u /* parameter Real, m: Distance l_f from the centre of gravity to the front axle (Table 1) */
#define VR_CG_TO_REAR_AXLE 215u /* parameter Real, m: Distance l_r from the centre of gravity to the rear axle (Table 1) */
#define VR_TRACK_WIDTH 216u /* parameter Real, m: Track width t (Table 1, 'vehicle width') */
#define VR_TYRE_STIFFNESS 217u /* parameter Real, N/m: Vertical tyre stiffness K_t (Table 1) */
#define VR_SUSPENSION_STIFFNESS 218u /* parameter Real, N/m: Suspension spring stiffness K_s (Table 1) */
#define VR_SUSPENSION_DAMPING 219u /* parameter Real, N.s/m: Suspension damping C_s (Table 1) */
#define VR_TRUNNION_OFFSET 220u /* parameter Real, m: Distance c_fire of the trunnion behind the centre of gravity (Table 1) */
#define VR_CG_HEIGHT 221u /* parameter Real, m: Height of the sprung mass's centre of gravity above the ground (not in the paper: a light 4x4 armoured hull, see the model documentation) */
#define VR_TRUNNION_HEIGHT 222u /* parameter Real, m: Height of the gun trunnion above the ground (not in the paper, see the model documentation) */
#define VR_INTERNAL_STEP 223u /* parameter Real, s: Fixed internal integration step (paper: 1 ms) */
#define VR_RIDE_ROLL_CENTRE_HEIGHT_FRONT 224u /* parameter Real, m: Height of the front roll centre (not in the paper: a beam axle's lateral link near hub height) */
#define VR_RIDE_ROLL_CENTRE_HEIGHT_REAR 225u /* parameter Real, m: Height of the rear roll centre (not in the paper: a beam axle's lateral link near hub height) */
#define VR_RIDE_ANTI_ROLL_FRONT 226u /* parameter Real, N.m/rad: Anti-roll bar stiffness of the front axle (not in the paper: 4.1 deg/g suspension roll, 70 % of the load transfer at the front) */
#define VR_RIDE_ANTI_ROLL_REAR 227u /* parameter Real, N.m/rad: Anti-roll bar stiffness of the rear axle (not in the paper: none, see the model documentation) */
#define VR_HANDLING_DRAG_COEFFICIENT 228u /* parameter Real, 1: Aerodynamic drag coefficient C_d (eq. 15) */
#define VR_HANDLING_FRONTAL_AREA 229u /* parameter Real, m2: Frontal area A (not in the paper) */
#define VR_HANDLING_AIR_DENSITY 230u /* parameter Real, kg/m3: Air density rho (ISA sea level) */
#define VR_HANDLING_ROLLING_RESISTANCE_COEFFICIENT 231u /* parameter Real, 1: Rolling-resistance coefficient C_r (eq. 15) */
#define VR_HANDLING_WHEEL_VISCOUS_FRICTION 232u /* parameter Real, N.m.s/rad: Viscous friction of each wheel bearing (not in the paper) */
#define VR_TYRE_RATED_LOAD 233u /* parameter Real, N: Rated load of the vehicle's tyre: the load-scaling reference (not in the paper: the front wheels' static load) */
#define VR_TYRE_CORNERING_STIFFNESS_SCALE 234u /* parameter Real, 1: Scale on the cornering stiffness (lambda_Ky: 0.15 per degree at the rated load, Gillespie's radial tyre) */
#define VR_TYRE_TRAIL_SCALE 235u /* parameter Real, 1: Scale on the pneumatic trail (tyre size: 0.47 m against the passenger-car tyre's 0.31 m) */
#define VR_TYRE_LATERAL_FRICTION_SCALE 320u /* parameter Real, 1: Peak lateral friction scale of the tyre (lambda_muy; 1 = the 1987 set's, the paper vehicle) */
#define VR_TYRE_LONGITUDINAL_FRICTION_SCALE 321u /* parameter Real, 1: Peak longitudinal friction scale of the tyre (lambda_mux; 1 = the 1987 set's, the paper vehicle) */
#define VR_TYRE_LONGITUDINAL_STIFFNESS_SCALE 322u /* parameter Real, 1: Scale on the longitudinal slip stiffness (lambda_Kx; 1 = the 1987 set's, the paper vehicle) */
#define VR_TYRE_LATERAL_RELAXATION_LENGTH 323u /* parameter Real, m: Lateral tyre relaxation length at the rated load, load-dependent as the cornering stiffness (0 = none, the paper) */
#define VR_TYRE_LONGITUDINAL_RELAXATION_LENGTH 324u /* parameter Real, m: Longitudinal tyre relaxation length at the rated load, load-dependent as the slip stiffness (0 = none, the paper) */
#define VR_KINGPIN_CASTER_ANGLE 236u /* parameter Real, rad: Caster angle of the front steering axes (not in the paper: 4 deg, a beam front axle) */
#define VR_KINGPIN_INCLINATION 237u /* parameter Real, rad: Kingpin inclination of the front steering axes (not in the paper: 8 deg, a beam front axle) */
#define VR_KINGPIN_OFFSET 238u /* parameter Real, m: Kingpin offset at the ground, scrub radius (not in the paper: 0.05 m) */
#define VR_GUN_TURRET_INERTIA 239u /* parameter Real, kg.m2: Turret yaw inertia about its own axis (not in the paper) */
#define VR_GUN_TURRET_MAX_RATE 240u /* parameter Real, rad/s: Turret traverse rate limit (not in the paper) */
#define VR_GUN_TURRET_MAX_TORQUE 241u /* parameter Real, N.m: Turret traverse drive torque limit (not in the paper) */
#define VR_GUN_TURRET_POSITION_GAIN 242u /* parameter Real, 1/s: Position-loop gain of the traverse servo */
#define VR_GUN_TURRET_RATE_GAIN 243u /* parameter Real, 1/s: Rate-loop gain of the traverse servo */
#define VR_GUN_BARREL_LENGTH 340u /* parameter Real, m: Distance from the trunnion to the muzzle along the barrel (not in the paper: the 75 mm KwK 42's L/70 barrel, 70 x 75 mm) */
#define VR_POWERTRAIN_MAX_DRIVE_TORQUE 244u /* parameter Real, N.m: Maximum total drive torque at the front wheels (not in the paper) */
#define VR_POWERTRAIN_MAX_POWER 245u /* parameter Real, W: Maximum power at the wheels (not in the paper) */
#define VR_POWERTRAIN_SPEED_GAIN 246u /* parameter Real, N.m/(m/s): Proportional gain of the optional speed governor (0: throttle held, the paper's 'no driver input') */
#define VR_POWERTRAIN_SPEED_INTEGRAL_GAIN 247u /* parameter Real, N.m/m: Integral gain of the optional speed governor (0: throttle held) */
#define VR_STEERING_STEERING_WHEEL_INERTIA 248u /* parameter Real, kg.m2: Steering-wheel moment of inertia, kg m^2 (T3, first I_sc). In the dynamics in hands-off mode (steering.hands_off = 1); with the wheel angle held it is the driver's. */
#define VR_STEERING_STEERING_WHEEL_DAMPING 249u /* parameter Real, N.m.s/rad: Steering-wheel viscous damping, N m s/rad (T3, first B_sc). In the dynamics in hands-off mode. */
#define VR_STEERING_COLUMN_INERTIA 250u /* parameter Real, kg.m2: Steering-column moment of inertia I_sc, kg m^2 (T3, second I_sc). */
#define VR_STEERING_COLUMN_DAMPING 251u /* parameter Real, N.m.s/rad: Steering-column viscous damping B_sc, N m s/rad (T3, second B_sc). */
#define VR_STEERING_COLUMN_STIFFNESS 252u /* parameter Real, N.m/rad: Steering-column rotational stiffness K_sc between wheel and column, N m/rad (T3). */
#define VR_STEERING_TORSION_BAR_STIFFNESS 253u /* parameter Real, N.m/rad: Torsion-bar rotational stiffness K_tr of the rotary valve, N m/rad (T3). */
#define VR_STEERING_PUMP_FLOW 254u /* parameter Real, m3/s: Pump flow rate Q_s, m^3/s (T3). Zero disables the assist. */
#define VR_STEERING_PISTON_AREA 255u /* parameter Real, m2: Piston area A_p, m^2 (T3). */
#define VR_STEERING_CYLINDER_LENGTH 256u /* parameter Real, m: Cylinder length L, m (T3); each chamber is A_p (L/2 +- kappa y_L) long. */
#define VR_STEERING_FLUID_DENSITY 257u /* parameter Real, kg/m3: Fluid density rho, kg/m^3 (T3). */
#define VR_STEERING_SUPPLY_VOLUME 258u /* parameter Real, m3: Fluid volume on the supply side V_s, m^3 (T3). */
#define VR_STEERING_BULK_MODULUS 259u /* parameter Real, Pa: Effective fluid bulk modulus beta_f, Pa (T3). */
#define VR_STEERING_LINKAGE_FRICTION 260u /* parameter Real, N: Coulomb friction of the steering linkage C_SL, N (T3). */
#define VR_STEERING_LINKAGE_STIFFNESS 261u /* parameter Real, N.m/rad: Steering-linkage rotational stiffness K_SL between the linkage and each road wheel, N m/rad (T3). Eq. 34-35 are written per wheel (I_fi,j), so the one road-wheel coordinate of both wheels sees 2 K_SL. */
#define VR_STEERING_VALVE_NOMINAL_AREA 262u /* parameter Real, m2: Metering-orifice area of the centred valve A_1 = A_2 = A_0, m^2 (T3: 2.5 mm^2). */
#define VR_STEERING_SECTOR_GEAR_RATIO 263u /* parameter Real, 1: Sector-gear ratio eta_sg (-), torque ratio of the sector stage (CP: 0.5). */
#define VR_STEERING_FORWARD_EFFICIENCY 264u /* parameter Real, 1: Forward (gear drives linkage) efficiency eta_f (-) (CP: 0.985). */
#define VR_STEERING_BACKWARD_EFFICIENCY 265u /* parameter Real, 1: Backward (linkage drives gear) efficiency eta_B (-) (CP: 0.985). */
#define VR_STEERING_UNIVERSAL_JOINT_ANGLE 266u /* parameter Real, rad: Universal-joint angle phi, rad (CP: 20 deg). */
#define VR_STEERING_STEERING_ARM 267u /* parameter Real, m: Steering arm l = linkage ratio N_M, m/rad: linkage travel per road-wheel radian (CP: steering arm 0.2 m). */
#define VR_STEERING_DISCHARGE_COEFFICIENT 268u /* parameter Real, 1: Orifice discharge coefficient C_do (-) (CP: 0.6). */
#define VR_STEERING_WORM_GEAR_RATIO 269u /* parameter Real, 1: Worm-stage ratio N_w (-) (choice: 47). The total gear torque ratio is G = N_w eta_sg = 23.5; with R_PA = N_M the overall ratio is 22.1:1. */
#define VR_STEERING_PITMAN_ARM_RADIUS 270u /* parameter Real, m: Pitman-arm radius R_PA, m (choice: 0.2 m; +-35 deg arm swing at lock). */
#define VR_STEERING_CYLINDER_LEVER_RATIO 271u /* parameter Real, 1: Cylinder lever ratio kappa (-): piston travel per linkage travel, the cylinder acting on the Pitman arm at kappa R_PA = 0.1 m (choice: 0.5, so that the lock travel fits the 0.15 m cylinder). */
#define VR_STEERING_LINKAGE_MASS 272u /* parameter Real, kg: Steering-linkage mass M_L (drag link, Pitman arm, piston), kg (choice: 20). */
#define VR_STEERING_LINKAGE_DAMPING 273u /* parameter Real, N.s/m: Steering-linkage viscous damping B_L (cylinder seals, joints), N s/m (choice: 1e4; the linearised model is stable for about 5e3..1.5e4). */
#define VR_STEERING_COLUMN_FRICTION 274u /* parameter Real, N.m: Coulomb friction of the column / universal joint F_C, N m (choice: 0.3). */
#define VR_STEERING_ROAD_WHEEL_INERTIA 275u /* parameter Real, kg.m2: Steer inertia of both front road wheels about their kingpins, kg m^2 (choice: 10, two 50 kg wheels of 0.47 m radius with hubs). */
#define VR_STEERING_ROAD_WHEEL_DAMPING 276u /* parameter Real, N.m.s/rad: Steer damping of both road wheels B_fw (bushings), N m s/rad (choice: 250). */
#define VR_STEERING_ROAD_WHEEL_FRICTION 277u /* parameter Real, N.m: Kingpin Coulomb friction of both road wheels C_fw, N m (choice: 40). */
#define VR_STEERING_RELIEF_PRESSURE 278u /* parameter Real, Pa: Pump relief-valve cracking pressure above P_o, Pa (choice: 100 bar). */
#define VR_STEERING_LOCK_ANGLE 279u /* parameter Real, rad: Road-wheel full lock delta_lock, rad (choice: 35 deg). The gear stop is at y_L = N_M delta_lock. */
#define VR_STEERING_HANDS_OFF 280u /* parameter Boolean: Steering input mode: 0 = the driver holds the steering-wheel angle (input steering_wheel_angle), 1 = hands-off: the steering wheel is free and the driver's hand torque (input steering_wheel_torque) acts on it */
#define VR_STEERING_MAX_SUBSTEP 281u /* parameter Real, s: Largest internal integration step of the steering in the split integrator (an option of the native model only; the default coupled integrator takes one ROS2 step per vehicle step, stage by stage with the vehicle, and uses this only in its fallback), s (choice: 2.5e-4, i.e. four ROS2 steps per 1 ms vehicle step, for the 1 % step-response convergence with the two wheels' K_SL in parallel; 5e-4 halves the steering's cost and moves the paper's cases by at most 1e-2 of each signal's peak, 1e-3 by at most 5e-2, most in the slip ratio of a wheel landing after lift-off). */
#define VR_LIMITS_BUMP_TRAVEL 282u /* parameter Real, m: Wheel travel from the static position to the bump stop (not in the paper: half the free stroke of a HMMWV-class shock, see the model documentation) */
#define VR_LIMITS_REBOUND_TRAVEL 283u /* parameter Real, m: Wheel travel from the static position to the rebound stop (not in the paper: half the free stroke of a HMMWV-class shock) */
#define VR_LIMITS_STOP_STIFFNESS 284u /* parameter Real, N/m: Stiffness of the bump and rebound stops at the wheel (not in the paper: secant of the ADAMS/Car elastomer stop at the wheel) */
#define VR_LIMITS_TYRE_DAMPING 285u /* parameter Real, N.s/m: Vertical damping of each tyre (not in the paper: a 37x12.5R16.5 tyre) */
#define VR_LIMITS_TYRE_SECTION_HEIGHT 286u /* parameter Real, m: Tyre section height, the deflection at which the rim reaches the road (not in the paper: 37x12.5R16.5, 0.470 m free radius on a 0.210 m rim) */
#define VR_LIMITS_RIM_STIFFNESS 287u /* parameter Real, N/m: Stiffness of the rim on the road once the tyre is deflected by its section height (not in the paper) */
#define VR_SCHEDULED_SHOT_ENABLED 400u /* parameter Boolean: The FMU fires one shot by itself at scheduled_shot_time (the paper's firing case for a tool that only presses simulate), unless this is false or the importer sets fire_trigger at any time: then the trigger is the importer's alone */
#define VR_SCHEDULED_SHOT_TIME 401u /* parameter Real, s: Simulation time of the FMU's own shot (scheduled_shot_enabled); paper: 1.5 s */

#endif /* ARMOUREDVEHICLE_VR_H */
