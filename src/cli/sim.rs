//! `raytri sim [--vectors FILE] [--vcd OUT.vcd] [--simulator …]` — run vectors
//! through the cycle-accurate simulation of the accelerator, over its serial
//! protocol, and print `<collision> <data_o> <latency>` per case.
use anyhow::{Context, Result};
use raytri_spec::config::Config;
use raytri_sim::dut::{Backend, Options, Request, Response};
use raytri_spec::vectors::{self, OutputLine};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
#[command(
    about = "Run vectors through the cycle-accurate simulation of the accelerator",
    long_about = "Sends each case of a vector file through the accelerator's serial protocol (SPEC §3) — \
15 words, the start strobe, then the next case's first word in the cycle after done_o — and prints one \
line per case, in input order: `<collision 0|1> <data_o as 8 hex digits> <latency in cycles>`, the \
latency measured from the start strobe to done_o.\n\n\
Without --vectors it runs one built-in case (a ray through the centroid of the thesis' default-scene \
triangle), prints the result and the latency, and writes a VCD and an SVG picture of the transaction's \
waveform under target/raytri/.\n\n\
Vector file: one case per line, 15 words of exactly 8 hex digits separated by spaces (O.x O.y O.z D.x \
D.y D.z V0.x … V2.z); `#` starts a comment; blank lines are skipped. A malformed line is an error \
naming its line number, and nothing is printed."
)]
pub struct Args {
    /// Vector file to run (`-` reads standard input)
    #[arg(long, value_name = "FILE")]
    pub vectors: Option<PathBuf>,
    /// Write a VCD of every signal (native simulator, Verilator) or of the testbench (Icarus; the netlist: every net)
    #[arg(long, value_name = "OUT.vcd")]
    pub vcd: Option<PathBuf>,
    /// Which simulation runs the accelerator
    #[arg(long, default_value = "native", value_parser = super::backend_parser())]
    pub simulator: Backend,
    /// Which top: `serial` (SPEC §3) or `stream` (SPEC §3a, ray_triangle_stream: the cases as an
    /// unbroken stream; latency from a request's last beat to its m_axis_tvalid; native, verilator
    /// or icarus and netlist, which replay the native run's inputs and must log the same outputs)
    #[arg(long, default_value = "serial", value_parser = ["serial", "stream"])]
    pub port: String,
    #[command(flatten)]
    pub config: super::ConfigArg,
}

/// The built-in case: a ray from (0, 0.35, −1) through the centroid of the
/// thesis' default-scene triangle V0 (−0.1, 0, 0.2), V1 (0.4, 0, −0.2),
/// V2 (0.15, 0.4, −0.1).
pub fn default_case() -> Request {
    let v0 = [-0.1f32, 0.0, 0.2];
    let v1 = [0.4f32, 0.0, -0.2];
    let v2 = [0.15f32, 0.4, -0.1];
    let o = [0.0f32, 0.35, -1.0];
    let c = [0, 1, 2].map(|i| (v0[i] + v1[i] + v2[i]) / 3.0);
    let d = [0, 1, 2].map(|i| c[i] - o[i]);
    raytri_sim::rti_cases::words(o, d, v0, v1, v2)
}

