//! FPU verification: every test set runs on the native
//! Rust-HDL simulation and on the emitted `fpu.v` under Verilator, and a
//! sample of it (every seventh case, [`sets::ICARUS_EVERY`]) under Icarus,
//! checked bit for bit (result and flags) against Berkeley
//! SoftFloat, with the CPU's own `f32` results as a second oracle, and with
//! the handshake checked every cycle (`sim/fpu_monitor.rs`).
//!
//! Sets: `grid_<op>` (TestFloat level-1 style, all pairs, streamed),
//! `random` (uniform bits and related pairs, all ops interleaved as densely
//! as the overlap rules allow), `sequential` (the simple start-on-ready
//! protocol with random idle gaps), `directed` (the corner cases of
//! `sim/fpu_cases.rs::directed`, plus resets mid-operation), proptest
//! properties (native). Each run prints its vector count per op and
//! simulator.
//!
//! Every other FPU configuration the tests build ([`sets::OTHER_FPUS`]: the other
//! presets' FPUs and one of each depth, divider width, product and option of
//! `spec/config.rs`'s `FpuConfig`) runs a smaller
//! version of the same sets (`configs::*`: directed, random, sequential and
//! a grid sample) on native, Verilator and an Icarus sample, with the
//! monitor taking latencies and the division interval from that
//! configuration.
//!
//! Also: the oracles against each other, the monitor against injected
//! faults, the emitted Verilog against reserved words. (Lint: `lint.rs`;
//! latches and `check -assert`: the synthesis bars, `synth.rs`.) The sets
//! as streams, and the other configurations: `fpu/sets.rs`.
mod common;
#[path = "fpu/sets.rs"]
mod sets;

use common::{present, seed, strategies, verify};
use sets::*;
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use raytri_spec::config::FpuConfig;
use raytri_golden::fpu_ref::{self, op};
use raytri_sim::fpu_cases::{self, Case, OPS};
use raytri_sim::dut::Backend;
use raytri_sim::fpu_bench;
use raytri_sim::fpu_driver;
use raytri_sim::fpu_monitor::{self, Event};
use raytri_sim::fpu_stream::{FpuStep, FpuStream, When};
use raytri_sim::fpu_score;
use raytri_sim::verilog::{self, Simulator};

/// The tests `native`, `icarus` and `verilator` of a module whose
/// `run(backend)` runs its sets on one back end.
macro_rules! backend_tests {
    () => {
        #[test]
        fn native() {
            run(Backend::Native)
        }
        #[test]
        fn icarus() {
            run(Backend::Icarus)
        }
        #[test]
        fn verilator() {
            run(Backend::Verilator)
        }
    };
}

macro_rules! per_backend {
    ($set:ident, $label:expr, $stream:expr) => {
        mod $set {
            use super::*;
            fn run(be: Backend) {
                if present(be) {
                    if be == Backend::Icarus {
                        verify(&format!("{}-sample", $label), be, &icarus_sample($stream));
                    } else {
                        verify($label, be, &$stream);
                    }
                }
            }
            backend_tests!();
        }
    };
}

// The grid, one test per op and simulator (they balance over the cores).
per_backend!(grid_add, "grid add", grid_stream(op::ADD));
per_backend!(grid_sub, "grid sub", grid_stream(op::SUB));
per_backend!(grid_mul, "grid mul", grid_stream(op::MUL));
per_backend!(grid_div, "grid div", grid_stream(op::DIV));
per_backend!(grid_cmp, "grid cmp", grid_stream(op::CMP));
per_backend!(random, "random", random_stream());
per_backend!(sequential, "sequential", sequential_stream());
per_backend!(directed, "directed", directed_stream());

macro_rules! per_config {
    ($name:ident, $cfg:expr) => {
        mod $name {
            use super::*;
            fn run(be: Backend) {
                if present(be) {
                    for (label, s) in config_sets($cfg) {
                        assert_eq!(s.fpu, $cfg);
                        if be == Backend::Icarus {
                            verify(&format!("{label}-sample"), be, &icarus_sample(s));
                        } else {
                            verify(&label, be, &s);
                        }
                    }
                }
            }
            backend_tests!();
        }
    };
}

