//! The studies and the optimizer through the `lvmdo` binary, at reduced size.

use std::process::Command;

fn lvmdo(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_lvmdo"))
        .args(args)
        .output()
        .expect("the lvmdo binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s).unwrap_or_else(|e| panic!("not JSON ({e}): {s}"))
}

#[test]
fn reference_flight_meets_the_orbit_constraints() {
    let (code, out, err) = lvmdo(&["reference", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    for key in [
        "altitude_m",
        "velocity_m_s",
        "flight_path_angle_deg",
        "inclination_deg",
        "constraints",
        "outcome",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    // The article's constraints (Eq. 10-12): the reference flight is feasible.
    assert_eq!(v["outcome"], "feasible", "{v}");
    for g in ["g1", "g2", "g3", "g4"] {
        assert!(v["constraints"][g].as_f64().unwrap() <= 0.0, "{g}: {v}");
    }
    let i = v["inclination_deg"].as_f64().unwrap();
    assert!((i - 98.3).abs() < 0.005, "inclination {i}");
}

#[test]
fn the_energy_management_yaw_leaves_the_orbit_in_the_target_plane() {
    // Stage 3 yaws out of the target plane and back (trajectory guidance
    // module docs); whatever the yaw, no out-of-plane velocity may be left
    // for stage 4's slow plane steering: the orbit's inclination is the
    // target's, 98.3° (reference/minotaur-i.md), in 6-DOF (the autopilot
    // lags through the swing) and 3-DOF (no lag). A fixed yaw back, split
    // at half the ideal velocity, left it at 98.24° (32.4°) and 98.25°
    // (10°) in 6-DOF.
    for yaw in ["10", "40"] {
        for dof in [None, Some("--three-dof")] {
            let mut args = vec!["reference", "--json", "--em-yaw-deg", yaw];
            args.extend(dof);
            let (code, out, err) = lvmdo(&args);
            assert_eq!(code, 0, "{err}");
            let i = json(&out)["inclination_deg"].as_f64().unwrap();
            assert!((i - 98.3).abs() < 0.005, "yaw {yaw}° {dof:?}: inclination {i}");
        }
    }
}

#[test]
fn studies_are_deterministic_and_write_outputs() {
    let dir = std::env::temp_dir().join(format!("lvmdo-dof-{}", std::process::id()));
    let d = dir.to_str().unwrap();
    let (code, out1, err) = lvmdo(&["dof", "--json", "--out", d]);
    assert_eq!(code, 0, "{err}");
    let (_, out2, _) = lvmdo(&["dof", "--json"]);
    assert_eq!(out1, out2, "running a study twice gives identical numbers");
    assert_eq!(json(&out1)["cases"].as_array().unwrap().len(), 2);
    for f in [
        "6_dof.csv",
        "3_dof.csv",
        "altitude.svg",
        "velocity.svg",
        "flight_path_angle.svg",
    ] {
        assert!(dir.join(f).exists(), "{f} not written");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn fidelity_study_has_the_five_cases() {
    let (code, out, err) = lvmdo(&["fidelity", "--json"]);
    assert_eq!(code, 0, "{err}");
    let cases = json(&out)["cases"].as_array().unwrap().clone();
    let labels: Vec<_> = cases
        .iter()
        .map(|c| c["case"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(
        labels,
        [
            "full model",
            "CG frozen",
            "inertia frozen",
            "constant aerodynamics",
            "all three"
        ]
    );
}

#[test]
fn an_unbuildable_hybrid_is_reported_not_panicked() {
    // A throat far too large for the 0.97 m case is rejected by propulsion.
    let (code, out, err) = lvmdo(&["reference", "--hybrid", "--throat-m", "0.9", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert_eq!(v["outcome"], "error", "{v}");
    assert!(v["outcome_detail"]["Error"]["discipline"].is_string(), "{v}");
}

#[test]
fn bad_study_input_exits_2() {
    let (code, _, err) = lvmdo(&["reference", "--hybrid", "--mr", "-1"]);
    assert_eq!(code, 2);
    assert!(err.contains("--mr"), "{err}");
}

#[test]
fn a_small_optimization_runs_resumes_and_refuses_bad_input() {
    let db = std::env::temp_dir().join(format!("lvmdo-opt-{}.db", std::process::id()));
    let _ = std::fs::remove_file(&db);
    let d = db.to_str().unwrap();
    let args = [
        "optimize",
        "--swarm",
        "6",
        "--iterations",
        "2",
        "--seed",
        "3",
        "--db",
        d,
        "--json",
        "--three-dof",
    ];
    let (code, out, err) = lvmdo(&args);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert_eq!(v["evaluations"], 12);
    let total =
        v["feasible"].as_u64().unwrap() + v["infeasible"].as_u64().unwrap() + v["errors"].as_u64().unwrap();
    assert_eq!(total, 12);
    // A best design exists (an object with its id and variables), and the
    // run took time.
    assert!(
        v["best"]["id"].as_u64().is_some(),
        "no best design: {}",
        v["best"]
    );
    assert!(v["best"]["variables"].is_object(), "{}", v["best"]);
    assert!(v["wall_s"].as_f64().is_some_and(|t| t > 0.0));
    // The same run again without --resume would overwrite it: refused.
    let before = std::fs::read(&db).unwrap();
    let (code, _, err) = lvmdo(&args);
    assert_eq!(code, 2, "{err}");
    assert_eq!(
        std::fs::read(&db).unwrap(),
        before,
        "the database was left as it was"
    );
    // Resuming a finished run replays it and gives the same best design.
    let mut resumed: Vec<&str> = args.to_vec();
    resumed.push("--resume");
    let (code, out2, err) = lvmdo(&resumed);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json(&out2)["best"], v["best"]);
    // A zero swarm is bad input.
    let (code, _, err) = lvmdo(&["optimize", "--swarm", "0", "--db", d]);
    assert_eq!(code, 2, "{err}");
    let _ = std::fs::remove_file(&db);
}

#[test]
fn mopso_and_plots_from_the_command_line() {
    // `--mode mopso` keeps a Pareto archive; `--out` writes the plots the
    // README lists. Reduced size, 3-DOF.
    let dir = std::env::temp_dir().join(format!("lvmdo-mopso-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let db = dir.join("m.db");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("plots");
    let (code, stdout, err) = lvmdo(&[
        "optimize",
        "--mode",
        "mopso",
        "--swarm",
        "6",
        "--iterations",
        "2",
        "--three-dof",
        "--json",
        "--db",
        db.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v = json(&stdout);
    assert_eq!(v["mode"], "mopso");
    assert_eq!(v["evaluations"], 12);
    assert!(v["archive"].is_array());
    for f in [
        "convergence.svg",
        "designs_dh_dv.svg",
        "designs_dh_gamma.svg",
        "pareto_front.svg",
    ] {
        let len = std::fs::metadata(out.join(f)).map(|m| m.len()).unwrap_or(0);
        assert!(len > 200, "{f}: {len} bytes");
    }
    // `designs --json` reads the run back: the counts add up and the run's
    // fingerprint comes along.
    let (code, stdout, err) = lvmdo(&["designs", "--db", db.to_str().unwrap(), "--json"]);
    assert_eq!(code, 0, "{err}");
    let d = json(&stdout);
    assert_eq!(d["counts"]["evaluations"], 12);
    assert_eq!(d["designs"].as_array().unwrap().len(), 12);
    assert_eq!(d["fingerprint"]["dof"], "3-DOF");
    assert!(d["designs"][0]["id"].is_u64());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_database_is_readable_while_optimize_writes_it() {
    // A longer run in the background; `designs` reads the file meanwhile
    // (SQLite's readers do not block on the writer between iterations).
    let dir = std::env::temp_dir().join(format!("lvmdo-live-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let db = dir.join("live.db");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_lvmdo"))
        .args([
            "optimize",
            "--swarm",
            "8",
            "--iterations",
            "12",
            "--three-dof",
            "--json",
            "--db",
        ])
        .arg(&db)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let mut reads = 0;
    let start = std::time::Instant::now();
    while child.try_wait().unwrap().is_none() && start.elapsed().as_secs() < 120 {
        if db.exists() {
            let (code, stdout, err) = lvmdo(&["designs", "--db", db.to_str().unwrap(), "--json"]);
            if code == 0 {
                let n = json(&stdout)["counts"]["evaluations"].as_u64().unwrap();
                assert!(n.is_multiple_of(8), "only whole iterations are visible: {n}");
                reads += 1;
            } else {
                // The file exists before its schema is committed.
                assert_eq!(code, 2, "{err}");
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    assert!(child.wait().unwrap().success());
    assert!(reads > 0, "no read happened while the run was going");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn threads_and_a_kill_with_resume_do_not_change_the_result() {
    // The coupled study on 1 thread, on 2 threads, and on 2 threads killed
    // (SIGKILL) after a few iterations and resumed: the same designs, bit
    // for bit.
    let dir = std::env::temp_dir().join(format!("lvmdo-threads-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let args = |threads: &'static str, db: &std::path::Path| -> Vec<String> {
        let mut a: Vec<String> = [
            "optimize",
            "--swarm",
            "6",
            "--iterations",
            "40",
            "--seed",
            "11",
            "--three-dof",
            "--json",
            "--threads",
            threads,
            "--db",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        a.push(db.to_string_lossy().into_owned());
        a
    };
    // The run's JSON without its timing and replay counts, and the count of
    // iterations replayed from the database.
    let run = |a: &[String]| {
        let refs: Vec<&str> = a.iter().map(String::as_str).collect();
        let (code, out, err) = lvmdo(&refs);
        assert_eq!(code, 0, "{err}");
        let mut v = json(&out);
        let replayed = v["iterations_replayed"].as_u64().unwrap();
        for k in [
            "wall_s",
            "evaluations_per_s",
            "iterations_replayed",
            "iterations_done",
        ] {
            v.as_object_mut().unwrap().remove(k);
        }
        (v, replayed)
    };
    let (one, _) = run(&args("1", &dir.join("a.db")));
    let (two, _) = run(&args("2", &dir.join("b.db")));
    assert_eq!(one, two, "1 and 2 threads");
    // Kill a run once its database holds two iterations, then resume it.
    let db = dir.join("c.db");
    let a = args("2", &db);
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_lvmdo"))
        .args(&a)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let start = std::time::Instant::now();
    loop {
        assert!(
            start.elapsed().as_secs() < 120,
            "the run never reached two iterations"
        );
        if db.exists() {
            let (code, out, _) = lvmdo(&["designs", "--db", db.to_str().unwrap(), "--json"]);
            if code == 0 && json(&out)["counts"]["evaluations"].as_u64().unwrap() >= 12 {
                break;
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert!(
        child.try_wait().unwrap().is_none(),
        "the run ended before it could be killed"
    );
    child.kill().unwrap();
    let _ = child.wait();
    // The resume (which rolls back a write the kill cut short) replays what
    // was kept: at least the two iterations seen, fewer than all 150. (A
    // read-only `designs` straight after the kill may meet that unfinished
    // write, so the count comes from the resume.)
    let mut resumed = a.clone();
    resumed.push("--resume".into());
    let (after, replayed) = run(&resumed);
    assert!(
        (2..150).contains(&replayed),
        "killed before the end ({replayed} of 150 kept)"
    );
    assert_eq!(one, after, "killed and resumed");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn reference_reports_losses_loads_and_event_geometry() {
    let (code, out, err) = lvmdo(&["reference", "--json", "--three-dof"]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert_eq!(v["vehicle"], "catalog");
    let losses = v["losses"].as_array().expect("losses");
    assert_eq!(losses.len(), 4);
    for l in losses {
        for key in [
            "stage",
            "gravity_m_s",
            "drag_m_s",
            "steering_m_s",
            "energy_management_m_s",
        ] {
            assert!(l[key].is_number(), "{key}: {l}");
        }
    }
    for e in v["events"].as_array().unwrap() {
        for key in ["flight_path_angle_deg", "downrange_m", "q_alpha_pa_deg"] {
            assert!(e[key].is_number(), "{key}: {e}");
        }
    }
    assert!(v["loads"]["max_q_alpha_pa_deg"].is_number());
}

#[test]
fn the_vehicle_variant_is_chosen_and_checked() {
    let (code, _, err) = lvmdo(&["reference", "--vehicle", "saturn-v"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("saturn-v") && err.contains("catalog"), "{err}");
    // The first wave's vehicle still flies the first wave's steering, which
    // the tangent-law options do not fit.
    let (code, _, err) = lvmdo(&["reference", "--vehicle", "article-table-2", "--em-yaw-deg", "5"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--em-yaw-deg"), "{err}");
    let (code, out, err) = lvmdo(&[
        "reference",
        "--vehicle",
        "article-table-2",
        "--json",
        "--three-dof",
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json(&out)["vehicle"], "article-table-2");
    let (code, _, err) = lvmdo(&["reference", "--kick-duration-s", "0"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--kick-duration-s"), "{err}");
}

#[test]
fn the_article_open_loop_guidance_is_chosen_and_checked() {
    let (code, _, err) = lvmdo(&["reference", "--guidance", "sideways"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("--guidance sideways") && err.contains("article-open-loop"),
        "{err}"
    );
    let (code, out, err) = lvmdo(&["reference", "--json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json(&out)["guidance"], "closed-loop");
    // The article's design 20245 with its TVC angles as nozzle deflections:
    // a recorded outcome either way, never a panic; the 3-DOF point mass
    // flies its gravity turn to the end of the flight.
    let (code, out, err) = lvmdo(&[
        "dof",
        "--hybrid",
        "--vehicle",
        "article-table-2",
        "--guidance",
        "article-open-loop",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 2);
    for c in cases {
        assert_eq!(c["guidance"], "article-open-loop");
        assert!(c["outcome"].is_string());
    }
}

#[test]
fn capacity_solves_the_payload_onto_the_orbit() {
    let (code, out, err) = lvmdo(&["capacity", "--json", "--three-dof"]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    let c = &v["capacity"];
    let m = c["payload_mass_kg"].as_f64().unwrap();
    assert!(m > 302.0 && m < 450.0, "{c}");
    assert!(
        c["residual"]["velocity_m_s"].as_f64().unwrap().abs() < 0.01,
        "{c}"
    );
    assert_eq!(v["outcome"], "feasible");
}

#[test]
fn a_problem_with_a_negative_load_limit_is_refused() {
    let dir = std::env::temp_dir().join(format!("lvmdo-loadlimit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("bad.toml");
    let db = dir.join("bad.db");
    // The q·α limit and the steering-loss limit are magnitudes.
    for (limit, negated, name) in [
        ("limit = 100000.0", "limit = -100000.0", "max_q_alpha"),
        ("limit = 150.0", "limit = -150.0", "upper_stage_steering_loss"),
    ] {
        let text = std::fs::read_to_string("crates/mdo/data/problem/payload_capacity_catalog.toml")
            .unwrap()
            .replace(limit, negated);
        std::fs::write(&f, text).unwrap();
        let (code, _, err) = lvmdo(&[
            "optimize",
            "--problem",
            f.to_str().unwrap(),
            "--db",
            db.to_str().unwrap(),
            "--swarm",
            "2",
            "--iterations",
            "1",
        ]);
        assert_eq!(code, 2, "{err}");
        assert!(err.contains(name) && err.contains("positive"), "{err}");
        assert!(!db.exists(), "nothing written for a refused problem");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn trade_runs_its_rows_and_names_a_bad_one() {
    let (code, _, err) = lvmdo(&["trade", "--rows", "orion-39"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("orion-39") && err.contains("orion-38"), "{err}");
    let (code, out, err) = lvmdo(&[
        "trade",
        "--rows",
        "orion-38",
        "--particles",
        "6",
        "--iterations",
        "2",
        "--three-dof",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 1);
    let r = &rows[0];
    assert_eq!(r["hardware"], "orion-38");
    assert_eq!(r["evaluations"], 12);
    for key in [
        "fuel",
        "feed",
        "ports",
        "it_over_w0_s",
        "inert_mass_kg",
        "propellant_fraction",
        "payload_kg",
        "wall_time_s",
    ] {
        assert!(r.get(key).is_some(), "{key}: {r}");
    }
}

/// `reference --convergence`: the RK4 and Dormand–Prince rows against the
/// 16-substep reference, as JSON (the test of its numbers is
/// `crates/mdo/tests/convergence.rs`); it does not combine with `--out`.
#[test]
fn the_convergence_study_runs_from_the_command_line() {
    let (code, out, err) = lvmdo(&["reference", "--convergence", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 3 + 6 + 2);
    assert!(v["reference"]["altitude_m"].as_f64().unwrap() > 700e3);
    assert!(
        rows.iter()
            .all(|r| r["derivative_evaluations"].as_u64().unwrap() > 0)
    );
    assert!(v["loosest_converged_tolerance"]["rtol"].as_f64().is_some());
    let (code, _, err) = lvmdo(&["reference", "--convergence", "--out", "/tmp/never-written"]);
    assert_eq!(code, 2, "{err}");
}
