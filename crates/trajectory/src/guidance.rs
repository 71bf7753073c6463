//! Launch-vehicle guidance: the commanded thrust (body x) direction.
//!
//! The ascent follows the article's scheme (§2.5, Eq. 13 design variables):
//!
//! 1. **Vertical rise** for `vertical_rise_s`: thrust along the launch
//!    site's geodetic up (rotating with the Earth).
//! 2. **Pitch-over kick**: over `kick_duration_s` the command tilts
//!    linearly from the vertical by `tvc_first_rad` toward the launch
//!    azimuth (the azimuth that reaches the target inclination, corrected
//!    for the Earth's rotation, on the ascending or descending pass).
//! 3. **Gravity turn**: the kick attitude is held until the Earth-relative
//!    velocity has tilted as far as the kick (so the command does not snap
//!    back to the vertical), then the thrust follows the Earth-relative
//!    velocity (zero angle of attack) through the atmosphere.
//! 4. **Upper stages** (all stages before the last after stage 1):
//!    [`UpperStageSteering`]: keep following the Earth-relative velocity
//!    (default), or the inertial velocity, or the first wave's constant
//!    elevation per stage, or (the pitch program of the `catalog` vehicle)
//!    a **linear-tangent law** above the atmosphere: the gravity turn goes
//!    on while the dynamic pressure is high; once it falls below the
//!    switch value, the thrust elevation θ above the local horizontal (in
//!    the target plane) starts from the flight-path angle of the
//!    Earth-relative velocity, so that the angle of attack does not jump,
//!    and `tan θ` runs linearly in time to `tan θ_f` at the burnout of the
//!    last upper stage. The linear-tangent law is the optimal-control
//!    steering of a vacuum ascent over a flat Earth in uniform gravity
//!    (Bryson & Ho, *Applied Optimal Control*, 1975, §2.7; the steering of
//!    Saturn's IGM and of most solid upper stages).
//!    **Energy management**: a solid vehicle cannot throttle a surplus
//!    away; the last upper stage may yaw out of the target plane by
//!    `energy_management_yaw_rad` until the out-of-plane velocity it has
//!    made equals ψ's share of the ideal velocity it has still to deliver
//!    (about half the burn), then back by the yaw that cancels the
//!    out-of-plane velocity over the rest of the burn (ψ itself for a
//!    point mass; more, within 2ψ, for the 6-DOF body whose autopilot
//!    swings through 2ψ) until the velocity is back in the target plane,
//!    the plane steering holding it there after (feed-forward, the plane
//!    steering off while it yaws), spending velocity on purpose; the
//!    losses book it apart from the steering loss. The orbit's
//!    inclination comes out within 0.002° of the target on the reference
//!    flight (halves split at half the ideal velocity, with a fixed yaw,
//!    missed it by 0.06°: the target plane through the position turns as
//!    the position leaves the first plane, and the autopilot lags).
//! 5. **Coast and last stage**: the thrust (and, in the coast, the
//!    attitude held for ignition) is elevated `tvc_last_rad` above the local
//!    horizontal, in the target orbit plane: the plane through the current
//!    position with the target inclination, on the side of the current
//!    motion.
//!
//! **What TVC_first and TVC_last mean here.** In this closed-loop guidance
//! they are commanded attitudes, not nozzle angles: TVC_first is the tilt
//! from the vertical at the end of the pitch-over kick (the gimbal that
//! makes it is the autopilot's business, within its limits), TVC_last the
//! last stage's thrust elevation above the local horizontal. The article
//! reads them as thrust-deflection angles acting open loop; that reading
//! is [`Control::ArticleOpenLoop`], selected by [`Guidance::control`].
//!
//! The command is evaluated at each sample of the flight computer (every
//! phase's `dt`) and held until the next ([`crate::integrator`]: the
//! integrator may take several steps between samples); the switches of the
//! laws above (the dynamic-pressure switch, the energy-management yaw's two
//! latches) are located between samples as condition events, so that they
//! do not wait for the next sample.

use lvmdo_environment::earth::ned_basis;
use lvmdo_environment::launch::{descending_pass, launch_azimuth_rotating};
use nalgebra::{UnitQuaternion, Vector3};

use crate::error::{TrajectoryError, non_negative};

