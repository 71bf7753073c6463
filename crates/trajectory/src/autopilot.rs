//! The 6-DOF attitude autopilot: PD on the pitch and yaw attitude errors,
//! commanding the TVC gimbal within deflection and rate limits.
//!
//! With the thrust T acting a lever `l` aft of the current CG, a nozzle
//! deflection δ gives the moment `l T sin δ` (see
//! [`crate::dynamics::thrust_direction_body`]). The loop is designed as a
//! second-order system of natural frequency ωn and damping ζ about each
//! transverse axis:
//! `M_cmd = J (ωn² e − 2 ζ ωn (ω − ω_cmd)) − M_aero`, where `e` is the
//! small-angle rotation from the body x axis to the commanded direction,
//! `ω` the body rate (relative to inertial space), `ω_cmd` the rate at
//! which the command itself turns (feed-forward, so that a steadily turning
//! gravity-turn command is tracked without the lag 2ζ·rate/ωn of a plain
//! PD) and `M_aero` the aerodynamic moment
//! about the CG, cancelled so that the aerodynamically unstable vehicle
//! (centre of pressure ahead of the CG) responds like the design model.
//! Hence `Kp = J ωn²`, `Kd = 2 ζ ωn J`, scheduled by the current inertia;
//! dividing by the current `l T` schedules the gimbal gain for every stage,
//! so one (ωn, ζ) serves the whole flight. Roll is not controlled (a single
//! gimballed nozzle has no roll authority; the axisymmetric body has no roll
//! moment except its damping).
//!
//! The autopilot is sampled at the flight computer's period (the phase's
//! `dt`; the integrator may take several steps in between, see
//! [`crate::integrator`]) and its command held until the next sample; the
//! gimbal moves at most `max_rate · dt` per sample and is clamped to
//! `±max_deflection` per axis.

use nalgebra::Vector3;

use crate::dynamics::Evaluation;
use crate::guidance::AutopilotGains;

/// The gimbal's state (its deflections persist between steps).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Gimbal {
    /// Pitch deflection, rad.
    pub pitch_rad: f64,
    /// Yaw deflection, rad.
    pub yaw_rad: f64,
}

/// Small-angle attitude error (rad, body axes y and z) that rotates the
/// body x axis onto the commanded direction `d_body` (unit, body axes; its
/// components cannot overflow a square, so no `hypot`).
#[inline]
pub fn attitude_error(d_body: &Vector3<f64>) -> (f64, f64) {
    let s = (d_body.y * d_body.y + d_body.z * d_body.z).sqrt();
    if s <= 0.0 {
        return (0.0, 0.0);
    }
    let angle = s.atan2(d_body.x);
    (-d_body.z / s * angle, d_body.y / s * angle)
}

impl Gimbal {
    /// The open-loop nozzle: deflected by `deflection_rad` so that the
    /// thrust's moment about the CG lies along the body axis `axis` (unit,
    /// body y and z components; see
    /// [`crate::guidance::GuidanceLaw::open_loop_pitch_axis_body`]). With
    /// [`crate::dynamics::thrust_direction_body`]'s convention the moment is
    /// `l T (sin p cos y, sin y)` about (y, z), so the transverse thrust is
    /// `T sin(deflection)` exactly, whatever the axis.
    pub fn open_loop(axis: (f64, f64), deflection_rad: f64) -> Self {
        let s = deflection_rad.sin();
        let yaw = (axis.1 * s).clamp(-1.0, 1.0).asin();
        let pitch = (axis.0 * s / yaw.cos()).clamp(-1.0, 1.0).asin();
        Gimbal {
            pitch_rad: pitch,
            yaw_rad: yaw,
        }
    }

    /// Update the deflections for a step of `dt_s` from the commanded
    /// direction `d_body` (unit, body axes), the body rate `omega_body`
    /// (rad/s, body axes, relative to inertial) and the dynamics at the step
    /// start `e` (thrust, lever arm, inertia, aerodynamic moment);
    /// `omega_cmd_body` is the turn rate of the command (rad/s, body axes).
    pub fn update(
        &mut self,
        gains: &AutopilotGains,
        d_body: &Vector3<f64>,
        omega_body: &Vector3<f64>,
        omega_cmd_body: &Vector3<f64>,
        e: &Evaluation,
        dt_s: f64,
    ) {
        let authority = e.thrust_n * e.gimbal_lever_m;
        let (cmd_pitch, cmd_yaw) = if authority > 0.0 {
            let (ey, ez) = attitude_error(d_body);
            let wn = gains.natural_frequency_rad_s;
            let kd = 2.0 * gains.damping_ratio * wn;
            let jyy = e.inertia_kg_m2[(1, 1)];
            let jzz = e.inertia_kg_m2[(2, 2)];
            let my = jyy * (wn * wn * ey - kd * (omega_body.y - omega_cmd_body.y)) - e.aero_moment_body_n_m.y;
            let mz = jzz * (wn * wn * ez - kd * (omega_body.z - omega_cmd_body.z)) - e.aero_moment_body_n_m.z;
            // The deflection whose moment is the command, within the
            // gimbal's limit (asin is monotonic: limiting the angle is
            // limiting the moment to l T sin(max), without a sine per
            // sample).
            let max = gains.max_deflection_rad;
            (
                (my / authority).clamp(-1.0, 1.0).asin().clamp(-max, max),
                (mz / authority).clamp(-1.0, 1.0).asin().clamp(-max, max),
            )
        } else {
            (0.0, 0.0)
        };
        let step = gains.max_rate_rad_s * dt_s;
        let max = gains.max_deflection_rad;
        self.pitch_rad = (self.pitch_rad + (cmd_pitch - self.pitch_rad).clamp(-step, step)).clamp(-max, max);
        self.yaw_rad = (self.yaw_rad + (cmd_yaw - self.yaw_rad).clamp(-step, step)).clamp(-max, max);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn the_open_loop_nozzle_deflects_by_its_angle_about_its_axis() {
        use crate::dynamics::thrust_direction_body;
        let delta = 3f64.to_radians();
        for phi in [0.0f64, 0.7, 2.0, -2.5] {
            let axis = (phi.cos(), phi.sin());
            let g = Gimbal::open_loop(axis, delta);
            let n = thrust_direction_body(g.pitch_rad, g.yaw_rad);
            assert_relative_eq!(n.norm(), 1.0, epsilon = 1e-12);
            // Transverse thrust sin δ; the moment (−l, 0, 0) × n of a lever
            // l = 1 is (0, n_z, −n_y), along the axis.
            assert_relative_eq!(n.y.hypot(n.z), delta.sin(), epsilon = 1e-12);
            assert_relative_eq!(n.z, axis.0 * delta.sin(), epsilon = 1e-12);
            assert_relative_eq!(-n.y, axis.1 * delta.sin(), epsilon = 1e-12);
        }
    }

    #[test]
    fn error_signs() {
        // Command slightly "above" the nose (−z body): positive pitch error.
        let d = Vector3::new(1.0, 0.0, -0.01).normalize();
        let (ey, ez) = attitude_error(&d);
        assert_relative_eq!(ey, 0.01f64.atan(), epsilon = 1e-12);
        assert_relative_eq!(ez, 0.0, epsilon = 1e-15);
        // Command to the right (+y body): positive yaw error.
        let d = Vector3::new(1.0, 0.02, 0.0).normalize();
        let (_, ez) = attitude_error(&d);
        assert_relative_eq!(ez, 0.02f64.atan(), epsilon = 1e-12);
    }
}
