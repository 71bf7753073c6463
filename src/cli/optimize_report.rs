//! `lvmdo optimize`'s report: the run summary as Markdown and JSON, the
//! designs' tables beside the article's (its numbers from
//! `lvmdo_mdo::article`), and the SVG plots.

use std::fmt::Write as _;

use lvmdo::mdo::article::{self, OPTIMIZATION_RUN as RUN, TABLE_6_HYBRID, TABLE_6_ORIGINAL};
use lvmdo::mdo::driver::{EvaluatedDesign, Mode, RunResult};
use lvmdo::mdo::evaluation::Outcome;
use lvmdo::mdo::evaluator::Output;
use lvmdo::mdo::problem::Problem;
use serde_json::{Value, json};

use super::plot::{Chart, Figure, PALETTE, Points, SIZE, Series, legend};

/// A design's key output `o`, if the run has it.
pub(super) fn output(d: &EvaluatedDesign, names: &[String], o: Output) -> Option<f64> {
    o.of(names, &d.evaluation.outputs)
}

/// A count with its thousands grouped by a space, as the article prints them.
fn grouped(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, ch) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(' ');
        }
        out.push(ch);
    }
    out
}

fn design_json(problem: &Problem, d: &EvaluatedDesign, names: &[String]) -> Value {
    let mut m = serde_json::Map::new();
    m.insert("id".into(), json!(d.id));
    m.insert("outcome".into(), json!(d.evaluation.outcome.label()));
    let vars: serde_json::Map<String, Value> = problem
        .variables
        .iter()
        .zip(&d.x)
        .map(|(v, x)| (v.name.clone(), json!(x)))
        .collect();
    m.insert("variables".into(), Value::Object(vars));
    for (k, n) in names.iter().enumerate() {
        m.insert(n.clone(), json!(d.evaluation.outputs.get(k)));
    }
    m.insert("violation".into(), json!(d.violation));
    m.insert("weighted_objective".into(), json!(d.weighted));
    Value::Object(m)
}

pub(super) fn summary_json(
    problem: &Problem,
    r: &RunResult,
    wall_s: f64,
    reference: &lvmdo::mdo::coupled::CoupledEvaluation,
    hardware: &str,
    warnings: &[String],
) -> Value {
    let names = &r.output_names;
    let feasible: Vec<Value> = r
        .evaluations
        .iter()
        .filter(|d| matches!(d.evaluation.outcome, Outcome::Feasible))
        .map(|d| design_json(problem, d, names))
        .collect();
    json!({
        "mode": r.mode.label(),
        "hardware": hardware,
        "warnings": warnings,
        "evaluations": r.counts.total(),
        "feasible": r.counts.feasible,
        "infeasible": r.counts.infeasible,
        "errors": r.counts.errors,
        "completed": r.completed,
        "iterations_done": r.iterations_done,
        "iterations_replayed": r.iterations_replayed,
        "best": r.best().map(|d| design_json(problem, d, names)),
        "feasible_designs": feasible,
        "archive": r.archive().iter().map(|d| design_json(problem, d, names)).collect::<Vec<_>>(),
        "original_stage": reference.last_stage,
        "article": { "evaluations": RUN.evaluations, "feasible": RUN.feasible,
                     "infeasible": RUN.infeasible, "errors": RUN.errors,
                     "best": { "isp_s": D20245.isp_s, "it_over_w0_s": TABLE_6_HYBRID.it_over_w0_s,
                               "altitude_m": D20245.altitude_km * 1e3,
                               "velocity_m_s": D20245.velocity_m_s,
                               "flight_path_angle_deg": D20245.flight_path_angle_deg } },
        "wall_s": wall_s,
        "evaluations_per_s": r.counts.total() as f64 / wall_s,
    })
}

pub(super) fn summary_markdown(
    problem: &Problem,
    r: &RunResult,
    wall_s: f64,
    reference: &lvmdo::mdo::coupled::CoupledEvaluation,
    db: &std::path::Path,
    hardware: &str,
) -> String {
    let mut s = markdown_header(problem, r, wall_s, db, hardware);
    let feasible = distinct_feasible(problem, r);
    s += &markdown_feasible(problem, r, &feasible, reference, hardware);
    if let Some(b) = r.best() {
        s += &markdown_best(problem, r, b, reference);
    }
    if r.mode == Mode::Mopso {
        let _ = writeln!(s, "\nPareto archive: {} designs.", r.archive_indices.len());
    }
    s
}

