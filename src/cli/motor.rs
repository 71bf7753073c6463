//! `lvmdo motor`: size a LOX hybrid motor (HTPB or paraffin grain,
//! regulated or blowdown feed) from the design variables,
//! march its internal ballistics, weigh the stage with the structure
//! discipline (the one inert-mass model, from the hardware preset) and
//! print the sizing summary (Markdown or JSON); optionally write the
//! thrust, chamber-pressure and O/F curves as CSV and SVG.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::Context;
use lvmdo::bus::Subsystem;
use lvmdo::bus::hardware::{FeedKind, Fuel, HeliumLoad};
use lvmdo::structure::{HybridSizing, Structure};
use lvmdo_propulsion::combustion::{CombustionModel, CombustionPoint, ConstantCombustion};
use lvmdo_propulsion::hybrid::HybridConstants;
use lvmdo_propulsion::hybrid::sizing::BlowdownSizing;
use lvmdo_propulsion::thermo::CombustionTable;
use lvmdo_propulsion::{
    HybridDesign, HybridMotor, LastStage, Propulsion, PropulsionError, PropulsionInput, it_over_w0,
};
use serde::Serialize;

use super::plot::{Series, line_plot};
use super::{
    CliError, CliResult, HardwareArgs, HybridArgs, ensure_dir, finite, input_error, print_json,
    print_warnings,
};

/// Options of `lvmdo motor` (defaults: the article's design 20245).
#[derive(clap::Args)]
pub struct Args {
    /// The hybrid motor's design variables.
    #[command(flatten)]
    pub motor: HybridArgs,
    /// Use a constant theoretical c*, m/s, instead of the equilibrium table
    /// (textbook checks; needs --gamma).
    #[arg(long, requires = "gamma", allow_hyphen_values = true)]
    pub c_star_m_s: Option<f64>,
    /// Constant ratio of specific heats with --c-star-m-s.
    #[arg(long, requires = "c_star_m_s", allow_hyphen_values = true)]
    pub gamma: Option<f64>,
    /// Hybrid constants (TOML with the layout of crates/propulsion/data/minotaur-i/hybrid.toml); default: embedded.
    #[arg(long)]
    pub constants: Option<PathBuf>,
    /// The hybrid stage's hardware preset and its overrides.
    #[command(flatten)]
    pub hardware: HardwareArgs,
    /// Print a JSON object instead of the Markdown summary.
    #[arg(long)]
    pub json: bool,
    /// Write thrust, chamber-pressure and O/F curves (CSV and SVG) into this directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The JSON summary.
#[derive(Serialize, Clone)]
struct Summary {
    design: HybridDesign,
    fuel: Fuel,
    isp_s: f64,
    thrust_avg_n: f64,
    thrust_initial_n: f64,
    thrust_final_n: f64,
    chamber_pressure_final_pa: f64,
    propellant_mass_kg: f64,
    fuel_mass_kg: f64,
    oxidizer_mass_kg: f64,
    stage_length_m: f64,
    motor_length_m: f64,
    grain_length_m: f64,
    chamber_length_m: f64,
    nozzle_length_m: f64,
    oxidizer_tank_length_m: f64,
    port_radius_initial_m: f64,
    port_radius_final_m: f64,
    throat_area_m2: f64,
    exit_area_m2: f64,
    max_chamber_pressure_pa: f64,
    oxidizer_tank_pressure_pa: f64,
    mixture_ratio_final: f64,
    total_impulse_ns: f64,
    fuel_loaded_kg: f64,
    fuel_residual_kg: f64,
    volumetric_loading: f64,
    grain_outer_diameter_m: f64,
    hardware: String,
    feed: Feed,
    inert_mass_kg: f64,
    stage_mass_kg: f64,
    it_over_w0_s: f64,
    warnings: Vec<String>,
}

/// The feed system in the JSON summary.
#[derive(Serialize, Clone)]
struct Feed {
    kind: FeedKind,
    /// The tank pressure (regulated: constant; blowdown: at ignition).
    tank_pressure_pa: f64,
    tank_pressure_final_pa: f64,
    oxidizer_flow_initial_kg_s: f64,
    oxidizer_flow_final_kg_s: f64,
    helium: HeliumLoad,
    /// The blowdown tank and injector (blowdown feed only).
    #[serde(skip_serializing_if = "Option::is_none")]
    blowdown: Option<BlowdownSizing>,
}

/// The hybrid constants of a file (None: the embedded Minotaur-I ones).
pub fn load_constants(path: Option<&Path>) -> Result<HybridConstants, CliError> {
    match path {
        None => HybridConstants::minotaur_i().map_err(|e| CliError::Failed(e.into())),
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| input_error(format!("--constants {}: cannot read: {e}", p.display())))?;
            HybridConstants::from_toml_str(&text)
                .map_err(|e| input_error(format!("--constants {}: {e}", p.display())))
        }
    }
}

