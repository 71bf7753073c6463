//! The MPI ranks of a run (rsmpi over the system's MPI): the
//! coordinator's chunked, dynamically scheduled [`Ranks::map`] and the
//! workers' [`Ranks::serve`]. See the parent module for the scheme.
//!
//! Messages (bytes, postcard): the coordinator sends `WORK` (a [`Work`]:
//! the batch's job and result types, the run context's hash, the chunk's
//! first index, its jobs), an empty `PHASE_END` at the end of a phase
//! (`trade`'s rows) and, at the end, an empty `STOP`; a worker answers
//! each `WORK` with a `DONE` (a [`Done`]: the chunk's first index, its
//! results). Only the thread that runs the command calls MPI
//! (`MPI_THREAD_FUNNELED`); rank 0's evaluating thread and rayon's threads
//! only evaluate.

use std::cell::Cell;
use std::collections::VecDeque;
use std::ops::Range;
use std::sync::{Mutex, PoisonError, mpsc};
use std::time::{Duration, Instant};

use lvmdo_optim::batch::{Batch, Job, Threads};
use mpi::environment::Universe;
use mpi::point_to_point::{Destination, MatchedReceiveVec, Source};
use mpi::topology::{Communicator, SimpleCommunicator};
use mpi::{Tag, Threading};
use serde::{Deserialize, Serialize};

use super::ClusterError;

const WORK: Tag = 1;
const DONE: Tag = 2;
const STOP: Tag = 3;
const PHASE_END: Tag = 4;

/// Chunks a worker holds at once while the batch's queue is long: the one
/// it evaluates and the next, so that it does not wait for the
/// coordinator between two.
const DEPTH: usize = 2;

/// How long a rank with nothing to do sleeps between two looks for a
/// message: MPI's own blocking receive spins, which would take a core from
/// the evaluations (the coordinator's evaluating thread, or the other
/// ranks when they are more than the cores).
const POLL: Duration = Duration::from_micros(500);

/// Put `got` in `results` from `start` on; the number of slots it filled.
fn fill<R>(results: &mut [Option<R>], start: usize, got: Vec<R>) -> usize {
    let mut filled = 0;
    for (slot, r) in results[start..].iter_mut().zip(got) {
        if slot.replace(r).is_none() {
            filled += 1;
        }
    }
    filled
}

/// Poll `probe` until it returns a message, sleeping [`POLL`] between
/// looks.
fn wait<T>(mut probe: impl FnMut() -> Option<T>) -> T {
    loop {
        if let Some(m) = probe() {
            return m;
        }
        std::thread::sleep(POLL);
    }
}

/// A chunk of a batch, as a worker receives it.
#[derive(Deserialize)]
struct Work<J> {
    /// The batch's job and result type names: a worker serving other
    /// types stops the job rather than evaluate the wrong function.
    kind: String,
    /// The hash of rank 0's run context: a worker whose own differs stops
    /// the job rather than evaluate another problem.
    context: u64,
    /// Index of the chunk's first job in the batch.
    start: u64,
    jobs: Vec<J>,
}

/// A chunk of a batch, as the coordinator sends it ([`Work`]'s encoding:
/// postcard writes a slice as a `Vec` and a `&str` as a `String`).
#[derive(Serialize)]
struct WorkOut<'a, J> {
    kind: &'a str,
    context: u64,
    start: u64,
    jobs: &'a [J],
}

/// A chunk's results, sent back.
#[derive(Serialize, Deserialize)]
struct Done<R> {
    start: u64,
    results: Vec<R>,
}

fn kind<J, R>() -> String {
    format!("{} -> {}", std::any::type_name::<J>(), std::any::type_name::<R>())
}

/// This process's place in the MPI job.
pub struct Ranks {
    // Dropped last: MPI_Finalize.
    _universe: Universe,
    world: SimpleCommunicator,
    rank: usize,
    size: usize,
    released: Cell<bool>,
    stats: Cell<Stats>,
}