/// Steering of the stages between the first and the last.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub enum UpperStageSteering {
    /// Thrust along the Earth-relative velocity (gravity turn continued).
    #[default]
    EarthRelativeVelocity,
    /// Thrust along the inertial velocity.
    InertialVelocity,
    /// Gravity turn (Earth-relative velocity) while the dynamic pressure is
    /// at or above `switch_dynamic_pressure_pa`; below it, the thrust is
    /// held `elevation_rad[j]` above the local horizontal in the target
    /// orbit plane, `j` = stage index − 1 (stages past the array use its
    /// last entry). A gravity turn from a kick of a few degrees leaves a
    /// vehicle of lift-off thrust-to-weight above 2 far too steep for orbit
    /// (the tilt from the vertical grows only as t^(1/(n−1)) for n = T/W);
    /// this pitch program in near-vacuum flattens the ascent.
    Elevation {
        /// Dynamic pressure below which the elevation program applies, Pa.
        switch_dynamic_pressure_pa: f64,
        /// Thrust elevation above the local horizontal per upper stage, rad.
        elevation_rad: [f64; 2],
    },
    /// Gravity turn while the dynamic pressure is at or above
    /// `switch_dynamic_pressure_pa`, then the linear-tangent law from the
    /// Earth-relative flight-path angle at the switch to
    /// `final_elevation_rad` at the burnout of the last upper stage (see
    /// the module docs).
    LinearTangent {
        /// Dynamic pressure below which the tangent law applies, Pa.
        switch_dynamic_pressure_pa: f64,
        /// Thrust elevation at the burnout of the last upper stage, rad.
        final_elevation_rad: f64,
        /// Thrust elevation where the law starts, rad; `None`: the
        /// Earth-relative flight-path angle there (no angle-of-attack jump).
        /// Given, the law turns the velocity where it is slow and turning
        /// is cheapest, at the cost of an angle-of-attack step at the
        /// switch (harmless at the switch's low dynamic pressure).
        initial_elevation_rad: Option<f64>,
    },
}

/// What the guidance law remembers from step to step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GuidanceMemory {
    /// The ascent law's latch: set once the Earth-relative velocity has
    /// tilted as far as the kick.
    pub gravity_turn: bool,
    /// Start of the linear-tangent law: time, s, and `tan θ` there.
    pub tangent_start: Option<(f64, f64)>,
    /// The energy-management yaw's first latch: set once it turns back
    /// toward the target plane.
    pub energy_management_returning: bool,
    /// Its second latch: set once the velocity is back in the target plane.
    pub energy_management_done: bool,
}

/// Gain of the out-of-plane (yaw) steering of the elevation laws: the
/// thrust leans out of the target plane by atan(gain · v_n / v_h).
pub const PLANE_STEERING_GAIN: f64 = 3.0;

/// Largest out-of-plane lean of the elevation laws, rad (15°).
pub const PLANE_STEERING_MAX_RAD: f64 = 0.2617993877991494;

/// Gains and limits of the 6-DOF attitude autopilot (see
/// [`crate::autopilot`]).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AutopilotGains {
    /// Closed-loop natural frequency of the pitch and yaw loops, rad/s
    /// (default 3).
    pub natural_frequency_rad_s: f64,
    /// Closed-loop damping ratio (default 0.8).
    pub damping_ratio: f64,
    /// Gimbal deflection limit per axis, rad (default 5°).
    pub max_deflection_rad: f64,
    /// Gimbal rate limit per axis, rad/s (default 20°/s).
    pub max_rate_rad_s: f64,
}

impl Default for AutopilotGains {
    fn default() -> Self {
        AutopilotGains {
            natural_frequency_rad_s: 3.0,
            damping_ratio: 0.8,
            max_deflection_rad: 5f64.to_radians(),
            max_rate_rad_s: 20f64.to_radians(),
        }
    }
}

/// How the TVC angles act on the flight.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Control {
    /// Closed loop, as on the real vehicle (the default): the guidance
    /// commands attitudes (TVC_first the tilt at the end of the kick,
    /// TVC_last the last stage's thrust elevation) and the 6-DOF autopilot
    /// moves the gimbal to track them.
    #[default]
    ClosedLoop,
    /// The article's reading (§2.5, Eq. 13): TVC_first and TVC_last are
    /// nozzle deflections acting open loop, with no attitude feedback. The
    /// article does not say when they act; here (a stated choice) the
    /// nozzle is deflected by TVC_first toward the launch azimuth for the
    /// kick (`vertical_rise_s` to `vertical_rise_s + kick_duration_s`) and
    /// by TVC_last nose-up through the last stage's burn, and is centred
    /// everywhere else; the 6-DOF attitude is left to the moment balance
    /// (thrust, aerodynamics, the J-dot term), also in the coasts. The
    /// 3-DOF point mass has no attitude: its thrust is deflected by the
    /// same angle from the Earth-relative velocity (the body along the
    /// velocity, the zero-angle-of-attack reading of a point mass), in the
    /// launch plane for the kick and toward the local vertical for the last
    /// stage.
    ArticleOpenLoop,
}

impl Control {
    /// The names of the modes, as the CLI and the flight files spell them.
    pub const NAMES: [&'static str; 2] = ["closed-loop", "article-open-loop"];

    /// The mode's name (one of [`Control::NAMES`]).
    pub fn name(self) -> &'static str {
        match self {
            Control::ClosedLoop => Self::NAMES[0],
            Control::ArticleOpenLoop => Self::NAMES[1],
        }
    }

    /// The mode of a name; `None` for an unknown one.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "closed-loop" => Some(Control::ClosedLoop),
            "article-open-loop" => Some(Control::ArticleOpenLoop),
            _ => None,
        }
    }
}