// The other configurations (the `configs_` prefix selects them all).
per_config!(configs_d3_b1, OTHER_FPUS[0]);
per_config!(configs_d4_b4, OTHER_FPUS[1]);
per_config!(configs_d4_b2, OTHER_FPUS[2]);
per_config!(configs_d5_b2, OTHER_FPUS[3]);
per_config!(configs_d5_b1, OTHER_FPUS[4]);
per_config!(configs_in_d5_b2, OTHER_FPUS[5]);
per_config!(configs_in_d3_b1, OTHER_FPUS[6]);
per_config!(configs_d3_b1_m4, OTHER_FPUS[7]);
per_config!(configs_d3_b1_m2_p2, OTHER_FPUS[8]);
per_config!(configs_d3_b1_p2, OTHER_FPUS[9]);
per_config!(configs_d3_b1_m2_p2_db, OTHER_FPUS[10]);

#[test]
fn grid_is_testfloat_level1_sized() {
    for op in OPS {
        let g = fpu_cases::grid(op);
        assert!(g.len() >= 46_464, "grid of {} has {} cases < 46,464", fpu_ref::op_name(op), g.len());
    }
    let ops = fpu_cases::grid_operands();
    assert_ne!(ops.len() % ICARUS_EVERY, 0, "Icarus' sample stride must be prime to the grid's side");
    // Every exponent and both signs present.
    for &e in &fpu_cases::GRID_EXPONENTS {
        for s in [0, 1] {
            assert!(ops.iter().any(|&x| (x >> 23) & 0xFF == e && x >> 31 == s), "exponent {e} sign {s} missing");
        }
    }
}

#[test]
fn directed_thesis_case_expected_by_oracles() {
    // The subnormal product fpu100 got wrong: both oracles must give 0x80340138.
    let (r, _) = fpu_ref::softfloat(op::MUL, 0xC180_0300, 0x0003_4000);
    assert_eq!(r, 0x8034_0138, "softfloat gives {r:08x}");
    assert_eq!(fpu_ref::cpu(op::MUL, 0xC180_0300, 0x0003_4000), 0x8034_0138);
}

/// The two oracles agree on every result, and SoftFloat's raw flag byte
/// uses the SPEC's bit order, over the grid and random cases of every op.
#[test]
fn oracles_agree() {
    let mut cases: Vec<Case> = OPS.iter().flat_map(|&op| fpu_cases::grid(op)).collect();
    cases.extend(fpu_cases::random_mix(seed(3), &OPS, 100_000));
    cases.extend(fpu_cases::directed().iter().map(|d| (d.op, d.a, d.b)));
    let mut bad = Vec::new();
    let mut layout_bad = Vec::new();
    for &(op, a, b) in &cases {
        let (sf, flags) = fpu_ref::softfloat(op, a, b);
        let cpu = fpu_ref::cpu(op, a, b);
        if sf != cpu {
            bad.push(format!("{} {:08x} {:08x}: softfloat {sf:08x} cpu {cpu:08x}", fpu_ref::op_name(op), a, b));
        }
        if fpu_ref::is_nan(sf) && sf != fpu_ref::CANONICAL_NAN {
            bad.push(format!("non-canonical NaN {sf:08x}"));
        }
        if op == op::CMP && flags & !fpu_ref::flag::NV != 0 {
            bad.push(format!("compare raised {flags:02x}"));
        }
        if op == op::CMP && (flags != 0) != (fpu_ref::is_snan(a) || fpu_ref::is_snan(b)) {
            bad.push(format!("compare {a:08x} {b:08x}: NV {flags:02x} not exactly for sNaN"));
        }
        if op < op::CMP && !fpu_ref::softfloat_raw_flags_match_spec(op, a, b) {
            layout_bad.push(format!("{} {:08x} {:08x}", fpu_ref::op_name(op), a, b));
        }
    }
    println!("oracles: softfloat and cpu compared on {} cases", cases.len());
    assert!(bad.is_empty(), "{} oracle disagreements, first: {:?}", bad.len(), &bad[..bad.len().min(20)]);
    assert!(layout_bad.is_empty(), "SoftFloat flag byte not in SPEC order: {:?}", &layout_bad[..layout_bad.len().min(20)]);
}