/// A sized and weighed hybrid motor: the internal ballistics and the
/// summary `lvmdo motor --json` prints.
pub struct SizedMotor {
    /// The motor, with its thrust curve and ballistics history.
    pub motor: HybridMotor,
    summary: Summary,
}

impl SizedMotor {
    /// The summary as `lvmdo motor --json` prints it.
    pub fn json(&self) -> Result<serde_json::Value, CliError> {
        serde_json::to_value(&self.summary).map_err(|e| CliError::Failed(e.into()))
    }
}

/// Size `design` with `hardware` (LOX and the preset's fuel), march its
/// ballistics and weigh the stage. `combustion` replaces the equilibrium
/// table by a constant c* and γ (textbook checks); `constants` default to
/// the embedded Minotaur-I ones.
pub fn size(
    design: HybridDesign,
    hardware: Arc<lvmdo::bus::hardware::Hardware>,
    constants: HybridConstants,
    combustion: Option<CombustionPoint>,
) -> Result<SizedMotor, CliError> {
    let fuel = hardware.preset.grain.fuel;
    // The model of the preset's fuel; `Propulsion::new` takes it as the
    // HTPB one too, which this command never asks for with another fuel.
    let model: Arc<dyn CombustionModel> = match combustion {
        Some(point) => Arc::new(ConstantCombustion(point)),
        None => Arc::new(
            CombustionTable::lox_default(fuel)
                .with_context(|| format!("building the LOX/{fuel} combustion table"))?,
        ),
    };
    let propulsion = Propulsion::new(
        lvmdo_propulsion::SolidMotorData::minotaur_i().map_err(|e| CliError::Failed(e.into()))?,
        constants,
        model.clone(),
    )
    .map_err(|e| CliError::Failed(e.into()))?
    .with_combustion(fuel, model)
    .with_hardware(hardware.clone());
    let motor = propulsion
        .size_hybrid(&design)
        .map_err(|e: PropulsionError| CliError::Design(format!("this design cannot exist: {e}")))?;
    let stage = weigh(&propulsion, &design, hardware)?;
    let it_w0 =
        it_over_w0(motor.total_impulse_ns, stage.stage_mass_kg).map_err(|e| CliError::Failed(e.into()))?;
    let summary = Summary {
        design,
        fuel,
        isp_s: motor.isp_vac_s,
        thrust_avg_n: motor.thrust_avg_n,
        thrust_initial_n: motor.thrust_initial_n,
        thrust_final_n: motor.thrust_final_n,
        chamber_pressure_final_pa: motor.chamber_pressure_final_pa,
        propellant_mass_kg: motor.propellant_mass_kg,
        fuel_mass_kg: motor.fuel_mass_kg,
        oxidizer_mass_kg: motor.oxidizer_mass_kg,
        stage_length_m: motor.stage_length_m,
        motor_length_m: motor.motor_length_m,
        grain_length_m: motor.grain_length_m,
        chamber_length_m: motor.chamber_length_m,
        nozzle_length_m: motor.nozzle_length_m,
        oxidizer_tank_length_m: motor.tank_length_m,
        port_radius_initial_m: motor.port_radius_initial_m,
        port_radius_final_m: motor.port_radius_final_m,
        throat_area_m2: motor.throat_area_m2,
        exit_area_m2: motor.exit_area_m2,
        max_chamber_pressure_pa: motor.max_chamber_pressure_pa,
        oxidizer_tank_pressure_pa: motor.tank_pressure_pa,
        mixture_ratio_final: motor.mixture_ratio_final,
        total_impulse_ns: motor.total_impulse_ns,
        fuel_loaded_kg: motor.fuel_loaded_kg,
        fuel_residual_kg: motor.fuel_residual_kg,
        volumetric_loading: motor.volumetric_loading,
        grain_outer_diameter_m: 2.0 * motor.grain_outer_radius_m,
        hardware: stage.hardware.clone(),
        feed: Feed {
            kind: motor.feed,
            tank_pressure_pa: motor.tank_pressure_pa,
            tank_pressure_final_pa: motor.tank_pressure_final_pa,
            oxidizer_flow_initial_kg_s: motor.oxidizer_flow_kg_s,
            oxidizer_flow_final_kg_s: motor.oxidizer_flow_final_kg_s,
            helium: motor.helium,
            blowdown: motor.blowdown,
        },
        inert_mass_kg: stage.inert_mass_kg,
        stage_mass_kg: stage.stage_mass_kg,
        it_over_w0_s: it_w0,
        warnings: stage.warnings,
    };
    Ok(SizedMotor { motor, summary })
}