/// Guidance parameters of a launch.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Guidance {
    /// Pitch-over kick size: tilt from the vertical at the end of the kick,
    /// rad (design variable TVC_first, 0–6°).
    pub tvc_first_rad: f64,
    /// Last-stage thrust elevation above the local horizontal, rad (design
    /// variable TVC_last, 1–3°).
    pub tvc_last_rad: f64,
    /// Duration of the vertical rise from lift-off, s (default 8).
    pub vertical_rise_s: f64,
    /// Duration of the pitch-over kick, s (default 10).
    pub kick_duration_s: f64,
    /// Steering of the intermediate stages (default Earth-relative velocity).
    pub upper_stage_steering: UpperStageSteering,
    /// Energy-management yaw of the last upper stage, rad (0: none; see
    /// the module docs).
    #[serde(default)]
    pub energy_management_yaw_rad: f64,
    /// Fly the descending (southbound) pass of the target plane (default
    /// true: Vandenberg launches to sun-synchronous orbits fly south).
    pub descending_pass: bool,
    /// 6-DOF autopilot.
    pub autopilot: AutopilotGains,
    /// How TVC_first and TVC_last act (default closed loop).
    #[serde(default)]
    pub control: Control,
}

impl Default for Guidance {
    /// TVC_first 3°, TVC_last 2° (mid-range of the article's bounds).
    fn default() -> Self {
        Guidance {
            tvc_first_rad: 3f64.to_radians(),
            tvc_last_rad: 2f64.to_radians(),
            vertical_rise_s: 8.0,
            kick_duration_s: 10.0,
            upper_stage_steering: UpperStageSteering::default(),
            energy_management_yaw_rad: 0.0,
            descending_pass: true,
            autopilot: AutopilotGains::default(),
            control: Control::ClosedLoop,
        }
    }
}

impl Guidance {
    /// Check every field.
    pub fn validate(&self) -> Result<(), TrajectoryError> {
        let deg = |v: f64| v.to_degrees();
        if !(self.tvc_first_rad.is_finite() && self.tvc_first_rad.abs() < std::f64::consts::FRAC_PI_2) {
            return Err(TrajectoryError::bad(
                "guidance.tvc_first_deg",
                deg(self.tvc_first_rad),
                "must be finite and below 90 deg",
            ));
        }
        if !(self.tvc_last_rad.is_finite() && self.tvc_last_rad.abs() < std::f64::consts::FRAC_PI_2) {
            return Err(TrajectoryError::bad(
                "guidance.tvc_last_deg",
                deg(self.tvc_last_rad),
                "must be finite and below 90 deg",
            ));
        }
        non_negative("guidance.vertical_rise_s", self.vertical_rise_s)?;
        if let UpperStageSteering::Elevation {
            switch_dynamic_pressure_pa,
            elevation_rad,
        } = self.upper_stage_steering
        {
            non_negative(
                "guidance.upper_stage.switch_dynamic_pressure_pa",
                switch_dynamic_pressure_pa,
            )?;
            for e in elevation_rad {
                if !(e.is_finite() && e.abs() < std::f64::consts::FRAC_PI_2) {
                    return Err(TrajectoryError::bad(
                        "guidance.upper_stage.elevation_deg",
                        deg(e),
                        "must be finite and below 90 deg",
                    ));
                }
            }
        }
        if let UpperStageSteering::LinearTangent {
            switch_dynamic_pressure_pa,
            final_elevation_rad,
            initial_elevation_rad,
        } = self.upper_stage_steering
        {
            if let Some(e) = initial_elevation_rad
                && !(e.is_finite() && e.abs() < 1.5)
            {
                return Err(TrajectoryError::bad(
                    "guidance.upper_stage.initial_elevation_deg",
                    deg(e),
                    "must be finite and within ±85 deg",
                ));
            }
            non_negative(
                "guidance.upper_stage.switch_dynamic_pressure_pa",
                switch_dynamic_pressure_pa,
            )?;
            if !(final_elevation_rad.is_finite() && final_elevation_rad.abs() < 1.5) {
                return Err(TrajectoryError::bad(
                    "guidance.upper_stage.final_elevation_deg",
                    deg(final_elevation_rad),
                    "must be finite and within ±85 deg",
                ));
            }
        }
        if !(self.energy_management_yaw_rad.is_finite()
            && (0.0..std::f64::consts::FRAC_PI_2).contains(&self.energy_management_yaw_rad))
        {
            return Err(TrajectoryError::bad(
                "guidance.energy_management_yaw_deg",
                deg(self.energy_management_yaw_rad),
                "must lie in [0, 90) deg",
            ));
        }
        crate::error::positive("guidance.kick_duration_s", self.kick_duration_s)?;
        let a = &self.autopilot;
        crate::error::positive(
            "guidance.autopilot.natural_frequency_rad_s",
            a.natural_frequency_rad_s,
        )?;
        crate::error::positive("guidance.autopilot.damping_ratio", a.damping_ratio)?;
        crate::error::positive("guidance.autopilot.max_deflection_rad", a.max_deflection_rad)?;
        if a.max_deflection_rad >= std::f64::consts::FRAC_PI_2 {
            return Err(TrajectoryError::bad(
                "guidance.autopilot.max_deflection_rad",
                a.max_deflection_rad,
                "must be below 90 degrees (a nozzle turned further thrusts backwards)",
            ));
        }
        crate::error::positive("guidance.autopilot.max_rate_rad_s", a.max_rate_rad_s)?;
        Ok(())
    }
}

