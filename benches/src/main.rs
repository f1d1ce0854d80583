//! The benchmark driver.
//!
//! ```text
//! hassenpflug-benches check                 the implementations agree
//! hassenpflug-benches count [K] [--skip A,B] run every kernel K times (under callgrind)
//! hassenpflug-benches report FILE [--guard] instructions per operation from callgrind's FILE
//! hassenpflug-benches wall [ROUNDS] [FILTER] interleaved wall-clock medians
//! hassenpflug-benches batch [ROUNDS]        throughput of 256 E·x̄, in cycles
//! hassenpflug-benches accuracy [N]          how far the proposed kernels move the results
//! ```

use std::collections::BTreeMap;
use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;

use hassenpflug_benches::{batch_api, entries, Entry, Runner, FORMS, N};

const IMPLS: [&str; 5] = ["ours", "twin", "glam", "nalgebra", "proposed"];

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize| args.get(i).map(String::as_str);
    match arg(0) {
        Some("check") => check(),
        Some("count") => {
            let skip: Vec<String> = args
                .iter()
                .skip_while(|a| *a != "--skip")
                .nth(1)
                .map(|s| s.split(',').map(String::from).collect())
                .unwrap_or_default();
            count(arg(1).and_then(|k| k.parse().ok()).unwrap_or(4), &skip);
            ExitCode::SUCCESS
        }
        Some("report") => match arg(1) {
            Some(file) => report(file, args.iter().any(|a| a == "--guard")),
            None => usage(),
        },
        Some("wall") => {
            wall(
                arg(1).and_then(|r| r.parse().ok()).unwrap_or(21),
                arg(2).unwrap_or(""),
            );
            ExitCode::SUCCESS
        }
        Some("accuracy") => {
            accuracy(arg(1).and_then(|n| n.parse().ok()).unwrap_or(200_000));
            ExitCode::SUCCESS
        }
        Some("batch") => {
            batch(arg(1).and_then(|r| r.parse().ok()).unwrap_or(51));
            ExitCode::SUCCESS
        }
        Some("normalize-batch") => {
            normalize_batch(arg(1).and_then(|r| r.parse().ok()).unwrap_or(51));
            ExitCode::SUCCESS
        }
        _ => usage(),
    }
}

fn usage() -> ExitCode {
    eprintln!(
        "usage: hassenpflug-benches check | count [K] [--skip KERNEL,..] | report FILE [--guard] | wall [ROUNDS] [FILTER] | batch [ROUNDS] | normalize-batch [ROUNDS] | accuracy [N]"
    );
    ExitCode::from(2)
}

/// The operations, in the order of the tables.
fn ops() -> Vec<&'static str> {
    let mut ops: Vec<&str> = Vec::new();
    for e in entries() {
        if !ops.contains(&e.op) {
            ops.push(e.op);
        }
    }
    ops
}

fn find(imp: &str, op: &str) -> Option<&'static Entry> {
    entries().into_iter().find(|e| e.imp == imp && e.op == op)
}

/// Every implementation gives the same numbers, to 1e-12.
fn check() -> ExitCode {
    let mut ok = true;
    for op in ops() {
        let reference = (find("ours", op).expect("ours has every op").check)();
        for imp in IMPLS {
            let Some(e) = find(imp, op) else { continue };
            let v = (e.check)();
            let diff = reference
                .iter()
                .zip(&v)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0_f64, f64::max);
            // The twin is the same arithmetic: it must give the same bits,
            // or the tagged wrapper does something the kernel does not.
            let same_bits = v.len() == reference.len()
                && v.iter()
                    .zip(&reference)
                    .all(|(a, b)| a.to_bits() == b.to_bits());
            let good = if imp == "twin" {
                same_bits
            } else {
                v.len() == reference.len() && diff < 1e-12
            };
            ok &= good;
            println!(
                "{op:18} {imp:9} max |Δ| = {diff:.1e} {}",
                if good { "" } else { "MISMATCH" }
            );
        }
    }
    let batch_ok = batch_api::agrees();
    println!("batch API gives the bits of e * x: {batch_ok}");
    let normalize_ok = batch_api::normalize_slice_agrees();
    println!("two-pass normalisation gives the bits of try_normalize: {normalize_ok}");
    if ok && batch_ok && normalize_ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