/// Run `lvmdo motor`.
pub fn run(args: Args) -> CliResult {
    let constants = load_constants(args.constants.as_deref())?;
    let design = args.motor.design()?;
    let hardware = args.hardware.load()?;
    let combustion = match (args.c_star_m_s, args.gamma) {
        (Some(c_star), Some(gamma)) => {
            let c_star_m_s = finite("--c-star-m-s", c_star)?;
            let gamma = finite("--gamma", gamma)?;
            if c_star_m_s <= 0.0 {
                return Err(input_error(format!("--c-star-m-s = {c_star_m_s} must be > 0")));
            }
            if gamma <= 1.0 {
                return Err(input_error(format!("--gamma = {gamma} must be > 1")));
            }
            Some(CombustionPoint {
                t_chamber_k: f64::NAN,
                molecular_weight: f64::NAN,
                gamma,
                c_star_m_s,
            })
        }
        _ => None,
    };
    let SizedMotor { motor, summary } = size(design, hardware, constants, combustion)?;
    print_warnings(&summary.warnings);
    if let Some(dir) = &args.out {
        write_curves(dir, &motor)?;
    }
    if args.json {
        print_json(&summary)
    } else {
        print!("{}", markdown(&summary, &motor));
        Ok(())
    }
}

/// The stage weighed by the structure discipline (the one inert-mass model).
pub fn weigh(
    propulsion: &Propulsion,
    design: &HybridDesign,
    hardware: std::sync::Arc<lvmdo::bus::hardware::Hardware>,
) -> Result<HybridSizing, CliError> {
    let motors = propulsion
        .evaluate(&PropulsionInput {
            last_stage: LastStage::Hybrid(*design),
        })
        .map_err(|e| CliError::Design(format!("this design cannot exist: {e}")))?;
    let structure = Structure::minotaur_i()
        .map_err(|e| CliError::Failed(e.into()))?
        .with_hardware(hardware);
    let stack = structure
        .stack(&motors)
        .map_err(|e| CliError::Design(format!("the design gives no valid stage: {e}")))?;
    stack
        .stages
        .last()
        .and_then(|s| s.hybrid.as_deref().cloned())
        .ok_or_else(|| CliError::Failed(anyhow::anyhow!("the stack has no hybrid stage")))
}

