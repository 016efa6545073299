//! The accelerator tests' scoreboard: what the golden model and its cycle
//! model expect of a request, running a plan on a simulator and reporting
//! every failure readably (with a VCD of the first failing transaction),
//! and the Icarus sample of a set.
use super::common::present;
use rand::{rngs::StdRng, SeedableRng};
use raytri_golden::model;
use raytri_sim::dut::{Backend, Options as DutOptions, Request};
use raytri_sim::rti_driver::Log;
use raytri_sim::rti_plan::{self, Expected, Options, Plan};
use raytri_spec::config::{Config, DEFAULT};
use std::collections::BTreeMap;
use std::time::Instant;

/// The golden model and its cycle model: what the unit (default
/// configuration) must answer.
pub fn expected(w: &Request) -> Expected {
    expected_on(&DEFAULT, w)
}

/// The golden model and the cycle model of configuration `cfg`.
pub fn expected_on(cfg: &Config, w: &Request) -> Expected {
    Expected::golden(cfg, w)
}

/// A request as hex and as floats, grouped O, D, V0, V1, V2.
pub fn describe(w: &Request) -> String {
    let names = ["O", "D", "V0", "V1", "V2"];
    let mut s = String::new();
    for (k, n) in names.iter().enumerate() {
        let v = &w[3 * k..3 * k + 3];
        s.push_str(&format!(
            "  {n:2} = {:08x} {:08x} {:08x}  ({:e}, {:e}, {:e})\n",
            v[0],
            v[1],
            v[2],
            f32::from_bits(v[0]),
            f32::from_bits(v[1]),
            f32::from_bits(v[2])
        ));
    }
    s
}

/// Writes a VCD of `w` alone (plain protocol) on `b` under target/ (the
/// Verilated model with a traced build); returns its path or why not.
pub fn failure_vcd(cfg: &Config, set: &str, b: Backend, w: &Request) -> String {
    let mut rng = StdRng::seed_from_u64(0);
    let p = rti_plan::plan(&[*w], &|w: &Request| expected_on(cfg, w), &Options::plain(), &mut rng);
    let path = raytri_sim::verilog::target_dir().join("rti-failures").join(format!("{set}-{b}.vcd"));
    let opt = raytri_sim::dut::Options { vcd: Some(path.clone()), cold: false, config: cfg.clone() };
    match b.open_with(&opt).and_then(|mut dut| dut.play(&p.trace)) {
        Ok(_) => path.display().to_string(),
        Err(e) => format!("(could not write a VCD: {e:#})"),
    }
}

/// Icarus runs every `ICARUS_EVERY`-th transaction of each set (a sample,
/// planned with the same protocol options; 3 is prime to the 8 special
/// values per word of the special-words set, so the sample has them all):
/// it is several times slower than the native model and 1,000 times slower
/// than Verilator, which run every set in full and check the same emitted
/// Verilog.
pub const ICARUS_EVERY: usize = 3;

/// Icarus' sample of `txns`, planned under `opt`.
pub fn icarus_sample(txns: &[Request], opt: &Options, rng: &mut StdRng) -> Plan {
    icarus_sample_on(&DEFAULT, txns, opt, rng)
}

/// [`icarus_sample`] for configuration `cfg`.
pub fn icarus_sample_on(cfg: &Config, txns: &[Request], opt: &Options, rng: &mut StdRng) -> Plan {
    let s: Vec<Request> = txns.iter().step_by(ICARUS_EVERY).copied().collect();
    rti_plan::plan(&s, &|w: &Request| expected_on(cfg, w), &opt.clone().on(cfg), rng)
}

