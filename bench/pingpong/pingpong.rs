//! The floor of any hand-out between two cores: two threads pass a counter back and forth
//! through two atomic words on separate cache lines, and the mean round trip is printed.
//! Independent of granshear's code (std only). Built and run by bench/pingpong.sh.
//!
//! Usage: pingpong [ROUND_TRIPS] [REPEATS]   (defaults 200000 and 5; each repeat printed)

use std::sync::atomic::{AtomicU64, Ordering::Acquire, Ordering::Release};
use std::sync::Arc;
use std::time::Instant;

/// One counter on a cache line (and its prefetched neighbour) of its own.
#[repr(align(128))]
struct Line(AtomicU64);

fn arg(k: usize, default: u64) -> u64 {
    match std::env::args().nth(k) {
        None => default,
        Some(s) => s.parse().unwrap_or_else(|_| {
            eprintln!("pingpong: argument {k} ({s:?}) is not a count");
            std::process::exit(2)
        }),
    }
}

fn main() {
    let (trips, repeats) = (arg(1, 200_000).max(1), arg(2, 5).max(1));
    for _ in 0..repeats {
        let lines = Arc::new([Line(AtomicU64::new(0)), Line(AtomicU64::new(0))]);
        let echo = Arc::clone(&lines);
        let partner = std::thread::spawn(move || {
            for i in 1..=trips {
                while echo[0].0.load(Acquire) != i {
                    std::hint::spin_loop();
                }
                echo[1].0.store(i, Release);
            }
        });
        let start = Instant::now();
        for i in 1..=trips {
            lines[0].0.store(i, Release);
            while lines[1].0.load(Acquire) != i {
                std::hint::spin_loop();
            }
        }
        let seconds = start.elapsed().as_secs_f64();
        partner.join().expect("the partner thread ends");
        println!("round trip between two threads: {:.0} ns", seconds / trips as f64 * 1e9);
    }
}