fn markdown(s: &Summary, m: &HybridMotor) -> String {
    let d = &s.design;
    let mut o = String::new();
    let fuel = s.fuel.as_str().to_uppercase();
    let _ = writeln!(o, "# LOX/{fuel} hybrid motor\n");
    let _ = writeln!(
        o,
        "Design: t_burn {} s, p1 {} MPa, MR {}, epsilon {}, D_t {} m; {} ports, {} feed, 95 % c* efficiency; hardware preset `{}`.\n",
        d.t_burn_s,
        d.p1_pa / 1e6,
        d.mixture_ratio,
        d.expansion_ratio,
        d.throat_diameter_m,
        m.n_ports,
        s.feed.kind,
        s.hardware
    );
    let mut rows: Vec<(String, String)> = [
        ("Isp (vacuum, burn average), s", format!("{:.2}", s.isp_s)),
        (
            "average vacuum thrust, kN",
            format!("{:.3}", s.thrust_avg_n / 1e3),
        ),
        (
            "initial vacuum thrust, kN",
            format!("{:.3}", s.thrust_initial_n / 1e3),
        ),
        ("total impulse, kN·s", format!("{:.1}", s.total_impulse_ns / 1e3)),
        ("propellant mass, kg", format!("{:.1}", s.propellant_mass_kg)),
        ("fuel burned, kg", format!("{:.1}", s.fuel_mass_kg)),
        ("fuel loaded, kg", format!("{:.1}", s.fuel_loaded_kg)),
        (
            "fuel residual at burnout, kg",
            format!("{:.1}", s.fuel_residual_kg),
        ),
        (
            "volumetric loading of the grain",
            format!("{:.3}", s.volumetric_loading),
        ),
        (
            "grain outer diameter, m",
            format!("{:.4}", s.grain_outer_diameter_m),
        ),
        ("oxidizer (LOX) mass, kg", format!("{:.1}", s.oxidizer_mass_kg)),
        (
            "initial port radius, m",
            format!("{:.4}", s.port_radius_initial_m),
        ),
        ("burnout port radius, m", format!("{:.4}", s.port_radius_final_m)),
        ("grain length, m", format!("{:.3}", s.grain_length_m)),
        ("chamber length, m", format!("{:.3}", s.chamber_length_m)),
        ("nozzle length, m", format!("{:.3}", s.nozzle_length_m)),
        ("LOX tank length, m", format!("{:.3}", s.oxidizer_tank_length_m)),
        ("motor length, m", format!("{:.3}", s.motor_length_m)),
        ("stage length, m", format!("{:.3}", s.stage_length_m)),
        ("exit area, m²", format!("{:.4}", s.exit_area_m2)),
        (
            "max chamber pressure, MPa",
            format!("{:.3}", s.max_chamber_pressure_pa / 1e6),
        ),
        (
            "LOX tank pressure, MPa",
            format!("{:.3}", s.oxidizer_tank_pressure_pa / 1e6),
        ),
        (
            "O/F initial → final",
            format!("{:.3} → {:.3}", d.mixture_ratio, s.mixture_ratio_final),
        ),
        ("helium loaded, kg", format!("{:.2}", s.feed.helium.loaded_kg)),
        (
            "inert mass (structure discipline, residual included), kg",
            format!("{:.1}", s.inert_mass_kg),
        ),
        ("stage mass, kg", format!("{:.1}", s.stage_mass_kg)),
        ("It/w0, s", format!("{:.1}", s.it_over_w0_s)),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    if let Some(b) = &s.feed.blowdown {
        let at = rows
            .iter()
            .position(|(k, _)| k.starts_with("helium"))
            .unwrap_or(rows.len());
        let extra = [
            (
                "LOX tank pressure at burnout (blowdown ratio), MPa".to_string(),
                format!(
                    "{:.3} ({:.2})",
                    s.feed.tank_pressure_final_pa / 1e6,
                    b.blowdown_ratio
                ),
            ),
            (
                "chamber pressure at burnout, MPa".to_string(),
                format!("{:.3}", s.chamber_pressure_final_pa / 1e6),
            ),
            (
                "vacuum thrust at burnout, kN".to_string(),
                format!("{:.3}", s.thrust_final_n / 1e3),
            ),
            (
                "oxidizer flow initial → final, kg/s".to_string(),
                format!(
                    "{:.3} → {:.3}",
                    s.feed.oxidizer_flow_initial_kg_s, s.feed.oxidizer_flow_final_kg_s
                ),
            ),
            (
                "tank ullage at ignition, m³".to_string(),
                format!("{:.4}", b.initial_ullage_m3),
            ),
            (
                "injector open area, cm²".to_string(),
                format!("{:.2}", b.injector_area_m2 * 1e4),
            ),
        ];
        rows.splice(at..at, extra);
    }
    let _ = writeln!(o, "| quantity | value |\n|---|---|");
    for (k, v) in rows {
        let _ = writeln!(o, "| {k} | {v} |");
    }
    let _ = writeln!(
        o,
        "\nStage mass = propellant burned + inert; the inert mass is the structure discipline's \
         (`lvmdo mass --hybrid --breakdown` lists every item); It/w0 = propellant × Isp / stage mass."
    );
    for w in &s.warnings {
        let _ = writeln!(o, "\n**Warning:** {w}");
    }
    o
}

/// One SVG to write: file name, title, y-axis label and points.
type Plot<'a> = (&'a str, &'a str, &'a str, &'a [(f64, f64)]);

fn write_curves(dir: &Path, m: &HybridMotor) -> CliResult {
    ensure_dir(dir)?;
    let write = |name: &str, text: String| -> CliResult {
        let p = dir.join(name);
        std::fs::write(&p, text).with_context(|| format!("writing {}", p.display()))?;
        Ok(())
    };
    let mut thrust_csv = String::from("t_s,thrust_vac_n,mass_flow_kg_s\n");
    for ((t, f), q) in m
        .curve
        .time_s
        .iter()
        .zip(&m.curve.thrust_vac_n)
        .zip(&m.curve.mass_flow_kg_s)
    {
        let _ = writeln!(thrust_csv, "{t},{f},{q}");
    }
    let mut pc_csv =
        String::from("t_s,chamber_pressure_pa,port_radius_m,tank_pressure_pa,oxidizer_flow_kg_s\n");
    let mut of_csv = String::from("t_s,mixture_ratio,isp_vac_s\n");
    for s in &m.ballistics {
        let _ = writeln!(
            pc_csv,
            "{},{},{},{},{}",
            s.t_s, s.chamber_pressure_pa, s.port_radius_m, s.tank_pressure_pa, s.oxidizer_flow_kg_s
        );
        let _ = writeln!(of_csv, "{},{},{}", s.t_s, s.mixture_ratio, s.isp_vac_s);
    }
    write("thrust.csv", thrust_csv)?;
    write("chamber_pressure.csv", pc_csv)?;
    write("mixture_ratio.csv", of_csv)?;
    let pts = |f: &dyn Fn(usize) -> (f64, f64)| (0..m.ballistics.len()).map(f).collect::<Vec<_>>();
    let thrust = pts(&|k| (m.curve.time_s[k], m.curve.thrust_vac_n[k] / 1e3));
    let pc = pts(&|k| (m.ballistics[k].t_s, m.ballistics[k].chamber_pressure_pa / 1e6));
    let of = pts(&|k| (m.ballistics[k].t_s, m.ballistics[k].mixture_ratio));
    let plots: [Plot<'_>; 3] = [
        ("thrust.svg", "Vacuum thrust", "thrust, kN", &thrust),
        ("chamber_pressure.svg", "Chamber pressure", "p_c, MPa", &pc),
        ("mixture_ratio.svg", "Mixture ratio O/F", "O/F", &of),
    ];
    for (file, title, y, points) in plots {
        line_plot(
            &dir.join(file),
            title,
            "time since ignition, s",
            y,
            &[Series { label: title, points }],
        )?;
    }
    Ok(())
}
