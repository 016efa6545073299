//! `raytri verilog --out DIR`
use anyhow::{Context, Result};
use std::path::PathBuf;

#[derive(clap::Args)]
#[command(
    about = "Write the synthesizable Verilog: DIR/ray_triangle_intersection.v and DIR/fpu.v (and the schedule)",
    long_about = "Writes DIR/ray_triangle_intersection.v (the accelerator with every submodule, \
self-contained; top module ray_triangle_intersection) and DIR/fpu.v (the FPU alone, top module fpu), \
each with a header comment giving its ports, protocol and latencies, and \
DIR/ray_triangle_intersection.schedule.txt (the microprogram, as `raytri info --schedule` lists it). Both pass Yosys `synth` with no \
latch and `check -assert`, and compile under Icarus (-g2005) and Verilator (the tests check it). \
`raytri verilog --out rtl/generated` refreshes the committed copy."
)]
pub struct Args {
    /// Output directory (created if missing)
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

/// The file the schedule listing goes to, beside the Verilog.
pub const SCHEDULE_FILE: &str = "ray_triangle_intersection.schedule.txt";

pub fn run(a: Args) -> Result<()> {
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    for (name, text) in raytri::rtl::emit::all_designs() {
        let path = a.out.join(format!("{name}.v"));
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
        println!("wrote {} ({} lines)", path.display(), text_lines(&path)?);
    }
    let path = a.out.join(SCHEDULE_FILE);
    std::fs::write(&path, raytri::rtl::emit::schedule_listing())
        .with_context(|| format!("cannot write {}", path.display()))?;
    println!("wrote {} (the microprogram, as `raytri info --schedule` lists it)", path.display());
    Ok(())
}

fn text_lines(p: &std::path::Path) -> Result<usize> {
    Ok(std::fs::read_to_string(p)?.lines().count())
}
