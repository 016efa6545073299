//! `raytri fpga --port PORT [--baud B] --vectors FILE` — tests through the
//! board, checked against the golden model.
use anyhow::{Context, Result};
use raytri_golden::model;
use raytri_sim::host::driver::{Answer, Driver, Stats};
use raytri_sim::host::line::SerialLine;
use raytri_sim::host::engines;
use raytri_spec::Request;
use raytri_rtl::board::{self, Board, LinkConfig};
use raytri_spec::vectors::{self, OutputLine};
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args)]
#[command(
    about = "Send a vector file's tests to the board over its UART and check them against the golden model",
    long_about = "Sends each case of a vector file (SPEC §5) to the board (--board: the iCE40-HX8K Breakout or the \
ULX3S) running the bitstream of `raytri bitstream` (one 62-byte frame per test, framing in rtl/board/bridge.rs), prints the board's answer \
per case (`<collision> <data_o> <latency>`, the `raytri golden` format; latency as the board's bridge \
measured it), checks every answer against the golden model, and reports the throughput beside the link's \
limit (bytes per test ÷ baud) and the accelerator's. Exit status 1 on any mismatch.\n\n\
--port sim runs the same against the board's board top under Verilator, through a simulated serial line at \
the same baud (bit for bit, in simulated time); on the ULX3S the PLL is modelled as the clock it makes \
(--clock-mhz, default 40)."
)]
pub struct Args {
    /// The board's serial port (the FT2232H's channel B, usually /dev/ttyUSB1), or `sim`
    #[arg(long, value_name = "PORT")]
    pub port: String,
    /// The board the bitstream was built for (`raytri bitstream --board`):
    /// hx8k-breakout, ulx3s-25f or ulx3s-85f
    #[arg(long, default_value = "hx8k-breakout", value_parser = clap::builder::PossibleValuesParser::new(Board::names()))]
    pub board: String,
    /// The board top's clock on a board with a PLL, in MHz (the bitstream's:
    /// `raytri bitstream --clock-mhz`; default 40 on the ULX3S). With --port
    /// sim the PLL is modelled as this clock
    #[arg(long, value_name = "MHZ")]
    pub clock_mhz: Option<f64>,
    /// The link's baud rate (the bitstream's: `raytri bitstream --baud`)
    #[arg(long, default_value_t = board::DEFAULT_BAUD)]
    pub baud: u32,
    /// Vector file to run (`-` reads standard input)
    #[arg(long, value_name = "FILE")]
    pub vectors: PathBuf,
    /// Print only the summary, not a line per case
    #[arg(long)]
    pub quiet: bool,
}

fn drive<L: SerialLine>(d: &mut Driver<L>, cases: &[Request], quiet: bool) -> Result<(Vec<Answer>, Stats)> {
    // Progress every 1000 tests on long runs.
    let mut out = Vec::with_capacity(cases.len());
    for (i, chunk) in cases.chunks(1000).enumerate() {
        out.extend(d.run(chunk)?);
        if !quiet && cases.len() > 1000 {
            eprintln!("raytri fpga: {} of {} tests", (i * 1000 + chunk.len()), cases.len());
        }
    }
    Ok((out, d.stats.clone()))
}

pub fn run(a: Args) -> Result<()> {
    let name = a.vectors.display().to_string();
    let bytes = if name == "-" {
        let mut b = Vec::new();
        std::io::Read::read_to_end(&mut std::io::stdin(), &mut b).context("cannot read standard input")?;
        b
    } else {
        std::fs::read(&a.vectors).with_context(|| format!("cannot read {name}"))?
    };
    let cases = vectors::parse(&bytes).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    let board = Board::parse(&a.board)?;
    let clock_hz = board.clock_hz(super::bitstream::clock_hz(a.clock_mhz)?)?;
    let link = LinkConfig::for_baud(clock_hz, a.baud)?;
    let t0 = Instant::now();
    let (answers, stats, line) = if a.port == "sim" {
        let mut d = engines::UartSim::for_board(board, clock_hz, a.baud)?.board()?;
        let (ans, st) = drive(&mut d, &cases, a.quiet)?;
        (ans, st, d.line.describe())
    } else {
        let line = raytri_sim::host::line::PortLine::open(&a.port, a.baud)?;
        let mut d = Driver::new(line, engines::USB_SLACK);
        d.reset().with_context(|| format!("resetting the board on {}", a.port))?;
        let (ans, st) = drive(&mut d, &cases, a.quiet)?;
        (ans, st, d.line.describe())
    };
    let wall = t0.elapsed().as_secs_f64();
    let mut mismatches = 0;
    for (i, (c, got)) in cases.iter().zip(&answers).enumerate() {
        let g = model::intersect_words(c);
        let want = OutputLine { collision: g.collision(), data_o: g.data_o, latency: raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, g.exit) };
        let have = OutputLine { collision: got.collision, data_o: got.data, latency: got.latency };
        if !a.quiet {
            println!("{have}");
        }
        if have != want {
            mismatches += 1;
            if mismatches <= 20 {
                eprintln!("raytri fpga: case {}: board {have}, golden {want} ({:?})", i + 1, g.exit);
            }
        }
    }
    let secs = stats.line_time.as_secs_f64();
    let rate = cases.len() as f64 / secs.max(1e-12);
    let baud = link.baud(clock_hz);
    let tp = raytri_flow::bitstream::throughput(baud, clock_hz as f64);
    eprintln!(
        "raytri fpga: {} tests on {line} ({board}, {} MHz): {} = golden, {mismatches} mismatches; {} resets after link problems",
        cases.len(),
        clock_hz as f64 / 1e6,
        cases.len() - mismatches,
        stats.retries
    );
    eprintln!(
        "raytri fpga: {rate:.0} tests/s ({:.3} s on the line's clock{}; {wall:.1} s wall)",
        secs,
        if a.port == "sim" { ", simulated" } else { "" }
    );
    eprintln!("raytri fpga: {}", tp.describe(baud, clock_hz as f64 / 1e6).replace('\n', "\nraytri fpga: "));
    if mismatches > 0 {
        anyhow::bail!("{mismatches} of {} answers differ from the golden model", cases.len());
    }
    Ok(())
}
