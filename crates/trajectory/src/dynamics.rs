//! Equations of motion: 6-DOF (article Eq. 6 and 7) and 3-DOF point mass.
//!
//! **Frame choice.** The state is integrated in ECI (inertial, aligned with
//! ECEF at t = 0, z on the spin axis): position `r`, velocity `v`, the
//! attitude quaternion body → ECI (scalar first) and the body rate relative
//! to inertial space in body axes. Eq. (7) is Newton's law written in the
//! rotating ECEF frame; in ECI the same motion reads `dv/dt = F/m + G`, and
//! the centripetal `−ω×(ω×r)` and Coriolis `−2ω×v` terms of Eq. (7) appear
//! exactly when this is transformed to ECEF (`v_ecef = R(t)ᵀ (v − ω×r)`).
//! Integrating in ECI keeps the two-body invariants (energy, angular
//! momentum) exact properties of the ODE, which the tests check; the Earth
//! rotation enters through the air-relative velocity `v − ω×r` (the
//! atmosphere co-rotates) and the initial state, and the records' latitude
//! and longitude come from `R(t)ᵀ r`. J2 gravity and the height above the
//! ellipsoid ([`ellipsoid_height_m`]) are axisymmetric about the spin axis,
//! so both hold in ECI unchanged and no evaluation turns into ECEF.
//!
//! **Rotation (Eq. 6 with J-dot).** `d(Jω)/dt = M − ω × Jω` about the CG,
//! hence `J ω̇ = M − ω × Jω − J̇ ω` with `J̇ = (dJ/dm_burned) ṁ` from the mass
//! table. The jet-damping term (momentum flux of the exhaust) and the CG
//! motion relative to the body are neglected.
//!
//! **Forces.** Thrust `F = F_vac − p_a A_exit` along the gimballed nozzle
//! axis, acting at the gimbal station (lever arm from the *current* CG);
//! aerodynamic forces from the database at the current Mach and
//! air-relative (u, v, w), moments transferred from the table's reference
//! station to the current CG, plus damping `Cmq q L/(2V)` etc. with the body
//! rate relative to the (co-rotating) air; gravity from the environment.
//!
//! **3-DOF.** The body x axis is the commanded thrust direction (attitude
//! held perfectly); thrust along it, and the aerodynamic force of the table
//! at the resulting total angle of attack resolved into drag and lift (no
//! moments). Attitude and rate states are carried but frozen.

use lvmdo_bus::aero::AeroTable;
use lvmdo_bus::mass::{ConfigurationMass, MassState};
use lvmdo_bus::propulsion::StageMotor;
use lvmdo_environment::atmosphere::us1976_flight;
use lvmdo_environment::earth::{ECCENTRICITY_SQUARED, EQUATORIAL_RADIUS_M, OMEGA_RAD_S};
use lvmdo_environment::gravity::{GravityModel, J2Gravity, PointMass};
use lvmdo_environment::us1976_air::FlightAir;
use lvmdo_environment::wind::WindProfile;
use nalgebra::{Matrix3, SVector, Vector3};

/// Length of the integrated state vector: r (3), v (3), q (4), ω (3),
/// propellant burned (1).
pub const STATE_LEN: usize = 14;

/// The integrated state vector: `[r_eci (m), v_eci (m/s), q_body_to_eci
/// (w, x, y, z), omega_body (rad/s, body axes, relative to inertial),
/// burned_kg]`.
pub type StateVector = SVector<f64, STATE_LEN>;

/// The layout of a [`StateVector`], by name: position r (ECI, m), velocity
/// v (ECI, m/s), the body-to-ECI quaternion (w, i, j, k), the body rates ω
/// (rad/s) and the propellant burned (kg). Accessors inline to the indexed
/// loads and stores (the RK4-step bench is unchanged).
pub mod state_index {
    /// First of the three position components.
    pub const POSITION: usize = 0;
    /// First of the three velocity components.
    pub const VELOCITY: usize = 3;
    /// The quaternion's w, then i, j, k.
    pub const QUATERNION: usize = 6;
    /// First of the three body rates.
    pub const RATES: usize = 10;
    /// Propellant burned in the current configuration.
    pub const BURNED: usize = 13;
}

/// Position r, ECI, m.
#[inline(always)]
pub fn position(x: &StateVector) -> Vector3<f64> {
    let i = state_index::POSITION;
    Vector3::new(x[i], x[i + 1], x[i + 2])
}

/// Velocity v, ECI, m/s.
#[inline(always)]
pub fn velocity(x: &StateVector) -> Vector3<f64> {
    let i = state_index::VELOCITY;
    Vector3::new(x[i], x[i + 1], x[i + 2])
}

/// The body-to-ECI quaternion as stored, [w, i, j, k] (not normalised).
#[inline(always)]
pub fn quaternion(x: &StateVector) -> [f64; 4] {
    let i = state_index::QUATERNION;
    [x[i], x[i + 1], x[i + 2], x[i + 3]]
}

/// Body rates ω, rad/s.
#[inline(always)]
pub fn rates(x: &StateVector) -> Vector3<f64> {
    let i = state_index::RATES;
    Vector3::new(x[i], x[i + 1], x[i + 2])
}

/// Propellant burned in the current configuration, kg.
#[inline(always)]
pub fn burned_kg(x: &StateVector) -> f64 {
    x[state_index::BURNED]
}

/// Store the quaternion [w, i, j, k].
#[inline(always)]
pub fn set_quaternion(x: &mut StateVector, q: [f64; 4]) {
    x.fixed_rows_mut::<4>(state_index::QUATERNION).copy_from_slice(&q);
}

/// Store the body rates.
#[inline(always)]
pub fn set_rates(x: &mut StateVector, omega: &Vector3<f64>) {
    x.fixed_rows_mut::<3>(state_index::RATES).copy_from(omega);
}

