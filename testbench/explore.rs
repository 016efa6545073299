//! `raytri explore`'s own checks, on samples of 5 requests (a gate-level
//! simulation runs some 60 cycles a second: a few minutes in all): the
//! default accelerator's gate-level netlist (Yosys, `synth/asic.ys` only),
//! on the netlist back end of the DUT interface (`raytri_sim::netlist`)
//! under Icarus, agrees with the golden model on a small sample, and the
//! netlist simulation catches a wrong answer — a planted error in the
//! expected values, and a stuck flip-flop in the netlist; the toggle counts
//! are sane; each configuration's netlist streams its own protocol (SPEC §3,
//! the overlapped load of `fast`) with toggles counted over the cycles its
//! time counts; the table's JSON, Markdown and picture are written from one
//! table and agree with it; a row whose netlist disagrees (a stuck
//! flip-flop's answers planted into it) or whose Verilog is stale claims
//! nothing, and the command that reads it fails; shards merge into the
//! whole table; `--targets ice40-hx8k,ecp5-25f,ice40-hx1k` gives each
//! target its columns and says, with nextpnr's count, which one the design
//! does not fit (one configuration, one seed: about 4 minutes). The long
//! explore runs are `raytri explore`, not tests.
//!
//! (About 700 lines: one test per claim of `raytri explore`, sharing the run helpers at the top; splitting would scatter one command's evidence.)
mod common;

use raytri_spec::config;
use raytri::figures::explore::{self, netlist, picture, Figures, Outcome, Row, Table};
use raytri_sim::dut::{self, Backend, Dut};
use raytri_sim::netlist::{toggles, Features, Netlist, Stuck};
use raytri_sim::rti_driver::{CycleIn, Trace};
use raytri_sim::rti_stream;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The default accelerator's netlist on the netlist back end (synthesized
/// by the flow's own `asic.ys`, cached under target/). `None`: a tool is
/// missing (skipped, or failed under CI=true).
fn default_netlist(test: &str, features: Features) -> Option<Netlist> {
    if !common::tool_present(test, Backend::Netlist.available()) {
        return None;
    }
    let opt = dut::Options { config: config::DEFAULT, ..Default::default() };
    Some(Netlist::open(&opt, features).unwrap_or_else(|e| panic!("{e:#}")))
}

fn workdir(name: &str) -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join("explore-runs").join(name)
}

#[test]
fn the_netlist_agrees_and_a_wrong_answer_or_a_stuck_net_is_caught() {
    let test = "the_netlist_agrees_and_a_wrong_answer_or_a_stuck_net_is_caught";
    let Some(mut good) = default_netlist(test, Features { toggles: true, ..Default::default() }) else { return };
    // One request of every exit (golden model decides the exit).
    let reqs = explore::sample(1, 10).unwrap();
    assert_eq!(reqs.len(), 5);
    let lat = explore::latency_table(&config::DEFAULT).unwrap();
    let exp = raytri_golden::cycle::expected_responses(&reqs, &lat);
    let responses = good.run(&reqs).unwrap_or_else(|e| panic!("{e:#}"));
    let t = good.toggles().expect("toggles counted").clone();
    let m = netlist::mismatches(&exp, &responses, &reqs);
    assert!(m.is_empty(), "the default netlist disagrees with the golden/cycle model:\n{}", m.join("\n"));
    println!(
        "netlist: {} requests agree bit for bit; {} nets, {} cycles, toggles per transaction {:?}",
        reqs.len(),
        t.nets,
        t.cycles(),
        t.per_transaction
    );
    // Toggles: every transaction switches nets (its 15 words at least), the
    // whole transaction cycles are accounted for, and a hit (the longest
    // exit) switches more than the earliest exit.
    assert_eq!(t.per_transaction.len(), reqs.len());
    assert!(t.nets > 5_000, "only {} nets counted", t.nets);
    assert!(t.per_transaction.iter().all(|&x| x > 15), "{:?}", t.per_transaction);
    let load = raytri_spec::latency::LOAD_CYCLES as u64;
    let span: u64 = 1 + exp.iter().map(|r| load + r.latency as u64).sum::<u64>();
    assert!(t.cycles() >= span, "the VCD covers {} cycles, the run takes {span}", t.cycles());
    let (parallel, hit) = (t.per_transaction[0], t.per_transaction[4]);
    assert!(hit > parallel, "hit {hit} toggles, parallel {parallel}");

    // A planted error in each field of the expected answers is caught, and only there.
    for (k, field) in [(4usize, "data"), (1, "collision"), (2, "latency")] {
        let mut wrong = exp.clone();
        match field {
            "data" => wrong[k].data ^= 1,
            "collision" => wrong[k].collision = !wrong[k].collision,
            _ => wrong[k].latency += 1,
        }
        let m = netlist::mismatches(&wrong, &responses, &reqs);
        assert_eq!(m.len(), 1, "a planted {field} error: {m:?}");
        assert!(m[0].starts_with(&format!("request {} ", k + 1)), "{}", m[0]);
    }

    // A stuck-at-1 flip-flop in the netlist: bit 23 of the FPU's result register.
    let nl = std::fs::read_to_string(good.path()).unwrap();
    let inst = dff_driving(&nl, "\\fpu.result.q [23]").expect("the netlist has the FPU's result register");
    let stuck = Stuck { path: format!("{inst}.Q"), value: true };
    let planted = Features { stuck: Some(stuck.clone()), netlist: Some(good.path().to_path_buf()), ..Default::default() };
    let bad = Netlist::open(&dut::Options { config: config::DEFAULT, ..Default::default() }, planted)
        .and_then(|mut d| d.run(&reqs))
        .unwrap_or_else(|e| panic!("{e:#}"));
    let m = netlist::mismatches(&exp, &bad, &reqs);
    assert!(!m.is_empty(), "a stuck FPU result bit went unnoticed");
    println!("stuck {}: {} of {} requests caught: {}", stuck.path, m.len(), reqs.len(), m[0]);
}

