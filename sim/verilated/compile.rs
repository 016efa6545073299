//! Building a Verilated model: Verilator (`--cc`, the fast path's flags),
//! the generated shim and the model compiled with `g++ -O3` into
//! `libmodel.so`, cached under `target/sim-cache/verilated/` and loaded
//! once per process.
use super::model::Library;
use super::shim::{self, ABI, SHIM};
use crate::memo::Memo;
use crate::verilog::{self, Bench, BuildKey, Simulator};
use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;

/// A Verilator configuration file that isolates the assignments to every
/// variable into blocks of their own (`isolate_assignments`, a scheduling
/// hint that does not change what the design computes). Rust-HDL emits one
/// `always @(*)` block per module that both drives a sub-block's inputs and
/// reads its outputs; Verilator sees a combinational loop through the block
/// (`UNOPTFLAT`) and settles it by iterating at run time, several times per
/// cycle. With the assignments isolated it orders them statically: the
/// accelerator's cycle costs about half as much.
pub const ISOLATE_ASSIGNMENTS: &str = "`verilator_config\n\
// sim/verilated/compile.rs: static scheduling of Rust-HDL's combinational blocks\n\
isolate_assignments -module \"*\" -var \"*\"\n";

/// The Verilator configuration of an in-process model of Rust-HDL's
/// emitted Verilog: the project's waivers ([`verilog::VERILATOR_WAIVERS`],
/// `lint.vlt`) and [`ISOLATE_ASSIGNMENTS`] (`schedule.vlt`).
pub fn emitted_config() -> Vec<(String, String)> {
    vec![verilog::lint_waivers(), ("schedule.vlt".into(), ISOLATE_ASSIGNMENTS.into())]
}

/// Verilator's flags of the fast path (the C++ compile adds `-O3`).
pub const VERILATOR_FLAGS: &[&str] = &["--cc", "-O3", "--x-assign", "fast", "--x-initial", "fast", "--noassert"];

fn verilator_args(bench: &Bench) -> Vec<String> {
    let mut a: Vec<String> = VERILATOR_FLAGS.iter().map(|s| s.to_string()).collect();
    a.extend(["--prefix", "Vmodel", "--Mdir", "obj", "-I.", "--top-module"].map(String::from));
    a.push(bench.top.clone());
    if bench.trace {
        a.push("--trace".into());
    }
    a.extend(bench.defines.iter().map(|d| format!("-D{d}")));
    a.extend(bench.verilator_config.iter().map(|(n, _)| n.clone()));
    a.extend(bench.sources.iter().map(|(n, _)| n.clone()));
    a
}

/// Builds (or takes from the cache) and loads the model of `bench.top`.
pub fn build(bench: &Bench) -> Result<Arc<Library>> {
    verilog::require(Simulator::Verilator)?;
    let args = verilator_args(bench);
    let mut key = BuildKey::default();
    key.add(verilog::version_of("verilator", "--version").as_bytes())
        .add(verilog::version_of("g++", "--version").as_bytes())
        .add(&ABI.to_le_bytes())
        .add(SHIM.as_bytes());
    for a in &args {
        key.add(a.as_bytes());
    }
    verilog::key_sources(bench, &mut key);
    let dir = verilog::cached_build("verilated", &bench.name, key, |tmp| {
        verilog::write_sources(bench, tmp)?;
        verilog::run_tool("verilator", &args, tmp, "verilate.log", &bench.name)?;
        compile(tmp, bench.trace)
    })?;
    // Libraries loaded by this process, by build directory.
    static LOADED: Memo<PathBuf, Arc<Library>> = Memo::new();
    LOADED.get_or(dir.clone(), || Ok(Arc::new(shim::load(&dir, bench.trace)?)))
}

/// Generates the shim and compiles the Verilated model with it into
/// `dir/libmodel.so` (`g++ -O3 -fPIC`, two compiles at a time).
fn compile(dir: &Path, trace: bool) -> Result<()> {
    let header = std::fs::read_to_string(dir.join("obj/Vmodel.h")).context("Verilator wrote no obj/Vmodel.h")?;
    let ports = shim::parse_ports(&header)?;
    let fast = shim::one_eval_clocks(&dir.join("obj"), &ports)?;
    std::fs::write(dir.join("obj/rtv_shim.cpp"), shim::shim(&ports, &fast))?;
    std::fs::write(dir.join("one_eval_clocks.txt"), fast.join("\n"))?;
    let root = Command::new("verilator")
        .args(["--getenv", "VERILATOR_ROOT"])
        .output()
        .context("cannot run verilator --getenv VERILATOR_ROOT")?;
    let root = PathBuf::from(String::from_utf8_lossy(&root.stdout).trim());
    let inc = root.join("include");
    let mut srcs: Vec<PathBuf> = std::fs::read_dir(dir.join("obj"))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "cpp"))
        .collect();
    srcs.sort();
    for f in ["verilated.cpp", "verilated_threads.cpp"] {
        srcs.push(inc.join(f));
    }
    if trace {
        srcs.push(inc.join("verilated_vcd_c.cpp"));
    }
    let t = if trace { "1" } else { "0" };
    let flags: Vec<String> = [
        "-O3",
        "-fPIC",
        // Calls inside the library direct, not through the PLT: 15% faster.
        "-fvisibility=hidden",
        "-fno-semantic-interposition",
        "-fno-plt",
        // Built on the machine that runs it: its own instruction set.
        "-march=native",
        "-std=gnu++17",
        "-faligned-new",
        "-w",
        "-DVM_COVERAGE=0",
        "-DVM_SC=0",
        "-DVM_TRACE_FST=0",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([
        format!("-DVM_TRACE={t}"),
        format!("-DVM_TRACE_VCD={t}"),
        format!("-I{}", dir.join("obj").display()),
        format!("-I{}", inc.display()),
        format!("-I{}", inc.join("vltstd").display()),
    ])
    .collect();
    let objs: Vec<PathBuf> = (0..srcs.len()).map(|i| dir.join(format!("obj/o{i}.o"))).collect();
    let jobs = std::thread::available_parallelism().map_or(2, |n| n.get()).min(2);
    let mut log = String::new();
    for (chunk_s, chunk_o) in srcs.chunks(jobs).zip(objs.chunks(jobs)) {
        let children: Vec<_> = chunk_s
            .iter()
            .zip(chunk_o)
            .map(|(s, o)| {
                Command::new("g++")
                    .args(&flags)
                    .arg("-c")
                    .arg(s)
                    .arg("-o")
                    .arg(o)
                    .stderr(std::process::Stdio::piped())
                    .spawn()
                    .map(|child| (s.clone(), child))
            })
            .collect();
        for c in children {
            let (s, child) = c.context("cannot run g++")?;
            let out = child.wait_with_output().context("waiting for g++")?;
            log.push_str(&String::from_utf8_lossy(&out.stderr));
            if !out.status.success() {
                std::fs::write(dir.join("compile.log"), &log)?;
                bail!("g++ failed on {} (log: {})", s.display(), dir.join("compile.log").display());
            }
        }
    }
    let mut link: Vec<String> = vec!["-shared".into(), "-o".into(), "libmodel.so".into()];
    link.extend(objs.iter().map(|o| o.display().to_string()));
    link.push("-lpthread".into());
    verilog::run_tool("g++", &link, dir, "link.log", "libmodel.so")?;
    std::fs::write(dir.join("compile.log"), log)?;
    Ok(())
}

