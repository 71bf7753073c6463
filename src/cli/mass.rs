//! `lvmdo mass`: mass, CG from the nose and inertia of every flight
//! configuration at ignition and burnout of its burning stage, for the
//! original Minotaur-I or (with `--hybrid`) the vehicle with the hybrid
//! last stage sized from the five motor variables and weighed from a
//! hardware preset; `--breakdown` lists every inert item of the hybrid
//! stage.

use std::fmt::Write as _;

use lvmdo_bus::Subsystem;
use lvmdo_bus::mass::MassSample;
use lvmdo_propulsion::{LastStage, PropulsionInput};
use lvmdo_structure::HybridSizing;
use serde::Serialize;

use super::{
    CliError, CliResult, HardwareArgs, HybridArgs, VehicleArgs, input_error, load_vehicle, print_json,
    print_warnings,
};

/// Options of `lvmdo mass` (hybrid defaults: the article's design 20245).
#[derive(clap::Args)]
pub struct Args {
    /// Replace the last stage by the LOX/HTPB hybrid sized from the motor variables.
    #[arg(long)]
    pub hybrid: bool,
    /// The hybrid motor's design variables.
    #[command(flatten)]
    pub motor: HybridArgs,
    /// The hybrid stage's hardware preset and its overrides.
    #[command(flatten)]
    pub hardware: HardwareArgs,
    /// The Minotaur-I vehicle variant.
    #[command(flatten)]
    pub vehicle: VehicleArgs,
    /// List every inert item of the hybrid stage (name, material, wall,
    /// design pressure, factor, mass) and the stage total.
    #[arg(long, requires = "hybrid")]
    pub breakdown: bool,
    /// Print JSON instead of Markdown (an array of configurations; with
    /// --breakdown the stage's components and totals).
    #[arg(long)]
    pub json: bool,
}

/// The JSON of `--breakdown`.
#[derive(Serialize)]
struct Breakdown<'a> {
    hardware: &'a str,
    components: &'a [lvmdo_structure::Component],
    inert_mass_kg: f64,
    stage_mass_kg: f64,
    propellant_mass_kg: f64,
    fuel_residual_kg: f64,
    warnings: &'a [String],
}

/// One row: a configuration at ignition or burnout of its burning stage.
#[derive(Serialize)]
struct Row {
    configuration: String,
    event: &'static str,
    mass_kg: f64,
    cg_from_nose_m: f64,
    inertia_kg_m2: [[f64; 3]; 3],
    length_m: f64,
}

fn last_stage(args: &Args) -> Result<LastStage, CliError> {
    args.motor.require_hybrid(&args.hardware, args.hybrid)?;
    Ok(if args.hybrid {
        LastStage::Hybrid(args.motor.design()?)
    } else {
        LastStage::OriginalSolid
    })
}

