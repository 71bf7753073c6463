//! Body files: any axisymmetric body as a sequence of segments from the
//! nose to the base, for `lvmdo aero --body` and for tools that embed the
//! aerodynamics without the Minotaur-I stack.
//!
//! ```toml
//! name = "ogive-cylinder"          # optional (default: "body")
//! cg_from_nose_m = 0.6             # optional: the pivot of the damping derivatives
//!                                  # (default half the length; a scenario uses its own CG)
//! nozzle_exit_area_m2 = 0.0        # optional: takes part of the base power on
//!
//! [[segments]]                     # the nose first
//! kind = "tangent_ogive"           # "cone", "tangent_ogive", "von_karman",
//!                                  # "secant_ogive" or "power_law"
//! length_m = 0.3
//! diameter_m = 0.1                 # the aft diameter
//! diameter_fore_m = 0.0            # optional: > 0 is a flat meplat (blunted tip)
//! # ogive_radius_m = 1.0           # secant_ogive only, and required: its arc radius
//! # exponent = 0.75                # power_law only, and required: r = R (x/l)^n
//!
//! [[segments]]
//! kind = "cylinder"                # "cylinder", "boattail" or "flare" (conical)
//! length_m = 0.7
//! diameter_m = 0.1
//! ```
//!
//! Each segment starts where the one before ends, at its aft diameter: a
//! `diameter_fore_m` that differs from it is an error, as is a cylinder
//! whose diameter changes, a boattail that grows, a flare that shrinks, a
//! non-positive length or a negative diameter. The base is the aft face of
//! the last segment. Errors name the segment and its line in the file.
//!
//! The nose shapes' profiles are in [`crate::body`]. Their parameters:
//! - `tangent_ogive`: none, but at least as long as the rise of its radius
//!   `h` (equal: the hemisphere); a shorter one bulges ahead of its tip and
//!   is refused, naming `length_m`;
//! - `secant_ogive`: `ogive_radius_m`, the radius of its arc, from the
//!   tangent ogive's `(l² + h²)/(2h)` (equal: the tangent ogive) to any
//!   finite value (the larger, the closer to the cone), `l` the length and
//!   `h` the rise of the radius (half of `diameter_m − diameter_fore_m`);
//!   for a nose shorter than `h` at least `(l² + h²)/(2l)` (a 90° tip).
//!   Below that range the arc either bulges beyond the base diameter
//!   (radii from `l/2` up to the tangent one, a shape lvmdo does not
//!   model) or cannot join the tip to the base at all (under half the
//!   chord);
//! - `power_law`: `exponent` n of `r = R (x/l)ⁿ`, `0 < n ≤ 1` (1 the cone,
//!   0.5 the parabola-like "x^1/2", 0.75 the Newtonian minimum-drag body).
//!   A tip steeper than 57.5° is cut to a flat meplat
//!   ([`crate::body::BLUNT_TIP_HALF_ANGLE_RAD`]); a nose steeper than that
//!   over more than half its length is refused.
//!
//! The ranges are checked by [`crate::body::check_nose_shape`], as
//! [`crate::BodyGeometry::new`] checks them; the error gives the
//! parameter's own line.
//!
//! A secant-ogive or power-law nose is one section of the outline, its
//! parameter in its [`NoseShape`], and [`to_toml`] writes it back with
//! that parameter. Elliptical and spherically blunted noses are refused as
//! not modelled.

use lvmdo_bus::geometry::{BodyOutline, BodySection, NoseShape, SectionKind};
use serde::Deserialize;

use crate::body;
use crate::database::ConfigurationInput;
use crate::error::AeroError;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: Option<String>,
    cg_from_nose_m: Option<f64>,
    nozzle_exit_area_m2: Option<f64>,
    segments: Vec<toml::Spanned<Segment>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Segment {
    kind: String,
    length_m: f64,
    diameter_m: f64,
    diameter_fore_m: Option<f64>,
    ogive_radius_m: Option<toml::Spanned<f64>>,
    exponent: Option<toml::Spanned<f64>>,
}

/// The segment kinds of a body file, in words (errors list them).
pub const KINDS: [&str; 8] = [
    "cone",
    "tangent_ogive",
    "von_karman",
    "secant_ogive",
    "power_law",
    "cylinder",
    "boattail",
    "flare",
];