/// The monitor and scoreboard catch faults: a wrong bit, a missing or
/// late pulse, a spurious pulse, an output change without ready_o, a
/// truncated log, an empty run.
#[test]
fn monitor_detects_injected_faults() {
    let cases: Vec<Case> = fpu_cases::directed().iter().map(|d| (d.op, d.a, d.b)).collect();
    let stream = FpuStream::sequential(&cases);
    let log = fpu_driver::run_native(&stream, None).unwrap();
    let good = fpu_score::score(Backend::Native, &stream, &fpu_monitor::check(&stream, &log));
    assert!(good.ok(), "{}", good.details());
    let first_ready = log.events.iter().position(|e| matches!(e, Event::Ready { .. })).unwrap();
    let verdict = |l: &fpu_monitor::Log| fpu_score::score(Backend::Native, &stream, &fpu_monitor::check(&stream, l));
    let mutate = |f: &dyn Fn(&mut Vec<Event>)| {
        let mut l = log.clone();
        f(&mut l.events);
        verdict(&l)
    };
    // A flipped result bit and a flipped flag.
    let r = mutate(&|ev| {
        if let Event::Ready { result, .. } = &mut ev[first_ready] {
            *result ^= 1 << 7;
        }
    });
    assert_eq!(r.total_mismatches, 1, "flipped result bit not caught");
    let r = mutate(&|ev| {
        if let Event::Ready { flags, .. } = &mut ev[first_ready] {
            *flags ^= fpu_ref::flag::UF;
        }
    });
    assert_eq!(r.total_mismatches, 1, "flipped flag not caught");
    // A missing pulse.
    let r = mutate(&|ev| {
        ev.remove(first_ready);
    });
    assert!(!r.ok() && r.total_protocol >= 1, "missing ready_o not caught");
    // A late pulse (one cycle after its due cycle).
    let r = mutate(&|ev| {
        if let Event::Ready { cycle, .. } = &mut ev[first_ready] {
            *cycle += 1;
        }
    });
    assert!(r.total_protocol >= 2, "late ready_o not caught");
    // A spurious pulse in an idle cycle, and an output change without ready_o.
    let end = match log.events.last() {
        Some(Event::End { cycle, .. }) => *cycle,
        _ => panic!("no end"),
    };
    let r = mutate(&|ev| ev.insert(ev.len() - 1, Event::Ready { cycle: end - 1, result: 0, flags: 0 }));
    assert!(r.total_protocol >= 1, "spurious ready_o not caught");
    let r = mutate(&|ev| ev.insert(ev.len() - 1, Event::Hold { cycle: end - 1, result: 1, flags: 0 }));
    assert!(r.total_protocol >= 1, "hold violation not caught");
    // A truncated log.
    let r = mutate(&|ev| {
        ev.pop();
    });
    assert!(!r.ok(), "truncated log not caught");
    // A run that checks nothing fails.
    let empty = FpuStream::default();
    let l = fpu_driver::run_native(&empty, None).unwrap();
    assert!(!fpu_score::score(Backend::Native, &empty, &fpu_monitor::check(&empty, &l)).ok());
    // An illegal stream (two results due in one cycle) is refused.
    let clash = FpuStream {
        steps: vec![
            FpuStep { when: When::AfterReady(0), op: op::ADD, a: 0, b: 0 },
            FpuStep { when: When::After(2), op: op::CMP, a: 0, b: 0 },
        ],
        fpu: FpuConfig::default(),
    };
    assert!(clash.check_legal().is_err());
}

