//! The `lvmdo` command line.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use lvmdo::cli;
use lvmdo::cluster::Cluster;

/// lvmdo: multidisciplinary design optimization of launch vehicles
/// (Minotaur-I with a LOX/HTPB hybrid last stage).
#[derive(Parser)]
#[command(name = "lvmdo", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Optimize the hybrid last stage by PSO or MOPSO (the main job).
    Optimize(cli::optimize::Args),
    /// Query and export a design database.
    Designs(cli::designs::Args),
    /// Fly the original all-solid Minotaur-I 6-DOF to the target orbit.
    Reference(cli::studies::ReferenceArgs),
    /// Monte Carlo of a design: dispersed flights, winds, spent-stage impacts.
    Dispersion(cli::dispersion::Args),
    /// Payload capacity to the target orbit (no energy management).
    Capacity(cli::studies::CapacityArgs),
    /// Trade study of last stages: payload on the target orbit (crates/mdo/data/problem/trade.toml).
    Trade(cli::trade::Args),
    /// The same inputs flown 3-DOF and 6-DOF (article Tables 7-8).
    Dof(cli::studies::DofArgs),
    /// Model-fidelity study (article Tables 9-10).
    Fidelity(cli::studies::FidelityArgs),
    /// US Standard Atmosphere 1976 at given altitudes.
    Atmosphere(cli::atmosphere::Args),
    /// Gravitational acceleration (point mass + J2) at a geodetic point.
    Gravity(cli::gravity::Args),
    /// Chemical-equilibrium combustion properties of a propellant pair.
    Thermo(cli::thermo::Args),
    /// Size a hybrid motor and march its internal ballistics.
    Motor(cli::motor::Args),
    /// Mass, CG and inertia of each flight configuration.
    Mass(cli::mass::Args),
    /// Aerodynamic coefficients of a flight configuration.
    Aero(cli::aero::Args),
    /// Fly a rigid-body scenario file.
    Fly(cli::fly::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    // Under mpirun, every rank runs this; `optimize`, `dispersion` and
    // `trade` spread their batches over the ranks, rank 0 alone writes.
    let cluster = match Cluster::from_environment() {
        Ok(c) => c,
        Err(e) => {
            eprintln!("lvmdo: {e}");
            return ExitCode::from(2);
        }
    };
    let result = match cli.command {
        Command::Optimize(a) => cli::optimize::run(a, &cluster),
        Command::Dispersion(a) => cli::dispersion::execute(a, &cluster),
        Command::Trade(a) => cli::trade::run(a, &cluster),
        _ if cluster.size() > 1 => Err(one_process(cluster.size())),
        Command::Designs(a) => cli::designs::run(a),
        Command::Reference(a) => cli::studies::reference(a),
        Command::Capacity(a) => cli::studies::capacity(a),
        Command::Dof(a) => cli::studies::dof(a),
        Command::Fidelity(a) => cli::studies::fidelity(a),
        Command::Atmosphere(a) => cli::atmosphere::run(a),
        Command::Gravity(a) => cli::gravity::run(a),
        Command::Thermo(a) => cli::thermo::run(a),
        Command::Motor(a) => cli::motor::run(a),
        Command::Mass(a) => cli::mass::run(a),
        Command::Aero(a) => cli::aero::run(a),
        Command::Fly(a) => cli::fly::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // Every rank meets the same input error; rank 0 says it.
            if !cluster.is_worker() {
                eprintln!("lvmdo: {e}");
            }
            ExitCode::from(e.exit_code())
        }
    }
}

/// The commands other than `optimize`, `dispersion` and `trade` run in one
/// process: under an MPI job of several ranks they refuse (each rank would
/// write the same files).
fn one_process(ranks: usize) -> cli::CliError {
    // `lvmdo` has no options of its own: the first argument is the command.
    let name = std::env::args().nth(1).unwrap_or_default();
    cli::input_error(format!(
        "lvmdo {name} runs in one process, not across {ranks} MPI ranks: run it without mpirun (only optimize, dispersion and trade spread over ranks)"
    ))
}
