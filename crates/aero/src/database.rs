//! The table builder: one `lvmdo_bus::aero::AeroTable` per flight
//! configuration over a non-uniform Mach grid (denser through the transonic
//! range) and a uniform total-angle-of-attack grid, and the discipline's
//! [`Subsystem`] implementation.
//!
//! Table conventions (those of the bus): reference area = the largest
//! cross-section of the configuration, reference length = its largest
//! diameter, static moments about the nose tip
//! (`moment_reference_from_nose_m = 0`); transfer them to the current CG with
//! `AeroCoefficients::transferred`. The pitch-damping derivative, which does
//! not transfer by a lever arm, is computed about the configuration's CG
//! station given in the input.
//!
//! Altitude–Mach assumption: the table has no altitude dimension; the
//! Reynolds number of each Mach number is that of the nominal ascent in
//! `crates/aero/data/correlations.toml` (US 1976 atmosphere at the ascent's
//! altitude for that Mach number).

use lvmdo_bus::Subsystem;
use lvmdo_bus::aero::{AeroDatabase, AeroNode, AeroTable};
use lvmdo_bus::geometry::BodyOutline;
use lvmdo_bus::mass::MassProperties;
use lvmdo_bus::propulsion::PropulsionOutput;

use crate::base::base_axial_coefficient;
use crate::body::BodyGeometry;
use crate::correlations::Correlations;
use crate::damping::{DampingIntegrals, pitch_damping, roll_damping};
use crate::error::{AeroError, AeroResult};
use crate::friction::{
    compressibility_factor, friction_axial_coefficient, reynolds_per_metre, turbulent_flat_plate_cf,
};
use crate::normal_force::{SlenderBodySums, normal_force_and_moment, potential_sums, shock_expansion_region};
use crate::pressure::pressure_axial_coefficient;

/// Default Mach grid of the tables: 36 points from 0 to 50, every 0.05
/// from 0.8 to 1.2.
pub const DEFAULT_MACH_GRID: [f64; 36] = [
    0.0, 0.2, 0.4, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 1.0, 1.05, 1.1, 1.15, 1.2, 1.3, 1.4, 1.5, 1.75, 2.0, 2.5,
    3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 50.0,
];

/// The grid of the tables.
#[derive(Debug, Clone, PartialEq)]
pub struct TableGrid {
    /// Mach numbers, strictly increasing, from 0.
    pub mach: Vec<f64>,
    /// Largest total angle of attack, rad. Default 30°: alpha and beta each
    /// in [−20°, 20°] combine into alpha_t = acos(cos alpha cos beta) up to
    /// 27.9°, which the table then covers without clamping.
    pub alpha_total_max_rad: f64,
    /// Number of uniform alpha_t points from 0 (default 16: every 2°).
    pub n_alpha: usize,
}

impl Default for TableGrid {
    fn default() -> Self {
        Self {
            mach: DEFAULT_MACH_GRID.to_vec(),
            alpha_total_max_rad: 30f64.to_radians(),
            n_alpha: 16,
        }
    }
}

/// What aerodynamics needs of one flight configuration (Table 3:
/// propulsion/structure → aerodynamics).
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigurationInput {
    /// Configuration name (as in `MassProperties`).
    pub name: String,
    /// Outer mold line.
    pub outline: BodyOutline,
    /// CG station from the nose tip, m (the pivot of the damping
    /// derivatives).
    pub cg_from_nose_m: f64,
    /// Nozzle exit area of the burning stage, m² (0 if none burns); it takes
    /// part of the base power on.
    pub nozzle_exit_area_m2: f64,
}

/// The discipline's input: every flight configuration in flight order.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroInput {
    /// Configurations in the order of `MassProperties::configurations`.
    pub configurations: Vec<ConfigurationInput>,
}