/// Store the propellant burned.
#[inline(always)]
pub fn set_burned_kg(x: &mut StateVector, burned_kg: f64) {
    x[state_index::BURNED] = burned_kg;
}

/// Model fidelity of a flight.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Fidelity {
    /// Rigid body: translation (Eq. 7) and rotation (Eq. 6), attitude
    /// autopilot commanding the gimbal.
    #[default]
    SixDof,
    /// Point mass: attitude held perfectly on the guidance command, lift
    /// and drag only.
    ThreeDof,
}

/// Gravity field used by the dynamics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gravity {
    /// Keplerian point mass.
    PointMass(PointMass),
    /// Point mass plus J2 (WGS-84 / EGM2008 constants by default).
    J2(J2Gravity),
    /// A central field of constant magnitude `g_m_s2` toward the Earth's
    /// centre: uniform gravity along the path of a vertical flight, for
    /// checks against closed forms (orbit quantities use `mu_m3_s2`).
    Radial {
        /// Magnitude, m/s².
        g_m_s2: f64,
        /// Gravitational parameter for orbit quantities, m³/s².
        mu_m3_s2: f64,
    },
}

impl Default for Gravity {
    fn default() -> Self {
        Gravity::J2(J2Gravity::default())
    }
}

impl Gravity {
    /// Gravitational acceleration, m/s², in ECI at the ECI position (valid
    /// because both models are axisymmetric about the spin axis).
    #[inline]
    pub fn acceleration(&self, r_eci_m: &Vector3<f64>) -> Vector3<f64> {
        match self {
            Gravity::PointMass(g) => g.acceleration(r_eci_m),
            Gravity::J2(g) => g.acceleration(r_eci_m),
            Gravity::Radial { g_m_s2, .. } => -r_eci_m * (g_m_s2 / r_eci_m.norm()),
        }
    }

    /// Gravitational potential, m²/s², at the ECI position.
    pub fn potential(&self, r_eci_m: &Vector3<f64>) -> f64 {
        match self {
            Gravity::PointMass(g) => g.potential(r_eci_m),
            Gravity::J2(g) => g.potential(r_eci_m),
            Gravity::Radial { g_m_s2, .. } => g_m_s2 * r_eci_m.norm(),
        }
    }

    /// Gravitational parameter, m³/s².
    pub fn mu_m3_s2(&self) -> f64 {
        match self {
            Gravity::PointMass(g) => g.mu_m3_s2,
            Gravity::J2(g) => g.mu_m3_s2,
            Gravity::Radial { mu_m3_s2, .. } => *mu_m3_s2,
        }
    }
}

/// What drives the dynamics between two samples of the guidance and
/// autopilot: their outputs are held (a digital controller sampled at the
/// phase's period; see [`crate::integrator`]).
#[derive(Debug, Clone, Copy)]
pub struct Phase<'a> {
    /// Mass properties of the current configuration.
    pub mass: &'a ConfigurationMass,
    /// Aerodynamic table of the current configuration (`None`: no
    /// aerodynamic force or moment).
    pub aero: Option<&'a AeroTable>,
    /// The motor that burns in this configuration, if any.
    pub motor: Option<&'a StageMotor>,
    /// Ignition time of `motor`, s since the start of the flight.
    pub ignition_time_s: f64,
    /// Whether the motor burns over this step. Steps end exactly on
    /// ignition and burnout, so the driver sets this once per step (see
    /// [`Phase::motor_burning_at`]) and the thrust curve is read with its
    /// time clamped into the burn; RK4 then never sees the thrust jump
    /// inside a step.
    pub motor_burning: bool,
    /// Unit thrust direction in body axes, from the nozzle deflections
    /// ([`thrust_direction_body`]; set once per step so the step does not
    /// recompute its sines): `Vector3::x()` for an undeflected nozzle.
    pub nozzle_direction_body: Vector3<f64>,
    /// 3-DOF only: the commanded body x axis (thrust direction), unit, ECI.
    pub thrust_direction_eci: Vector3<f64>,
    /// Gravity field.
    pub gravity: Gravity,
    /// 6-DOF or 3-DOF.
    pub fidelity: Fidelity,
    /// The air beyond the standard atmosphere: wind and density scale.
    pub weather: &'a Weather,
}

/// The air a body flies through beyond the U.S. Standard Atmosphere 1976:
/// a wind profile carried by the rotating Earth and a scale on the density
/// (a dispersion of the atmosphere). [`Weather::CALM`] (no wind, scale 1)
/// is the nominal air of every flight unless a mission sets a profile.
#[derive(Debug, Clone, PartialEq)]
pub struct Weather {
    /// The wind, relative to the Earth's surface (`None`: calm).
    pub wind: Option<WindProfile>,
    /// Factor on the standard atmosphere's density (1: the standard).
    /// Pressure and temperature are left alone: the Mach number and the
    /// nozzle's back pressure keep their standard values, the dynamic
    /// pressure and so the aerodynamic forces scale.
    pub density_scale: f64,
}

impl Weather {
    /// No wind, the standard density.
    pub const CALM: Weather = Weather {
        wind: None,
        density_scale: 1.0,
    };

    /// Check the density scale (finite, positive) and name it.
    pub fn validate(&self) -> Result<(), crate::TrajectoryError> {
        crate::error::positive("weather.density_scale", self.density_scale)?;
        Ok(())
    }
}

impl Default for Weather {
    fn default() -> Self {
        Weather::CALM
    }
}

/// The calm air, for phases built without a mission's weather.
pub static CALM: Weather = Weather::CALM;