/// Which guidance law applies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GuidanceMode {
    /// First stage: vertical rise, kick, gravity turn.
    Ascent,
    /// Stages between the first and the last.
    UpperStage {
        /// Index of the burning stage (1 for the second stage).
        stage: usize,
        /// Current dynamic pressure, Pa.
        dynamic_pressure_pa: f64,
        /// Planned burnout time of the last upper stage, s since lift-off
        /// (the end of the linear-tangent law).
        steering_end_s: f64,
        /// While the stage that carries the energy-management yaw (the
        /// last before the last) burns: the ideal velocity it has still to
        /// deliver, m/s (c ln(m / m_f) with its vacuum exhaust velocity);
        /// `None` otherwise.
        energy_management_remaining_m_s: Option<f64>,
    },
    /// Coast before, and burn of, the last stage.
    LastStage,
}

/// The guidance law prepared for one launch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GuidanceLaw {
    guidance: Guidance,
    /// Launch-site geodetic up, ECEF.
    up_ecef: Vector3<f64>,
    /// Unit horizontal at the launch azimuth, ECEF.
    azimuth_ecef: Vector3<f64>,
    /// Earth-relative launch azimuth, rad from north.
    azimuth_rad: f64,
    cos_inclination: f64,
}

impl GuidanceLaw {
    /// Prepare the law for a site (geodetic latitude, longitude, rad), the
    /// target inclination (rad) and circular orbital speed (m/s).
    pub fn new(
        guidance: &Guidance,
        latitude_rad: f64,
        longitude_rad: f64,
        inclination_rad: f64,
        orbital_speed_m_s: f64,
    ) -> Result<Self, TrajectoryError> {
        guidance.validate()?;
        let ascending =
            launch_azimuth_rotating(latitude_rad, inclination_rad, orbital_speed_m_s).map_err(|_| {
                TrajectoryError::UnreachableInclination {
                    latitude_deg: latitude_rad.to_degrees(),
                    inclination_deg: inclination_rad.to_degrees(),
                }
            })?;
        let azimuth = if guidance.descending_pass {
            descending_pass(ascending)
        } else {
            ascending
        };
        // Up is the ellipsoid normal at the site (minus the NED down row).
        let ned = ned_basis(latitude_rad, longitude_rad);
        let north = Vector3::new(ned[(0, 0)], ned[(0, 1)], ned[(0, 2)]);
        let east = Vector3::new(ned[(1, 0)], ned[(1, 1)], ned[(1, 2)]);
        let down = Vector3::new(ned[(2, 0)], ned[(2, 1)], ned[(2, 2)]);
        Ok(GuidanceLaw {
            guidance: *guidance,
            up_ecef: -down,
            azimuth_ecef: north * azimuth.cos() + east * azimuth.sin(),
            azimuth_rad: azimuth,
            cos_inclination: inclination_rad.cos(),
        })
    }

    /// The Earth-relative launch azimuth, rad from north toward east.
    pub fn launch_azimuth_rad(&self) -> f64 {
        self.azimuth_rad
    }

    /// The guidance parameters.
    pub fn guidance(&self) -> &Guidance {
        &self.guidance
    }

