//! Formal proofs of the stream top (SPEC §3a, `raytri formal --port
//! stream`, `flow/formal/stream.rs`): every lane's core cut and replaced by
//! an abstract core, a host with free handshakes and a reference count of
//! requests. The default with one lane, with two, and with two of three
//! words a beat, each proved unbounded (ABC's `dprove -j`,
//! `stream_props::prover`) and every cover reached; the planted bugs, each
//! caught by its property with a counterexample, on the default with two
//! lanes (the order bug needs two).
//!
//! Run time, measured on the 2-core machine under a load average of 8–10,
//! each test alone: `one_lane_proved_unbounded` 4.4 s (two flows side by
//! side), `two_lanes_proved_unbounded` 25 s (the seven proofs 21 s, the
//! covers and the order bug under the prover the rest),
//! `two_lanes_three_words_proved_unbounded` 63 s (`s_no_drop` 41 s),
//! `every_stream_bug_fails_its_property` 23–63 s (BMC, two at a time); the
//! file, tests side by side, 87 s under a load average of 5–8.
mod common;

use raytri_flow::formal::{self, mutants, Design, Group, Options, Outcome, Report};
use raytri_spec::config::{self, Config, StreamConfig};
use std::time::Instant;

fn tools() -> bool {
    common::tool_present("yosys + yosys-abc (formal flow)", formal::require_tools().map(|_| ()))
}

/// The stream properties (harness `formal_stream`).
const STREAM: [&str; 7] = ["s_no_spurious", "s_none_lost", "s_none_twice", "s_order", "s_hold", "s_no_drop", "s_reset"];

fn lanes(n: u32) -> Config {
    Config { name: format!("default-l{n}").into(), stream: StreamConfig { lanes: n, ..config::DEFAULT.stream }, ..config::DEFAULT }
}

/// Runs `props` of `d` in `name`'s directory (BMC to the covers' depth):
/// two flows side by side, each one Yosys run for its half of them.
fn run(name: &str, d: Design, props: Vec<String>, bmc_first: bool) -> Vec<Report> {
    let depth = d.cover_depth();
    let half = props.len().div_ceil(2);
    let jobs = std::sync::Mutex::new(props.chunks(half.max(1)).map(|c| c.to_vec()).collect::<Vec<_>>());
    let reports = std::sync::Mutex::new(vec![]);
    std::thread::scope(|s| {
        for k in 0..2 {
            let (d, jobs, reports) = (&d, &jobs, &reports);
            s.spawn(move || loop {
                let Some(p) = jobs.lock().unwrap().pop() else { break };
                let out = raytri_sim::verilog::target_dir().join("formal-test").join(format!("{name}-{k}-{}", p[0]));
                let _ = std::fs::remove_dir_all(&out);
                let opts = Options { out, design: d.clone(), groups: vec![], props: p.clone(), depth, pdr_timeout: 300, bmc_first, helpers: true };
                let t = Instant::now();
                let r = formal::run(&opts, &format!("cargo test --test formal_stream {name}"), &|l| println!("formal {name}: {l}"))
                    .unwrap_or_else(|e| panic!("formal {name} {p:?}: the flow failed: {e:#}"));
                println!("formal {name} {}: {:.1} s", p.join(", "), t.elapsed().as_secs_f64());
                reports.lock().unwrap().push(r);
            });
        }
    });
    reports.into_inner().unwrap()
}

#[test]
fn one_lane_proved_unbounded() {
    if !tools() {
        return;
    }
    let d = Design::stream_for_config(&config::DEFAULT);
    let names: Vec<String> = formal::properties(&d).into_iter().map(|p| p.name).collect();
    let props: Vec<String> = names.iter().filter(|n| n.starts_with("s_")).cloned().collect();
    assert_eq!(props, STREAM.map(String::from), "the stream properties");
    let t = Instant::now();
    let mut all = run("stream-l1", d.clone(), props, false);
    all.push(covers(&d, "stream-l1-covers"));
    println!("stream, one lane: {:.1} s", t.elapsed().as_secs_f64());
    check(&all, &d);
}

/// Every cover of `d`, searched with BMC in `name`'s directory.
fn covers(d: &Design, name: &str) -> Report {
    let out = raytri_sim::verilog::target_dir().join("formal-test").join(name);
    let _ = std::fs::remove_dir_all(&out);
    let opts = Options { out, design: d.clone(), groups: vec![Group::Cover], props: vec![], depth: d.cover_depth(), pdr_timeout: 300, bmc_first: false, helpers: true };
    formal::run(&opts, "cargo test --test formal_stream", &|l| println!("formal {name}: {l}")).unwrap()
}

/// Each stream property of `all` proved by the stream prover, and each
/// cover of `d` reached, so nothing holds vacuously.
fn check(all: &[Report], d: &Design) {
    let covers: Vec<String> = formal::properties(d).into_iter().filter(|p| p.cover).map(|p| p.name).collect();
    assert!(!covers.is_empty());
    let results: Vec<_> = all.iter().flat_map(|r| r.results.iter()).collect();
    for n in STREAM.iter().copied().chain(covers.iter().map(|c| c.as_str())) {
        let x = results.iter().find(|x| x.prop.name == n).unwrap_or_else(|| panic!("{n} not run"));
        if x.prop.cover {
            assert!(matches!(x.outcome, Outcome::Reached { .. }), "{n}: {}", x.outcome.text());
        } else {
            assert_eq!(x.outcome, Outcome::Proved, "{n}: {} ({})", x.outcome.text(), x.prop.statement);
            assert_eq!(x.engine, "abc dprove", "{n}");
        }
    }
}