/// Runs every kernel K times: the workload that callgrind counts. `skip`
/// names kernels (`k_glam::direct_step::single`) to leave out: those that
/// valgrind cannot decode.
fn count(k: u64, skip: &[String]) {
    for e in entries() {
        for (f, prepare) in e.prepare.iter().enumerate() {
            let name = format!("{}::{}::{}", module(e.imp), e.op, FORMS[f]);
            if !skip.contains(&name) {
                prepare()(k);
            }
        }
    }
    for (_, prepare) in batch_api::VARIANTS
        .iter()
        .chain(batch_api::NORMALIZE_VARIANTS)
    {
        prepare()(k);
    }
}

// ---- instruction counts from a callgrind output file -------------------------

/// Inclusive instructions and calls of every function in a callgrind file.
struct Profile {
    inclusive: BTreeMap<String, u64>,
    calls: BTreeMap<String, u64>,
}

/// Reads callgrind's format: `fn=` opens a function, a cost line adds to its
/// own cost, `calls=` announces a call whose inclusive cost is the next cost
/// line (added to the caller's inclusive cost, and the count to the callee).
fn parse_callgrind(text: &str) -> Profile {
    let mut names: BTreeMap<String, String> = BTreeMap::new();
    let mut resolve = |spec: &str| -> String {
        let spec = spec.trim();
        if let Some(rest) = spec.strip_prefix('(') {
            let (id, name) = rest.split_once(')').unwrap_or((rest, ""));
            let name = name.trim();
            if name.is_empty() {
                names.get(id).cloned().unwrap_or_default()
            } else {
                names.insert(id.to_string(), name.to_string());
                name.to_string()
            }
        } else {
            spec.to_string()
        }
    };
    let mut inclusive: BTreeMap<String, u64> = BTreeMap::new();
    let mut calls: BTreeMap<String, u64> = BTreeMap::new();
    let mut current = String::new();
    let mut callee = String::new();
    let mut pending_call: Option<u64> = None;
    for line in text.lines() {
        if let Some(spec) = line.strip_prefix("fn=") {
            current = resolve(spec);
        } else if let Some(spec) = line.strip_prefix("cfn=") {
            callee = resolve(spec);
        } else if let Some(rest) = line.strip_prefix("calls=") {
            let n = rest.split_whitespace().next().and_then(|n| n.parse().ok());
            pending_call = n;
        } else if line.starts_with(|c: char| c.is_ascii_digit() || c == '+' || c == '-' || c == '*')
        {
            let cost: u64 = line
                .split_whitespace()
                .nth(1)
                .and_then(|c| c.parse().ok())
                .unwrap_or(0);
            *inclusive.entry(current.clone()).or_default() += cost;
            if let Some(n) = pending_call.take() {
                *calls.entry(callee.clone()).or_default() += n;
            }
        }
    }
    Profile { inclusive, calls }
}

/// Instructions per call of `function` (a path's tail, such as
/// `k_ours::dot::single`), from the profile; `None` if it was not called.
fn per_call(profile: &Profile, function: &str) -> Option<f64> {
    let (name, total) = profile
        .inclusive
        .iter()
        .find(|(name, _)| name.ends_with(function))?;
    let calls = *profile.calls.get(name)?;
    (calls > 0).then(|| *total as f64 / calls as f64)
}

/// Instructions per call of the kernel `form` of `entry`. A kernel that
/// rustc merged with an identical one has no symbol of its own in the
/// profile: it is counted under any entry at the same address.
fn kernel_per_call(profile: &Profile, entry: &Entry, form: usize) -> Option<f64> {
    let address = (entry.kernels)()[form];
    entries()
        .into_iter()
        .filter(|e| (e.kernels)()[form] == address)
        .find_map(|e| {
            per_call(
                profile,
                &format!("{}::{}::{}", module(e.imp), e.op, FORMS[form]),
            )
        })
}

/// Instructions per operation of `function` (a path's tail).
fn per_op(profile: &Profile, function: &str, ops_per_call: u64) -> Option<f64> {
    per_call(profile, function).map(|c| c / ops_per_call as f64)
}