/// Nose shapes a body file may name that the model does not have.
const NOT_MODELLED: [&str; 2] = ["elliptical", "spherical_blunt"];

fn bad(source: &str, line: usize, index: usize, why: impl std::fmt::Display) -> AeroError {
    AeroError::BodyFile(format!("{source}, line {line} (segments[{index}]): {why}"))
}

/// Parse a body file (`source` names it in errors) into the aerodynamics'
/// input: its outline, CG and exit area.
pub fn from_toml(text: &str, source: &str) -> Result<ConfigurationInput, AeroError> {
    let f: File = toml::from_str(text).map_err(|e| AeroError::BodyFile(format!("{source}: {e}")))?;
    let line_of = |offset: usize| text[..offset.min(text.len())].matches('\n').count() + 1;
    if f.segments.is_empty() {
        return Err(AeroError::BodyFile(format!("{source}: no [[segments]]")));
    }
    let mut sections = Vec::with_capacity(f.segments.len());
    let (mut x, mut d_prev) = (0.0_f64, 0.0_f64);
    for (k, spanned) in f.segments.iter().enumerate() {
        let line = line_of(spanned.span().start);
        let s = spanned.get_ref();
        let fail = |why: String| bad(source, line, k, why);
        if !(s.length_m.is_finite() && s.length_m > 0.0) {
            return Err(fail(format!(
                "length_m = {} must be positive and finite",
                s.length_m
            )));
        }
        for (field, d) in [
            ("diameter_m", Some(s.diameter_m)),
            ("diameter_fore_m", s.diameter_fore_m),
        ] {
            if let Some(d) = d
                && !(d.is_finite() && d >= 0.0)
            {
                return Err(fail(format!(
                    "{field} = {d}: a diameter must be finite and non-negative"
                )));
            }
        }
        // A shape parameter belongs to its shape alone.
        for (field, value, owner) in [
            ("ogive_radius_m", &s.ogive_radius_m, "secant_ogive"),
            ("exponent", &s.exponent, "power_law"),
        ] {
            if let Some(v) = value
                && s.kind != owner
            {
                return Err(bad(
                    source,
                    line_of(v.span().start),
                    k,
                    format!("{field} belongs to a `{owner}` nose, not to `{}`", s.kind),
                ));
            }
        }
        // The shape's parameter and its line.
        let required = |field: &str, value: &Option<toml::Spanned<f64>>| match value {
            Some(v) => Ok((*v.get_ref(), line_of(v.span().start))),
            None => Err(fail(format!("a `{}` nose needs {field}", s.kind))),
        };
        let (nose, parameter_line) = match s.kind.as_str() {
            "cone" => (Some(NoseShape::Cone), line),
            "tangent_ogive" => (Some(NoseShape::TangentOgive), line),
            "von_karman" => (Some(NoseShape::VonKarman), line),
            "secant_ogive" => {
                let (ogive_radius_m, l) = required("ogive_radius_m", &s.ogive_radius_m)?;
                (Some(NoseShape::SecantOgive { ogive_radius_m }), l)
            }
            "power_law" => {
                let (exponent, l) = required("exponent", &s.exponent)?;
                (Some(NoseShape::PowerLaw { exponent }), l)
            }
            _ => (None, line),
        };
        let fore = if k == 0 {
            s.diameter_fore_m.unwrap_or(0.0)
        } else {
            match s.diameter_fore_m {
                Some(d) if d.to_bits() != d_prev.to_bits() => {
                    return Err(fail(format!(
                        "diameter_fore_m = {d} m does not join the previous segment, which ends at {d_prev} m"
                    )));
                }
                _ => d_prev,
            }
        };
        let kind = match (k, nose, s.kind.as_str()) {
            (0, Some(shape), _) => SectionKind::Nose(shape),
            (0, None, other) => {
                return Err(fail(format!(
                    "the first segment is the nose: kind `{other}` must be one of cone, tangent_ogive, von_karman, secant_ogive, power_law{}",
                    if NOT_MODELLED.contains(&other) {
                        " (that shape is not in lvmdo's aerodynamic model)"
                    } else {
                        ""
                    }
                )));
            }
            (_, Some(_), other) => {
                return Err(fail(format!(
                    "`{other}` is a nose shape: only the first segment is a nose"
                )));
            }
            (_, None, "cylinder") => {
                if s.diameter_m.to_bits() != fore.to_bits() {
                    return Err(fail(format!(
                        "a cylinder keeps its diameter: diameter_m = {} m against {fore} m at its fore end",
                        s.diameter_m
                    )));
                }
                SectionKind::Cylinder
            }
            (_, None, "boattail") if s.diameter_m < fore => SectionKind::Frustum,
            (_, None, "flare") if s.diameter_m > fore => SectionKind::Frustum,
            (_, None, w @ ("boattail" | "flare")) => {
                return Err(fail(format!(
                    "a {w} must {} from {fore} m, but diameter_m = {} m",
                    if w == "boattail" { "narrow" } else { "widen" },
                    s.diameter_m
                )));
            }
            (_, None, other) => {
                return Err(fail(format!(
                    "unknown kind `{other}`; expected one of {}",
                    KINDS.join(", ")
                )));
            }
        };
        if k == 0 && s.diameter_m <= fore {
            return Err(fail(format!(
                "the nose must widen from its tip ({fore} m) to diameter_m = {} m",
                s.diameter_m
            )));
        }
        if let SectionKind::Nose(shape) = kind {
            body::check_nose_shape(source, shape, s.length_m, fore, s.diameter_m).map_err(|e| match e {
                AeroError::InvalidNose { why, .. } => bad(source, parameter_line, k, why),
                other => fail(other.to_string()),
            })?;
        }
        sections.push(BodySection {
            kind,
            x_start_m: x,
            length_m: s.length_m,
            diameter_fore_m: fore,
            diameter_aft_m: s.diameter_m,
        });
        x += s.length_m;
        d_prev = s.diameter_m;
    }
    let outline = BodyOutline { sections };
    outline
        .validate()
        .map_err(|e| AeroError::BodyFile(format!("{source}: {e}")))?;
    let cg = f.cg_from_nose_m.unwrap_or(0.5 * outline.length_m());
    if !(cg.is_finite() && cg >= 0.0 && cg <= outline.length_m()) {
        return Err(AeroError::BodyFile(format!(
            "{source}: cg_from_nose_m = {cg} must lie on the body (0 to {} m)",
            outline.length_m()
        )));
    }
    let exit = f.nozzle_exit_area_m2.unwrap_or(0.0);
    let base_area = std::f64::consts::PI * outline.base_diameter_m().powi(2) / 4.0;
    if !(exit.is_finite() && exit >= 0.0 && exit <= base_area) {
        return Err(AeroError::BodyFile(format!(
            "{source}: nozzle_exit_area_m2 = {exit} must be non-negative and fit in the base ({base_area} m²)"
        )));
    }
    Ok(ConfigurationInput {
        name: f.name.unwrap_or_else(|| "body".to_string()),
        outline,
        cg_from_nose_m: cg,
        nozzle_exit_area_m2: exit,
    })
}

