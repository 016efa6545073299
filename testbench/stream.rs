//! The stream top (SPEC §3a, `ray_triangle_stream`): every preset and lane
//! configurations, natively, against the golden model, under random gaps,
//! stalls and resets, with the AXI4-Stream monitor of `sim/axis.rs`; its
//! latency and initiation interval measured against the figures `raytri
//! info` prints (`raytri_spec::latency::StreamFigures`); the emitted Verilog
//! under Icarus and Verilator and its gate-level netlist, cycle for cycle
//! against the native model.
mod common;

use raytri_golden::model;
use raytri_sim::axis::{self, Plan};
use raytri_sim::rti_cases;
use raytri_spec::config::{self, Config, StreamConfig};
use raytri_spec::latency::StreamFigures;
use raytri_spec::Exit;
use rand::rngs::StdRng;
use rand::SeedableRng;

/// The presets (`lanes`: six lanes at one word a beat), and lane
/// configurations of the default's core at every W (at 3 and 5 with the
/// lane's request buffer: one, a few and the most lanes).
fn configurations() -> Vec<Config> {
    let mut v: Vec<Config> = config::PRESETS.to_vec();
    for (words, lanes) in [(1, 3), (3, 2), (3, 8), (5, 1), (5, 3), (5, 8), (15, 2), (15, 8)] {
        v.push(Config { name: format!("w{words}-l{lanes}").into(), stream: StreamConfig { words, lanes }, ..config::DEFAULT });
    }
    v
}

/// One request per exit of the algorithm, found in the random mix.
fn one_per_exit() -> Vec<(Exit, raytri_spec::Request)> {
    let mut rng = StdRng::seed_from_u64(7);
    let mix = rti_cases::random_mix(&mut rng, 2000);
    Exit::ALL
        .iter()
        .map(|&e| (e, *mix.iter().find(|w| model::intersect_words(w).exit == e).unwrap_or_else(|| panic!("no {e:?} in the mix"))))
        .collect()
}

#[test]
fn every_configuration_answers_in_order_under_gaps_stalls_and_resets() {
    let mut rng = StdRng::seed_from_u64(19);
    let reqs = rti_cases::random_mix(&mut rng, 60);
    for cfg in configurations() {
        for (k, (gap, stall, reset)) in [(0.0, 0.0, 0.0), (0.3, 0.5, 0.0), (0.2, 0.7, 0.002)].into_iter().enumerate() {
            let plan = Plan { reqs: reqs.clone(), seed: 100 + k as u64, gap, stall, reset, stalled: vec![] };
            let run = axis::run_native(&cfg, &plan);
            assert!(run.violations.is_empty(), "{} plan {k}: {}", cfg.name, run.violations.join("\n"));
            let answered: Vec<usize> = run.results.iter().map(|m| m.req).collect();
            assert_eq!(answered.len() + run.dropped, reqs.len(), "{} plan {k}: answered {} dropped {}", cfg.name, answered.len(), run.dropped);
            assert!(answered.windows(2).all(|p| p[0] < p[1]), "{} plan {k}: out of order {answered:?}", cfg.name);
            if reset == 0.0 {
                assert_eq!(run.dropped, 0);
            } else {
                assert!(run.dropped > 0, "{} plan {k}: the plan reset nothing in flight", cfg.name);
            }
        }
    }
}

#[test]
fn latency_and_interval_are_the_figures() {
    let cases = one_per_exit();
    for cfg in configurations() {
        let f = StreamFigures::new(&cfg, &raytri_rtl::accel::latency_table(&cfg));
        for (exit, w) in &cases {
            let got = axis::measure_latency(&cfg, w).unwrap_or_else(|e| panic!("{} {exit:?}: {e}", cfg.name));
            assert_eq!(got, f.latency.of(*exit) as u64, "{} {exit:?}: measured latency", cfg.name);
        }
        let hit = &cases.iter().find(|(e, _)| *e == Exit::Hit).unwrap().1;
        let n = 1 + cfg.stream.lanes as usize + 4 * cfg.stream.lanes as usize;
        let ii = axis::measure_interval(&cfg, hit, n).unwrap_or_else(|e| panic!("{}: {e}", cfg.name));
        assert!((ii - f.ii).abs() < 1e-9, "{}: measured II {ii}, figure {}", cfg.name, f.ii);
        // Enough lanes at one word a beat: the port's bound, 15 cycles a request.
        if cfg.name == config::LANES.name {
            assert_eq!(ii, 15.0, "the `lanes` preset does not reach the port's bound");
        }
    }
}

