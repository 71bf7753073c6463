//! `lvmdo thermo`: chamber equilibrium and nozzle performance of a
//! propellant pair (Gibbs minimization as NASA CEA; see
//! `lvmdo_propulsion::thermo`), as Markdown or JSON.

use lvmdo_propulsion::thermo::{
    ChamberState, Expansion, NozzleState, ReactantDatabase, ThermoError, chamber, expand_equilibrium,
    expand_frozen,
};
use serde::Serialize;

use super::{CliError, CliResult, finite, input_error, print_json};

/// Options of `lvmdo thermo`.
#[derive(clap::Args)]
pub struct Args {
    /// Oxidizer name from crates/propulsion/data/thermo/reactants.toml (LOX, GOX).
    #[arg(long, default_value = "LOX")]
    pub oxidizer: String,
    /// Fuel name from crates/propulsion/data/thermo/reactants.toml (HTPB, LH2, GH2, CH4).
    #[arg(long, default_value = "HTPB")]
    pub fuel: String,
    /// Oxidizer-to-fuel mass ratio (0 to 50).
    #[arg(long, default_value_t = 2.2, allow_negative_numbers = true)]
    pub of: f64,
    /// Chamber pressure, MPa (0.001 to 10 000).
    #[arg(long = "pc-mpa", default_value_t = 3.0, allow_negative_numbers = true)]
    pub pc_mpa: f64,
    /// Nozzle area ratio A_e/A_t (1.001 to 1000).
    #[arg(long, default_value_t = 9.0, allow_negative_numbers = true)]
    pub eps: f64,
    /// Expand in shifting equilibrium instead of frozen at chamber composition.
    #[arg(long)]
    pub shifting: bool,
    /// Print a JSON object instead of Markdown.
    #[arg(long)]
    pub json: bool,
}

/// The output, its fields the JSON keys (the Python bindings return the
/// same keys).
#[derive(Serialize, Debug, Clone)]
pub struct Output {
    /// Oxidizer name.
    pub oxidizer: String,
    /// Fuel name.
    pub fuel: String,
    /// Oxidizer-to-fuel mass ratio.
    pub mixture_ratio: f64,
    /// Chamber pressure, Pa.
    pub pc_pa: f64,
    /// Nozzle area ratio A_e/A_t.
    pub area_ratio: f64,
    /// Adiabatic flame temperature, K.
    pub t_chamber_k: f64,
    /// Molecular weight of the chamber gas, kg/kmol.
    pub molecular_weight: f64,
    /// Frozen γ at chamber composition.
    pub gamma: f64,
    /// Equilibrium isentropic exponent γ_s at the chamber.
    pub gamma_s_equilibrium: f64,
    /// Frozen specific heat, J/(kg·K).
    pub cp_frozen_j_kg_k: f64,
    /// Equilibrium specific heat, J/(kg·K).
    pub cp_equilibrium_j_kg_k: f64,
    /// Characteristic velocity, m/s.
    pub c_star_m_s: f64,
    /// Vacuum thrust coefficient.
    pub cf_vac: f64,
    /// Vacuum specific impulse, s.
    pub isp_vac_s: f64,
    /// Chamber-to-exit pressure ratio.
    pub pc_over_pe: f64,
    /// Exit temperature, K.
    pub t_exit_k: f64,
    /// Frozen or shifting expansion.
    pub expansion: Expansion,
    /// Largest element-balance residual of the equilibrium solution.
    pub element_residual: f64,
}

fn thermo_error(e: ThermoError) -> CliError {
    match e {
        ThermoError::InvalidInput { .. } | ThermoError::UnknownPropellant { .. } => {
            input_error(e.to_string())
        }
        other => CliError::Failed(anyhow::anyhow!("thermochemistry failed: {other}")),
    }
}

/// Largest O/F `thermo` takes.
pub const MAX_OF: f64 = 50.0;
/// Largest chamber pressure `thermo` takes, MPa.
pub const MAX_PC_MPA: f64 = 1.0e4;
/// Largest area ratio `thermo` takes.
pub const MAX_EPS: f64 = 1000.0;
/// Smallest chamber pressure `thermo` takes, MPa.
pub const MIN_PC_MPA: f64 = 1.0e-3;
/// Smallest area ratio `thermo` takes.
pub const MIN_EPS: f64 = 1.001;

