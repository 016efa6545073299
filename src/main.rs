//! `raytri` — command line. One subcommand per job; each lives in `src/cli/`.
use clap::{Parser, Subcommand};

mod cli;

#[derive(Parser)]
#[command(
    name = "raytri",
    version,
    about = "RTL generator and verification harness for a ray–triangle intersection accelerator",
    long_about = "raytri describes a Möller–Trumbore ray–triangle intersection unit with one shared \
IEEE-754 binary32 FPU in Rust-HDL, simulates it natively, emits synthesizable Verilog, and checks \
it bit for bit against an independent golden model."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The main job on a built-in default: Verilog, one transaction checked in every simulator, the default scene
    Demo(cli::demo::Args),
    /// Write the synthesizable Verilog: DIR/ray_triangle_intersection.v and DIR/fpu.v
    Verilog(cli::verilog::Args),
    /// Run vectors through the cycle-accurate simulation (no vectors: a built-in case, VCD and SVG)
    Sim(cli::sim::Args),
    /// Soak the accelerator: millions of random transactions through Verilator, checked bit by bit
    Soak(cli::soak::Args),
    /// Run a vector file through the golden model: one `<collision> <data_o> <latency>` line per case
    Golden(cli::golden::Args),
    /// Render a scene with every ray–triangle test on a model of the accelerator
    Render(cli::render::Args),
    /// Per-scene table: workload, golden-engine speed, accelerator cycles and speed, thesis' figures
    Scenes(cli::scenes::Args),
    /// Synthesize with Yosys and nextpnr-ice40; write DIR/report.md and DIR/report.json
    Synth(cli::synth::Args),
    /// Long random verification of the FPU's Verilog against SoftFloat (default: 10 million cases per op, Verilator)
    FpuSoak(cli::fpu_soak::Args),
    /// Print the FPU's latencies and rules and the accelerator's latency per exit (--schedule: its microprogram)
    Info(cli::info::Args),
    /// Throughput table: intersections/s = Fmax / cycles per exit, beside the thesis' figures and Table 11
    Throughput(cli::throughput::Args),
    /// Simulation speed of golden, native, Icarus, Verilator on the same vectors, answers checked against golden
    Bench(cli::bench::Args),
    /// Every figure from its command (synth, throughput, bench, scenes) into DIR/results.md and .json
    Report(cli::report::Args),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Demo(a) => cli::demo::run(a),
        Command::Verilog(a) => cli::verilog::run(a),
        Command::Sim(a) => cli::sim::run(a),
        Command::Soak(a) => cli::soak::run(a),
        Command::Golden(a) => cli::golden::run(a),
        Command::Render(a) => cli::render::run(a),
        Command::Scenes(a) => cli::scenes::run(a),
        Command::Synth(a) => cli::synth::run(a),
        Command::FpuSoak(a) => cli::fpu_soak::run(a),
        Command::Info(a) => cli::info::run(a),
        Command::Throughput(a) => cli::throughput::run(a),
        Command::Bench(a) => cli::bench::run(a),
        Command::Report(a) => cli::report::run(a),
    };
    if let Err(e) = result {
        eprintln!("raytri: error: {e:#}");
        std::process::exit(1);
    }
}