/// The wind's velocity in ECI at the ECI position `r_eci` (geometric
/// altitude `altitude_m` above the ellipsoid): the profile's east and
/// north components along the local east and geodetic north. Both
/// directions are the same in ECI and ECEF up to the rotation about the
/// spin axis, which they follow, so no time is needed: east is
/// `ẑ × r / |ẑ × r|`, the local vertical the normal of the ellipsoid
/// through the point's scaled coordinates, `(x/a², y/a², z/b²)`
/// normalised (the geodetic normal on the surface, within 1e-5 rad of it
/// up to 100 km; NIMA TR8350.2's ellipsoid), north `up × east`.
/// Allocation-free.
#[inline]
pub fn wind_eci(wind: &WindProfile, r_eci: &Vector3<f64>, altitude_m: f64) -> Vector3<f64> {
    let (east, north) = wind.velocity_en_m_s(altitude_m);
    let rho = r_eci.x.hypot(r_eci.y);
    if rho <= 0.0 || !(east.is_finite() && north.is_finite()) {
        // On the spin axis east is undefined; a wind there is not modelled.
        return Vector3::zeros();
    }
    let e = Vector3::new(-r_eci.y / rho, r_eci.x / rho, 0.0);
    let a2 = EQUATORIAL_RADIUS_M * EQUATORIAL_RADIUS_M;
    let b2 = a2 * (1.0 - ECCENTRICITY_SQUARED);
    let up = Vector3::new(r_eci.x / a2, r_eci.y / a2, r_eci.z / b2).normalize();
    let n = up.cross(&e);
    e * east + n * north
}

impl Phase<'_> {
    /// Whether `other` drives the same dynamics except for the nozzle's
    /// and the 3-DOF thrust's direction (the same records, by address, and
    /// the same motor state, gravity and fidelity).
    #[inline]
    pub fn same_but_the_nozzle(&self, other: &Phase<'_>) -> bool {
        std::ptr::eq(self.mass, other.mass)
            && self.aero.map(std::ptr::from_ref) == other.aero.map(std::ptr::from_ref)
            && self.motor.map(std::ptr::from_ref) == other.motor.map(std::ptr::from_ref)
            && self.ignition_time_s.to_bits() == other.ignition_time_s.to_bits()
            && self.motor_burning == other.motor_burning
            && self.gravity == other.gravity
            && self.fidelity == other.fidelity
            && std::ptr::eq(self.weather, other.weather)
    }

    /// Whether the motor burns during a step whose midpoint is `t_mid_s`
    /// (also usable at an instant: burning on `[ignition, burnout)`).
    #[inline]
    pub fn motor_burning_at(&self, t_mid_s: f64) -> bool {
        match self.motor {
            Some(m) => {
                let tau = t_mid_s - self.ignition_time_s;
                tau >= 0.0 && tau < m.curve.burn_time_s()
            }
            None => false,
        }
    }

    /// The evaluation at the instant `t_s`, with the motor's state set for
    /// that instant (records, events, guidance; a step sets it for its
    /// midpoint instead).
    #[inline]
    pub fn evaluate_at(&mut self, t_s: f64, x: &StateVector) -> Evaluation {
        self.motor_burning = self.motor_burning_at(t_s);
        evaluate(self, t_s, x)
    }
}

/// Everything the dynamics computes at one instant (for the derivative,
/// the history, events and guidance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Inertial acceleration, m/s², ECI.
    pub accel_eci_m_s2: Vector3<f64>,
    /// Angular acceleration relative to inertial space, rad/s², body axes.
    pub omega_dot_body_rad_s2: Vector3<f64>,
    /// Quaternion rate (w, x, y, z), 1/s.
    pub q_dot: [f64; 4],
    /// Propellant mass flow, kg/s.
    pub mass_flow_kg_s: f64,
    /// Total mass, kg.
    pub mass_kg: f64,
    /// CG station from the nose, m.
    pub cg_from_nose_m: f64,
    /// Height above the WGS-84 ellipsoid along the geocentric radius, m
    /// ([`ellipsoid_height_m`]: within 1 m of the geodetic height below
    /// 100 km; the records report the exact geodetic height).
    pub altitude_m: f64,
    /// Velocity relative to the air (co-rotating atmosphere), m/s, ECI.
    pub v_air_eci_m_s: Vector3<f64>,
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure, Pa.
    pub dynamic_pressure_pa: f64,
    /// Ambient pressure, Pa.
    pub pressure_pa: f64,
    /// Angle of attack, rad.
    pub alpha_rad: f64,
    /// Sideslip angle, rad.
    pub beta_rad: f64,
    /// Delivered thrust, N.
    pub thrust_n: f64,
    /// Vacuum thrust from the table, N.
    pub thrust_vac_n: f64,
    /// Unit direction of the delivered thrust, ECI (the body x axis turned
    /// by the nozzle deflection in 6-DOF, the command in 3-DOF; zero in the
    /// derivative-only evaluation of the RK4 stages).
    pub thrust_direction_eci: Vector3<f64>,
    /// Gravitational acceleration, m/s², ECI.
    pub gravity_eci_m_s2: Vector3<f64>,
    /// Total moment about the CG, N·m, body axes.
    pub moment_body_n_m: Vector3<f64>,
    /// The aerodynamic part of the moment about the CG (static and
    /// damping), N·m, body axes.
    pub aero_moment_body_n_m: Vector3<f64>,
    /// Moment arm from the CG to the gimbal, m (positive: gimbal aft).
    pub gimbal_lever_m: f64,
    /// Inertia about the CG, kg·m², body axes.
    pub inertia_kg_m2: Matrix3<f64>,
}

