//! The general flight API: any rigid body with given mass properties, an
//! aerodynamic model and optionally a motor, flown free (no guidance) from
//! any initial state, 6-DOF or 3-DOF.

use lvmdo_bus::aero::AeroTable;
use lvmdo_bus::flight::{EventKind, FlightResult, Termination};
use lvmdo_bus::mass::ConfigurationMass;
use lvmdo_bus::propulsion::StageMotor;
use nalgebra::Vector3;

use crate::body::{Aero, Motor, RigidMass};
use crate::dopri5::locate_on_dense;
use crate::dynamics::{
    Evaluation, Fidelity, Gravity, Phase, StateVector, derivative, ellipsoid_height_m, position, velocity,
};
use crate::error::{TrajectoryError, non_negative, positive};
use crate::history;
use crate::integrator::{Method, Stepper, rk4_substeps};
use crate::rk4::Rk4;
use crate::state::VehicleState;
use lvmdo_environment::earth::{OMEGA_RAD_S, rotation_ecef_to_eci};

/// A rigid body to fly.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidBody {
    /// Name (for the records).
    pub name: String,
    /// Mass properties (with all propellant).
    pub mass: RigidMass,
    /// Aerodynamics; `None` flies in vacuum.
    pub aero: Option<Aero>,
    /// A motor along body x; `None` for a ballistic body.
    pub motor: Option<Motor>,
}

/// Settings of a free flight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FreeFlightSettings {
    /// Duration, s.
    pub duration_s: f64,
    /// Fixed RK4 step, s, or with [`Method::DormandPrince`] the largest
    /// step (steps also end on ignition and burnout).
    pub dt_s: f64,
    /// History decimation, s (0: every step).
    pub history_every_s: f64,
    /// Gravity field.
    pub gravity: Gravity,
    /// 6-DOF or 3-DOF (attitude held at its initial inertial orientation).
    pub fidelity: Fidelity,
    /// The flight ends when the geodetic altitude falls below this, m.
    pub ground_altitude_m: f64,
    /// The integrator (default RK4, one step of `dt_s` per step).
    pub method: Method,
    /// Length of a launch rail along the body's initial x axis, m (0: no
    /// rail). Until the body has travelled it the rail carries every force
    /// across it and every moment: the body slides along the rail, which
    /// turns with the Earth, and does not rotate relative to the Earth; at
    /// rest it does not slide back. Leaving the rail is an event
    /// ([`EventKind::RailClear`]) located on the step.
    pub rail_length_m: f64,
}

impl Default for FreeFlightSettings {
    /// 60 s at 0.01 s, history every 0.1 s, J2 gravity, 6-DOF, ground at 0 m.
    fn default() -> Self {
        FreeFlightSettings {
            duration_s: 60.0,
            dt_s: 0.01,
            history_every_s: 0.1,
            gravity: Gravity::default(),
            fidelity: Fidelity::SixDof,
            ground_altitude_m: 0.0,
            method: Method::default(),
            rail_length_m: 0.0,
        }
    }
}

impl FreeFlightSettings {
    /// Check every field (a clear error naming the bad one).
    pub fn validate(&self) -> Result<(), TrajectoryError> {
        positive("duration_s", self.duration_s)?;
        positive("dt_s", self.dt_s)?;
        self.method.validate()?;
        non_negative("history_every_s", self.history_every_s)?;
        non_negative("rail_length_m", self.rail_length_m)?;
        if !self.ground_altitude_m.is_finite() {
            return Err(TrajectoryError::bad(
                "ground_altitude_m",
                self.ground_altitude_m,
                "must be finite",
            ));
        }
        Ok(())
    }

    /// Room for the history's samples (float-to-integer casts saturate;
    /// the sum must not overflow either: a tiny `history_every_s` asks for
    /// more samples than a usize holds).
    fn history_capacity(&self) -> usize {
        let n = if self.history_every_s > 0.0 {
            ((self.duration_s / self.history_every_s).ceil() as usize).saturating_add(2)
        } else {
            ((self.duration_s / self.dt_s).ceil() as usize).saturating_add(2)
        };
        n.min(1_000_000)
    }
}

