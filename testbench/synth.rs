//! The synthesis check CI runs: `raytri synth` on the accelerator (the FPU
//! is inside it, flattened, so a latch or a `check -assert` problem of the
//! FPU shows here; `raytri synth` reports `fpu.v` alone too) with one nextpnr seed, into `target/tmp/` (never the source tree), failing on a
//! regression of any bar: a latch, `check -assert`, more than 44,389 NAND2
//! equivalents, or Fmax on iCE40 HX8K below 25 MHz.
mod common;

use raytri_flow::synth;
use std::path::Path;

/// The design CI synthesizes.
const ACCEL: &str = "ray_triangle_intersection";

#[test]
fn synthesis_meets_the_bars() {
    let test = "synthesis_meets_the_bars";
    if !common::tool_present(test, raytri_flow::synth::require_tool("yosys").map(|_| ())) {
        return;
    }
    if !common::tool_present(test, raytri_flow::synth::require_tool("nextpnr-ice40").map(|_| ())) {
        return;
    }
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("synth");
    let opts = synth::Options {
        out: out.clone(),
        designs: vec![ACCEL.to_string()],
        seeds: vec![1],
        freq_mhz: synth::FMAX_BAR_MHZ,
        jobs: 2,
        config: raytri_spec::config::DEFAULT,
    };
    let report = synth::run(&opts, "testbench/synth.rs (raytri synth --design ray_triangle_intersection --seeds 1)", &synth::Progress::new(false))
        .unwrap_or_else(|e| panic!("the synthesis flow failed: {e:#}"));

    // The accelerator was synthesized, placed and routed.
    assert!(raytri_rtl::emit::all_designs().iter().any(|(n, _)| *n == ACCEL), "{ACCEL} is not a design");
    let got: Vec<String> = report.designs.iter().map(|d| d.name.clone()).collect();
    assert_eq!(got, [ACCEL], "the report must cover the design asked for");
    for d in &report.designs {
        assert_eq!(d.pnr.len(), 1, "{}: nextpnr did not run", d.name);
        assert!(d.nand2 > 0.0 && d.transistors > 0, "{}: no area measured", d.name);
        assert!(d.lc().is_some_and(|(u, _)| u > 0), "{}: no iCE40 logic cell used", d.name);
        println!(
            "{}: {:.0} NAND2 eq., {} latches, iCE40 {:?} LCs, Fmax {:.2} MHz",
            d.name,
            d.nand2,
            d.latches + d.latch_messages,
            d.lc(),
            d.fmax_median().map_or(0.0, |r| r.fmax_mhz)
        );
    }
    // The report files are there and the JSON is the same report.
    let md = std::fs::read_to_string(out.join("report.md")).expect("report.md written");
    assert!(md.contains("## Bars"), "report.md has no Bars section");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).expect("report.json written"))
            .expect("report.json is JSON");
    assert_eq!(json["passed"].as_bool(), Some(report.passed()));

    let failed: Vec<String> = report
        .bars()
        .iter()
        .filter(|b| !b.pass)
        .map(|b| format!("{}: {} {} — measured {:.2}", b.design, b.what, b.limit, b.value))
        .collect();
    assert!(failed.is_empty(), "synthesis bars not met (report: {}):\n  {}", out.join("report.md").display(), failed.join("\n  "));
}

/// A missing tool is a clear error naming the install command.
#[test]
fn missing_tool_is_a_clear_error() {
    let empty = Path::new(env!("CARGO_TARGET_TMPDIR")).join("empty-path");
    std::fs::create_dir_all(&empty).unwrap();
    let out = common::raytri()
        .args(["synth", "--out"])
        .arg(Path::new(env!("CARGO_TARGET_TMPDIR")).join("synth-no-tools"))
        .env("PATH", &empty)
        .output()
        .expect("run raytri");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "raytri synth succeeded without yosys on PATH");
    assert!(
        err.contains("`yosys` is not installed") && err.contains("apt-get install -y yosys"),
        "unclear error without yosys: {err}"
    );
}

/// An unknown --design is rejected with the list of designs.
#[test]
fn unknown_design_is_a_clear_error() {
    if !common::tool_present("unknown_design_is_a_clear_error", raytri_flow::synth::require_tool("yosys").map(|_| ())) {
        return;
    }
    let out = common::raytri()
        .args(["synth", "--seeds", "0", "--design", "nosuch", "--out"])
        .arg(Path::new(env!("CARGO_TARGET_TMPDIR")).join("synth-nosuch"))
        .output()
        .expect("run raytri");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(err.contains("unknown design `nosuch`") && err.contains("fpu"), "unclear error: {err}");
}