/// Height of a position above the WGS-84 ellipsoid measured along the
/// geocentric radius, m: `|r| − R(φc)` with the ellipsoid radius
/// `R = a sqrt(1 − e²) / sqrt(1 − e² cos² φc)` at the geocentric latitude
/// φc. It differs from the geodetic height (along the normal) by about
/// `h δ²/2`, δ ≤ 0.19° the angle between normal and radius: under 1 m below
/// 100 km (test below), which for the atmosphere is a density error under
/// 0.02 %. Two square roots instead of the closed-form geodetic inversion
/// (which costs ~5× more and was the largest term of the RK4 step).
///
/// It reads only `|r|` and the distance from the spin axis (`x² + y²`),
/// which the Earth's rotation about z leaves unchanged, so the ECI and the
/// ECEF components of one position give the same height (to rounding):
/// the dynamics pass the ECI position and turn nothing into ECEF.
#[inline]
pub fn ellipsoid_height_m(r_m: &Vector3<f64>) -> f64 {
    let r2 = r_m.norm_squared();
    let r = r2.sqrt();
    let cos2 = (r_m.x * r_m.x + r_m.y * r_m.y) / r2;
    let radius =
        EQUATORIAL_RADIUS_M * ((1.0 - ECCENTRICITY_SQUARED) / (1.0 - ECCENTRICITY_SQUARED * cos2)).sqrt();
    r - radius
}

/// Body → ECI rotation matrix of a unit quaternion (w, x, y, z).
#[inline]
pub fn quaternion_to_matrix(w: f64, x: f64, y: f64, z: f64) -> Matrix3<f64> {
    Matrix3::new(
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        1.0 - 2.0 * (x * x + y * y),
    )
}

/// Direction of the thrust in body axes for the nozzle deflections (rad):
/// `(cos dp cos dy, −sin dy, sin dp cos dy)`. A motor's misalignment
/// ([`lvmdo_bus::propulsion::ThrustAlignment`]) is added to the gimbal's
/// deflections by the caller ([`nozzle_direction`]).
#[inline]
pub fn thrust_direction_body(gimbal_pitch_rad: f64, gimbal_yaw_rad: f64) -> Vector3<f64> {
    let (sp, cp) = gimbal_pitch_rad.sin_cos();
    let (sy, cy) = gimbal_yaw_rad.sin_cos();
    Vector3::new(cp * cy, -sy, sp * cy)
}

/// The thrust's direction in body axes for the gimbal's deflections plus
/// the motor's misalignment (none without a motor): `pitch + 0` is
/// `pitch`, so an aligned motor gives [`thrust_direction_body`]'s bits.
#[inline]
pub fn nozzle_direction(
    motor: Option<&StageMotor>,
    gimbal_pitch_rad: f64,
    gimbal_yaw_rad: f64,
) -> Vector3<f64> {
    let [mp, my] = motor.map_or([0.0; 2], |m| m.alignment.misalignment_rad);
    thrust_direction_body(gimbal_pitch_rad + mp, gimbal_yaw_rad + my)
}

/// Evaluate the dynamics at time `t_s` (s since the flight's epoch, where
/// ECI and ECEF coincide) and state `x`. Allocation-free.
#[inline]
pub fn evaluate(phase: &Phase<'_>, t_s: f64, x: &StateVector) -> Evaluation {
    evaluate_impl::<true>(phase, t_s, x)
}

/// The state-derived quantities both fidelities share at an instant.
struct Instant {
    qw: f64,
    qx: f64,
    qy: f64,
    qz: f64,
    omega: Vector3<f64>,
    ms: MassState,
    mass: f64,
    cg: f64,
    inertia: Matrix3<f64>,
    thrust_vac: f64,
    mdot: f64,
    altitude: f64,
    air: FlightAir,
    v_air: Vector3<f64>,
    speed_air: f64,
    qbar: f64,
    mach: f64,
    thrust: f64,
    g: Vector3<f64>,
}

/// The evaluation; with `OUTPUTS = false` the quantities that only the
/// records need (angle of attack, sideslip) are skipped.
#[inline(always)]
fn evaluate_impl<const OUTPUTS: bool>(phase: &Phase<'_>, t_s: f64, x: &StateVector) -> Evaluation {
    let at = instant::<OUTPUTS>(phase, t_s, x);
    match phase.fidelity {
        Fidelity::SixDof => six_dof::<OUTPUTS>(phase, at),
        Fidelity::ThreeDof => three_dof::<OUTPUTS>(phase, at),
    }
}