/// A free flight's records and its final state.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeFlightOutcome {
    /// Termination, events and history.
    pub result: FlightResult,
    /// The state when the flight ended.
    pub final_state: VehicleState,
}

/// A rigid body prepared for flight (its bus records built once).
#[derive(Debug, Clone, PartialEq)]
pub struct FreeFlight {
    mass: ConfigurationMass,
    aero: Option<AeroTable>,
    motor: Option<StageMotor>,
    ignition_time_s: f64,
    /// The thrust curve's inner points, s after ignition (steps end there).
    knots_s: Vec<f64>,
}

impl FreeFlight {
    /// Validate the body and build its records.
    pub fn new(body: &RigidBody) -> Result<Self, TrajectoryError> {
        body.mass.validate()?;
        if let Some(a) = &body.aero {
            a.validate()?;
        }
        if let Some(m) = &body.motor {
            m.validate(body.mass.mass_kg)?;
        }
        Ok(FreeFlight {
            mass: body.mass.configuration(&body.name, body.motor.as_ref()),
            aero: body.aero.as_ref().map(|a| a.table(&body.name)),
            motor: body
                .motor
                .as_ref()
                .map(|m| m.stage_motor(&body.name, body.mass.length_m, body.mass.diameter_m)),
            ignition_time_s: body.motor.as_ref().map_or(0.0, Motor::ignition_time_s),
            knots_s: body
                .motor
                .as_ref()
                .map_or_else(Vec::new, |m| m.knots_s().to_vec()),
        })
    }

    /// The motor's ignition, its thrust curve's inner points and its
    /// burnout inside `(t0, t_end)`, in time order: step boundaries that
    /// must be hit exactly, with the event each records (none at a curve's
    /// point).
    fn motor_breaks(&self, ignition_s: f64, t0: f64, t_end: f64) -> Vec<(f64, Option<EventKind>)> {
        let mut breaks = Vec::new();
        if let Some(m) = &self.motor {
            let tb = ignition_s + m.curve.burn_time_s();
            let knots = self.knots_s.iter().map(|k| (ignition_s + k, None));
            let all = std::iter::once((ignition_s, Some(EventKind::Ignition)))
                .chain(knots)
                .chain(std::iter::once((tb, Some(EventKind::Burnout))));
            breaks.extend(all.filter(|&(t, _)| t > t0 && t < t_end));
        }
        breaks
    }

    /// Fly from `initial` for `settings.duration_s`, in calm air.
    pub fn fly(
        &self,
        initial: &VehicleState,
        settings: &FreeFlightSettings,
    ) -> Result<FreeFlightOutcome, TrajectoryError> {
        self.fly_in(initial, settings, &crate::dynamics::CALM)
    }

