//! `lvmdo optimize`, `lvmdo dispersion` and `lvmdo trade` under `mpirun`
//! (the `mpi` feature): the same results bit for bit as one process for any
//! rank and thread count, a run whose worker rank is killed resumed to the
//! uninterrupted run's database, a rank started with other inputs stopping
//! the job, the other commands refused across ranks.
//!
//! Needs an MPI launcher: `mpirun --allow-run-as-root --oversubscribe`
//! (Open MPI) unless `LVMDO_MPIEXEC` names another command line (MPICH:
//! `LVMDO_MPIEXEC=mpiexec.mpich`, with lvmdo built against it:
//! `MPICC=mpicc.mpich`). Run with `cargo test --features mpi --test
//! cli_mpi`.
#![cfg(feature = "mpi")]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use lvmdo::optim::database::DesignDatabase;

const BIN: &str = env!("CARGO_BIN_EXE_lvmdo");

fn launcher(ranks: usize) -> Command {
    let line = std::env::var("LVMDO_MPIEXEC")
        .unwrap_or_else(|_| "mpirun --allow-run-as-root --oversubscribe".to_string());
    let mut words = line.split_whitespace();
    let mut c = Command::new(words.next().expect("LVMDO_MPIEXEC is empty"));
    c.args(words).args(["-n", &ranks.to_string(), BIN]);
    c
}