/// The run's title, hardware, counts and timing, against the article's counts.
fn markdown_header(
    problem: &Problem,
    r: &RunResult,
    wall_s: f64,
    db: &std::path::Path,
    hardware: &str,
) -> String {
    let mut s = String::new();
    let c = r.counts;
    let _ = writeln!(s, "# lvmdo optimize: {} ({})\n", problem.name, r.mode.label());
    let _ = writeln!(s, "Hybrid-stage hardware preset: `{hardware}`.\n");
    let _ = writeln!(
        s,
        "{} evaluations ({} iterations replayed from the database, {} evaluated now) in {:.1} s; \
         {:.1} new evaluations per second; design database: {}\n",
        c.total(),
        r.iterations_replayed,
        r.iterations_done - r.iterations_replayed,
        wall_s,
        (r.iterations_done - r.iterations_replayed) as f64 * problem.swarm.particles as f64 / wall_s,
        db.display()
    );
    let _ = writeln!(
        s,
        "| outcome | lvmdo | article (of {}) |\n|---|---:|---:|",
        grouped(RUN.evaluations)
    );
    let _ = writeln!(s, "| feasible | {} | {} |", c.feasible, grouped(RUN.feasible));
    let _ = writeln!(
        s,
        "| infeasible | {} | {} |",
        c.infeasible,
        grouped(RUN.infeasible)
    );
    let _ = writeln!(s, "| error | {} | {} |\n", c.errors, grouped(RUN.errors));
    s
}

/// The feasible designs, best weighted objective first, one of each
/// (a converged swarm revisits one point).
fn distinct_feasible<'a>(problem: &Problem, r: &'a RunResult) -> Vec<&'a EvaluatedDesign> {
    let mut feasible: Vec<&EvaluatedDesign> = r
        .evaluations
        .iter()
        .filter(|d| matches!(d.evaluation.outcome, Outcome::Feasible))
        .collect();
    feasible.sort_by(|a, b| a.weighted.total_cmp(&b.weighted));
    // Distinct designs (a converged swarm revisits one point): two designs
    // are the same here when every variable agrees to 0.5 % of its range.
    let mut seen = std::collections::HashSet::new();
    feasible.retain(|d| {
        let key: Vec<i64> =
            d.x.iter()
                .zip(&problem.variables)
                .map(|(x, v)| ((x - v.lower) / (v.upper - v.lower) * 200.0).round() as i64)
                .collect();
        seen.insert(key)
    });
    feasible
}