    /// [`Self::fly`] through the air `weather` (a wind, a density scale);
    /// with [`crate::Weather::CALM`] the same flight, bit for bit.
    pub fn fly_in(
        &self,
        initial: &VehicleState,
        settings: &FreeFlightSettings,
        weather: &crate::Weather,
    ) -> Result<FreeFlightOutcome, TrajectoryError> {
        settings.validate()?;
        weather.validate()?;
        initial
            .check_finite()
            .map_err(|what| TrajectoryError::Inconsistent {
                what: format!("initial state: non-finite {what}"),
            })?;
        let mut phase = Phase {
            mass: &self.mass,
            aero: self.aero.as_ref(),
            motor: self.motor.as_ref(),
            ignition_time_s: initial.t_s + self.ignition_time_s,
            motor_burning: false,
            nozzle_direction_body: Vector3::x(),
            thrust_direction_eci: initial.c_body_to_eci() * Vector3::x(),
            gravity: settings.gravity,
            fidelity: settings.fidelity,
            weather,
        };
        let t0 = initial.t_s;
        let t_end = t0 + settings.duration_s;
        let breaks = self.motor_breaks(phase.ignition_time_s, t0, t_end);
        let mut hist = Vec::with_capacity(settings.history_capacity());
        let mut events = Vec::new();

        let mut rail = match settings.rail_length_m {
            l if l > 0.0 => Some(Rail::new(initial, l)?),
            _ => None,
        };
        let mut stepper = Stepper::<{ crate::dynamics::STATE_LEN }>::new(settings.method);
        let mut burning_prev = false;
        let mut x = initial.to_vector();
        let mut t = t0;
        let eval = |phase: &mut Phase<'_>, t: f64, x: &StateVector| -> (VehicleState, Evaluation) {
            (VehicleState::from_vector(t, x), phase.evaluate_at(t, x))
        };
        let (s0, e0) = eval(&mut phase, t, &x);
        hist.push(history::sample(&s0, &e0));
        if self.motor.is_some() && phase.ignition_time_s <= t0 {
            events.push(history::event(EventKind::Ignition, Some(0), &s0, &e0));
        }
        let mut next_sample = t0 + settings.history_every_s;
        let mut next_break = 0usize;
        // Radial speed r · v (ECI) at the last step's end: its turn from
        // rising to falling within a step is the apogee.
        let radial = |st: &VehicleState| st.r_eci_m.dot(&st.v_eci_m_s);
        let mut radial_prev = radial(&s0);
        let termination;
        loop {
            let mut dt = settings.dt_s.min(t_end - t);
            let mut hit = None;
            if let Some(&(tb, kind)) = breaks.get(next_break)
                && tb <= t + dt * (1.0 + 1e-12)
            {
                dt = tb - t;
                hit = Some(kind);
            }
            phase.motor_burning = phase.motor_burning_at(t + 0.5 * dt);
            let step_phase = phase;
            let step_rail = rail;
            let mut f = |tt: f64, xx: &StateVector, dx: &mut StateVector| {
                derivative(&step_phase, tt, xx, dx);
                if let Some(r) = &step_rail {
                    r.constrain(tt, xx, dx);
                }
            };
            let (t_prev, x_prev) = (t, x);
            match &mut stepper {
                Stepper::Rk4(rk, n) => rk4_substeps(rk, &mut f, t, dt, *n, &mut x),
                Stepper::DormandPrince(dp, tol) => {
                    if burning_prev != phase.motor_burning {
                        // Ignition or burnout: the right-hand side jumped.
                        dp.invalidate();
                    }
                    let taken = dp.step(&mut f, t, &mut x, dt, tol);
                    if taken < dt {
                        hit = None;
                        dt = taken;
                    }
                }
            }
            burning_prev = phase.motor_burning;
            t = match hit {
                Some(_) => breaks[next_break].0,
                None if t_end - (t + dt) <= 1e-9 * settings.dt_s => t_end,
                None => t + dt,
            };
            normalise_quaternion(&mut x);
            // The full evaluation only where a record needs it (events,
            // samples, the end); the ground check needs only the altitude,
            // which is the evaluation's own.
            if let Err(what) = VehicleState::check_finite_vector(&x) {
                termination = Termination::NonFinite {
                    t_s: t,
                    what: what.to_string(),
                };
                break;
            }
            // Off the rail within this step: the step's end is past the
            // crossing, which is located below and the flight resumed from
            // it (a break at the step's end is met again later).
            let rail_cleared = rail.is_some_and(|r| r.travel_m(t, &x) >= r.length_m);
            if let Some(kind) = hit
                && !rail_cleared
            {
                if let Some(kind) = kind {
                    let (s, e) = eval(&mut phase, t, &x);
                    events.push(history::event(kind, Some(0), &s, &e));
                }
                next_break += 1;
            }
            // Locate an event inside the step just taken: bisect the RK4 step
            // length from the step's start on `margin` (positive before the
            // event) until |margin| <= tol or the bracket is within 1e-9 s.
            let mut locate = |margin: &dyn Fn(&VehicleState, &Evaluation) -> f64, tol: f64| match &mut stepper
            {
                Stepper::Rk4(rk, n) => {
                    let start = (t_prev, x_prev, t - t_prev, *n);
                    let (s, e) = eval(&mut phase, t, &x);
                    let end = (s, e, x);
                    locate_in_step(rk, &mut f, &mut phase, start, end, margin, tol)
                }
                Stepper::DormandPrince(dp, _) => {
                    let mut p = phase;
                    let (te, mut xe) = locate_on_dense(dp, t_prev, t, 1e-9, |tm, xm| {
                        let (sm, em) = eval(&mut p, tm, xm);
                        margin(&sm, &em)
                    });
                    normalise_quaternion(&mut xe);
                    let (se, ee) = eval(&mut phase, te, &xe);
                    (se, ee, xe)
                }
            };
            if let (true, Some(r)) = (rail_cleared, rail) {
                let (sc, ec, xc) = locate(&|st, _| r.length_m - r.travel_m(st.t_s, &st.to_vector()), 1e-6);
                events.push(history::event(EventKind::RailClear, None, &sc, &ec));
                x = xc;
                t = sc.t_s;
                rail = None;
                radial_prev = radial(&sc);
                continue;
            }
            let radial_now = position(&x).dot(&velocity(&x));
            if radial_prev > 0.0 && radial_now <= 0.0 {
                let (sa, ea, _) = locate(&|st, _| radial(st), 0.0);
                events.push(history::event(EventKind::Apogee, None, &sa, &ea));
            }
            radial_prev = radial_now;
            if ellipsoid_height_m(&position(&x)) < settings.ground_altitude_m {
                // End on the impact, within 1 mm of the ground.
                let (s, e, xt) = locate(&|_, et| et.altitude_m - settings.ground_altitude_m, 1e-3);
                x = xt;
                t = s.t_s;
                hist.push(history::sample(&s, &e));
                termination = Termination::GroundImpact { t_s: t };
                break;
            }
            if t >= t_end {
                let (s, e) = eval(&mut phase, t, &x);
                hist.push(history::sample(&s, &e));
                termination = Termination::EndOfScenario;
                break;
            }
            if t >= next_sample - 1e-9 {
                let (s, e) = eval(&mut phase, t, &x);
                hist.push(history::sample(&s, &e));
                next_sample += settings.history_every_s;
            }
        }
        Ok(FreeFlightOutcome {
            result: FlightResult {
                termination,
                insertion: None,
                events,
                history: hist,
                losses: Vec::new(),
                loads: Default::default(),
                derivative_evaluations: stepper.evaluations(),
                jettisoned: Vec::new(),
            },
            final_state: VehicleState::from_vector(t, &x),
        })
    }
}