/// The attitude, rates, mass properties, motor, position on the rotating
/// Earth, air and gravity of the state `x` at `t_s`. Without outputs, a
/// body with no aerodynamic table and no thrust skips the atmosphere
/// (nothing in its derivative reads it).
#[inline(always)]
fn instant<const OUTPUTS: bool>(phase: &Phase<'_>, t_s: f64, x: &StateVector) -> Instant {
    let r = position(x);
    let v = velocity(x);
    let [w, i, j, k] = quaternion(x);
    let qn = (w * w + i * i + j * j + k * k).sqrt();
    let (qw, qx, qy, qz) = (w / qn, i / qn, j / qn, k / qn);
    let omega = rates(x);
    let burned = burned_kg(x);

    // Mass properties of the configuration at the propellant burned.
    let ms = phase.mass.at(burned);
    let mass = ms.sample.mass_kg;
    let cg = ms.sample.cg_from_nose_m;
    let inertia = Matrix3::from_fn(|i, j| ms.sample.inertia_kg_m2[i][j]);

    // Motor.
    let (thrust_vac, mdot, exit_area) = match phase.motor {
        Some(m) if phase.motor_burning => {
            let tb = m.curve.burn_time_s();
            let s = m.curve.at((t_s - phase.ignition_time_s).clamp(0.0, tb));
            (s.thrust_vac_n, s.mass_flow_kg_s, m.exit_area_m2)
        }
        _ => (0.0, 0.0, 0.0),
    };

    // Position on the rotating Earth and the co-rotating air.
    let altitude = ellipsoid_height_m(&r);
    let air = if OUTPUTS || phase.aero.is_some() || thrust_vac > 0.0 {
        let mut air = us1976_flight(altitude);
        // Exact for the standard scale (x · 1 = x).
        air.density_kg_m3 *= phase.weather.density_scale;
        air
    } else {
        FlightAir {
            temperature_k: 0.0,
            pressure_pa: 0.0,
            density_kg_m3: 0.0,
            speed_of_sound_m_s: 0.0,
            dynamic_viscosity_pa_s: 0.0,
        }
    };
    let mut v_air = Vector3::new(v.x + OMEGA_RAD_S * r.y, v.y - OMEGA_RAD_S * r.x, v.z);
    if let Some(wind) = &phase.weather.wind {
        v_air -= wind_eci(wind, &r, altitude);
    }
    let speed_air = v_air.norm();
    let qbar = 0.5 * air.density_kg_m3 * speed_air * speed_air;
    let mach = if air.speed_of_sound_m_s > 0.0 {
        speed_air / air.speed_of_sound_m_s
    } else {
        0.0
    };
    let thrust = if thrust_vac > 0.0 {
        (thrust_vac - air.pressure_pa * exit_area).max(0.0)
    } else {
        0.0
    };
    let g = phase.gravity.acceleration(&r);

    Instant {
        qw,
        qx,
        qy,
        qz,
        omega,
        ms,
        mass,
        cg,
        inertia,
        thrust_vac,
        mdot,
        altitude,
        air,
        v_air,
        speed_air,
        qbar,
        mach,
        thrust,
        g,
    }
}

/// The part of a 6-DOF evaluation that does not depend on the nozzle's
/// direction: the attitude matrix, the aerodynamic force and moment about
/// the CG, the thrust's magnitude and lever, the gyroscopic and J-dot terms.
/// [`NozzleFree::derivative`] adds the thrust along a nozzle direction in the
/// same order of operations as [`evaluate`], so a derivative finished from
/// a stored part is the derivative, bit for bit: the launch reuses the end
/// of one step's evaluation as the first stage of the next when only the
/// gimbal moved in between.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NozzleFree {
    c_bi: Matrix3<f64>,
    /// Aerodynamic force, body axes, N.
    force_b: Vector3<f64>,
    /// Aerodynamic moment about the CG, body axes, N·m.
    moment_b: Vector3<f64>,
    thrust: f64,
    lever: f64,
    /// The CG's lateral offset from the thrust axis, body y and z, m.
    cg_offset_m: [f64; 2],
    mass: f64,
    g: Vector3<f64>,
    /// ω × (J ω), body axes.
    gyroscopic: Vector3<f64>,
    /// J-dot ω, body axes.
    j_dot_omega: Vector3<f64>,
    inertia: Matrix3<f64>,
    q_dot: [f64; 4],
    mdot: f64,
}

impl NozzleFree {
    /// The inertial acceleration (ECI) and the angular acceleration (body)
    /// with the thrust along `nozzle_direction_body`, and the total moment.
    #[inline(always)]
    fn finish(&self, nozzle_direction_body: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let mut force_b = self.force_b;
        let mut moment_b = self.moment_b;
        if self.thrust > 0.0 {
            let f_t = self.thrust * nozzle_direction_body;
            force_b += f_t;
            // From the CG to the gimbal point: the lever along the axis and
            // the CG's lateral offset from the thrust axis (0 − 0 = +0, so
            // an aligned vehicle's moment is the same bits as without).
            let [dy, dz] = self.cg_offset_m;
            moment_b += Vector3::new(-self.lever, 0.0 - dy, 0.0 - dz).cross(&f_t);
        }
        let accel = self.c_bi * force_b / self.mass + self.g;
        let rhs = moment_b - self.gyroscopic - self.j_dot_omega;
        (accel, solve_symmetric3(&self.inertia, &rhs), moment_b)
    }

    /// The state derivative of `x` (the state this part was evaluated at)
    /// with the thrust along `nozzle_direction_body`.
    #[inline]
    pub fn derivative(&self, nozzle_direction_body: &Vector3<f64>, x: &StateVector, dx: &mut StateVector) {
        use state_index::{BURNED, POSITION, QUATERNION, RATES, VELOCITY};
        let (accel, omega_dot, _) = self.finish(nozzle_direction_body);
        dx.fixed_rows_mut::<3>(POSITION).copy_from(&velocity(x));
        dx.fixed_rows_mut::<3>(VELOCITY).copy_from(&accel);
        dx.fixed_rows_mut::<4>(QUATERNION).copy_from_slice(&self.q_dot);
        dx.fixed_rows_mut::<3>(RATES).copy_from(&omega_dot);
        dx[BURNED] = self.mdot;
    }
}

/// The 6-DOF evaluation at `t_s` and `x` with its nozzle-free part (`None`
/// in 3-DOF).
#[inline]
pub fn evaluate_with_part(phase: &Phase<'_>, t_s: f64, x: &StateVector) -> (Evaluation, Option<NozzleFree>) {
    let at = instant::<true>(phase, t_s, x);
    match phase.fidelity {
        Fidelity::SixDof => {
            let part = nozzle_free::<true>(phase, &at);
            (six_dof_from::<true>(phase, &at, &part), Some(part))
        }
        Fidelity::ThreeDof => (three_dof::<true>(phase, at), None),
    }
}

/// The rigid body's forces and moments: aerodynamics about the moving CG
/// with the rates' damping, thrust along the deflected nozzle at the
/// gimbal, and Euler's equations with the inertia's rate of change.
#[inline(always)]
fn six_dof<const OUTPUTS: bool>(phase: &Phase<'_>, at: Instant) -> Evaluation {
    let part = nozzle_free::<OUTPUTS>(phase, &at);
    six_dof_from::<OUTPUTS>(phase, &at, &part)
}

