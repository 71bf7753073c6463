//! `lvmdo atmosphere`: the U.S. Standard Atmosphere 1976 at given geometric
//! altitudes, as a Markdown table or JSON.

use lvmdo_environment::EnvironmentError;
use lvmdo_environment::atmosphere::{AtmosphereState, us1976};
use serde::Serialize;

use super::{CliError, CliResult, finite, input_error, print_json};

/// Options of `lvmdo atmosphere`.
#[derive(clap::Args)]
pub struct Args {
    /// Geometric altitudes, km, comma-separated (−5 to 1000).
    #[arg(
        long = "altitude-km",
        value_delimiter = ',',
        default_value = "0,11,20,32,47,51,71,86,100,150,200,300,500,700,1000",
        allow_hyphen_values = true
    )]
    pub altitude_km: Vec<f64>,
    /// Print a JSON array instead of a Markdown table.
    #[arg(long)]
    pub json: bool,
}

/// One row of the output, its fields the JSON keys (the Python bindings
/// return the same keys).
#[derive(Serialize, Debug, Clone, Copy, PartialEq)]
pub struct Row {
    /// Geometric altitude, m.
    pub altitude_m: f64,
    /// Kinetic temperature, K.
    pub temperature_k: f64,
    /// Pressure, Pa.
    pub pressure_pa: f64,
    /// Density, kg/m³.
    pub density_kg_m3: f64,
    /// Speed of sound, m/s (defined to 86 km).
    pub speed_of_sound_m_s: Option<f64>,
    /// Dynamic viscosity, Pa·s (defined to 86 km).
    pub dynamic_viscosity_pa_s: Option<f64>,
}

impl Row {
    /// The atmosphere at `altitude_m` (geometric, m).
    pub fn at(altitude_m: f64) -> Result<Row, EnvironmentError> {
        let a: AtmosphereState = us1976(altitude_m)?;
        Ok(Row {
            altitude_m,
            temperature_k: a.temperature_k,
            pressure_pa: a.pressure_pa,
            density_kg_m3: a.density_kg_m3,
            speed_of_sound_m_s: a.speed_of_sound_m_s,
            dynamic_viscosity_pa_s: a.dynamic_viscosity_pa_s,
        })
    }
}

fn row(altitude_km: f64) -> Result<Row, CliError> {
    let km = finite("--altitude-km", altitude_km)?;
    Row::at(km * 1000.0).map_err(|e| match e {
        EnvironmentError::AltitudeOutOfRange { min_m, max_m, .. } => input_error(format!(
            "--altitude-km = {km} is outside the US 1976 range [{} km, {} km]",
            min_m / 1000.0,
            max_m / 1000.0
        )),
        other => input_error(format!("--altitude-km = {km}: {other}")),
    })
}

fn optional(value: Option<f64>, fmt: impl Fn(f64) -> String) -> String {
    value.map_or_else(|| "–".to_string(), fmt)
}

/// Run `lvmdo atmosphere`.
pub fn run(args: Args) -> CliResult {
    if args.altitude_km.is_empty() {
        return Err(input_error("--altitude-km needs at least one altitude"));
    }
    let rows = args
        .altitude_km
        .iter()
        .map(|&z| row(z))
        .collect::<Result<Vec<_>, _>>()?;
    if args.json {
        return print_json(&rows);
    }
    println!(
        "U.S. Standard Atmosphere 1976 (geometric altitude; speed of sound and viscosity defined to 86 km)"
    );
    println!();
    println!("| altitude, km | T, K | P, Pa | rho, kg/m³ | a, m/s | mu, Pa s |");
    println!("|---:|---:|---:|---:|---:|---:|");
    for r in &rows {
        println!(
            "| {} | {:.3} | {:.5e} | {:.5e} | {} | {} |",
            r.altitude_m / 1000.0,
            r.temperature_k,
            r.pressure_pa,
            r.density_kg_m3,
            optional(r.speed_of_sound_m_s, |a| format!("{a:.2}")),
            optional(r.dynamic_viscosity_pa_s, |m| format!("{m:.4e}")),
        );
    }
    Ok(())
}