/// Runs `plan` on `b`, scores its log and compares it with `reference`'s
/// log of the same plan, if any. Prints the counts; panics with a readable
/// report on any failure. `None` if `b` cannot run here.
pub fn check_on(cfg: &Config, set: &str, b: Backend, plan: &Plan, reference: Option<(Backend, &Log)>) -> Option<Log> {
    if !present(b) {
        return None;
    }
    let done = plan.txns.iter().filter(|p| p.done.is_some()).count();
    let t = Instant::now();
    let played = b
        .open_with(&DutOptions { config: cfg.clone(), ..Default::default() })
        .and_then(|mut dut| dut.play(&plan.trace))
        .unwrap_or_else(|e| panic!("accel {set} [{b}]: run failed: {e:#}"));
    let (log, viol) = (played.log, played.violations);
    let fails = rti_plan::score(plan, &log, 20);
    let mut msg = String::new();
    for v in viol.iter().take(20) {
        msg.push_str(&format!("  invariant, cycle {}: {}\n", v.cycle, v.what));
    }
    let mut first_txn = None;
    for f in &fails {
        msg.push_str(&format!("  cycle {}: {}\n", f.cycle, f.what));
        if let Some(i) = f.txn {
            let p = &plan.txns[i];
            msg.push_str(&format!(
                "  transaction {i}, golden exit {} (latency {}), expected collision {} data {:08x} ({:e}):\n{}",
                p.expected.exit,
                p.expected.latency,
                p.expected.collision as u8,
                p.expected.data,
                f32::from_bits(p.expected.data),
                describe(&p.words)
            ));
            first_txn.get_or_insert(i);
        }
    }
    if let Some((rb, r)) = reference {
        if *r != log {
            let a = r.to_text();
            let c = log.to_text();
            let (k, (x, y)) = a
                .lines()
                .zip(c.lines())
                .enumerate()
                .find(|(_, (x, y))| x != y)
                .unwrap_or((0, ("(length differs)", "")));
            msg.push_str(&format!("  log differs from the {rb} one at line {}: {rb} {x:?}, {b} {y:?}\n", k + 1));
        }
    }
    let line = format!(
        "accel {set} [{b}]: {} transactions ({} completed, {} interrupted by rst), {} cycles, {} failures, {} invariant violations{} ({:.1} s)",
        plan.txns.len(),
        done,
        plan.txns.len() - done,
        plan.trace.cycles(),
        fails.len(),
        viol.len(),
        reference.map_or(String::new(), |(rb, _)| format!(", log = {rb}'s")),
        t.elapsed().as_secs_f64()
    );
    println!("{line}");
    if !msg.is_empty() {
        if let Some(i) = first_txn {
            for vb in [Backend::Native, b] {
                msg.push_str(&format!("  VCD of that transaction ({vb}): {}\n", failure_vcd(cfg, set, vb, &plan.txns[i].words)));
                if b == Backend::Native {
                    break;
                }
            }
        }
        panic!("{line}\n{msg}");
    }
    Some(log)
}

/// Runs `plan` on the native model and on Verilator, and Icarus' `sample`
/// of the same set on Icarus; scores every log; compares Verilator's log
/// with the native one, and Icarus' with Verilator's (else the native
/// model's) log of the sample.
pub fn verify(set: &str, plan: &Plan, sample: &Plan) {
    verify_on(&DEFAULT, set, plan, sample, true)
}

/// [`verify`] on configuration `cfg`; without `verilator`, the native model
/// and Icarus only.
pub fn verify_on(cfg: &Config, set: &str, plan: &Plan, sample: &Plan, verilator: bool) {
    let native = check_on(cfg, set, Backend::Native, plan, None).expect("the native model always runs");
    let verilator =
        if verilator { check_on(cfg, set, Backend::Verilator, plan, Some((Backend::Native, &native))) } else { None };
    if !present(Backend::Icarus) {
        return;
    }
    let reference = if verilator.is_some() { Backend::Verilator } else { Backend::Native };
    let opt = DutOptions { config: cfg.clone(), ..Default::default() };
    let mut dut = reference.open_with(&opt).unwrap_or_else(|e| panic!("accel {set}-sample [{reference}]: {e:#}"));
    let r = dut.play(&sample.trace).unwrap_or_else(|e| panic!("accel {set}-sample [{reference}]: {e:#}")).log;
    check_on(cfg, &format!("{set}-sample"), Backend::Icarus, sample, Some((reference, &r)));
}

pub fn exits(txns: &[Request]) -> BTreeMap<&'static str, usize> {
    let mut m = BTreeMap::new();
    for w in txns {
        *m.entry(model::intersect_words(w).exit.name()).or_insert(0) += 1;
    }
    m
}
