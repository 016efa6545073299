//! The committed copy of the emitted Verilog (`rtl/generated/NAME.v`) is
//! exactly what the generator writes today, with no stale file beside it:
//! users without Rust take those files, reviewers see every hardware
//! change in the diff. The schedule listing beside it
//! (`ray_triangle_intersection.schedule.txt`) likewise, and the latency
//! contracts of the presets (`latencies.tsv`). Refresh with
//! `cargo run --release -- verilog --out rtl/generated`.
use std::path::Path;

const REFRESH: &str = "cargo run --release -- verilog --out rtl/generated";

#[test]
fn committed_verilog_matches_the_generator() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("rtl/generated");
    let designs = raytri_rtl::emit::all_designs();
    assert!(!designs.is_empty(), "all_designs() returned no design");
    let mut problems = Vec::new();
    for (name, text) in &designs {
        let path = dir.join(format!("{name}.v"));
        match std::fs::read_to_string(&path) {
            Err(e) => problems.push(format!("{}: cannot read ({e})", path.display())),
            Ok(committed) if committed != *text => {
                let (mut a, mut b) = (committed.lines(), text.lines());
                let mut line = 1;
                let diff = loop {
                    match (a.next(), b.next()) {
                        (Some(x), Some(y)) if x == y => line += 1,
                        (x, y) => break (x.unwrap_or("<end of file>"), y.unwrap_or("<end of file>")),
                    }
                };
                problems.push(format!(
                    "{}: differs from the generator from line {line}:\n    committed: {}\n    generated: {}",
                    path.display(),
                    diff.0,
                    diff.1
                ));
            }
            Ok(_) => {}
        }
    }
    // The schedule listing beside it, as `raytri info --schedule` prints it.
    let listing = dir.join("ray_triangle_intersection.schedule.txt");
    match std::fs::read_to_string(&listing) {
        Err(e) => problems.push(format!("{}: cannot read ({e})", listing.display())),
        Ok(committed) if committed != raytri_rtl::emit::schedule_listing() => {
            problems.push(format!("{}: differs from the schedule the generator builds", listing.display()))
        }
        Ok(_) => {}
    }
    // The latency contracts beside them, as every preset's schedule gives them.
    let latencies = dir.join("latencies.tsv");
    match std::fs::read_to_string(&latencies) {
        Err(e) => problems.push(format!("{}: cannot read ({e})", latencies.display())),
        Ok(committed) if committed != raytri_rtl::accel::latency::contracts() => {
            let now = raytri_rtl::accel::latency::contracts();
            let moved: Vec<String> = now
                .lines()
                .filter(|l| !committed.lines().any(|c| c == *l))
                .map(|l| format!("    now: {l}"))
                .collect();
            problems.push(format!(
                "{}: a latency moved (the schedules give other numbers):\n{}",
                latencies.display(),
                moved.join("\n")
            ))
        }
        Ok(_) => {}
    }
    let entries = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()));
    for entry in entries {
        let p = entry.expect("directory entry").path();
        let stem = p.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        if p.extension().is_some_and(|e| e == "v") && !designs.iter().any(|(n, _)| *n == stem) {
            problems.push(format!("{}: stale, not a design of all_designs()", p.display()));
        }
    }
    assert!(
        problems.is_empty(),
        "the committed Verilog is out of date:\n  {}\nrefresh it with `{REFRESH}` (and delete stale files), then commit",
        problems.join("\n  ")
    );
}
