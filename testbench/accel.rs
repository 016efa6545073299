//! The accelerator's testbench: the serial protocol driven on the native
//! Rust-HDL model and on the emitted `ray_triangle_intersection.v` under
//! Verilator (in process) and Icarus (a sample of every set, every third
//! transaction, [`check::ICARUS_EVERY`]), every output bit and every latency
//! checked against the golden model and its cycle model, cycle by cycle, and
//! the simulators' output logs compared line for line (Verilator's with the
//! native model's, Icarus' with Verilator's on its sample).
//!
//! Driver, monitor and scoreboard: `sim/rti_plan.rs` (gaps, noise while
//! busy, back-to-back transactions, resets mid-load and mid-computation;
//! `done_o` exactly once per transaction, outputs held, 0 after reset).
//! Per-cycle invariants of the internals: `sim/rti_driver.rs`.
//! Stimulus: `sim/rti_cases.rs` (directed categories) plus meshes and
//! proptest here. Seeds: `RAYTRI_SEED`. The scoreboard these tests share
//! (expected answers, running and reporting a plan): `accel/check.rs`.
mod common;
#[path = "accel/check.rs"]
mod check;

use check::*;
use common::{present, seed};
use proptest::prelude::*;
use proptest::test_runner::FileFailurePersistence;
use rand::{rngs::StdRng, Rng, SeedableRng};
use raytri_golden::{cycle, model};
use raytri_spec::config::{self, Config, Scheduling, DEFAULT};
use raytri_sim::dut::{Backend, Options as DutOptions, Request};
use raytri_sim::rti_cases;
use raytri_sim::rti_driver::{self, Log};
use raytri_sim::rti_plan::{self, Options, Phase, Plan};
use raytri_sim::verilog::Simulator;
use std::collections::BTreeMap;
use std::time::Instant;

#[test]
fn latency_table_is_the_schedule() {
    // The latency of an exit is its step in the schedule plus one: the
    // schedule decides step k in the start cycle + k, done_o follows one
    // cycle later. Every preset and the
    // ad-hoc configurations: the schedule needs no FPU built, only its
    // latencies.
    // The sequential schedule on every preset's FPU, with and without
    // forwarding: the cycle model counts those itself.
    let sequential = config::PRESETS.into_iter().flat_map(|c| {
        [false, true].map(|forwarding| Config { name: "sequential".into(), forwarding, scheduling: Scheduling::Sequential, ..c.clone() })
    });
    for cfg in config::PRESETS.into_iter().chain(ad_hoc()).chain(sequential) {
        let (s, _) = raytri_rtl::accel::schedule_of(&cfg);
        for g in model::Exit::ALL {
            assert_eq!(raytri_rtl::accel::latency(&cfg, g), s.exit_step[&g] + 1, "{}: latency of exit {g}", cfg.name);
        }
        if cfg.scheduling == Scheduling::List {
            // The list schedule is never worse than the thesis' one on the
            // same FPU; on a fully pipelined FPU (no blocking multiplier or
            // divider) it keeps within 150 cycles.
            let seq = Config { scheduling: Scheduling::Sequential, ..cfg.clone() };
            let (hit, seq_hit) = (raytri_rtl::accel::latency(&cfg, model::Exit::Hit), raytri_rtl::accel::latency(&seq, model::Exit::Hit));
            assert!(hit <= seq_hit, "{}: the list schedule's hit ({hit}) is later than the sequential one's ({seq_hit})", cfg.name);
            let f = cfg.fpu;
            if f.mul_bits == raytri_spec::config::MUL_FULL && !f.div_blocking {
                assert!(hit <= 150, "{}: worst case over the 150-cycle budget", cfg.name);
            }
        }
        println!("{} ({:?}): latency per exit {:?}", cfg.name, cfg, raytri_rtl::accel::latency_table(&cfg));
    }
    // The cycle model counts a sequential schedule's latencies from SPEC §2's
    // operations alone: the scheduler's must be the same.
    for cfg in config::PRESETS.into_iter().chain(ad_hoc()).chain(config::PRESETS.into_iter().flat_map(|c| {
        [false, true].map(|forwarding| Config { forwarding, scheduling: Scheduling::Sequential, ..c.clone() })
    })) {
        if cfg.scheduling == Scheduling::Sequential {
            assert_eq!(
                raytri_rtl::accel::latency_table(&cfg),
                cycle::sequential_table(&cfg),
                "{cfg:?}: the schedule's latencies against the cycle model's count"
            );
        }
    }
}

