//! Runners of emitted Verilog under Icarus Verilog and Verilator, through
//! testbenches and files (the FPU on both, the accelerator on Icarus; the
//! accelerator under Verilator runs in process, `verilated/`), and the
//! build cache both use ([`cached_build`]).
//!
//! Generic: a [`Bench`] is a testbench top module plus its sources (given as
//! text, so generated Verilog needs no file of its own). [`build`] compiles
//! it once into a cache directory under `target/sim-cache/` keyed by a hash
//! of everything that goes into the build (sources, defines, flags, tool
//! version); [`Compiled::run`] runs it with plusargs. The bench talks to its
//! caller through files named in plusargs (see `tb/fpu_tb.v`).
//!
//! - Icarus: `iverilog -g2005 -s TOP -o bench.vvp …`, run with `vvp -n`.
//! - Verilator: `verilator --binary --timing -O3 --top-module TOP …` (a
//!   self-contained executable; Verilator ≥ 5), with the lint waivers of
//!   [`Bench::verilator_config`].
//!
//! A missing tool is an error naming the package to install ([`require`]).
use super::memo::Memo;
use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, Mutex};

/// A Verilog simulator the harness can drive.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Simulator {
    Icarus,
    Verilator,
}

impl Simulator {
    pub const ALL: [Simulator; 2] = [Simulator::Icarus, Simulator::Verilator];

    pub fn name(self) -> &'static str {
        match self {
            Simulator::Icarus => "icarus",
            Simulator::Verilator => "verilator",
        }
    }

    /// Executables this simulator needs.
    pub fn tools(self) -> &'static [&'static str] {
        match self {
            Simulator::Icarus => &["iverilog", "vvp"],
            Simulator::Verilator => &["verilator", "make", "g++"],
        }
    }
}

/// Finds `tool` on `PATH` (see [`raytri_tools`]).
pub fn find_tool(tool: &str) -> Option<PathBuf> {
    raytri_tools::find(tool)
}

/// Error unless every executable `sim` needs is on `PATH`; the message
/// names the install command ([`raytri_tools::require`]).
pub fn require(sim: Simulator) -> Result<()> {
    for t in sim.tools() {
        raytri_tools::require(t).with_context(|| format!("{} cannot run", sim.name()))?;
    }
    Ok(())
}

pub use raytri_tools::target_dir;

/// Lint waivers for Verilator, each with its reason: the project's one
/// waiver file, `synth/lint.vlt` (a [`Bench::verilator_config`] entry of
/// every bench of the emitted Verilog).
pub const VERILATOR_WAIVERS: &str = include_str!("../synth/lint.vlt");

/// [`VERILATOR_WAIVERS`] as a [`Bench::verilator_config`] entry (`lint.vlt`).
pub fn lint_waivers() -> (String, String) {
    ("lint.vlt".into(), VERILATOR_WAIVERS.into())
}

/// The testbenches' shared preamble (`tb/tb_files.vh`: the clock, the
/// +vectors/+out files and the VCD), included by every file-driven bench.
pub const TB_FILES_VH: (&str, &str) = ("tb_files.vh", include_str!("tb/tb_files.vh"));
/// The accelerator's ports and instance (`tb/rti_dut.vh`), included by its
/// two testbenches.
pub const RTI_DUT_VH: (&str, &str) = ("rti_dut.vh", include_str!("tb/rti_dut.vh"));

/// `files` as a bench's [`Bench::includes`].
pub fn includes(files: &[(&str, &str)]) -> Vec<(String, String)> {
    files.iter().map(|(n, t)| (n.to_string(), t.to_string())).collect()
}

/// A testbench and the design it drives.
#[derive(Clone, Debug, Default)]
pub struct Bench {
    /// Name of the cache entry (e.g. `fpu_tb`).
    pub name: String,
    /// Top module (the testbench).
    pub top: String,
    /// Verilog sources as (file name, text), compiled in this order.
    pub sources: Vec<(String, String)>,
    /// Files the sources `include` (file name, text): written beside them,
    /// found through `-I.`, not compiled on their own.
    pub includes: Vec<(String, String)>,
    /// Verilator configuration files (lint waivers) as (file name, text).
    pub verilator_config: Vec<(String, String)>,
    /// Preprocessor defines (`NAME` or `NAME=VALUE`).
    pub defines: Vec<String>,
    /// Verilator: build with `--trace` (VCD) support; Icarus always has it.
    pub trace: bool,
}

/// A built testbench.
#[derive(Clone, Debug)]
pub struct Compiled {
    pub sim: Simulator,
    /// The cache directory holding sources and build products.
    pub dir: PathBuf,
    exe: PathBuf,
}

