//! Axisymmetric body geometry: the outline that structure hands over
//! (`lvmdo_bus::geometry::BodyOutline`), validated and cut into conical
//! slices that every aerodynamic component integrates over.
//!
//! Profiles of the nose shapes (radius `r` at distance `x` from the nose
//! tip, nose length `l`, base radius `R`):
//! - cone: `r = R x / l`;
//! - tangent ogive: `r = sqrt(rho² − (l − x)²) + R − rho`, with the ogive
//!   radius `rho = (R² + l²) / (2R)`;
//! - Von Kármán (LD-Haack): `r = R / sqrt(pi) · sqrt(theta − sin(2 theta)/2)`,
//!   `theta = acos(1 − 2x/l)`;
//! - secant ogive ([`NoseShape::SecantOgive`]): the circular arc of
//!   radius `rho` through the tip and the base corner, its centre at
//!   `(xc, yc)` on the chord's perpendicular bisector below the axis,
//!   `xc = l/2 + d R/c`, `yc = R/2 − d l/c`, `c = sqrt(l² + R²)`,
//!   `d = sqrt(rho² − c²/4)`, `r = yc + sqrt(rho² − (x − xc)²)`; its tip
//!   half-angle is `atan(R/l) + asin(c/(2 rho))` (the chord's inclination
//!   plus the angle between a chord and its arc), its base angle
//!   `atan(R/l) − asin(c/(2 rho))`. `rho = (R² + l²)/(2R)` is the tangent
//!   ogive, `rho → ∞` the cone;
//! - power law ([`NoseShape::PowerLaw`]): `r = R (x/l)ⁿ`, `0 < n ≤ 1`
//!   (n = 1 the cone, n = 1/2 the parabola `r² ∝ x`, n = 3/4 the
//!   Newtonian minimum-drag body of Eggers, Resnikoff & Dennis, NACA
//!   Report 1306, 1957).
//!
//! (Standard nose-cone geometry, e.g. G. A. Crowell, "The descriptive
//! geometry of nose cones", 1996.) A nose with a non-zero fore diameter is a
//! truncated nose: the same profile scaled between the two radii, with a flat
//! meplat ahead of it. The ranges of the secant ogive's radius and of the
//! power law's exponent are checked in one place, [`check_nose_shape`].
//!
//! A power-law nose with `n < 1` has an infinite slope at its tip. Where
//! the cone of its first slice would be steeper than
//! [`BLUNT_TIP_HALF_ANGLE_RAD`] (57.5°, beyond which no cone in air carries
//! an attached shock at any Mach number, so the flow about that part of the
//! tip is a blunt body's), the tip is cut where the profile's slope reaches
//! that angle and replaced by a flat meplat of the radius there, placed at
//! the nose station (so the nose keeps its length; the first slice runs
//! from the meplat's rim to the first station aft of the cut). The meplat
//! carries the stagnation pressure, an upper bound of the Newtonian
//! pressure `Cp_max sin²θ` of the cap it replaces (θ ≥ 57.5° there, so
//! within a factor 1/sin²57.5° = 1.41 of it on that area).

use std::f64::consts::PI;

use lvmdo_bus::geometry::{BodyOutline, BodySection, NoseShape, SectionKind};

use crate::error::{AeroError, AeroResult};

/// Number of conical slices a curved nose is cut into. Cones, frustums and
/// cylinders are exact with one slice.
pub const NOSE_SLICES: usize = 24;

/// Most slices a body may hold (nose plus straight sections).
pub const MAX_SLICES: usize = 128;

/// One conical slice of the body between two stations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Slice {
    /// Fore station from the nose tip, m.
    pub x_fore_m: f64,
    /// Aft station from the nose tip, m.
    pub x_aft_m: f64,
    /// Fore radius, m.
    pub r_fore_m: f64,
    /// Aft radius, m.
    pub r_aft_m: f64,
    /// Index of the outline section the slice belongs to.
    pub section: usize,
}

impl Slice {
    /// Slice length along the axis, m.
    #[inline]
    pub fn length_m(&self) -> f64 {
        self.x_aft_m - self.x_fore_m
    }

    /// Local surface inclination to the axis, rad: positive where the radius
    /// grows aft (compression: nose, flare), negative on a boattail.
    #[inline]
    pub fn slope_rad(&self) -> f64 {
        (self.r_aft_m - self.r_fore_m).atan2(self.length_m())
    }

    /// Change of cross-section area over the slice, m² (aft minus fore).
    #[inline]
    pub fn area_change_m2(&self) -> f64 {
        PI * (self.r_aft_m * self.r_aft_m - self.r_fore_m * self.r_fore_m)
    }

    /// Volume of the conical frustum, m³.
    #[inline]
    pub fn volume_m3(&self) -> f64 {
        PI * self.length_m()
            * (self.r_fore_m * self.r_fore_m + self.r_fore_m * self.r_aft_m + self.r_aft_m * self.r_aft_m)
            / 3.0
    }

    /// Lateral (wetted) surface of the frustum, m².
    #[inline]
    pub fn wetted_area_m2(&self) -> f64 {
        let dr = self.r_aft_m - self.r_fore_m;
        PI * (self.r_fore_m + self.r_aft_m) * (self.length_m().powi(2) + dr * dr).sqrt()
    }