/// The cycles in which a beat moved (`s_axis_tvalid` and `s_axis_tready`
/// high, `rst` low).
fn beat_cycles(run: &axis::Run) -> Vec<u64> {
    run.cycles.iter().enumerate().filter(|(_, c)| !c.rst && c.s_tvalid && c.s_tready).map(|(k, _)| k as u64).collect()
}

/// W = 3 and 5 (the lanes' request buffer): on an unbroken stream of hits
/// the first `lanes` requests move a beat a cycle, so they come 15 / W
/// cycles apart (the port's bound, `StreamConfig::beats`); with that many
/// lanes of the default's core the stream is lane-bound, and its II, as
/// `latency_and_interval_are_the_figures` measures it, is the lanes' figure
/// (core + 18) / lanes. The same runs replayed on the emitted Verilog under
/// Icarus (two lanes at W = 3, one at W = 5) and Verilator (two at W = 3) log the
/// same outputs in every cycle, so their beats and results move in the same
/// cycles. About 10 s: the native runs, and an Icarus build of `w5-l1`
/// (`w3-l2`'s builds are the next test's).
#[test]
fn a_free_lane_takes_a_request_every_15_over_w_cycles() {
    use raytri_sim::verilog::{self, Simulator};
    let cases = one_per_exit();
    let hit = cases.iter().find(|(e, _)| *e == Exit::Hit).unwrap().1;
    for cfg in configurations().into_iter().filter(|c| matches!(c.stream.words, 3 | 5)) {
        let lanes = cfg.stream.lanes as usize;
        let beats = cfg.stream.beats() as u64;
        let n = 1 + lanes + 4 * lanes;
        let run = axis::run_native(&cfg, &Plan::unbroken(vec![hit; n]));
        assert!(run.violations.is_empty(), "{}: {}", cfg.name, run.violations.join("\n"));
        assert_eq!(run.results.len(), n, "{}: results", cfg.name);
        // The first `lanes` requests: every beat in the cycle after the one before.
        let moved = beat_cycles(&run);
        let first = &moved[..lanes * beats as usize];
        assert!(first.windows(2).all(|p| p[1] == p[0] + 1), "{}: the first {lanes} requests' beats moved in cycles {first:?}", cfg.name);
        let last: Vec<u64> = run.last_beat[..lanes].iter().map(|c| c.expect("a last beat")).collect();
        assert!(last.windows(2).all(|p| p[1] - p[0] == beats), "{}: last beats in cycles {last:?}, not {beats} apart", cfg.name);
        // Then the lanes bind: request `lanes` waits for lane 0's result.
        let f = StreamFigures::new(&cfg, &raytri_rtl::accel::latency_table(&cfg));
        let core = raytri_rtl::accel::latency_table(&cfg).hit as f64;
        assert_eq!(f.ii, (core + 18.0) / lanes as f64, "{}: the figure is not the lanes' bound", cfg.name);
        assert!(f.ii > beats as f64, "{}: the default's core at {lanes} lanes is lane-bound", cfg.name);
        let ii = axis::measure_interval(&cfg, &hit, n).unwrap_or_else(|e| panic!("{}: {e}", cfg.name));
        assert!((ii - f.ii).abs() < 1e-9, "{}: measured II {ii}, figure {}", cfg.name, f.ii);
        println!("{}: first {lanes} requests {beats} cycles apart; II {ii} (figure {})", cfg.name, f.ii);
        for (sim, name) in [(Simulator::Icarus, "w3-l2"), (Simulator::Verilator, "w3-l2"), (Simulator::Icarus, "w5-l1")] {
            if cfg.name != name || !common::tool_present(sim.name(), verilog::require(sim)) {
                continue;
            }
            let dir = verilog::target_dir().join("stream-runs").join(format!("unbroken-{}-{}", sim.name(), cfg.name));
            let got = axis::replay(sim, &cfg, &run.cycles, &dir).unwrap_or_else(|e| panic!("{} {}: {e:#}", sim.name(), cfg.name));
            assert!(got == axis::log_of(&run.cycles), "{} {}: the Verilog's log differs from the native model's", sim.name(), cfg.name);
        }
    }
}