fn fnv1a(h: &mut u64, bytes: &[u8]) {
    for b in bytes {
        *h ^= *b as u64;
        *h = h.wrapping_mul(0x0000_0100_0000_01B3);
    }
    // Separator so that ("ab","c") and ("a","bc") differ.
    *h ^= 0xFF;
    *h = h.wrapping_mul(0x0000_0100_0000_01B3);
}

fn tool_version(sim: Simulator) -> String {
    match sim {
        Simulator::Icarus => version_of("iverilog", "-V"),
        Simulator::Verilator => version_of("verilator", "--version"),
    }
}

fn build_args(sim: Simulator, bench: &Bench) -> Vec<String> {
    let mut args: Vec<String> = Vec::new();
    match sim {
        Simulator::Icarus => {
            args.extend(["-g2005".into(), "-DTB_TRACE".into(), "-I.".into(), "-s".into(), bench.top.clone()]);
            args.extend(bench.defines.iter().map(|d| format!("-D{d}")));
            args.extend(["-o".into(), "bench.vvp".into()]);
            args.extend(bench.sources.iter().map(|(n, _)| n.clone()));
        }
        Simulator::Verilator => {
            args.extend(
                ["--binary", "--timing", "-O3", "-j", "2", "--Mdir", "obj", "-o", "bench", "--top-module"]
                    .map(String::from),
            );
            args.extend([bench.top.clone(), "-I.".into()]);
            if bench.trace {
                args.extend(["--trace".into(), "-DTB_TRACE".into()]);
            }
            args.extend(bench.defines.iter().map(|d| format!("-D{d}")));
            args.extend(bench.verilator_config.iter().map(|(n, _)| n.clone()));
            args.extend(bench.sources.iter().map(|(n, _)| n.clone()));
        }
    }
    args
}

/// One lock per cache entry: parallel tests of one process build it once.
fn entry_lock(key: &Path) -> Arc<Mutex<()>> {
    static LOCKS: Memo<PathBuf, Arc<Mutex<()>>> = Memo::new();
    LOCKS.get_or(key.to_path_buf(), || Ok(Default::default())).expect("making a lock cannot fail")
}

/// FNV-1a hash of the parts of a build: the key of its cache entry.
#[derive(Clone, Copy, Debug)]
pub struct BuildKey(u64);

impl Default for BuildKey {
    fn default() -> Self {
        BuildKey(0xCBF2_9CE4_8422_2325)
    }
}

impl BuildKey {
    /// Adds one part (separated from the next, so ("ab","c") and ("a","bc") differ).
    pub fn add(&mut self, bytes: &[u8]) -> &mut Self {
        fnv1a(&mut self.0, bytes);
        self
    }
}