/// A mismatch report names op, operands (hex and float), expected and
/// actual bits and flags, and a VCD of the case is written under target/.
#[test]
fn mismatch_report_is_readable_and_writes_vcd() {
    let stream = FpuStream::sequential(&[(op::ADD, 0x3F80_0000, 0x4000_0000), (op::MUL, 0xC180_0300, 0x0003_4000)]);
    let mut log = fpu_driver::run_native(&stream, None).unwrap();
    // Corrupt the second result as a faulty simulator would.
    let second = log.events.iter().enumerate().filter(|(_, e)| matches!(e, Event::Ready { .. })).nth(1).unwrap().0;
    if let Event::Ready { result, flags, .. } = &mut log.events[second] {
        *result = 0x8034_0137;
        *flags = fpu_ref::flag::NX;
    }
    let rep = fpu_score::score(Backend::Native, &stream, &fpu_monitor::check(&stream, &log));
    assert_eq!(rep.total_mismatches, 1);
    let text = rep.details();
    for needle in ["mul", "0xC1800300", "-1.6001", "0x00034000", "0x80340138", "0x80340137", "NX", "flags"] {
        assert!(text.contains(needle), "report lacks {needle:?}:\n{text}");
    }
    let vcds = fpu_score::write_mismatch_vcd(Backend::Native, &stream, &rep, "selftest", 4);
    assert_eq!(vcds.len(), 1, "no VCD written");
    let (path, reproduced) = &vcds[0];
    assert!(path.starts_with(raytri_sim::verilog::target_dir()), "VCD outside target/: {}", path.display());
    let vcd = std::fs::read_to_string(path).unwrap();
    assert!(vcd.contains("$enddefinitions") && vcd.contains("result_o"), "VCD {} looks empty", path.display());
    // The design itself is right, so the isolated re-run does not reproduce the fault.
    assert!(!reproduced);
}

/// Packed streams start operations at the documented rates: one a cycle for the
/// pipelined ops, divisions DIV_INTERVAL apart.
#[test]
fn packed_streams_start_at_documented_rates() {
    for op in [op::ADD, op::SUB, op::MUL, op::CMP] {
        let s = FpuStream::packed(&[(op, 0, 0); 10]);
        assert!(s.steps.iter().all(|i| i.when == When::After(1)), "{}: {:?}", fpu_ref::op_name(op), s.steps);
    }
    let s = FpuStream::packed(&[(op::DIV, 0, 0); 10]);
    assert_eq!(s.steps[0].when, When::After(1));
    assert!(s.steps[1..].iter().all(|i| i.when == When::After(FpuConfig::default().div_interval())));
    for cfg in OTHER_FPUS {
        let s = FpuStream::packed_on(cfg, &[(op::DIV, 0, 0); 10]);
        assert!(s.steps[1..].iter().all(|i| i.when == When::After(cfg.div_interval())), "{cfg:?}");
        let s = FpuStream::packed_on(cfg, &[(op::MUL, 0, 0); 10]);
        // Pipelined, one a cycle; iterative, after each one's busy cycles.
        assert!(s.steps[1..].iter().all(|i| i.when == When::After(1 + cfg.mul_busy())), "{cfg:?}");
        s.check_legal().unwrap();
    }
    // The iterative product: nothing starts in a mul's busy cycles, and a
    // stream that starts something there is refused.
    let m4 = OTHER_FPUS[7];
    assert_eq!(m4.mul_busy(), 5);
    let s = FpuStream::packed_on(m4, &[(op::MUL, 0, 0), (op::CMP, 0, 0), (op::ADD, 0, 0)]);
    assert_eq!(s.steps.iter().map(|i| i.when).collect::<Vec<_>>(), [When::After(1), When::After(6), When::After(1)]);
    s.check_legal().unwrap();
    let early = FpuStream {
        steps: vec![
            FpuStep { when: When::AfterReady(0), op: op::MUL, a: 0, b: 0 },
            FpuStep { when: When::After(5), op: op::ADD, a: 0, b: 0 },
        ],
        fpu: m4,
    };
    assert!(early.check_legal().unwrap_err().to_string().contains("rule (3)"));
    // Mixed: add in cycle 1 (due 4), compare in 2 (due 3); a compare in 3
    // would be due with the add, so it waits until 4.
    let s = FpuStream::packed(&[(op::ADD, 0, 0), (op::CMP, 0, 0), (op::CMP, 0, 0)]);
    assert_eq!(s.steps.iter().map(|i| i.when).collect::<Vec<_>>(), [When::After(1), When::After(1), When::After(2)]);
    s.check_legal().unwrap();
}

