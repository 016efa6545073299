//! The figures' commands: `raytri throughput` (its arithmetic against an
//! independent calculation from the cycle model), `raytri bench` (a tiny run
//! on every available engine, and a checker that catches wrong engines) and
//! `raytri report` (a tiny configuration writes its pages, each table under
//! a command that remakes it).
mod common;

use raytri_flow::synth::json as synth_json;

use raytri::figures::bench::{self, Build, Outcome};
use raytri::figures::throughput::{self, Clock, ExitMix, SynthSummary, Throughput};
use raytri_golden::model::Exit;
use raytri::render::{scene, trace};
use raytri_sim::dut::{Backend, Dut, OpenDut, Options, Request, Response, WithOptions};
use raytri_sim::verilog;
use std::path::PathBuf;

fn out_dir(name: &str) -> PathBuf {
    let d = verilog::target_dir().join("figures-test").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

use common::run_raytri as raytri;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

// ---------------------------------------------------------------------------
// Throughput
// ---------------------------------------------------------------------------

#[test]
fn throughput_rates_match_an_independent_calculation() {
    let mhz = 31.25;
    let hz = mhz * 1e6;
    // A workload with every exit, counts chosen by hand.
    let counts = [3u64, 5, 7, 11, 13];
    let mix = ExitMix {
        label: "a hand-made mix".into(),
        short: "hand".into(),
        command: "none".into(),
        counts,
        rays: 40,
    };
    let t = Throughput::new(Clock::given(mhz).unwrap(), vec![mix]);
    let row = |case: &str| {
        t.rows
            .iter()
            .find(|r| r.case == case)
            .unwrap_or_else(|| panic!("no row {case}"))
    };

    // Independently: the transaction costs of the cycle model.
    let lat = |e: Exit| raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, e) as f64;
    let trans = |e: Exit| raytri_rtl::accel::transaction_cycles(&raytri_spec::config::DEFAULT, e) as f64;
    let best = Exit::ALL.into_iter().min_by_key(|&e| raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, e)).unwrap();
    for (case, e) in [("best", best), ("worst", Exit::Hit)] {
        let r = row(case);
        assert!(close(r.compute_per_s(mhz), hz / lat(e)), "{case} compute-bound");
        assert!(close(r.stream_per_s(mhz), hz / trans(e)), "{case} stream-bound");
    }
    for e in Exit::ALL {
        let r = row(e.name());
        assert!(close(r.compute_per_s(mhz), hz / lat(e)), "{e} compute-bound");
        assert!(close(r.stream_per_s(mhz), hz / trans(e)), "{e} stream-bound");
    }
    // The mean of a workload: tests over the time they take back to back.
    let tests: u64 = counts.iter().sum();
    let busy: f64 = Exit::ALL
        .iter()
        .zip(counts)
        .map(|(&e, n)| n as f64 * trans(e))
        .sum::<f64>()
        / hz;
    let compute: f64 = Exit::ALL
        .iter()
        .zip(counts)
        .map(|(&e, n)| n as f64 * lat(e))
        .sum::<f64>()
        / hz;
    let m = row("mean (hand)");
    assert!(
        close(m.stream_per_s(mhz), tests as f64 / busy),
        "mean stream-bound {}",
        m.stream_per_s(mhz)
    );
    assert!(
        close(m.compute_per_s(mhz), tests as f64 / compute),
        "mean compute-bound"
    );

    // The JSON carries the same numbers, the page the same figures.
    // (Written and read back through the shared schema, as `raytri report` reads it.)
    let text = serde_json::to_string(&t.to_json()).unwrap();
    let j: raytri::figures::throughput::json::Throughput = serde_json::from_str(&text).unwrap();
    let worst = j.rows.iter().find(|r| r.case == "worst").unwrap();
    assert!(close(worst.stream_bound_per_s, hz / trans(Exit::Hit)));
    assert_eq!(j.clock_mhz, mhz);
    let md = t.to_markdown();
    assert!(
        md.contains(&format!("**{}/s**", raytri::figures::si(hz / trans(Exit::Hit)))),
        "{md}"
    );
    assert!(md.contains("Fmax / (16 + latency)"), "the caption states the method");
    assert!(
        md.contains("Table 11") && md.contains("227M") && md.contains("538K"),
        "Table 11 is beside"
    );
    assert!(md.contains("796"), "the thesis' worst case is beside");
}

