//! The stream top (SPEC §3a, `ray_triangle_stream`): every preset and lane
//! configurations, natively, against the golden model, under random gaps,
//! stalls and resets, with the AXI4-Stream monitor of `sim/axis.rs`; its
//! latency and initiation interval measured against the figures `raytri
//! info` prints (`raytri_spec::latency::StreamFigures`); the emitted Verilog
//! under Icarus and Verilator, cycle for cycle against the native model.
mod common;

use raytri_golden::model;
use raytri_sim::axis::{self, Plan};
use raytri_sim::rti_cases;
use raytri_spec::config::{self, Config, StreamConfig};
use raytri_spec::latency::StreamFigures;
use raytri_spec::Exit;
use rand::rngs::StdRng;
use rand::SeedableRng;

/// The presets, and lane configurations of the default's core at every W.
fn configurations() -> Vec<Config> {
    let mut v: Vec<Config> = config::PRESETS.to_vec();
    for (words, lanes) in [(1, 3), (3, 2), (5, 1), (15, 2), (15, 8)] {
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
            let plan = Plan { reqs: reqs.clone(), seed: 100 + k as u64, gap, stall, reset };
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
            let plan = Plan { reqs: reqs.clone(), seed: 5, gap: 0.3, stall: 0.5, reset: 0.003 };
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
    // Three builds (each takes a while): the presets' shape, several lanes
    // at one word a beat, two at fifteen; the others replay under Verilator
    // above.
    let picked = configurations().into_iter().filter(|c| ["default", "w1-l3", "w15-l2"].contains(&c.name.as_ref()));
    for cfg in picked {
        let plan = Plan { reqs: reqs.clone(), seed: 9, gap: 0.25, stall: 0.4, reset: 0.002 };
        let native = axis::run_native(&cfg, &plan);
        let v = axis::run_verilated(&cfg, &plan, true).unwrap_or_else(|e| panic!("{}: {e:#}", cfg.name));
        assert!(v.violations.is_empty(), "{}: {}", cfg.name, v.violations.join("\n"));
        assert_eq!(v.results, native.results, "{}: results", cfg.name);
        if let Some(k) = (0..native.cycles.len().max(v.cycles.len())).find(|&k| native.cycles.get(k) != v.cycles.get(k)) {
            panic!("{}: cycle {k} differs:\n  native    {:?}\n  verilator {:?}", cfg.name, native.cycles.get(k), v.cycles.get(k));
        }
    }
}