/// Configurations beside the presets that the tests verify: the default
/// without forwarding (a list schedule of its own) and the thesis' schedule
/// with forwarding (each operation starts in the cycle the previous result
/// is due, taking it off `result_o`).
fn ad_hoc() -> [Config; 2] {
    [
        Config {
            name: "default-no-forwarding".into(),
            summary: "the default without forwarding".into(),
            forwarding: false,
            ..DEFAULT
        },
        Config {
            name: "thesis-forwarding".into(),
            summary: "the thesis' schedule with forwarding".into(),
            forwarding: true,
            ..config::THESIS
        },
    ]
}

/// A sample of every stimulus category and of the stressed protocol for
/// configuration `cfg`: its transactions, its plan, Icarus' sample.
fn preset_sample(cfg: &Config, per_category: usize, random: usize, rng: &mut StdRng) -> (Vec<Request>, Plan, Plan) {
    let mut txns = vec![];
    for c in rti_cases::CATEGORIES {
        txns.extend(rti_cases::category(c, per_category, rng));
    }
    txns.extend(rti_cases::random_mix(rng, random));
    let expect = |w: &Request| expected_on(cfg, w);
    let plan = rti_plan::plan(&txns, &expect, &Options::stress().on(cfg), rng);
    let sample = icarus_sample_on(cfg, &txns, &Options::stress(), rng);
    (txns, plan, sample)
}

/// Every preset (`config::PRESETS`), verified as the default design is: a
/// sample of every stimulus category and of random requests under the
/// stressed protocol (gaps, noise, resets), on the native model and
/// Verilator in full and on Icarus every third transaction, every output
/// bit and every latency checked against the golden model and the preset's
/// cycle model, the simulators' logs compared. `raytri soak --config NAME`
/// is the long version. A preset whose serial top is an earlier one's (`lanes`: `default`'s
/// core behind its stream top, which `testbench/stream.rs` verifies) is
/// not verified twice.
#[test]
fn every_preset_all_simulators() {
    for (k, cfg) in config::PRESETS.iter().enumerate() {
        if let Some(same) = config::PRESETS[..k].iter().find(|p| p.serial_design() == cfg.serial_design()) {
            println!("preset {}: its serial top is {}'s, verified above", cfg.name, same.name);
            continue;
        }
        let mut rng = StdRng::seed_from_u64(seed(21));
        let (txns, plan, sample) = preset_sample(cfg, 25, 200, &mut rng);
        println!("preset {}: {} transactions, exits {:?}, latency per exit {:?}", cfg.name, txns.len(), exits(&txns), raytri_rtl::accel::latency_table(cfg));
        verify_on(cfg, &format!("preset-{}", cfg.name), &plan, &sample, true);
    }
    println!("presets verified: all {}", config::PRESETS.len());
}

/// The ad-hoc configurations ([`ad_hoc`]) on the native model and Icarus
/// (their own Verilator builds would double the test's time).
#[test]
fn ad_hoc_configurations_native_and_icarus() {
    for cfg in ad_hoc() {
        let mut rng = StdRng::seed_from_u64(seed(22));
        let (txns, plan, sample) = preset_sample(&cfg, 10, 100, &mut rng);
        println!("configuration {}: {} transactions, exits {:?}, latency per exit {:?}", cfg.name, txns.len(), exits(&txns), raytri_rtl::accel::latency_table(&cfg));
        verify_on(&cfg, &format!("config-{}", cfg.name), &plan, &sample, false);
    }
}

