//! The FPU under a Verilog simulator through files: the testbench
//! `tb/fpu_tb.v` (the rules of `fpu_stream::Sequencer`, in Verilog) with
//! the emitted `fpu.v` ([`fpu_bench`]), its vector file, its runs (waited
//! for or spawned) and their directories under `target/fpu-runs/`.
use super::fpu_monitor::Log;
use super::fpu_stream::FpuStream;
use super::verilog::{self, Bench, Compiled, Simulator};
use raytri_spec::config::FpuConfig;
use anyhow::{Context, Result};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The FPU testbench.
pub const FPU_TB: &str = include_str!("tb/fpu_tb.v");

/// The FPU testbench with the emitted `fpu.v` of configuration `cfg`.
pub fn fpu_bench(cfg: FpuConfig, trace: bool) -> Bench {
    let name = if cfg == FpuConfig::default() {
        "fpu_tb".to_string()
    } else {
        format!("fpu_tb-{}", cfg.tag())
    };
    Bench {
        name,
        top: "fpu_tb".into(),
        sources: vec![("fpu_tb.v".into(), FPU_TB.into()), ("fpu.v".into(), raytri_rtl::emit::fpu_verilog_of(cfg))],
        includes: verilog::includes(&[verilog::TB_FILES_VH]),
        verilator_config: vec![verilog::lint_waivers()],
        defines: vec![],
        trace,
    }
}

/// The FPU testbench of configuration `cfg` built for `sim` (cached).
pub fn build_fpu_bench(cfg: FpuConfig, sim: Simulator, trace: bool) -> Result<Compiled> {
    verilog::build(sim, &fpu_bench(cfg, trace))
}

/// Writes the vector file of `stream` to `path`.
pub fn write_vector_file(stream: &FpuStream, path: &Path) -> Result<()> {
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).with_context(|| format!("cannot create {}", d.display()))?;
    }
    let f = std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut w = std::io::BufWriter::new(f);
    stream.write_vectors(&mut w)?;
    w.flush()?;
    Ok(())
}

fn bench_args(vec_path: &Path, out_path: &Path, vcd: Option<&Path>) -> Vec<String> {
    let mut args = vec![format!("vectors={}", vec_path.display()), format!("out={}", out_path.display())];
    if let Some(v) = vcd {
        args.push(format!("vcd={}", v.display()));
    }
    args
}

fn read_log(bench: &Compiled, out_path: &Path) -> Result<Log> {
    let text = std::fs::read_to_string(out_path)
        .with_context(|| format!("{} bench wrote no log {}", bench.sim.name(), out_path.display()))?;
    Log::parse(&text)
}

/// Runs `bench` (built by [`build_fpu_bench`]) on an existing vector file;
/// the log goes to `out_path`, which is parsed and returned.
pub fn run_verilog_file(bench: &Compiled, vec_path: &Path, out_path: &Path, vcd: Option<&Path>) -> Result<Log> {
    let workdir = out_path.parent().unwrap_or(Path::new("."));
    let _ = std::fs::remove_file(out_path);
    bench.run(&bench_args(vec_path, out_path, vcd), workdir)?;
    read_log(bench, out_path)
}

/// A Verilog run started by [`spawn_verilog_file`].
pub struct PendingRun {
    child: std::process::Child,
    out_path: PathBuf,
}

/// Starts `bench` on an existing vector file without waiting (so the caller
/// can score the previous run meanwhile); finish with [`PendingRun::wait`].
pub fn spawn_verilog_file(bench: &Compiled, vec_path: &Path, out_path: &Path) -> Result<PendingRun> {
    let workdir = out_path.parent().unwrap_or(Path::new("."));
    let _ = std::fs::remove_file(out_path);
    let child = bench.spawn(&bench_args(vec_path, out_path, None), workdir)?;
    Ok(PendingRun { child, out_path: out_path.to_path_buf() })
}

impl PendingRun {
    /// Waits for the run and parses its log.
    pub fn wait(self, bench: &Compiled) -> Result<Log> {
        bench.wait(self.child)?;
        read_log(bench, &self.out_path)
    }
}

/// Runs `stream` through `bench` (built by [`build_fpu_bench`]): writes the
/// vector file under `workdir`, runs the simulator, parses its log.
pub fn run_verilog(bench: &Compiled, stream: &FpuStream, workdir: &Path, vcd: Option<&Path>) -> Result<Log> {
    let vec_path = workdir.join("vectors.txt");
    write_vector_file(stream, &vec_path)?;
    run_verilog_file(bench, &vec_path, &workdir.join("log.txt"), vcd)
}

/// A directory for the files of one run, under `target/fpu-runs/`.
pub fn run_dir(name: &str) -> PathBuf {
    verilog::target_dir().join("fpu-runs").join(file_safe(name))
}

/// The run directory for `name` on the file-based simulator `sim` (of
/// `fpu_driver::run`).
pub fn sim_run_dir(name: &str, sim: Simulator) -> PathBuf {
    run_dir(&format!("{name}-{}", sim.name()))
}

/// `name` with every character but letters, digits, `-`, `_` and `.` replaced by `-`.
pub fn file_safe(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() || "-_.".contains(c) { c } else { '-' }).collect()
}
