//! The workloads of [`rl_lab::workloads`], timed by the same code natively
//! and in WebAssembly; `make bench-wasm` (scripts/bench-wasm.sh) runs both
//! and prints them side by side.
//!
//! Natively: `cargo run --release --example bench_workloads [FILTER]` prints
//! one JSON object per workload whose name contains FILTER (or whose index
//! is `#N`) (`{"index", "name", "unit", "elements",
//! "median_ns", "min_ns", "iterations"}`), the median and fastest time per
//! iteration over 11 batches of at least 25 ms.
//!
//! `--baseline-cpu` keeps the sweeps to the build's baseline CPU (SSE2 on
//! x86-64, the vector width of wasm's simd128) instead of the AVX2 path
//! chosen at run time.
//!
//! `--list` prints the workloads with their fingerprints (a hash of the bits
//! one iteration computes) instead of timing them.
//!
//! On wasm32 (`cargo build --release --example bench_workloads --target
//! wasm32-unknown-unknown`) the module exports `workload_count()`,
//! `fingerprint(index)`, `sweep_self_check()` and `measure_workload(index)`, which returns the median ns per iteration (and leaves
//! the fastest in `last_min_ns()`), and imports the clock as
//! `bench.now_ms() -> f64` (the page's or Node's `performance.now()`).
//! No wasm-bindgen: the module has only numbers at its boundary, so the
//! harness (scripts/bench-wasm.mjs) instantiates it directly.

use rl_lab::workloads::{measure, specs, Workload};

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    // `--baseline-cpu`: native sweeps as compiled for the build's baseline
    // CPU (SSE2 on x86-64), without the AVX2 path chosen at run time.
    if let Some(at) = args.iter().position(|a| a == "--baseline-cpu") {
        args.remove(at);
        rl_lab::gridworld::set_wide_native(false);
    }
    let filter = args.first().cloned().unwrap_or_default();
    if filter == "--list" {
        for (index, spec) in specs().into_iter().enumerate() {
            println!(
                "{}",
                serde_json::json!({
                    "index": index, "name": spec.name, "unit": spec.unit, "elements": spec.elements,
                    "fingerprint": Workload::fingerprint(index).map(|f| f.to_string()),
                })
            );
        }
        return;
    }
    let origin = std::time::Instant::now();
    let mut now = || origin.elapsed().as_secs_f64() * 1e3;
    for (index, spec) in specs().into_iter().enumerate() {
        if !(spec.name.contains(&filter) || filter == format!("#{index}")) {
            continue;
        }
        let mut workload = Workload::new(index).expect("specs() and Workload::new agree");
        let rl_lab::workloads::Measurement {
            median_ns,
            min_ns,
            iterations,
        } = measure(&mut workload, &mut now);
        println!(
            "{}",
            serde_json::json!({
                "index": index, "name": spec.name, "unit": spec.unit, "elements": spec.elements,
                "median_ns": median_ns, "min_ns": min_ns, "iterations": iterations,
            })
        );
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(target_arch = "wasm32")]
mod exports {
    use super::*;
    use std::cell::Cell;

    #[link(wasm_import_module = "bench")]
    extern "C" {
        fn now_ms() -> f64;
    }

    thread_local! {
        static LAST_MIN_NS: Cell<f64> = const { Cell::new(f64::NAN) };
    }

    #[no_mangle]
    pub extern "C" fn workload_count() -> u32 {
        specs().len() as u32
    }

    /// The median ns per iteration of workload `index` (NaN if there is none).
    #[no_mangle]
    pub extern "C" fn measure_workload(index: u32) -> f64 {
        let Some(mut workload) = Workload::new(index as usize) else {
            return f64::NAN;
        };
        // SAFETY: `now_ms` is the harness's `() => performance.now()`: it takes
        // no arguments, touches no wasm memory and returns a plain f64.
        let mut now = || unsafe { now_ms() };
        let m = measure(&mut workload, &mut now);
        LAST_MIN_NS.with(|c| c.set(m.min_ns));
        m.median_ns
    }

    /// `Workload::fingerprint(index)` (as i64; 0 if there is no such workload).
    #[no_mangle]
    pub extern "C" fn fingerprint(index: u32) -> i64 {
        Workload::fingerprint(index as usize).map_or(0, |f| f as i64)
    }

    /// `rl_lab::workloads::sweep_self_check()`: 0 when the sweep agrees with
    /// the per-state backup in every bit.
    #[no_mangle]
    pub extern "C" fn sweep_self_check() -> u32 {
        rl_lab::workloads::sweep_self_check() as u32
    }

    /// The fastest batch's ns per iteration of the last `measure_workload`.
    #[no_mangle]
    pub extern "C" fn last_min_ns() -> f64 {
        LAST_MIN_NS.with(|c| c.get())
    }
}
