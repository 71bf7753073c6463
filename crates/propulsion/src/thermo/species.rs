//! Species thermodynamic data: NASA 9-coefficient polynomials
//! (Gordon & McBride, NASA RP-1311 Part I, Eqs. 4.6–4.8; coefficients of
//! McBride, Zehe & Gordon, NASA/TP-2002-211556), loaded from
//! `crates/propulsion/data/thermo/species.toml`.

use serde::Deserialize;

use super::ThermoError;

/// The embedded default species set (`crates/propulsion/data/thermo/species.toml`).
pub const DEFAULT_SPECIES_TOML: &str = include_str!("../../data/thermo/species.toml");

/// Chemical elements the module knows (C-H-O-N propellants).
pub const ELEMENTS: [&str; 4] = ["C", "H", "O", "N"];

/// Number of elements in [`ELEMENTS`].
pub const N_ELEMENTS: usize = ELEMENTS.len();

/// Index of an element symbol in [`ELEMENTS`].
pub fn element_index(symbol: &str) -> Option<usize> {
    ELEMENTS.iter().position(|e| *e == symbol)
}

/// Phase of a product species.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Ideal-gas species: its chemical potential depends on its mole fraction.
    Gas,
    /// Pure condensed species (e.g. graphite): its chemical potential is its
    /// standard-state Gibbs energy.
    Condensed,
}

/// One temperature interval of a NASA 9-coefficient fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Lower bound of validity, K.
    pub t_min_k: f64,
    /// Upper bound of validity, K.
    pub t_max_k: f64,
    /// a1..a7 of the cp/R polynomial (RP-1311 Eq. 4.6).
    pub a: [f64; 7],
    /// Integration constants b1 (enthalpy, K) and b2 (entropy).
    pub b: [f64; 2],
}

/// Dimensionless standard-state properties of a species at one temperature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Standard {
    /// cp°/R.
    pub cp_r: f64,
    /// H°/(R T) (absolute enthalpy, formation included).
    pub h_rt: f64,
    /// S°/R at 1 bar.
    pub s_r: f64,
}

/// One product species.
#[derive(Debug, Clone, PartialEq)]
pub struct Species {
    /// Name as in CEA's thermo.inp (`CO2`, `C(gr)`).
    pub name: String,
    /// Gas or condensed.
    pub phase: Phase,
    /// Molar mass, kg/kmol.
    pub molar_mass_kg_kmol: f64,
    /// Atoms of each element of [`ELEMENTS`] in one molecule.
    pub atoms: [f64; N_ELEMENTS],
    /// The fit intervals, sorted by temperature, contiguous.
    pub intervals: Vec<Interval>,
}