    /// Planform (projected side) area of the slice, m².
    #[inline]
    pub fn planform_area_m2(&self) -> f64 {
        (self.r_fore_m + self.r_aft_m) * self.length_m()
    }

    /// First moment of the planform area about the nose tip, m³.
    #[inline]
    pub fn planform_moment_m3(&self) -> f64 {
        // Trapezoid of heights 2 r_f, 2 r_a over [x_f, x_a]: the integral of
        // 2 r(x) x dx with r linear.
        let (x0, x1, r0, r1) = (self.x_fore_m, self.x_aft_m, self.r_fore_m, self.r_aft_m);
        let l = x1 - x0;
        // ∫ 2 (r0 + (r1 − r0) t) (x0 + l t) l dt, t in [0, 1]
        2.0 * l * (r0 * x0 + (r0 * l + (r1 - r0) * x0) / 2.0 + (r1 - r0) * l / 3.0)
    }
}

/// A validated body cut into slices, with the integral properties the
/// aerodynamic components need.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyGeometry {
    /// Name of the configuration (for error messages and the table).
    pub name: String,
    /// Slices from the nose tip aft (no allocation after construction).
    pub slices: Vec<Slice>,
    /// Total length, m.
    pub length_m: f64,
    /// Largest diameter, m (the reference length).
    pub max_diameter_m: f64,
    /// Reference area, m²: the cross-section of the largest diameter.
    pub reference_area_m2: f64,
    /// Base area (aft face of the last section), m².
    pub base_area_m2: f64,
    /// Flat meplat area at the nose tip (0 for a pointed nose), m².
    pub meplat_area_m2: f64,
    /// Wetted area (lateral surface, base excluded), m².
    pub wetted_area_m2: f64,
    /// Volume, m³.
    pub volume_m3: f64,
    /// Planform (side-projected) area, m².
    pub planform_area_m2: f64,
    /// Planform centroid station from the nose tip, m.
    pub planform_centroid_m: f64,
    /// Length of the nose section, m.
    pub nose_length_m: f64,
}

/// True for a finite value greater than zero (false for NaN).
#[inline]
pub fn positive_finite(v: f64) -> bool {
    v.is_finite() && v > 0.0
}

fn bad(name: &str, field: &'static str, value: f64, why: &'static str) -> AeroError {
    AeroError::InvalidOutline {
        configuration: name.to_string(),
        field,
        value,
        why,
    }
}

/// Radius of a pointed nose profile at fraction `t = x/l` of its length,
/// as a fraction of the rise `h` of its radius (the base radius of a
/// pointed nose), for `l_over_h` nose lengths per rise and the rise `h_m`,
/// m (which scales a secant ogive's arc radius).
fn nose_profile(shape: NoseShape, t: f64, l_over_h: f64, h_m: f64) -> f64 {
    let t = t.clamp(0.0, 1.0);
    match shape {
        NoseShape::Cone => t,
        NoseShape::TangentOgive => {
            // In units of R: rho = (1 + L²)/2, r = sqrt(rho² − (L − x)²) + 1 − rho.
            let big_l = l_over_h;
            let rho = 0.5 * (1.0 + big_l * big_l);
            let dx = big_l * (1.0 - t);
            ((rho * rho - dx * dx).max(0.0)).sqrt() + 1.0 - rho
        }
        NoseShape::VonKarman => {
            let theta = (1.0 - 2.0 * t).clamp(-1.0, 1.0).acos();
            ((theta - (2.0 * theta).sin() / 2.0).max(0.0) / PI).sqrt()
        }
        NoseShape::SecantOgive { ogive_radius_m } => secant_ogive_profile(t, l_over_h, ogive_radius_m / h_m),
        NoseShape::PowerLaw { exponent } => t.powf(exponent),
    }
}

/// Half-angle beyond which the tip of a power-law nose is cut to a meplat,
/// rad: 57.5°, the largest half-angle of a cone that carries an attached
/// shock in air (γ = 1.4) at any Mach number (the M → ∞ limit of the
/// Taylor–Maccoll detachment angle, NACA Report 1135 chart 5).
pub const BLUNT_TIP_HALF_ANGLE_RAD: f64 = 57.5 * PI / 180.0;

/// Largest fraction of its length over which a power-law nose may be cut
/// for its blunt tip; a nose steeper than [`BLUNT_TIP_HALF_ANGLE_RAD`]
/// further aft is a blunt body, which lvmdo does not model.
pub const MAX_BLUNT_TIP_FRACTION: f64 = 0.5;

/// Smallest arc radius of a secant ogive of length `l` rising by `h`
/// (same unit): the tangent ogive's `(l² + h²)/(2h)`, or, for `l < h`,
/// `(l² + h²)/(2l)`, whose tip half-angle is 90° (a smaller radius would
/// put the arc ahead of its tip).
pub fn min_ogive_radius(l: f64, h: f64) -> f64 {
    let c2 = l * l + h * h;
    (c2 / (2.0 * h)).max(c2 / (2.0 * l))
}

