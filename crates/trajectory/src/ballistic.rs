//! Ballistic flight of a body the vehicle left behind (a spent stage, the
//! fairing) to the ground: a point mass under gravity and drag in the same
//! air as the launch (the rotating atmosphere, its wind and density
//! scale), integrated by Dormand–Prince 5(4) ([`crate::dopri5`]) with the
//! ground impact located on the dense output.
//!
//! **Drag of a tumbling body.** A spent stage tumbles. For a convex body
//! tumbling through all orientations with equal likelihood, two averages
//! have closed forms: the mean projected area is a quarter of the surface
//! area, `S/4` (Cauchy's surface-area formula), and in Newtonian
//! hypersonic flow (`Cp = 2 cos²θ` on the windward elements, Anderson,
//! *Hypersonic and High-Temperature Gas Dynamics*, §3.2) the mean drag is
//! `q ∫ 2 cos³θ dA` averaged over the sphere of directions, `q S/4`: a
//! drag coefficient of exactly 1 on the mean projected area, whatever the
//! body's shape. [`tumbling_drag_area_m2`] uses it for a closed cylinder
//! (`S = 2πr² + 2πrL`). It is the continuum hypersonic value; in
//! free-molecular flow the coefficient is nearer 2 and in subsonic flow
//! about 0.5–1.2 (Hoerner, *Fluid-Dynamic Drag*, 1965, ch. 3), so the
//! impact point carries that uncertainty (a dispersion of the drag area).
//!
//! The separation impulse and the body's lift are not modelled.

use lvmdo_environment::atmosphere::us1976_flight;
use lvmdo_environment::earth::{OMEGA_RAD_S, ecef_to_geodetic, eci_to_ecef};
use nalgebra::{SVector, Vector3};

use crate::dopri5::{DormandPrince, Tolerances, locate_on_dense};
use crate::dynamics::{Gravity, Weather, ellipsoid_height_m, wind_eci};
use crate::error::{TrajectoryError, finite, positive};

/// A point mass with a drag area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallisticBody {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Drag coefficient times its reference area, m².
    pub drag_area_m2: f64,
}

/// The drag area (`CD · A`, m²) of a closed cylinder of `length_m` and
/// `diameter_m` tumbling at random in Newtonian flow: `CD = 1` on the mean
/// projected area `S/4` (module docs).
pub fn tumbling_drag_area_m2(length_m: f64, diameter_m: f64) -> f64 {
    let r = 0.5 * diameter_m;
    let surface = 2.0 * std::f64::consts::PI * r * (r + length_m);
    surface / 4.0
}

/// Settings of a ballistic propagation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BallisticSettings {
    /// Tolerances of the Dormand–Prince steps.
    pub tolerances: Tolerances,
    /// Longest step, s.
    pub max_step_s: f64,
    /// Longest flight, s after the start; a body still flying then is
    /// reported as [`BallisticEnd::Timeout`].
    pub max_duration_s: f64,
    /// Ground: the geodetic altitude of the impact, m.
    pub ground_altitude_m: f64,
    /// A body whose osculating perigee is above this altitude (m, above
    /// the equatorial radius) while above the sensible atmosphere is in
    /// orbit and is not propagated further.
    pub orbit_perigee_m: f64,
    /// Gravity field.
    pub gravity: Gravity,
}

impl Default for BallisticSettings {
    /// rtol 1e-8, atol 1e-3 (m and m/s: an impact point to well under a
    /// metre, against the kilometres its drag coefficient leaves open),
    /// steps of at most 10 s, 3 h of flight, ground at 0 m, in orbit above
    /// a 150 km perigee, J2 gravity.
    fn default() -> Self {
        BallisticSettings {
            tolerances: Tolerances {
                rtol: 1e-8,
                atol: 1e-3,
            },
            max_step_s: 10.0,
            max_duration_s: 3.0 * 3600.0,
            ground_altitude_m: 0.0,
            orbit_perigee_m: 150e3,
            gravity: Gravity::default(),
        }
    }
}

/// How a ballistic flight ended.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "end", rename_all = "kebab-case")]
pub enum BallisticEnd {
    /// On the ground.
    Impact {
        /// Time, s (the clock of the start state: since lift-off).
        t_s: f64,
        /// Geodetic latitude, rad.
        latitude_rad: f64,
        /// Longitude, rad, in (−π, π].
        longitude_rad: f64,
        /// Earth-relative speed at impact, m/s.
        speed_m_s: f64,
    },
    /// In orbit: its perigee lies above the settings' limit.
    Orbit {
        /// Time the orbit was recognised, s.
        t_s: f64,
        /// Osculating perigee altitude above the equatorial radius, m.
        perigee_altitude_m: f64,
    },
    /// Still flying at the time limit.
    Timeout {
        /// Time, s.
        t_s: f64,
        /// Geodetic altitude, m.
        altitude_m: f64,
    },
}

type Ballistic = SVector<f64, 6>;

