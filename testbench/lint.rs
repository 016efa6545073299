//! Verilator `--lint-only -Wall` on every emitted design: clean, with the
//! waivers of `synth/lint.vlt` (each with its reason) and no others.
mod common;

use std::path::Path;
use std::process::Command;

fn waivers() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("synth/lint.vlt")
}

#[test]
fn verilator_lint_is_clean() {
    if !common::tool_present("verilator_lint_is_clean", raytri::synth::require_tool("verilator").map(|_| ())) {
        return;
    }
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("lint");
    std::fs::create_dir_all(&dir).unwrap();
    let mut failures = Vec::new();
    // Every preset's designs (the default's under their own names).
    for cfg in raytri::config::PRESETS {
        // waits for Fpu::new (see `common::fpu_pending`)
        if let Some(why) = common::fpu_pending(&cfg) {
            println!("SKIPPED lint of preset {}: {why}", cfg.name);
            continue;
        }
        let designs = raytri::rtl::emit::all_designs_for(&cfg);
        assert!(!designs.is_empty(), "all_designs_for({}) returned no design", cfg.name);
        lint(&dir, &cfg, &designs, &mut failures);
    }
    assert!(
        failures.is_empty(),
        "Verilator lint is not clean (fix the RTL, or add a waiver with its reason to synth/lint.vlt):\n{}",
        failures.join("\n")
    );
}

/// Lints `designs` of configuration `cfg` in `dir`; records what is not clean.
fn lint(dir: &Path, cfg: &raytri::config::Config, designs: &[(&str, String)], failures: &mut Vec<String>) {
    let sub = if *cfg == raytri::config::DEFAULT { dir.to_path_buf() } else { dir.join(cfg.name) };
    std::fs::create_dir_all(&sub).unwrap();
    for (name, text) in designs {
        let v = sub.join(format!("{name}.v"));
        std::fs::write(&v, text).unwrap();
        let out = Command::new("verilator")
            .args(["--lint-only", "-Wall"])
            .arg(waivers())
            .args(["--top-module", name])
            .arg(&v)
            .output()
            .expect("run verilator");
        let msg = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        if !out.status.success() || msg.contains("%Warning") || msg.contains("%Error") {
            failures.push(format!(
                "{name} ({}): `verilator --lint-only -Wall {} --top-module {name} {}`:\n{msg}",
                out.status,
                waivers().display(),
                v.display()
            ));
        } else {
            eprintln!("lint: {name} ({}): clean", cfg.name);
        }
    }
}

/// Every `lint_off` of the waiver file sits under a comment giving its reason.
#[test]
fn every_waiver_has_a_reason() {
    let text = std::fs::read_to_string(waivers()).unwrap();
    let mut reason = false;
    let mut count = 0;
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.starts_with("//") {
            reason = true;
        } else if l.starts_with("lint_off") {
            count += 1;
            assert!(reason, "synth/lint.vlt line {}: waiver without a reason comment above it: {l}", i + 1);
        } else if l.is_empty() {
            reason = false;
        }
    }
    assert!(count > 0, "synth/lint.vlt has no waiver; then pass no file rather than an empty one");
}

/// The accelerator's testbenches are lint-clean too, with no waiver of their
/// own (those of `synth/lint.vlt` name only the design files), with and
/// without tracing. (The FPU's testbench: `testbench/fpu.rs`.)
#[test]
fn accelerator_testbenches_lint_clean() {
    if !common::tool_present("accelerator_testbenches_lint_clean", raytri::synth::require_tool("verilator").map(|_| ())) {
        return;
    }
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("lint-tb");
    std::fs::create_dir_all(&dir).unwrap();
    let design = dir.join("ray_triangle_intersection.v");
    std::fs::write(&design, raytri::rtl::emit::accelerator_verilog()).unwrap();
    let benches = [
        ("rti_tb", raytri::sim::rti_driver::RTI_TB),
        ("rti_req_tb", raytri::sim::rti_requests::RTI_REQ_TB),
    ];
    for (top, text) in benches {
        let tb = dir.join(format!("{top}.v"));
        std::fs::write(&tb, text).unwrap();
        for defines in [&[][..], &["-DTB_TRACE"][..]] {
            let out = Command::new("verilator")
                .args(["--lint-only", "-Wall", "--timing", "--top-module", top])
                .args(defines)
                .arg(waivers())
                .arg(&tb)
                .arg(&design)
                .output()
                .expect("run verilator");
            let msg = String::from_utf8_lossy(&out.stderr);
            assert!(out.status.success() && !msg.contains("%Warning"), "verilator -Wall {defines:?} on {top}.v:\n{msg}");
        }
        eprintln!("lint: {top}: clean");
    }
}