/// The DFF instance whose Q is `net` in a Yosys netlist.
fn dff_driving(netlist: &str, net: &str) -> Option<String> {
    let q = format!(".Q({net})");
    let mut inst = None;
    for l in netlist.lines() {
        let t = l.trim();
        if let Some(rest) = t.strip_prefix("DFF ") {
            inst = rest.split_whitespace().next().map(String::from);
        } else if t == q {
            return inst;
        }
    }
    None
}

/// The netlist of `cfg` on the netlist back end, toggles counted (synthesized
/// by `asic.ys`, cached); `None`: a tool is missing.
fn netlist_of(test: &str, cfg: &config::Config) -> Option<Netlist> {
    if !common::tool_present(test, Backend::Netlist.available()) {
        return None;
    }
    let opt = dut::Options { config: cfg.clone(), ..Default::default() };
    Some(Netlist::open(&opt, Features { toggles: true, ..Default::default() }).unwrap_or_else(|e| panic!("{e:#}")))
}

/// SPEC §3's stream (`rti_stream`, what explore runs for a configuration
/// without the overlapped load) on the default netlist through the trace
/// testbench: the log follows the models, and its toggles over
/// `Stream::windows` are, transaction for transaction, the request
/// testbench's over its 16 + latency cycles (the same inputs: the strobes'
/// `data_i` set to the request testbench's 0), so the two testbenches'
/// cycles are counted alike.
#[test]
fn the_spec_stream_counts_what_the_request_testbench_counts() {
    let test = "the_spec_stream_counts_what_the_request_testbench_counts";
    let cfg = config::DEFAULT;
    let Some(mut nl) = netlist_of(test, &cfg) else { return };
    let reqs = explore::sample(1, 10).unwrap();
    let exp = raytri_golden::cycle::expected_responses(&reqs, &explore::latency_table(&cfg).unwrap());
    nl.run(&reqs).unwrap_or_else(|e| panic!("{e:#}"));
    let by_run = nl.toggles().expect("toggles counted").per_transaction.clone();
    let stream = rti_stream::run(&mut nl, &cfg, &reqs).unwrap_or_else(|e| panic!("{e:#}"));
    assert!(stream.failures.is_empty(), "{:?}", stream.failures);
    assert_eq!(stream.responses, exp);
    let windows = stream.windows(&cfg).unwrap();
    let load = raytri_spec::latency::LOAD_CYCLES as u64;
    for (w, e) in windows.iter().zip(&exp) {
        assert_eq!(w.1 - w.0 + 1, load + e.latency as u64, "{windows:?}");
    }
    assert_eq!(windows[0].0, 1, "the first request's first word follows the reset cycle");
    let starts: Vec<u64> = stream.plan.txns.iter().filter_map(|t| t.start).collect();
    let mut zeroed = Trace::default();
    for (c, x) in stream.plan.trace.iter().enumerate() {
        zeroed.push(if starts.contains(&(c as u64)) { CycleIn { data: 0, ..x } } else { x });
    }
    nl.play(&zeroed).unwrap_or_else(|e| panic!("{e:#}"));
    let by_trace = toggles::over(&nl.toggles().expect("toggles counted").per_cycle, &windows).unwrap();
    println!("default: toggles per transaction {by_run:?} (request testbench), {by_trace:?} (trace testbench)");
    assert_eq!(by_trace, by_run);
}