impl AeroInput {
    /// Assemble the input from the structure and propulsion records: each
    /// configuration's outline, its CG at ignition of its burning stage (or
    /// its only state) and the exit area of its burning stage.
    pub fn from_records(mass: &MassProperties, propulsion: &PropulsionOutput) -> Self {
        Self {
            configurations: mass
                .configurations
                .iter()
                .map(|c| ConfigurationInput {
                    name: c.name.clone(),
                    outline: c.outline.clone(),
                    cg_from_nose_m: c.samples.first().map(|s| s.cg_from_nose_m).unwrap_or(f64::NAN),
                    nozzle_exit_area_m2: c
                        .burning_stage
                        .and_then(|k| propulsion.stages.get(k))
                        .map(|s| s.exit_area_m2)
                        .unwrap_or(0.0),
                })
                .collect(),
        }
    }
}

/// All coefficients of a body at one flight condition, by component
/// (reference area and length of the body; moments about the nose tip,
/// damping about the pivot given).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyCoefficients {
    /// Skin-friction axial force (including the subsonic form factor).
    pub ca_friction: f64,
    /// Pressure (wave) axial force of nose, flares, boattails and meplat.
    pub ca_pressure: f64,
    /// Base axial force, motor off.
    pub ca_base_power_off: f64,
    /// Base axial force, motor burning.
    pub ca_base_power_on: f64,
    /// Total axial force, power off, at the given incidence.
    pub ca_power_off: f64,
    /// Total axial force, power on, at the given incidence.
    pub ca_power_on: f64,
    /// Normal force in the alpha_t plane.
    pub cn: f64,
    /// Pitching moment about the nose tip (positive nose into the wind).
    pub cm: f64,
    /// Pitch damping about the pivot.
    pub cmq: f64,
    /// Roll damping.
    pub clp: f64,
}

/// A body prepared for prediction: geometry, slender-body sums and the
/// damping integrals about its CG.
#[derive(Debug, Clone, PartialEq)]
pub struct PreparedBody {
    /// Sliced geometry.
    pub geometry: BodyGeometry,
    /// Slender-body sums.
    pub sums: SlenderBodySums,
    /// Damping integrals about the CG.
    pub damping: DampingIntegrals,
    /// Nozzle exit area (power on), m².
    pub nozzle_exit_area_m2: f64,
}

impl PreparedBody {
    /// Validate a configuration and prepare its body.
    pub fn new(config: &ConfigurationInput) -> AeroResult<Self> {
        let geometry = BodyGeometry::new(&config.name, &config.outline)?;
        if !config.cg_from_nose_m.is_finite() {
            return Err(AeroError::InvalidInput {
                field: "cg_from_nose_m",
                value: config.cg_from_nose_m,
                why: "must be finite",
            });
        }
        let ae = config.nozzle_exit_area_m2;
        if !(ae.is_finite() && ae >= 0.0) || ae > geometry.base_area_m2 * (1.0 + 1e-9) {
            return Err(AeroError::InvalidInput {
                field: "nozzle_exit_area_m2",
                value: ae,
                why: "must be finite, non-negative and no larger than the base area",
            });
        }
        let sums = SlenderBodySums::new(&geometry);
        let damping = DampingIntegrals::new(&geometry, config.cg_from_nose_m);
        Ok(Self {
            geometry,
            sums,
            damping,
            nozzle_exit_area_m2: ae,
        })
    }
}

/// Zero-incidence axial terms of a body at one Mach number.
#[derive(Debug, Clone, Copy, PartialEq)]
struct AxialTerms {
    friction: f64,
    pressure: f64,
    base_off: f64,
    base_on: f64,
    cf: f64,
    /// Potential-flow sums in effect at this Mach number.
    potential: SlenderBodySums,
}

