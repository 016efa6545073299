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
    // Every design the page synthesized is today's; the serial top and the
    // FPU must be among them. A design the page does not name (the stream
    // top, until the page is remade) has no figure on it, stale or not.
    for name in ["ray_triangle_intersection", "fpu"] {
        assert!(line.contains(&format!("`{name}` ")), "docs/results.md has no synthesis of {name}.v: {line}");
    }
    for (name, text) in raytri_rtl::emit::all_designs() {
        if !line.contains(&format!("`{name}` ")) {
            continue;
        }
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


/// The measured rows of the design-space tables in docs/results.json (the
/// JSON the results page is made from), each checked against `today`, the
/// hash of what the generator emits for the row's configuration: how many
/// rows were checked, and the stale ones. A row carries its configuration
/// (`design`); a row of an older table, without it, names a preset.
fn explore_rows_against(today: impl Fn(&raytri_spec::config::Config) -> String) -> (usize, Vec<String>) {
    let page: serde_json::Value = serde_json::from_str(&read("docs/results.json")).expect("docs/results.json is JSON");
    let steps = page["steps"].as_array().expect("docs/results.json has steps");
    let tables: Vec<&serde_json::Value> = steps
        .iter()
        .filter(|s| s["command"].as_str().is_some_and(|c| c.starts_with("raytri explore")))
        .map(|s| &s["json"])
        .collect();
    assert!(!tables.is_empty(), "docs/results.json has no design-space table (its explore step)");
    let (mut checked, mut stale) = (0, Vec::new());
    for t in tables {
        for row in t["rows"].as_array().expect("the explore table has rows") {
            let name = row["config"].as_str().expect("a row names its configuration");
            if row["outcome"]["status"] != "measured" {
                continue;
            }
            let cfg: raytri_spec::config::Config = match row.get("design") {
                Some(d) => serde_json::from_value(d.clone()).unwrap_or_else(|e| panic!("row `{name}`: its design: {e}")),
                None => raytri_spec::config::preset(name)
                    .unwrap_or_else(|e| panic!("row `{name}` carries no design and names no preset: {e:#}")),
            };
            let had = row["outcome"]["verilog_fnv1a64"].as_str().expect("a measured row has verilog_fnv1a64");
            let now = today(&cfg);
            if had != now {
                stale.push(format!("`{name}`: synthesized {had}, the generator emits {now}"));
            }
            checked += 1;
        }
    }
    assert!(checked > 0, "no measured explore row on the results page");
    (checked, stale)
}

/// Every explore row on the results page synthesized the Verilog the
/// generator emits today for its configuration; every stale row is listed.
#[test]
fn results_page_explore_rows_are_of_todays_design() {
    let today = |c: &raytri_spec::config::Config| {
        raytri::figures::explore::verilog_hash_today(c).unwrap_or_else(|e| panic!("{}: {e:#}", c.name))
    };
    let (checked, stale) = explore_rows_against(today);
    assert!(
        stale.is_empty(),
        "{} of {checked} explore row(s) of docs/results.json are of another design than today's:\n  {}\nremake them: \
         `cargo run --release -- explore --seeds 3 --out target/explore` and `raytri report … --explore-json \
         target/explore/explore.json`",
        stale.len(),
        stale.join("\n  ")
    );
    println!("{checked} explore row(s) of docs/results.json are of today's design");
}

/// The check above can fail: with the RTL changed (here: one comment line
/// added to each configuration's emission) every explore row is stale.
#[test]
fn a_changed_rtl_makes_every_explore_row_stale() {
    let changed = |c: &raytri_spec::config::Config| {
        let v = raytri::figures::explore::emit_verilog(c).unwrap_or_else(|e| panic!("{}: {e:#}", c.name));
        raytri_flow::synth::design_hash(&(v + "// changed\n"))
    };
    let (checked, stale) = explore_rows_against(changed);
    assert_eq!(stale.len(), checked, "a changed RTL left explore rows unnoticed: {stale:?}");
}
