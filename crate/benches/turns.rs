//! The step's ratios timed in turns: in each round, every case once, one after another, so that
//! a machine whose speed drifts by 2-3x within minutes (criterion measures its cases minutes
//! apart) slows all of them alike. Cases: the benchmark world's step with the guard on and off
//! on one thread, with it on over every core (with `threads`, asked from outside the pool, as an
//! app asks it: `Asker`), and the integrator alone (the floor); each on a running world (a copy
//! that has stepped `WARM` times, as the app steps it: the figures `npm run bench` judges by)
//! and on the first step of a copy of the 16-step world (as criterion times it). Then the
//! terrain's tree built on one thread and on every core, in turns.
//! Prints the medians and ratios and writes them to `turns.json` in cargo's target folder, for
//! `npm run bench` (scripts/bench-browser.mjs). Run with `cargo bench --features threads --bench
//! turns`.

use octofield::World;
use octofield::bench::Bench;
use pools::{Pool, on, pool};
use std::time::Instant;

mod pools;
mod worlds;

const ROUNDS: usize = 100;
/// Rounds of the build, each about 70 ms a thread.
const BUILD_ROUNDS: usize = 20;

/// Steps a running world's copy takes before the one timed. On the development machine (a
/// virtual machine) a copy's steps got cheaper for several steps after it was made, 1.75 ms for
/// the first, 1.05 after one and 0.87 after six, on one thread; eight stay clear of the Morton
/// re-sort at step 32.
const WARM: usize = 8;

/// Milliseconds `f` took.
fn timed(f: impl FnOnce()) -> f64 {
    let start = Instant::now();
    f();
    start.elapsed().as_secs_f64() * 1e3
}

fn median(mut times: Vec<f64>) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// Where a timing's steps are asked from.
enum Asker<'a> {
    /// One of `pool`'s threads (`install`).
    On(&'a Pool),
    /// This thread, outside every pool, as an app's own thread steps a world (the browser's
    /// engine worker is one): the step's share-out takes rayon's global pool, a thread a core,
    /// this thread in the place of one of them (`world::share_out`). Asked on a pool's thread of
    /// a pool of two instead, the step on two threads of the development machine (Linux 6.18 on
    /// two vCPUs) was mostly no faster than on one: in about 7 processes of 10 the kernel kept
    /// the pool's two threads on one core, each woken helper placed on its waker's busy core,
    /// where from outside it was 1.7-2.1x in every process.
    Outside,
}

impl Asker<'_> {
    fn run<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        match self {
            Asker::On(pool) => on(pool, f),
            Asker::Outside => f(),
        }
    }
}

/// One step of a copy of `world` asked by `asker`, after `warm` steps of the copy asked alike.
/// Timed on the thread that asks it, so that `install`'s hand-off to a pool's thread and back
/// (10-30 µs on the development machine, at a running world's step) is left out.
fn step(world: &World, asker: Asker, warm: usize) -> f64 {
    asker.run(|| {
        let mut copy = world.clone();
        for _ in 0..warm {
            copy.step();
        }
        timed(|| copy.step())
    })
}

/// The integrator alone over a copy of `world`'s particles, after `warm` passes, on one of
/// `pool`'s threads (timed there, as `step`).
fn floor(world: &World, pool: &Pool, warm: usize) -> f64 {
    on(pool, || {
        let mut particles = world.particles().clone();
        for _ in 0..warm {
            world.integrate_only(&mut particles);
        }
        timed(|| world.integrate_only(&mut particles))
    })
}

/// The terrain's tree built on one thread and on every core, in turns (`BUILD_ROUNDS` each);
/// printed, and its part of turns.json.
fn build_in_turns(one: &Pool, all: &Pool, threads: usize) -> String {
    let bench = Bench::new().expect("the benchmark scene builds");
    let mut times: [Vec<f64>; 2] = Default::default();
    for _ in 0..BUILD_ROUNDS {
        for (t, pool) in times.iter_mut().zip([one, all]) {
            t.push(timed(|| _ = on(pool, || bench.build())));
        }
    }
    let [one, all] = times.map(median);
    println!(
        "   build: 1 thread {one:.1} ms, {threads} threads {all:.1} ms ({:.2} x)",
        one / all
    );
    format!(
        "\"build\": {{ \"one\": {one}, \"all_threads\": {all}, \"threads_speedup\": {} }}",
        one / all
    )
}

fn main() {
    let (guarded, unguarded) = (worlds::benchmark(true), worlds::benchmark(false));
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let (one, all) = (pool(1), pool(threads));
    let threaded = cfg!(feature = "threads");
    let names = ["on", "off", "on_all_threads", "floor"];
    let mut json = Vec::new();
    for (label, warm) in [("first", 0), ("running", WARM)] {
        let mut times: [Vec<f64>; 4] = Default::default();
        for _ in 0..ROUNDS {
            times[0].push(step(&guarded, Asker::On(&one), warm));
            times[1].push(step(&unguarded, Asker::On(&one), warm));
            if threaded {
                times[2].push(step(&guarded, Asker::Outside, warm));
            }
            times[3].push(floor(&guarded, &one, warm));
        }
        let [on, off, on_all, floor] = times.map(|t| (!t.is_empty()).then(|| median(t)));
        let (on, off, floor) = (on.unwrap(), off.unwrap(), floor.unwrap());
        let speedup = on_all.map(|all| on / all);
        println!(
            "{label:>8} step: guard on {on:.3} ms, off {off:.3} ms (price {:.3}); integrator alone \
             {floor:.3} ms (step over it {:.2}); {threads} threads {} ({} x)",
            on / off,
            on / floor,
            on_all.map_or("not built".into(), |t| format!("{t:.3} ms")),
            speedup.map_or("-".into(), |s| format!("{s:.2}")),
        );
        let ms = [Some(on), Some(off), on_all, Some(floor)];
        let ms: Vec<String> = names
            .iter()
            .zip(ms)
            .map(|(n, t)| format!("\"{n}\": {}", t.map_or("null".into(), |t| t.to_string())))
            .collect();
        json.push(format!(
            "\"{label}\": {{ {}, \"guard_price\": {}, \"step_over_floor\": {}, \"threads_speedup\": {} }}",
            ms.join(", "),
            on / off,
            on / floor,
            speedup.map_or("null".into(), |s| s.to_string()),
        ));
    }
    if threaded {
        json.push(build_in_turns(&one, &all, threads));
    }
    let target = std::env::var("CARGO_TARGET_DIR").unwrap_or_else(|_| "target".into());
    let file = std::path::Path::new(&target).join("turns.json");
    let text = format!(
        "{{ \"rounds\": {ROUNDS}, \"threads\": {threads}, {} }}\n",
        json.join(", ")
    );
    std::fs::write(&file, text).unwrap_or_else(|e| panic!("writing {}: {e}", file.display()));
    println!("written to {}", file.display());
}