fn axial_terms(body: &PreparedBody, mach: f64, reynolds: f64, c: &Correlations) -> AxialTerms {
    let g = &body.geometry;
    let re = reynolds.clamp(c.ascent.reynolds_min, c.ascent.reynolds_max);
    let region = shock_expansion_region(g, mach, c);
    AxialTerms {
        friction: friction_axial_coefficient(
            mach,
            re,
            c.ascent.reynolds_min,
            c.ascent.reynolds_max,
            g.wetted_area_m2,
            g.reference_area_m2,
            g.fineness_ratio(),
            &c.regimes,
        ),
        pressure: pressure_axial_coefficient(g, mach, c.gamma, &c.regimes, &c.boattail, region.as_ref()),
        base_off: base_axial_coefficient(mach, g.base_area_m2, 0.0, g.reference_area_m2, c.gamma),
        base_on: base_axial_coefficient(
            mach,
            g.base_area_m2,
            body.nozzle_exit_area_m2,
            g.reference_area_m2,
            c.gamma,
        ),
        cf: turbulent_flat_plate_cf(re) * compressibility_factor(mach),
        potential: potential_sums(g, &body.sums, region.as_ref()),
    }
}

fn combine(
    body: &PreparedBody,
    ax: &AxialTerms,
    mach: f64,
    alpha_t: f64,
    c: &Correlations,
) -> BodyCoefficients {
    let g = &body.geometry;
    // Axial force scales with the axial component of the dynamic pressure,
    // cos² alpha (Jorgensen, NASA TR R-474, eq. 3).
    let k = alpha_t.cos().powi(2);
    let (cn, cm) = normal_force_and_moment(g, &ax.potential, mach, alpha_t, c);
    let eta_cdc = c.eta.at(g.fineness_ratio()) * c.crossflow_cd.at(mach * alpha_t.sin().abs());
    let forebody = ax.friction + ax.pressure;
    BodyCoefficients {
        ca_friction: ax.friction,
        ca_pressure: ax.pressure,
        ca_base_power_off: ax.base_off,
        ca_base_power_on: ax.base_on,
        ca_power_off: k * (forebody + ax.base_off),
        ca_power_on: k * (forebody + ax.base_on),
        cn,
        cm,
        cmq: pitch_damping(
            &body.damping,
            eta_cdc,
            alpha_t,
            g.reference_area_m2,
            g.max_diameter_m,
        ),
        clp: roll_damping(&body.damping, ax.cf, g.reference_area_m2, g.max_diameter_m),
    }
}

fn check_condition(mach: f64, alpha_total_rad: f64, reynolds: f64) -> AeroResult<()> {
    if !(mach.is_finite() && mach >= 0.0) {
        return Err(AeroError::InvalidInput {
            field: "mach",
            value: mach,
            why: "must be finite and non-negative",
        });
    }
    if !alpha_total_rad.is_finite() || !(0.0..=std::f64::consts::PI).contains(&alpha_total_rad) {
        return Err(AeroError::InvalidInput {
            field: "alpha_total_rad",
            value: alpha_total_rad,
            why: "must lie in [0, pi]",
        });
    }
    if !crate::body::positive_finite(reynolds) {
        return Err(AeroError::InvalidInput {
            field: "reynolds",
            value: reynolds,
            why: "must be positive and finite",
        });
    }
    Ok(())
}

/// Predict every coefficient of a prepared body at one flight condition
/// (Mach, total angle of attack, length Reynolds number), by component.
pub fn predict(
    body: &PreparedBody,
    mach: f64,
    alpha_total_rad: f64,
    reynolds: f64,
    correlations: &Correlations,
) -> AeroResult<BodyCoefficients> {
    check_condition(mach, alpha_total_rad, reynolds)?;
    let ax = axial_terms(body, mach, reynolds, correlations);
    Ok(combine(body, &ax, mach, alpha_total_rad, correlations))
}

/// The aerodynamics discipline: correlations, grid and the unit Reynolds
/// number of each grid Mach number, set up once and shared by all designs.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroModel {
    correlations: Correlations,
    grid: TableGrid,
    reynolds_per_metre: Vec<f64>,
}

