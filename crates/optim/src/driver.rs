//! The optimization driver: runs PSO or MOPSO on a [`Problem`] with an
//! [`Evaluator`], evaluates each iteration's swarm on a [`Batch`] (rayon's
//! threads by default; MPI ranks through the `lvmdo` crate's `mpi` feature),
//! records every evaluation (in memory and, optionally, in the SQLite design
//! database, one transaction per iteration), resumes killed runs, and
//! reports progress.
//!
//! Determinism: the swarm draws its random numbers serially; the batch is
//! evaluated with an order-preserving map and reduced in particle order, so
//! a given seed gives bit-identical results for any number of threads (run
//! inside a `rayon::ThreadPool::install` to choose them) and on any batch.
//!
//! Resume: the stored evaluations of every committed iteration are replayed
//! in place of calls to the evaluator while the algorithm re-runs from the
//! seed; the regenerated positions are checked bit for bit against the
//! stored ones. An iteration that was not committed is evaluated again.
//!
//! ```
//! use lvmdo_optim::driver::{Mode, RunSettings, optimize};
//! use lvmdo_optim::problem::SwarmSettings;
//! use lvmdo_optim::test_functions::Benchmark;
//!
//! let swarm = SwarmSettings { particles: 20, iterations: 50, ..SwarmSettings::article() };
//! let problem = Benchmark::Sphere.problem(3, swarm)?;
//! let settings = RunSettings::from_problem(&problem, Mode::Pso);
//! let result = optimize(&problem, &Benchmark::Sphere, &settings, &mut |p| {
//!     if let Some(best) = p.best {
//!         let _ = (p.iteration, best.weighted); // e.g. update a progress bar
//!     }
//! })?;
//! assert_eq!(result.counts.total(), 20 * 50);
//! assert!(result.best().is_some_and(|b| b.weighted < 1e-2));
//! # Ok::<(), lvmdo_optim::problem::OptimizeError>(())
//! ```

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::batch::{Batch, Threads};
use crate::database::{DesignDatabase, RunRecord};
use crate::evaluation::{Evaluation, Evaluator, Outcome};
use crate::mopso::run_mopso;
use crate::problem::{MopsoSettings, OptimizeError, Problem, SwarmSettings};
use crate::pso::{Fitness, run_pso};

/// Which optimizer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Single-objective PSO on the weighted objective, Deb's rules.
    Pso,
    /// Multi-objective PSO with a Pareto archive.
    Mopso,
}

impl Mode {
    /// "pso" or "mopso".
    pub fn label(self) -> &'static str {
        match self {
            Mode::Pso => "pso",
            Mode::Mopso => "mopso",
        }
    }
}

/// How to run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSettings {
    /// PSO or MOPSO.
    pub mode: Mode,
    /// Swarm size, iterations, coefficients and seed (defaults: the problem's).
    pub swarm: SwarmSettings,
    /// MOPSO archive and mutation settings (defaults: the problem's).
    pub mopso: MopsoSettings,
    /// Design database file; `None` keeps everything in memory only.
    pub db_path: Option<PathBuf>,
    /// Continue the run stored in `db_path` (a missing or empty file starts
    /// a new run).
    pub resume: bool,
    /// Stop after this many iterations (including the initial swarm), as if
    /// the run had been killed there; `None` runs them all.
    pub stop_after_iterations: Option<usize>,
    /// What else changes a result (the evaluator's options and data, the
    /// code version), stored with the run and compared on resume.
    pub fingerprint: std::collections::BTreeMap<String, String>,
    /// Set from another thread to stop the run after the iteration being
    /// evaluated (committed whole, as with `stop_after_iterations`).
    pub stop: StopSignal,
}

