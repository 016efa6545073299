//! Formal verification (`raytri formal`, `flow/formal/`): the port properties
//! of SPEC §3 proved unbounded on the emitted Verilog, and a planted bug
//! caught with a counterexample trace; then the properties inside, the real
//! FPU's and the covers (`raytri formal --out DIR` runs them all).
mod common;

use raytri_flow::formal::{self, mutants, Design, Group, Options, Outcome, Report};
use raytri_spec::config::{self, Config};
use raytri_sim::vcd_read;
use std::path::{Path, PathBuf};
use std::time::Instant;

fn tools() -> bool {
    common::tool_present("yosys + yosys-abc (formal flow)", formal::require_tools().map(|_| ()))
}

fn out_dir(name: &str) -> PathBuf {
    let d = raytri_sim::verilog::target_dir().join("formal-test").join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn run(name: &str, design: Design, groups: Vec<Group>, props: Vec<String>) -> Report {
    run_with(name, design, groups, props, true)
}

/// [`run`], with the helper assertions in the models or not.
fn run_with(name: &str, design: Design, groups: Vec<Group>, props: Vec<String>, helpers: bool) -> Report {
    let depth = design.cover_depth();
    let opts = Options { out: out_dir(name), design, groups, props, depth, pdr_timeout: 300, bmc_first: false, helpers };
    let t = Instant::now();
    let r = formal::run(&opts, &format!("cargo test --test formal {name}"), &|l| println!("formal {name}: {l}"))
        .unwrap_or_else(|e| panic!("formal {name}: the flow failed: {e:#}"));
    println!("formal {name}: {:.1} s, report {}", t.elapsed().as_secs_f64(), opts.out.join("report.md").display());
    for x in &r.results {
        println!("  {:<24} {:<28} {:<22} {:>7.2} s", x.prop.name, x.outcome.text(), x.engine, x.seconds);
    }
    r
}

/// The seven properties of the ports' protocol (SPEC §3).
const PORT: [&str; 7] = [
    "p_done_pulse",
    "p_reset_outputs",
    "p_done_after_load",
    "p_noise_ignored",
    "p_exit_latency",
    "p_result_hold",
    "p_miss_inf",
];

#[test]
fn port_properties_proved_unbounded() {
    if !tools() {
        return;
    }
    let r = run("port", Design::default_design(), vec![Group::Port], vec![]);
    let names: Vec<&str> = r.results.iter().map(|x| x.prop.name.as_str()).collect();
    assert_eq!(names.len(), PORT.len(), "port group is {names:?}");
    for n in PORT {
        let x = r.get(n).unwrap_or_else(|| panic!("{n} not run"));
        assert_eq!(x.outcome, Outcome::Proved, "{n}: {} ({})", x.outcome.text(), x.prop.statement);
        assert_eq!(x.engine, "abc pdr");
    }
    // The report files say the same.
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(r.out.join("report.json")).unwrap()).unwrap();
    let props = json["properties"].as_array().unwrap();
    assert_eq!(props.len(), PORT.len());
    assert!(props.iter().all(|p| p["result"] == "proved"), "{json}");
    let md = std::fs::read_to_string(r.out.join("report.md")).unwrap();
    for n in PORT {
        assert!(md.contains(&format!("| `{n}` |")), "report.md lacks {n}");
    }
}

/// What CI proves of the other presets, and what it leaves to `raytri
/// formal --config NAME` run by hand, with why (PDR wall times measured on
/// this machine under load, load average 4–6 on 2 cores):
/// - `small`'s `p_exit_latency`: its 436-cycle schedule; PDR with its helper
///   `h_lockstep` proved it in 358 s (`raytri formal --config small --prop
///   p_exit_latency`; `thesis`' takes 37 s);
/// - the two-copy `p_noise_ignored` of the long schedules and of the
///   overlapped load: PDR 10+ minutes even with `h_copies` (`thesis` 720 s
///   proved; `fast` undecided after 600 s), and BMC to one transaction's
///   depth is no faster (`thesis`: 56 of its 251 frames in 8.5 s, growing);
/// - `fast`'s two-copy `p_overlap_isolated`: PDR with `h_copies` proved it in
///   471 s (`raytri formal --config fast --prop p_overlap_isolated`).
const PRESET_LEFT_TO_HAND: [(&str, &str); 5] = [
    ("small", "p_exit_latency"),
    ("small", "p_noise_ignored"),
    ("thesis", "p_noise_ignored"),
    ("fast", "p_noise_ignored"),
    ("fast", "p_overlap_isolated"),
];