/// `fast` (the overlapped load) in explore's netlist stage
/// (`netlist::run`): every request's words and strobe go in while the
/// previous one computes, each starts in the cycle after the previous
/// `done_o`, the answers and every cycle's outputs follow the golden and
/// cycle models, and each transaction's toggles are counted over its
/// latency + 1 cycles, the cycles its time counts, which tile the stream
/// (a gap between them is an error). A stuck flip-flop in the netlist shows
/// in the overlapped stream too.
#[test]
fn the_overlapped_netlist_streams_its_protocol_and_counts_its_time() {
    let test = "the_overlapped_netlist_streams_its_protocol_and_counts_its_time";
    let cfg = config::FAST;
    assert!(cfg.overlap_load);
    let Some(mut nl) = netlist_of(test, &cfg) else { return };
    let reqs = explore::sample(1, 10).unwrap();
    let exp = raytri_golden::cycle::expected_responses(&reqs, &explore::latency_table(&cfg).unwrap());
    let run = netlist::run(&cfg, nl.path(), &reqs, None).unwrap_or_else(|e| panic!("{e:#}"));
    let m = netlist::mismatches(&exp, &run.responses, &reqs);
    assert!(m.is_empty() && run.protocol.is_empty(), "{m:?} {:?}", run.protocol);
    println!("fast: windows {:?}, toggles {:?}, {} cycles", run.windows, run.toggles, run.cycles);
    assert_eq!(run.toggles.len(), reqs.len());
    assert!(run.toggles.iter().all(|&t| t > 15), "{:?}", run.toggles);
    for (k, (w, e)) in run.windows.iter().zip(&exp).enumerate() {
        assert_eq!(w.1 - w.0 + 1, e.latency as u64 + 1, "request {}: {:?}", k + 1, run.windows);
        assert_eq!(w.1 - w.0 + 1, raytri_spec::latency::stream_cycles(&cfg, e.latency as f64) as u64);
    }
    // The stream: the reset cycle, the first request's 15 words, then latency
    // + 1 cycles a request (its start to its done_o, strobe included), 4 idle.
    let load = raytri_spec::latency::LOAD_CYCLES as u64;
    assert_eq!(run.windows[0].0, load, "the first request starts at its strobe");
    let span: u64 = exp.iter().map(|r| r.latency as u64 + 1).sum();
    assert_eq!(run.cycles, 1 + (load - 1) + span + 4);

    // The plan really overlaps: request k + 1's words and strobe all come in
    // request k's computation, so it starts in the cycle after its done_o.
    let mut stream = rti_stream::run(&mut nl, &cfg, &reqs).unwrap_or_else(|e| panic!("{e:#}"));
    assert!(stream.failures.is_empty(), "{:?}", stream.failures);
    for p in stream.plan.txns.windows(2) {
        let (done, next) = (p[0].done.unwrap(), p[1].start.unwrap());
        assert_eq!(next, done + 1);
        let inputs: Vec<CycleIn> = stream.plan.trace.iter().collect();
        let words = inputs[p[0].start.unwrap() as usize + 1..=done as usize].iter().filter(|c| c.av).count();
        assert_eq!(words, 16, "the next request's 15 words and strobe while computing");
    }
    // A stream whose transactions leave a cycle between them is refused.
    let t = &mut stream.plan.txns[2];
    t.start = t.start.map(|s| s + 1);
    t.done = t.done.map(|d| d + 1);
    let e = stream.windows(&cfg).unwrap_err().to_string();
    assert!(e.contains("request 3 is charged from cycle"), "{e}");

    // A stuck-at-1 flip-flop of the FPU's result register, in the overlapped stream.
    let text = std::fs::read_to_string(nl.path()).unwrap();
    let inst = dff_driving(&text, "\\fpu.result.q [23]").expect("the netlist has the FPU's result register");
    let planted = Features { stuck: Some(Stuck { path: format!("{inst}.Q"), value: true }), netlist: Some(nl.path().to_path_buf()), ..Default::default() };
    let mut bad = Netlist::open(&dut::Options { config: cfg.clone(), ..Default::default() }, planted).unwrap_or_else(|e| panic!("{e:#}"));
    let s = rti_stream::run(&mut bad, &cfg, &reqs).unwrap_or_else(|e| panic!("{e:#}"));
    let m = netlist::mismatches(&exp, &s.responses, &reqs);
    assert!(!s.failures.is_empty() && !m.is_empty(), "a stuck FPU result bit went unnoticed in the overlapped stream");
    println!("fast, stuck {inst}.Q: {} scoreboard failures, {} of {} answers wrong", s.failures.len(), m.len(), reqs.len());
}