/// The overlapped load (`Config::overlap_load`, a protocol extension), on
/// its own: `fast`, which has it, and the thesis' schedule with it (whose
/// latencies the cycle model counts itself, the wait for the FPU to drain
/// before the next start included).
/// - An unbroken overlapped stream: every next transaction sent in full
///   while the previous one computes, so each starts in the cycle after the
///   previous `done_o` — a transaction every latency + 1 cycles; the test
///   counts those starts and checks the stream's length against
///   `cycle::transaction_cycles`.
/// - The stressed version: overlaps that straddle `done_o`, transactions
///   sent after it, gaps, ignored inputs after a pending strobe, resets
///   that cancel a computation and the next one's words.
/// - The protocol of SPEC §3 without inputs while busy: a host that knows
///   nothing of the extension sees the unit it expects.
///
/// Native and Verilator in full (Icarus on its sample); `thesis-overlap`
/// on native and Icarus.
#[test]
fn overlapped_load_all_simulators() {
    let thesis = Config { name: "thesis-overlap".into(), summary: "the thesis' schedule with the overlapped load".into(), overlap_load: true, ..config::THESIS };
    for (cfg, verilator) in [(config::FAST, true), (thesis, false)] {
        assert!(cfg.overlap_load);
        let mut rng = StdRng::seed_from_u64(seed(23));
        let txns = rti_cases::random_mix(&mut rng, 120);
        let expect = |w: &Request| expected_on(&cfg, w);
        let stream = Options { overlap: Some(1.0), ..Options::plain() };
        let plan = rti_plan::plan(&txns, &expect, &stream, &mut rng);
        let pairs: Vec<(&rti_plan::Planned, &rti_plan::Planned)> = plan.txns.iter().zip(&plan.txns[1..]).collect();
        let chained = pairs.iter().filter(|(a, b)| b.start == a.done.map(|d| d + 1)).count();
        assert_eq!(chained, txns.len() - 1, "{}: every transaction after the first starts right after done_o", cfg.name);
        let busy: u64 = txns[..txns.len() - 1]
            .iter()
            .map(|w| raytri_rtl::accel::transaction_cycles(&cfg, model::intersect_words(w).exit) as u64)
            .sum();
        let (first, last) = (plan.txns[0].start.unwrap(), plan.txns.last().unwrap().start.unwrap());
        assert_eq!(last - first, busy, "{}: the stream takes latency + 1 cycles a transaction", cfg.name);
        println!(
            "{}: {} transactions back to back, each started in the cycle after the previous done_o ({} cycles from first to last start)",
            cfg.name,
            txns.len(),
            last - first
        );
        let sample = icarus_sample_on(&cfg, &txns, &stream, &mut rng);
        verify_on(&cfg, &format!("overlap-stream-{}", cfg.name), &plan, &sample, verilator);

        let stress = Options::stress().on(&cfg);
        let plan = rti_plan::plan(&txns, &expect, &stress, &mut rng);
        let sample = icarus_sample_on(&cfg, &txns, &stress, &mut rng);
        verify_on(&cfg, &format!("overlap-stress-{}", cfg.name), &plan, &sample, verilator);

        let spec3 = Options { busy_noise: false, ..Options::stress() };
        let plan = rti_plan::plan(&txns, &expect, &spec3, &mut rng);
        let s: Vec<Request> = txns.iter().step_by(ICARUS_EVERY).copied().collect();
        let sample = rti_plan::plan(&s, &expect, &spec3, &mut rng);
        verify_on(&cfg, &format!("overlap-spec3-{}", cfg.name), &plan, &sample, verilator);
    }
}

/// The overlapped load at its edges, directed: the next transaction's
/// start strobe exactly `o` cycles after `done_o`, its words back to back in
/// front of it, for every `o` from −3 (all in before `done_o`) through 0
/// (the strobe in the done cycle), 1 (the strobe in the cycle after: a
/// normal start) and 2‥15 (the load straddling `done_o` by one word more
/// each) to 16 and 17 (the first word after `done_o`). Then a stressed run
/// with resets at every edge the planner knows (mid-load, in a
/// computation, in the done cycle, in the cycle a pending transaction would
/// start). `fast` on native, Verilator and Icarus.
#[test]
fn overlapped_load_edges_all_simulators() {
    let cfg = config::FAST;
    let expect = |w: &Request| expected_on(&cfg, w);
    let mut rng = StdRng::seed_from_u64(seed(24));
    let mut cases = 0;
    for o in -3..=17i64 {
        let txns = rti_cases::random_mix(&mut rng, 8);
        let opt = Options { overlap: Some(1.0), strobe_offset: Some(o), ..Options::plain() };
        let plan = rti_plan::plan(&txns, &expect, &opt, &mut rng);
        for (a, b) in plan.txns.iter().zip(&plan.txns[1..]) {
            let d = a.done.expect("no resets in this plan");
            assert_eq!(b.start, Some(if o <= 0 { d + 1 } else { d + o as u64 }), "offset {o}");
            cases += 1;
        }
        verify_on(&cfg, &format!("overlap-edge{o:+}"), &plan, &plan, true);
    }
    println!("overlapped load: {cases} next starts at strobe offsets -3..=17 from done_o");
    let txns = rti_cases::random_mix(&mut rng, 300);
    let opt = Options { reset_load_prob: 0.1, reset_run_prob: 0.15, ..Options::stress() }.on(&cfg);
    let plan = rti_plan::plan(&txns, &expect, &opt, &mut rng);
    let phases: BTreeMap<String, usize> = plan.txns.iter().filter_map(|p| p.reset).fold(BTreeMap::new(), |mut m, (_, ph)| {
        *m.entry(format!("{ph:?}")).or_insert(0) += 1;
        m
    });
    println!("overlapped load, resets by phase: {phases:?}");
    for ph in ["Load", "Run", "Done"] {
        assert!(phases.get(ph).copied().unwrap_or(0) > 0, "no reset in phase {ph}: {phases:?}");
    }
    let sample = icarus_sample_on(&cfg, &txns, &opt, &mut rng);
    verify_on(&cfg, "overlap-resets", &plan, &sample, true);
}

