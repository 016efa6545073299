//! `raytri verilog --out DIR`
use anyhow::{Context, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
#[command(
    about = "Write the synthesizable Verilog: DIR/ray_triangle_intersection.v and DIR/fpu.v (and the schedule)",
    long_about = "Writes DIR/ray_triangle_intersection.v (the accelerator with every submodule, \
self-contained; top module ray_triangle_intersection) and DIR/fpu.v (the FPU alone, top module fpu), \
each with a header comment giving its ports, protocol and latencies, and \
DIR/ray_triangle_intersection.schedule.txt (the microprogram, as `raytri info --schedule` lists it, with its \
latency per exit) and DIR/latencies.tsv (the latency per exit of every preset and its neighbours, from their \
schedules: the record a test diffs). Both designs pass Yosys `synth` with no \
latch and `check -assert`, and compile under Icarus (-g2005) and Verilator (the tests check it). \
`raytri verilog --out rtl/generated` refreshes the committed copy.\n\n\
With --board, writes DIR/raytri_hx8k.v instead: the board top for the iCE40-HX8K Breakout Board (the \
accelerator behind its UART bridge, rtl/board/) at --baud; `raytri verilog --board --out \
rtl/generated/board` refreshes the copy the FuseSoC core's board target uses."
)]
pub struct Args {
    /// Output directory (created if missing)
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Write the board top (raytri_hx8k.v) instead of the two designs
    #[arg(long)]
    pub board: bool,
    /// The board top's baud rate (with --board)
    #[arg(long, default_value_t = raytri_rtl::board::DEFAULT_BAUD, requires = "board")]
    pub baud: u32,
    #[command(flatten)]
    pub config: super::ConfigArg,
}

/// The file the schedule listing goes to, beside the Verilog.
pub const SCHEDULE_FILE: &str = "ray_triangle_intersection.schedule.txt";

/// The file the latency contracts go to (`raytri_rtl::accel::latency::contracts`).
pub const LATENCIES_FILE: &str = "latencies.tsv";

pub fn run(a: Args) -> Result<()> {
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let cfg = a.config.config;
    if a.board && !cfg.same_design(&raytri_spec::config::DEFAULT) {
        anyhow::bail!("--board carries the default configuration's accelerator; --config {} is not built for it", cfg.name);
    }
    let designs = if a.board {
        let link = raytri_rtl::board::LinkConfig::for_baud(raytri_rtl::board::BOARD_CLOCK_HZ, a.baud)?;
        vec![(raytri_rtl::board::board_top::MODULE, raytri_rtl::board::board_verilog(&link))]
    } else {
        raytri_rtl::emit::all_designs_for(&cfg)
    };
    for (name, text) in designs {
        let path = a.out.join(format!("{name}.v"));
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
        println!("wrote {} ({} lines)", path.display(), text_lines(&path)?);
    }
    if !a.board {
        let path = a.out.join(SCHEDULE_FILE);
        std::fs::write(&path, raytri_rtl::emit::schedule_listing_for(&cfg))
            .with_context(|| format!("cannot write {}", path.display()))?;
        println!("wrote {} (the microprogram, as `raytri info --schedule` lists it)", path.display());
        let path = a.out.join(LATENCIES_FILE);
        std::fs::write(&path, raytri_rtl::accel::latency::contracts())
            .with_context(|| format!("cannot write {}", path.display()))?;
        println!("wrote {} (the latency per exit of the presets and their neighbours)", path.display());
    }
    Ok(())
}

fn text_lines(p: &std::path::Path) -> Result<usize> {
    Ok(std::fs::read_to_string(p)?.lines().count())
}