impl Species {
    /// Standard-state properties at `t_k`. Outside the tabulated range the
    /// nearest interval's polynomial is extrapolated (the solver keeps T
    /// within 200–6000 K, see [`crate::thermo::equilibrium`]).
    pub fn standard(&self, t_k: f64) -> Standard {
        let Some(iv) = self
            .intervals
            .iter()
            .find(|iv| t_k <= iv.t_max_k)
            .or(self.intervals.last())
        else {
            // No data (cannot come from `parse_species`): NaN, caught by the
            // solver's finiteness checks.
            return Standard {
                cp_r: f64::NAN,
                h_rt: f64::NAN,
                s_r: f64::NAN,
            };
        };
        let a = &iv.a;
        let t = t_k;
        let ti = 1.0 / t;
        let lt = t.ln();
        let cp_r = a[0] * ti * ti + a[1] * ti + a[2] + t * (a[3] + t * (a[4] + t * (a[5] + t * a[6])));
        let h_rt = -a[0] * ti * ti
            + a[1] * lt * ti
            + a[2]
            + t * (a[3] / 2.0 + t * (a[4] / 3.0 + t * (a[5] / 4.0 + t * a[6] / 5.0)))
            + iv.b[0] * ti;
        let s_r = -a[0] * ti * ti / 2.0 - a[1] * ti
            + a[2] * lt
            + t * (a[3] + t * (a[4] / 2.0 + t * (a[5] / 3.0 + t * a[6] / 4.0)))
            + iv.b[1];
        Standard { cp_r, h_rt, s_r }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SpeciesFile {
    species: Vec<SpeciesEntry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SpeciesEntry {
    name: String,
    phase: String,
    molar_mass_kg_kmol: f64,
    elements: std::collections::BTreeMap<String, f64>,
    #[allow(dead_code)]
    source: String,
    intervals: Vec<IntervalEntry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct IntervalEntry {
    t_min_k: f64,
    t_max_k: f64,
    a: [f64; 7],
    b: [f64; 2],
}

fn bad(field: String, value: String, reason: &str) -> ThermoError {
    ThermoError::InvalidData {
        field,
        value,
        reason: reason.to_string(),
    }
}

/// Parse and validate a species file (format of `crates/propulsion/data/thermo/species.toml`).
pub fn parse_species(text: &str) -> Result<Vec<Species>, ThermoError> {
    let file: SpeciesFile =
        toml::from_str(text).map_err(|e| bad("species file".into(), String::new(), &e.to_string()))?;
    let mut out = Vec::with_capacity(file.species.len());
    for (k, e) in file.species.into_iter().enumerate() {
        let at = |f: &str| format!("species[{k}] ({}).{f}", e.name);
        let phase = match e.phase.as_str() {
            "gas" => Phase::Gas,
            "condensed" => Phase::Condensed,
            other => return Err(bad(at("phase"), other.into(), "must be \"gas\" or \"condensed\"")),
        };
        if !(e.molar_mass_kg_kmol.is_finite() && e.molar_mass_kg_kmol > 0.0) {
            return Err(bad(
                at("molar_mass_kg_kmol"),
                e.molar_mass_kg_kmol.to_string(),
                "must be > 0",
            ));
        }
        let mut atoms = [0.0; N_ELEMENTS];
        for (sym, &count) in &e.elements {
            let i = element_index(sym)
                .ok_or_else(|| bad(at("elements"), sym.clone(), "element not in C, H, O, N"))?;
            if !(count.is_finite() && count > 0.0) {
                return Err(bad(
                    at(&format!("elements.{sym}")),
                    count.to_string(),
                    "must be > 0",
                ));
            }
            atoms[i] = count;
        }
        if e.intervals.is_empty() {
            return Err(bad(
                at("intervals"),
                "[]".into(),
                "at least one interval is needed",
            ));
        }
        let mut intervals = Vec::with_capacity(e.intervals.len());
        for (i, iv) in e.intervals.iter().enumerate() {
            let ok = iv.t_min_k.is_finite()
                && iv.t_max_k.is_finite()
                && iv.t_min_k > 0.0
                && iv.t_max_k > iv.t_min_k
                && iv.a.iter().chain(iv.b.iter()).all(|c| c.is_finite());
            if !ok {
                return Err(bad(
                    at(&format!("intervals[{i}]")),
                    format!("{}..{} K", iv.t_min_k, iv.t_max_k),
                    "needs 0 < t_min_k < t_max_k and finite coefficients",
                ));
            }
            if let Some(prev) = intervals.last().map(|p: &Interval| p.t_max_k)
                && (iv.t_min_k - prev).abs() > 1e-9 * prev
            {
                return Err(bad(
                    at(&format!("intervals[{i}].t_min_k")),
                    iv.t_min_k.to_string(),
                    "intervals must be contiguous and sorted",
                ));
            }
            intervals.push(Interval {
                t_min_k: iv.t_min_k,
                t_max_k: iv.t_max_k,
                a: iv.a,
                b: iv.b,
            });
        }
        out.push(Species {
            name: e.name,
            phase,
            molar_mass_kg_kmol: e.molar_mass_kg_kmol,
            atoms,
            intervals,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn find<'a>(all: &'a [Species], name: &str) -> &'a Species {
        all.iter()
            .find(|s| s.name == name)
            .expect("species in the default file")
    }

    #[test]
    fn default_file_parses_with_required_species() {
        let all = parse_species(DEFAULT_SPECIES_TOML).expect("default data is valid");
        for n in [
            "CO2", "CO", "H2O", "H2", "O2", "OH", "H", "O", "N2", "NO", "N", "HO2", "C(gr)",
        ] {
            assert!(all.iter().any(|s| s.name == n), "{n} missing");
        }
    }

    #[test]
    fn matches_published_janaf_values() {
        // JANAF tables (Chase 1998, 4th ed.): H2O(g) cp(1000 K) = 41.268 J/(mol K),
        // S°(298.15 K) = 188.834 J/(mol K); CO2 Δf H°(298.15) = -393.522 kJ/mol;
        // N2 cp(3000 K) = 37.028 J/(mol K).
        let all = parse_species(DEFAULT_SPECIES_TOML).expect("default data is valid");
        let r = 8.314_51;
        let h2o = find(&all, "H2O");
        assert_relative_eq!(h2o.standard(1000.0).cp_r * r, 41.268, max_relative = 2e-3);
        assert_relative_eq!(h2o.standard(298.15).s_r * r, 188.834, max_relative = 1e-3);
        let co2 = find(&all, "CO2").standard(298.15);
        assert_relative_eq!(co2.h_rt * r * 298.15 / 1000.0, -393.522, max_relative = 1e-4);
        assert_relative_eq!(
            find(&all, "N2").standard(3000.0).cp_r * r,
            37.028,
            max_relative = 2e-3
        );
    }

    #[test]
    fn continuous_at_interval_boundaries() {
        // The published fits are constrained to be continuous at the joins.
        let all = parse_species(DEFAULT_SPECIES_TOML).expect("default data is valid");
        for s in &all {
            for w in s.intervals.windows(2) {
                let t = w[0].t_max_k;
                let lo = s.standard(t * (1.0 - 1e-9));
                let hi = s.standard(t * (1.0 + 1e-9));
                assert_relative_eq!(lo.cp_r, hi.cp_r, max_relative = 2e-3, epsilon = 1e-3);
                assert_relative_eq!(lo.h_rt, hi.h_rt, max_relative = 1e-4, epsilon = 1e-3);
                assert_relative_eq!(lo.s_r, hi.s_r, max_relative = 1e-4, epsilon = 1e-3);
            }
        }
    }

    #[test]
    fn bad_fields_are_named() {
        let text =
            DEFAULT_SPECIES_TOML.replacen("molar_mass_kg_kmol = 44.0095", "molar_mass_kg_kmol = -1.0", 1);
        match parse_species(&text) {
            Err(ThermoError::InvalidData { field, .. }) => assert!(field.contains("molar_mass_kg_kmol")),
            other => panic!("expected InvalidData, got {other:?}"),
        }
    }
}