/// A table of three rows (two measured, one failed) for the writers: the
/// figures are made up here, what is checked is that the JSON, the Markdown
/// and the picture all say what the table says.
fn small_table() -> Table {
    let mut rows = Vec::new();
    for (name, nand2, fmax, hit, toggles) in [("default", 20_000.0, 30.0, 65u32, 9_000.0), ("fast", 26_000.0, 45.0, 50, 11_000.0)] {
        let lat = raytri_spec::latency::LatencyTable { parallel: 29, u: 47, v: 63, t: 65, hit };
        let r = |l: f64| {
            let cycles = 16.0 + l;
            explore::Rate { what: "x".into(), latency: l, cycles, time_us: cycles / fmax, per_s: fmax * 1e6 / cycles }
        };
        let design = config::preset(name).unwrap();
        let f = Figures {
            verilog_fnv1a64: explore::verilog_hash_today(&design).unwrap(),
            synth_report: "r.md".into(),
            nand2,
            cmos_nand2: nand2 * 1.02,
            flops: 1000,
            ice40_lcs: 5000,
            ice40_lcs_available: 7680,
            fmax_by_seed: vec![explore::SeedFmax { seed: 1, mhz: fmax }],
            fmax_mhz: fmax,
            critical_path: explore::CriticalPath { seed: 1, from: "a".into(), to: "b".into(), ns: 1000.0 / fmax },
            latency: lat.into(),
            best: r(29.0),
            worst: r(hit as f64),
            scene_mean: r(50.0),
            area_time_worst: nand2 * (16.0 + hit as f64) / fmax,
            area_time_mean: nand2 * 66.0 / fmax,
            netlist: explore::NetlistCheck {
                netlist: "n.v".into(),
                simulator: "icarus".into(),
                requests: 25,
                agrees: true,
                mismatch_count: 0,
                wrong_answers: 0,
                wrong_latencies: 0,
                mismatches: vec![],
                nets: 11_000,
                cycles: 2_000,
                seconds: 1.0,
                toggles_by_exit: [("hit".to_string(), toggles)].into_iter().collect(),
                toggles_scene: toggles,
            },
            energy_rel: None,
            fom_rel: None,
            stale: None,
            targets: vec![],
            stream: None,
        };
        rows.push(Row {
            config: name.into(),
            origin: "preset".into(),
            summary: "s".into(),
            parameters: "p".into(),
            design,
            outcome: Outcome::Measured(Box::new(f)),
        });
    }
    rows.push(Row {
        config: "small".into(),
        origin: "preset".into(),
        summary: "s".into(),
        parameters: "p".into(),
        design: config::SMALL,
        outcome: Outcome::Failed { stage: "verilog".into(), reason: "not built yet: test".into() },
    });
    let reference = explore::relate(&mut rows, "default");
    Table {
        invocation: "test".into(),
        started: "now".into(),
        seconds: 1.0,
        machine: "m".into(),
        tools: vec![],
        commit: None,
        shard: raytri::campaign::Shard::WHOLE,
        seeds: vec![1],
        freq_mhz: 25.0,
        load_cycles: 16,
        scene: explore::Scene { label: "scene".into(), command: "c".into(), rays: 1, tests_by_exit: Default::default() },
        sample: explore::Sample { requests: 25, by_exit: Default::default(), seed: 10, categories: vec![] },
        reference,
        targets: explore::default_targets(),
        rows,
        method: "method text".into(),
    }
}

/// A planted wrong answer in one row's netlist result: the netlist check of
/// `fast` is replaced by a real run of the default netlist with a stuck-at-1
/// flip-flop (bit 23 of the FPU's result register), compared by explore's
/// own functions. Before, `fast` meets the Fmax target; after, it gets no
/// FoM, the targets table says "not met: netlist disagrees", its row says
/// it is not claimed, and it is a problem (what makes `raytri explore` and
/// `raytri report --explore-json` exit 1, the latter shown by running it).
#[test]
fn a_planted_wrong_answer_claims_nothing_and_fails_the_command() {
    let test = "a_planted_wrong_answer_claims_nothing_and_fails_the_command";
    let Some(good) = default_netlist(test, Features::default()) else { return };
    let reqs = explore::sample(1, 10).unwrap();
    let exp = raytri_golden::cycle::expected_responses(&reqs, &explore::latency_table(&config::DEFAULT).unwrap());
    let nl = std::fs::read_to_string(good.path()).unwrap();
    let inst = dff_driving(&nl, "\\fpu.result.q [23]").expect("the netlist has the FPU's result register");
    let planted = Features { stuck: Some(Stuck { path: format!("{inst}.Q"), value: true }), netlist: Some(good.path().to_path_buf()), ..Default::default() };
    let bad = Netlist::open(&dut::Options { config: config::DEFAULT, ..Default::default() }, planted)
        .and_then(|mut d| d.run(&reqs))
        .unwrap_or_else(|e| panic!("{e:#}"));
    let mism = netlist::mismatches(&exp, &bad, &reqs);
    let (wrong_answers, wrong_latencies) = netlist::wrong_answers_and_latencies(&exp, &bad);
    assert!(!mism.is_empty() && wrong_answers > 0, "the stuck bit changed no answer");

    let mut t = small_table();
    fn fast(t: &mut Table) -> &mut Figures {
        match &mut t.rows.iter_mut().find(|r| r.config == "fast").unwrap().outcome {
            Outcome::Measured(f) => f,
            Outcome::Failed { .. } => unreachable!(),
        }
    }
    fast(&mut t).fmax_mhz = 56.0;
    let before = t.targets();
    assert!(before.contains("| `fast` | 56.00 MHz | met |"), "{before}");
    assert!(t.claimed().any(|(r, _)| r.config == "fast"));

    let f = fast(&mut t);
    f.netlist.agrees = mism.is_empty();
    f.netlist.mismatch_count = mism.len();
    f.netlist.wrong_answers = wrong_answers;
    f.netlist.wrong_latencies = wrong_latencies;
    f.netlist.mismatches = mism.clone();
    explore::relate(&mut t.rows, "default");
    let f = fast(&mut t).clone();
    assert_eq!((f.fom_rel, f.energy_rel), (None, None), "a disagreeing row got a FoM");
    let targets = t.targets();
    let line = targets.lines().find(|l| l.contains("Fmax ≥ 50 MHz")).unwrap();
    assert!(line.contains("| `fast` | 56.00 MHz | **not met: netlist disagrees"), "{line}");
    assert!(!line.contains("| met |"), "{line}");
    assert!(!t.claimed().any(|(r, _)| r.config == "fast") && !t.points().iter().any(|p| p.label == "fast"));
    let md = t.to_markdown();
    assert!(md.contains("| **fast** (**not claimed**: netlist disagrees"), "{md}");
    let p = explore::problems(&t);
    assert!(p.iter().any(|l| l.starts_with("fast: not claimed: netlist disagrees")), "{p:?}");

    // The command: `raytri report` on the planted table writes the page
    // (targets saying why) and exits 1.
    let dir = workdir("planted");
    std::fs::create_dir_all(&dir).unwrap();
    let [json, _, _] = t.write(&dir).unwrap();
    let out = dir.join("report");
    let o = Command::new(env!("CARGO_BIN_EXE_raytri"))
        .args(["report", "--fmax-mhz", "30", "--bench-vectors", "4", "--bench-runs", "1", "--bench-engines", "golden"])
        .args(["--scenes", "cube", "--scenes-size", "8x6", "--no-scene-check", "--no-pictures", "--explore-json"])
        .arg(&json)
        .arg("--out")
        .arg(&out)
        .output()
        .expect("raytri runs");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "the report on a disagreeing explore row succeeded: {err}");
    assert!(err.contains("Design space"), "{err}");
    let page = std::fs::read_to_string(out.join("results.md")).expect("the page is written anyway");
    assert!(page.contains("**not met: netlist disagrees"), "{page}");
}

