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
/// One subcommand per job; each one's help (`raytri help NAME`) comes from
/// its own `Args` in src/cli/.
enum Command {
    Demo(cli::demo::Args),
    Verilog(cli::verilog::Args),
    Sim(cli::sim::Args),
    Soak(cli::soak::Args),
    Golden(cli::golden::Args),
    Render(cli::render::Args),
    Scenes(cli::scenes::Args),
    Synth(cli::synth::Args),
    Explore(cli::explore::Args),
    Bitstream(cli::bitstream::Args),
    Fpga(cli::fpga::Args),
    FpuSoak(cli::fpu_soak::Args),
    Info(cli::info::Args),
    Config(cli::config::Args),
    Throughput(cli::throughput::Args),
    Bench(cli::bench::Args),
    Report(cli::report::Args),
    Formal(cli::formal::Args),
    Merge(cli::merge::Args),
}

fn main() {
    // `raytri info | head`: a closed pipe ends the program quietly, as it
    // does any Unix filter, instead of a panic in `println!`.
    // SAFETY: called before any other thread exists; SIG_DFL is a valid handler.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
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
        Command::Explore(a) => cli::explore::run(a),
        Command::Bitstream(a) => cli::bitstream::run(a),
        Command::Fpga(a) => cli::fpga::run(a),
        Command::FpuSoak(a) => cli::fpu_soak::run(a),
        Command::Info(a) => cli::info::run(a),
        Command::Config(a) => cli::config::run(a),
        Command::Throughput(a) => cli::throughput::run(a),
        Command::Bench(a) => cli::bench::run(a),
        Command::Report(a) => cli::report::run(a),
        Command::Formal(a) => cli::formal::run(a),
        Command::Merge(a) => cli::merge::run(a),
    };
    if let Err(e) = result {
        eprintln!("raytri: error: {e:#}");
        std::process::exit(1);
    }
}