/// The port group (SPEC §3, and with the overlapped load `p_overlap_isolated`)
/// of `small`, `fast` and `thesis`, each property proved unbounded by PDR
/// (and with its helpers, which the report names), but for
/// [`PRESET_LEFT_TO_HAND`]. The presets run two at a time. Run time: 148 s
/// measured (`small` 50 s, `fast` 96 s, `thesis` 108 s, Yosys included), on
/// 2 cores under load (other proofs running beside it).
/// Measured: see the doc of `PRESET_PORT_SECONDS`.
#[test]
fn preset_port_properties_proved_unbounded() {
    if !tools() {
        return;
    }
    let t = Instant::now();
    let jobs: Vec<Config> = vec![config::SMALL, config::FAST, config::THESIS];
    let jobs = std::sync::Mutex::new(jobs);
    let bad = std::sync::Mutex::new(vec![]);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let Some(c) = jobs.lock().unwrap().pop() else { break };
                let d = Design::for_config(&c);
                let mut want: Vec<String> = PORT.iter().map(|n| n.to_string()).collect();
                if d.overlap {
                    want.push("p_overlap_isolated".into());
                }
                let all: Vec<String> =
                    formal::properties(&d).into_iter().filter(|p| p.group == Group::Port).map(|p| p.name).collect();
                assert_eq!(sorted(all), sorted(want.clone()), "{}: the port group", c.name);
                let props: Vec<String> =
                    want.into_iter().filter(|n| !PRESET_LEFT_TO_HAND.contains(&(c.name.as_ref(), n.as_str()))).collect();
                let r = run(&format!("port-{}", c.name), d, vec![Group::Port], props.clone());
                for n in &props {
                    let x = r.get(n).unwrap_or_else(|| panic!("{}: {n} not run", c.name));
                    if x.outcome != Outcome::Proved || !x.engine.starts_with("abc pdr") || x.engine.contains("undecided") {
                        bad.lock().unwrap().push(format!("{}: {n}: {} ({})", c.name, x.outcome_text(), x.engine_text()));
                    }
                }
            });
        }
    });
    let bad = bad.into_inner().unwrap();
    assert!(bad.is_empty(), "not proved unbounded:\n  {}", bad.join("\n  "));
    println!("small, fast, thesis: port group proved in {:.1} s", t.elapsed().as_secs_f64());
}

fn sorted(mut v: Vec<String>) -> Vec<String> {
    v.sort();
    v
}

/// Values of the 1-bit VCD variable `name` at each rising edge of `clk`
/// (dotted paths; read by the project's VCD reader, `raytri_sim::vcd_read`):
/// the value after that time step's changes.
fn sample_at_rising_edges(vcd: &str, clk: &str, name: &str) -> Vec<bool> {
    let (tr, _) = vcd_read::traces(vcd.as_bytes(), &[clk, name]).unwrap_or_else(|e| panic!("{e:#}"));
    tr[0].rising_edges().into_iter().map(|t| tr[1].at(t).is_some_and(|v| v.label() == "1")).collect()
}