/// The body file of `input` (the inverse of [`from_toml`], bit for bit:
/// every number in its shortest exact decimal form).
pub fn to_toml(input: &ConfigurationInput) -> String {
    let mut s = format!(
        "name = {:?}\ncg_from_nose_m = {:?}\nnozzle_exit_area_m2 = {:?}\n",
        input.name, input.cg_from_nose_m, input.nozzle_exit_area_m2
    );
    for sec in &input.outline.sections {
        let kind = match sec.kind {
            SectionKind::Nose(NoseShape::Cone) => "cone",
            SectionKind::Nose(NoseShape::TangentOgive) => "tangent_ogive",
            SectionKind::Nose(NoseShape::VonKarman) => "von_karman",
            SectionKind::Nose(NoseShape::SecantOgive { .. }) => "secant_ogive",
            SectionKind::Nose(NoseShape::PowerLaw { .. }) => "power_law",
            SectionKind::Cylinder => "cylinder",
            SectionKind::Frustum if sec.diameter_aft_m < sec.diameter_fore_m => "boattail",
            SectionKind::Frustum => "flare",
        };
        s += &format!(
            "\n[[segments]]\nkind = \"{kind}\"\nlength_m = {:?}\ndiameter_m = {:?}\n",
            sec.length_m, sec.diameter_aft_m
        );
        if matches!(sec.kind, SectionKind::Nose(_)) && sec.diameter_fore_m > 0.0 {
            s += &format!("diameter_fore_m = {:?}\n", sec.diameter_fore_m);
        }
        match sec.kind {
            SectionKind::Nose(NoseShape::SecantOgive { ogive_radius_m }) => {
                s += &format!("ogive_radius_m = {ogive_radius_m:?}\n");
            }
            SectionKind::Nose(NoseShape::PowerLaw { exponent }) => {
                s += &format!("exponent = {exponent:?}\n");
            }
            _ => {}
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    const OGIVE_CYLINDER: &str = "name = \"oc\"\ncg_from_nose_m = 0.5\n\n[[segments]]\nkind = \"tangent_ogive\"\nlength_m = 0.3\ndiameter_m = 0.1\n\n[[segments]]\nkind = \"cylinder\"\nlength_m = 0.7\ndiameter_m = 0.1\n\n[[segments]]\nkind = \"boattail\"\nlength_m = 0.05\ndiameter_m = 0.08\n";

    #[test]
    fn a_body_file_becomes_a_contiguous_outline() {
        let c = from_toml(OGIVE_CYLINDER, "oc.toml").unwrap();
        let s = &c.outline.sections;
        assert_eq!(s.len(), 3);
        assert_eq!(s[1].x_start_m.to_bits(), 0.3f64.to_bits());
        assert_eq!(s[2].diameter_fore_m.to_bits(), 0.1f64.to_bits());
        assert_eq!(s[2].kind, SectionKind::Frustum);
        assert!((c.outline.length_m() - 1.05).abs() < 1e-12);
        // And back, bit for bit.
        let again = from_toml(&to_toml(&c), "again").unwrap();
        assert_eq!(again, c);
    }

    #[test]
    fn bad_segments_name_their_line() {
        let err = |text: &str| from_toml(text, "b.toml").unwrap_err().to_string();
        let e = err(&OGIVE_CYLINDER.replace(
            "length_m = 0.7\ndiameter_m = 0.1",
            "length_m = 0.7\ndiameter_m = 0.1\ndiameter_fore_m = 0.12",
        ));
        assert!(
            e.contains("line 9") && e.contains("segments[1]") && e.contains("does not join"),
            "{e}"
        );
        let e = err(&OGIVE_CYLINDER.replace("diameter_m = 0.08", "diameter_m = -0.08"));
        assert!(e.contains("segments[2]") && e.contains("non-negative"), "{e}");
        let e = err(&OGIVE_CYLINDER.replace("diameter_m = 0.08", "diameter_m = 0.12"));
        assert!(e.contains("boattail must narrow"), "{e}");
        let e = err(&OGIVE_CYLINDER.replace("tangent_ogive", "spherical_blunt"));
        assert!(
            e.contains("line 4") && e.contains("not in lvmdo's aerodynamic model"),
            "{e}"
        );
        let e = err(&OGIVE_CYLINDER.replace("tangent_ogive", "secant_ogive"));
        assert!(e.contains("line 4") && e.contains("needs ogive_radius_m"), "{e}");
        let e = err(&OGIVE_CYLINDER.replace("length_m = 0.3", "length_m = 0.03"));
        assert!(
            e.contains("segments[0]")
                && e.contains("length_m = 0.03 m")
                && e.contains("bulges ahead of its tip"),
            "{e}"
        );
        let e = err(&OGIVE_CYLINDER.replace("kind = \"cylinder\"", "kind = \"cone\""));
        assert!(e.contains("only the first segment is a nose"), "{e}");
        let e = err(&OGIVE_CYLINDER.replace("cg_from_nose_m = 0.5", "cg_from_nose_m = 5.0"));
        assert!(e.contains("must lie on the body"), "{e}");
    }

    #[test]
    fn secant_ogive_and_power_law_noses() {
        let with = |kind: &str, extra: &str| {
            OGIVE_CYLINDER.replace(
                "kind = \"tangent_ogive\"\nlength_m = 0.3\ndiameter_m = 0.1\n",
                &format!("kind = \"{kind}\"\nlength_m = 0.3\ndiameter_m = 0.1\n{extra}"),
            )
        };
        let err = |text: &str| from_toml(text, "n.toml").unwrap_err().to_string();
        // The tangent radius of l = 0.3 m, h = 0.05 m: (0.09 + 0.0025)/0.1.
        let tangent = from_toml(OGIVE_CYLINDER, "t").unwrap();
        let secant = from_toml(&with("secant_ogive", "ogive_radius_m = 0.925\n"), "s").unwrap();
        let (gt, gs) = (
            crate::BodyGeometry::new("t", &tangent.outline).unwrap(),
            crate::BodyGeometry::new("s", &secant.outline).unwrap(),
        );
        assert_eq!(gt.slices.len(), gs.slices.len());
        for (a, b) in gt.slices.iter().zip(&gs.slices) {
            for (u, v) in [
                (a.x_fore_m, b.x_fore_m),
                (a.x_aft_m, b.x_aft_m),
                (a.r_aft_m, b.r_aft_m),
            ] {
                assert!((u - v).abs() <= 1e-12, "{a:?} {b:?}");
            }
        }
        // The rest of the body follows the nose where it did.
        assert_eq!(
            secant.outline.length_m().to_bits(),
            tangent.outline.length_m().to_bits()
        );
        // Each nose is one section carrying its parameter, written back
        // with it and read again bit for bit (a blunt x^(1/2) tip, a
        // meplat, a parameter with no short decimal form).
        let bits = |c: &ConfigurationInput| -> Vec<[u64; 5]> {
            let parameter = |k: SectionKind| match k {
                SectionKind::Nose(NoseShape::SecantOgive { ogive_radius_m }) => ogive_radius_m.to_bits(),
                SectionKind::Nose(NoseShape::PowerLaw { exponent }) => exponent.to_bits(),
                _ => 0,
            };
            c.outline
                .sections
                .iter()
                .map(|s| {
                    [
                        parameter(s.kind),
                        s.x_start_m.to_bits(),
                        s.length_m.to_bits(),
                        s.diameter_fore_m.to_bits(),
                        s.diameter_aft_m.to_bits(),
                    ]
                })
                .collect()
        };
        for (text, kind, shape) in [
            (
                with("power_law", "exponent = 0.75\n"),
                "power_law",
                NoseShape::PowerLaw { exponent: 0.75 },
            ),
            (
                with("power_law", "exponent = 0.5\n").replace("length_m = 0.3", "length_m = 0.075"),
                "power_law",
                NoseShape::PowerLaw { exponent: 0.5 },
            ),
            (
                with(
                    "power_law",
                    "exponent = 0.3333333333333333\ndiameter_fore_m = 0.02\n",
                ),
                "power_law",
                NoseShape::PowerLaw { exponent: 1.0 / 3.0 },
            ),
            (
                with("secant_ogive", "ogive_radius_m = 2.0\n"),
                "secant_ogive",
                NoseShape::SecantOgive { ogive_radius_m: 2.0 },
            ),
            (
                with("secant_ogive", "ogive_radius_m = 0.925\n"),
                "secant_ogive",
                NoseShape::SecantOgive {
                    ogive_radius_m: 0.925,
                },
            ),
        ] {
            let c = from_toml(&text, "p").unwrap();
            assert_eq!(c.outline.sections.len(), 3, "{text}");
            assert_eq!(c.outline.sections[0].kind, SectionKind::Nose(shape));
            let written = to_toml(&c);
            assert!(written.contains(&format!("kind = \"{kind}\"\n")), "{written}");
            let again = from_toml(&written, "again").unwrap();
            assert_eq!(bits(&again), bits(&c), "{written}");
            assert_eq!(again, c);
            // nose_length_m is the whole nose.
            let g = crate::BodyGeometry::new("p", &c.outline).unwrap();
            assert_eq!(
                g.nose_length_m.to_bits(),
                c.outline.sections[0].length_m.to_bits()
            );
        }
        // Errors name the parameter's own line (line 8, after the nose's
        // kind, length and diameter).
        let e = err(&with("secant_ogive", "ogive_radius_m = 0.9\n"));
        assert!(
            e.contains("line 8") && e.contains("ogive_radius_m = 0.9 m") && e.contains("from 0.92"),
            "{e}"
        );
        let e = err(&with("power_law", "exponent = 1.5\n"));
        assert!(e.contains("line 8") && e.contains("(0, 1]"), "{e}");
        let e = err(&with("power_law", "exponent = 0.0\n"));
        assert!(e.contains("line 8") && e.contains("exponent = 0"), "{e}");
        let e = err(&with("power_law", ""));
        assert!(e.contains("line 4") && e.contains("needs exponent"), "{e}");
        let e = err(&with("tangent_ogive", "exponent = 0.5\n"));
        assert!(
            e.contains("line 8") && e.contains("belongs to a `power_law` nose"),
            "{e}"
        );
    }
}