impl AeroModel {
    /// The model with the embedded correlations and the default grid.
    pub fn new() -> AeroResult<Self> {
        Self::with(Correlations::embedded()?, TableGrid::default())
    }

    /// The model with given correlations and grid (checked).
    pub fn with(correlations: Correlations, grid: TableGrid) -> AeroResult<Self> {
        if !lvmdo_bus::interp::is_strictly_increasing(&grid.mach) || grid.mach[0] < 0.0 {
            return Err(AeroError::InvalidInput {
                field: "grid.mach",
                value: grid.mach.first().copied().unwrap_or(f64::NAN),
                why: "needs two or more strictly increasing non-negative Mach numbers",
            });
        }
        let amax = grid.alpha_total_max_rad;
        if !(amax > 0.0 && amax <= std::f64::consts::PI) {
            return Err(AeroError::InvalidInput {
                field: "grid.alpha_total_max_rad",
                value: amax,
                why: "must lie in (0, pi]",
            });
        }
        if grid.n_alpha < 2 {
            return Err(AeroError::InvalidInput {
                field: "grid.n_alpha",
                value: grid.n_alpha as f64,
                why: "needs two or more points",
            });
        }
        let reynolds_per_metre = grid
            .mach
            .iter()
            .map(|&m| reynolds_per_metre(&correlations.ascent, m))
            .collect::<Vec<_>>();
        if let Some((i, &v)) = reynolds_per_metre
            .iter()
            .enumerate()
            .find(|(_, v)| !(**v > 0.0 && v.is_finite()))
        {
            return Err(AeroError::InvalidInput {
                field: "ascent Reynolds number",
                value: grid.mach[i].max(v),
                why: "the nominal ascent gives no usable Reynolds number at this Mach number",
            });
        }
        Ok(Self {
            correlations,
            grid,
            reynolds_per_metre,
        })
    }

    /// The correlations in use.
    pub fn correlations(&self) -> &Correlations {
        &self.correlations
    }

    /// The table grid in use.
    pub fn grid(&self) -> &TableGrid {
        &self.grid
    }

    /// The coefficient table of one configuration.
    pub fn table(&self, config: &ConfigurationInput) -> AeroResult<AeroTable> {
        let body = PreparedBody::new(config)?;
        let c = &self.correlations;
        let na = self.grid.n_alpha;
        let da = self.grid.alpha_total_max_rad / (na - 1) as f64;
        let mut nodes = Vec::with_capacity(self.grid.mach.len() * na);
        for (&mach, &re_m) in self.grid.mach.iter().zip(&self.reynolds_per_metre) {
            let ax = axial_terms(&body, mach, re_m * body.geometry.length_m, c);
            for j in 0..na {
                let a = da * j as f64;
                let k = combine(&body, &ax, mach, a, c);
                let node = AeroNode {
                    ca_power_off: k.ca_power_off,
                    ca_power_on: k.ca_power_on,
                    cn: k.cn,
                    cm: k.cm,
                    cmq: k.cmq,
                    clp: k.clp,
                };
                for (name, v) in [
                    ("ca_power_off", node.ca_power_off),
                    ("ca_power_on", node.ca_power_on),
                    ("cn", node.cn),
                    ("cm", node.cm),
                    ("cmq", node.cmq),
                    ("clp", node.clp),
                ] {
                    if !v.is_finite() {
                        return Err(AeroError::NonFinite {
                            configuration: config.name.clone(),
                            coefficient: name,
                            mach,
                            alpha_total_rad: a,
                        });
                    }
                }
                nodes.push(node);
            }
        }
        let table = AeroTable {
            name: config.name.clone(),
            reference_area_m2: body.geometry.reference_area_m2,
            reference_length_m: body.geometry.max_diameter_m,
            moment_reference_from_nose_m: 0.0,
            mach: self.grid.mach.clone(),
            alpha_total_max_rad: self.grid.alpha_total_max_rad,
            n_alpha: na,
            nodes,
        };
        table.validate()?;
        Ok(table)
    }

