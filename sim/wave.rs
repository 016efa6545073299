//! Waveform pictures: an SVG of one transaction from a native-simulation VCD,
//! drawn by Rust-HDL's own VCD renderer (`rust_hdl::prelude::vcd_to_svg`).
use anyhow::{Context, Result};
use std::path::Path;

/// The signals drawn, top to bottom (VCD scope names of the native model).
pub const SIGNALS: &[&str] = &[
    "uut.clk",
    "uut.rst",
    "uut.data_av_i",
    "uut.data_i",
    "uut.state.q",
    "uut.pc.q",
    "uut.fpu.start_i",
    "uut.fpu.op_i",
    "uut.fpu.ready_o",
    "uut.fpu.result_o",
    "uut.done_o",
    "uut.collision_o",
    "uut.data_o",
];

/// Picoseconds per clock cycle in the native VCD (`sim/native.rs`).
pub const CYCLE_PS: u64 = 10_000;

/// Draws the first transaction of a VCD written by
/// `rti_requests::run_native` (a reset cycle, 15 words, the start strobe,
/// `latency` cycles to `done_o`) as three pictures next to `svg`:
/// `<stem>.svg` the whole transaction, `<stem>-load.svg` the load and the
/// first steps, `<stem>-done.svg` the last steps and `done_o`. Returns them.
pub fn transaction_svg(vcd: &Path, svg: &Path, latency: u32) -> Result<Vec<std::path::PathBuf>> {
    let strobe = 16u64; // cycle of the start strobe
    let done = strobe + latency as u64;
    let stem = svg.with_extension("");
    let stem = stem.display();
    let windows = [
        (svg.to_path_buf(), 0, done + 4),
        (format!("{stem}-load.svg").into(), 0, strobe + 8),
        (format!("{stem}-done.svg").into(), done.saturating_sub(16), done + 4),
    ];
    let mut out = vec![];
    for (path, from, to) in windows {
        rust_hdl::prelude::vcd_to_svg(
            &vcd.display().to_string(),
            &path.display().to_string(),
            SIGNALS,
            from * CYCLE_PS,
            to * CYCLE_PS,
        )
        .with_context(|| format!("cannot draw {} from {}", path.display(), vcd.display()))?;
        out.push(path);
    }
    Ok(out)
}
