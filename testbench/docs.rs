//! The README's figures are the project's own: its results block is the
//! summary `raytri report` wrote into `docs/results.md`, and its latency
//! tables are the design's (the cycle model and the FPU header's table).
use std::path::Path;

fn read(p: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(p)).unwrap_or_else(|e| panic!("{p}: {e}"))
}

#[test]
fn readme_results_block_is_the_report_summary() {
    let readme = read("README.md");
    let page = read("docs/results.md");
    let want = raytri::figures::readme_block(&page, "docs/results.md").expect("docs/results.md has a summary");
    assert!(
        readme.contains(&want),
        "README.md's results block differs from docs/results.md's summary; refresh both with \
         `cargo run --release -- report --out docs --synth-report target/synth/report.json --readme README.md`\n\
         expected block:\n{want}"
    );
}

#[test]
fn readme_latency_tables_are_the_design_ones() {
    use raytri_golden::model::Exit;
    let readme = read("README.md");
    let rows = [
        ("| `a` in (−ε, ε): parallel |", Exit::Parallel),
        ("| `u < 0 or u > 1` |", Exit::U),
        ("| `v < 0 or u + v > 1` |", Exit::V),
        ("| `t > ε` false |", Exit::T),
        ("| hit |", Exit::Hit),
    ];
    for (start, e) in rows {
        let line = readme.lines().find(|l| l.starts_with(start)).unwrap_or_else(|| panic!("README row {start}"));
        let lat: u32 = line.split('|').nth(2).unwrap().trim().parse().unwrap();
        assert_eq!(lat, raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, e), "README latency of exit {e}: {line}");
    }
    let (s, _) = raytri_rtl::accel::default_schedule();
    assert!(
        readme.contains(&format!("{}-word register file", s.regs_used)),
        "README's register-file size is not the schedule's ({} words)",
        s.regs_used
    );
    let fpu = raytri_spec::config::DEFAULT.fpu;
    assert!(
        readme.contains(&format!("divisions are {}\ncycles apart", fpu.div_interval()))
            || readme.contains(&format!("divisions are {} cycles apart", fpu.div_interval())),
        "README's division interval is not the FPU's"
    );
    for (code, &l) in fpu.latencies().iter().enumerate().take(5) {
        let line = readme
            .lines()
            .find(|x| x.starts_with(&format!("| {code} |")))
            .unwrap_or_else(|| panic!("README FPU row for op {code}"));
        let lat: u32 = line.split('|').nth(3).unwrap().trim().parse().unwrap();
        assert_eq!(lat, l, "README latency of FPU op {code}: {line}");
    }
}

/// The results page's synthesis figures are of the design as it is now:
/// the fingerprints of the Verilog it synthesized equal today's emission.
#[test]
fn results_page_is_of_the_current_design() {
    let page = read("docs/results.md");
    let line = page
        .lines()
        .find(|l| l.starts_with("- Synthesized Verilog (FNV-1a 64 of each file): "))
        .expect("docs/results.md names the Verilog it synthesized");
    for (name, text) in raytri_rtl::emit::all_designs() {
        let h = raytri_flow::synth::design_hash(&text);
        assert!(
            line.contains(&format!("`{name}` {h}")),
            "docs/results.md is of another version of {name}.v (now {h}): {line}\n\
             remake it: `cargo run --release -- synth --out target/synth && cargo run --release -- report \
             --out docs --synth-report target/synth/report.json --readme README.md`"
        );
    }
    let lat = raytri_rtl::accel::latency_table(&raytri_spec::config::DEFAULT);
    let row = format!("parallel {}, u {}, v {}, t {}, hit {}", lat.parallel, lat.u, lat.v, lat.t, lat.hit);
    assert!(page.contains(&row), "docs/results.md's latencies are not the cycle model's ({row})");
}