    /// Tables of every configuration, in order.
    pub fn database(&self, input: &AeroInput) -> AeroResult<AeroDatabase> {
        Ok(AeroDatabase {
            configurations: input
                .configurations
                .iter()
                .map(|c| self.table(c))
                .collect::<AeroResult<Vec<_>>>()?,
        })
    }
}

impl Subsystem for AeroModel {
    type Input = AeroInput;
    type Output = AeroDatabase;
    type Error = AeroError;

    fn name(&self) -> &'static str {
        "aerodynamics"
    }

    fn evaluate(&self, input: &AeroInput) -> AeroResult<AeroDatabase> {
        self.database(input)
    }
}

/// Centre-of-pressure station from the nose tip, m, of a table at (Mach,
/// alpha_t): `x_ref − L_ref Cm / CN` in the alpha_t plane. At alpha_t → 0 it
/// returns the small-incidence limit. `None` if the normal force vanishes.
pub fn center_of_pressure_from_nose_m(table: &AeroTable, mach: f64, alpha_total_rad: f64) -> Option<f64> {
    let a = alpha_total_rad.abs().max(1e-6);
    let n = table.node(mach, a);
    if n.cn.abs() < 1e-12 || !n.cn.is_finite() {
        return None;
    }
    Some(table.moment_reference_from_nose_m - table.reference_length_m * n.cm / n.cn)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::fixtures::section;
    use crate::pressure::stagnation_pressure_coefficient;
    use approx::assert_relative_eq;
    use lvmdo_bus::geometry::{NoseShape, SectionKind};

    /// A three-stage-like body: ogive nose, cylinder, flare, cylinder.
    fn stack() -> ConfigurationInput {
        ConfigurationInput {
            name: "stack".into(),
            outline: BodyOutline {
                sections: vec![
                    section(SectionKind::Nose(NoseShape::TangentOgive), 0.0, 2.0, 0.0, 1.28),
                    section(SectionKind::Cylinder, 2.0, 7.0, 1.28, 1.28),
                    section(SectionKind::Frustum, 9.0, 0.6, 1.28, 1.67),
                    section(SectionKind::Cylinder, 9.6, 7.0, 1.67, 1.67),
                ],
            },
            cg_from_nose_m: 11.0,
            nozzle_exit_area_m2: 0.8,
        }
    }

    fn cone(half_angle_deg: f64, length: f64) -> ConfigurationInput {
        let d = 2.0 * length * half_angle_deg.to_radians().tan();
        ConfigurationInput {
            name: "cone".into(),
            outline: BodyOutline {
                sections: vec![section(SectionKind::Nose(NoseShape::Cone), 0.0, length, 0.0, d)],
            },
            cg_from_nose_m: 0.7 * length,
            nozzle_exit_area_m2: 0.0,
        }
    }

    #[test]
    fn slender_body_normal_force_slope_is_two() {
        // Slender-body theory: dCN/dalpha → 2 per radian on the base area
        // (here the largest section) at small incidence, at subsonic and
        // transonic Mach numbers (below the supersonic start).
        let m = AeroModel::new().unwrap();
        let body = PreparedBody::new(&stack()).unwrap();
        for mach in [0.3, 0.9, 1.15] {
            let a = 1e-7;
            let k = predict(&body, mach, a, 1e7, m.correlations()).unwrap();
            assert_relative_eq!(k.cn / a, 2.0, max_relative = 1e-4);
        }
    }

    #[test]
    fn supersonic_afterbody_adds_lift_aft() {
        // At supersonic speed the cylinder behind the nose carries lift
        // (NACA TN 3527 Table II: ogive-cylinders 2.6-3.3 per rad against
        // 2 for slender-body theory), and its centre of pressure moves aft.
        // Fineness-3 ogive on 7 calibres (no flare, so that the CP shift is
        // the afterbody's).
        let m = AeroModel::new().unwrap();
        let mut cfg = stack();
        cfg.outline.sections = vec![
            section(SectionKind::Nose(NoseShape::TangentOgive), 0.0, 3.0, 0.0, 1.0),
            section(SectionKind::Cylinder, 3.0, 7.0, 1.0, 1.0),
        ];
        cfg.nozzle_exit_area_m2 = 0.0;
        let body = PreparedBody::new(&cfg).unwrap();
        let a = 1e-6;
        let sub = predict(&body, 0.5, a, 1e7, m.correlations()).unwrap();
        for mach in [2.0, 3.0, 6.0] {
            let k = predict(&body, mach, a, 1e7, m.correlations()).unwrap();
            // Measured 3.2-3.3 for f3 + 6 cal at M 3-5 (TN 3527 Table II).
            assert!(k.cn / a > 2.2 && k.cn / a < 4.0, "M {mach}: {}", k.cn / a);
            assert!(-k.cm / k.cn > -sub.cm / sub.cn, "M {mach}: CP moves aft");
        }
    }

    #[test]
    fn lookup_symmetries_on_a_generated_table() {
        let m = AeroModel::new().unwrap();
        let t = m.table(&stack()).unwrap();
        for mach in [0.5, 1.02, 3.3, 12.0] {
            for deg in [1.0f64, 4.5, 13.0] {
                let a = deg.to_radians();
                let p = t.coefficients(mach, a, 0.0, false);
                let n = t.coefficients(mach, -a, 0.0, false);
                // CN(−alpha) = −CN(alpha), Cm odd, CA even.
                assert_relative_eq!(n.cz, -p.cz, max_relative = 1e-12);
                assert_relative_eq!(n.cm, -p.cm, max_relative = 1e-12);
                assert_relative_eq!(n.cx, p.cx, max_relative = 1e-12);
                // Pure sideslip gives the same magnitudes in the yaw plane.
                let y = t.coefficients(mach, 0.0, a, false);
                assert_relative_eq!(y.cy, p.cz, max_relative = 1e-9);
                assert_relative_eq!(y.cn, -p.cm, max_relative = 1e-9);
                // Restoring about a CG ahead of the CP (the slender-body CP of
                // this finless stack is near 4.4 m: nose plus flare).
                let at_cg = p.transferred(t.moment_reference_from_nose_m, 2.5, t.reference_length_m);
                assert!(at_cg.cm < 0.0, "statically stable about a forward CG at M {mach}");
            }
        }
        // Power on never exceeds power off.
        assert!(t.nodes.iter().all(|n| n.ca_power_on <= n.ca_power_off));
    }

    #[test]
    fn combined_alpha_and_beta_corner_is_inside_the_table() {
        // alpha = beta = 20°: alpha_t = acos(cos² 20°) = 27.9° (spherical
        // trigonometry), inside the 30° table, so the normal force keeps
        // growing instead of being clamped at 20°.
        let m = AeroModel::new().unwrap();
        let t = m.table(&stack()).unwrap();
        let a = 20f64.to_radians();
        let corner = t.coefficients(2.0, a, a, false);
        assert_relative_eq!(
            corner.alpha_total_rad,
            (a.cos() * a.cos()).acos(),
            max_relative = 1e-12
        );
        let plane = t.coefficients(2.0, a, 0.0, false);
        assert!(corner.cy.hypot(corner.cz) > -plane.cz);
    }

    #[test]
    fn continuous_across_regime_boundaries() {
        // Every component changes by less than 2 % across each regime
        // boundary (evaluated 1e-6 either side).
        let m = AeroModel::new().unwrap();
        let c = m.correlations();
        let body = PreparedBody::new(&stack()).unwrap();
        let r = c.regimes;
        let vacuum_base = 2.0 / (c.gamma * 0.25);
        for mb in [
            r.transonic_start_mach,
            1.0,
            r.supersonic_start_mach,
            r.hypersonic_start_mach,
            r.hypersonic_full_mach,
            vacuum_base,
        ] {
            for a in [0.0, 0.1, 0.3] {
                let lo = predict(&body, mb - 1e-6, a, 1e7, c).unwrap();
                let hi = predict(&body, mb + 1e-6, a, 1e7, c).unwrap();
                for (x, y) in [
                    (lo.ca_power_off, hi.ca_power_off),
                    (lo.ca_power_on, hi.ca_power_on),
                    (lo.cn, hi.cn),
                    (lo.cm, hi.cm),
                    (lo.cmq, hi.cmq),
                ] {
                    assert!(
                        (x - y).abs() <= 0.02 * x.abs().max(1e-3),
                        "jump at M {mb}: {x} vs {y}"
                    );
                }
            }
        }
    }

    #[test]
    fn cone_at_mach_20_is_newtonian() {
        // Modified Newtonian theory (Lees 1955): a sharp cone's pressure
        // axial force on its base area is Cp_max sin² theta, Cp_max from the
        // Rayleigh pitot formula (closed form). The total CA (with friction
        // and base) must be within 5 % of it.
        let m = AeroModel::new().unwrap();
        let cfg = cone(20.0, 1.0);
        let t = m.table(&cfg).unwrap();
        let newton = stagnation_pressure_coefficient(20.0, 1.4) * 20f64.to_radians().sin().powi(2);
        let body = PreparedBody::new(&cfg).unwrap();
        let k = predict(&body, 20.0, 0.0, 1e6, m.correlations()).unwrap();
        assert_relative_eq!(k.ca_pressure, newton, max_relative = 1e-9);
        let ca = -t.coefficients(20.0, 0.0, 0.0, false).cx;
        assert_relative_eq!(ca, newton, max_relative = 0.05);
    }

    #[test]
    fn moment_transfer_matches_centre_of_pressure() {
        // About the centre of pressure the pitching moment vanishes.
        let m = AeroModel::new().unwrap();
        let t = m.table(&stack()).unwrap();
        let a = 8f64.to_radians();
        let xcp = center_of_pressure_from_nose_m(&t, 2.0, a).unwrap();
        let c = t
            .coefficients(2.0, a, 0.0, false)
            .transferred(0.0, xcp, t.reference_length_m);
        assert!(c.cm.abs() < 1e-12, "{}", c.cm);
        assert!(xcp > 0.0 && xcp < 16.6);
    }

    #[test]
    fn bad_input_is_a_typed_error() {
        let m = AeroModel::new().unwrap();
        let body = PreparedBody::new(&stack()).unwrap();
        let c = m.correlations();
        assert!(matches!(
            predict(&body, -0.1, 0.0, 1e7, c),
            Err(AeroError::InvalidInput { field: "mach", .. })
        ));
        assert!(predict(&body, f64::NAN, 0.0, 1e7, c).is_err());
        assert!(predict(&body, 1.0, f64::NAN, 1e7, c).is_err());
        let mut cfg = stack();
        cfg.outline.sections[1].length_m = -1.0;
        assert!(matches!(
            m.table(&cfg),
            Err(AeroError::InvalidOutline {
                field: "length_m",
                ..
            })
        ));
        let mut cfg = stack();
        cfg.outline.sections[3].diameter_aft_m = 0.0;
        assert!(m.table(&cfg).is_err());
        let mut cfg = stack();
        cfg.nozzle_exit_area_m2 = 10.0;
        assert!(matches!(
            m.table(&cfg),
            Err(AeroError::InvalidInput {
                field: "nozzle_exit_area_m2",
                ..
            })
        ));
        let mut cfg = stack();
        cfg.cg_from_nose_m = f64::NAN;
        assert!(m.table(&cfg).is_err());
    }

    #[test]
    fn subsystem_builds_every_configuration() {
        let m = AeroModel::new().unwrap();
        let input = AeroInput {
            configurations: vec![stack(), cone(10.0, 2.0)],
        };
        let db = m.evaluate(&input).unwrap();
        assert_eq!(db.configurations.len(), 2);
        assert_eq!(db.configurations[0].nodes.len(), DEFAULT_MACH_GRID.len() * 16);
        assert_relative_eq!(
            db.configurations[0].reference_length_m,
            1.67,
            max_relative = 1e-12
        );
        assert_eq!(m.name(), "aerodynamics");
    }
}