/// The feasible designs' tables (by weighted objective, by It/w0) beside
/// the article's Table 4, and the verdict against the original stage.
fn markdown_feasible(
    problem: &Problem,
    r: &RunResult,
    feasible: &[&EvaluatedDesign],
    reference: &lvmdo::mdo::coupled::CoupledEvaluation,
    hardware: &str,
) -> String {
    let mut s = String::new();
    let names = &r.output_names;
    let _ = writeln!(
        s,
        "## Feasible designs (article Table 4): {} distinct, best 10 by weighted objective\n",
        feasible.len()
    );
    if feasible.is_empty() {
        let _ = writeln!(s, "None found.");
        if let Some(b) = r.best() {
            let _ = writeln!(
                s,
                "The least-violating design is #{} (total violation {:.4}): {}.",
                b.id,
                b.violation,
                match &b.evaluation.outcome {
                    Outcome::Infeasible { violated } => violated
                        .iter()
                        .map(|(n, g)| format!("{n} by {g:.3}"))
                        .collect::<Vec<_>>()
                        .join(", "),
                    o => o.label().to_string(),
                }
            );
        }
    } else {
        s += &design_table(problem, names, feasible.iter().take(10).copied());
        let d = |d: &article::FeasibleDesign| {
            format!(
                "#{} Isp {} s, V {} m/s, γ {}°, h {} km",
                d.id,
                d.isp_s,
                d.velocity_m_s,
                minus(d.flight_path_angle_deg),
                d.altitude_km
            )
        };
        let _ = writeln!(
            s,
            "\nArticle Table 4: {}; {}.",
            d(&article::TABLE_4[0]),
            d(&article::TABLE_4[1])
        );
        let it = |d: &EvaluatedDesign| output(d, names, Output::ItOverW0S).unwrap_or(f64::NAN);
        let mut by_it = feasible.to_vec();
        by_it.sort_by(|a, b| it(b).total_cmp(&it(a)));
        let _ = writeln!(s, "\nFeasible designs with the highest It/w0:\n");
        s += &design_table(problem, names, by_it.iter().take(5).copied());
        if let (Some(top), Some(orig)) = (by_it.first(), reference.last_stage) {
            let o = |n: Output| output(top, names, n).unwrap_or(f64::NAN);
            let fraction = |m_p: f64, m_0: f64| m_p / m_0;
            let verdict = if it(top) > orig.it_over_w0_s {
                format!(
                    "Design #{} beats the original stage's It/w0 ({:.1} s against {:.1} s)",
                    top.id,
                    it(top),
                    orig.it_over_w0_s
                )
            } else {
                format!(
                    "No feasible design beats the original stage's It/w0 ({:.1} s): the best is #{} at {:.1} s",
                    orig.it_over_w0_s,
                    top.id,
                    it(top)
                )
            };
            let _ = writeln!(
                s,
                "\n{verdict} (hardware preset `{hw}`). Its Isp is {:+.1} % against the original ({:.2} s against \
                 {:.2} s); its inert mass is {:.1} kg ({:.1} kg of it unburned fuel) against the original stage's \
                 {:.1} kg, a propellant fraction of {:.3} against {:.3} (stage mass {:.1} kg for {:.1} kg of \
                 propellant burned). `lvmdo mass --hybrid --breakdown --hardware {hw}` with the design's motor \
                 variables lists every inert item.",
                100.0 * (o(Output::IspS) / orig.isp_s - 1.0),
                o(Output::IspS),
                orig.isp_s,
                o(Output::InertMassKg),
                o(Output::FuelResidualKg),
                orig.inert_mass_kg,
                fraction(o(Output::PropellantMassKg), o(Output::StageMassKg)),
                fraction(orig.propellant_mass_kg, orig.stage_mass_kg),
                o(Output::StageMassKg),
                o(Output::PropellantMassKg),
                hw = hardware
            );
        }
    }
    s
}