/// A flag that stops a run between two iterations ([`RunSettings::stop`]):
/// clones share it, so one is kept by the thread that sets it (a Ctrl-C
/// watcher, say) while the run reads another.
///
/// ```
/// use lvmdo_optim::driver::StopSignal;
///
/// let stop = StopSignal::default();
/// let seen_by_the_run = stop.clone();
/// stop.set();
/// assert!(seen_by_the_run.is_set());
/// ```
#[derive(Debug, Clone, Default)]
pub struct StopSignal(std::sync::Arc<std::sync::atomic::AtomicBool>);

impl StopSignal {
    /// Ask the run to stop.
    pub fn set(&self) {
        self.0.store(true, std::sync::atomic::Ordering::SeqCst);
    }

    /// True once [`StopSignal::set`] was called on it or a clone.
    pub fn is_set(&self) -> bool {
        self.0.load(std::sync::atomic::Ordering::SeqCst)
    }
}

impl PartialEq for StopSignal {
    /// Settings compare by whether the stop is asked, not by which flag.
    fn eq(&self, other: &Self) -> bool {
        self.is_set() == other.is_set()
    }
}

impl RunSettings {
    /// The problem's own settings, no database.
    pub fn from_problem(problem: &Problem, mode: Mode) -> RunSettings {
        RunSettings {
            mode,
            swarm: problem.swarm.clone(),
            mopso: problem.mopso.clone(),
            db_path: None,
            resume: false,
            stop_after_iterations: None,
            fingerprint: std::collections::BTreeMap::new(),
            stop: StopSignal::default(),
        }
    }
}

pub use crate::database::EvaluatedDesign;

/// Outcome counts.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counts {
    /// Feasible evaluations.
    pub feasible: usize,
    /// Infeasible evaluations.
    pub infeasible: usize,
    /// Evaluations that ended in an error.
    pub errors: usize,
}

impl Counts {
    fn add(&mut self, o: &Outcome) {
        match o {
            Outcome::Feasible => self.feasible += 1,
            Outcome::Infeasible { .. } => self.infeasible += 1,
            Outcome::Error { .. } => self.errors += 1,
        }
    }

    /// All evaluations.
    pub fn total(&self) -> usize {
        self.feasible + self.infeasible + self.errors
    }
}

/// Convergence history, one entry per iteration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IterationSummary {
    /// Iteration index.
    pub iteration: usize,
    /// Weighted objective of the best design so far (Deb's rules).
    pub best_weighted: f64,
    /// Total violation of the best design so far (0 once one is feasible).
    pub best_violation: f64,
    /// Feasible designs in this iteration.
    pub feasible: usize,
    /// Cumulative counts up to and including this iteration.
    pub counts: Counts,
}

/// What the progress callback sees after each iteration.
#[derive(Debug)]
pub struct Progress<'a> {
    /// The iteration just finished (0-based).
    pub iteration: usize,
    /// Iterations planned.
    pub iterations: usize,
    /// Cumulative counts.
    pub counts: Counts,
    /// The best design so far (Deb's rules).
    pub best: Option<&'a EvaluatedDesign>,
    /// True if this iteration was replayed from the database.
    pub replayed: bool,
}

/// The result of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// PSO or MOPSO.
    pub mode: Mode,
    /// Outcome counts over all evaluations.
    pub counts: Counts,
    /// Every evaluation, in id order (index = id − 1).
    pub evaluations: Vec<EvaluatedDesign>,
    /// Index into `evaluations` of the best design by Deb's rules.
    pub best_index: Option<usize>,
    /// MOPSO: indices into `evaluations` of the final archive; PSO: the best.
    pub archive_indices: Vec<usize>,
    /// Per-iteration convergence history.
    pub history: Vec<IterationSummary>,
    /// Iterations evaluated (including replayed ones).
    pub iterations_done: usize,
    /// Iterations taken from the database on resume.
    pub iterations_replayed: usize,
    /// True if every planned iteration was evaluated.
    pub completed: bool,
    /// Names of the evaluator's key outputs (order of `Evaluation::outputs`).
    pub output_names: Vec<String>,
}

impl RunResult {
    /// The best design by Deb's rules.
    pub fn best(&self) -> Option<&EvaluatedDesign> {
        self.best_index.and_then(|i| self.evaluations.get(i))
    }