#[test]
fn scene_mix_counts_the_renders_tests() {
    let (w, h) = (80, 60);
    let mix = throughput::scene_mix("default", w, h, trace::Accel::Bvh, None).unwrap();
    let settings = trace::Settings {
        width: w,
        height: h,
        progress: false,
        ..trace::Settings::default()
    };
    let r = trace::render(&scene::load("default", None).unwrap(), &Backend::Golden.opener(), &settings).unwrap();
    assert_eq!(mix.tests(), r.stats.total_tests());
    assert_eq!(mix.counts, r.stats.exits);
    assert_eq!(mix.latency_cycles(&raytri_spec::config::DEFAULT), r.stats.latency_cycles);
    assert!(mix.tests() > 0);
    let all = throughput::scene_mix("default", w, h, trace::Accel::None, None).unwrap();
    assert!(
        all.tests() >= mix.tests(),
        "every ray against every triangle tests at least what the BVH lets through"
    );
}

/// One design of a synthesis report: its areas and its place-and-route
/// runs (seed, Fmax, logic cells used), the median run's seed.
fn design(name: &str, nand2: f64, cmos: f64, median: Option<u64>, runs: &[(u64, f64, u64)]) -> synth_json::Design {
    synth_json::Design {
        name: name.into(),
        verilog_fnv1a64: "0".into(),
        generic: synth_json::Generic { cells_by_type: Default::default(), cells: 0, latches: 0, latch_messages: 0, check_assert_clean: true },
        asic: synth_json::Asic {
            library: "synth/cells.lib".into(),
            cells_by_type: Default::default(),
            nand2_equivalents: nand2,
            nand2_equivalents_flip_flops: 0.0,
            cmos_transistors: 0,
            cmos_transistors_exact: true,
            cmos_nand2_equivalents: cmos,
            hierarchical_nand2_equivalents: nand2,
        },
        blocks: vec![],
        ice40: Some(synth_json::Fpga {
            target: None,
            device: "hx8k".into(),
            package: "ct256".into(),
            yosys_cells_by_type: Default::default(),
            port_bits: 0,
            resources: None,
            products: None,
            dsp_blocks_unattributed: None,
            freq_constraint_mhz: 12.0,
            fmax_median_mhz: median.and_then(|m| runs.iter().find(|r| r.0 == m)).map(|r| r.1),
            median_seed: median,
            runs: runs
                .iter()
                .map(|&(seed, fmax_mhz, used)| synth_json::Run {
                    seed,
                    clock: "clk".into(),
                    fmax_mhz,
                    utilization: [("ICESTORM_LC".to_string(), synth_json::Used { used, available: 7680 })].into(),
                    critical_path: synth_json::CriticalPath { from: String::new(), to: String::new(), delay_ns: 0.0, steps: vec![] },
                    over_constraint: vec![],
                    log: String::new(),
                })
                .collect(),
        }),
        ecp5: None,
    }
}