/// The best design against the target and the original stage (the
/// article's Tables 5 and 6).
fn markdown_best(
    problem: &Problem,
    r: &RunResult,
    b: &EvaluatedDesign,
    reference: &lvmdo::mdo::coupled::CoupledEvaluation,
) -> String {
    let mut s = String::new();
    let names = &r.output_names;
    {
        let o = |n: Output| output(b, names, n).unwrap_or(f64::NAN);
        let _ = writeln!(
            s,
            "\n## Best design #{} ({}) against the target and the original stage (article Tables 5–6)\n",
            b.id,
            b.evaluation.outcome.label()
        );
        let t = 741.2;
        let v = lvmdo::mdo::target::OrbitTarget::minotaur_i().velocity_m_s;
        let _ = writeln!(
            s,
            "| quantity | target | lvmdo best | article #20245 |\n|---|---:|---:|---:|"
        );
        let _ = writeln!(
            s,
            "| h, km | {t} | {:.1} ({:+.3} %) | {} (+{} %) |",
            o(Output::AltitudeM) / 1e3,
            100.0 * (o(Output::AltitudeM) / 1e3 - t) / t,
            D20245.altitude_km,
            article::TABLE_5_ALTITUDE_ERROR_PERCENT
        );
        let _ = writeln!(
            s,
            "| V, m/s | {v:.1} | {:.1} ({:+.3} %) | {} (−{} %) |",
            o(Output::VelocityMS),
            100.0 * (o(Output::VelocityMS) - v) / v,
            D20245.velocity_m_s,
            article::TABLE_5_VELOCITY_ERROR_PERCENT
        );
        let _ = writeln!(
            s,
            "| γ, deg | 0 | {:.4} | {} |\n",
            o(Output::FlightPathAngleDeg),
            minus(article::TABLE_5_FLIGHT_PATH_ANGLE_DEG)
        );
        let ls = reference.last_stage;
        let orig =
            |f: fn(&lvmdo::mdo::coupled::LastStageSummary) -> f64| ls.as_ref().map(f).unwrap_or(f64::NAN);
        let _ = writeln!(
            s,
            "| last stage | lvmdo original | lvmdo best | article Minotaur-I | article #20245 |\n|---|---:|---:|---:|---:|"
        );
        let best_propellant = if o(Output::Hybrid) > 0.5 {
            "LOX/HTPB"
        } else {
            "HTPB (solid)"
        };
        let _ = writeln!(
            s,
            "| propellant | HTPB (solid) | {best_propellant} | {} | {} |",
            TABLE_6_ORIGINAL.propellant, TABLE_6_HYBRID.propellant
        );
        let _ = writeln!(
            s,
            "| m_p, kg | {:.1} | {:.1} | {} | {} |",
            orig(|l| l.propellant_mass_kg),
            o(Output::PropellantMassKg),
            TABLE_6_ORIGINAL.propellant_mass_kg,
            TABLE_6_HYBRID.propellant_mass_kg
        );
        let _ = writeln!(
            s,
            "| L*, m | {:.2} | {:.2} | {} | {} |",
            orig(|l| l.stage_length_m),
            o(Output::StageLengthM),
            TABLE_6_ORIGINAL.stage_length_m,
            TABLE_6_HYBRID.stage_length_m
        );
        let _ = writeln!(
            s,
            "| T (mean, vacuum), kN | {:.2} | {:.2} | {} (peak) | {} |",
            orig(|l| l.thrust_avg_n) / 1e3,
            o(Output::ThrustAvgN) / 1e3,
            TABLE_6_ORIGINAL.thrust_kn,
            TABLE_6_HYBRID.thrust_kn
        );
        let _ = writeln!(
            s,
            "| Isp, s | {:.2} | {:.2} | {} | {} |",
            orig(|l| l.isp_s),
            o(Output::IspS),
            TABLE_6_ORIGINAL.isp_s,
            TABLE_6_HYBRID.isp_s
        );
        let _ = writeln!(
            s,
            "| t_burn, s | {:.2} | {:.2} | {} | {} |",
            orig(|l| l.burn_time_s),
            problem
                .variable_index("t_burn_s")
                .ok()
                .and_then(|k| b.x.get(k).copied())
                .unwrap_or(f64::NAN),
            TABLE_6_ORIGINAL.burn_time_s,
            TABLE_6_HYBRID.burn_time_s
        );
        let _ = writeln!(
            s,
            "| It/w0, s | {:.1} | {:.1} | {} | {} |",
            orig(|l| l.it_over_w0_s),
            o(Output::ItOverW0S),
            TABLE_6_ORIGINAL.it_over_w0_s,
            TABLE_6_HYBRID.it_over_w0_s
        );
        let _ = write!(s, "\nDesign variables:");
        for (v, x) in problem.variables.iter().zip(&b.x) {
            let _ = write!(s, " {} = {x:.5};", v.name);
        }
        let _ = writeln!(s);
    }
    s
}

/// A Markdown table of designs: variables and the key outputs.
fn design_table<'a>(
    problem: &Problem,
    names: &[String],
    designs: impl Iterator<Item = &'a EvaluatedDesign>,
) -> String {
    let mut s = String::new();
    let _ = write!(s, "| id |");
    for v in &problem.variables {
        let _ = write!(s, " {} |", v.name);
    }
    let _ = writeln!(s, " Isp, s | It/w0, s | V, m/s | γ, deg | h, km |");
    let _ = writeln!(
        s,
        "|---|{}---:|---:|---:|---:|---:|",
        "---:|".repeat(problem.variables.len())
    );
    for d in designs {
        let _ = write!(s, "| {} |", d.id);
        for x in &d.x {
            let _ = write!(s, " {x:.4} |");
        }
        let o = |n: Output| output(d, names, n).unwrap_or(f64::NAN);
        let _ = writeln!(
            s,
            " {:.2} | {:.1} | {:.1} | {:.4} | {:.1} |",
            o(Output::IspS),
            o(Output::ItOverW0S),
            o(Output::VelocityMS),
            o(Output::FlightPathAngleDeg),
            o(Output::AltitudeM) / 1e3
        );
    }
    s
}