/// A launch rail: a line fixed on the rotating Earth, from the body's
/// starting point along its initial x axis.
#[derive(Debug, Clone, Copy)]
struct Rail {
    /// The starting point, ECEF, m.
    origin_ecef: Vector3<f64>,
    /// The rail's direction, ECEF (unit).
    direction_ecef: Vector3<f64>,
    /// Its length, m.
    length_m: f64,
}

impl Rail {
    /// The rail of a body starting in `initial`, which must be at rest
    /// relative to the Earth (a rail launch starts on the launcher).
    fn new(initial: &VehicleState, length_m: f64) -> Result<Self, TrajectoryError> {
        let v_rel = initial.v_ecef_m_s().norm();
        let omega_e = Vector3::new(0.0, 0.0, OMEGA_RAD_S);
        let omega_rel = initial.omega_body_rad_s - initial.q_body_to_eci.inverse() * omega_e;
        if v_rel > 1e-9 || omega_rel.norm() > 1e-12 {
            return Err(TrajectoryError::Inconsistent {
                what: format!(
                    "a rail launch starts at rest on the launcher: the initial velocity relative to the Earth is {v_rel} m/s and the rates {} rad/s",
                    omega_rel.norm()
                ),
            });
        }
        let to_ecef = rotation_ecef_to_eci(initial.t_s).transpose();
        Ok(Rail {
            origin_ecef: initial.r_ecef_m(),
            direction_ecef: to_ecef * (initial.q_body_to_eci * Vector3::x()),
            length_m,
        })
    }