/// The log and its text form round-trip (the Verilog benches write the text).
#[test]
fn log_text_round_trips() {
    let stream = directed_stream();
    let log = fpu_driver::run_native(&stream, None).unwrap();
    assert_eq!(fpu_monitor::Log::parse(&log.to_text()).unwrap(), log);
    assert!(fpu_monitor::Log::parse("r 1 zz 00\n").is_err());
}

/// The three simulators produce the same log, line for line (same cycles,
/// same values), on the directed stream with resets.
#[test]
fn simulators_log_identically() {
    let stream = directed_stream();
    let native = fpu_driver::run_native(&stream, None).unwrap();
    for sim in [Backend::Icarus, Backend::Verilator] {
        if !present(sim) {
            continue;
        }
        let l = fpu_driver::run(sim, &stream, "log-identity", None).unwrap();
        assert_eq!(l.to_text(), native.to_text(), "{sim} log differs from native");
    }
}

fn native_ok(cases: &[Case], packed: bool) -> Result<(), TestCaseError> {
    let stream = if packed { FpuStream::packed(cases) } else { FpuStream::sequential(cases) };
    let log = fpu_driver::run_native(&stream, None).map_err(|e| TestCaseError::fail(format!("{e:#}")))?;
    let rep = fpu_score::score(Backend::Native, &stream, &fpu_monitor::check(&stream, &log));
    prop_assert!(rep.ok(), "{}", rep.details());
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, failure_persistence: Some(Box::new(FileFailurePersistence::Direct("testbench/proptest-regressions/fpu.txt"))), ..ProptestConfig::default() })]

    /// Random and related pairs, start-on-ready protocol, native simulation.
    #[test]
    fn prop_native_sequential(cases in prop::collection::vec(strategies::case(), 1..24)) {
        native_ok(&cases, false)?;
    }

    /// Random and related pairs, overlapped as densely as allowed, native simulation.
    #[test]
    fn prop_native_streamed(cases in prop::collection::vec(strategies::case(), 1..24)) {
        native_ok(&cases, true)?;
    }
}

/// The Verilog path can fail: the emitted fpu.v with one rounding bug
/// planted (ties no longer go to even) is caught by the directed cases
/// under Icarus, with the bad case reported.
#[test]
fn verilog_path_detects_a_planted_bug() {
    let sim = Simulator::Icarus;
    if !present(Backend::Icarus) {
        return;
    }
    let good = raytri_rtl::emit::fpu_verilog();
    // Mutation site: the rounder's round-up condition `guard & (sticky | lsb)`.
    let site = "(guard & (sticky | yd[32'h8]))";
    assert_eq!(
        good.matches(site).count(),
        1,
        "mutation site {site:?} not found once in fpu.v: update this test to the rounder's emitted round-up condition"
    );
    let mut bench = fpu_bench::fpu_bench(FpuConfig::default(), false);
    bench.name = "fpu_tb_mutant".into();
    bench.sources[1].1 = good.replace(site, "(guard & sticky)");
    let compiled = verilog::build(sim, &bench).unwrap();
    let stream = directed_stream();
    let log = fpu_bench::run_verilog(&compiled, &stream, &fpu_bench::run_dir("mutant-icarus"), None).unwrap();
    let rep = fpu_score::score(Backend::Icarus, &stream, &fpu_monitor::check(&stream, &log));
    assert!(rep.total_mismatches > 0, "the planted rounding bug went unnoticed");
    // A tie with an odd last bit: 0x00800003 / 2 must round up to 0x00400002.
    assert!(
        rep.mismatches.iter().any(|m| m.op == op::MUL && m.b == 0x0080_0003 && m.expected.0 == 0x0040_0002),
        "{}",
        rep.details()
    );
    println!("planted rounding bug in fpu.v: caught by {} of {} directed vectors (icarus)", rep.total_mismatches, rep.total());
}