/// The gate-level netlist (`Backend::Netlist`: the configuration
/// synthesized onto synth/cells.lib by `synth/asic.ys`, under Icarus)
/// through the same drivers, monitor and scoreboard, on a small sample
/// (a gate-level simulation runs a few hundred cycles a second): `fast`
/// through its overlapped load (an unbroken overlapped stream, then the
/// stressed protocol with its resets), the default through SPEC §3 (gaps,
/// noise while busy, resets); every log scored against the golden model
/// and the cycle model and compared line for line with the native model's;
/// and requests back to back (`Dut::run`) against the golden model and the
/// cycle model.
#[test]
fn netlist_overlapped_load_and_spec3() {
    if !present(Backend::Netlist) {
        return;
    }
    let mut rng = StdRng::seed_from_u64(seed(25));
    let stream = Options { overlap: Some(1.0), ..Options::plain() };
    let runs = [
        (config::FAST, vec![("overlap-stream", stream), ("overlap-stress", Options::stress().on(&config::FAST))]),
        (DEFAULT, vec![("spec3-stress", Options::stress())]),
    ];
    for (cfg, protocols) in runs {
        let txns = rti_cases::random_mix(&mut rng, 6);
        let expect = |w: &Request| expected_on(&cfg, w);
        for (name, opt) in protocols {
            let plan = rti_plan::plan(&txns, &expect, &opt, &mut rng);
            let set = format!("netlist-{name}-{}", cfg.name);
            let native = check_on(&cfg, &set, Backend::Native, &plan, None).expect("the native model always runs");
            check_on(&cfg, &set, Backend::Netlist, &plan, Some((Backend::Native, &native)));
        }
        let t = Instant::now();
        let got = Backend::Netlist
            .open_with(&DutOptions { config: cfg.clone(), ..Default::default() })
            .and_then(|mut dut| dut.run(&txns))
            .unwrap_or_else(|e| panic!("netlist {}: {e:#}", cfg.name));
        assert_eq!(got, raytri_sim::dut::golden_for(&cfg, &txns), "netlist {}: requests back to back", cfg.name);
        println!(
            "netlist {}: {} requests back to back agree with the golden and cycle models ({:.1} s)",
            cfg.name,
            txns.len(),
            t.elapsed().as_secs_f64()
        );
    }
}

#[test]
fn directed_categories_all_simulators() {
    let mut rng = StdRng::seed_from_u64(seed(11));
    let mut txns = vec![];
    for c in rti_cases::CATEGORIES {
        txns.extend(rti_cases::category(c, 150, &mut rng));
    }
    let cover = exits(&txns);
    println!("directed: {} transactions, exits {cover:?}", txns.len());
    for e in model::Exit::ALL {
        let n = cover.get(e.name()).copied().unwrap_or(0);
        assert!(n >= 50, "exit {e} reached by only {n} directed cases");
    }
    let plan = rti_plan::plan(&txns, &expected, &Options::plain(), &mut rng);
    verify("directed", &plan, &icarus_sample(&txns, &Options::plain(), &mut rng));
}