/// Run `lvmdo mass`.
pub fn run(args: Args) -> CliResult {
    let input = PropulsionInput {
        last_stage: last_stage(&args)?,
    };
    let hardware = args.hardware.load()?;
    let vehicle = load_vehicle(args.vehicle.vehicle.as_deref())?;
    let propulsion = vehicle
        .propulsion()
        .map_err(|e| CliError::Failed(e.into()))?
        .with_hardware(hardware.clone());
    let motors = propulsion
        .evaluate(&input)
        .map_err(|e| input_error(format!("the motor variables give no valid motor: {e}")))?;
    let structure = vehicle
        .structure()
        .map_err(|e| CliError::Failed(e.into()))?
        .with_hardware(hardware);
    if args.breakdown {
        let stack = structure
            .stack(&motors)
            .map_err(|e| input_error(format!("the design gives no valid structure: {e}")))?;
        let Some(h) = stack.stages.last().and_then(|s| s.hybrid.as_ref()) else {
            return Err(CliError::Failed(anyhow::anyhow!("the stack has no hybrid stage")));
        };
        print_warnings(&h.warnings);
        return breakdown(h, args.json);
    }
    let mp = structure
        .evaluate(&motors)
        .map_err(|e| input_error(format!("the design gives no valid structure: {e}")))?;
    let mut rows = Vec::with_capacity(2 * mp.configurations.len());
    for c in &mp.configurations {
        let ends: [(&'static str, Option<&MassSample>); 2] =
            [("ignition", c.samples.first()), ("burnout", c.samples.last())];
        for (event, s) in ends {
            if let Some(s) = s {
                rows.push(Row {
                    configuration: c.name.clone(),
                    event,
                    mass_kg: s.mass_kg,
                    cg_from_nose_m: s.cg_from_nose_m,
                    inertia_kg_m2: s.inertia_kg_m2,
                    length_m: c.length_m,
                });
            }
        }
    }
    if args.json {
        return print_json(&rows);
    }
    let mut out = String::new();
    let vehicle = if args.hybrid {
        "Minotaur-I with the hybrid last stage"
    } else {
        "original Minotaur-I"
    };
    let _ = writeln!(out, "# Mass properties: {vehicle}\n");
    let _ = writeln!(
        out,
        "| configuration | event | mass, kg | CG from nose, m | Ixx, kg·m² | Iyy, kg·m² | Izz, kg·m² | length, m |"
    );
    let _ = writeln!(out, "|---|---|---:|---:|---:|---:|---:|---:|");
    for r in &rows {
        let i = &r.inertia_kg_m2;
        let _ = writeln!(
            out,
            "| {} | {} | {:.1} | {:.3} | {:.1} | {:.1} | {:.1} | {:.2} |",
            r.configuration, r.event, r.mass_kg, r.cg_from_nose_m, i[0][0], i[1][1], i[2][2], r.length_m
        );
    }
    print!("{out}");
    Ok(())
}

fn opt(v: Option<f64>, scale: f64, digits: usize) -> String {
    v.map_or_else(String::new, |x| format!("{:.*}", digits, x * scale))
}

fn breakdown(h: &HybridSizing, json: bool) -> CliResult {
    if json {
        return print_json(&Breakdown {
            hardware: &h.hardware,
            components: &h.components,
            inert_mass_kg: h.inert_mass_kg,
            stage_mass_kg: h.stage_mass_kg,
            propellant_mass_kg: h.propellant_mass_kg,
            fuel_residual_kg: h.fuel_residual_kg,
            warnings: &h.warnings,
        });
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# Hybrid last stage, weighed whole (hardware preset `{}`)\n",
        h.hardware
    );
    let _ = writeln!(
        out,
        "| component | material | wall, mm | design pressure, MPa | factor | governs | mass, kg | basis |"
    );
    let _ = writeln!(out, "|---|---|---:|---:|---:|---|---:|---|");
    for c in &h.components {
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {} | {:.2} | {} |",
            c.name,
            c.material.as_deref().unwrap_or(""),
            opt(c.wall_thickness_m, 1e3, 2),
            opt(c.design_pressure_pa, 1e-6, 3),
            opt(c.factor, 1.0, 2),
            c.governing.unwrap_or(""),
            c.mass_kg,
            c.basis
        );
    }
    let _ = writeln!(
        out,
        "| **inert (hardware + fuel residual)** | | | | | | **{:.2}** | |",
        h.inert_mass_kg
    );
    let _ = writeln!(
        out,
        "| propellant burned | | | | | | {:.2} | |",
        h.propellant_mass_kg
    );
    let _ = writeln!(out, "| **stage** | | | | | | **{:.2}** | |", h.stage_mass_kg);
    if let Some(f) = h.fixed_hardware_scale {
        let _ = writeln!(
            out,
            "\nThe hardware is scaled by {f:.4} to the preset's fixed hardware mass (the article's comparison basis)."
        );
    }
    for w in &h.warnings {
        let _ = writeln!(out, "\n**Warning:** {w}");
    }
    super::print_text(&out)
}