/// No declared name in the emitted Verilog is a Verilog-2005 reserved word.
#[test]
fn emitted_verilog_has_no_reserved_words() {
    let v = raytri_rtl::emit::fpu_verilog();
    let bad = verilog::reserved_word_declarations(&v);
    assert!(bad.is_empty(), "fpu.v declares reserved words (line, name): {bad:?}");
    // The check itself works.
    assert_eq!(verilog::reserved_word_declarations("  reg  [31:0] small;\n").len(), 1);
}


/// `raytri fpu-soak` on several threads checks every case it generates and
/// sums the chunks whatever their number: the same counts and cycles on one
/// thread and on two.
#[test]
fn fpu_soak_counts_every_case_on_any_number_of_threads() {
    let run = |threads: &str| {
        let o = common::run_raytri(&["fpu-soak", "--ops", "300", "--chunk", "70", "--sim", "native", "--quiet", "--threads", threads]);
        let out = String::from_utf8_lossy(&o.stdout).to_string();
        assert!(o.status.success(), "fpu-soak failed:\n{out}\n{}", String::from_utf8_lossy(&o.stderr));
        let checked = out.lines().find(|l| l.starts_with("checked: ")).unwrap_or_else(|| panic!("{out}")).to_string();
        assert!(out.contains("mismatches: 0; protocol errors: 0; oracle disagreements: 0"), "{out}");
        checked
    };
    let one = run("1");
    assert_eq!(one, "checked: add 300, sub 300, mul 300, div 300, cmp 300 (1500 cases, ".to_string() + one.split(", ").last().unwrap());
    assert_eq!(run("2"), one, "the chunks summed differently on two threads");
    println!("fpu-soak: {one} on 1 and on 2 threads");
}

/// `raytri fpu-soak --sim icarus` removes each clean chunk's vector and log
/// files (a long soak would otherwise leave gigabytes under
/// `target/fpu-runs/`): no `soak-…` run directory is left after a clean run.
#[test]
fn fpu_soak_on_icarus_leaves_no_chunk_files() {
    if !present(Backend::Icarus) {
        return;
    }
    let runs = raytri_sim::verilog::target_dir().join("fpu-runs");
    let soak_dirs = || -> Vec<String> {
        let names: Vec<String> = std::fs::read_dir(&runs)
            .map(|d| d.filter_map(|e| e.ok()).map(|e| e.file_name().to_string_lossy().to_string()).collect())
            .unwrap_or_default();
        names.into_iter().filter(|n| n.starts_with("soak-")).collect()
    };
    let before = soak_dirs();
    let o = common::run_raytri(&["fpu-soak", "--ops", "40", "--chunk", "20", "--sim", "icarus", "--quiet", "--threads", "2"]);
    let out = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(o.status.success(), "fpu-soak failed:\n{out}\n{}", String::from_utf8_lossy(&o.stderr));
    assert!(out.contains("mismatches: 0; protocol errors: 0"), "{out}");
    let left: Vec<String> = soak_dirs().into_iter().filter(|d| !before.contains(d)).collect();
    assert!(left.is_empty(), "fpu-soak left run directories under {}: {left:?}", runs.display());
    println!("fpu-soak on icarus: {} chunks, no run directory left", 40 / 20);
}

/// A testbench run whose files are missing is an error naming the plusarg,
/// not a silent empty run (the shared preamble's refusal is read).
#[test]
fn a_bench_run_without_its_files_is_an_error() {
    if !present(Backend::Icarus) {
        return;
    }
    let b = fpu_bench::build_fpu_bench(raytri_spec::config::DEFAULT.fpu, Simulator::Icarus, false).unwrap();
    let dir = verilog::target_dir().join("fpu-runs").join("no-files");
    std::fs::create_dir_all(&dir).unwrap();
    let err = b.run(&[], &dir).unwrap_err();
    assert!(format!("{err:#}").contains("missing +vectors=FILE"), "{err:#}");
    let err = b.run(&["vectors=/nonexistent/v.txt".into(), "out=o.txt".into()], &dir).unwrap_err();
    assert!(format!("{err:#}").contains("cannot open /nonexistent/v.txt"), "{err:#}");
}
