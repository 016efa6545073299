//! Verilator `--lint-only -Wall` on every emitted design and every Verilog
//! testbench around it, with and without tracing: clean, with the waivers of
//! `synth/lint.vlt` (each with its reason) and no others. The one lint test
//! of the project (`raytri_sim::verilog::lint` runs it).
mod common;

use raytri_rtl::board;
use raytri_sim::verilog::{self, Bench, Simulator};
use raytri_sim::{fpu_bench, rti_driver, rti_requests, uart_line};
use std::path::Path;

/// Clocks per UART bit of the board designs linted (any legal value).
const CPB: u32 = 12;

/// Each design alone, with the project's waivers.
fn designs() -> Vec<Bench> {
    let waivers = verilog::lint_waivers();
    let mut out: Vec<Bench> = Vec::new();
    // Every preset's designs (the default's under their own names).
    for cfg in raytri_spec::config::PRESETS {
        for (name, text) in raytri_rtl::emit::all_designs_for(&cfg) {
            let tag = if cfg == raytri_spec::config::DEFAULT { String::new() } else { format!("-{}", cfg.name) };
            out.push(Bench {
                name: format!("{name}{tag}"),
                top: name.into(),
                sources: vec![(format!("{name}.v"), text)],
                verilator_config: vec![waivers.clone()],
                ..Bench::default()
            });
        }
    }
    // The stream top of lane configurations (one lane is the presets').
    for (words, lanes) in [(15, 2), (3, 3)] {
        let cfg = raytri_spec::config::Config {
            name: format!("w{words}-l{lanes}").into(),
            stream: raytri_spec::config::StreamConfig { words, lanes },
            ..raytri_spec::config::DEFAULT
        };
        out.push(Bench {
            name: format!("ray_triangle_stream-{}", cfg.name),
            top: "ray_triangle_stream".into(),
            sources: vec![("ray_triangle_stream.v".into(), raytri_rtl::emit::stream_verilog_for(&cfg))],
            verilator_config: vec![waivers.clone()],
            ..Bench::default()
        });
    }
    // The board top and the loopback fixture, under the board files' waivers.
    for (module, text) in [
        (board::board_top::MODULE, board::board_verilog(&board::LinkConfig::new(CPB))),
        (board::LOOPBACK_MODULE, board::loopback_verilog(CPB)),
    ] {
        let file = format!("{module}.v");
        out.push(Bench {
            name: module.into(),
            top: module.into(),
            sources: vec![(file.clone(), text)],
            verilator_config: vec![("lint.vlt".into(), uart_line::waivers(&file))],
            ..Bench::default()
        });
    }
    out
}

/// Every testbench with the design it drives, untraced and traced.
fn testbenches() -> Vec<Bench> {
    let mut out = Vec::new();
    out.push(raytri_sim::axis::bench(&raytri_spec::config::DEFAULT));
    for trace in [false, true] {
        out.push(fpu_bench::fpu_bench(raytri_spec::config::DEFAULT.fpu, trace));
        out.push(rti_driver::bench(&raytri_spec::config::DEFAULT, trace));
        out.push(rti_requests::bench(&raytri_spec::config::DEFAULT, trace));
        out.push(uart_line::bench(
            board::board_top::MODULE,
            board::board_verilog(&board::LinkConfig::new(CPB)),
            trace,
        ));
        out.push(uart_line::bench(board::LOOPBACK_MODULE, board::loopback_verilog(CPB), trace));
    }
    out
}

#[test]
fn every_design_and_testbench_is_lint_clean() {
    if !common::tool_present("verilator lint", verilog::require(Simulator::Verilator)) {
        return;
    }
    let root = Path::new(env!("CARGO_TARGET_TMPDIR")).join("lint");
    let benches: Vec<Bench> = designs().into_iter().chain(testbenches()).collect();
    assert!(benches.len() >= 4 + 10, "only {} benches to lint", benches.len());
    let mut failures = Vec::new();
    for b in &benches {
        let dir = root.join(format!("{}{}", b.name, if b.trace { "-trace" } else { "" }));
        match verilog::lint(b, &dir) {
            Ok(cmd) => println!("lint: {} ({}): clean: {cmd}", b.top, if b.trace { "TB_TRACE" } else { "untraced" }),
            Err(e) => failures.push(format!("{e:#}")),
        }
    }
    assert!(
        failures.is_empty(),
        "Verilator lint is not clean (fix the RTL or the testbench, or add a waiver with its reason to synth/lint.vlt):\n{}",
        failures.join("\n")
    );
    println!("lint: {} designs and testbenches clean under verilator --lint-only -Wall", benches.len());
}

/// The check can fail: a testbench that reads an undriven signal warns.
#[test]
fn lint_flags_a_planted_warning() {
    if !common::tool_present("verilator lint", verilog::require(Simulator::Verilator)) {
        return;
    }
    let b = Bench {
        name: "planted".into(),
        top: "planted".into(),
        sources: vec![("planted.v".into(), "module planted(output [3:0] y);\n    wire [7:0] w;\n    assign y = w;\nendmodule\n".into())],
        ..Bench::default()
    };
    let err = verilog::lint(&b, &Path::new(env!("CARGO_TARGET_TMPDIR")).join("lint-planted")).unwrap_err();
    assert!(format!("{err:#}").contains("%Warning"), "{err:#}");
}

/// Every `lint_off` of a waiver file sits under a comment giving its reason:
/// the project's `synth/lint.vlt` and the board files' version of it.
#[test]
fn every_waiver_has_a_reason() {
    let files = [
        ("synth/lint.vlt".to_string(), verilog::VERILATOR_WAIVERS.to_string()),
        ("uart_line::waivers".to_string(), uart_line::waivers(&format!("{}.v", board::board_top::MODULE))),
    ];
    for (name, text) in files {
        let mut reason = false;
        let mut count = 0;
        for (i, line) in text.lines().enumerate() {
            let l = line.trim();
            if l.starts_with("//") {
                reason = true;
            } else if l.starts_with("lint_off") {
                count += 1;
                assert!(reason, "{name} line {}: waiver without a reason comment above it: {l}", i + 1);
            } else if l.is_empty() {
                reason = false;
            }
        }
        assert!(count > 0, "{name} has no waiver; then pass no file rather than an empty one");
        println!("lint: {name}: {count} waivers, each with its reason");
    }
}