/// A row whose Verilog is not what the generator emits today claims
/// nothing after `Table::recheck`: the reference `default` made stale
/// leaves every row without a FoM, and it is a problem; an untouched table
/// rechecks clean.
#[test]
fn a_stale_row_claims_nothing() {
    let mut t = small_table();
    t.recheck().unwrap();
    assert!(explore::problems(&t).iter().all(|p| p.starts_with("small: failed")), "{:?}", explore::problems(&t));
    assert_eq!(t.claimed().count(), 2);
    if let Outcome::Measured(f) = &mut t.rows[0].outcome {
        f.verilog_fnv1a64 = "0".repeat(16);
    }
    t.recheck().unwrap();
    assert_eq!(t.reference, None);
    assert!(t.measured().all(|(_, f)| f.fom_rel.is_none()));
    let p = explore::problems(&t);
    assert!(p.iter().any(|l| l.starts_with("default: not claimed: Verilog is not today's")), "{p:?}");
    assert!(t.to_markdown().contains("| **default** (**not claimed**: Verilog is not today's"));
}

#[test]
fn table_json_markdown_and_picture_agree() {
    let t = small_table();
    // FoM and energy relative to default: default is 1, the other follows from the figures.
    let fig = |n: &str| t.measured().find(|(r, _)| r.config == n).unwrap().1.clone();
    let (d, f) = (fig("default"), fig("fast"));
    assert_eq!((d.energy_rel, d.fom_rel), (Some(1.0), Some(1.0)));
    let aet = |x: &Figures| x.nand2 * x.netlist.toggles_scene * x.scene_mean.time_us;
    assert!((f.fom_rel.unwrap() - aet(&d) / aet(&f)).abs() < 1e-12);
    assert!((f.energy_rel.unwrap() - 11_000.0 / 9_000.0).abs() < 1e-12);

    let dir = workdir("writers");
    std::fs::create_dir_all(&dir).unwrap();
    let [json, md, svg] = t.write(&dir).unwrap();
    // The JSON reads back into the same table; a table of the HX8K alone
    // has no field of `--targets` (its files are as before the option).
    assert_eq!(Table::read(&json).unwrap(), t);
    let text = std::fs::read_to_string(&json).unwrap();
    assert!(!text.contains("\"targets\""), "a one-target table wrote per-target fields");
    // The Markdown has every row, the failed one with its reason, and each measured figure.
    let md = std::fs::read_to_string(md).unwrap();
    for (r, f) in t.measured() {
        let line = md.lines().find(|l| l.starts_with(&format!("| **{}** | p | ", r.config))).expect("a row per configuration");
        for cell in [
            raytri::figures::thousands(f.nand2),
            format!("{:.2} MHz", f.fmax_mhz),
            format!("{}/s", raytri::figures::si(f.worst.per_s)),
        ] {
            assert!(line.contains(&cell), "{line} lacks {cell}");
        }
        assert!(md.contains(&format!("**{:.3}**", f.fom_rel.unwrap())), "FoM of {}", r.config);
    }
    assert!(md.contains("| **small** | p | failed (verilog) |"), "{md}");
    assert!(md.contains("- `small` (verilog): not built yet: test"), "{md}");
    assert!(md.contains("Controle_FPU") && md.contains("MaxDesempenho"), "the thesis' Xtensa table");
    assert!(md.contains("method text"));
    // The picture: one labelled point per measured row, the front as pareto() says.
    let svg = std::fs::read_to_string(svg).unwrap();
    let pts = t.points();
    assert_eq!(svg.matches("<circle class=\"point").count(), pts.len());
    assert_eq!(svg.matches("class=\"point pareto\"").count(), picture::pareto(&pts).len());
    for p in &pts {
        assert!(svg.contains(&format!(">{} (", p.label)), "no label {}", p.label);
    }
    // A failed row is a problem the command reports.
    assert_eq!(explore::problems(&t).len(), 1);
}