/// Radius of a secant ogive at fraction `t` of its length, as a fraction of
/// its base radius, for fineness `l_over_r` and arc radius `rho_over_r`
/// (both in base radii). The circle through the tip, `r² − 2 yc r −
/// x(2 xc − x) = 0`, solved in the form without cancellation
/// (`yc ≤ 0` in the valid range), so that a large radius tends to the cone.
fn secant_ogive_profile(t: f64, l_over_r: f64, rho_over_r: f64) -> f64 {
    let t = t.clamp(0.0, 1.0);
    let (l, rho) = (l_over_r, rho_over_r);
    let c = (l * l + 1.0).sqrt();
    let d = (rho * rho - 0.25 * c * c).max(0.0).sqrt();
    let xc = 0.5 * l + d / c;
    let yc = 0.5 - d * l / c;
    let x = l * t;
    let q = x * (2.0 * xc - x);
    if q <= 0.0 {
        return 0.0;
    }
    q / ((yc * yc + q).sqrt() - yc)
}

/// Tip half-angle of a secant ogive of length `l`, radius rise `h` and arc
/// radius `rho` (same unit), rad: the chord's inclination plus the angle
/// between the chord and the arc, `atan(h/l) + asin(c/(2 rho))`.
pub fn secant_ogive_tip_half_angle_rad(l: f64, h: f64, rho: f64) -> f64 {
    let c = (l * l + h * h).sqrt();
    (h / l).atan() + (0.5 * c / rho).min(1.0).asin()
}

/// Fraction of its length at which a power-law nose of exponent `n < 1`,
/// `l_over_h` lengths per radius rise, is cut for its blunt tip: where its
/// slope `n (h/l) tⁿ⁻¹` falls to `tan` [`BLUNT_TIP_HALF_ANGLE_RAD`]; `None`
/// when the cone of its first slice is no steeper than that (the tip is
/// then pointed, as the Von Kármán tip, also of infinite slope, is).
pub fn power_law_blunt_tip_fraction(n: f64, l_over_h: f64) -> Option<f64> {
    let t1 = 1.0 / NOSE_SLICES as f64;
    let tan_max = BLUNT_TIP_HALF_ANGLE_RAD.tan();
    if n >= 1.0 || t1.powf(n) / (l_over_h * t1) <= tan_max {
        return None;
    }
    Some((n / (l_over_h * tan_max)).powf(1.0 / (1.0 - n)))
}

/// Check the parameter of a nose of `shape`, `length_m` long, widening from
/// `diameter_fore_m` to `diameter_aft_m` (the caller has checked that it
/// widens): a secant ogive's arc radius finite and at least
/// [`min_ogive_radius`] (within round-off), a power-law exponent in
/// (0, 1], and a power-law nose no steeper than
/// [`BLUNT_TIP_HALF_ANGLE_RAD`] over more than [`MAX_BLUNT_TIP_FRACTION`]
/// of its length. The cone and the tangent and Von Kármán ogives have no
/// parameter. [`BodyGeometry::new`] and [`crate::body_file`] both check
/// through here.
///
/// The error, [`AeroError::InvalidNose`], names the field and its value
/// and gives the range.
pub fn check_nose_shape(
    name: &str,
    shape: NoseShape,
    length_m: f64,
    diameter_fore_m: f64,
    diameter_aft_m: f64,
) -> AeroResult<()> {
    let h = 0.5 * (diameter_aft_m - diameter_fore_m);
    let invalid = |field: &'static str, value: f64, why: String| AeroError::InvalidNose {
        configuration: name.to_string(),
        field,
        value,
        why,
    };
    match shape {
        NoseShape::Cone | NoseShape::VonKarman => Ok(()),
        // The arc tangent to the base through the tip has its centre on
        // the base plane, radius (l² + h²)/(2h); for l < h it is smaller
        // than the tip's distance from that plane's axis point, so the arc
        // swells ahead of the tip (its foremost point at x = l − ρ < 0) and
        // meets the tip station again at r = h − l²/h, not 0: no pointed
        // nose. l = h is the hemisphere.
        NoseShape::TangentOgive if length_m < h => Err(invalid(
            "length_m",
            length_m,
            format!(
                "length_m = {length_m} m: a tangent ogive shorter than its radius rise ({h} m) \
                 bulges ahead of its tip; make it at least {h} m long (equal is the hemisphere), \
                 or use a `secant_ogive` (ogive_radius_m from (l² + h²)/(2l)) or a `cone`"
            ),
        )),
        NoseShape::TangentOgive => Ok(()),
        NoseShape::SecantOgive { ogive_radius_m: rho } => {
            let min = min_ogive_radius(length_m, h);
            // Within round-off of the smallest radius is that radius.
            if rho.is_finite() && rho >= min * (1.0 - 1e-12) {
                return Ok(());
            }
            let bound = if length_m < h {
                "(l² + h²)/(2l), a 90° tip, for a nose shorter than its radius rise h"
            } else {
                "(l² + h²)/(2h), the tangent ogive's"
            };
            Err(invalid(
                "ogive_radius_m",
                rho,
                format!(
                    "ogive_radius_m = {rho} m is outside the secant ogive's range: from {min} m ({bound}) \
                     to any finite value (a smaller arc bulges beyond the base or misses it; \
                     an infinite one is the `cone`)"
                ),
            ))
        }
        NoseShape::PowerLaw { exponent: n } => {
            if !(n.is_finite() && n > 0.0 && n <= 1.0) {
                return Err(invalid(
                    "exponent",
                    n,
                    format!("exponent = {n} must lie in (0, 1] (1 is the cone; above 1 the nose is concave)"),
                ));
            }
            match power_law_blunt_tip_fraction(n, length_m / h) {
                Some(t) if t > MAX_BLUNT_TIP_FRACTION => Err(invalid(
                    "exponent",
                    n,
                    format!(
                        "exponent = {n}: the nose is steeper than 57.5° over {:.0} % of its length, \
                         a blunt body that lvmdo does not model",
                        100.0 * t.min(1.0)
                    ),
                )),
                _ => Ok(()),
            }
        }
    }
}