    /// The final archive (MOPSO) or the best design (PSO).
    pub fn archive(&self) -> Vec<&EvaluatedDesign> {
        self.archive_indices
            .iter()
            .filter_map(|&i| self.evaluations.get(i))
            .collect()
    }
}

fn join(names: &[String]) -> String {
    names.join(", ")
}

fn check_names(what: &'static str, evaluator: &[String], problem: Vec<&str>) -> Result<(), OptimizeError> {
    if evaluator.len() == problem.len() && evaluator.iter().zip(&problem).all(|(a, b)| a == b) {
        Ok(())
    } else {
        Err(OptimizeError::EvaluatorMismatch {
            what,
            evaluator: join(evaluator),
            problem: problem.join(", "),
        })
    }
}

fn check_shape(
    design_id: u64,
    what: &'static str,
    got: usize,
    expected: usize,
    outcome: &Outcome,
) -> Result<(), OptimizeError> {
    // Error outcomes may carry empty vectors (see `Evaluation`).
    if got == expected || (got == 0 && matches!(outcome, Outcome::Error { .. })) {
        Ok(())
    } else {
        Err(OptimizeError::EvaluationShape {
            design_id,
            what,
            got,
            expected,
        })
    }
}

/// Validate run settings, naming the bad one.
fn validate_settings(problem: &Problem, settings: &RunSettings) -> Result<(), OptimizeError> {
    let mut p = problem.clone();
    p.swarm = settings.swarm.clone();
    p.mopso = settings.mopso.clone();
    p.validate()?;
    if settings.stop_after_iterations == Some(0) {
        return Err(OptimizeError::InvalidSetting {
            field: "stop_after_iterations",
            value: "0".into(),
            reason: "must be at least 1 (or absent)".into(),
        });
    }
    if settings.resume && settings.db_path.is_none() {
        return Err(OptimizeError::InvalidSetting {
            field: "resume",
            value: "true".into(),
            reason: "resuming needs a database path".into(),
        });
    }
    Ok(())
}

/// Run the optimization.
///
/// `progress` is called after every iteration (replayed or evaluated). The
/// evaluator's objective and constraint names must equal the problem's, in
/// order. Errors: invalid settings, a name mismatch, an evaluation of the
/// wrong shape, database trouble or a resume that does not match.
pub fn optimize(
    problem: &Problem,
    evaluator: &dyn Evaluator,
    settings: &RunSettings,
    progress: &mut dyn FnMut(&Progress),
) -> Result<RunResult, OptimizeError> {
    optimize_on(problem, evaluator, settings, &Threads::global(), progress)
}