/// `raytri explore --shard I/N` explores the configurations I, I+N, … of
/// the list; `explore::merge` of the shards' tables is the whole table
/// (FoMs made again relative to `default`), apart from the times; a missing
/// or doubled shard is refused.
#[test]
fn explore_shards_merge_into_the_whole_table() {
    use raytri::campaign::Shard;
    let whole = small_table();
    let n = 2u64;
    let mut shards = Vec::new();
    for i in (0..n).rev() {
        let mut t = whole.clone();
        t.shard = Shard { index: i, count: n };
        let keep = t.shard.chunks(whole.rows.len() as u64);
        t.rows = whole.rows.iter().enumerate().filter(|(k, _)| keep.contains(&(*k as u64))).map(|(_, r)| r.clone()).collect();
        t.reference = explore::relate(&mut t.rows, "default");
        t.seconds = 1.0 + i as f64;
        t.started = format!("shard {i}");
        shards.push((format!("shard{i}.json"), t));
    }
    // The shard without `default` has no FoMs of its own; the merge gives them back.
    assert!(shards.iter().any(|(_, t)| t.reference.is_none()));
    let merged = explore::merge(&shards, "raytri merge shard1.json shard0.json --json m.json").unwrap();
    assert_eq!(merged.timeless(), whole.timeless(), "merge(shards) is not the whole table");
    assert_eq!(merged.seconds, 3.0);
    assert!(format!("{:#}", explore::merge(&shards[..1], "x").unwrap_err()).contains("missing"));
    let twice = vec![shards[0].clone(), shards[0].clone()];
    assert!(format!("{:#}", explore::merge(&twice, "x").unwrap_err()).contains("given twice"));
}

#[test]
fn configs_are_presets_named_once() {
    assert_eq!(explore::configs(&[]).unwrap().len(), config::PRESETS.len());
    assert_eq!(explore::configs(&["fast".into(), "default".into()]).unwrap(), vec![config::FAST, config::DEFAULT]);
    assert!(explore::configs(&["huge".into()]).is_err());
    assert!(explore::configs(&["fast".into(), "fast".into()]).is_err());
    assert!(explore::emit_verilog(&config::DEFAULT).unwrap().contains("module ray_triangle_intersection"));
}

#[test]
fn the_command_refuses_bad_options_before_running_anything() {
    let out = workdir("cli-refused");
    for (args, says) in [
        (vec!["--seeds", "0"], "--seeds must be at least 1"),
        (vec!["--configs", "default,huge"], "the presets are: default, small, fast, thesis, lanes"),
        (vec!["--per-exit", "0"], "--per-exit must be at least 1"),
        (vec!["--targets", "ice40-hx8k,ecp5-85f,ice40-hx8k"], "--targets names ice40-hx8k twice"),
        (vec!["--targets", "ecp5-45f"], "unknown target `ecp5-45f`"),
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_raytri"))
            .arg("explore")
            .args(&args)
            .arg("--out")
            .arg(&out)
            .output()
            .expect("raytri runs");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?} accepted");
        assert!(err.contains(says), "{args:?}: {err}");
    }
    assert!(!out.join("explore.json").exists(), "a refused run wrote a table");
}

