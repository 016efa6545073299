//! `raytri demo` — the main job on its built-in default: emit the hardware,
//! check it on one transaction in every simulator, render the default scene.
use super::{render, sim, verilog};
use anyhow::Result;
use raytri_sim::dut::Backend;
use raytri_sim::verilog::target_dir;

#[derive(clap::Args)]
#[command(
    about = "The main job on a built-in default: Verilog, one checked transaction, the default scene",
    long_about = "Writes the synthesizable Verilog (ray_triangle_intersection.v and fpu.v) to \
target/raytri/verilog/, sends the built-in case (a ray through the thesis' default-scene triangle) \
through the native cycle-accurate simulation (with a VCD and waveform pictures) and, where installed, \
through the emitted Verilog under Icarus and Verilator, compares every answer with the golden model, \
prints the latency of every exit, and renders the thesis' default scene at 400x300 with every \
ray–triangle test on the golden model, to target/raytri/default.png."
)]
pub struct Args {}


pub fn run(_: Args) -> Result<()> {
    let out = target_dir().join("raytri");
    println!("== 1. Verilog");
    verilog::run(verilog::Args { out: out.join("verilog"), board: false, baud: raytri_rtl::board::DEFAULT_BAUD, config: super::ConfigArg::default_preset() })?;

    println!("\n== 2. The built-in transaction, native simulation");
    sim::run(sim::Args { vectors: None, vcd: None, simulator: Backend::Native, port: "serial".into(), config: super::ConfigArg::default_preset() })?;
    let case = sim::default_case();
    let g = raytri_golden::model::intersect_words(&case);
    for s in [Backend::Icarus, Backend::Verilator] {
        println!("\n== 2b. The same transaction on the emitted Verilog, {s}");
        if let Err(e) = s.available() {
            println!("skipped: {e:#}");
            continue;
        }
        let r = sim::run_on(s, &raytri_spec::config::DEFAULT, &[case], None)?[0];
        let agree =
            r.collision == g.collision() && r.data == g.data_o && r.latency == raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, g.exit);
        println!(
            "result: collision_o = {}, data_o = {:08x}, latency {} cycles — {} the golden model and its cycle model",
            r.collision as u8,
            r.data,
            r.latency,
            if agree { "agrees with" } else { "DISAGREES with" }
        );
        if !agree {
            anyhow::bail!("{} disagrees with the golden model", s.name());
        }
    }

    println!("\n== 3. Latency per exit (start strobe to done_o; thesis: {} cycles for a hit)", raytri_spec::thesis::ASIC_WORST_CYCLES);
    for e in raytri_golden::model::Exit::ALL {
        println!("  {:9} {:3} cycles", e.name(), raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, e));
    }

    println!("\n== 4. The thesis' default scene, every ray–triangle test on the golden model");
    render::run(render::Args {
        config: super::ConfigArg::default_preset(),
        scene: "default".into(),
        engine: render::Engine::Golden,
        width: 400,
        height: 300,
        out: Some(out.join("default.png")),
        threads: None,
        tile: 32,
        no_bvh: false,
        meshes: None,
        quiet: true,
        dump_vectors: None,
        dump_limit: 0,
        port: None,
        baud: None,
    })?;
    println!("\nNext: `raytri render --scene teapot`, `raytri sim --vectors FILE`, `raytri soak`, `./test.sh`.");
    Ok(())
}