    /// Distance travelled along the rail at `t_s` in state `x`, m.
    fn travel_m(&self, t_s: f64, x: &StateVector) -> f64 {
        let r_ecef = rotation_ecef_to_eci(t_s).transpose() * position(x);
        self.direction_ecef.dot(&(r_ecef - self.origin_ecef))
    }

    /// Constrain the free derivative `dx` of `x` at `t_s` to the rail: the
    /// acceleration along the rail is the free one's component less the
    /// centrifugal term (the Coriolis term is across the rail), never
    /// backwards at rest on the launcher; across the rail the motion is the
    /// rail's own turning with the Earth; the body rates keep the Earth's.
    fn constrain(&self, t_s: f64, x: &StateVector, dx: &mut StateVector) {
        use crate::dynamics::state_index::{RATES, VELOCITY};
        let (r, v) = (position(x), velocity(x));
        let w = Vector3::new(0.0, 0.0, OMEGA_RAD_S);
        let u = rotation_ecef_to_eci(t_s) * self.direction_ecef;
        let a_free = Vector3::new(dx[VELOCITY], dx[VELOCITY + 1], dx[VELOCITY + 2]);
        let speed = u.dot(&(v - w.cross(&r)));
        let mut along = u.dot(&a_free) - u.dot(&w.cross(&w.cross(&r)));
        if along < 0.0 && speed <= 0.0 && self.travel_m(t_s, x) <= 0.0 {
            along = 0.0;
        }
        let a = w.cross(&v) + along * u + speed * w.cross(&u);
        dx.fixed_rows_mut::<3>(VELOCITY).copy_from(&a);
        dx.fixed_rows_mut::<3>(RATES).fill(0.0);
    }
}

/// Bisect the RK4 step `(t_prev, x_prev, h)` (in its substeps) from its start on `margin`
/// (positive before the event) until |margin| <= `tol` or the bracket is
/// within 1e-9 s; the state, evaluation and state vector at the last point
/// tried (`end`, the step's own end, if none).
fn locate_in_step<F>(
    rk: &mut Rk4<{ crate::dynamics::STATE_LEN }>,
    f: &mut F,
    phase: &mut Phase<'_>,
    (t_prev, x_prev, h, substeps): (f64, StateVector, f64, u32),
    end: (VehicleState, Evaluation, StateVector),
    margin: &dyn Fn(&VehicleState, &Evaluation) -> f64,
    tol: f64,
) -> (VehicleState, Evaluation, StateVector)
where
    F: FnMut(f64, &StateVector, &mut StateVector),
{
    let (mut lo, mut hi) = (0.0, h);
    let mut at = end;
    for _ in 0..200 {
        let tau = 0.5 * (lo + hi);
        let mut xt = x_prev;
        rk4_substeps(rk, f, t_prev, tau, substeps, &mut xt);
        normalise_quaternion(&mut xt);
        let (st, et) = (
            VehicleState::from_vector(t_prev + tau, &xt),
            phase.evaluate_at(t_prev + tau, &xt),
        );
        let m = margin(&st, &et);
        if m > 0.0 {
            lo = tau;
        } else {
            hi = tau;
        }
        at = (st, et, xt);
        if m.abs() <= tol || hi - lo <= 1e-9 {
            break;
        }
    }
    at
}

/// Renormalise the quaternion part of the state after a step.
#[inline]
pub(crate) fn normalise_quaternion(x: &mut StateVector) {
    let n = (x[6] * x[6] + x[7] * x[7] + x[8] * x[8] + x[9] * x[9]).sqrt();
    if n > 0.0 {
        for k in 6..10 {
            x[k] /= n;
        }
    }
}