impl BodyGeometry {
    /// Validate an outline and cut it into slices.
    ///
    /// Errors name the field: zero, negative or non-finite lengths and
    /// diameters, sections that are not contiguous from the nose tip, a
    /// first section that is not a nose, a nose that does not widen or
    /// whose shape parameter is out of range ([`check_nose_shape`]), a
    /// cylinder whose diameters differ.
    pub fn new(name: &str, outline: &BodyOutline) -> AeroResult<Self> {
        let Some(first) = outline.sections.first() else {
            return Err(bad(
                name,
                "sections",
                0.0,
                "an outline needs at least one section",
            ));
        };
        if !matches!(first.kind, SectionKind::Nose(_)) {
            return Err(bad(
                name,
                "sections[0].kind",
                0.0,
                "the first section must be a nose",
            ));
        }
        let mut slices = Vec::with_capacity(NOSE_SLICES + outline.sections.len());
        let mut x = 0.0;
        for (k, s) in outline.sections.iter().enumerate() {
            let prev_aft_m = k.checked_sub(1).map(|j| outline.sections[j].diameter_aft_m);
            check_section(name, s, x, prev_aft_m)?;
            slice_section(name, k, s, x, &mut slices)?;
            x += s.length_m;
        }
        if slices.len() > MAX_SLICES {
            return Err(bad(
                name,
                "sections",
                outline.sections.len() as f64,
                "too many sections for one body",
            ));
        }
        let max_r = slices
            .iter()
            .map(|s| s.r_fore_m.max(s.r_aft_m))
            .fold(0.0, f64::max);
        let r_base = slices.last().map(|s| s.r_aft_m).unwrap_or(0.0);
        // The meplat: the nose's fore face, or, for a power-law nose, the
        // fore face of its first slice (where a blunt tip is cut, see the
        // module docs; its fore diameter otherwise).
        let r_tip = match (first.kind, slices.first()) {
            (SectionKind::Nose(NoseShape::PowerLaw { .. }), Some(s)) => s.r_fore_m,
            _ => 0.5 * first.diameter_fore_m,
        };
        let planform_area_m2: f64 = slices.iter().map(Slice::planform_area_m2).sum();
        let planform_moment: f64 = slices.iter().map(Slice::planform_moment_m3).sum();
        Ok(Self {
            name: name.to_string(),
            length_m: x,
            max_diameter_m: 2.0 * max_r,
            reference_area_m2: PI * max_r * max_r,
            base_area_m2: PI * r_base * r_base,
            meplat_area_m2: PI * r_tip * r_tip,
            wetted_area_m2: slices.iter().map(Slice::wetted_area_m2).sum(),
            volume_m3: slices.iter().map(Slice::volume_m3).sum(),
            planform_area_m2,
            planform_centroid_m: planform_moment / planform_area_m2,
            nose_length_m: first.length_m,
            slices,
        })
    }

    /// Fineness ratio, length over largest diameter.
    #[inline]
    pub fn fineness_ratio(&self) -> f64 {
        self.length_m / self.max_diameter_m
    }
}

/// Check one section of an outline: lengths and diameters positive and
/// finite, contiguous from the nose tip (`x`, m, where the section ahead
/// ended), its fore diameter the aft diameter of the section ahead
/// (`prev_aft_m`).
fn check_section(name: &str, s: &BodySection, x: f64, prev_aft_m: Option<f64>) -> AeroResult<()> {
    if !positive_finite(s.length_m) {
        return Err(bad(
            name,
            "length_m",
            s.length_m,
            "section lengths must be positive and finite",
        ));
    }
    if !positive_finite(s.diameter_aft_m) {
        return Err(bad(
            name,
            "diameter_aft_m",
            s.diameter_aft_m,
            "diameters must be positive and finite",
        ));
    }
    if !(s.diameter_fore_m.is_finite() && s.diameter_fore_m >= 0.0) {
        return Err(bad(
            name,
            "diameter_fore_m",
            s.diameter_fore_m,
            "diameters must be non-negative and finite",
        ));
    }
    if !s.x_start_m.is_finite() || (s.x_start_m - x).abs() > 1e-6 * (1.0 + x) {
        return Err(bad(
            name,
            "x_start_m",
            s.x_start_m,
            "sections must be contiguous from the nose tip",
        ));
    }
    if let Some(prev) = prev_aft_m
        && (s.diameter_fore_m - prev).abs() > 1e-6 * (1.0 + prev)
    {
        return Err(bad(
            name,
            "diameter_fore_m",
            s.diameter_fore_m,
            "must equal the aft diameter of the section ahead",
        ));
    }
    Ok(())
}

