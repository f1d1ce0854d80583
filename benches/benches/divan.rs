//! The same kernels under divan: medians per (operation, implementation),
//! one benchmark after another (divan does not interleave). The interleaved
//! harness, `hassenpflug-benches wall`, is the one the README quotes; this
//! is the cross-check with a standard tool.
//!
//! `cargo bench --bench divan -- single` (or `batch`, `chain`, or a name
//! such as `mat_vec`). Counters are operations: 64 calls per sample in the
//! single form, N = 256 per call in the batch and chain forms.

use divan::counter::ItemsCount;
use divan::Bencher;
use hassenpflug_benches::{entries, Entry};

fn main() {
    divan::main();
}

/// `operation/implementation` for every entry.
fn names() -> Vec<&'static str> {
    entries()
        .into_iter()
        .map(|e| &*Box::leak(format!("{}/{}", e.op, e.imp).into_boxed_str()))
        .collect()
}

fn run(bencher: Bencher, name: &str, form: usize) {
    let entry = entries()
        .into_iter()
        .find(|e| format!("{}/{}", e.op, e.imp) == name)
        .expect("a listed benchmark");
    let mut runner = (entry.prepare[form])();
    let calls = if form == 0 { 64 } else { 1 };
    bencher
        .counter(ItemsCount::new(calls * Entry::ops_per_call(form)))
        .bench_local(|| runner(calls));
}

/// One operation on black-boxed inputs (64 calls per sample).
#[divan::bench(args = names())]
fn single(bencher: Bencher, name: &str) {
    run(bencher, name, 0);
}

/// 256 independent operations.
#[divan::bench(args = names())]
fn batch(bencher: Bencher, name: &str) {
    run(bencher, name, 1);
}

/// 256 dependent operations.
#[divan::bench(args = names())]
fn chain(bencher: Bencher, name: &str) {
    run(bencher, name, 2);
}