/// A build cached in `target/sim-cache/KIND/NAME-KEY/`: returns that
/// directory, after `make` has filled it if it was not there (`make` gets a
/// private directory, moved into place once it returns `Ok`, so a concurrent
/// process never sees a half-built entry; a `built.ok` stamp marks a
/// complete one). Parallel callers in one process build an entry once.
pub fn cached_build(kind: &str, name: &str, key: BuildKey, make: impl FnOnce(&Path) -> Result<()>) -> Result<PathBuf> {
    let cache = target_dir().join("sim-cache").join(kind);
    let dir = cache.join(format!("{name}-{:016x}", key.0));
    let lock = entry_lock(&dir);
    let _guard = lock.lock().unwrap_or_else(|e| e.into_inner());
    let stamp = dir.join("built.ok");
    if stamp.is_file() {
        return Ok(dir);
    }
    std::fs::create_dir_all(&cache).with_context(|| format!("cannot create {}", cache.display()))?;
    let tmp = cache.join(format!(".{name}-{:016x}.tmp{}", key.0, std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp)?;
    make(&tmp)?;
    std::fs::write(tmp.join("built.ok"), "")?;
    if std::fs::rename(&tmp, &dir).is_err() {
        // Another process finished the same build first: use it.
        let _ = std::fs::remove_dir_all(&tmp);
        if !stamp.is_file() {
            bail!("cannot move {} into place", tmp.display());
        }
    }
    Ok(dir)
}

/// Writes the sources and configuration files of `bench` into `dir`.
pub fn write_sources(bench: &Bench, dir: &Path) -> Result<()> {
    for (n, t) in bench.sources.iter().chain(&bench.includes).chain(&bench.verilator_config) {
        std::fs::write(dir.join(n), t).with_context(|| format!("cannot write {n}"))?;
    }
    Ok(())
}

/// Adds the sources and configuration files of `bench` to `key`.
pub fn key_sources(bench: &Bench, key: &mut BuildKey) {
    for (n, t) in bench.sources.iter().chain(&bench.includes).chain(&bench.verilator_config) {
        key.add(n.as_bytes()).add(t.as_bytes());
    }
}

/// Verilator `--lint-only -Wall --timing` on `bench` (its sources,
/// includes and waiver files, written into `dir`; `-DTB_TRACE` as well when
/// the bench is traced): `Ok` with the command line when it is clean, an
/// error with Verilator's messages when it warns or fails.
pub fn lint(bench: &Bench, dir: &Path) -> Result<String> {
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    write_sources(bench, dir)?;
    let mut args: Vec<String> = ["--lint-only", "-Wall", "--timing", "-I.", "--top-module"].map(String::from).to_vec();
    args.push(bench.top.clone());
    let mut defines = bench.defines.clone();
    if bench.trace && !defines.iter().any(|d| d == "TB_TRACE") {
        defines.push("TB_TRACE".into());
    }
    args.extend(defines.iter().map(|d| format!("-D{d}")));
    args.extend(bench.verilator_config.iter().chain(&bench.sources).map(|(n, _)| n.clone()));
    let out = Command::new("verilator").args(&args).current_dir(dir).output().context("cannot run verilator")?;
    let msg = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    let line = format!("verilator {} (in {})", args.join(" "), dir.display());
    if !out.status.success() || msg.contains("%Warning") || msg.contains("%Error") {
        bail!("{line}:\n{msg}");
    }
    Ok(line)
}

/// Runs `tool` with `args` in `dir`, its output saved to `dir/log`; an error
/// (with the output's tail) if it fails.
pub fn run_tool(tool: &str, args: &[String], dir: &Path, log: &str, what: &str) -> Result<()> {
    let out = Command::new(tool)
        .args(args)
        .current_dir(dir)
        .output()
        .with_context(|| format!("cannot run {tool}"))?;
    std::fs::write(dir.join(log), [&out.stdout[..], &out.stderr[..]].concat())?;
    if !out.status.success() {
        bail!(
            "{tool} failed to build {what} (log: {}):\n{}",
            dir.join(log).display(),
            tail(&String::from_utf8_lossy(&[&out.stdout[..], &out.stderr[..]].concat()), 40)
        );
    }
    Ok(())
}

/// Version line of `tool` (`tool arg`), or empty: part of build keys.
pub fn version_of(tool: &str, arg: &str) -> String {
    Command::new(tool)
        .arg(arg)
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).lines().next().unwrap_or("").to_string())
        .unwrap_or_default()
}

/// Builds `bench` for `sim`, or returns the cached build.
pub fn build(sim: Simulator, bench: &Bench) -> Result<Compiled> {
    require(sim)?;
    let args = build_args(sim, bench);
    let mut key = BuildKey::default();
    key.add(tool_version(sim).as_bytes());
    for a in &args {
        key.add(a.as_bytes());
    }
    key_sources(bench, &mut key);
    let tool = match sim {
        Simulator::Icarus => "iverilog",
        Simulator::Verilator => "verilator",
    };
    let dir = cached_build(sim.name(), &bench.name, key, |tmp| {
        write_sources(bench, tmp)?;
        run_tool(tool, &args, tmp, "build.log", &bench.name)
    })?;
    let exe = match sim {
        Simulator::Icarus => dir.join("bench.vvp"),
        Simulator::Verilator => dir.join("obj").join("bench"),
    };
    Ok(Compiled { sim, dir, exe })
}