/// Cut section `k` (its fore end at `x`, m) into slices: a nose into
/// [`NOSE_SLICES`] along its profile at the stations `l i / NOSE_SLICES`
/// (a cone into one; a power-law nose cut for its blunt tip into those aft
/// of the cut), a cylinder or a frustum into one.
fn slice_section(name: &str, k: usize, s: &BodySection, x: f64, slices: &mut Vec<Slice>) -> AeroResult<()> {
    let (r0, r1) = (0.5 * s.diameter_fore_m, 0.5 * s.diameter_aft_m);
    match s.kind {
        SectionKind::Nose(shape) if k == 0 => {
            if r1 <= r0 {
                return Err(bad(
                    name,
                    "diameter_aft_m",
                    s.diameter_aft_m,
                    "a nose must widen from its fore to its aft diameter",
                ));
            }
            check_nose_shape(name, shape, s.length_m, s.diameter_fore_m, s.diameter_aft_m)?;
            let n = if shape == NoseShape::Cone { 1 } else { NOSE_SLICES };
            let h = r1 - r0;
            let l_over_h = s.length_m / h;
            let station = |t: f64| (x + s.length_m * t, r0 + h * nose_profile(shape, t, l_over_h, h));
            // A power-law tip steeper than 57.5° is cut: the slices aft of
            // the cut remain, the first from the meplat's rim at the nose
            // station (see the module docs).
            let t_cut = match shape {
                NoseShape::PowerLaw { exponent } => power_law_blunt_tip_fraction(exponent, l_over_h),
                _ => None,
            };
            // A secant ogive or a power-law nose ends on its base corner
            // exactly, not on its profile's rounded value there (the cone
            // and the tangent and Von Kármán ogives keep theirs, and so
            // their numbers).
            let exact_base = matches!(shape, NoseShape::SecantOgive { .. } | NoseShape::PowerLaw { .. });
            for i in 0..n {
                let t0 = i as f64 / n as f64;
                let t1 = (i + 1) as f64 / n as f64;
                let (x_fore_m, r_fore_m) = match t_cut {
                    Some(c) if t1 <= c => continue,
                    Some(c) if t0 <= c => (x, station(c).1),
                    _ => station(t0),
                };
                let (x_aft_m, r_aft_m) = if exact_base && i + 1 == n {
                    (x + s.length_m, r1)
                } else {
                    station(t1)
                };
                slices.push(Slice {
                    x_fore_m,
                    x_aft_m,
                    r_fore_m,
                    r_aft_m,
                    section: k,
                });
            }
        }
        SectionKind::Nose(_) => {
            return Err(bad(
                name,
                "sections.kind",
                k as f64,
                "only the first section may be a nose",
            ));
        }
        SectionKind::Cylinder => {
            if (r1 - r0).abs() > 1e-6 * (1.0 + r1) {
                return Err(bad(
                    name,
                    "diameter_fore_m",
                    s.diameter_fore_m,
                    "a cylinder has equal fore and aft diameters",
                ));
            }
            slices.push(Slice {
                x_fore_m: x,
                x_aft_m: x + s.length_m,
                r_fore_m: r1,
                r_aft_m: r1,
                section: k,
            });
        }
        SectionKind::Frustum => slices.push(Slice {
            x_fore_m: x,
            x_aft_m: x + s.length_m,
            r_fore_m: r0,
            r_aft_m: r1,
            section: k,
        }),
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;
    use lvmdo_bus::geometry::BodySection;

    pub(crate) fn cone_cylinder(nose_len: f64, d: f64, cyl_len: f64, shape: NoseShape) -> BodyOutline {
        BodyOutline {
            sections: vec![
                BodySection {
                    kind: SectionKind::Nose(shape),
                    x_start_m: 0.0,
                    length_m: nose_len,
                    diameter_fore_m: 0.0,
                    diameter_aft_m: d,
                },
                BodySection {
                    kind: SectionKind::Cylinder,
                    x_start_m: nose_len,
                    length_m: cyl_len,
                    diameter_fore_m: d,
                    diameter_aft_m: d,
                },
            ],
        }
    }

    #[test]
    fn cone_cylinder_closed_forms() {
        // Closed forms: cone volume pi R² l / 3, lateral area pi R s,
        // cylinder volume pi R² L, planform 2RL + R l.
        let g = BodyGeometry::new("cc", &cone_cylinder(3.0, 1.0, 5.0, NoseShape::Cone)).unwrap();
        let r: f64 = 0.5;
        assert_relative_eq!(
            g.volume_m3,
            PI * r * r * 3.0 / 3.0 + PI * r * r * 5.0,
            max_relative = 1e-12
        );
        let slant = (9.0 + r * r).sqrt();
        assert_relative_eq!(
            g.wetted_area_m2,
            PI * r * slant + 2.0 * PI * r * 5.0,
            max_relative = 1e-12
        );
        assert_relative_eq!(g.planform_area_m2, r * 3.0 + 2.0 * r * 5.0, max_relative = 1e-12);
        // Centroid: triangle at 2/3 of 3 m, rectangle at 5.5 m.
        let c = (1.5 * 2.0 + 5.0 * 5.5) / 6.5;
        assert_relative_eq!(g.planform_centroid_m, c, max_relative = 1e-12);
        assert_relative_eq!(g.fineness_ratio(), 8.0, max_relative = 1e-12);
    }

    #[test]
    fn ogive_and_von_karman_volumes() {
        // Von Kármán (LD-Haack, C = 0) volume: pi R² l / 2 (Sears-Haack
        // family closed form); tangent ogive volume, closed form from
        // integrating its circular arc (Crowell 1996).
        let (l, d) = (3.0, 1.0);
        let vk = BodyGeometry::new("vk", &cone_cylinder(l, d, 1.0, NoseShape::VonKarman)).unwrap();
        let cyl = PI * 0.25 * 1.0;
        assert_relative_eq!(vk.volume_m3 - cyl, PI * 0.25 * l / 2.0, max_relative = 5e-3);
        let og = BodyGeometry::new("og", &cone_cylinder(l, d, 1.0, NoseShape::TangentOgive)).unwrap();
        let r: f64 = 0.5;
        let rho = (r * r + l * l) / (2.0 * r);
        // V = pi [ (rho² − (rho − R)²)... ] computed by exact integration of
        // (sqrt(rho² − u²) + R − rho)² for u in [0, l].
        let a = r - rho;
        let exact = PI
            * ((rho * rho + a * a) * l - l.powi(3) / 3.0
                + a * (l * (rho * rho - l * l).sqrt() + rho * rho * (l / rho).asin()));
        assert_relative_eq!(og.volume_m3 - cyl, exact, max_relative = 5e-3);
    }

    /// The body of a nose of `shape` (length `l`, base diameter `d`,
    /// pointed) on a cylinder one calibre long.
    fn profiled(shape: NoseShape, l: f64, d: f64) -> BodyGeometry {
        BodyGeometry::new("p", &cone_cylinder(l, d, d, shape)).unwrap()
    }

    /// Secant ogive of length `l`, base radius `r`, arc radius `rho`: the
    /// centre (xc, yc) of its circle (through (0, 0) and (l, r)).
    fn secant_centre(l: f64, r: f64, rho: f64) -> (f64, f64) {
        let c = (l * l + r * r).sqrt();
        let d = (rho * rho - 0.25 * c * c).sqrt();
        (0.5 * l + d * r / c, 0.5 * r - d * l / c)
    }

    #[test]
    fn secant_ogive_at_the_tangent_radius_is_the_tangent_ogive() {
        // rho = (l² + R²)/(2R): the same circle, written another way.
        for l_over_r in [1.0, 2.96, 6.0, 10.0] {
            let rho_t = 0.5 * (1.0 + l_over_r * l_over_r);
            for i in 0..=48 {
                let t = i as f64 / 48.0;
                let tangent = nose_profile(NoseShape::TangentOgive, t, l_over_r, 1.0);
                let secant = secant_ogive_profile(t, l_over_r, rho_t);
                assert!(
                    (secant - tangent).abs() <= 1e-12,
                    "{l_over_r} {t}: {secant} {tangent}"
                );
            }
        }
        // And a very large radius is the cone.
        for i in 0..=8 {
            let t = i as f64 / 8.0;
            assert_relative_eq!(secant_ogive_profile(t, 3.0, 1e9), t, epsilon = 1e-8);
        }
    }

    #[test]
    fn secant_ogive_tip_angle_volume_and_area_closed_forms() {
        // Tip half-angle: atan(R/l) + asin(c/(2 rho)), the chord's
        // inclination plus the tangent-chord angle (half the arc's central
        // angle); against the profile's slope at the tip, r(ε)/ε.
        let (l, d) = (3.0, 1.0);
        let r: f64 = 0.5;
        for rho in [min_ogive_radius(l, r), 12.0, 40.0] {
            let eps = 1e-7;
            let slope = r * secant_ogive_profile(eps, l / r, rho / r) / (l * eps);
            assert_relative_eq!(
                slope.atan(),
                secant_ogive_tip_half_angle_rad(l, r, rho),
                max_relative = 1e-5
            );
            // Volume: π ∫ (yc + sqrt(rho² − u²))² du, u = x − xc, exactly
            // integrated; wetted area 2π rho [yc (φ₂ − φ₁) + rho (sin φ₂ −
            // sin φ₁)], r = yc + rho cos φ, x − xc = rho sin φ, ds = rho dφ.
            let (xc, yc) = secant_centre(l, r, rho);
            let f = |u: f64| 0.5 * (u * (rho * rho - u * u).sqrt() + rho * rho * (u / rho).asin());
            let (u0, u1) = (-xc, l - xc);
            let volume = PI
                * ((yc * yc + rho * rho) * l - (u1.powi(3) - u0.powi(3)) / 3.0 + 2.0 * yc * (f(u1) - f(u0)));
            let (p0, p1) = ((u0 / rho).asin(), (u1 / rho).asin());
            let area = 2.0 * PI * rho * (yc * (p1 - p0) + rho * (p1.sin() - p0.sin()));
            let g = profiled(NoseShape::SecantOgive { ogive_radius_m: rho }, l, d);
            let cyl_v = PI * r * r * d;
            let cyl_a = 2.0 * PI * r * d;
            // 24 chords under a circular arc: the volume deficit is
            // O(1/24²), about 0.1 %.
            assert_relative_eq!(g.volume_m3 - cyl_v, volume, max_relative = 2e-3);
            assert_relative_eq!(g.wetted_area_m2 - cyl_a, area, max_relative = 2e-3);
        }
    }

    #[test]
    fn power_law_volume_and_wetted_area() {
        // Volume of r = R (x/l)ⁿ: π R² ∫₀ˡ (x/l)^(2n) dx = π R² l/(2n + 1).
        // Wetted area by quadrature in r (x = l (r/R)^(1/n) is smooth in r
        // for n ≤ 1): 2π ∫₀ᴿ r sqrt(1 + (dx/dr)²) dr, composite Simpson on
        // 20 000 intervals.
        let d = 1.0;
        let r: f64 = 0.5;
        for (n, l) in [(0.5, 3.0), (0.75, 1.5), (0.75, 3.0), (1.0 / 3.0, 5.0), (1.0, 2.0)] {
            let g = profiled(NoseShape::PowerLaw { exponent: n }, l, d);
            assert!(g.meplat_area_m2.abs() < 1e-300, "n = {n}, l = {l}: pointed");
            let cyl_v = PI * r * r * d;
            let volume = PI * r * r * l / (2.0 * n + 1.0);
            let dxdr = |rr: f64| l / (n * r) * (rr / r).powf(1.0 / n - 1.0);
            let integrand = |rr: f64| 2.0 * PI * rr * (1.0 + dxdr(rr).powi(2)).sqrt();
            let m = 20_000;
            let hq = r / m as f64;
            let mut area = integrand(0.0) + integrand(r);
            for i in 1..m {
                area += integrand(i as f64 * hq) * if i % 2 == 1 { 4.0 } else { 2.0 };
            }
            area *= hq / 3.0;
            let cyl_a = 2.0 * PI * r * d;
            // The chords' deficit near the tip, where the slope changes
            // fastest: 0.03–0.28 % of the volume and 0.06–0.51 % of the area
            // for these noses (the flat-faced x^(1/3) the most).
            assert_relative_eq!(g.volume_m3 - cyl_v, volume, max_relative = 5e-3);
            assert_relative_eq!(g.wetted_area_m2 - cyl_a, area, max_relative = 1e-2);
        }
    }

    #[test]
    fn power_law_of_exponent_one_is_the_cone() {
        let cone = BodyGeometry::new("c", &cone_cylinder(2.0, 1.0, 1.0, NoseShape::Cone)).unwrap();
        let p = profiled(NoseShape::PowerLaw { exponent: 1.0 }, 2.0, 1.0);
        assert_relative_eq!(p.volume_m3, cone.volume_m3, max_relative = 1e-12);
        assert_relative_eq!(p.wetted_area_m2, cone.wetted_area_m2, max_relative = 1e-12);
        assert_relative_eq!(
            p.planform_centroid_m,
            cone.planform_centroid_m,
            max_relative = 1e-12
        );
        for s in &p.slices[..NOSE_SLICES] {
            assert_relative_eq!(s.slope_rad(), cone.slices[0].slope_rad(), max_relative = 1e-12);
        }
    }

    #[test]
    fn blunt_power_law_tip_is_cut_at_the_attached_shock_limit() {
        // r = R √(x/l) with l = 1.5 R: the cone of the first slice would be
        // 73° (atan(24^½ / 1.5)), beyond 57.5°.
        let (n, l, d) = (0.5, 0.75, 1.0);
        let r: f64 = 0.5;
        let t = power_law_blunt_tip_fraction(n, l / r).unwrap();
        // Slope n R/l tⁿ⁻¹ of the profile at the cut: tan 57.5°.
        let slope = n * r / l * t.powf(n - 1.0);
        assert_relative_eq!(slope.atan(), BLUNT_TIP_HALF_ANGLE_RAD, max_relative = 1e-12);
        let g = profiled(NoseShape::PowerLaw { exponent: n }, l, d);
        let r_cut = r * t.powf(n);
        assert_relative_eq!(g.meplat_area_m2, PI * r_cut * r_cut, max_relative = 1e-12);
        // Every slice is shallower than the cut, and the nose keeps its
        // length and its base.
        let nose: Vec<_> = g.slices.iter().filter(|s| s.x_aft_m <= l + 1e-12).collect();
        assert!(nose.iter().all(|s| s.slope_rad() < BLUNT_TIP_HALF_ANGLE_RAD));
        let last = nose.last().unwrap();
        assert_relative_eq!(last.x_aft_m, l, max_relative = 1e-15);
        assert_relative_eq!(last.r_aft_m, r, max_relative = 1e-15);
        // A slender x^(3/4) nose keeps its point.
        assert!(power_law_blunt_tip_fraction(0.75, 6.0).is_none());
    }

    #[test]
    fn bad_nose_parameters_are_typed_errors() {
        // Through the outline: a nose 3 m long and 1 m in diameter.
        let e = |shape: NoseShape| {
            BodyGeometry::new("x", &cone_cylinder(3.0, 1.0, 1.0, shape))
                .unwrap_err()
                .to_string()
        };
        // Tangent radius of l = 3, h = 0.5: 9.25 m.
        assert!(e(NoseShape::SecantOgive { ogive_radius_m: 9.0 }).contains("ogive_radius_m = 9 m"));
        assert!(
            e(NoseShape::SecantOgive {
                ogive_radius_m: f64::INFINITY
            })
            .contains("ogive_radius_m")
        );
        let tangent = NoseShape::SecantOgive { ogive_radius_m: 9.25 };
        assert!(BodyGeometry::new("x", &cone_cylinder(3.0, 1.0, 1.0, tangent)).is_ok());
        for n in [0.0, -0.5, 1.5, f64::NAN] {
            assert!(e(NoseShape::PowerLaw { exponent: n }).contains("exponent"), "{n}");
        }
        // A short x^0.9 nose, l = R/5: steeper than 57.5° nearly all along.
        let blunt = NoseShape::PowerLaw { exponent: 0.9 };
        let err = BodyGeometry::new("x", &cone_cylinder(0.1, 1.0, 1.0, blunt)).unwrap_err();
        assert!(
            matches!(
                err,
                AeroError::InvalidNose {
                    field: "exponent",
                    ..
                }
            ),
            "{err}"
        );
        assert!(err.to_string().contains("blunt body"), "{err}");
        // The same check, directly, as body files make it.
        assert_eq!(check_nose_shape("x", blunt, 0.1, 0.0, 1.0), Err(err));
        // A tangent ogive is pointed down to the hemisphere (l = h); a
        // shorter one is refused, naming its length.
        assert!(check_nose_shape("x", NoseShape::TangentOgive, 0.5, 0.0, 1.0).is_ok());
        let short = check_nose_shape("x", NoseShape::TangentOgive, 0.1, 0.0, 1.0).unwrap_err();
        assert!(
            matches!(
                short,
                AeroError::InvalidNose {
                    field: "length_m",
                    ..
                }
            ),
            "{short}"
        );
        assert!(short.to_string().contains("bulges ahead of its tip"), "{short}");
    }

    #[test]
    fn secant_and_power_law_noses_are_one_section_of_the_whole_nose() {
        // The nose is the first outline section, cut into NOSE_SLICES
        // slices at the stations l i/24, and nose_length_m is all of it.
        for shape in [
            NoseShape::SecantOgive { ogive_radius_m: 12.0 },
            NoseShape::PowerLaw { exponent: 0.75 },
        ] {
            let g = profiled(shape, 3.0, 1.0);
            assert_eq!(g.nose_length_m.to_bits(), 3.0f64.to_bits(), "{shape:?}");
            let nose: Vec<_> = g.slices.iter().filter(|s| s.section == 0).collect();
            assert_eq!(nose.len(), NOSE_SLICES, "{shape:?}");
            for (i, s) in nose.iter().enumerate() {
                assert_relative_eq!(
                    s.x_aft_m,
                    3.0 * (i + 1) as f64 / NOSE_SLICES as f64,
                    max_relative = 1e-15
                );
            }
            assert_relative_eq!(nose[NOSE_SLICES - 1].r_aft_m, 0.5, max_relative = 1e-15);
        }
    }

    #[test]
    fn bad_outlines_are_typed_errors() {
        let mut o = cone_cylinder(3.0, 1.0, 5.0, NoseShape::Cone);
        o.sections[1].length_m = 0.0;
        let e = BodyGeometry::new("x", &o).unwrap_err();
        assert!(e.to_string().contains("length_m"), "{e}");
        let mut o = cone_cylinder(3.0, 1.0, 5.0, NoseShape::Cone);
        o.sections[0].diameter_aft_m = -1.0;
        assert!(
            BodyGeometry::new("x", &o)
                .unwrap_err()
                .to_string()
                .contains("diameter_aft_m")
        );
        let mut o = cone_cylinder(3.0, 1.0, 5.0, NoseShape::Cone);
        o.sections[1].diameter_aft_m = f64::NAN;
        assert!(BodyGeometry::new("x", &o).is_err());
        let mut o = cone_cylinder(3.0, 1.0, 5.0, NoseShape::Cone);
        o.sections[1].x_start_m = 4.0;
        assert!(
            BodyGeometry::new("x", &o)
                .unwrap_err()
                .to_string()
                .contains("x_start_m")
        );
        assert!(BodyGeometry::new("x", &BodyOutline { sections: vec![] }).is_err());
    }
}

/// Bodies shared by the unit tests of several modules.
#[cfg(test)]
pub(crate) mod fixtures {
    use super::BodyGeometry;
    use lvmdo_bus::geometry::{BodyOutline, BodySection, NoseShape, SectionKind};

    /// One section of an outline: station, length and the two diameters.
    pub(crate) fn section(kind: SectionKind, x: f64, l: f64, d0: f64, d1: f64) -> BodySection {
        BodySection {
            kind,
            x_start_m: x,
            length_m: l,
            diameter_fore_m: d0,
            diameter_aft_m: d1,
        }
    }

    /// A cone of length `l_nose` and base diameter `d` on a cylinder of
    /// length `l_cyl`.
    pub(crate) fn cone_cylinder(l_nose: f64, d: f64, l_cyl: f64) -> BodyGeometry {
        let o = BodyOutline {
            sections: vec![
                BodySection {
                    kind: SectionKind::Nose(NoseShape::Cone),
                    x_start_m: 0.0,
                    length_m: l_nose,
                    diameter_fore_m: 0.0,
                    diameter_aft_m: d,
                },
                BodySection {
                    kind: SectionKind::Cylinder,
                    x_start_m: l_nose,
                    length_m: l_cyl,
                    diameter_fore_m: d,
                    diameter_aft_m: d,
                },
            ],
        };
        BodyGeometry::new("cc", &o).unwrap()
    }
}