/// `raytri explore --targets ice40-hx8k,ecp5-25f,ice40-hx1k` on `default`,
/// with the fewest seeds and samples the command takes (one nextpnr seed,
/// one request per exit, the scene at 40×30): both families' columns have
/// figures (logic cells, DSP blocks on ECP5, Fmax, throughput at that Fmax,
/// FoM), the row's main figures are the first target's, and the iCE40
/// HX1K (1,280 LCs) is a cell that says the design does not fit, with
/// nextpnr's own count: the LCs the HX8K run packed the same netlist into.
/// Not a failure: the command exits 0. With `--stream`, the stream top's
/// row too: its II computed and measured alike, its netlist replaying the
/// native run cycle for cycle, its rate Fmax / II on the HX8K. (About 4
/// minutes on two loaded cores.)
#[test]
fn explore_gives_every_target_its_columns_and_says_what_does_not_fit() {
    use explore::Fit;
    use raytri_flow::synth::{self, Target};
    let test = "explore_gives_every_target_its_columns_and_says_what_does_not_fit";
    let targets = [Target::Ice40Hx8k, Target::Ecp5_25f, Target::Ice40Hx1k];
    for t in targets {
        for tool in ["yosys", t.yosys(), t.nextpnr()] {
            if !common::tool_present(test, synth::require_tool(tool).map(|_| ())) {
                return;
            }
        }
    }
    if !common::tool_present(test, Backend::Netlist.available()) {
        return;
    }
    let names: Vec<String> = targets.iter().map(|t| t.name().to_string()).collect();
    let out = workdir("targets");
    let _ = std::fs::remove_dir_all(&out);
    // A second configuration of the default's design: its row repeats the
    // default's measurement instead of running the flow again.
    std::fs::create_dir_all(&out).unwrap();
    let twin_file = out.join("twin.toml");
    let twin = config::Config { name: "twin".into(), summary: "the default's design under another name".into(), ..config::DEFAULT };
    std::fs::write(&twin_file, twin.to_toml()).unwrap();
    let configs = format!("default,{}", twin_file.display());
    let t0 = std::time::Instant::now();
    let o = Command::new(env!("CARGO_BIN_EXE_raytri"))
        .args(["explore", "--configs", &configs, "--seeds", "1", "--per-exit", "1", "--width", "40", "--height", "30"])
        .args(["--targets", &names.join(","), "--stream"])
        .arg("--out")
        .arg(&out)
        .output()
        .expect("raytri runs");
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "explore --targets failed:\n{stdout}\n{}", String::from_utf8_lossy(&o.stderr));
    println!("{stdout}\nexplore on {} targets: {:.0} s", names.len(), t0.elapsed().as_secs_f64());

    let t = Table::read(&out.join("explore.json")).expect("explore.json of this version");
    assert_eq!(t.targets, names);
    assert!(explore::problems(&t).is_empty(), "{:?}", explore::problems(&t));
    let (_, f) = t.claimed().next().expect("default is measured and claimed");
    let twin_row = t.rows.iter().find(|r| r.config == "twin").expect("the twin's row");
    let Outcome::Measured(tf) = &twin_row.outcome else { panic!("the twin: {:?}", twin_row.outcome) };
    assert_eq!(serde_json::to_value(tf.as_ref()).unwrap(), serde_json::to_value(f).unwrap(), "the twin's figures are not the default's");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("twin: its serial top is `default`'s design"), "{stderr}");
    assert!(!out.join("twin").exists(), "the flow ran again for the twin");
    assert_eq!(f.targets.iter().map(|o| o.target.clone()).collect::<Vec<_>>(), names);
    let fits = |name: &str| f.on(name).and_then(|o| o.figures()).unwrap_or_else(|| panic!("{name}: {:?}", f.on(name)));
    let (hx8k, ecp5) = (fits("ice40-hx8k"), fits("ecp5-25f"));
    for (name, x, cell) in [("ice40-hx8k", hx8k, "ICESTORM_LC"), ("ecp5-25f", ecp5, "TRELLIS_COMB")] {
        assert_eq!(x.logic_cell, cell, "{name}");
        assert!(x.logic_cells > 0 && x.logic_cells <= x.logic_cells_available, "{name}: {x:?}");
        assert!(x.fmax_mhz.is_finite() && x.fmax_mhz > 1.0, "{name}: Fmax {}", x.fmax_mhz);
        assert_eq!(x.fmax_by_seed.len(), 1, "{name}");
        for r in [&x.best, &x.worst, &x.scene_mean] {
            assert!((r.per_s - x.fmax_mhz * 1e6 / r.cycles).abs() <= 1e-6 * r.per_s, "{name}: {r:?} not at its Fmax");
        }
        // The reference's FoM on every target it fits is 1.
        assert!(x.fom_rel.is_some_and(|v| (v - 1.0).abs() < 1e-12), "{name}: FoM {:?}", x.fom_rel);
    }
    assert_eq!(hx8k.dsp_blocks, None, "an iCE40 has no DSP block");
    let dsp = ecp5.dsp_blocks.expect("ECP5 counts its MULT18X18D");
    assert!(dsp > 0 && ecp5.dsp_blocks_available.is_some_and(|a| dsp <= a), "{ecp5:?}");
    // The row's main figures are the first target's.
    assert_eq!((f.fmax_mhz, f.ice40_lcs, f.worst.per_s), (hx8k.fmax_mhz, hx8k.logic_cells, hx8k.worst.per_s));

    // The HX1K: does not fit, by nextpnr's count of the same LCs.
    let hx1k = f.on("ice40-hx1k").expect("the HX1K cell");
    let Fit::DoesNotFit { over } = &hx1k.fit else { panic!("the HX1K: {:?}", hx1k.fit) };
    let lc = over.iter().find(|l| l.starts_with("ICESTORM_LC ")).unwrap_or_else(|| panic!("{over:?}"));
    let (used, avail) = lc["ICESTORM_LC ".len()..].split_once(' ').unwrap().0.split_once('/').unwrap();
    let (used, avail): (u64, u64) = (used.parse().unwrap(), avail.parse().unwrap());
    assert_eq!(used, hx8k.logic_cells, "the HX1K's nextpnr packed another LC count than the HX8K's: {lc}");
    assert!(used > avail, "{lc}");
    let log = std::fs::read_to_string(Path::new(&hx1k.synth_dir).join(explore::TOP).join("nextpnr_seed1.log")).unwrap();
    assert!(log.contains(&format!("ICESTORM_LC:  {used}/ {avail}")), "nextpnr's log says otherwise");

    // The page and the pictures.
    let md = std::fs::read_to_string(out.join("explore.md")).unwrap();
    assert!(md.contains("### Per FPGA target"), "{md}");
    assert!(md.contains("`twin`'s serial top is `default`'s design"), "{md}");
    let line = |target: &str| md.lines().find(|l| l.starts_with(&format!("| **default** | `{target}` |"))).unwrap_or_else(|| panic!("no {target} row:\n{md}"));
    for (target, x) in [("ice40-hx8k", hx8k), ("ecp5-25f", ecp5)] {
        let l = line(target);
        for cell in [format!("{:.2} MHz", x.fmax_mhz), format!("{}/s", raytri::figures::si(x.worst.per_s)), "1.000".to_string()] {
            assert!(l.contains(&cell), "{l} lacks {cell}");
        }
    }
    assert!(line("ice40-hx1k").contains(&format!("**does not fit**: {lc}")), "{}", line("ice40-hx1k"));
    for (target, points) in [("ecp5-25f", 2), ("ice40-hx1k", 0)] {
        let svg = std::fs::read_to_string(out.join(format!("explore-{target}.svg"))).unwrap();
        assert_eq!(svg.matches("<circle class=\"point").count(), points, "explore-{target}.svg");
    }

    // The stream top (--stream) on the first target.
    let s = f.stream.as_deref().expect("--stream gave the stream top's row");
    let cfg = config::DEFAULT;
    let figs = raytri_spec::latency::StreamFigures::new(&cfg, &raytri_rtl::accel::latency_table(&cfg));
    assert_eq!((s.words, s.lanes), (cfg.stream.words, cfg.stream.lanes));
    assert_eq!((s.latency, s.ii), (figs.latency, figs.ii));
    assert_eq!(s.ii_measured, Ok(figs.ii), "the II measured on the native model");
    assert!(s.netlist.agrees && s.netlist.results == s.netlist.requests, "{:?}", s.netlist);
    assert_eq!(s.doubt(), None);
    assert_eq!(s.on_target.target, "ice40-hx8k");
    let x = s.on_target.figures().unwrap_or_else(|| panic!("the stream top on the HX8K: {:?}", s.on_target.fit));
    assert!(x.logic_cells > hx8k.logic_cells, "the stream top ({}) holds the serial core ({}) and more", x.logic_cells, hx8k.logic_cells);
    assert_eq!(x.worst.cycles, figs.ii);
    assert!((x.worst.per_s - x.fmax_mhz * 1e6 / figs.ii).abs() <= 1e-6 * x.worst.per_s, "{:?}", x.worst);
    let l = md.lines().find(|l| l.starts_with("| **default** | 1 × 1 |")).unwrap_or_else(|| panic!("no stream row:\n{md}"));
    assert!(md.contains("### The stream port (SPEC §3a) on `ice40-hx8k`"), "{md}");
    for cell in [format!("{:.2} MHz", x.fmax_mhz), format!("{}/s", raytri::figures::si(x.worst.per_s))] {
        assert!(l.contains(&cell), "{l} lacks {cell}");
    }
}