#[test]
fn synth_report_is_read_and_bad_ones_are_named() {
    let d = out_dir("synth-report");
    let p = d.join("report.json");
    // A report in the writer's own schema (`raytri_flow::synth::json`).
    let mut report = synth_json::Report {
        invocation: "raytri synth --out x".into(),
        configuration: "default".into(),
        tools: vec![],
        cell_areas_nand2: Default::default(),
        bars: vec![],
        passed: true,
        designs: vec![
            design("fpu", 1.0, 1.0, None, &[]),
            design("ray_triangle_intersection", 19486.3, 19942.0, Some(2), &[(1, 26.0, 1), (2, 27.5, 5435), (3, 29.0, 3)]),
        ],
        commands: vec![],
    };
    std::fs::write(&p, serde_json::to_string(&report).unwrap()).unwrap();
    let c = Clock::from_synth_report(&p).unwrap();
    assert_eq!(c.mhz, 27.5);
    let s = c.synth.unwrap();
    assert_eq!(s.lcs, Some((5435, 7680)), "logic cells of the median seed");
    assert_eq!(s.seeds.len(), 3);
    assert!(
        c.source.contains("median of 3 seed(s)") && c.source.contains("raytri synth --out x"),
        "{}",
        c.source
    );
    // No such design, no Fmax, not a report, no file.
    assert!(format!("{:#}", SynthSummary::read(&p, "nope").unwrap_err()).contains("no design `nope`"));
    report.designs[1] = design("ray_triangle_intersection", 1.0, 1.0, None, &[]);
    std::fs::write(&p, serde_json::to_string(&report).unwrap()).unwrap();
    assert!(format!("{:#}", Clock::from_synth_report(&p).unwrap_err()).contains("no Fmax"));
    std::fs::write(&p, "{}").unwrap();
    assert!(format!("{:#}", Clock::from_synth_report(&p).unwrap_err()).contains("not the report.json of this version of `raytri synth`"));
    assert!(format!("{:#}", Clock::from_synth_report(&d.join("none.json")).unwrap_err()).contains("cannot read"));
    assert!(Clock::given(0.0).is_err() && Clock::given(f64::NAN).is_err());
}

