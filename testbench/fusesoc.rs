//! The FuseSoC core of the generated Verilog (`rtl/generated/raytri.core`):
//! `fusesoc` (PyPI; `./test.sh` installs it in a venv) with `--cores-root
//! rtl/generated`, offline (a private configuration directory, no library):
//! the lint targets are clean, both simulation targets answer a vector file
//! exactly as the golden model does, and the board target sets up. And the
//! committed board-top Verilog the board target uses is the generator's.

mod common;

use raytri_golden::model;
use raytri_spec::vectors::OutputLine;
use rand::SeedableRng;
use std::path::{Path, PathBuf};
use std::process::Command;

const CORE: &str = "raytri:accel:ray_triangle_intersection";

fn generated() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("rtl/generated")
}

fn fusesoc_present() -> bool {
    common::tool_present("fusesoc", raytri_tools::require("fusesoc").map(|_| ()))
}

fn fusesoc(work: &Path, args: &[&str]) -> String {
    let out = Command::new(raytri_tools::require("fusesoc").expect("fusesoc"))
        .arg("--cores-root")
        .arg(generated())
        .args(args)
        .current_dir(work)
        // Offline: no user configuration, so no library to fetch.
        .env("XDG_CONFIG_HOME", work.join("config"))
        .env("XDG_DATA_HOME", work.join("data"))
        .env("XDG_CACHE_HOME", work.join("cache"))
        .output()
        .expect("run fusesoc");
    let text = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(out.status.success(), "fusesoc {}: failed:\n{text}", args.join(" "));
    text
}

#[test]
fn the_fusesoc_core_lints_simulates_and_sets_up_the_board() {
    if !fusesoc_present() {
        return;
    }
    let work = raytri_sim::verilog::target_dir().join("fusesoc-test").join(std::process::id().to_string());
    let _ = std::fs::remove_dir_all(&work);
    std::fs::create_dir_all(&work).unwrap();
    let info = fusesoc(&work, &["core-info", CORE]);
    for t in ["lint", "lint_fpu", "lint_stream", "sim_icarus", "sim_verilator", "board"] {
        assert!(info.contains(&format!("\n{t} ")), "target {t} missing:\n{info}");
    }
    for t in ["lint", "lint_fpu", "lint_stream"] {
        if common::tool_present("verilator", raytri_sim::verilog::require(raytri_sim::verilog::Simulator::Verilator)) {
            fusesoc(&work, &["run", "--target", t, CORE]);
        }
    }
    let mut rng = rand::rngs::StdRng::seed_from_u64(common::seed(3));
    let cases = raytri_sim::rti_cases::random_mix(&mut rng, 40);
    let vec = work.join("vectors.txt");
    let lines: Vec<String> = cases.iter().map(|c| c.iter().map(|w| format!("{w:08x}")).collect::<Vec<_>>().join(" ")).collect();
    std::fs::write(&vec, lines.join("\n") + "\n").unwrap();
    let want: Vec<String> = cases
        .iter()
        .map(|c| {
            let g = model::intersect_words(c);
            OutputLine { collision: g.collision(), data_o: g.data_o, latency: raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, g.exit) }.to_string()
        })
        .collect();
    for sim in raytri_sim::verilog::Simulator::ALL {
        if !common::tool_present(sim.name(), raytri_sim::verilog::require(sim)) {
            continue;
        }
        let out = work.join(format!("answers-{}.txt", sim.name()));
        let target = format!("sim_{}", sim.name());
        fusesoc(
            &work,
            &["run", "--target", &target, CORE, &format!("--vectors={}", vec.display()), &format!("--out={}", out.display())],
        );
        let got = std::fs::read_to_string(&out).unwrap_or_else(|e| panic!("{target} wrote no answers: {e}"));
        assert_eq!(got.lines().collect::<Vec<_>>(), want, "fusesoc {target}: answers vs the golden model");
        println!("fusesoc {target}: {} answers = golden", want.len());
    }
    let setup = fusesoc(&work, &["run", "--setup", "--target", "board", CORE]);
    let dir = work.join("build/raytri_accel_ray_triangle_intersection_0.1.0/board-icestorm");
    assert!(dir.join("Makefile").is_file(), "board target set up no Makefile in {}:\n{setup}", dir.display());
    println!("fusesoc: core-info, lint, lint_fpu, lint_stream, sim_icarus, sim_verilator, board (setup) all ran");
}

/// The board top's committed Verilog (the core's board target) is what
/// the generator writes.
#[test]
fn the_committed_board_verilog_matches_the_generator() {
    use raytri_rtl::board;
    let link = board::LinkConfig::for_baud(board::BOARD_CLOCK_HZ, board::DEFAULT_BAUD).unwrap();
    let path = generated().join("board").join(format!("{}.v", board::board_top::MODULE));
    let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        committed == board::board_verilog(&link),
        "{} is out of date: refresh it with `cargo run --release -- verilog --board --out rtl/generated/board`",
        path.display()
    );
}