/// The point mass's derivative: gravity and drag along the air-relative
/// velocity. Neither depends on the time in ECI (gravity and the height are
/// symmetric about the spin axis, the air co-rotates, the wind is a profile
/// in height), so the time is not an argument.
fn derivative(body: &BallisticBody, weather: &Weather, gravity: &Gravity, x: &Ballistic, dx: &mut Ballistic) {
    let r = Vector3::new(x[0], x[1], x[2]);
    let v = Vector3::new(x[3], x[4], x[5]);
    let h = ellipsoid_height_m(&r);
    let rho = us1976_flight(h).density_kg_m3 * weather.density_scale;
    let mut a = gravity.acceleration(&r);
    if rho > 0.0 {
        let mut v_air = Vector3::new(v.x + OMEGA_RAD_S * r.y, v.y - OMEGA_RAD_S * r.x, v.z);
        if let Some(w) = &weather.wind {
            v_air -= wind_eci(w, &r, h);
        }
        a -= v_air * (0.5 * rho * v_air.norm() * body.drag_area_m2 / body.mass_kg);
    }
    dx[0] = v.x;
    dx[1] = v.y;
    dx[2] = v.z;
    dx[3] = a.x;
    dx[4] = a.y;
    dx[5] = a.z;
}

/// Osculating perigee altitude above the equatorial radius, m (infinite
/// for an escape orbit).
fn perigee_altitude_m(r: &Vector3<f64>, v: &Vector3<f64>, mu: f64) -> f64 {
    let energy = 0.5 * v.norm_squared() - mu / r.norm();
    if energy >= 0.0 {
        return f64::INFINITY;
    }
    let a = -mu / (2.0 * energy);
    let h = r.cross(v).norm_squared();
    let e = (1.0 - h / (mu * a)).max(0.0).sqrt();
    a * (1.0 - e) - lvmdo_environment::earth::EQUATORIAL_RADIUS_M
}

/// Fly `body` from the ECI state `(r_eci_m, v_eci_m_s)` at `t_s` (s since
/// the epoch where ECI and ECEF coincide) to the ground, to orbit or to
/// the time limit.
pub fn fly_ballistic(
    body: &BallisticBody,
    t_s: f64,
    r_eci_m: [f64; 3],
    v_eci_m_s: [f64; 3],
    weather: &Weather,
    settings: &BallisticSettings,
) -> Result<BallisticEnd, TrajectoryError> {
    positive("body.mass_kg", body.mass_kg)?;
    crate::error::non_negative("body.drag_area_m2", body.drag_area_m2)?;
    finite("t_s", t_s)?;
    for (i, c) in r_eci_m.iter().chain(&v_eci_m_s).enumerate() {
        finite(if i < 3 { "r_eci_m" } else { "v_eci_m_s" }, *c)?;
    }
    weather.validate()?;
    positive("settings.max_step_s", settings.max_step_s)?;
    positive("settings.max_duration_s", settings.max_duration_s)?;
    let mu = settings.gravity.mu_m3_s2();
    let mut x = Ballistic::from_iterator(r_eci_m.iter().chain(&v_eci_m_s).copied());
    let ground = settings.ground_altitude_m;
    let height = |x: &Ballistic| ellipsoid_height_m(&Vector3::new(x[0], x[1], x[2]));
    if height(&x) <= ground {
        return Err(TrajectoryError::bad(
            "start altitude_m",
            height(&x),
            "is at or below the ground",
        ));
    }
    let mut f =
        |_: f64, x: &Ballistic, dx: &mut Ballistic| derivative(body, weather, &settings.gravity, x, dx);
    let mut dp = DormandPrince::<6>::new();
    let mut end = None;
    let t_end = t_s + settings.max_duration_s;
    let reached = dp.integrate(
        &mut f,
        (t_s, t_end),
        &mut x,
        settings.max_step_s,
        &settings.tolerances,
        |t0, t1, x1, dp| {
            let h = height(x1);
            if h <= ground {
                let (ti, xi) = locate_on_dense(dp, t0, t1, 1e-9, |_, x| height(x) - ground);
                end = Some(impact(ti, &xi));
                return false;
            }
            if h > settings.orbit_perigee_m {
                let (r, v) = (
                    Vector3::new(x1[0], x1[1], x1[2]),
                    Vector3::new(x1[3], x1[4], x1[5]),
                );
                let perigee = perigee_altitude_m(&r, &v, mu);
                if perigee > settings.orbit_perigee_m {
                    end = Some(BallisticEnd::Orbit {
                        t_s: t1,
                        perigee_altitude_m: perigee,
                    });
                    return false;
                }
            }
            x1.iter().all(|c| c.is_finite())
        },
    );
    if let Some(end) = end {
        return Ok(end);
    }
    if !x.iter().all(|c| c.is_finite()) {
        return Err(TrajectoryError::Inconsistent {
            what: format!("ballistic flight: non-finite state at t = {reached} s"),
        });
    }
    Ok(BallisticEnd::Timeout {
        t_s: reached,
        altitude_m: height(&x),
    })
}

/// The impact record at the located state.
fn impact(t: f64, x: &Ballistic) -> BallisticEnd {
    let r = Vector3::new(x[0], x[1], x[2]);
    let v = Vector3::new(x[3], x[4], x[5]);
    let r_ecef = eci_to_ecef(&r, t);
    let g = ecef_to_geodetic(&r_ecef);
    let v_rel = Vector3::new(v.x + OMEGA_RAD_S * r.y, v.y - OMEGA_RAD_S * r.x, v.z);
    BallisticEnd::Impact {
        t_s: t,
        latitude_rad: g.latitude_rad,
        longitude_rad: g.longitude_rad,
        speed_m_s: v_rel.norm(),
    }
}