#[cfg(test)]
mod proptests {
    use super::*;
    use crate::body::fixtures::section;
    use lvmdo_bus::geometry::{NoseShape, SectionKind};
    use proptest::prelude::*;

    fn body(
        nose: NoseShape,
        l_nose: f64,
        d1: f64,
        l1: f64,
        d2: f64,
        l_fr: f64,
        l2: f64,
    ) -> ConfigurationInput {
        let x1 = l_nose + l1;
        ConfigurationInput {
            name: "random".into(),
            outline: BodyOutline {
                sections: vec![
                    section(SectionKind::Nose(nose), 0.0, l_nose, 0.0, d1),
                    section(SectionKind::Cylinder, l_nose, l1, d1, d1),
                    section(SectionKind::Frustum, x1, l_fr, d1, d2),
                    section(SectionKind::Cylinder, x1 + l_fr, l2, d2, d2),
                ],
            },
            cg_from_nose_m: 0.5 * (x1 + l_fr + l2),
            nozzle_exit_area_m2: 0.1 * d2 * d2,
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]
        /// For any sensible multi-stage body (flare or boattail): finite
        /// tables, positive axial force, power on ≤ power off, CN ≥ 0 and
        /// growing with alpha_t, roll damping ≤ 0, and pitch damping ≤ 0
        /// where no section narrows.
        #[test]
        fn tables_are_physical(
            shape in 0usize..3,
            l_nose in 0.5f64..4.0,
            d1 in 0.3f64..2.0,
            l1 in 0.5f64..10.0,
            d_ratio in 0.6f64..1.5,
            l_fr in 0.1f64..1.5,
            l2 in 0.5f64..10.0,
        ) {
            let nose = [NoseShape::Cone, NoseShape::TangentOgive, NoseShape::VonKarman][shape];
            // A tangent ogive is at least as long as its radius (a shorter
            // one bulges ahead of its tip and is refused).
            let l_nose = if nose == NoseShape::TangentOgive { l_nose.max(0.5 * d1) } else { l_nose };
            let cfg = body(nose, l_nose, d1, l1, d1 * d_ratio, l_fr, l2);
            let m = AeroModel::new().unwrap();
            let t = m.table(&cfg).unwrap();
            let na = t.n_alpha;
            for (i, row) in t.nodes.chunks(na).enumerate() {
                for (j, n) in row.iter().enumerate() {
                    prop_assert!(n.ca_power_off > 0.0, "CA at M {} a {}", t.mach[i], j);
                    prop_assert!(n.ca_power_on <= n.ca_power_off);
                    prop_assert!(n.clp <= 0.0);
                    // Strip theory's Cmq is −(4/(S L²))∫(dA/dx)s²dx at α = 0:
                    // exactly ≤ 0 when no section narrows (dA/dx ≥ 0); a
                    // boattail far aft of the pivot can make it positive
                    // (see damping.rs), so only finiteness holds there.
                    if d_ratio >= 1.0 {
                        prop_assert!(n.cmq <= 0.0, "Cmq at M {} a {}", t.mach[i], j);
                    } else {
                        prop_assert!(n.cmq.is_finite());
                    }
                    if j > 0 {
                        prop_assert!(n.cn > row[j - 1].cn, "CN grows with alpha_t");
                    }
                }
            }
        }
    }
}