/// Answers `cases` on `backend`, over the serial protocol (a VCD of the run
/// if `vcd`). Long runs without a VCD go in chunks, with a progress bar
/// (each transaction is independent: chunks change nothing in the answers).
pub fn run_on(backend: Backend, cfg: &Config, cases: &[Request], vcd: Option<&Path>) -> Result<Vec<Response>> {
    backend.available()?;
    if backend.simulator().is_some() {
        eprintln!(
            "building ray_triangle_intersection.v (configuration {}) for {backend} (cached under target/sim-cache/)…",
            cfg.name
        );
    } else if backend == Backend::Netlist {
        eprintln!(
            "synthesizing ray_triangle_intersection.v (configuration {}) onto synth/cells.lib and building its testbench (cached under target/sim-cache/)…",
            cfg.name
        );
    }
    let vcd = vcd.map(|p| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()));
    let mut dut = backend.open_with(&Options { vcd: vcd.clone(), cold: false, config: cfg.clone() })?;
    if cfg.overlap_load && backend.simulates() {
        eprintln!(
            "configuration {} has the overlapped load: each request's words and strobe are sent while the previous one computes",
            cfg.name
        );
        return run_overlapped(dut.as_mut(), cfg, cases);
    }
    if vcd.is_some() || cases.len() <= 400 || matches!(backend, Backend::Icarus | Backend::Netlist) {
        return dut.run(cases);
    }
    let bar = indicatif::ProgressBar::new(cases.len() as u64);
    bar.set_style(indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {per_sec}, ETA {eta}").unwrap());
    let mut out = Vec::with_capacity(cases.len());
    for chunk in cases.chunks(if backend == Backend::Native { 200 } else { 20_000 }) {
        out.extend(dut.run(chunk)?);
        bar.inc(chunk.len() as u64);
    }
    bar.finish_and_clear();
    Ok(out)
}

/// The requests of `cases` through the overlapped load of `cfg` (its
/// protocol extension): every request's 15 words and start strobe while the
/// previous one computes, so the stream takes latency + 1 cycles a request
/// (`raytri_sim::rti_stream`: no gaps, no resets). The cycle log is scored
/// against the golden and cycle models (`rti_plan::score`: every `done_o`
/// where they put it, and nowhere else) and each answer is read from the
/// log at its `done_o`: collision and data as the unit showed them, the
/// latency from its computation's start to that `done_o`.
fn run_overlapped(dut: &mut dyn raytri_sim::dut::Dut, cfg: &Config, cases: &[Request]) -> Result<Vec<Response>> {
    let name = dut.name();
    raytri_sim::rti_stream::run(dut, cfg, cases)?.checked_responses(&name)
}

pub fn run(a: Args) -> Result<()> {
    let Some(path) = &a.vectors else {
        if a.port == "stream" {
            return run_default_stream(&a);
        }
        return run_default(&a);
    };
    let name = path.display().to_string();
    let bytes = if name == "-" {
        let mut b = Vec::new();
        std::io::stdin().read_to_end(&mut b).context("cannot read standard input")?;
        b
    } else {
        std::fs::read(path).with_context(|| format!("cannot read {name}"))?
    };
    let cases = vectors::parse(&bytes).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    if cases.is_empty() {
        eprintln!("raytri: warning: {name} has no cases");
    }
    let responses = if a.port == "stream" {
        if a.vcd.is_some() {
            anyhow::bail!("--vcd with --port stream traces the built-in scenario: leave out --vectors");
        }
        raytri_sim::axis::run_stream(a.simulator, &a.config.config, &cases)?
    } else {
        run_on(a.simulator, &a.config.config, &cases, a.vcd.as_deref())?
    };
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    for r in &responses {
        let line = OutputLine { collision: r.collision, data_o: r.data, latency: r.latency };
        if let Err(e) = writeln!(out, "{line}") {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                return Ok(());
            }
            return Err(e.into());
        }
    }
    if let Some(v) = &a.vcd {
        match save_file(a.simulator, v)? {
            Some(save) => eprintln!("VCD written to {} (open with `gtkwave {}`)", v.display(), save.display()),
            None => eprintln!("VCD written to {} (every net of the netlist)", v.display()),
        }
    }
    Ok(())
}

/// The GTKWave save file beside `vcd` (`raytri_sim::gtkw`), or `None` for
/// the netlist: Yosys flattened the FSM and the FPU it shows into nets.
fn save_file(backend: Backend, vcd: &Path) -> Result<Option<PathBuf>> {
    if backend == Backend::Netlist {
        return Ok(None);
    }
    raytri_sim::gtkw::write_for(vcd).map(Some)
}