/// The figures of `--out` and of the report: convergence, the designs'
/// insertion errors, the design variables of the feasible designs, the
/// Pareto front, and the best design's flight against the reference's
/// (`best`, its full evaluation).
pub(super) fn figures(
    problem: &Problem,
    r: &RunResult,
    best: Option<&lvmdo::mdo::coupled::CoupledEvaluation>,
    reference: &lvmdo::mdo::coupled::CoupledEvaluation,
) -> anyhow::Result<Vec<Figure>> {
    let mut figures = vec![convergence(r)?];
    figures.extend(design_errors(r)?);
    if let Some(f) = parallel_coordinates(problem, r)? {
        figures.push(f);
    }
    figures.push(pareto_front(r)?);
    if let Some(best) = best {
        figures.extend(best_histories(best, reference)?);
    }
    Ok(figures)
}

/// `convergence.svg`: the best design so far, by Deb's rules.
fn convergence(r: &RunResult) -> anyhow::Result<Figure> {
    let conv_w: Vec<(f64, f64)> = r
        .history
        .iter()
        .filter(|h| h.best_weighted.is_finite())
        .map(|h| (h.iteration as f64, h.best_weighted))
        .collect();
    let conv_v: Vec<(f64, f64)> = r
        .history
        .iter()
        .filter(|h| h.best_violation.is_finite())
        .map(|h| (h.iteration as f64, h.best_violation))
        .collect();
    Chart::new(
        "Convergence: best design so far (Deb's rules)",
        "iteration",
        "weighted objective / total violation",
    )
    .lines(vec![
        Series {
            label: "weighted objective",
            points: &conv_w,
        },
        Series {
            label: "total violation",
            points: &conv_v,
        },
    ])
    .figure("convergence.svg")
}

/// The cells of the grid that thins the infeasible designs' scatter: one
/// point is drawn per occupied cell (the first design in it, in id order),
/// which bounds the drawing at `GRID.0 × GRID.1` points whatever the
/// number of designs, and keeps the cloud's extent and holes.
const GRID: (usize, usize) = (150, 100);

/// The first point of each occupied cell of [`GRID`] over the points'
/// bounding box (all points when they are fewer than the cells).
fn thinned(points: &[(f64, f64)]) -> Points {
    if points.len() <= GRID.0 * GRID.1 / 4 {
        return points.to_vec();
    }
    let (mut x, mut y) = (
        (f64::INFINITY, f64::NEG_INFINITY),
        (f64::INFINITY, f64::NEG_INFINITY),
    );
    for &(a, b) in points {
        x = (x.0.min(a), x.1.max(a));
        y = (y.0.min(b), y.1.max(b));
    }
    let cell = |v: f64, (lo, hi): (f64, f64), n: usize| {
        if hi > lo {
            (((v - lo) / (hi - lo) * n as f64) as usize).min(n - 1)
        } else {
            0
        }
    };
    let mut taken = vec![false; GRID.0 * GRID.1];
    points
        .iter()
        .copied()
        .filter(|&(a, b)| {
            let k = cell(a, x, GRID.0) * GRID.1 + cell(b, y, GRID.1);
            !std::mem::replace(&mut taken[k], true)
        })
        .collect()
}