/// A stream row whose netlist disagrees (or whose II is not the measured
/// one) claims nothing: the stream table says so and it is a problem of
/// the table (what makes the command exit 1). The figures are made up; what
/// is checked is what the table says of them.
#[test]
fn a_stream_row_that_disagrees_claims_nothing() {
    let mut t = small_table();
    let Outcome::Measured(f) = &mut t.rows[0].outcome else { panic!() };
    let lat = f.latency;
    let x = explore::TargetFigures {
        logic_cell: "ICESTORM_LC".into(),
        logic_cells: 6000,
        logic_cells_available: 7680,
        dsp_blocks: None,
        dsp_blocks_available: None,
        fmax_by_seed: vec![],
        fmax_mhz: 30.0,
        critical_path: explore::CriticalPath { seed: 1, from: "a".into(), to: "b".into(), ns: 33.3 },
        best: f.best.clone(),
        worst: f.worst.clone(),
        scene_mean: f.scene_mean.clone(),
        area_time_worst: 1.0,
        area_time_mean: 1.0,
        fom_rel: None,
    };
    let good = explore::StreamRow {
        words: 1,
        lanes: 1,
        verilog_fnv1a64: "h".into(),
        synth_dir: "d".into(),
        nand2: Some(21_000.0),
        latency: lat,
        ii: 83.0,
        ii_measured: Ok(83.0),
        netlist: explore::StreamNetlist {
            requests: 25,
            gap: 0.2,
            stall: 0.3,
            cycles: 3000,
            results: 25,
            seconds: 1.0,
            agrees: true,
            problems: vec![],
        },
        on_target: explore::OnTarget { target: "ice40-hx8k".into(), synth_dir: "d".into(), fit: explore::Fit::Fits(Box::new(x)) },
        stale: None,
    };
    f.stream = Some(Box::new(good.clone()));
    assert!(explore::problems(&t).iter().all(|p| !p.contains("stream")), "{:?}", explore::problems(&t));
    assert!(t.stream_markdown().lines().any(|l| l.starts_with("| **default** | 1 × 1 |")), "{}", t.stream_markdown());
    let mut wrong = good.clone();
    wrong.netlist.agrees = false;
    wrong.netlist.problems = vec!["cycle 7: the netlist shows `x`, the native model `y`".into()];
    let mut slow = good;
    slow.ii_measured = Ok(84.0);
    for (bad, why) in [(wrong, "stream netlist disagrees"), (slow, "II measured 84, figured 83")] {
        let Outcome::Measured(f) = &mut t.rows[0].outcome else { panic!() };
        f.stream = Some(Box::new(bad));
        let p = explore::problems(&t);
        assert!(p.iter().any(|p| p.starts_with("default: stream top not claimed") && p.contains(why)), "{p:?}");
        let md = t.stream_markdown();
        assert!(md.lines().any(|l| l.starts_with("| **default** (**not claimed**: ") && l.contains(why)), "{md}");
    }
}