    /// Launch-site up and azimuth directions at time `t_s`, ECI.
    #[inline]
    fn site_frame_eci(&self, t_s: f64) -> (Vector3<f64>, Vector3<f64>) {
        let (s, c) = (lvmdo_environment::earth::OMEGA_RAD_S * t_s).sin_cos();
        let rot = |v: &Vector3<f64>| Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z);
        (rot(&self.up_ecef), rot(&self.azimuth_ecef))
    }

    /// The first-stage kick attitude at `t_s`: tilt from the vertical
    /// toward the azimuth (0 before the kick, `tvc_first` after it).
    #[inline]
    fn kick_direction(&self, t_s: f64) -> Vector3<f64> {
        let g = &self.guidance;
        let frac = ((t_s - g.vertical_rise_s) / g.kick_duration_s).clamp(0.0, 1.0);
        let tilt = g.tvc_first_rad * frac;
        let (up, az) = self.site_frame_eci(t_s);
        up * tilt.cos() + az * tilt.sin()
    }

    /// Commanded unit thrust direction, ECI, and the command the law would
    /// give without the energy-management yaw (equal when there is none).
    ///
    /// `memory` carries the ascent law's latch and the start of the
    /// linear-tangent law from step to step.
    #[inline]
    pub fn direction(
        &self,
        mode: GuidanceMode,
        t_s: f64,
        r_eci_m: &Vector3<f64>,
        v_eci_m_s: &Vector3<f64>,
        v_air_eci_m_s: &Vector3<f64>,
        memory: &mut GuidanceMemory,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let g = &self.guidance;
        let same = |d: Vector3<f64>| (d, d);
        match mode {
            GuidanceMode::Ascent => {
                if memory.gravity_turn {
                    return same(unit_or(v_air_eci_m_s, &self.kick_direction(t_s)));
                }
                let kick = self.kick_direction(t_s);
                if t_s < g.vertical_rise_s + g.kick_duration_s {
                    return same(kick);
                }
                let (up, _) = self.site_frame_eci(t_s);
                let speed = v_air_eci_m_s.norm();
                let tilt_v = if speed > 0.0 {
                    (v_air_eci_m_s.dot(&up) / speed).clamp(-1.0, 1.0).acos()
                } else {
                    0.0
                };
                if tilt_v >= g.tvc_first_rad.abs() {
                    memory.gravity_turn = true;
                    same(unit_or(v_air_eci_m_s, &kick))
                } else {
                    same(kick)
                }
            }
            GuidanceMode::UpperStage {
                stage,
                dynamic_pressure_pa,
                steering_end_s,
                energy_management_remaining_m_s,
            } => {
                let v = match g.upper_stage_steering {
                    UpperStageSteering::EarthRelativeVelocity => v_air_eci_m_s,
                    UpperStageSteering::InertialVelocity => v_eci_m_s,
                    UpperStageSteering::Elevation {
                        switch_dynamic_pressure_pa,
                        elevation_rad,
                    } => {
                        if dynamic_pressure_pa >= switch_dynamic_pressure_pa {
                            v_air_eci_m_s
                        } else {
                            let j = stage.saturating_sub(1).min(elevation_rad.len() - 1);
                            return same(self.elevated(r_eci_m, v_eci_m_s, elevation_rad[j], 0.0, true));
                        }
                    }
                    UpperStageSteering::LinearTangent {
                        switch_dynamic_pressure_pa,
                        final_elevation_rad,
                        initial_elevation_rad,
                    } => {
                        if memory.tangent_start.is_none() {
                            if dynamic_pressure_pa >= switch_dynamic_pressure_pa {
                                return same(unit_or(v_air_eci_m_s, &r_eci_m.normalize()));
                            }
                            let up = r_eci_m.normalize();
                            let speed = v_air_eci_m_s.norm();
                            let sin_gamma = if speed > 0.0 {
                                (v_air_eci_m_s.dot(&up) / speed).clamp(-1.0, 1.0)
                            } else {
                                1.0
                            };
                            let start = initial_elevation_rad.unwrap_or_else(|| sin_gamma.asin()).min(1.5);
                            memory.tangent_start = Some((t_s, start.tan()));
                        }
                        let (t0, tan0) = memory.tangent_start.unwrap_or((t_s, 0.0));
                        let span = steering_end_s - t0;
                        let frac = if span > 0.0 {
                            ((t_s - t0) / span).clamp(0.0, 1.0)
                        } else {
                            1.0
                        };
                        let elevation = (tan0 + (final_elevation_rad.tan() - tan0) * frac).atan();
                        let psi = g.energy_management_yaw_rad;
                        if psi > 0.0
                            && !memory.energy_management_done
                            && let Some(remaining) = energy_management_remaining_m_s
                        {
                            // Feed-forward only (the plane steering would
                            // fight the yaw); the law and why it is not a
                            // fixed split are in the module docs, item 4.
                            let v_n = self.out_of_plane_speed(r_eci_m, v_eci_m_s);
                            if !memory.energy_management_returning && v_n < psi.sin() * remaining {
                                return (
                                    self.elevated(r_eci_m, v_eci_m_s, elevation, psi, false),
                                    self.elevated(r_eci_m, v_eci_m_s, elevation, 0.0, false),
                                );
                            }
                            memory.energy_management_returning = true;
                            if v_n > 0.0 {
                                // The yaw that takes v_n out over the rest of
                                // the burn: ψ itself without attitude lag; in
                                // 6-DOF it makes up what the autopilot's
                                // swing through 2ψ did not take back (held
                                // within 2ψ, at most 90°).
                                let limit = (2.0 * psi).min(std::f64::consts::FRAC_PI_2).sin();
                                let back = (v_n / remaining.max(1e-9)).min(limit).asin();
                                return (
                                    self.elevated(r_eci_m, v_eci_m_s, elevation, -back, false),
                                    self.elevated(r_eci_m, v_eci_m_s, elevation, 0.0, false),
                                );
                            }
                            memory.energy_management_done = true;
                        }
                        return same(self.elevated(r_eci_m, v_eci_m_s, elevation, 0.0, true));
                    }
                };
                same(unit_or(v, &r_eci_m.normalize()))
            }
            GuidanceMode::LastStage => same(self.elevated(r_eci_m, v_eci_m_s, g.tvc_last_rad, 0.0, true)),
        }
    }

    /// The open-loop nozzle deflection at `t_s` in `mode`, rad, for
    /// [`Control::ArticleOpenLoop`]: TVC_first through the kick (positive:
    /// turning the nose toward the launch azimuth), −TVC_last (nose up)
    /// in the last stage, zero elsewhere. The kick's ends are scheduled
    /// step boundaries of the launch, so the deflection never jumps within
    /// a step.
    #[inline]
    pub fn open_loop_deflection_rad(&self, mode: GuidanceMode, t_s: f64) -> f64 {
        let g = &self.guidance;
        match mode {
            GuidanceMode::Ascent
                if (g.vertical_rise_s..g.vertical_rise_s + g.kick_duration_s).contains(&t_s) =>
            {
                g.tvc_first_rad
            }
            GuidanceMode::Ascent | GuidanceMode::UpperStage { .. } => 0.0,
            GuidanceMode::LastStage => -g.tvc_last_rad,
        }
    }

    /// The 3-DOF open-loop thrust direction, ECI: the Earth-relative
    /// velocity `v_air_eci_m_s` (the site's up in the vertical rise and
    /// below 1 m/s) turned by
    /// `deflection_rad` (positive: pitching over), in the launch plane (the
    /// velocity and the site's azimuth) in the ascent and toward the local
    /// vertical at `r_eci_m` elsewhere.
    #[inline]
    pub fn open_loop_direction(
        &self,
        mode: GuidanceMode,
        deflection_rad: f64,
        t_s: f64,
        r_eci_m: &Vector3<f64>,
        v_air_eci_m_s: &Vector3<f64>,
    ) -> Vector3<f64> {
        let (site_up, azimuth) = self.site_frame_eci(t_s);
        // A point mass has no attitude of its own: in the vertical rise,
        // and while the Earth-relative speed is below 1 m/s (on the pad it
        // is a rounding residue of no direction), the body stands on the
        // site's up.
        let rising = mode == GuidanceMode::Ascent && t_s < self.guidance.vertical_rise_s;
        let speed = v_air_eci_m_s.norm();
        let v_hat = if rising || speed < 1.0 {
            site_up
        } else {
            v_air_eci_m_s / speed
        };
        if deflection_rad == 0.0 {
            return v_hat;
        }
        // The pitch-over side, perpendicular to the velocity.
        let over = match mode {
            GuidanceMode::Ascent => azimuth - v_hat * azimuth.dot(&v_hat),
            _ => {
                let up = r_eci_m.normalize();
                v_hat * up.dot(&v_hat) - up
            }
        };
        let n = over.norm();
        if n < 1e-12 {
            return v_hat;
        }
        v_hat * deflection_rad.cos() + over * (deflection_rad.sin() / n)
    }

    /// The body axis (unit, body y and z components) about which the
    /// open-loop nozzle's positive deflection turns the nose toward the
    /// launch azimuth, for the attitude `q_body_to_eci` at `t_s`. Taken
    /// once at lift-off: the deflection plane is fixed in the body (the
    /// vehicle rolled on the pad so that its pitch plane is the launch
    /// plane; nothing controls roll).
    pub fn open_loop_pitch_axis_body(&self, q_body_to_eci: &UnitQuaternion<f64>, t_s: f64) -> (f64, f64) {
        let (_, azimuth) = self.site_frame_eci(t_s);
        let a = q_body_to_eci.inverse_transform_vector(&azimuth);
        let s = a.y.hypot(a.z);
        if s > 0.0 { (-a.z / s, a.y / s) } else { (1.0, 0.0) }
    }

    /// The unit direction `elevation_rad` above the local horizontal at
    /// `r_eci_m`, in the target orbit plane, toward the current motion, with
    /// a yaw-steering term that turns any out-of-plane inertial velocity
    /// into the plane: the thrust leans out of the plane by
    /// `yaw = −atan(PLANE_STEERING_GAIN · v_n / v_h)`, clamped to
    /// ±[`PLANE_STEERING_MAX_RAD`], where `v_n` is the velocity along the
    /// plane normal and `v_h` the in-plane horizontal speed. Without it the
    /// velocity left out of the plane by the Earth's rotation and the
    /// Earth-relative gravity turn is never removed and the orbit misses the
    /// target inclination by degrees.
    ///
    /// `extra_yaw_rad` is added to the plane-steering yaw (the
    /// energy-management yaw; 0 otherwise); `plane_feedback = false` drops
    /// the plane steering (the yaw is then `extra_yaw_rad` alone).
    #[inline]
    fn elevated(
        &self,
        r_eci_m: &Vector3<f64>,
        v_eci_m_s: &Vector3<f64>,
        elevation_rad: f64,
        extra_yaw_rad: f64,
        plane_feedback: bool,
    ) -> Vector3<f64> {
        let up = r_eci_m.normalize();
        let h = r_eci_m.cross(v_eci_m_s);
        let n = self.target_plane_normal(&up, &h);
        let horizontal = n.cross(&up);
        let v_n = v_eci_m_s.dot(&n);
        let v_h = v_eci_m_s.dot(&horizontal).abs().max(1.0);
        let feedback = if plane_feedback {
            (-(PLANE_STEERING_GAIN * v_n / v_h).atan()).clamp(-PLANE_STEERING_MAX_RAD, PLANE_STEERING_MAX_RAD)
        } else {
            0.0
        };
        let yaw = feedback + extra_yaw_rad;
        let in_plane = horizontal * elevation_rad.cos() + up * elevation_rad.sin();
        in_plane * yaw.cos() + n * yaw.sin()
    }

    /// The energy-management yaw's next switch as a margin, positive
    /// before it and at or below zero after (NaN: no switch ahead): while
    /// yawing out, `sin ψ · remaining − v_n` (it turns back when the
    /// out-of-plane speed `v_n` reaches ψ's share of the ideal velocity
    /// still to deliver, `remaining_m_s`); while turning back, `v_n` (done
    /// when back in the plane). The same conditions as the law's latches in
    /// [`Self::direction`], so that the launch can end a step on the switch
    /// instead of taking it at the next sample.
    pub fn energy_management_margin(
        &self,
        memory: &GuidanceMemory,
        r_eci_m: &Vector3<f64>,
        v_eci_m_s: &Vector3<f64>,
        remaining_m_s: f64,
    ) -> f64 {
        let psi = self.guidance.energy_management_yaw_rad;
        if psi <= 0.0 || memory.energy_management_done {
            return f64::NAN;
        }
        let v_n = self.out_of_plane_speed(r_eci_m, v_eci_m_s);
        if memory.energy_management_returning {
            v_n
        } else {
            psi.sin() * remaining_m_s - v_n
        }
    }

    /// The inertial velocity's component along the normal of the target
    /// plane through the position (m/s; positive on the side the
    /// energy-management yaw first leans to).
    #[inline]
    fn out_of_plane_speed(&self, r_eci_m: &Vector3<f64>, v_eci_m_s: &Vector3<f64>) -> f64 {
        let up = r_eci_m.normalize();
        v_eci_m_s.dot(&self.target_plane_normal(&up, &r_eci_m.cross(v_eci_m_s)))
    }

    /// Unit normal of the target orbit plane through the position `up`
    /// (unit, ECI) with the target inclination, on the side of the current
    /// angular momentum `h`. Falls back to `h` itself where no plane of that
    /// inclination passes (|latitude| above the inclination's reach).
    fn target_plane_normal(&self, up: &Vector3<f64>, h: &Vector3<f64>) -> Vector3<f64> {
        let h_unit = unit_or(h, &Vector3::z());
        // Basis of the plane normal to `up`: e1 toward the north pole.
        let z = Vector3::z();
        let e1_raw = z - up * up.dot(&z);
        let s = e1_raw.norm();
        if s < 1e-9 {
            return h_unit;
        }
        let e1 = e1_raw / s;
        let e2 = up.cross(&e1);
        // n = cos φ e1 + sin φ e2 with n·z = cos φ · s = cos i.
        let cphi = self.cos_inclination / s;
        if cphi.abs() > 1.0 {
            return h_unit;
        }
        let sphi = (1.0 - cphi * cphi).sqrt();
        let n_a = e1 * cphi + e2 * sphi;
        let n_b = e1 * cphi - e2 * sphi;
        if n_a.dot(&h_unit) >= n_b.dot(&h_unit) {
            n_a
        } else {
            n_b
        }
    }
}