/// [`optimize`], each iteration's designs evaluated on `batch`. Only this
/// process's `batch.map` calls evaluate: the swarm, the database and the
/// progress stay here.
pub fn optimize_on(
    problem: &Problem,
    evaluator: &dyn Evaluator,
    settings: &RunSettings,
    batch: &impl Batch,
    progress: &mut dyn FnMut(&Progress),
) -> Result<RunResult, OptimizeError> {
    validate_settings(problem, settings)?;
    let objective_names = evaluator.objective_names();
    let constraint_names = evaluator.constraint_names();
    let output_names = evaluator.output_names();
    check_names(
        "objectives",
        &objective_names,
        problem.objectives.iter().map(|o| o.name.as_str()).collect(),
    )?;
    check_names(
        "constraints",
        &constraint_names,
        problem.constraints.iter().map(|c| c.name.as_str()).collect(),
    )?;

    let swarm = &settings.swarm;
    let n = swarm.particles;
    let names = [&objective_names, &constraint_names, &output_names];
    let (mut db, stored) = open_database(problem, settings, names)?;
    let mut replay = complete_iterations(stored, n);

    let limit = settings
        .stop_after_iterations
        .unwrap_or(usize::MAX)
        .min(swarm.iterations);
    let mut all: Vec<EvaluatedDesign> = Vec::with_capacity(n * swarm.iterations);
    let mut counts = Counts::default();
    let mut best: Option<usize> = None;
    let mut history = Vec::with_capacity(swarm.iterations);
    let mut replayed = 0;

    let mut batch =
        |iteration: usize, positions: &[Vec<f64>]| -> Result<Option<Vec<Fitness>>, OptimizeError> {
            // Stop before an iteration: the one before it is committed whole.
            if iteration >= limit || settings.stop.is_set() {
                return Ok(None);
            }
            let from_db = replay.get(iteration).is_some();
            let designs: Vec<EvaluatedDesign> = if let Some(stored) = replay.get_mut(iteration) {
                check_replay(stored, positions, iteration, settings)?;
                replayed += 1;
                let mut designs = std::mem::take(stored);
                for d in &mut designs {
                    d.violation = d.evaluation.total_violation();
                    d.weighted = problem.weighted_objective(&d.evaluation.objectives);
                }
                designs
            } else {
                let designs = evaluate_iteration(
                    problem,
                    evaluator,
                    batch,
                    positions,
                    iteration,
                    n,
                    output_names.len(),
                )?;
                if let Some(db) = db.as_mut() {
                    db.write_iteration(&designs)?;
                }
                designs
            };
            let mut fit = Vec::with_capacity(n);
            let mut feasible = 0;
            for d in designs {
                counts.add(&d.evaluation.outcome);
                if d.violation <= 0.0 {
                    feasible += 1;
                }
                let mut scores = Vec::with_capacity(problem.objectives.len());
                problem.scores_into(&d.evaluation.objectives, &mut scores);
                if scores.len() != problem.objectives.len() {
                    scores.resize(problem.objectives.len(), f64::INFINITY);
                }
                fit.push(Fitness {
                    id: d.id,
                    violation: d.violation,
                    weighted: d.weighted,
                    scores,
                });
                let better = match best {
                    None => true,
                    Some(b) => d.better_than(&all[b]),
                };
                all.push(d);
                if better {
                    best = Some(all.len() - 1);
                }
            }
            let (bw, bv) = best.map_or((f64::INFINITY, f64::INFINITY), |b| {
                (all[b].weighted, all[b].violation)
            });
            history.push(IterationSummary {
                iteration,
                best_weighted: bw,
                best_violation: bv,
                feasible,
                counts,
            });
            progress(&Progress {
                iteration,
                iterations: swarm.iterations,
                counts,
                best: best.map(|b| &all[b]),
                replayed: from_db,
            });
            Ok(Some(fit))
        };
    let run = match settings.mode {
        Mode::Pso => run_pso(problem, swarm, &mut batch)?,
        Mode::Mopso => run_mopso(problem, swarm, &settings.mopso, &mut batch)?,
    };
    let archive_indices = run
        .leaders
        .iter()
        .map(|&id| (id - 1) as usize)
        .filter(|&i| i < all.len())
        .collect();
    Ok(RunResult {
        mode: settings.mode,
        counts,
        best_index: best,
        archive_indices,
        history,
        iterations_done: run.iterations_done,
        iterations_replayed: replayed,
        completed: run.iterations_done == swarm.iterations,
        output_names,
        evaluations: all,
    })
}

/// The run's design database, if it has one, and the evaluations stored
/// in it (for `--resume`); `names` are the evaluator's objective,
/// constraint and output names.
fn open_database(
    problem: &Problem,
    settings: &RunSettings,
    [objective_names, constraint_names, output_names]: [&Vec<String>; 3],
) -> Result<(Option<DesignDatabase>, Vec<EvaluatedDesign>), OptimizeError> {
    let Some(path) = &settings.db_path else {
        return Ok((None, Vec::new()));
    };
    let record = RunRecord {
        problem_toml: problem.to_toml_string(),
        mode: settings.mode.label().to_string(),
        settings_json: settings_json(settings),
        variable_names: problem.variables.iter().map(|v| v.name.clone()).collect(),
        objective_names: objective_names.clone(),
        constraint_names: constraint_names.clone(),
        output_names: output_names.clone(),
        fingerprint: settings.fingerprint.clone(),
    };
    let (db, stored) = DesignDatabase::open_for_run(path, &record, settings.resume)?;
    Ok((Some(db), stored))
}