/// Everything of [`six_dof`] but the thrust's direction.
#[inline(always)]
fn nozzle_free<const OUTPUTS: bool>(phase: &Phase<'_>, at: &Instant) -> NozzleFree {
    let Instant {
        qw,
        qx,
        qy,
        qz,
        omega,
        ms,
        mass,
        cg,
        inertia,
        mdot,
        v_air,
        speed_air,
        qbar,
        mach,
        thrust,
        g,
        ..
    } = *at;
    let c_bi = quaternion_to_matrix(qw, qx, qy, qz);
    let c_ib = c_bi.transpose();
    let v_air_b = c_ib * v_air;
    let mut force_b = Vector3::zeros();
    let mut moment_b = Vector3::zeros();
    if let Some(table) = phase.aero
        && qbar > 0.0
    {
        let k = table
            .coefficients_body(mach, v_air_b.x, v_air_b.y, v_air_b.z, thrust > 0.0)
            .transferred(table.moment_reference_from_nose_m, cg, table.reference_length_m);
        let qs = qbar * table.reference_area_m2;
        let l = table.reference_length_m;
        force_b += qs * Vector3::new(k.cx, k.cy, k.cz);
        // Rates relative to the co-rotating air, body axes.
        let w_rel = omega - c_ib * Vector3::new(0.0, 0.0, OMEGA_RAD_S);
        let damp = l / (2.0 * speed_air);
        moment_b += qs
            * l
            * Vector3::new(
                k.cl + k.clp * w_rel.x * damp,
                k.cm + k.cmq * w_rel.y * damp,
                k.cn + k.cnr * w_rel.z * damp,
            );
    }
    let lever = phase.mass.gimbal_from_nose_m - cg;
    let j_dot = Matrix3::from_fn(|i, j| ms.dinertia_dburned_m2[i][j]) * mdot;
    let (wx, wy, wz) = (omega.x, omega.y, omega.z);
    NozzleFree {
        c_bi,
        force_b,
        moment_b,
        thrust,
        lever,
        cg_offset_m: phase.motor.map_or([0.0; 2], |m| m.alignment.cg_offset_m),
        mass,
        g,
        gyroscopic: omega.cross(&(inertia * omega)),
        j_dot_omega: j_dot * omega,
        inertia,
        q_dot: [
            -0.5 * (qx * wx + qy * wy + qz * wz),
            0.5 * (qw * wx + qy * wz - qz * wy),
            0.5 * (qw * wy + qz * wx - qx * wz),
            0.5 * (qw * wz + qx * wy - qy * wx),
        ],
        mdot,
    }
}

/// The 6-DOF evaluation from its nozzle-free part and the phase's nozzle.
#[inline(always)]
fn six_dof_from<const OUTPUTS: bool>(phase: &Phase<'_>, at: &Instant, part: &NozzleFree) -> Evaluation {
    let (mut alpha, mut beta) = (0.0, 0.0);
    if OUTPUTS && at.speed_air > 0.0 {
        let v_air_b = part.c_bi.transpose() * at.v_air;
        alpha = v_air_b.z.atan2(v_air_b.x);
        beta = (v_air_b.y / at.speed_air).clamp(-1.0, 1.0).asin();
    }
    let (accel, omega_dot, moment_b) = part.finish(&phase.nozzle_direction_body);
    Evaluation {
        accel_eci_m_s2: accel,
        omega_dot_body_rad_s2: omega_dot,
        q_dot: part.q_dot,
        mass_flow_kg_s: at.mdot,
        mass_kg: at.mass,
        cg_from_nose_m: at.cg,
        altitude_m: at.altitude,
        v_air_eci_m_s: at.v_air,
        mach: at.mach,
        dynamic_pressure_pa: at.qbar,
        pressure_pa: at.air.pressure_pa,
        alpha_rad: alpha,
        beta_rad: beta,
        thrust_n: at.thrust,
        thrust_vac_n: at.thrust_vac,
        thrust_direction_eci: if OUTPUTS {
            part.c_bi * phase.nozzle_direction_body
        } else {
            Vector3::zeros()
        },
        gravity_eci_m_s2: at.g,
        moment_body_n_m: moment_b,
        aero_moment_body_n_m: part.moment_b,
        gimbal_lever_m: part.lever,
        inertia_kg_m2: at.inertia,
    }
}

/// The point mass: thrust along the commanded direction, the table's
/// force in the plane of the command and the air velocity.
#[inline(always)]
fn three_dof<const OUTPUTS: bool>(phase: &Phase<'_>, at: Instant) -> Evaluation {
    let Instant {
        mass,
        cg,
        inertia,
        thrust_vac,
        mdot,
        altitude,
        air,
        v_air,
        qbar,
        mach,
        thrust,
        g,
        ..
    } = at;
    let d = phase.thrust_direction_eci;
    let mut force = thrust * d;
    let u = v_air.dot(&d);
    let cross = v_air - u * d;
    let w = cross.norm();
    let alpha_t = if OUTPUTS { w.atan2(u) } else { 0.0 };
    if let Some(table) = phase.aero
        && qbar > 0.0
    {
        // Body frame with x = d and the crossflow in +z: no side
        // force, the table's force is drag and lift only.
        let k = table.coefficients_body(mach, u, 0.0, w, thrust > 0.0);
        let qs = qbar * table.reference_area_m2;
        let z_axis = if w > 0.0 { cross / w } else { Vector3::zeros() };
        force += qs * (k.cx * d + k.cz * z_axis);
    }
    Evaluation {
        accel_eci_m_s2: force / mass + g,
        omega_dot_body_rad_s2: Vector3::zeros(),
        q_dot: [0.0; 4],
        mass_flow_kg_s: mdot,
        mass_kg: mass,
        cg_from_nose_m: cg,
        altitude_m: altitude,
        v_air_eci_m_s: v_air,
        mach,
        dynamic_pressure_pa: qbar,
        pressure_pa: air.pressure_pa,
        alpha_rad: alpha_t,
        beta_rad: 0.0,
        thrust_n: thrust,
        thrust_vac_n: thrust_vac,
        thrust_direction_eci: d,
        gravity_eci_m_s2: g,
        moment_body_n_m: Vector3::zeros(),
        aero_moment_body_n_m: Vector3::zeros(),
        gimbal_lever_m: phase.mass.gimbal_from_nose_m - cg,
        inertia_kg_m2: inertia,
    }
}