/// The default with two lanes (`[stream] lanes = 2`, W = 1): every stream
/// property proved unbounded by the stream prover (ABC's `dprove -j`,
/// `stream_props::prover`; PDR alone leaves `s_no_spurious` undecided after
/// 120 s), and the prover is no rubber stamp: on the planted order bug
/// (the result pointer reset to the last lane) it finds the counterexample.
#[test]
fn two_lanes_proved_unbounded() {
    if !tools() {
        return;
    }
    let d = Design::stream_for_config(&lanes(2));
    let t = Instant::now();
    let mut all = run("stream-l2", d.clone(), STREAM.map(String::from).to_vec(), false);
    all.push(covers(&d, "stream-l2-covers"));
    println!("stream, two lanes, proved: {:.1} s", t.elapsed().as_secs_f64());
    check(&all, &d);
    let m = mutants::for_design(&d).into_iter().find(|m| m.prop == "s_order").expect("the order bug");
    let mut x = d;
    (m.edit)(&mut x).unwrap();
    x.name = format!("default-l2 with a planted bug: {}", m.what);
    let r = run("stream-l2-bug", x, vec![m.prop.to_string()], false).pop().unwrap();
    let res = r.get(m.prop).unwrap();
    assert!(matches!(res.outcome, Outcome::Failed { .. }), "the prover on the order bug: {}", res.outcome.text());
    assert_eq!(res.engine, "abc dprove");
    assert!(res.vcd.as_ref().is_some_and(|v| v.exists()), "its counterexample replayed");
}

/// `lanes` lanes of three words a beat (`[stream] words = 3`: each lane's
/// 15-word request buffer): every stream property proved unbounded, every
/// cover reached.
fn three_words_proved_unbounded(lanes: u32) {
    if !tools() {
        return;
    }
    let cfg = Config { name: format!("default-l{lanes}-w3").into(), stream: StreamConfig { lanes, words: 3 }, ..config::DEFAULT };
    let d = Design::stream_for_config(&cfg);
    let t = Instant::now();
    let mut all = run(&format!("stream-l{lanes}w3"), d.clone(), STREAM.map(String::from).to_vec(), false);
    all.push(covers(&d, &format!("stream-l{lanes}w3-covers")));
    println!("stream, {lanes} lane(s), W = 3, proved: {:.1} s", t.elapsed().as_secs_f64());
    check(&all, &d);
}

/// One lane of three words a beat: the request buffer proved in CI.
#[test]
fn one_lane_three_words_proved_unbounded() {
    three_words_proved_unbounded(1);
}

/// Two lanes of three words a beat. Run by hand (`cargo test --release
/// --features softfloat --test formal_stream two_lanes_three_words --
/// --ignored`): with the 15-word request buffers the seven proofs took
/// 383 s on two loaded cores, past CI's budget (63 s with the one-beat
/// buffer they replaced).
#[test]
#[ignore]
fn two_lanes_three_words_proved_unbounded() {
    three_words_proved_unbounded(2);
}

/// Every stream property has a planted bug, and each applies to the
/// default with one lane and with two (no tool needed).
#[test]
fn every_stream_property_has_a_planted_bug() {
    for n in [1, 2] {
        let d = Design::stream_for_config(&lanes(n));
        assert!(mutants::uncovered(&d).is_empty(), "{n} lane(s): no planted bug for {:?}", mutants::uncovered(&d));
        let ms = mutants::for_design(&d);
        assert!(ms.iter().all(|m| m.prop.starts_with("s_")), "a serial bug planted in the stream top");
        for m in ms {
            let mut x = d.clone();
            (m.edit)(&mut x).unwrap_or_else(|e| panic!("{n} lane(s): the bug for {} does not apply: {e:#}", m.prop));
            assert_ne!(x.verilog, d.verilog);
            formal::harness::cut_top(&x).unwrap_or_else(|e| panic!("{n} lane(s), bug for {}: no cut: {e:#}", m.prop));
        }
    }
    // The serial designs get none of them.
    assert!(mutants::for_design(&Design::default_design()).iter().all(|m| !m.prop.starts_with("s_")));
}

/// Each planted bug, in the default with two lanes, makes its property
/// fail with a counterexample (BMC), replayed into a VCD.
#[test]
fn every_stream_bug_fails_its_property() {
    if !tools() {
        return;
    }
    let d = Design::stream_for_config(&lanes(2));
    let t = Instant::now();
    let ms = mutants::for_design(&d);
    assert!(ms.len() >= STREAM.len());
    let failures = std::sync::Mutex::new(vec![]);
    let jobs = std::sync::Mutex::new(ms.into_iter().enumerate().collect::<Vec<_>>());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let Some((i, m)) = jobs.lock().unwrap().pop() else { break };
                let mut x = d.clone();
                (m.edit)(&mut x).unwrap();
                x.name = format!("default-l2 with a planted bug: {}", m.what);
                let r = run(&format!("stream-bug{i}"), x, vec![m.prop.to_string()], true).pop().unwrap();
                let res = r.get(m.prop).unwrap_or_else(|| panic!("{} not run", m.prop));
                match res.outcome {
                    Outcome::Failed { .. } if res.vcd.as_ref().is_some_and(|v| v.exists()) => {}
                    ref o => failures.lock().unwrap().push(format!("{} ({}): {}", m.prop, m.what, o.text())),
                }
            });
        }
    });
    let failures = failures.into_inner().unwrap();
    assert!(failures.is_empty(), "planted bugs not caught:\n  {}", failures.join("\n  "));
    println!("stream bugs, each caught, in {:.1} s", t.elapsed().as_secs_f64());
}
