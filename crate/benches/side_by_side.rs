//! The native side of `npm run bench`'s comparison with WebAssembly: started with `--serve`, it
//! answers each line naming a work of `octofield::bench` (`build`, `leaf_at`, `step`,
//! `step_guard_off`) with the milliseconds of one block of it, on one thread, as a JSON array on
//! one line; scripts/bench-browser.mjs asks it and the bench page in turns. Without `--serve`
//! (as when every bench runs) it does nothing.

use octofield::bench::{Bench, Work};
use pools::{on, pool};
use std::io::{BufRead, Write};
use std::time::Instant;

mod pools;

fn main() {
    if !std::env::args().any(|a| a == "--serve") {
        println!("side_by_side: run by scripts/bench-browser.mjs with --serve");
        return;
    }
    let bench = Bench::new().expect("the benchmark scene builds");
    let one = pool(1);
    let origin = Instant::now();
    let mut now = || origin.elapsed().as_secs_f64() * 1e3;
    let mut out = std::io::stdout().lock();
    for line in std::io::stdin().lock().lines() {
        let line = line.expect("a line from bench-browser.mjs");
        let answer = match Work::named(line.trim()) {
            Some(work) => {
                let ms = on(&one, || bench.time(work, &mut now));
                let ms: Vec<String> = ms.iter().map(f64::to_string).collect();
                format!("[{}]", ms.join(","))
            }
            None => format!("{{\"error\": \"no work {:?}\"}}", line.trim()),
        };
        writeln!(out, "{answer}")
            .and_then(|()| out.flush())
            .expect("stdout");
    }
}