/// What the coordinator measured of its batches, printed on release with
/// `LVMDO_MPI_STATS=1` (the README's scaling table and projection).
#[derive(Debug, Clone, Copy, Default)]
struct Stats {
    batches: u64,
    jobs: u64,
    jobs_here: u64,
    chunks_out: u64,
    bytes_out: u64,
    bytes_in: u64,
    /// Encoding, sending, receiving and decoding on rank 0.
    messaging: Duration,
    /// Inside `map`, from its call to its return.
    in_batches: Duration,
    /// From one batch's return to the next one's call (rank 0's serial
    /// work: the swarm, the database).
    between: Duration,
    last_return: Option<Instant>,
    started: Option<Instant>,
    threads: usize,
}

impl Ranks {
    /// `MPI_Init_thread` with `MPI_THREAD_FUNNELED`.
    pub fn initialize() -> Result<Ranks, ClusterError> {
        let (universe, threading) =
            mpi::initialize_with_threading(Threading::Funneled).ok_or(ClusterError::Init)?;
        if threading < Threading::Funneled {
            return Err(ClusterError::Threading(format!("{threading:?}")));
        }
        let world = universe.world();
        let rank = usize::try_from(world.rank()).map_err(|_| ClusterError::Init)?;
        let size = usize::try_from(world.size()).map_err(|_| ClusterError::Init)?;
        Ok(Ranks {
            _universe: universe,
            world,
            rank,
            size,
            released: Cell::new(false),
            stats: Cell::new(Stats {
                started: Some(Instant::now()),
                ..Stats::default()
            }),
        })
    }

    /// This rank.
    pub fn rank(&self) -> usize {
        self.rank
    }

    /// The number of ranks.
    pub fn size(&self) -> usize {
        self.size
    }

    /// Stop the whole job with a message: a rank that cannot go on must
    /// not leave the others waiting.
    fn abort(&self, message: &str) -> ! {
        eprintln!("lvmdo (MPI rank {}): {message}; stopping the job", self.rank);
        self.world.abort(70)
    }

    fn encode<T: Serialize>(&self, value: &T) -> Vec<u8> {
        postcard::to_allocvec(value).unwrap_or_else(|e| self.abort(&format!("cannot encode a message: {e}")))
    }

    fn decode<T: serde::de::DeserializeOwned>(&self, bytes: &[u8], from: i32) -> T {
        postcard::from_bytes(bytes)
            .unwrap_or_else(|e| self.abort(&format!("cannot decode a message from rank {from}: {e}")))
    }

    /// The workers' loop (see [`super::Spread::serve`]), evaluating on
    /// `local`: true when rank 0 ended the phase, false when it released
    /// the workers.
    pub fn serve<J: Job, R: Job>(&self, local: &Threads, context: u64, f: &(dyn Fn(&J) -> R + Sync)) -> bool {
        if self.rank == 0 {
            return false;
        }
        let expected = kind::<J, R>();
        let coordinator = self.world.process_at_rank(0);
        loop {
            let (bytes, status) = wait(|| coordinator.immediate_matched_probe()).matched_receive_vec::<u8>();
            match status.tag() {
                STOP => return false,
                PHASE_END => return true,
                WORK => {
                    let work: Work<J> = self.decode(&bytes, 0);
                    if work.kind != expected {
                        self.abort(&format!("sent a batch of {} while serving {expected}", work.kind));
                    }
                    if work.context != context {
                        self.abort(
                            "this rank's run is not rank 0's: its problem, options, data files or lvmdo \
                             differ (every rank must run the same command line on the same files)",
                        );
                    }
                    let results = local.map(&work.jobs, f);
                    let done = self.encode(&Done {
                        start: work.start,
                        results,
                    });
                    coordinator.send_with_tag(&done[..], DONE);
                }
                tag => self.abort(&format!("unexpected message tag {tag} from rank 0")),
            }
        }
    }