#[test]
fn planted_bug_caught_with_a_trace() {
    if !tools() {
        return;
    }
    let mut d = Design::default_design();
    let good = d.verilog.clone();
    let m = mutants::all().into_iter().find(|m| m.prop == "p_done_pulse").expect("a planted bug for p_done_pulse");
    (m.edit)(&mut d).unwrap_or_else(|e| panic!("{e:#}"));
    assert_ne!(d.verilog, good);
    d.name = "default with a planted bug (done_o held two cycles)".into();
    let r = run("planted-bug", d, vec![], vec!["p_done_pulse".into(), "p_result_hold".into()]);
    let x = r.get("p_done_pulse").unwrap();
    let Outcome::Failed { cycles } = x.outcome else {
        panic!("p_done_pulse on the planted bug: {} — the bug was not caught", x.outcome.text())
    };
    // The bug cannot show before a transaction: 1 reset + 15 words + strobe + the shortest exit.
    let shortest = Design::default_design().exits.iter().map(|e| e.latency).min().unwrap();
    assert!(cycles > 16 + shortest, "counterexample of {cycles} cycles is too short to be a transaction");
    // Holding done_o leaves the result registers alone: that property still holds.
    assert_eq!(r.get("p_result_hold").unwrap().outcome, Outcome::Proved);
    // The trace: a VCD with done_o high at two consecutive rising edges, and a
    // GTKWave file that opens it by a relative path.
    let vcd = x.vcd.as_ref().expect("a VCD of the counterexample");
    println!("counterexample: {} (gtkwave {})", vcd.display(), x.gtkw.as_ref().unwrap().display());
    let text = std::fs::read_to_string(vcd).unwrap();
    let done = sample_at_rising_edges(&text, "formal_port.dut.clk", "formal_port.dut.done_o");
    assert!(done.windows(2).any(|w| w[0] && w[1]), "done_o never high twice in a row in {}: {done:?}", vcd.display());
    let gtkw = std::fs::read_to_string(x.gtkw.as_ref().unwrap()).unwrap();
    let name = vcd.file_name().unwrap().to_str().unwrap();
    assert!(gtkw.contains(&format!("[dumpfile] \"{name}\"")), "{gtkw}");
    assert!(gtkw.contains("formal_port.dut.done_o"));
    assert!(Path::new(vcd).starts_with(&r.out));
}

/// The rest of what `raytri formal` proves: the properties inside, the real
/// FPU's, and every cover reached (so that nothing above holds vacuously).
#[test]
fn inside_fpu_and_covers() {
    if !tools() {
        return;
    }
    let r = run("rest", Design::default_design(), vec![Group::Inside, Group::Fpu, Group::Cover], vec![]);
    assert!(r.results.iter().any(|x| x.prop.cover), "no cover ran");
    assert!(r.results.iter().any(|x| !x.prop.cover), "no property ran");
    let bad: Vec<String> =
        r.results.iter().filter(|x| !x.outcome.ok()).map(|x| format!("{}: {}", x.prop.name, x.outcome.text())).collect();
    assert!(bad.is_empty(), "{bad:?}");
    for x in r.results.iter().filter(|x| x.prop.cover) {
        assert!(x.vcd.as_ref().is_some_and(|p| p.exists()), "{}: no witness trace", x.prop.name);
    }
}

/// The designs the planted bugs are checked on: the default (every
/// property of SPEC §3), `small` (the busy rules of its iterative product
/// and blocking divider) and `fast` (the overlapped load).
fn mutant_designs() -> Vec<(Config, Design)> {
    [config::DEFAULT, config::SMALL, config::FAST].into_iter().map(|c| (c.clone(), Design::for_config(&c))).collect()
}

/// Every property (not cover) of those designs has a planted bug (no tool
/// needed): a property no bug can fail is not evidence.
#[test]
fn every_property_has_a_planted_bug() {
    for (c, d) in mutant_designs() {
        let left = mutants::uncovered(&d);
        assert!(left.is_empty(), "{}: no planted bug for {left:?} (flow/formal/mutants.rs)", c.name);
    }
    // Each bug applies to the designs it is run on (its anchor is found once).
    for (c, d) in mutant_designs() {
        for m in mutants::for_design(&d) {
            let mut x = d.clone();
            (m.edit)(&mut x).unwrap_or_else(|e| panic!("{}: the planted bug for {} does not apply: {e:#}", c.name, m.prop));
        }
    }
}