/// The stored evaluations grouped by iteration, complete iterations of
/// `n` particles only (a run killed mid-iteration replays up to the last
/// committed one).
fn complete_iterations(stored: Vec<EvaluatedDesign>, n: usize) -> Vec<Vec<EvaluatedDesign>> {
    let mut replay: Vec<Vec<EvaluatedDesign>> = Vec::new();
    for d in stored {
        if d.iteration == replay.len() && d.particle == 0 {
            replay.push(Vec::with_capacity(n));
        }
        let current = replay.len();
        if let Some(last) = replay.last_mut()
            && d.iteration + 1 == current
            && d.particle == last.len()
        {
            last.push(d);
        }
    }
    while replay.last().is_some_and(|it| it.len() != n) {
        replay.pop();
    }
    replay
}

/// A replayed iteration's stored designs must be the positions the swarm
/// regenerates, bit for bit.
fn check_replay(
    stored: &[EvaluatedDesign],
    positions: &[Vec<f64>],
    iteration: usize,
    settings: &RunSettings,
) -> Result<(), OptimizeError> {
    for (p, (d, x)) in stored.iter().zip(positions).enumerate() {
        let same = d.x.len() == x.len() && d.x.iter().zip(x).all(|(a, b)| a.to_bits() == b.to_bits());
        if !same {
            return Err(OptimizeError::ResumeMismatch {
                path: settings
                    .db_path
                    .as_ref()
                    .map(|p| p.display().to_string())
                    .unwrap_or_default(),
                field: format!("design of iteration {iteration}, particle {p}"),
                detail: format!("stored {:?}, regenerated {:?}", d.x, x),
            });
        }
    }
    Ok(())
}

/// Evaluate one iteration's positions on `batch`, each checked for the
/// problem's shape; `n` particles per iteration number the designs.
#[allow(clippy::too_many_arguments)]
fn evaluate_iteration(
    problem: &Problem,
    evaluator: &dyn Evaluator,
    batch: &impl Batch,
    positions: &[Vec<f64>],
    iteration: usize,
    n: usize,
    n_outputs: usize,
) -> Result<Vec<EvaluatedDesign>, OptimizeError> {
    let evals: Vec<Evaluation> = crate::evaluation::evaluate_batch(batch, evaluator, positions);
    let mut designs = Vec::with_capacity(n);
    for (p, (x, e)) in positions.iter().zip(evals).enumerate() {
        let id = (iteration * n + p + 1) as u64;
        check_shape(
            id,
            "objectives",
            e.objectives.len(),
            problem.objectives.len(),
            &e.outcome,
        )?;
        check_shape(
            id,
            "constraints",
            e.constraints.len(),
            problem.constraints.len(),
            &e.outcome,
        )?;
        check_shape(id, "outputs", e.outputs.len(), n_outputs, &e.outcome)?;
        designs.push(EvaluatedDesign {
            id,
            iteration,
            particle: p,
            x: x.clone(),
            violation: e.total_violation(),
            weighted: problem.weighted_objective(&e.objectives),
            evaluation: e,
        });
    }
    Ok(designs)
}

/// The settings that must match on resume, as JSON.
fn settings_json(settings: &RunSettings) -> String {
    #[derive(Serialize)]
    struct Stored<'a> {
        mode: Mode,
        swarm: &'a SwarmSettings,
        mopso: &'a MopsoSettings,
    }
    serde_json::to_string(&Stored {
        mode: settings.mode,
        swarm: &settings.swarm,
        mopso: &settings.mopso,
    })
    .unwrap_or_default()
}