/// `v / |v|`, or `fallback` for a zero vector.
#[inline]
fn unit_or(v: &Vector3<f64>, fallback: &Vector3<f64>) -> Vector3<f64> {
    let n = v.norm();
    if n > 0.0 { v / n } else { *fallback }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn a_gimbal_limit_of_90_degrees_or_more_is_refused() {
        let mut g = Guidance::default();
        assert!(g.validate().is_ok());
        g.autopilot.max_deflection_rad = std::f64::consts::FRAC_PI_2;
        let e = g.validate().unwrap_err().to_string();
        assert!(
            e.contains("guidance.autopilot.max_deflection_rad") && e.contains("below 90"),
            "{e}"
        );
    }

    #[test]
    fn open_loop_deflections_and_their_3dof_directions() {
        let g = Guidance {
            control: Control::ArticleOpenLoop,
            tvc_first_rad: 4f64.to_radians(),
            tvc_last_rad: 2f64.to_radians(),
            ..Guidance::default()
        };
        let law = GuidanceLaw::new(&g, 34.58f64.to_radians(), -2.1, 98.3f64.to_radians(), 7482.2).unwrap();
        let (rise, kick) = (g.vertical_rise_s, g.kick_duration_s);
        // The programme: TVC_first through the kick only, −TVC_last in the
        // last stage, nothing in between.
        let ascent = GuidanceMode::Ascent;
        assert_eq!(
            law.open_loop_deflection_rad(ascent, rise - 1e-6).to_bits(),
            0f64.to_bits()
        );
        assert_eq!(
            law.open_loop_deflection_rad(ascent, rise).to_bits(),
            g.tvc_first_rad.to_bits()
        );
        assert_eq!(
            law.open_loop_deflection_rad(ascent, rise + kick).to_bits(),
            0f64.to_bits()
        );
        assert_eq!(
            law.open_loop_deflection_rad(GuidanceMode::LastStage, 500.0)
                .to_bits(),
            (-g.tvc_last_rad).to_bits()
        );
        let upper = GuidanceMode::UpperStage {
            stage: 1,
            dynamic_pressure_pa: 0.0,
            steering_end_s: 300.0,
            energy_management_remaining_m_s: None,
        };
        assert_eq!(
            law.open_loop_deflection_rad(upper, 100.0).to_bits(),
            0f64.to_bits()
        );
        // Kick: the thrust δ off the Earth-relative velocity, toward the
        // launch azimuth, in the plane of the two.
        let t = rise + 1.0;
        let (up, az) = law.site_frame_eci(t);
        let r = 6.4e6 * up;
        let v_air = 50.0 * (up * 0.999 + az * 0.0447).normalize();
        let d = law.open_loop_direction(ascent, g.tvc_first_rad, t, &r, &v_air);
        let v_hat = v_air.normalize();
        assert_relative_eq!(d.norm(), 1.0, epsilon = 1e-12);
        assert_relative_eq!(d.dot(&v_hat).acos(), g.tvc_first_rad, epsilon = 1e-9);
        assert_relative_eq!(d.dot(&v_hat.cross(&az)), 0.0, epsilon = 1e-12);
        assert!(d.dot(&az) > v_hat.dot(&az));
        // In the vertical rise, and on the pad, the body stands on the up.
        let on_pad = law.open_loop_direction(ascent, 0.0, 0.0, &r, &Vector3::new(1e-13, -2e-13, 0.0));
        assert_relative_eq!((on_pad - law.site_frame_eci(0.0).0).norm(), 0.0, epsilon = 1e-15);
        // Last stage: −TVC_last lifts the thrust above a horizontal
        // velocity by TVC_last, in the vertical plane of the velocity.
        let lat = 20f64.to_radians();
        let r = 7.0e6 * Vector3::new(lat.cos(), 0.0, lat.sin());
        let up = r.normalize();
        let v = 7000.0 * up.cross(&Vector3::z()).normalize();
        let d = law.open_loop_direction(GuidanceMode::LastStage, -g.tvc_last_rad, 600.0, &r, &v);
        assert_relative_eq!(d.dot(&up).asin(), g.tvc_last_rad, epsilon = 1e-12);
        assert_relative_eq!(d.dot(&up.cross(&v.normalize())), 0.0, epsilon = 1e-12);
        assert_eq!(
            Control::from_name(Control::ArticleOpenLoop.name()),
            Some(Control::ArticleOpenLoop)
        );
        assert_eq!(Control::from_name("open"), None);
    }

    #[test]
    fn last_stage_direction_lies_in_the_target_plane() {
        let g = Guidance::default();
        let inc = 98.3f64.to_radians();
        let law = GuidanceLaw::new(&g, 34.58f64.to_radians(), -2.1, inc, 7482.2).unwrap();
        // A position at 20° latitude, moving south in the target plane.
        let lat = 20f64.to_radians();
        let r = 7.0e6 * Vector3::new(lat.cos(), 0.0, lat.sin());
        let up = r.normalize();
        let n = law.target_plane_normal(&up, &Vector3::new(0.0, 1.0, 0.0));
        assert_relative_eq!(n.z.acos(), inc, epsilon = 1e-12);
        let v = 7000.0 * n.cross(&up);
        let (d, _) = law.direction(
            GuidanceMode::LastStage,
            0.0,
            &r,
            &v,
            &v,
            &mut GuidanceMemory::default(),
        );
        assert_relative_eq!(d.norm(), 1.0, epsilon = 1e-12);
        // Elevation above the local horizontal = TVC_last, no out-of-plane
        // lean when the velocity is in the plane.
        assert_relative_eq!(d.dot(&up).asin(), g.tvc_last_rad, epsilon = 1e-12);
        assert_relative_eq!(d.dot(&n), 0.0, epsilon = 1e-12);
        assert!(d.dot(&v) > 0.0);
        // An out-of-plane velocity component is steered against.
        let v_off = v + 100.0 * n;
        let (d, _) = law.direction(
            GuidanceMode::LastStage,
            0.0,
            &r,
            &v_off,
            &v_off,
            &mut GuidanceMemory::default(),
        );
        assert!(d.dot(&n) < 0.0);
    }

    #[test]
    fn kick_tilts_toward_the_azimuth() {
        let g = Guidance {
            tvc_first_rad: 4f64.to_radians(),
            ..Guidance::default()
        };
        let law = GuidanceLaw::new(&g, 0.6, -2.1, 98.3f64.to_radians(), 7482.2).unwrap();
        let z = Vector3::zeros();
        let (d0, _) = law.direction(
            GuidanceMode::Ascent,
            1.0,
            &z,
            &z,
            &z,
            &mut GuidanceMemory::default(),
        );
        let (up, az) = law.site_frame_eci(1.0);
        assert_relative_eq!(d0.dot(&up), 1.0, epsilon = 1e-12);
        let t_end = g.vertical_rise_s + g.kick_duration_s;
        let (d1, _) = law.direction(
            GuidanceMode::Ascent,
            t_end,
            &z,
            &z,
            &z,
            &mut GuidanceMemory::default(),
        );
        let (up, az1) = law.site_frame_eci(t_end);
        assert_relative_eq!(d1.dot(&up).acos(), g.tvc_first_rad, epsilon = 1e-9);
        assert!(d1.dot(&az1) > 0.0 && az.norm() > 0.99);
        // Southbound azimuth for the descending pass.
        assert!(law.launch_azimuth_rad() > std::f64::consts::FRAC_PI_2);
    }
}