/// `raytri sim --port stream` without vectors: the built-in case twice
/// through the stream top, the first result stalled for 4 cycles
/// (`raytri_sim::axis::stall_plan`), natively; a VCD and a picture of the
/// stall.
fn run_default_stream(a: &Args) -> Result<()> {
    use raytri_sim::axis;
    if a.simulator != Backend::Native {
        anyhow::bail!("the built-in stream scenario runs natively; give --vectors FILE for {}", a.simulator);
    }
    let cfg = a.config.config.clone();
    let dir = raytri_sim::verilog::target_dir().join("raytri");
    std::fs::create_dir_all(&dir)?;
    let vcd = a.vcd.clone().unwrap_or_else(|| dir.join("stream-stall.vcd"));
    let case = default_case();
    let mut second = case;
    second[0] = (f32::from_bits(case[0]) + 0.01).to_bits(); // another ray, the same triangle
    let (plan, offered) = axis::stall_plan(&cfg, [case, second], 4);
    let run = axis::run_native_traced(&cfg, &plan, &vcd)?;
    let r = axis::responses(&run, &plan.reqs)?;
    for (k, (resp, req)) in r.iter().zip(&plan.reqs).enumerate() {
        let g = raytri_golden::model::intersect_words(req);
        println!(
            "request {k}: collision {}, data {:08x}, latency {} cycles (last beat to m_axis_tvalid) — golden {} {:08x}: {}",
            resp.collision as u8,
            resp.data,
            resp.latency,
            g.collision() as u8,
            g.data_o,
            if resp.collision == g.collision() && resp.data == g.data_o { "agree" } else { "DISAGREE" }
        );
    }
    println!("m_axis_tready held low in cycles {offered}..{} (the first result offered in cycle {offered})", offered + 4);
    let svg = vcd.with_extension("svg");
    axis_picture(&vcd, &svg, offered)?;
    println!("VCD: {}\nwaveform: {}", vcd.display(), svg.display());
    Ok(())
}

/// The stream picture's window: from 6 cycles before the first result to 14 after.
fn axis_picture(vcd: &Path, svg: &Path, offered: u64) -> Result<()> {
    raytri::figures::wave::stream_svg(vcd, svg, offered.saturating_sub(6), offered + 14)?;
    Ok(())
}

fn run_default(a: &Args) -> Result<()> {
    let dir = raytri_sim::verilog::target_dir().join("raytri");
    let vcd = a.vcd.clone().unwrap_or_else(|| dir.join("sim-default.vcd"));
    let case = default_case();
    let cfg = a.config.config.clone();
    let r = run_on(a.simulator, &cfg, &[case], Some(&vcd))?[0];
    let g = raytri_golden::model::intersect_words(&case);
    println!("built-in case: ray O = (0, 0.35, -1) through the centroid of the thesis' default-scene triangle");
    for (k, n) in ["O", "D", "V0", "V1", "V2"].iter().enumerate() {
        let v: Vec<String> = case[3 * k..3 * k + 3].iter().map(|x| format!("{x:08x} ({:e})", f32::from_bits(*x))).collect();
        println!("  {n:2} {}", v.join("  "));
    }
    println!(
        "result:  collision_o = {}, data_o = {:08x} (t = {:e}), latency {} cycles [{} simulation, configuration {}]",
        r.collision as u8,
        r.data,
        f32::from_bits(r.data),
        r.latency,
        a.simulator,
        cfg.name
    );
    let model_latency = raytri_rtl::accel::latency(&cfg, g.exit);
    let agree = r.collision == g.collision() && r.data == g.data_o && r.latency == model_latency;
    println!(
        "golden:  collision {}, data {:08x}, exit {}, latency {} (cycle model) — {}",
        g.collision() as u8,
        g.data_o,
        g.exit,
        model_latency,
        if agree { "agree" } else { "DISAGREE" }
    );
    match save_file(a.simulator, &vcd)? {
        Some(save) => println!("VCD: {} (open with `gtkwave {}`: ports, FSM, pc, FPU handshake)", vcd.display(), save.display()),
        None => println!("VCD: {} (every net of the netlist)", vcd.display()),
    }
    if a.simulator == Backend::Native {
        let svg = vcd.with_extension("svg");
        for p in raytri::figures::wave::transaction_svg(&vcd, &svg, r.latency)? {
            println!("waveform: {}", p.display());
        }
    }
    if !agree {
        anyhow::bail!("the simulation disagrees with the golden model and its cycle model");
    }
    Ok(())
}