    /// The coordinator's side of a batch (see the parent module): one
    /// queue of chunks, as many jobs to a chunk as `local` has threads,
    /// drawn by the workers (through this thread, the only one here that
    /// calls MPI) and by a thread that evaluates chunks on `local`.
    pub fn map<J: Job, R: Job>(
        &self,
        local: &Threads,
        context: u64,
        jobs: &[J],
        f: &(dyn Fn(&J) -> R + Sync),
    ) -> Vec<R> {
        if self.size == 1 || self.rank != 0 || jobs.is_empty() {
            return local.map(jobs, f);
        }
        let entered = Instant::now();
        let mut stats = self.stats.get();
        if let Some(t) = stats.last_return {
            stats.between += entered - t;
        }
        stats.batches += 1;
        stats.jobs += jobs.len() as u64;
        stats.threads = local.count();
        let stats = Cell::new(stats);
        let count = |update: &dyn Fn(&mut Stats)| {
            let mut s = stats.get();
            update(&mut s);
            stats.set(s);
        };
        let chunk = local.count().max(1);
        let queue: Mutex<VecDeque<Range<usize>>> = Mutex::new(
            (0..jobs.len())
                .step_by(chunk)
                .map(|s| s..(s + chunk).min(jobs.len()))
                .collect(),
        );
        let next = || queue.lock().unwrap_or_else(PoisonError::into_inner).pop_front();
        let left = || queue.lock().unwrap_or_else(PoisonError::into_inner).len();
        let kind = kind::<J, R>();
        let send = |worker: usize, range: Range<usize>| {
            let t = Instant::now();
            let work = WorkOut {
                kind: &kind,
                context,
                start: range.start as u64,
                jobs: &jobs[range],
            };
            let bytes = self.encode(&work);
            self.world
                .process_at_rank(worker as i32)
                .send_with_tag(&bytes[..], WORK);
            count(&|s| {
                s.chunks_out += 1;
                s.bytes_out += bytes.len() as u64;
                s.messaging += t.elapsed();
            });
        };
        let mut results: Vec<Option<R>> = (0..jobs.len()).map(|_| None).collect();
        let mut missing = jobs.len();
        std::thread::scope(|scope| {
            let (done_here, here) = mpsc::channel::<(usize, Vec<R>)>();
            let here_thread = scope.spawn(move || {
                while let Some(range) = next() {
                    let start = range.start;
                    if done_here.send((start, local.map(&jobs[range], f))).is_err() {
                        return;
                    }
                }
            });
            // Each worker holds a chunk and, while the queue is long, a
            // second one to start on as soon as it returns the first; near
            // the end of the batch a worker holds one, so that none ends
            // holding two while the others wait.
            let mut held = vec![0usize; self.size];
            let top_up = |worker: usize, held: &mut usize| {
                while *held < DEPTH && (*held == 0 || left() > DEPTH * self.size) {
                    let Some(range) = next() else { break };
                    send(worker, range);
                    *held += 1;
                }
            };
            for (worker, h) in held.iter_mut().enumerate().skip(1) {
                top_up(worker, h);
            }
            // The evaluating thread's finished chunks; the number of jobs.
            let drain_here = |results: &mut Vec<Option<R>>| {
                let mut filled = 0;
                while let Ok((start, got)) = here.try_recv() {
                    count(&|s| s.jobs_here += got.len() as u64);
                    filled += fill(results, start, got);
                }
                filled
            };
            let any = self.world.any_process();
            while missing > 0 {
                let mut idle = true;
                while let Some(probed) = any.immediate_matched_probe_with_tag(DONE) {
                    idle = false;
                    let t = Instant::now();
                    let (bytes, status) = probed.matched_receive_vec::<u8>();
                    let from = status.source_rank();
                    let done: Done<R> = self.decode(&bytes, from);
                    count(&|s| {
                        s.bytes_in += bytes.len() as u64;
                        s.messaging += t.elapsed();
                    });
                    let start = done.start as usize;
                    if start + done.results.len() > jobs.len() {
                        self.abort(&format!("rank {from} returned results past the end of the batch"));
                    }
                    missing -= fill(&mut results, start, done.results);
                    let worker = from as usize;
                    held[worker] -= 1;
                    top_up(worker, &mut held[worker]);
                }
                let filled = drain_here(&mut results);
                idle &= filled == 0;
                missing -= filled;
                if idle {
                    if here_thread.is_finished() && left() == 0 && held.iter().all(|&h| h == 0) {
                        // Its last results may have come after the look
                        // above; once it has finished, this look is the last.
                        missing -= drain_here(&mut results);
                        if missing > 0 {
                            self.abort("an evaluation on rank 0 ended without its results");
                        }
                        continue;
                    }
                    std::thread::sleep(POLL);
                }
            }
        });
        let mut s = stats.get();
        let returned = Instant::now();
        s.in_batches += returned - entered;
        s.last_return = Some(returned);
        self.stats.set(s);
        results
            .into_iter()
            .enumerate()
            .map(|(i, r)| r.unwrap_or_else(|| self.abort(&format!("job {i} of the batch has no result"))))
            .collect()
    }