#[test]
fn protocol_stress_all_simulators() {
    let mut rng = StdRng::seed_from_u64(seed(12));
    let txns = rti_cases::random_mix(&mut rng, 1200);
    let plan = rti_plan::plan(&txns, &expected, &Options::stress(), &mut rng);
    let resets = |ph: Phase| plan.txns.iter().filter(|p| p.reset.map(|r| r.1) == Some(ph)).count();
    let (load, run, done) = (resets(Phase::Load), resets(Phase::Run), resets(Phase::Done));
    println!("stress: resets mid-load {load}, mid-computation {run}, in the done cycle {done}");
    assert!(load >= 5 && run >= 5 && done >= 1, "too few resets: {load} mid-load, {run} mid-computation, {done} in the done cycle");
    println!("stress: exits {:?}", exits(&txns));
    verify("stress", &plan, &icarus_sample(&txns, &Options::stress(), &mut rng));
}

#[test]
fn every_word_special_all_simulators() {
    // A hit, an early miss and a u-miss, each with every word replaced in turn
    // by NaN (quiet, signaling), ±Inf, ±0 and subnormals.
    let bases = [
        rti_cases::words([0.1, 0.1, -1.0], [0.0, 0.0, 1.0], [-0.1, 0.0, 0.2], [0.4, 0.0, -0.2], [0.15, 0.4, -0.1]),
        rti_cases::words([0.1, 0.1, -1.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        rti_cases::words([5.0, 0.1, -1.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
    ];
    let mut txns = vec![];
    for b in &bases {
        txns.extend(rti_cases::each_word_special(b));
    }
    println!("special words: {} transactions, exits {:?}", txns.len(), exits(&txns));
    let mut rng = StdRng::seed_from_u64(seed(13));
    let plan = rti_plan::plan(&txns, &expected, &Options::stress(), &mut rng);
    verify("special", &plan, &icarus_sample(&txns, &Options::stress(), &mut rng));
}

fn mesh_triangles(file: &str, max: usize, rng: &mut StdRng) -> Vec<([f32; 3], [f32; 3], [f32; 3])> {
    use rand::seq::SliceRandom;
    let path = raytri::render::scene::mesh_dir(None).join(file);
    let mesh = raytri::render::obj::load(&path).unwrap_or_else(|e| panic!("cannot load {}: {e:#}", path.display()));
    let mut tris: Vec<_> = mesh
        .triangles
        .iter()
        .map(|t| {
            let p = |i: u32| {
                let v = mesh.positions[i as usize];
                [v.x, v.y, v.z]
            };
            (p(t[0]), p(t[1]), p(t[2]))
        })
        .collect();
    tris.shuffle(rng);
    tris.truncate(max);
    tris
}

#[test]
fn mesh_rays_all_simulators() {
    let mut rng = StdRng::seed_from_u64(seed(14));
    let mut txns = vec![];
    for (file, n, eye) in [
        ("cube.obj", 12, [2.5, 1.9, 3.1]),
        ("teapot.obj", 40, [0.0, 6.0, 9.0]),
        ("stanford-bunny.obj", 40, [0.1, 0.25, 0.5]),
    ] {
        let tris = mesh_triangles(file, n, &mut rng);
        txns.extend(rti_cases::aimed_at_mesh(&tris, eye));
    }
    println!("meshes: {} transactions, exits {:?}", txns.len(), exits(&txns));
    let plan = rti_plan::plan(&txns, &expected, &Options::plain(), &mut rng);
    verify("meshes", &plan, &icarus_sample(&txns, &Options::plain(), &mut rng));
}

fn geometry() -> impl Strategy<Value = Request> {
    let f = || -100.0f32..100.0f32;
    let v = move || [f(), f(), f()];
    prop_oneof![
        (v(), v(), v(), v(), v()).prop_map(|(o, d, a, b, c)| rti_cases::words(o, d, a, b, c)),
        prop::array::uniform15(any::<u32>()),
        (v(), v(), v(), v(), 0.0f32..1.0, 0.0f32..1.0).prop_map(|(o, a, b, c, u, w)| {
            let w = w * (1.0 - u);
            let p = [0, 1, 2].map(|i| a[i] + u * (b[i] - a[i]) + w * (c[i] - a[i]));
            rti_cases::words(o, [0, 1, 2].map(|i| p[i] - o[i]), a, b, c)
        }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, failure_persistence: Some(Box::new(FileFailurePersistence::Direct("testbench/proptest-regressions/accel.txt"))), ..ProptestConfig::default() })]
    /// Native model against the golden model, one transaction at a time,
    /// with shrinking towards a minimal failing request.
    #[test]
    fn native_matches_golden(w in geometry(), gaps in any::<u64>()) {
        let mut rng = StdRng::seed_from_u64(gaps);
        let opt = Options { reset_load_prob: 0.0, reset_run_prob: 0.0, ..Options::stress() };
        let plan = rti_plan::plan(&[w], &expected, &opt, &mut rng);
        let n = rti_driver::run_native(&DEFAULT, &plan.trace, None).unwrap();
        let fails = rti_plan::score(&plan, &n.log, 5);
        prop_assert!(fails.is_empty() && n.violations.is_empty(),
            "{:?} {:?}\n{}", fails, n.violations.iter().map(|v| &v.what).collect::<Vec<_>>(), describe(&w));
    }
}

/// `text` without its `initial begin … end` blocks (Rust-HDL's DFFs have
/// one each; ASIC flows ignore them).
fn strip_initial_blocks(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(a) = rest.find("initial begin") {
        out.push_str(&rest[..a]);
        let after = &rest[a..];
        // The block's `end`: the first line after it that is `end` alone.
        let mut e = None;
        let mut pos = 0;
        for line in after.split_inclusive('\n') {
            pos += line.len();
            if line.trim() == "end" {
                e = Some(pos);
                break;
            }
        }
        rest = &after[e.expect("initial block without end")..];
    }
    out.push_str(rest);
    out
}

/// SPEC §3: all control state is reset by `rst`, not by `initial` blocks.
/// The emitted Verilog with every `initial` block removed starts with every
/// register at x under Icarus (four-valued); after the plan's first `rst`
/// cycle it must behave exactly as the native model, under protocol stress.
#[test]
fn no_initial_blocks_needed_icarus() {
    if !present(Backend::Icarus) {
        return;
    }
    let design = raytri_rtl::emit::accelerator_verilog();
    let stripped = strip_initial_blocks(&design);
    let removed = design.matches("initial begin").count();
    assert!(removed > 10 && !stripped.contains("initial"), "removed {removed} initial blocks");
    let mut rng = StdRng::seed_from_u64(seed(15));
    let txns = rti_cases::random_mix(&mut rng, 300);
    let plan = rti_plan::plan(&txns, &expected, &Options::stress(), &mut rng);
    let bench = raytri_sim::verilog::build(
        Simulator::Icarus,
        &rti_driver::accelerator_bench_with("rti_tb", rti_driver::RTI_TB, &stripped, false),
    )
    .unwrap_or_else(|e| panic!("icarus build without initial blocks: {e:#}"));
    // Cycle 0 comes before the first reset edge: there the outputs are x.
    // The log's cycle-0 line is replaced by zeros and every later line must
    // hold only 0/1 (Log::parse rejects x and z); from cycle 1 on, the
    // outputs must be those of the native model, cycle for cycle.
    let dir = rti_driver::run_dir("no-initial-icarus");
    std::fs::create_dir_all(&dir).unwrap();
    let stim = dir.join("stimulus.txt");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&stim).unwrap());
    plan.trace.write(&mut f).unwrap();
    drop(f);
    let out = dir.join("log.txt");
    bench
        .run(&[format!("vectors={}", stim.display()), format!("out={}", out.display())], &dir)
        .unwrap_or_else(|e| panic!("run without initial blocks: {e:#}"));
    let text = std::fs::read_to_string(&out).unwrap();
    let (first, rest) = text.split_once('\n').unwrap();
    assert!(first.starts_with("o 0 "), "{first}");
    let log = Log::parse(&format!("o 0 0 0 00000000\n{rest}")).unwrap_or_else(|e| panic!("{e:#}"));
    let fails = rti_plan::score(&plan, &log, 20);
    let native = rti_driver::run_native(&DEFAULT, &plan.trace, None).unwrap().log;
    let same = native.expand()[1..] == log.expand()[1..];
    println!(
        "accel without {removed} initial blocks [icarus]: {} transactions, cycle 0 outputs {first:?}, {} failures, \
         outputs from cycle 1 {} the native ones",
        plan.txns.len(),
        fails.len(),
        if same { "equal" } else { "DIFFER from" }
    );
    assert!(fails.is_empty(), "{:?}", &fails[..fails.len().min(5)]);
    assert!(same, "outputs without initial blocks differ from the native ones");
}


/// The in-process Verilator binding on a top of its own (not the
/// accelerator): ports by name with their widths, inputs masked to their
/// width, one `cycle` per rising edge, 1-bit and 64-bit ports, a clear error
/// for an unknown port; and its answers against a Rust model of the counter.
#[test]
fn verilated_binding_drives_any_top() {
    use raytri_sim::verilated::{self, Dir};
    if !present(Backend::Verilator) {
        return;
    }
    let top = "module counter_top(input wire clk, input wire rst, input wire en, input wire [2:0] step,\n\
               input wire [63:0] load, input wire ld, output reg [63:0] count, output wire odd);\n\
               initial count = 64'd5;\n\
               assign odd = count[0];\n\
               always @(posedge clk) begin\n\
                 if (rst) count <= 64'd0; else if (ld) count <= load; else if (en) count <= count + {61'd0, step};\n\
               end\nendmodule\n";
    let bench = raytri_sim::verilog::Bench {
        name: "counter_top".into(),
        top: "counter_top".into(),
        sources: vec![("counter_top.v".into(), top.into())],
        ..Default::default()
    };
    let lib = verilated::build(&bench).unwrap_or_else(|e| panic!("{e:#}"));
    let names: Vec<(String, u32, Dir)> = lib.ports().iter().map(|p| (p.name.clone(), p.width, p.dir)).collect();
    println!("verilated counter_top ports: {names:?}");
    for (n, w, d) in [("clk", 1, Dir::In), ("step", 3, Dir::In), ("load", 64, Dir::In), ("count", 64, Dir::Out), ("odd", 1, Dir::Out)] {
        assert!(names.contains(&(n.to_string(), w, d)), "port {n}: {names:?}");
    }
    let mut m = lib.model();
    let err = m.port("nope").unwrap_err().to_string();
    assert!(err.contains("no port `nope`") && err.contains("count"), "{err}");
    let [clk, rst, en, step, load, ld, count, odd] =
        ["clk", "rst", "en", "step", "load", "ld", "count", "odd"].map(|n| m.port(n).unwrap());
    assert_eq!(m.get(count), 5, "initial blocks have run");
    let mut rng = StdRng::seed_from_u64(seed(16));
    let mut want: u64 = 5;
    for i in 0..5000 {
        let (r, e, s, l, v): (bool, bool, u64, bool, u64) =
            (rng.gen_bool(0.02), rng.gen(), rng.gen::<u64>(), rng.gen_bool(0.05), rng.gen());
        m.set(rst, r as u64);
        m.set(en, e as u64);
        m.set(step, s); // masked to 3 bits
        m.set(ld, l as u64);
        m.set(load, v);
        m.cycle(clk);
        want = if r { 0 } else if l { v } else if e { want.wrapping_add(s & 7) } else { want };
        assert_eq!(m.get(count), want, "cycle {i}");
        assert_eq!(m.get(odd), want & 1, "cycle {i}");
    }
    assert!(m.trace_to(std::path::Path::new("/dev/null")).is_err(), "an untraced build refuses a VCD");
}

/// The failure VCDs: the Verilated model, built with trace support, writes a
/// VCD of one transaction with the ports and both edges of every cycle.
#[test]
fn verilator_writes_a_failure_vcd() {
    if !present(Backend::Verilator) {
        return;
    }
    let w = rti_cases::words([0.1, 0.1, -1.0], [0.0, 0.0, 1.0], [-0.1, 0.0, 0.2], [0.4, 0.0, -0.2], [0.15, 0.4, -0.1]);
    let path = failure_vcd(&DEFAULT, "selftest", Backend::Verilator, &w);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    for port in ["clk", "rst", "data_av_i", "data_i", "done_o", "collision_o", "data_o"] {
        assert!(text.contains(&format!(" {port} ")), "{path} has no signal {port}");
    }
    let mut rng = StdRng::seed_from_u64(0);
    let cycles = rti_plan::plan(&[w], &expected, &Options::plain(), &mut rng).trace.cycles();
    let stamps = text.lines().filter(|l| l.starts_with('#')).count() as u64;
    assert_eq!(stamps, 2 * cycles + 1, "{path}: time stamps (both edges of {cycles} cycles and time 0)");
    println!("verilator failure VCD: {path}, {cycles} cycles");
}