/// `raytri report` on a malformed or incomplete synthesis report stops with
/// an error naming the file and the field, before running anything: it
/// neither drops the rows it cannot read nor calls the synthesis failed.
#[test]
fn report_refuses_a_bad_synth_report_naming_file_and_field() {
    let d = out_dir("report-bad-synth");
    let p = d.join("report.json");
    std::fs::write(d.join("report.md"), "## Summary\n").unwrap();
    let run = || {
        let o = raytri(&["report", "--out", d.join("out").to_str().unwrap(), "--synth-report", p.to_str().unwrap(), "--no-pictures"]);
        assert!(!o.status.success(), "a bad synth report was accepted");
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    std::fs::write(&p, "{\"designs\": [").unwrap();
    let err = run();
    assert!(err.contains(p.to_str().unwrap()) && err.contains("not JSON"), "{err}");
    std::fs::write(&p, "{\"designs\": []}").unwrap();
    let err = run();
    assert!(err.contains(p.to_str().unwrap()) && err.contains("field `invocation`"), "{err}");
    // A report of this version, whose accelerator has no Fmax: an error, not "the synthesis failed".
    let report = synth_json::Report {
        invocation: "raytri synth --out x --seeds 0".into(),
        configuration: "default".into(),
        tools: vec![],
        cell_areas_nand2: Default::default(),
        bars: vec![],
        passed: true,
        designs: vec![design("ray_triangle_intersection", 1.0, 1.0, None, &[])],
        commands: vec![],
    };
    std::fs::write(&p, serde_json::to_string(&report).unwrap()).unwrap();
    let err = run();
    assert!(err.contains(p.to_str().unwrap()) && err.contains("no Fmax"), "{err}");
    assert!(!d.join("out").join("results.md").exists(), "a page was written from a bad report");
}

/// The load cycles per intersection are each configuration's own, from its
/// cycle model: SPEC §3's 15 words and strobe, or with the overlapped load
/// (`fast`) the cycle after `done_o`.
#[test]
fn load_cycles_are_each_configurations_own() {
    use raytri_spec::config::{DEFAULT, FAST};
    for cfg in [DEFAULT, FAST] {
        let j = Throughput::of(&cfg, Clock::given(30.0).unwrap(), vec![]).to_json();
        for e in Exit::ALL {
            let load = j.load_cycles_by_exit[e.name()];
            assert_eq!(load, (raytri_rtl::accel::transaction_cycles(&cfg, e) - raytri_rtl::accel::latency(&cfg, e)) as u64);
            if cfg.overlap_load {
                assert!(raytri_rtl::accel::latency(&cfg, e) >= raytri_spec::latency::LOAD_CYCLES, "{e}: shorter than the load");
                assert_eq!(load, 1, "{}: {e}", cfg.name);
            } else {
                assert_eq!(load, raytri_spec::latency::LOAD_CYCLES as u64, "{}: {e}", cfg.name);
            }
        }
    }
}

#[test]
fn throughput_command_needs_a_clock_and_writes_json() {
    let o = raytri(&["throughput"]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--synth-report") && err.contains("--fmax-mhz"), "{err}");

    let d = out_dir("throughput-cmd");
    let j = d.join("t.json");
    let o = raytri(&[
        "throughput",
        "--fmax-mhz",
        "40",
        "--width",
        "40",
        "--height",
        "30",
        "--json",
        j.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = String::from_utf8_lossy(&o.stdout);
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&j).unwrap()).unwrap();
    let best = &v["rows"][0];
    assert_eq!(best["case"], "best");
    let want = 40e6 / (raytri_spec::latency::LOAD_CYCLES as f64 + Exit::ALL.iter().map(|&e| raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, e)).min().unwrap() as f64);
    assert!(close(best["stream_bound_per_s"].as_f64().unwrap(), want));
    assert!(md.contains(&format!("**{}/s**", raytri::figures::si(want))), "{md}");
}

// ---------------------------------------------------------------------------
// Bench
// ---------------------------------------------------------------------------

#[test]
fn bench_on_a_tiny_set_agrees_on_every_available_engine() {
    let mut engines = vec![Backend::Golden.opener(), Backend::Native.opener()];
    for sim in [Backend::Icarus, Backend::Verilator] {
        if common::present(sim) {
            // Icarus builds cold in a moment; Verilator's build is shared with the other tests.
            engines.push(WithOptions(sim, Options { cold: sim == Backend::Icarus, ..Options::default() }));
        }
    }
    let n = 20;
    let refs: Vec<&dyn OpenDut> = engines.iter().map(|e| e as _).collect();
    let b = bench::run(&refs, n, 7, 1, &|_| {});
    assert_eq!(b.results.len(), engines.len());
    let reqs = bench::vectors(n, 7);
    let expected = bench::reference(&reqs);
    for r in &b.results {
        match &r.outcome {
            Outcome::Ran {
                runs,
                cpu,
                cycles,
                agreement,
                build,
                startup,
            } => {
                assert_eq!(runs.len(), 1);
                assert!(cpu.len() == 1 && cpu[0] >= 0.0, "{}: CPU time {cpu:?}", r.name);
                assert!(startup.is_some(), "{}: the one-request run", r.name);
                assert!(agreement.ok(), "{}: {}", r.name, agreement.summary(true));
                assert_eq!(agreement.checked, n);
                if r.simulates {
                    assert_eq!(*cycles, Some(bench::simulated_cycles(&expected)), "{}", r.name);
                }
                if r.name == "icarus" {
                    assert!(matches!(build, Build::Cold(_)), "icarus was asked for a cold build");
                }
            }
            other => panic!("{}: {other:?}", r.name),
        }
    }
    assert!(b.all_agree());
    let md = b.to_markdown();
    assert!(md.contains("agree on every answer"), "{md}");
    // The cold build's cache entry is gone.
    let cache = verilog::target_dir().join("sim-cache").join("icarus");
    if engines.iter().any(|e| e.0 == Backend::Icarus) {
        let left = std::fs::read_dir(&cache).unwrap().filter_map(|e| e.ok()).any(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            name.contains(&format!("-cold-{}-", std::process::id()))
        });
        assert!(!left, "the cold build under {} was not removed", cache.display());
    }
}

/// The golden model with chosen answers spoiled.
#[derive(Clone, Copy)]
struct Wrong {
    flip_data: usize,
    flip_collision: usize,
    late: Option<usize>,
    drop_last: bool,
}