/// `designs_dh_dv.svg` and `designs_dh_gamma.svg`: the designs near the
/// target, feasible (every one) and infeasible (thinned to a grid). Near:
/// within 20 % in altitude and velocity, the window widened to 50 % and then
/// 100 % when fewer than half the designs that reached an insertion state
/// fall inside it (a run far from the target still shows its cloud).
fn design_errors(r: &RunResult) -> anyhow::Result<[Figure; 2]> {
    let names = &r.output_names;
    let t = lvmdo::mdo::target::OrbitTarget::minotaur_i();
    // (feasible, Δh %, ΔV %, γ deg) of every design with an insertion state.
    let errors: Vec<DesignError> = r
        .evaluations
        .iter()
        .filter_map(|d| {
            let h = output(d, names, Output::AltitudeM)?;
            let v = output(d, names, Output::VelocityMS)?;
            let g = output(d, names, Output::FlightPathAngleDeg)?;
            let dh = 100.0 * (h - t.altitude_m) / t.altitude_m;
            let dv = 100.0 * (v - t.velocity_m_s) / t.velocity_m_s;
            let feasible = matches!(d.evaluation.outcome, Outcome::Feasible);
            [dh, dv, g]
                .iter()
                .all(|x| x.is_finite())
                .then_some((feasible, dh, dv, g))
        })
        .collect();
    let inside = |w: f64, e: &DesignError| e.1.abs() < w && e.2.abs() < w;
    let window = [20.0, 50.0, 100.0]
        .into_iter()
        .find(|&w| 2 * errors.iter().filter(|e| inside(w, e)).count() >= errors.len())
        .unwrap_or(100.0);
    let pick = |feasible: bool, y: fn(&DesignError) -> f64| -> Points {
        errors
            .iter()
            .filter(|e| e.0 == feasible && inside(window, e))
            .map(|e| (e.1, y(e)))
            .collect()
    };
    let figure = |file: &str, title: &str, y_label: &str, y: fn(&DesignError) -> f64| {
        let (infeasible, feasible) = (pick(false, y), pick(true, y));
        let drawn = thinned(&infeasible);
        let label = if drawn.len() < infeasible.len() {
            format!(
                "infeasible ({} of {}, one per grid cell)",
                drawn.len(),
                infeasible.len()
            )
        } else {
            format!("infeasible ({})", infeasible.len())
        };
        let feasible_label = format!("feasible ({})", feasible.len());
        let title = format!("Designs within {window} % of the target: {title}");
        Chart::new(&title, "Δh, %", y_label)
            .points(vec![
                Series {
                    label: &label,
                    points: &drawn,
                },
                Series {
                    label: &feasible_label,
                    points: &feasible,
                },
            ])
            .figure(file)
    };
    Ok([
        figure(
            "designs_dh_dv.svg",
            "altitude and velocity errors",
            "ΔV, %",
            |e| e.2,
        )?,
        figure(
            "designs_dh_gamma.svg",
            "altitude error and flight-path angle",
            "γ, deg",
            |e| e.3,
        )?,
    ])
}

/// A design's (feasible, Δh %, ΔV %, γ deg).
type DesignError = (bool, f64, f64, f64);

/// `design_variables.svg`: parallel coordinates of the feasible designs'
/// variables, each on its bound's scale, the best design drawn over them;
/// `None` without a feasible design.
fn parallel_coordinates(problem: &Problem, r: &RunResult) -> anyhow::Result<Option<Figure>> {
    use plotters::prelude::*;
    let mut feasible = distinct_feasible(problem, r);
    let (mut which, mut label) = ("distinct feasible designs", "feasible designs");
    if feasible.is_empty() {
        // No feasible design: the least-violating ones show where the swarm went.
        let mut all: Vec<&EvaluatedDesign> = r.evaluations.iter().collect();
        all.sort_by(|a, b| {
            a.violation
                .total_cmp(&b.violation)
                .then(a.weighted.total_cmp(&b.weighted))
        });
        all.truncate(100);
        feasible = all;
        which = "least-violating designs (no design is feasible)";
        label = "least-violating designs";
    }
    if feasible.is_empty() || problem.variables.len() < 2 {
        return Ok(None);
    }
    let n = problem.variables.len();
    let scaled = |d: &EvaluatedDesign| -> Points {
        problem
            .variables
            .iter()
            .zip(&d.x)
            .enumerate()
            .map(|(k, (v, x))| (k as f64, (x - v.lower) / (v.upper - v.lower)))
            .collect()
    };
    let title = format!(
        "Design variables of the {} {which}, on the design box's scale",
        feasible.len()
    );
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE)?;
        let names: Vec<String> = problem
            .variables
            .iter()
            .map(|v| format!("{} [{}–{} {}]", v.name, v.lower, v.upper, v.unit))
            .collect();
        let mut chart = ChartBuilder::on(&root)
            .caption(&title, ("sans-serif", 20))
            .margin(20)
            .x_label_area_size(70)
            .y_label_area_size(85)
            .build_cartesian_2d(-0.2..(n as f64 - 0.8), 0.0..1.0)?;
        chart
            .configure_mesh()
            .x_labels(n)
            .x_label_formatter(&|x| {
                let k = x.round();
                if (x - k).abs() < 1e-6 && k >= 0.0 {
                    names.get(k as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .disable_x_mesh()
            .y_desc("position in the design box (0 = lower bound, 1 = upper)")
            .x_desc("design variable [lower–upper bound]")
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 16))
            .draw()?;
        for k in 0..n {
            chart.draw_series(LineSeries::new(
                [(k as f64, 0.0), (k as f64, 1.0)],
                RGBColor(150, 150, 150).stroke_width(1),
            ))?;
        }
        let line = PALETTE[0].mix(0.35);
        chart
            .draw_series(
                feasible
                    .iter()
                    .map(|d| PathElement::new(scaled(d), line.stroke_width(1))),
            )?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], line.stroke_width(2)));
        if let Some(best) = r.best() {
            let c = PALETTE[1];
            chart
                .draw_series(std::iter::once(PathElement::new(scaled(best), c.stroke_width(3))))?
                .label(format!("best design #{}", best.id))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(3)));
        }
        legend(&mut chart)?;
        root.present()?;
    }
    Ok(Some(Figure {
        file: "design_variables.svg".into(),
        title,
        svg,
    }))
}