#[test]
fn the_emitted_verilog_agrees_cycle_for_cycle_under_icarus_and_verilator() {
    use raytri_sim::verilog::{self, Simulator};
    let mut rng = StdRng::seed_from_u64(common::seed(23));
    let reqs = rti_cases::random_mix(&mut rng, 24);
    let picked: Vec<Config> = configurations()
        .into_iter()
        .filter(|c| ["default", "small", "fast", "w1-l3", "w3-l2", "w15-l2"].contains(&c.name.as_ref()))
        .collect();
    assert_eq!(picked.len(), 6);
    for sim in Simulator::ALL {
        if !common::tool_present(sim.name(), verilog::require(sim)) {
            continue;
        }
        for cfg in &picked {
            let plan = Plan { reqs: reqs.clone(), seed: 5, gap: 0.3, stall: 0.5, reset: 0.003, stalled: vec![] };
            let run = axis::run_native(cfg, &plan);
            assert!(run.violations.is_empty(), "{}: {}", cfg.name, run.violations.join("\n"));
            assert!(run.results.len() >= 8, "{}: only {} results", cfg.name, run.results.len());
            let dir = verilog::target_dir().join("stream-runs").join(format!("{}-{}", sim.name(), cfg.name));
            let got = axis::replay(sim, cfg, &run.cycles, &dir).unwrap_or_else(|e| panic!("{} {}: {e:#}", sim.name(), cfg.name));
            let want = axis::log_of(&run.cycles);
            if got != want {
                let line = got.lines().zip(want.lines()).position(|(a, b)| a != b).unwrap_or(0);
                panic!(
                    "{} {}: the Verilog's log differs from the native model's at line {}:\n  {}: {}\n  native: {}",
                    sim.name(),
                    cfg.name,
                    line + 1,
                    sim.name(),
                    got.lines().nth(line).unwrap_or("<end>"),
                    want.lines().nth(line).unwrap_or("<end>")
                );
            }
        }
    }
}

#[test]
fn verilator_in_process_matches_the_native_model_cycle_for_cycle() {
    use raytri_sim::verilog::{self, Simulator};
    if !common::tool_present("verilator", verilog::require(Simulator::Verilator)) {
        return;
    }
    let mut rng = StdRng::seed_from_u64(common::seed(29));
    let reqs = rti_cases::random_mix(&mut rng, 40);
    // Four builds (each takes a while): the presets' shape, several lanes
    // at one word a beat, two with the request buffer at three, two at
    // fifteen; the others replay under Verilator above.
    let picked = configurations().into_iter().filter(|c| ["default", "w1-l3", "w3-l2", "w15-l2"].contains(&c.name.as_ref()));
    for cfg in picked {
        let plan = Plan { reqs: reqs.clone(), seed: 9, gap: 0.25, stall: 0.4, reset: 0.002, stalled: vec![] };
        let native = axis::run_native(&cfg, &plan);
        let v = axis::run_verilated(&cfg, &plan, true).unwrap_or_else(|e| panic!("{}: {e:#}", cfg.name));
        assert!(v.violations.is_empty(), "{}: {}", cfg.name, v.violations.join("\n"));
        assert_eq!(v.results, native.results, "{}: results", cfg.name);
        if let Some(k) = (0..native.cycles.len().max(v.cycles.len())).find(|&k| native.cycles.get(k) != v.cycles.get(k)) {
            panic!("{}: cycle {k} differs:\n  native    {:?}\n  verilator {:?}", cfg.name, native.cycles.get(k), v.cycles.get(k));
        }
    }
}

