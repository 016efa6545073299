//! `raytri bitstream --board hx8k-breakout [--baud B] --out DIR`.
use anyhow::Result;
use clap::Parser;
use raytri_flow::bitstream;
use raytri_rtl::board::DEFAULT_BAUD;
use std::path::PathBuf;

#[derive(Parser)]
/// The board top (the accelerator behind a UART bridge) to an iCE40
/// bitstream: Yosys synth_ice40, nextpnr-ice40 with the board's pins,
/// icepack, icetime. Writes DIR/raytri.bin (flash: `iceprog DIR/raytri.bin`),
/// DIR/timing.md and DIR/bitstream.json; fails when timing is not met at
/// the board's 12 MHz clock. Prints the link's throughput limit beside the
/// accelerator's.
pub struct Args {
    /// The board.
    #[arg(long, default_value = "hx8k-breakout", value_parser = clap::builder::PossibleValuesParser::new(bitstream::BOARDS))]
    board: String,
    /// The link's baud rate (8N1); the nearest whole number of 12 MHz clocks per bit must be within 2 %.
    #[arg(long, default_value_t = DEFAULT_BAUD)]
    baud: u32,
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
    /// No progress lines.
    #[arg(long)]
    quiet: bool,
}

pub fn run(a: Args) -> Result<()> {
    let progress = raytri_flow::synth::Progress::named(a.quiet, "raytri bitstream");
    let r = bitstream::run(&a.board, a.baud, &a.out, &progress);
    progress.finish();
    let b = r?;
    println!("bitstream: {}", b.bin.display());
    println!("logic cells: {} / {}", b.lcs.0, b.lcs.1);
    println!(
        "timing at {} MHz: met (nextpnr Fmax {:.2} MHz, icetime {:.2} MHz)",
        b.clock_mhz, b.fmax_nextpnr_mhz, b.fmax_icetime_mhz
    );
    println!("link: {} clocks per bit = {:.0} baud", b.link.clocks_per_bit, b.baud);
    println!("{}", b.throughput.describe(b.baud, b.clock_mhz));
    println!("report: {}", a.out.join("timing.md").display());
    Ok(())
}