    /// Send `PHASE_END` to every worker: their `serve` returns, and they
    /// go on to the command's next phase.
    pub fn end_phase(&self) {
        if self.rank != 0 || self.released.get() {
            return;
        }
        self.tell_workers(PHASE_END);
    }

    /// An empty message tagged `tag` to every worker.
    fn tell_workers(&self, tag: Tag) {
        for worker in 1..self.size {
            self.world
                .process_at_rank(worker as i32)
                .send_with_tag(&[0u8][..], tag);
        }
    }

    /// See [`super::Cluster::on_stop`].
    pub fn on_stop(&self, message: String) {
        if self.rank != 0 || self.size < 2 {
            return;
        }
        // The process ends in the handler's thread: an iteration being
        // written is not committed (SQLite rolls its journal back at the
        // next open), so the database holds whole iterations only.
        let installed = ctrlc::set_handler(move || {
            eprintln!("lvmdo: the MPI job was stopped (a rank died, or the job was cancelled): {message}");
            std::process::exit(143);
        });
        if let Err(e) = installed {
            eprintln!("lvmdo: warning: cannot catch the job's stop signal ({e})");
        }
    }

    /// Send `STOP` to every worker, once (and print the coordinator's
    /// measurements with `LVMDO_MPI_STATS=1`).
    pub fn release(&self) {
        if self.rank != 0 || self.released.replace(true) {
            return;
        }
        if std::env::var_os("LVMDO_MPI_STATS").is_some_and(|v| v == "1") {
            self.print_stats();
        }
        self.tell_workers(STOP);
    }
}

impl Ranks {
    fn print_stats(&self) {
        let s = self.stats.get();
        let per = |d: Duration, n: u64| d.as_secs_f64() / n.max(1) as f64;
        let total = s.started.map_or(0.0, |t| t.elapsed().as_secs_f64());
        eprintln!(
            "lvmdo MPI stats: {{\"ranks\": {}, \"threads_per_rank\": {}, \"batches\": {}, \"jobs\": {}, \"jobs_on_rank_0\": {}, \"chunks_sent\": {}, \"bytes_out\": {}, \"bytes_in\": {}, \"messaging_s\": {:.6}, \"messaging_per_chunk_s\": {:.3e}, \"in_batches_s\": {:.6}, \"between_batches_s\": {:.6}, \"between_per_batch_s\": {:.3e}, \"since_init_s\": {:.6}}}",
            self.size,
            s.threads,
            s.batches,
            s.jobs,
            s.jobs_here,
            s.chunks_out,
            s.bytes_out,
            s.bytes_in,
            s.messaging.as_secs_f64(),
            per(s.messaging, s.chunks_out),
            s.in_batches.as_secs_f64(),
            s.between.as_secs_f64(),
            per(s.between, s.batches.saturating_sub(1)),
            total,
        );
    }
}

impl Drop for Ranks {
    fn drop(&mut self) {
        // A coordinator that ends (an error included) releases its workers
        // before MPI_Finalize, which waits for every rank.
        self.release();
    }
}