/// `pareto_front.svg`: It/w0 against the summed orbit errors, of the
/// archive (MOPSO) or of all feasible designs (PSO).
fn pareto_front(r: &RunResult) -> anyhow::Result<Figure> {
    let front: Vec<(f64, f64)> = r
        .archive()
        .iter()
        .chain(
            r.evaluations
                .iter()
                .filter(|d| matches!(d.evaluation.outcome, Outcome::Feasible))
                .collect::<Vec<_>>()
                .iter(),
        )
        .filter(|d| d.evaluation.objectives.len() >= 4)
        .map(|d| {
            let o = &d.evaluation.objectives;
            (o[0], o[1] / 0.2 + o[2] + o[3])
        })
        .collect();
    Chart::new(
        "Pareto archive / feasible designs: It/w0 against the orbit error",
        "It/w0, s",
        "|γ|/0.2° + |Δh| % + |ΔV| %",
    )
    .points(vec![Series {
        label: "designs",
        points: &front,
    }])
    .figure("pareto_front.svg")
}

/// `best_altitude.svg`, `best_velocity.svg`, `best_flight_path_angle.svg`:
/// the best design's histories against the reference flight's.
fn best_histories(
    best: &lvmdo::mdo::coupled::CoupledEvaluation,
    reference: &lvmdo::mdo::coupled::CoupledEvaluation,
) -> anyhow::Result<Vec<Figure>> {
    let mut cases = Vec::new();
    for (label, ev) in [("reference (solid)", reference), ("best design", best)] {
        if let Some(f) = &ev.flight {
            cases.push((
                label,
                [
                    f.history
                        .iter()
                        .map(|s| (s.t_s, s.altitude_m / 1e3))
                        .collect::<Vec<_>>(),
                    f.history.iter().map(|s| (s.t_s, s.velocity_m_s)).collect(),
                    f.history
                        .iter()
                        .map(|s| (s.t_s, s.flight_path_angle_rad.to_degrees()))
                        .collect(),
                ],
            ));
        }
    }
    let mut figures = Vec::new();
    for (k, (file, y)) in [
        ("best_altitude.svg", "altitude, km"),
        ("best_velocity.svg", "velocity, m/s"),
        ("best_flight_path_angle.svg", "flight-path angle, deg"),
    ]
    .iter()
    .enumerate()
    {
        let s: Vec<Series<'_>> = cases
            .iter()
            .map(|(l, d)| Series {
                label: l,
                points: &d[k],
            })
            .collect();
        let mut f = Chart::new("Best design against the reference", "time since lift-off, s", y)
            .lines(s)
            .figure(file)?;
        f.title = format!("Best design against the reference: {y}");
        figures.push(f);
    }
    Ok(figures)
}

/// The article's design 20245 (Table 4).
const D20245: article::FeasibleDesign = article::TABLE_4[1];

/// A number as the article prints it, with a true minus sign.
fn minus(x: f64) -> String {
    format!("{x}").replace('-', "−")
}