/// `raytri sim --port stream` answers a vector file as the golden model does,
/// each latency the stream top's for the golden exit; `raytri soak --port
/// stream` finds no mismatch; `raytri render --port stream` draws the golden
/// engine's image byte for byte.
#[test]
fn the_command_line_runs_the_stream_port() {
    use raytri_sim::verilog::{self, Simulator};
    let have_verilator = common::tool_present("verilator", verilog::require(Simulator::Verilator));
    let dir = verilog::target_dir().join("stream-cli").join(std::process::id().to_string());
    std::fs::create_dir_all(&dir).unwrap();
    let mut rng = StdRng::seed_from_u64(common::seed(31));
    let cases = rti_cases::random_mix(&mut rng, 25);
    let file = dir.join("cases.txt");
    let text: Vec<String> = cases.iter().map(|c| c.iter().map(|w| format!("{w:08x}")).collect::<Vec<_>>().join(" ")).collect();
    std::fs::write(&file, text.join("\n") + "\n").unwrap();
    let w15 = dir.join("w15l2.toml");
    std::fs::write(&w15, "[stream]\nwords = 15\nlanes = 2\n").unwrap();
    let sims: &[&str] = if have_verilator { &["native", "verilator"] } else { &["native"] };
    for &sim in sims {
        for cfg_arg in ["default", w15.to_str().unwrap()] {
            let out = common::run_raytri(&["sim", "--port", "stream", "--simulator", sim, "--config", cfg_arg, "--vectors", file.to_str().unwrap()]);
            assert!(out.status.success(), "sim --port stream {sim} {cfg_arg}: {}", String::from_utf8_lossy(&out.stderr));
            let cfg = config::resolve(cfg_arg).unwrap();
            let f = StreamFigures::new(&cfg, &raytri_rtl::accel::latency_table(&cfg));
            let lines: Vec<String> = String::from_utf8(out.stdout).unwrap().lines().map(String::from).collect();
            assert_eq!(lines.len(), cases.len());
            for (line, c) in lines.iter().zip(&cases) {
                let g = model::intersect_words(c);
                let head = format!("{} {:08x} ", g.collision() as u8, g.data_o);
                assert!(line.starts_with(&head), "{sim} {cfg_arg}: `{line}`, golden `{head}…`");
                let lat: u32 = line[head.len()..].trim().parse().unwrap();
                // One lane: exactly the exit's latency; two: never sooner
                // (a result may wait behind the one before it).
                if cfg.stream.lanes == 1 {
                    assert_eq!(lat, f.latency.of(g.exit), "{sim} {cfg_arg}: {line}");
                } else {
                    assert!(lat >= f.latency.of(g.exit), "{sim} {cfg_arg}: {line}");
                }
            }
        }
    }
    if !have_verilator {
        return;
    }
    let out = common::run_raytri(&["soak", "--port", "stream", "--transactions", "3000", "--chunk", "1000", "--config", w15.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success() && text.contains("mismatches: 0"), "soak --port stream: {text}\n{}", String::from_utf8_lossy(&out.stderr));
    let golden = dir.join("golden.png");
    let stream = dir.join("stream.png");
    for (engine, port, png) in [("golden", None, &golden), ("verilator", Some("stream"), &stream)] {
        let mut args = vec!["render", "--scene", "cube", "--width", "48", "--height", "36", "--quiet", "--engine", engine, "--config", w15.to_str().unwrap(), "--out", png.to_str().unwrap()];
        if let Some(p) = port {
            args.extend(["--port", p]);
        }
        let out = common::run_raytri(&args);
        assert!(out.status.success(), "render {engine}: {}", String::from_utf8_lossy(&out.stderr));
    }
    assert!(std::fs::read(&golden).unwrap() == std::fs::read(&stream).unwrap(), "the stream top's render differs from the golden engine's");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_gate_level_netlist_agrees_cycle_for_cycle() {
    if !common::tool_present("the netlist back end", raytri_sim::netlist::available()) {
        return;
    }
    let mut rng = StdRng::seed_from_u64(common::seed(37));
    let reqs = rti_cases::random_mix(&mut rng, 20);
    let cfg = config::DEFAULT;
    let plan = Plan { reqs, seed: 11, gap: 0.3, stall: 0.5, reset: 0.003, stalled: vec![] };
    let run = axis::run_native(&cfg, &plan);
    assert!(run.violations.is_empty(), "{}", run.violations.join("\n"));
    assert!(run.results.len() >= 8, "only {} results", run.results.len());
    let dir = raytri_sim::verilog::target_dir().join("stream-runs").join(format!("netlist-{}", std::process::id()));
    let got = axis::replay_netlist(&cfg, &run.cycles, &dir).unwrap_or_else(|e| panic!("netlist: {e:#}"));
    let want = axis::log_of(&run.cycles);
    let line = got.lines().zip(want.lines()).position(|(a, b)| a != b);
    assert!(
        got == want,
        "the netlist's log differs from the native model's at line {}:\n  netlist: {}\n  native:  {}",
        line.map_or(0, |l| l + 1),
        line.and_then(|l| got.lines().nth(l)).unwrap_or("<end>"),
        line.and_then(|l| want.lines().nth(l)).unwrap_or("<end>")
    );
    let _ = std::fs::remove_dir_all(&dir);
}