/// Each planted bug makes its property fail with a counterexample: on the
/// default design every one, on `small` the busy rules', on `fast` the
/// overlapped load's (the properties the default has are planted there).
/// Each model holds its property alone (`Options::helpers` off): the
/// helpers are asserted beside a property, never assumed, so the property
/// is the same without them, and the bug must fail the property itself.
/// With them PDR's search for a counterexample took far longer (the three
/// models with helpers: 439 s under load, `fast`'s `p_overlap_isolated` 378
/// s of it, where it took 26 s alone). `RAYTRI_MUTANT_PROPS=p_a,p_b` runs
/// only those properties' bugs.
/// Two at a time, PDR first like `raytri formal`: it finds each bug's
/// counterexample in seconds where BMC to the same depth took minutes on the
/// two-copy models (`p_noise_ignored` 44 s against 508 s, measured).
#[test]
fn every_planted_bug_fails_its_property() {
    if !tools() {
        return;
    }
    let default_props: Vec<String> = formal::properties(&Design::default_design()).into_iter().map(|p| p.name).collect();
    // RAYTRI_MUTANT_PROPS=p_a,p_b: only those properties' bugs (to re-check a few by hand).
    let only: Option<Vec<String>> = std::env::var("RAYTRI_MUTANT_PROPS").ok().map(|v| v.split(',').map(String::from).collect());
    let mut jobs = vec![];
    for (c, d) in mutant_designs() {
        for m in mutants::for_design(&d) {
            if c.name != "default" && default_props.iter().any(|p| p == m.prop) {
                continue;
            }
            if only.as_ref().is_some_and(|o| !o.iter().any(|p| p == m.prop)) {
                continue;
            }
            let mut x = d.clone();
            (m.edit)(&mut x).unwrap();
            x.name = format!("{} with a planted bug: {}", c.name, m.what);
            jobs.push((format!("mutant-{}-{}", c.name, m.prop), x, m.prop));
        }
    }
    let t = Instant::now();
    let n = jobs.len();
    let jobs = std::sync::Mutex::new(jobs);
    let failures = std::sync::Mutex::new(vec![]);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let Some((name, d, prop)) = jobs.lock().unwrap().pop() else { break };
                let what = d.name.clone();
                let r = run_with(&name, d, vec![], vec![prop.to_string()], false);
                let x = r.get(prop).unwrap_or_else(|| panic!("{prop} not run"));
                match (&x.outcome, &x.failed) {
                    // the property itself (the replay of its trace says so)
                    (Outcome::Failed { .. }, Some(f)) if f == prop => println!("{prop} on {what}: {f} fails"),
                    _ => failures.lock().unwrap().push(format!("{prop} on {what}: {}", x.outcome_text())),
                }
            });
        }
    });
    let failures = failures.into_inner().unwrap();
    assert!(failures.is_empty(), "planted bugs not caught:\n  {}", failures.join("\n  "));
    println!("{n} planted bugs, each caught by its property, in {:.1} s", t.elapsed().as_secs_f64());
}

/// README's "Proofs" section lists every property of the flow, and its
/// figures are the design's (no tool needed).
#[test]
fn readme_proofs_section_is_the_flow() {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let at = readme.find("\n## Proofs\n").expect("README has a Proofs section");
    let sec = &readme[at + 1..];
    let sec = &sec[..sec[3..].find("\n## ").map_or(sec.len(), |i| i + 3)];
    let d = Design::default_design();
    for p in formal::properties(&d) {
        let listed = if p.cover {
            // by name, or by a prefix pattern such as `c_exit_*`
            sec.contains(&format!("`{}`", p.name))
                || p.name.match_indices('_').any(|(i, _)| sec.contains(&format!("`{}*`", &p.name[..=i])))
        } else {
            sec.contains(&format!("| `{}` |", p.name))
        };
        assert!(listed, "README's Proofs section does not list {}", p.name);
    }
    let mut lats: Vec<u32> = d.exits.iter().map(|e| e.latency).collect();
    lats.dedup();
    let lats = lats.iter().map(|l| l.to_string()).collect::<Vec<_>>().join(", ");
    let fpu = d.fpu_latency.iter().map(|l| l.to_string()).collect::<Vec<_>>().join(", ");
    let hit = d.exits.iter().find(|e| e.hit).unwrap().latency;
    for want in [
        format!("after the strobe ({lats})"),
        format!("for every op ({fpu})"),
        format!("at least {} cycles apart", d.div_interval),
        format!("word counter 0‥{}", d.words - 1),
        format!("`pc` 1‥{} in `Run`", d.steps - 1),
        format!("only after {} words", d.words),
        // a hit's witness: the forced reset, the words, the strobe, the latency
        format!("the hit needs\n{}", 1 + d.words + 1 + hit),
    ] {
        assert!(sec.contains(&want), "README's Proofs section lacks `{want}` (the design's figure)");
    }
}