fn fmt_count(x: Option<f64>) -> String {
    x.map_or_else(|| "–".into(), |x| format!("{x:.1}"))
}

fn fmt_ratio(a: Option<f64>, b: Option<f64>) -> String {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 => format!("{:.2}", a / b),
        _ => "–".into(),
    }
}

fn min_peer(glam: Option<f64>, na: Option<f64>) -> Option<f64> {
    match (glam, na) {
        (Some(g), Some(n)) => Some(g.min(n)),
        _ => None,
    }
}

fn module(imp: &str) -> &'static str {
    match imp {
        "ours" => "k_ours",
        "twin" => "k_twin",
        "glam" => "k_glam",
        "nalgebra" => "k_na",
        _ => "k_proposed",
    }
}

/// The instruction tables; with `guard`, fails if any tagged kernel costs
/// more instructions than its untagged twin.
fn report(file: &str, guard: bool) -> ExitCode {
    let text = match std::fs::read_to_string(file) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("cannot read {file}: {e}");
            return ExitCode::from(2);
        }
    };
    let profile = parse_callgrind(&text);
    let mut failures = Vec::new();
    let mut missing = 0;
    for (f, form) in FORMS.iter().enumerate() {
        println!("\n#### Instructions per operation, {form} form\n");
        println!("| operation | ours | twin | glam | nalgebra | ours/twin | ours/min(peers) | proposed |");
        println!("|---|---:|---:|---:|---:|---:|---:|---:|");
        for op in ops() {
            let get = |imp: &str| {
                find(imp, op)
                    .and_then(|e| kernel_per_call(&profile, e, f))
                    .map(|c| c / Entry::ops_per_call(f) as f64)
            };
            let (ours, twin, glam, na, proposed) = (
                get("ours"),
                get("twin"),
                get("glam"),
                get("nalgebra"),
                get("proposed"),
            );
            let same_code = match (find("ours", op), find("twin", op)) {
                (Some(o), Some(t)) => (o.kernels)()[f] == (t.kernels)()[f],
                _ => false,
            };
            match (ours, twin) {
                (Some(o), Some(t)) => {
                    let calls = Entry::ops_per_call(f) as f64;
                    let (o_call, t_call) = (o * calls, t * calls);
                    if o_call > t_call + allowance(f != 0, t_call) {
                        failures.push(format!(
                            "{op} ({form}): tagged {o_call:.0} > untagged {t_call:.0} instructions per call"
                        ));
                    }
                }
                _ => missing += 1,
            }
            let ratio = if same_code {
                "1.00 (same code)".to_string()
            } else {
                fmt_ratio(ours, twin)
            };
            println!(
                "| {op} | {} | {} | {} | {} | {ratio} | {} | {} |",
                fmt_count(ours),
                fmt_count(twin),
                fmt_count(glam),
                fmt_count(na),
                fmt_ratio(ours, min_peer(glam, na)),
                fmt_count(proposed),
            );
        }
    }
    print_batch_table(
        &profile,
        &format!("E·x̄ in a batch of {N}"),
        "E·x̄",
        &[
            ("k_ours::mat_vec::batch", "ours: loop of e * x"),
            ("batch_api::ours_slice", "ours: apply_to_slice"),
            ("batch_api::ours_soa", "ours: apply_to_columns (SoA)"),
            (
                "batch_api::ours_soa_fused",
                "ours: apply_to_columns_fused (SoA, FMA)",
            ),
            ("k_twin::mat_vec::batch", "twin: loop"),
            ("batch_api::twin_soa", "twin: SoA"),
            ("batch_api::twin_soa_fma", "twin: SoA, mul_add"),
            ("k_glam::mat_vec::batch", "glam: loop of DMat3 * DVec3"),
            (
                "k_na::mat_vec::batch",
                "nalgebra: loop of Rotation3 * Vector3",
            ),
        ],
    );
    print_batch_table(
        &profile,
        &format!("column in a batch of {N} checked normalisations"),
        "column",
        &[
            ("k_ours::normalize::batch", "ours: loop of try_normalize"),
            (
                "batch_api::ours_normalize_slice",
                "ours: Column::try_normalize_slice",
            ),
            ("k_twin::normalize::batch", "twin: loop"),
            (
                "batch_api::twin_normalize_slice",
                "twin: try_normalize_slice",
            ),
            ("k_glam::normalize::batch", "glam: loop of try_normalize"),
            (
                "k_na::normalize::batch",
                "nalgebra: loop of try_normalize(0.0)",
            ),
        ],
    );
    // The batch API against its untagged twin, as the kernels above (2 %
    // for loops).
    for (tagged, untagged) in [
        ("batch_api::ours_slice", "k_twin::mat_vec::batch"),
        ("batch_api::ours_soa", "batch_api::twin_soa"),
        (
            "batch_api::ours_normalize_slice",
            "batch_api::twin_normalize_slice",
        ),
    ] {
        match (per_call(&profile, tagged), per_call(&profile, untagged)) {
            (Some(o), Some(t)) if o > t + allowance(true, t) => failures.push(format!(
                "{tagged}: tagged {o:.0} > untagged {untagged} {t:.0} instructions per call"
            )),
            (Some(_), Some(_)) => {}
            _ => missing += 1,
        }
    }
    if guard {
        if missing > 0 {
            eprintln!(
                "zero-cost guard: {missing} tagged or untagged kernels were not found in {file}"
            );
            return ExitCode::FAILURE;
        }
        if failures.is_empty() {
            eprintln!("zero-cost guard: passed: no tagged kernel costs more instructions than its untagged twin (single form exactly; batch and chain within 2 %)");
        } else {
            for f in &failures {
                eprintln!("zero-cost guard FAILED: {f}");
            }
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}

// ---- wall clock ------------------------------------------------------------------

/// Nanoseconds per core cycle, from a chain of dependent 64-bit integer
/// multiplications: 3 cycles each on every x86-64 core of the last decade
/// (a chain of `add`s will not do: Golden Cove's renamer folds
/// `add reg, imm`).
#[cfg(target_arch = "x86_64")]
fn ns_per_cycle() -> f64 {
    const ITERS: u64 = 100_000;
    let mut x: u64 = 3;
    let start = Instant::now();
    for _ in 0..ITERS {
        // SAFETY: register-only arithmetic on a local.
        unsafe {
            core::arch::asm!(
                "imul {x}, {x}", "imul {x}, {x}", "imul {x}, {x}", "imul {x}, {x}",
                "imul {x}, {x}", "imul {x}, {x}", "imul {x}, {x}", "imul {x}, {x}",
                "imul {x}, {x}", "imul {x}, {x}", "imul {x}, {x}", "imul {x}, {x}",
                "imul {x}, {x}", "imul {x}, {x}", "imul {x}, {x}", "imul {x}, {x}",
                x = inout(reg) x,
                options(nomem, nostack),
            );
        }
    }
    black_box(x);
    start.elapsed().as_nanos() as f64 / (ITERS * 16 * 3) as f64
}

#[cfg(not(target_arch = "x86_64"))]
fn ns_per_cycle() -> f64 {
    f64::NAN
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Iterations of `run` that take about `target_ns`.
fn calibrate(run: &mut Runner, target_ns: f64) -> u64 {
    let mut iters = 1;
    loop {
        let start = Instant::now();
        run(iters);
        let ns = start.elapsed().as_nanos() as f64;
        if ns > target_ns / 4.0 || iters > 1 << 30 {
            return ((iters as f64 * target_ns / ns.max(1.0)) as u64).max(1);
        }
        iters *= 4;
    }
}

/// Interleaved medians: round after round, every implementation runs one
/// sample of about 0.3 ms, in an order that rotates each round, so that
/// the noise of a shared machine falls on all of them alike.
fn wall(rounds: usize, filter: &str) {
    let mut ghz_samples = Vec::new();
    println!("Interleaved wall-clock medians of {rounds} rounds; ns per operation (cycles at the measured clock in the second table)");
    let mut results: BTreeMap<(usize, &str), Vec<(String, f64)>> = BTreeMap::new();
    for f in 0..FORMS.len() {
        for op in ops().into_iter().filter(|op| op.contains(filter)) {
            let imps: Vec<&str> = IMPLS
                .iter()
                .copied()
                .filter(|i| find(i, op).is_some())
                .collect();
            let mut runners: Vec<Runner> = imps
                .iter()
                .map(|i| (find(i, op).unwrap().prepare[f])())
                .collect();
            let iters: Vec<u64> = runners.iter_mut().map(|r| calibrate(r, 3e5)).collect();
            let mut samples = vec![Vec::new(); imps.len()];
            for round in 0..rounds {
                for k in 0..imps.len() {
                    let j = (k + round) % imps.len();
                    let start = Instant::now();
                    runners[j](iters[j]);
                    let ns = start.elapsed().as_nanos() as f64;
                    samples[j].push(ns / (iters[j] * Entry::ops_per_call(f)) as f64);
                }
                if round % 4 == 0 {
                    ghz_samples.push(1.0 / ns_per_cycle());
                }
            }
            let row = imps
                .iter()
                .zip(samples.iter_mut())
                .map(|(i, s)| (i.to_string(), median(s)))
                .collect();
            results.insert((f, op), row);
        }
    }
    let ghz = median(&mut ghz_samples);
    println!(
        "measured core clock: {ghz:.2} GHz (median of {} samples)",
        ghz_samples.len()
    );
    for (f, form) in FORMS.iter().enumerate() {
        println!("\n#### Wall clock, {form} form: ns per operation (median)\n");
        println!("| operation | ours | twin | glam | nalgebra | ours/twin | ours/min(peers) | proposed |");
        println!("|---|---:|---:|---:|---:|---:|---:|---:|");
        for op in ops() {
            let Some(row) = results.get(&(f, op)) else {
                continue;
            };
            let get = |imp: &str| row.iter().find(|(i, _)| i == imp).map(|(_, ns)| *ns);
            let (ours, twin, glam, na, proposed) = (
                get("ours"),
                get("twin"),
                get("glam"),
                get("nalgebra"),
                get("proposed"),
            );
            let ns = |x: Option<f64>| x.map_or_else(|| "–".into(), |x| format!("{x:.2}"));
            println!(
                "| {op} | {} | {} | {} | {} | {} | {} | {} |",
                ns(ours),
                ns(twin),
                ns(glam),
                ns(na),
                fmt_ratio(ours, twin),
                fmt_ratio(ours, min_peer(glam, na)),
                ns(proposed),
            );
        }
    }
}

/// How many instructions per call a tagged kernel may cost above its
/// twin's `untagged`. A single call must not cost one instruction more. In
/// loops, LLVM's register allocation and scheduling of the same code differ
/// by up to a percent either way (a spill here, a zero materialised
/// there): 2 % is allowed there.
fn allowance(in_a_loop: bool, untagged: f64) -> f64 {
    if in_a_loop {
        0.5 + 0.02 * untagged
    } else {
        0.5
    }
}

/// One table of instructions per `unit` (N per call) for the batch API's
/// variants: `(function, name)` rows.
fn print_batch_table(profile: &Profile, title: &str, unit: &str, rows: &[(&str, &str)]) {
    println!("\n#### Instructions per {title}\n");
    println!("| variant | instructions per {unit} |");
    println!("|---|---:|");
    for (function, name) in rows {
        println!(
            "| {name} | {} |",
            fmt_count(per_op(profile, function, N as u64))
        );
    }
}

/// The core clock in GHz and the median ns per operation (N per call) of
/// each variant, over `rounds` rounds that run one sample of every variant
/// each, in an order that rotates every round.
fn interleaved(variants: &[batch_api::Variant], rounds: usize) -> (f64, Vec<f64>) {
    let mut runners: Vec<Runner> = variants.iter().map(|(_, p)| p()).collect();
    let iters: Vec<u64> = runners.iter_mut().map(|r| calibrate(r, 3e5)).collect();
    let mut samples = vec![Vec::new(); runners.len()];
    let mut ghz_samples = Vec::new();
    for round in 0..rounds {
        for k in 0..runners.len() {
            let j = (k + round) % runners.len();
            let start = Instant::now();
            runners[j](iters[j]);
            samples[j].push(start.elapsed().as_nanos() as f64 / (iters[j] * N as u64) as f64);
        }
        ghz_samples.push(1.0 / ns_per_cycle());
    }
    let ghz = median(&mut ghz_samples);
    (ghz, samples.iter_mut().map(|s| median(s)).collect())
}

/// Throughput of N = 256 E·x̄ per batch, every variant interleaved.
fn batch(rounds: usize) {
    let (ghz, medians) = interleaved(batch_api::VARIANTS, rounds);
    let glam = medians[batch_api::VARIANTS
        .iter()
        .position(|(n, _)| n.starts_with("glam"))
        .expect("a glam loop")];
    // AVX2 with FMA: 4 f64 lanes, 2 FMA ports; 9 multiply-adds per E·x̄
    // (3 of them plain multiplies) make 9/4 vector operations per column on
    // 2 ports: 1.125 cycles per E·x̄.
    let limit = 9.0 / 4.0 / 2.0;
    println!("{N} E·x̄ per batch, L1-resident; median of {rounds} interleaved rounds; core clock {ghz:.2} GHz");
    println!("\n| variant | ns per E·x̄ | cycles per E·x̄ | throughput vs glam loop | fraction of the AVX2 limit (1.125 cycles) |");
    println!("|---|---:|---:|---:|---:|");
    for ((name, _), ns) in batch_api::VARIANTS.iter().zip(&medians) {
        let cycles = ns * ghz;
        println!(
            "| {name} | {ns:.3} | {cycles:.2} | {:.2}× | {:.0} % |",
            glam / ns,
            100.0 * limit / cycles
        );
    }
}

/// Throughput of N checked normalisations, interleaved as `batch`.
fn normalize_batch(rounds: usize) {
    let variants = batch_api::NORMALIZE_VARIANTS;
    let (ghz, medians) = interleaved(variants, rounds);
    let ours = medians[0];
    println!("{N} checked normalisations per batch, L1-resident; median of {rounds} interleaved rounds; core clock {ghz:.2} GHz");
    println!("\n| variant | ns per column | cycles per column | throughput vs ours |");
    println!("|---|---:|---:|---:|");
    for ((name, _), ns) in variants.iter().zip(&medians) {
        println!("| {name} | {ns:.3} | {:.2} | {:.2}× |", ns * ghz, ours / ns);
    }
}

// ---- the proposed kernels against the current ones ---------------------------

/// xorshift64*: reproducible inputs without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn signed(&mut self) -> f64 {
        2.0 * self.next() - 1.0
    }
    fn v3(&mut self) -> [f64; 3] {
        [self.signed(), self.signed(), self.signed()]
    }
}

