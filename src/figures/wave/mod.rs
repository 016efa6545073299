//! Waveform pictures: SVGs of one transaction from a native-simulation VCD.
//!
//! The renderer is our own (Rust-HDL's `vcd_to_svg` drew a bus that changes
//! late in the window with its first value and narrow bus values as `!`).
//! `raytri_sim::vcd_read::Waves::read` parses the VCD, keeping only the
//! signals asked for, addressed by dotted scope path (`uut.state.q`);
//! [`render_svg`] (`svg.rs`, the rows of `draw.rs`, what they share in
//! `paint.rs`) draws a time window of them as plain SVG 1.1:
//!
//! - one row per signal, its name (and `[msb:0]` for a bus) on the left;
//! - a 1-bit signal as a digital waveform (`x` as a red box, `z` as a
//!   mid-level amber line);
//! - a wider signal as a bus of hexagons, its value in hex (`3f800000`;
//!   `x`/`z` per nibble, `X`/`Z` for a nibble partly unknown), a string value
//!   (an enum state written by name) as the name, a real as the number;
//! - a label that does not fit its interval is cut to a prefix and `…`, or
//!   left out; every segment carries a `<title>` with its full value;
//! - a time axis in ns at the top and light grid lines at the rising edges
//!   of the clock.
//!
//! Nothing is drawn beyond the last timestamp of the VCD: a window that
//! reaches past it is cut there. This file: the transaction's three
//! pictures ([`transaction_svg`]) and their scale.
mod draw;
mod paint;
mod svg;
#[cfg(test)]
mod tests;

pub use svg::render_svg;

use anyhow::{Context, Result};
use raytri_sim::vcd_read::Waves;
use std::path::{Path, PathBuf};

/// The signals drawn, top to bottom (VCD scope names of the native model).
pub const SIGNALS: &[&str] = &[
    "uut.clk",
    "uut.rst",
    "uut.data_av_i",
    "uut.data_i",
    "uut.state.q",
    "uut.ucode.pc_o",
    "uut.fpu.start_i",
    "uut.fpu.op_i",
    "uut.fpu.ready_o",
    "uut.fpu.result_o",
    "uut.done_o",
    "uut.collision_o",
    "uut.data_o",
];

/// The stream top's signals drawn (`stream_svg`), top to bottom.
pub const STREAM_SIGNALS: &[&str] = &[
    "uut.clk",
    "uut.rst",
    "uut.s_axis_tvalid",
    "uut.s_axis_tready",
    "uut.s_axis_tdata",
    "uut.lanes$0.got.q",
    "uut.lanes$0.busy.q",
    "uut.m_axis_tvalid",
    "uut.m_axis_tready",
    "uut.m_axis_tdata",
];

/// Draws cycles `from` to `to` of a VCD of the stream top
/// (`raytri_sim::axis::run_native_traced`) into `svg`.
pub fn stream_svg(vcd: &Path, svg: &Path, from: u64, to: u64) -> Result<PathBuf> {
    let waves = Waves::open(vcd, STREAM_SIGNALS)?;
    let px_per_ns = px_per_cycle((to - from) as f64) / (CYCLE_PS as f64 / 1000.0);
    let text = render_svg(&waves, from * CYCLE_PS, to * CYCLE_PS, px_per_ns, Some(CLOCK))
        .with_context(|| format!("cannot draw {} from {}", svg.display(), vcd.display()))?;
    std::fs::write(svg, text).with_context(|| format!("cannot write {}", svg.display()))?;
    Ok(svg.to_path_buf())
}

/// Picoseconds per clock cycle in the native VCD (`sim/native.rs`).
pub const CYCLE_PS: u64 = 10_000;

/// The clock whose rising edges get grid lines.
const CLOCK: &str = "uut.clk";

/// Draws the first transaction of a VCD written by
/// `rti_requests::run_native` (a reset cycle, 15 words, the start strobe,
/// `latency` cycles to `done_o`) as three pictures next to `svg`:
/// `<stem>.svg` the whole transaction, `<stem>-load.svg` the load and the
/// first steps, `<stem>-done.svg` the last steps and `done_o`. Returns them.
///
/// Scale: [`px_per_cycle`] of the window length (24 px a cycle for long
/// windows, up to 72 for short ones so that 32-bit values are readable).
pub fn transaction_svg(vcd: &Path, svg: &Path, latency: u32) -> Result<Vec<PathBuf>> {
    let strobe = 16u64; // cycle of the start strobe
    let done = strobe + latency as u64;
    let stem = svg.with_extension("");
    let stem = stem.display();
    let windows: [(PathBuf, u64, u64); 3] = [
        (svg.to_path_buf(), 0, done + 4),
        (format!("{stem}-load.svg").into(), 0, strobe + 8),
        (
            format!("{stem}-done.svg").into(),
            done.saturating_sub(16),
            done + 4,
        ),
    ];
    let waves = Waves::open(vcd, SIGNALS)?;
    let mut out = vec![];
    for (path, from, to) in windows {
        // The cycles actually shown: the window is cut at the end of the VCD.
        let shown_ps = (to * CYCLE_PS).min(waves.end_ps().max(from * CYCLE_PS)) - from * CYCLE_PS;
        let cycles = (shown_ps as f64 / CYCLE_PS as f64).max(1.0);
        let px_per_ns = px_per_cycle(cycles) / (CYCLE_PS as f64 / 1000.0);
        let text = render_svg(
            &waves,
            from * CYCLE_PS,
            to * CYCLE_PS,
            px_per_ns,
            Some(CLOCK),
        )
        .with_context(|| format!("cannot draw {} from {}", path.display(), vcd.display()))?;
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
        out.push(path);
    }
    Ok(out)
}

/// Horizontal scale of a window of `cycles` clock cycles: 24 px a cycle, more
/// (up to 72, what an 8-digit hex value needs in one cycle) while the wave
/// area stays within 1800 px. The picture is thus always wider than 800 px.
pub fn px_per_cycle(cycles: f64) -> f64 {
    (1800.0 / cycles).clamp(24.0, 72.0)
}