fn tail(s: &str, n: usize) -> String {
    let lines: Vec<&str> = s.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

impl Compiled {
    fn command(&self, plusargs: &[String], workdir: &Path) -> Command {
        let mut cmd = match self.sim {
            Simulator::Icarus => {
                let mut c = Command::new("vvp");
                c.arg("-n").arg(&self.exe);
                c
            }
            Simulator::Verilator => Command::new(&self.exe),
        };
        cmd.args(plusargs.iter().map(|p| format!("+{p}"))).current_dir(workdir);
        cmd
    }

    /// Runs the bench with `plusargs` (each without the leading `+`) in
    /// `workdir`; returns its standard output. Fails on a non-zero exit.
    pub fn run(&self, plusargs: &[String], workdir: &Path) -> Result<String> {
        let out = self.command(plusargs, workdir).output().with_context(|| format!("cannot run {}", self.exe.display()))?;
        self.finish(out)
    }

    /// Starts the bench like [`Compiled::run`] without waiting; finish with [`Compiled::wait`].
    pub fn spawn(&self, plusargs: &[String], workdir: &Path) -> Result<std::process::Child> {
        self.command(plusargs, workdir)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .with_context(|| format!("cannot run {}", self.exe.display()))
    }

    /// Starts the bench like [`Compiled::spawn`] with its standard input
    /// piped too, for benches that talk to their caller (`tb/uart_line_tb.v`).
    pub fn spawn_piped(&self, plusargs: &[String], workdir: &Path) -> Result<std::process::Child> {
        self.command(plusargs, workdir)
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::inherit())
            .spawn()
            .with_context(|| format!("cannot run {}", self.exe.display()))
    }

    /// Waits for a bench started by [`Compiled::spawn`]; as [`Compiled::run`].
    pub fn wait(&self, child: std::process::Child) -> Result<String> {
        let out = child.wait_with_output().with_context(|| format!("waiting for {}", self.exe.display()))?;
        self.finish(out)
    }

    fn finish(&self, out: std::process::Output) -> Result<String> {
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        if !out.status.success() {
            bail!(
                "{} bench {} exited with {}:\n{}\n{}",
                self.sim.name(),
                self.exe.display(),
                out.status,
                tail(&stdout, 20),
                tail(&String::from_utf8_lossy(&out.stderr), 20)
            );
        }
        // The shared preamble (tb/tb_files.vh) ends the run when a file is
        // missing; Verilog-2005 has no exit status for it, so it is read here.
        if let Some(l) = stdout.lines().find(|l| l.contains(".open_files: ")) {
            bail!("{} bench {} refused to run: {}", self.sim.name(), self.exe.display(), l.trim());
        }
        Ok(stdout)
    }
}

/// Verilog-2005 reserved words (IEEE 1364-2005 Annex B). An emitted
/// identifier equal to one of them is a syntax error in Icarus and Verilator
/// (Yosys accepts some, e.g. `small`).
pub const RESERVED_WORDS: &[&str] = &[
    "always", "and", "assign", "automatic", "begin", "buf", "bufif0", "bufif1", "case", "casex",
    "casez", "cell", "cmos", "config", "deassign", "default", "defparam", "design", "disable",
    "edge", "else", "end", "endcase", "endconfig", "endfunction", "endgenerate", "endmodule",
    "endprimitive", "endspecify", "endtable", "endtask", "event", "for", "force", "forever",
    "fork", "function", "generate", "genvar", "highz0", "highz1", "if", "ifnone", "incdir",
    "include", "initial", "inout", "input", "instance", "integer", "join", "large", "liblist",
    "library", "localparam", "macromodule", "medium", "module", "nand", "negedge", "nmos", "nor",
    "noshowcancelled", "not", "notif0", "notif1", "or", "output", "parameter", "pmos", "posedge",
    "primitive", "pull0", "pull1", "pulldown", "pullup", "pulsestyle_onevent",
    "pulsestyle_ondetect", "rcmos", "real", "realtime", "reg", "release", "repeat", "rnmos",
    "rpmos", "rtran", "rtranif0", "rtranif1", "scalared", "showcancelled", "signed", "small",
    "specify", "specparam", "strong0", "strong1", "supply0", "supply1", "table", "task", "time",
    "tran", "tranif0", "tranif1", "tri", "tri0", "tri1", "triand", "trior", "trireg", "unsigned",
    "use", "uwire", "vectored", "wait", "wand", "weak0", "weak1", "while", "wire", "wor", "xnor",
    "xor",
];

/// Declared names (`reg`/`wire`/port declarations) in `verilog` that are
/// reserved words — i.e. identifiers a Rust-HDL signal name turned into a
/// keyword. Returns (line number, name).
pub fn reserved_word_declarations(verilog: &str) -> Vec<(usize, String)> {
    let mut found = Vec::new();
    for (i, line) in verilog.lines().enumerate() {
        let t = line.trim_start();
        let rest = ["reg ", "wire ", "input ", "output "].iter().find_map(|k| t.strip_prefix(k));
        if let Some(rest) = rest {
            // The declared name is the last identifier before ';'.
            let decl = rest.split(';').next().unwrap_or("");
            if let Some(name) = decl.split(|c: char| c.is_whitespace() || c == ']').rfind(|s| !s.is_empty()) {
                if RESERVED_WORDS.contains(&name) {
                    found.push((i + 1, name.to_string()));
                }
            }
        }
    }
    found
}