impl Dut for Wrong {
    fn name(&self) -> String {
        "wrong".into()
    }
    fn run(&mut self, reqs: &[Request]) -> anyhow::Result<Vec<Response>> {
        let mut r = bench::reference(reqs);
        if let Some(x) = r.get_mut(self.flip_data) {
            x.data ^= 1;
        }
        if let Some(x) = r.get_mut(self.flip_collision) {
            x.collision ^= true;
        }
        if let Some(x) = self.late.and_then(|k| r.get_mut(k)) {
            x.latency += 1;
        }
        if self.drop_last {
            r.pop();
        }
        Ok(r)
    }
}

impl OpenDut for Wrong {
    fn name(&self) -> String {
        "wrong".into()
    }
    fn what(&self) -> String {
        "a deliberately wrong engine".into()
    }
    fn open(&self) -> anyhow::Result<Box<dyn Dut>> {
        Ok(Box::new(*self))
    }
}

/// An engine whose tool is missing.
struct Missing;

impl OpenDut for Missing {
    fn name(&self) -> String {
        "missing".into()
    }
    fn what(&self) -> String {
        "needs a tool that is not there".into()
    }
    fn available(&self) -> anyhow::Result<()> {
        anyhow::bail!("`no-such-simulator` not found on PATH")
    }
    fn open(&self) -> anyhow::Result<Box<dyn Dut>> {
        unreachable!("not available")
    }
}

#[test]
fn bench_check_catches_a_wrong_engine() {
    let golden = Backend::Golden.opener();
    let spoiled = Wrong { flip_data: 3, flip_collision: 11, late: Some(5), drop_last: false };
    let short = Wrong { flip_data: 0, flip_collision: 0, late: None, drop_last: true };
    let b = bench::run(&[&golden, &spoiled, &short, &Missing], 20, 3, 2, &|_| {});
    assert!(!b.all_agree());
    match &b.results[1].outcome {
        Outcome::Ran { agreement, .. } => {
            assert!(!agreement.ok());
            let idx: Vec<usize> = agreement.answers.iter().map(|m| m.index).collect();
            assert_eq!(idx, vec![3, 11], "both spoiled answers, nothing else");
            assert_eq!(agreement.latencies.iter().map(|m| m.index).collect::<Vec<_>>(), vec![5]);
            assert_eq!(agreement.count, None);
            assert!(
                agreement.summary(true).contains("2 of 20 DIFFER"),
                "{}",
                agreement.summary(true)
            );
        }
        other => panic!("{other:?}"),
    }
    match &b.results[2].outcome {
        Outcome::Ran { agreement, .. } => assert_eq!(agreement.count, Some(19), "a missing answer is caught"),
        other => panic!("{other:?}"),
    }
    match &b.results[3].outcome {
        Outcome::Unavailable(why) => assert!(why.contains("no-such-simulator")),
        other => panic!("{other:?}"),
    }
    let md = b.to_markdown();
    assert!(
        md.contains("DIFFER") && md.contains("not run: `no-such-simulator`"),
        "{md}"
    );
    assert!(!md.contains("agree on every answer"));
    assert!(!b.to_json().all_agree);
    assert_eq!(b.unavailable().len(), 1);
}

#[test]
fn bench_command_rejects_unknown_engines() {
    let o = raytri(&["bench", "--engines", "golden,spice"]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("unknown back end `spice`") && err.contains("verilator"),
        "{err}"
    );
}

// ---------------------------------------------------------------------------
// Report
// ---------------------------------------------------------------------------

#[test]
fn a_page_of_uncommitted_work_says_so() {
    use raytri::figures::machine::{source, UNCOMMITTED};
    assert_eq!(source(Some("0123456789ab")), "commit `0123456789ab`");
    assert!(source(Some("0123456789ab-dirty")).contains(UNCOMMITTED));
    assert!(source(Some("0123456789ab-dirty")).starts_with("commit `0123456789ab-dirty` — "));
    assert!(source(None).starts_with("unknown"));
}