fn text(o: &Output) -> (i32, String, String) {
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// `lvmdo ARGS` in one process, or under the launcher on `ranks` ranks,
/// with `RAYON_NUM_THREADS=threads` in every rank.
fn lvmdo(ranks: Option<usize>, threads: usize, args: &[&str]) -> (i32, String, String) {
    let mut c = match ranks {
        Some(n) => launcher(n),
        None => Command::new(BIN),
    };
    let out = c
        .args(args)
        .env("RAYON_NUM_THREADS", threads.to_string())
        .output()
        .expect("the launcher runs (is an MPI installed? see LVMDO_MPIEXEC)");
    text(&out)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lvmdo-cli-mpi-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The summary without what a run's wall time and file name change.
fn summary(stdout: &str) -> serde_json::Value {
    let mut v: serde_json::Value =
        serde_json::from_str(stdout).unwrap_or_else(|e| panic!("not JSON ({e}): {stdout}"));
    let m = v.as_object_mut().unwrap();
    for key in ["wall_s", "evaluations_per_s", "db"] {
        m.remove(key);
    }
    v
}

/// Every stored evaluation, each value as the shortest text that reads
/// back to the same `f64` (so equal text is equal bits).
fn designs(db: &Path) -> Vec<Vec<String>> {
    DesignDatabase::open_read_only(db)
        .and_then(|d| d.designs(false))
        .unwrap_or_else(|e| panic!("{}: {e}", db.display()))
        .rows
}

fn optimize_args<'a>(db: &'a str, iterations: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![
        "optimize",
        "--swarm",
        "12",
        "--iterations",
        iterations,
        "--seed",
        "3",
        "--db",
        db,
        "--json",
    ];
    args.extend_from_slice(extra);
    args
}

#[test]
fn optimize_across_ranks_is_the_serial_run_bit_for_bit() {
    let dir = scratch("optimize");
    let serial_db = dir.join("serial.db");
    let (code, serial, err) = lvmdo(None, 1, &optimize_args(serial_db.to_str().unwrap(), "4", &[]));
    assert_eq!(code, 0, "{err}");
    let expected = designs(&serial_db);
    assert_eq!(expected.len(), 48, "12 particles x 4 iterations");
    for (ranks, threads) in [(3, 1), (2, 2)] {
        let db = dir.join(format!("mpi-{ranks}-{threads}.db"));
        let (code, out, err) = lvmdo(
            Some(ranks),
            threads,
            &optimize_args(db.to_str().unwrap(), "4", &[]),
        );
        assert_eq!(code, 0, "{ranks} ranks: {err}");
        assert_eq!(
            summary(&out),
            summary(&serial),
            "{ranks} ranks x {threads} threads: the summary"
        );
        assert_eq!(
            designs(&db),
            expected,
            "{ranks} ranks x {threads} threads: the database"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The processes (by /proc) whose environment holds `mark` and the rank
/// variable of Open MPI or of PMI (MPICH, Slurm) at `rank`.
fn ranks_marked(mark: &str, rank: usize) -> Vec<u32> {
    let want = [format!("OMPI_COMM_WORLD_RANK={rank}"), format!("PMI_RANK={rank}")];
    let mut found = Vec::new();
    for entry in std::fs::read_dir("/proc").into_iter().flatten().flatten() {
        let Ok(pid) = entry.file_name().to_string_lossy().parse::<u32>() else {
            continue;
        };
        let Ok(env) = std::fs::read(entry.path().join("environ")) else {
            continue;
        };
        let vars: Vec<String> = env
            .split(|&b| b == 0)
            .map(|v| String::from_utf8_lossy(v).into_owned())
            .collect();
        if vars.iter().any(|v| v == mark) && vars.iter().any(|v| want.contains(v)) {
            found.push(pid);
        }
    }
    found
}

fn stored_iterations(db: &Path) -> usize {
    // The writer may hold the file while it commits: a failed look is
    // "not yet".
    DesignDatabase::open_read_only(db)
        .and_then(|d| d.designs(false))
        .map(|t| t.rows.len() / 12)
        .unwrap_or(0)
}

fn wait_output(child: Child) -> (i32, String, String) {
    text(&child.wait_with_output().expect("the launcher ends"))
}

#[test]
fn a_run_whose_worker_rank_is_killed_resumes_to_the_uninterrupted_run() {
    let dir = scratch("kill");
    let iterations = "60";
    let full_db = dir.join("full.db");
    let (code, full, err) = lvmdo(
        None,
        1,
        &optimize_args(full_db.to_str().unwrap(), iterations, &[]),
    );
    assert_eq!(code, 0, "{err}");

    let db = dir.join("killed.db");
    let db_arg = db.to_str().unwrap();
    let mark = format!("LVMDO_TEST_MARK=kill-{}", std::process::id());
    let (key, value) = mark.split_once('=').unwrap();
    let child = launcher(3)
        .args(optimize_args(db_arg, iterations, &[]))
        .env("RAYON_NUM_THREADS", "1")
        .env(key, value)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the launcher runs");
    // Kill rank 1 once two iterations are committed.
    let started = Instant::now();
    loop {
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "no two iterations stored in two minutes"
        );
        if stored_iterations(&db) >= 2 {
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let victims = ranks_marked(&mark, 1);
    assert_eq!(
        victims.len(),
        1,
        "rank 1 of the run, by its environment: {victims:?}"
    );
    let killed = Command::new("kill")
        .args(["-KILL", &victims[0].to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let (code, _, err) = wait_output(child);
    assert_ne!(code, 0, "the job goes on without its rank 1: {err}");
    // Open MPI's mpirun stops the other ranks with SIGTERM, which rank 0
    // answers; MPICH's Hydra kills them outright and says so itself.
    if std::env::var_os("LVMDO_MPIEXEC").is_none() {
        assert!(
            err.contains("--resume") && err.contains(db_arg),
            "rank 0 says what the database holds and how to go on: {err}"
        );
    }
    let kept = designs(&db);
    assert!(
        kept.len().is_multiple_of(12) && kept.len() < 12 * 60,
        "whole iterations only, and not all of them: {} designs",
        kept.len()
    );
    let expected = designs(&full_db);
    assert_eq!(
        kept[..],
        expected[..kept.len()],
        "what was stored is the uninterrupted run's"
    );

    let (code, resumed, err) = lvmdo(Some(2), 1, &optimize_args(db_arg, iterations, &["--resume"]));
    assert_eq!(code, 0, "{err}");
    assert_eq!(designs(&db), expected, "the resumed database");
    let (mut a, b) = (summary(&resumed), summary(&full));
    let replayed = a["iterations_replayed"].as_u64().unwrap();
    assert_eq!(replayed as usize, kept.len() / 12);
    a["iterations_replayed"] = b["iterations_replayed"].clone();
    assert_eq!(a, b, "the resumed summary");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_rank_started_with_other_inputs_stops_the_job() {
    // MPMD (Open MPI's and MPICH's `:`): rank 1 flies 3-DOF, rank 0 6-DOF.
    let dir = scratch("mismatch");
    let db = dir.join("run.db");
    let db_arg = db.to_str().unwrap();
    let out = launcher(1)
        .args(optimize_args(db_arg, "3", &[]))
        .args([":", "-n", "1", BIN])
        .args(optimize_args(db_arg, "3", &["--three-dof"]))
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .expect("the launcher runs");
    let (code, _, err) = text(&out);
    assert_ne!(code, 0, "the job ran with two different problems: {err}");
    assert!(
        err.contains("MPI rank 1") && err.contains("this rank's run is not rank 0's"),
        "{err}"
    );
    if db.exists() {
        assert!(
            designs(&db).is_empty(),
            "no iteration is stored from a job whose ranks disagree"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn dispersion_across_ranks_is_the_serial_run() {
    let dir = scratch("dispersion");
    let run = |ranks: Option<usize>, name: &str| {
        let csv = dir.join(format!("{name}.csv"));
        let args = [
            "dispersion",
            "--samples",
            "9",
            "--seed",
            "4",
            "--three-dof",
            "--json",
            "--csv",
            csv.to_str().unwrap(),
        ];
        let (code, out, err) = lvmdo(ranks, 1, &args);
        assert_eq!(code, 0, "{name}: {err}");
        (summary(&out), std::fs::read_to_string(&csv).unwrap())
    };
    let (serial, serial_csv) = run(None, "serial");
    assert_eq!(serial_csv.lines().count(), 10, "a header and nine samples");
    let (mpi, mpi_csv) = run(Some(3), "mpi");
    assert_eq!(mpi, serial, "the summary");
    assert_eq!(mpi_csv, serial_csv, "every sample, in full precision");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn trade_across_ranks_is_the_serial_study() {
    // Two rows, each a phase: its search spread over the ranks, its
    // refinement onto the exact orbit on rank 0 (both rows find a
    // feasible design at this size, so both refine).
    let args = [
        "trade",
        "--rows",
        "orion-38,modern",
        "--particles",
        "30",
        "--iterations",
        "15",
        "--json",
    ];
    let rows = |stdout: &str| {
        let mut v: serde_json::Value =
            serde_json::from_str(stdout).unwrap_or_else(|e| panic!("{e}: {stdout}"));
        for r in v["rows"].as_array_mut().unwrap() {
            r.as_object_mut().unwrap().remove("wall_time_s");
        }
        v
    };
    let (code, serial, err) = lvmdo(None, 1, &args);
    assert_eq!(code, 0, "{err}");
    let serial = rows(&serial);
    assert!(
        serial["rows"]
            .as_array()
            .unwrap()
            .iter()
            .all(|r| r["payload_kg"].is_f64()),
        "both rows refine: {serial}"
    );
    let (code, mpi, err) = lvmdo(Some(3), 1, &args);
    assert_eq!(code, 0, "{err}");
    assert_eq!(rows(&mpi), serial);
}

#[test]
fn other_commands_refuse_to_run_across_ranks() {
    let (code, _, err) = lvmdo(Some(2), 1, &["atmosphere", "--json"]);
    assert_ne!(code, 0);
    assert!(
        err.contains("lvmdo atmosphere runs in one process, not across 2 MPI ranks"),
        "{err}"
    );
    let (code, out, err) = lvmdo(Some(1), 1, &["atmosphere", "--json"]);
    assert_eq!(code, 0, "one rank is one process: {err}");
    assert!(out.contains("density"), "{out}");
}
