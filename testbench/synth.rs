//! The synthesis check CI runs: `raytri synth` on the accelerator (the FPU
//! is inside it, flattened, so a latch or a `check -assert` problem of the
//! FPU shows here; `raytri synth` reports `fpu.v` alone too) with one nextpnr seed, into `target/tmp/` (never the source tree), failing on a
//! regression of any bar: a latch, `check -assert`, more than 44,389 NAND2
//! equivalents, or Fmax on iCE40 HX8K below 25 MHz; and the same flow on an
//! ECP5 (`--target ecp5-25f`), whose report must name its DSP blocks.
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
        target: synth::Target::default(),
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
    // The registers slower than the constraint (nextpnr's detailed timing):
    // none when it is met; read again with a period a fifth of the
    // critical path's, they are the slowest first, the worst no later than
    // the critical path's end.
    let run = report.designs[0].fmax_median().expect("a median run");
    assert!(run.fmax_mhz >= opts.freq_mhz, "Fmax {} below the constraint", run.fmax_mhz);
    assert!(run.over_constraint.is_empty(), "{:?} over a met constraint", run.over_constraint);
    assert!(md.contains(&format!("meets the {} MHz constraint", opts.freq_mhz)), "report.md does not say the constraint is met");
    let pnr_json = out.join(ACCEL).join("nextpnr_seed1.json");
    let strict = synth::parse_pnr(&pnr_json, 1, "", synth::Family::Ice40, Some(run.path_ns / 5.0)).expect("the detailed timing report");
    let over = &strict.over_constraint;
    assert!(over.len() > 3, "only {over:?} slower than a fifth of the critical path");
    assert!(over.windows(2).all(|w| w[0].1 >= w[1].1), "not slowest first: {over:?}");
    assert!(over[0].1 <= run.path_ns + 1e-6 && over[0].1 > run.path_ns / 2.0, "worst arrival {} against the critical path's {} ns", over[0].1, run.path_ns);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).expect("report.json written"))
            .expect("report.json is JSON");
    assert_eq!(json["passed"].as_bool(), Some(report.passed()));
    // The default target's figures are under `ice40`, as always, and no other.
    assert!(json["designs"][0]["ice40"]["runs"].is_array(), "report.json has no ice40 figures");
    assert!(json["designs"][0].get("ecp5").is_none(), "an iCE40 report.json has ECP5 figures");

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

/// `raytri synth --target ecp5-25f --seeds 0` on the accelerator (the
/// mapping, no place and route): the ECP5 report (JSON and Markdown) has
/// every resource Yosys mapped, the DSP blocks of every product adding up
/// to the netlist's MULT18X18D cells, and the version of the ECP5 Yosys.
/// The post-route half of an ECP5 report (nextpnr's cells used of the
/// device's, the Fmax of each seed) is what `testbench/explore.rs` reads
/// from its ecp5-25f run of the same design (`explore_gives_every_target_…`)
/// and `testbench/board/ulx3s.rs` from the ULX3S build: one place and
/// route of it here too would cost CI about 100 s for nothing new.
#[test]
fn ecp5_synthesis_reports_dsps_and_fmax() {
    let test = "ecp5_synthesis_reports_dsps_and_fmax";
    let target = synth::Target::Ecp5_25f;
    for tool in ["yosys", target.yosys(), target.nextpnr()] {
        if !common::tool_present(test, synth::require_tool(tool).map(|_| ())) {
            return;
        }
    }
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("synth-ecp5-25f");
    let _ = std::fs::remove_dir_all(&out);
    let run = common::raytri()
        .args(["synth", "--target", target.name(), "--seeds", "0", "--design", ACCEL, "--out"])
        .arg(&out)
        .output()
        .expect("run raytri synth");
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(run.status.success(), "raytri synth --target {target} failed:\n{stdout}\n{}", String::from_utf8_lossy(&run.stderr));
    print!("{stdout}");

    let report = synth::json::Report::read(&out.join("report.json")).expect("report.json of this version");
    assert!(report.passed, "bars not met: {:?}", report.bars.iter().filter(|b| !b.pass).collect::<Vec<_>>());
    let d = report.design(ACCEL).expect("the accelerator is in the report");
    assert!(d.ice40.is_none(), "an ECP5 report has iCE40 figures");
    let e = d.ecp5.as_ref().expect("the report has ECP5 figures");
    assert_eq!(e.target().expect("a known target"), target);
    assert_eq!((e.device.as_str(), e.package.as_str()), (target.device(), target.package()));

    // Every resource is there, counted by Yosys; no nextpnr run, so none
    // claims a count of the device's.
    let res = e.resources.as_ref().expect("ECP5 resources");
    let get = |what: &str| res.iter().find(|r| r.what == what).unwrap_or_else(|| panic!("no {what} in {res:?}"));
    let (lut, ff, dsp) = (get("LUT4s"), get("flip-flops"), get("DSP blocks"));
    for r in [lut, ff, dsp] {
        assert!(r.yosys > 0, "{} not counted: {r:?}", r.what);
    }
    for what in ["block RAMs", "carry cells", "distributed RAMs"] {
        get(what);
    }
    assert!(res.iter().all(|r| r.used.is_none() && r.available.is_none()), "device counts without a nextpnr run: {res:?}");

    // The products: every `*` of the Verilog, their blocks adding up.
    let products = e.products.as_ref().expect("ECP5 products");
    assert!(!products.is_empty(), "no product found");
    for p in products {
        assert!(p.verilog.contains('*') && p.line.starts_with(&format!("{ACCEL}.v:")), "not a product: {p:?}");
    }
    let blocks: u64 = products.iter().map(|p| p.dsp_blocks).sum();
    assert_eq!(e.dsp_blocks_unattributed, Some(0), "DSP blocks of no product");
    assert_eq!(blocks, dsp.yosys, "the products' DSP blocks do not add up to the netlist's");
    assert_eq!(e.yosys_cells_by_type.get("MULT18X18D").copied(), Some(blocks));

    // No place and route, so no Fmax; the tools that made it.
    assert!(e.runs.is_empty() && e.fmax_median_mhz.is_none(), "an Fmax without a nextpnr run: {:?}", e.runs);
    let version = |name: &str| report.tools.iter().find(|t| t.name == name).map(|t| t.version.clone()).unwrap_or_default();
    assert!(version(target.yosys()).starts_with("Yosys "), "tools: {:?}", report.tools);

    // The Markdown is the same report; the command prints the figures.
    let md = std::fs::read_to_string(out.join("report.md")).expect("report.md written");
    for want in ["### ECP5 LFE5U-25F CABGA381", "| DSP blocks | MULT18X18D |"] {
        assert!(md.contains(want), "report.md lacks {want:?}");
    }
    for p in products {
        assert!(md.contains(&format!("| `{}` | {} |", p.verilog, p.dsp_blocks)), "report.md lacks product {p:?}");
    }
    assert!(stdout.contains(&format!("DSP blocks {blocks} (Yosys)")) && stdout.contains("Fmax not run"), "{stdout}");
    for p in products {
        assert!(stdout.contains(&format!("`{}`", p.verilog)), "the command does not print product {p:?}");
    }
}

/// An unknown --target is rejected with the list of targets.
#[test]
fn unknown_target_is_a_clear_error() {
    let out = common::run_raytri(&["synth", "--target", "ecp5-45f", "--out", "/nonexistent/never-written"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    let all: Vec<&str> = raytri_flow::synth::Target::ALL.iter().map(|t| t.name()).collect();
    assert!(err.contains("unknown target `ecp5-45f`") && err.contains(&all.join(", ")), "unclear error: {err}");
}
