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
    /// Write the synthesizable Verilog: DIR/ray_triangle_intersection.v and DIR/fpu.v
    Verilog(cli::verilog::Args),
    /// Long random verification of the FPU's Verilog against SoftFloat (default: 10 million cases per op, Verilator)
    FpuSoak(cli::fpu_soak::Args),
    /// Print the FPU's operations, latencies and overlap rules
    Info(cli::info::Args),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Verilog(a) => cli::verilog::run(a),
        Command::FpuSoak(a) => cli::fpu_soak::run(a),
        Command::Info(a) => cli::info::run(a),
    };
    if let Err(e) = result {
        eprintln!("raytri: error: {e:#}");
        std::process::exit(1);
    }
}