/// The largest |a − b| over the elements, in units of ε, and whether every
/// element has the same bits.
fn compare(a: &[f64], b: &[f64]) -> (f64, bool) {
    let worst = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let same = a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
    (worst / f64::EPSILON, same)
}

fn accuracy(n: usize) {
    use hassenpflug_benches::{k_proposed as p, k_twin as t, ToPlain};
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut rows: BTreeMap<&str, (f64, usize)> = BTreeMap::new();
    let mut note = |name: &'static str, a: Vec<f64>, b: Vec<f64>| {
        let (d, same) = compare(&a, &b);
        let e = rows.entry(name).or_insert((0.0, 0));
        e.0 = e.0.max(d);
        e.1 += usize::from(!same);
    };
    for i in 0..n {
        // Axes and angles over the whole circle, tiny angles included.
        let angle = if i % 10 == 0 {
            1e-9 * rng.signed()
        } else {
            std::f64::consts::PI * rng.signed()
        };
        let axis = rng.v3();
        note(
            "rodrigues",
            p::from_axis_angle(axis, angle).unwrap().to_plain(),
            t::from_axis_angle(axis, angle).unwrap().to_plain(),
        );
    }
    println!("proposed against current on {n} random inputs (axes and angles over the circle, a tenth of the angles below 1e-9):\n");
    println!("| kernel | max abs difference | results not bit-identical |");
    println!("|---|---:|---:|");
    for (name, (d, differ)) in rows {
        println!("| {name} | {d:.2} ε | {differ} of {n} |");
    }
}