/// The state derivative for RK4.
#[inline]
pub fn derivative(phase: &Phase<'_>, t_s: f64, x: &StateVector, dx: &mut StateVector) {
    let e = evaluate_impl::<false>(phase, t_s, x);
    use state_index::{BURNED, POSITION, QUATERNION, RATES, VELOCITY};
    dx.fixed_rows_mut::<3>(POSITION).copy_from(&velocity(x));
    dx.fixed_rows_mut::<3>(VELOCITY).copy_from(&e.accel_eci_m_s2);
    dx.fixed_rows_mut::<4>(QUATERNION).copy_from_slice(&e.q_dot);
    dx.fixed_rows_mut::<3>(RATES).copy_from(&e.omega_dot_body_rad_s2);
    dx[BURNED] = e.mass_flow_kg_s;
}

/// Solve `J x = b` for a symmetric 3×3 `J` by the adjugate (Cramer); a
/// singular `J` gives non-finite components, which the flight's guard
/// reports.
#[inline]
fn solve_symmetric3(j: &Matrix3<f64>, b: &Vector3<f64>) -> Vector3<f64> {
    let (a, bb, c) = (j[(0, 0)], j[(0, 1)], j[(0, 2)]);
    let (d, e) = (j[(1, 1)], j[(1, 2)]);
    let f = j[(2, 2)];
    let c00 = d * f - e * e;
    let c01 = c * e - bb * f;
    let c02 = bb * e - c * d;
    let c11 = a * f - c * c;
    let c12 = bb * c - a * e;
    let c22 = a * d - bb * bb;
    let det = a * c00 + bb * c01 + c * c02;
    let inv = 1.0 / det;
    Vector3::new(
        (c00 * b.x + c01 * b.y + c02 * b.z) * inv,
        (c01 * b.x + c11 * b.y + c12 * b.z) * inv,
        (c02 * b.x + c12 * b.y + c22 * b.z) * inv,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// The derivative finished from a stored nozzle-free part, for another
    /// nozzle direction, is the derivative of that phase bit for bit, and
    /// so is an RK4 step started from it (the launch's reuse depends on it).
    #[test]
    fn a_finished_part_is_the_derivative_bit_for_bit() {
        use crate::rk4::Rk4;
        use crate::synthetic::{SyntheticVehicle, mid_first_stage_burn};
        let v = SyntheticVehicle::four_stage();
        let (p, m, a) = (v.propulsion(), v.mass(), v.aero());
        let (phase, x) = mid_first_stage_burn(&p, &m, &a);
        let (_, part) = evaluate_with_part(&phase, 30.0, &x);
        let part = part.expect("6-DOF has a part");
        let moved = Phase {
            nozzle_direction_body: thrust_direction_body(-0.03, 0.04),
            ..phase
        };
        let (mut from_part, mut direct) = (StateVector::zeros(), StateVector::zeros());
        part.derivative(&moved.nozzle_direction_body, &x, &mut from_part);
        derivative(&moved, 30.0, &x, &mut direct);
        assert!(
            from_part
                .iter()
                .zip(direct.iter())
                .all(|(a, b)| a.to_bits() == b.to_bits())
        );
        let mut f = |t: f64, y: &StateVector, dy: &mut StateVector| derivative(&moved, t, y, dy);
        let (mut x1, mut x2) = (x, x);
        Rk4::new().step(&mut f, 30.0, 0.02, &mut x1);
        Rk4::new().step_from(&mut f, 30.0, 0.02, &mut x2, &from_part);
        assert!(x1.iter().zip(x2.iter()).all(|(a, b)| a.to_bits() == b.to_bits()));
        assert!(phase.same_but_the_nozzle(&moved));
        assert!(!phase.same_but_the_nozzle(&Phase {
            motor_burning: false,
            ..phase
        }));
    }

    #[test]
    fn symmetric_solve_matches_nalgebra() {
        let j = Matrix3::new(10.0, 1.0, -2.0, 1.0, 20.0, 0.5, -2.0, 0.5, 30.0);
        let b = Vector3::new(1.0, -2.0, 3.0);
        let x = solve_symmetric3(&j, &b);
        let reference = j.lu().solve(&b).unwrap_or_else(Vector3::zeros);
        for (a, b) in x.iter().zip(reference.iter()) {
            assert_relative_eq!(*a, *b, max_relative = 1e-13);
        }
    }

    #[test]
    fn ellipsoid_height_tracks_the_geodetic_height() {
        use lvmdo_environment::earth::{Geodetic, ecef_to_geodetic, geodetic_to_ecef};
        // Against the closed-form geodetic inversion of the environment
        // crate (Heikkinen): < 1 m to 100 km, < 10 m to 1000 km.
        for lat_deg in [0.0f64, 20.0, 34.58, 45.0, 60.0, 89.0, -45.0] {
            for h in [0.0, 1e3, 10e3, 50e3, 100e3, 300e3, 1000e3] {
                let r = geodetic_to_ecef(&Geodetic {
                    latitude_rad: lat_deg.to_radians(),
                    longitude_rad: 0.7,
                    altitude_m: h,
                });
                let exact = ecef_to_geodetic(&r).altitude_m;
                let tol = if h <= 100e3 { 1.0 } else { 10.0 };
                let err = (ellipsoid_height_m(&r) - exact).abs();
                assert!(err < tol, "lat {lat_deg} h {h}: error {err} m");
            }
        }
    }

    #[test]
    fn gimbal_signs_give_the_documented_moments() {
        // Gimbal aft of the CG by l along −x: positive pitch deflection
        // pushes the tail down (+z), a nose-up (+y) moment l T sin(dp).
        let l = 3.0;
        let f = 1000.0 * thrust_direction_body(0.1, 0.0);
        let m = Vector3::new(-l, 0.0, 0.0).cross(&f);
        assert_relative_eq!(m.y, l * 1000.0 * 0.1f64.sin(), max_relative = 1e-14);
        let f = 1000.0 * thrust_direction_body(0.0, 0.1);
        let m = Vector3::new(-l, 0.0, 0.0).cross(&f);
        assert_relative_eq!(m.z, l * 1000.0 * 0.1f64.sin(), max_relative = 1e-14);
    }

    /// A wind changes the air-relative velocity by itself (ECI), blowing
    /// horizontally toward the east for a wind from the west; a density
    /// scale scales the dynamic pressure at the same speed exactly.
    #[test]
    fn the_wind_and_the_density_scale_act_on_the_air() {
        use crate::synthetic::{SyntheticVehicle, mid_first_stage_burn};
        let v = SyntheticVehicle::four_stage();
        let (p, m, a) = (v.propulsion(), v.mass(), v.aero());
        let (phase, x) = mid_first_stage_burn(&p, &m, &a);
        let t = 30.0;
        let calm = evaluate(&phase, t, &x);
        let weather = Weather {
            wind: Some(WindProfile::new(&[0.0, 50e3], &[20.0, 20.0], &[270.0, 270.0]).unwrap()),
            density_scale: 1.1,
        };
        let windy = evaluate(
            &Phase {
                weather: &weather,
                ..phase
            },
            t,
            &x,
        );
        let w = calm.v_air_eci_m_s - windy.v_air_eci_m_s;
        assert_relative_eq!(w.norm(), 20.0, max_relative = 1e-12);
        let r_ecef = lvmdo_environment::earth::eci_to_ecef(&position(&x), t);
        let (s, c) = (OMEGA_RAD_S * t).sin_cos();
        let east_ecef = Vector3::new(-r_ecef.y, r_ecef.x, 0.0).normalize();
        let east_eci = Vector3::new(
            c * east_ecef.x - s * east_ecef.y,
            s * east_ecef.x + c * east_ecef.y,
            0.0,
        );
        assert_relative_eq!(w.dot(&east_eci), 20.0, max_relative = 1e-12);
        // Horizontal: normal to the vertical (the geocentric radius here,
        // within the 0.19° that separates it from the geodetic normal).
        let r_eci = position(&x);
        assert!(
            w.dot(&r_eci.normalize()).abs() < 20.0 * 4e-3,
            "wind not horizontal: {w:?}"
        );
        // Same speed (no wind): q scales with the density exactly.
        let dense = Weather {
            wind: None,
            density_scale: 1.1,
        };
        let q = evaluate(
            &Phase {
                weather: &dense,
                ..phase
            },
            t,
            &x,
        )
        .dynamic_pressure_pa;
        assert_relative_eq!(q, 1.1 * calm.dynamic_pressure_pa, max_relative = 1e-14);
    }

    /// A motor's misalignment is a deflection added to the gimbal's: the
    /// same derivative as the gimbal deflected by it. A CG offset d from
    /// the thrust axis adds the moment (0, −dy, −dz) × F of the thrust F.
    #[test]
    fn a_misalignment_is_a_gimbal_deflection_and_a_cg_offset_a_moment() {
        use crate::synthetic::{SyntheticVehicle, mid_first_stage_burn};
        let v = SyntheticVehicle::four_stage();
        let (p, m, a) = (v.propulsion(), v.mass(), v.aero());
        let (phase, x) = mid_first_stage_burn(&p, &m, &a);
        let t = 30.0;
        let mut motor = phase.motor.unwrap().clone();
        motor.alignment.misalignment_rad = [0.01, -0.02];
        let misaligned = Phase {
            motor: Some(&motor),
            nozzle_direction_body: nozzle_direction(Some(&motor), 0.0, 0.0),
            ..phase
        };
        let deflected = Phase {
            nozzle_direction_body: thrust_direction_body(0.01, -0.02),
            ..phase
        };
        let (mut d1, mut d2) = (StateVector::zeros(), StateVector::zeros());
        derivative(&misaligned, t, &x, &mut d1);
        derivative(&deflected, t, &x, &mut d2);
        assert!(d1.iter().zip(d2.iter()).all(|(a, b)| a.to_bits() == b.to_bits()));

        let mut offset = phase.motor.unwrap().clone();
        offset.alignment.cg_offset_m = [0.03, -0.05];
        let e0 = evaluate(&phase, t, &x);
        let e1 = evaluate(
            &Phase {
                motor: Some(&offset),
                ..phase
            },
            t,
            &x,
        );
        let f_b = e0.thrust_n * phase.nozzle_direction_body;
        let expected = Vector3::new(0.0, -0.03, 0.05).cross(&f_b);
        let dm = e1.moment_body_n_m - e0.moment_body_n_m;
        for k in 0..3 {
            assert_relative_eq!(dm[k], expected[k], epsilon = 1e-9 * e0.thrust_n);
        }
    }
}