/// The chamber equilibrium and nozzle performance `args` ask for (its
/// `json` ignored); bad input is an error naming the option.
pub fn compute(args: &Args) -> Result<Output, CliError> {
    let of = finite("--of", args.of)?;
    let pc_mpa = finite("--pc-mpa", args.pc_mpa)?;
    let eps = finite("--eps", args.eps)?;
    // The domain of the species data (NASA polynomials, 200-6000 K): past
    // O/F 50 an oxygen-rich chamber, and past an area ratio of 1000 a frozen
    // expansion, fall below 200 K; past 10 GPa no ideal gas is left; below
    // 1 kPa the solver was not checked; an area ratio within 0.001 of the
    // throat's is inside the exit-Mach solver's tolerance.
    if of <= 0.0 || of > MAX_OF {
        return Err(input_error(format!(
            "--of = {of}: the O/F mass ratio must be in (0, {MAX_OF}]"
        )));
    }
    if !(MIN_PC_MPA..=MAX_PC_MPA).contains(&pc_mpa) {
        return Err(input_error(format!(
            "--pc-mpa = {pc_mpa}: the chamber pressure must be in [{MIN_PC_MPA}, {MAX_PC_MPA}] MPa"
        )));
    }
    if !(MIN_EPS..=MAX_EPS).contains(&eps) {
        return Err(input_error(format!(
            "--eps = {eps}: the area ratio must be in [{MIN_EPS}, {MAX_EPS}]"
        )));
    }
    let db = ReactantDatabase::default();
    let ox = db
        .get(&args.oxidizer)
        .map_err(|e| input_error(format!("--oxidizer: {e}")))?;
    let fuel = db
        .get(&args.fuel)
        .map_err(|e| input_error(format!("--fuel: {e}")))?;
    let c: ChamberState = chamber(ox, fuel, of, pc_mpa * 1e6).map_err(thermo_error)?;
    let n: NozzleState = if args.shifting {
        expand_equilibrium(&c, eps)
    } else {
        expand_frozen(&c, eps)
    }
    .map_err(thermo_error)?;
    let e = &c.equilibrium;
    Ok(Output {
        oxidizer: ox.name.clone(),
        fuel: fuel.name.clone(),
        mixture_ratio: of,
        pc_pa: pc_mpa * 1e6,
        area_ratio: eps,
        t_chamber_k: e.t_k,
        molecular_weight: e.molecular_weight(),
        gamma: e.gamma_frozen,
        gamma_s_equilibrium: e.gamma_s,
        cp_frozen_j_kg_k: e.cp_frozen_j_kg_k,
        cp_equilibrium_j_kg_k: e.cp_equilibrium_j_kg_k,
        c_star_m_s: n.c_star_m_s,
        cf_vac: n.cf_vac,
        isp_vac_s: n.isp_vac_s,
        pc_over_pe: n.pc_over_pe,
        t_exit_k: n.t_exit_k,
        expansion: n.expansion,
        element_residual: e.element_residual,
    })
}

/// Run `lvmdo thermo`.
pub fn run(args: Args) -> CliResult {
    let out = compute(&args)?;
    let (of, pc_mpa, eps) = (out.mixture_ratio, args.pc_mpa, out.area_ratio);
    if args.json {
        return print_json(&out);
    }
    println!(
        "# {} / {} at O/F {}, p_c {} MPa, epsilon {}\n",
        out.oxidizer, out.fuel, of, pc_mpa, eps
    );
    println!("| quantity | value |\n|---|---|");
    println!("| chamber temperature, K | {:.2} |", out.t_chamber_k);
    println!("| molecular weight, kg/kmol | {:.3} |", out.molecular_weight);
    println!("| gamma (frozen, chamber) | {:.4} |", out.gamma);
    println!(
        "| gamma_s (equilibrium, chamber) | {:.4} |",
        out.gamma_s_equilibrium
    );
    println!(
        "| cp frozen / equilibrium, J/(kg K) | {:.1} / {:.1} |",
        out.cp_frozen_j_kg_k, out.cp_equilibrium_j_kg_k
    );
    println!("| expansion | {} |", out.expansion.as_str());
    println!("| c*, m/s | {:.2} |", out.c_star_m_s);
    println!("| pc/pe | {:.3} |", out.pc_over_pe);
    println!("| exit temperature, K | {:.1} |", out.t_exit_k);
    println!("| CF_vac | {:.4} |", out.cf_vac);
    println!("| Isp_vac, s | {:.2} |", out.isp_vac_s);
    Ok(())
}