#[test]
fn report_on_a_tiny_config_writes_its_pages_and_each_command_remakes_its_table() {
    let d = out_dir("report");
    let o = raytri(&[
        "report",
        "--out",
        d.to_str().unwrap(),
        "--fmax-mhz",
        "30",
        "--bench-vectors",
        "8",
        "--bench-runs",
        "1",
        "--bench-engines",
        "golden,native",
        "--scenes",
        "default,cube",
        "--scenes-size",
        "24x18",
        "--no-scene-check",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = std::fs::read_to_string(d.join("results.md")).unwrap();
    let j: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(d.join("results.json")).unwrap()).unwrap();
    // The header: machine, tools, clock by hand.
    assert!(
        md.contains("nproc ") && md.contains("`verilator`") && md.contains("`rustc`"),
        "{md}"
    );
    assert!(md.contains("Clock given by hand (--fmax-mhz 30)"));
    assert!(md.contains("Latency per exit, cycles (+ 16 load cycle(s) per intersection, default)"), "{md}");
    // The source revision, marked when the tree had uncommitted changes.
    use raytri::figures::machine::{self, UNCOMMITTED};
    let src = md.lines().find(|l| l.starts_with("- Source: ")).expect("the page names its source");
    match machine::commit() {
        Some(c) if c.ends_with("-dirty") => assert!(src.contains(UNCOMMITTED), "a dirty tree's page unmarked: {src}"),
        _ => assert!(!src.contains("-dirty") && !src.contains(UNCOMMITTED), "{src}"),
    }
    assert_eq!(j["clock_mhz"].as_f64(), Some(30.0));
    let steps = j["steps"].as_array().unwrap();
    let titles: Vec<&str> = steps.iter().map(|s| s["title"].as_str().unwrap()).collect();
    assert_eq!(
        titles,
        [
            "Throughput",
            "Simulation speed",
            "Scenes",
            "Picture: the default scene",
            "Picture: the cube scene",
            "Picture: one transaction's waveform"
        ]
    );
    for f in ["img/default.png", "img/cube.png", "img/transaction.svg", "img/transaction-done.svg"] {
        let p = d.join(f);
        assert!(std::fs::metadata(&p).map_or(false, |m| m.len() > 0), "{} written", p.display());
        assert!(md.contains(&format!("]({f})")) || f.ends_with("transaction.svg"), "the page shows {f}");
    }
    for s in steps {
        assert_eq!(s["ok"], true, "{s}");
        let cmd = s["command"].as_str().unwrap();
        assert!(md.contains(&format!("```sh\n{cmd}\n```")), "the page shows `{cmd}`");
    }
    assert!(steps[0]["json"]["rows"].is_array() && steps[1]["json"]["all_agree"] == true);
    assert!(md.contains("### Throughput of one accelerator unit at 30.00 MHz"));
    // The summary: each figure with the command it comes from.
    let worst = steps[0]["json"]["rows"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["case"] == "worst")
        .unwrap()
        .clone();
    let line = md
        .lines()
        .find(|l| l.starts_with("| Intersections/s, worst, stream-bound"))
        .expect("a summary row for the worst case");
    assert!(
        line.contains(&raytri::figures::si(worst["stream_bound_per_s"].as_f64().unwrap())),
        "{line}"
    );
    assert!(line.contains(steps[0]["command"].as_str().unwrap()), "{line}");
    assert!(md
        .lines()
        .any(|l| l.starts_with("| Simulation speed, native") && l.contains("answers = golden")));
    assert!(md.contains("### Simulation speed: 8 requests"));
    assert!(md.contains("### Scenes rendered through the golden model (24×18)"));

    // The throughput table is deterministic: its command remakes it exactly.
    let cmd = steps[0]["command"].as_str().unwrap();
    let args: Vec<&str> = cmd.split_whitespace().skip(1).collect();
    assert_eq!(args[0], "throughput");
    let again = raytri(&args);
    assert!(again.status.success());
    let shown = steps[0]["markdown"].as_str().unwrap();
    assert_eq!(
        String::from_utf8_lossy(&again.stdout),
        shown,
        "`{cmd}` remakes the table on the page"
    );
}
