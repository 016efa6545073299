//! Verilator in process: a Verilog top, Verilated into a C++ model,
//! compiled into a shared library and driven from Rust cycle by cycle —
//! no testbench, no vector files, no per-cycle text.
//!
//! # API (generic: any top whose ports are at most 64 bits wide)
//!
//! ```no_run
//! use raytri_sim::{verilated, verilog::Bench};
//! # fn main() -> anyhow::Result<()> {
//! let bench = Bench {
//!     name: "board".into(),             // cache entry name
//!     top: "board_top".into(),          // the Verilog top module = the model
//!     sources: vec![("board_top.v".into(), String::from("module board_top(…); …"))],
//!     includes: vec![],                 // files the sources `include`
//!     verilator_config: vec![],         // lint waivers (`.vlt`), if any
//!     defines: vec![],
//!     trace: false,                     // true: VCD support (`trace_to`)
//! };
//! let lib = verilated::build(&bench)?;  // cached under target/sim-cache/verilated/
//! let mut m = lib.model();              // one model; as many as you like, one per thread
//! let clk = m.port("clk")?;             // a port by name (error if absent)
//! let rx = m.port("uart_rx")?;
//! let tx = m.port("uart_tx")?;
//! m.set(rx, 1);                         // inputs: the value, masked to the port's width
//! m.cycle(clk);                         // one clock cycle: falling edge + eval, rising edge + eval
//! let bit = m.get(tx);                  // outputs after the rising edge
//! m.eval();                             // or drive any edge yourself with set + eval
//! let mut now = [0u64; 1];              // the fast path: inputs, cycle, outputs in one call
//! m.step(clk, &[rx], &[0], &[tx], &mut now);
//! for p in lib.ports() { println!("{} {:?} {} bits", p.name, p.dir, p.width); }
//! # let _ = bit; Ok(()) }
//! ```
//!
//! - [`build`] Verilates `bench.top` (`verilator --cc -O3 --x-assign fast
//!   --x-initial fast`, `--trace` if `bench.trace`), generates the C shim
//!   below from the model's port list, compiles everything with `g++ -O3`
//!   into `libmodel.so` and loads it; the build is cached in
//!   `target/sim-cache/verilated/NAME-HASH/`, keyed by the sources, flags,
//!   Verilator's version and the shim's, and loaded once per process.
//! - [`Model`] is one instance (its own `VerilatedContext`): `Send`, so
//!   parallel threads each drive their own. `initial` blocks have run when
//!   [`Library::model`] returns.
//! - [`Model::cycle`] is the cycle rule of the harness' native driver
//!   (`sim/native.rs`): the inputs set before it are seen at the rising edge
//!   that ends the cycle; registered outputs then show the next cycle. It
//!   costs one eval instead of two where the Verilated code shows that the
//!   clock is used for its rising edge only (`one_eval_clocks`; listed in
//!   the build's `one_eval_clocks.txt`).
//! - [`ISOLATE_ASSIGNMENTS`]: a Verilator configuration to pass in
//!   `verilator_config` for Rust-HDL designs (twice as fast).
//! - [`Model::trace_to`] (a `trace: true` build) writes a VCD; each
//!   [`Model::cycle`] then dumps both edges, 10 ns per cycle.
//!
//! The C ABI of the shim (all `extern "C"`, `h` a model handle):
//! `rtv_abi()`, `rtv_port_count()`, `rtv_port_name(i)`, `rtv_port_width(i)`,
//! `rtv_port_dir(i)` (0 in, 1 out, 2 inout), `rtv_new()`, `rtv_free(h)`,
//! `rtv_set(h, i, u64)`, `rtv_get(h, i) -> u64`, `rtv_eval(h)`,
//! `rtv_cycle(h, clk)`, `rtv_step(h, clk, n_in, in_ports, in_values,
//! n_out, out_ports, out_values)`, `rtv_trace_open(h, path) -> int`,
//! `rtv_trace_dump(h, time_ps)`, `rtv_trace_close(h)`.
use super::verilog::{self, Bench, BuildKey, Simulator};
use anyhow::{anyhow, bail, Context, Result};
use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, Mutex, OnceLock};

/// Version of the shim below: part of the build key.
const ABI: u32 = 4;

/// Direction of a port.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dir {
    In,
    Out,
    InOut,
}

/// A port of the model.
#[derive(Clone, Debug)]
pub struct Port {
    pub name: String,
    pub width: u32,
    pub dir: Dir,
}

/// A port, looked up once by name ([`Model::port`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(transparent)]
pub struct PortId(u32);

type NewFn = unsafe extern "C" fn() -> *mut c_void;
type FreeFn = unsafe extern "C" fn(*mut c_void);
type SetFn = unsafe extern "C" fn(*mut c_void, u32, u64);
type GetFn = unsafe extern "C" fn(*mut c_void, u32) -> u64;
type CycleFn = unsafe extern "C" fn(*mut c_void, u32);
type StepFn = unsafe extern "C" fn(*mut c_void, u32, u32, *const u32, *const u64, u32, *const u32, *mut u64);
type SetTimeFn = unsafe extern "C" fn(*mut c_void, u64);
type OpenFn = unsafe extern "C" fn(*mut c_void, *const c_char) -> c_int;

/// A built and loaded model library.
pub struct Library {
    /// The cache directory of the build.
    pub dir: PathBuf,
    /// Built with VCD support.
    pub traced: bool,
    ports: Vec<Port>,
    new: NewFn,
    free: FreeFn,
    set: SetFn,
    get: GetFn,
    eval: FreeFn,
    cycle: CycleFn,
    step: StepFn,
    trace_open: OpenFn,
    trace_dump: SetTimeFn,
    trace_close: FreeFn,
    // Last: the functions above point into it.
    _lib: libloading::Library,
}

impl Library {
    /// The model's ports, in declaration order.
    pub fn ports(&self) -> &[Port] {
        &self.ports
    }

    /// A new instance, `initial` blocks run.
    pub fn model(self: &Arc<Self>) -> Model {
        // SAFETY: `new` comes from this library, which the model keeps alive.
        let h = unsafe { (self.new)() };
        assert!(!h.is_null(), "rtv_new failed");
        Model { lib: self.clone(), h, time: 0, tracing: false }
    }
}

/// One instance of a Verilated model.
pub struct Model {
    lib: Arc<Library>,
    h: *mut c_void,
    time: u64,
    tracing: bool,
}

// SAFETY: each model has its own VerilatedContext and is used by one thread
// at a time (`&mut self`); Verilator 5 supports models of distinct contexts
// on distinct threads.
unsafe impl Send for Model {}

/// Half a clock period in the VCD time base (picoseconds), as `sim/native.rs`.
const HALF_PERIOD_PS: u64 = 5_000;

impl Model {
    /// The port called `name`.
    pub fn port(&self, name: &str) -> Result<PortId> {
        self.lib.ports.iter().position(|p| p.name == name).map(|i| PortId(i as u32)).ok_or_else(|| {
            let names: Vec<&str> = self.lib.ports.iter().map(|p| p.name.as_str()).collect();
            anyhow!("the model has no port `{name}` (ports: {})", names.join(", "))
        })
    }

    /// The model's ports.
    pub fn ports(&self) -> &[Port] {
        &self.lib.ports
    }

    /// Sets input `p` to `v` (masked to its width); seen at the next eval.
    #[inline]
    pub fn set(&mut self, p: PortId, v: u64) {
        // SAFETY: `h` is live; the shim ignores indices out of range.
        unsafe { (self.lib.set)(self.h, p.0, v) }
    }

    /// The value of port `p` after the last eval.
    #[inline]
    pub fn get(&self, p: PortId) -> u64 {
        // SAFETY: as `set`.
        unsafe { (self.lib.get)(self.h, p.0) }
    }

    /// Evaluates the model (settles it after inputs changed).
    #[inline]
    pub fn eval(&mut self) {
        // SAFETY: as `set`.
        unsafe { (self.lib.eval)(self.h) }
    }

    /// One clock cycle on `clk`: `clk` low and eval (the inputs set before
    /// apply), then `clk` high and eval (the rising edge). With a trace
    /// open both edges are dumped.
    #[inline]
    pub fn cycle(&mut self, clk: PortId) {
        if self.tracing {
            self.set(clk, 0);
            self.eval();
            self.dump();
            self.set(clk, 1);
            self.eval();
            self.dump();
        } else {
            // SAFETY: as `set`.
            unsafe { (self.lib.cycle)(self.h, clk.0) }
        }
    }

    /// One call for a whole cycle: sets each input `ins[k].0` to
    /// `ins[k].1`, runs [`Model::cycle`] on `clk`, and reads each port of
    /// `outs` into `values` (as long as `outs`).
    #[inline]
    pub fn step(&mut self, clk: PortId, ins: &[PortId], in_values: &[u64], outs: &[PortId], values: &mut [u64]) {
        assert!(ins.len() == in_values.len() && outs.len() == values.len(), "step: lengths differ");
        if self.tracing {
            for (p, v) in ins.iter().zip(in_values) {
                self.set(*p, *v);
            }
            self.cycle(clk);
            for (p, v) in outs.iter().zip(values.iter_mut()) {
                *v = self.get(*p);
            }
            return;
        }
        // SAFETY: as `set`; the slices are valid for the lengths passed
        // (PortId is a transparent u32).
        unsafe {
            (self.lib.step)(
                self.h,
                clk.0,
                ins.len() as u32,
                ins.as_ptr() as *const u32,
                in_values.as_ptr(),
                outs.len() as u32,
                outs.as_ptr() as *const u32,
                values.as_mut_ptr(),
            )
        }
    }

    /// Dumps the signals at the current time; time advances half a period.
    fn dump(&mut self) {
        // SAFETY: as `set` (a no-op in a build without trace support).
        unsafe { (self.lib.trace_dump)(self.h, self.time) };
        self.time += HALF_PERIOD_PS;
    }

    /// Starts a VCD of every signal at `path` (needs a `trace: true` build).
    pub fn trace_to(&mut self, path: &Path) -> Result<()> {
        if !self.lib.traced {
            bail!("this Verilated model was built without trace support (Bench::trace)");
        }
        if let Some(d) = path.parent() {
            std::fs::create_dir_all(d).with_context(|| format!("cannot create {}", d.display()))?;
        }
        let c = CString::new(path.to_string_lossy().as_bytes()).context("VCD path with a NUL byte")?;
        // SAFETY: as `set`; `c` outlives the call (the shim copies it).
        let ok = unsafe { (self.lib.trace_open)(self.h, c.as_ptr()) };
        if ok != 0 {
            bail!("cannot open the VCD {}", path.display());
        }
        self.tracing = true;
        self.time = 0;
        self.dump();
        Ok(())
    }

    /// Flushes and closes the VCD, if one is open.
    pub fn finish_trace(&mut self) {
        if self.tracing {
            // SAFETY: as `set`.
            unsafe { (self.lib.trace_close)(self.h) };
            self.tracing = false;
        }
    }
}

impl Drop for Model {
    fn drop(&mut self) {
        self.finish_trace();
        // SAFETY: `h` came from `rtv_new` of this library and is freed once.
        unsafe { (self.lib.free)(self.h) }
    }
}

/// A Verilator configuration file that isolates the assignments to every
/// variable into blocks of their own (`isolate_assignments`, a scheduling
/// hint that does not change what the design computes). Rust-HDL emits one
/// `always @(*)` block per module that both drives a sub-block's inputs and
/// reads its outputs; Verilator sees a combinational loop through the block
/// (`UNOPTFLAT`) and settles it by iterating at run time, several times per
/// cycle. With the assignments isolated it orders them statically: the
/// accelerator's cycle costs about half as much.
pub const ISOLATE_ASSIGNMENTS: &str = "`verilator_config\n\
// sim/verilated.rs: static scheduling of Rust-HDL's combinational blocks\n\
isolate_assignments -module \"*\" -var \"*\"\n";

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

/// Libraries loaded by this process, by build directory.
fn loaded() -> &'static Mutex<HashMap<PathBuf, Arc<Library>>> {
    static L: OnceLock<Mutex<HashMap<PathBuf, Arc<Library>>>> = OnceLock::new();
    L.get_or_init(Default::default)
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
    let mut map = loaded().lock().unwrap_or_else(|e| e.into_inner());
    if let Some(l) = map.get(&dir) {
        return Ok(l.clone());
    }
    let lib = Arc::new(load(&dir, bench.trace)?);
    map.insert(dir, lib.clone());
    Ok(lib)
}

/// The ports declared in Verilator's model header (`VL_IN8(&clk,0,0);` …).
fn parse_ports(header: &str) -> Result<Vec<Port>> {
    let mut ports = vec![];
    for line in header.lines() {
        let t = line.trim();
        let Some(rest) = t.strip_prefix("VL_") else { continue };
        let (kind, rest) = match rest.split_once("(&") {
            Some(x) => x,
            None => continue,
        };
        let dir = if kind.starts_with("INOUT") {
            Dir::InOut
        } else if kind.starts_with("IN") {
            Dir::In
        } else if kind.starts_with("OUT") {
            Dir::Out
        } else {
            continue;
        };
        let f: Vec<&str> = rest.trim_end_matches(';').trim_end_matches(')').split(',').collect();
        if f.len() < 3 {
            bail!("cannot read the port declaration {t:?}");
        }
        if kind.ends_with('W') {
            bail!("port `{}` is wider than 64 bits: the in-process binding takes at most 64", f[0]);
        }
        let msb: u32 = f[1].trim().parse().with_context(|| format!("port line {t:?}"))?;
        let lsb: u32 = f[2].trim().parse().with_context(|| format!("port line {t:?}"))?;
        ports.push(Port { name: f[0].trim().to_string(), width: msb - lsb + 1, dir });
    }
    if ports.is_empty() {
        bail!("no ports found in the Verilated model header");
    }
    Ok(ports)
}

/// The C++ shim, with `@PORTS@` (the port table), `@SET@` and `@GET@`
/// (the switch cases) filled in per model.
const SHIM: &str = r#"// Generated by raytri (sim/verilated.rs): the C ABI of one Verilated model.
#include "Vmodel.h"
#include "Vmodel___024root.h"
#include "verilated.h"
#if VM_TRACE
#include "verilated_vcd_c.h"
#endif
#include <cstdint>
#include <memory>

namespace {
struct PortInfo { const char* name; uint32_t width; uint32_t dir; };
const PortInfo PORTS[] = {
@PORTS@
};
const uint32_t NPORTS = sizeof(PORTS) / sizeof(PORTS[0]);
struct Handle {
    std::unique_ptr<VerilatedContext> ctx;
    std::unique_ptr<Vmodel> m;
#if VM_TRACE
    std::unique_ptr<VerilatedVcdC> vcd;
#endif
};
inline uint64_t mask(uint32_t w) { return w >= 64 ? ~0ull : ((1ull << w) - 1); }
}

// The library is built with hidden visibility: only these are exported.
#define RTV_API __attribute__((visibility("default")))

extern "C" {
RTV_API uint32_t rtv_abi() { return @ABI@; }
RTV_API uint32_t rtv_port_count() { return NPORTS; }
RTV_API const char* rtv_port_name(uint32_t i) { return i < NPORTS ? PORTS[i].name : nullptr; }
RTV_API uint32_t rtv_port_width(uint32_t i) { return i < NPORTS ? PORTS[i].width : 0; }
RTV_API uint32_t rtv_port_dir(uint32_t i) { return i < NPORTS ? PORTS[i].dir : 0; }
RTV_API void* rtv_new() {
    Handle* h = new Handle;
    h->ctx.reset(new VerilatedContext);
#if VM_TRACE
    h->ctx->traceEverOn(true);
#endif
    h->m.reset(new Vmodel(h->ctx.get(), "TOP"));
    h->m->eval();
    return h;
}
RTV_API void rtv_free(void* p) {
    Handle* h = static_cast<Handle*>(p);
#if VM_TRACE
    if (h->vcd) h->vcd->close();
#endif
    h->m->final();
    delete h;
}
RTV_API void rtv_set(void* p, uint32_t i, uint64_t v) {
    Vmodel* m = static_cast<Handle*>(p)->m.get();
    switch (i) {
@SET@
    default: break;
    }
}
RTV_API uint64_t rtv_get(void* p, uint32_t i) {
    Vmodel* m = static_cast<Handle*>(p)->m.get();
    switch (i) {
@GET@
    default: return 0;
    }
}
RTV_API void rtv_eval(void* p) { static_cast<Handle*>(p)->m->eval(); }
RTV_API void rtv_cycle(void* p, uint32_t clk) {
    Handle* h = static_cast<Handle*>(p);
    Vmodel* m = h->m.get();
    switch (clk) {
@FAST@
    default: break;
    }
    (void)m;
    rtv_set(p, clk, 0);
    h->m->eval();
    rtv_set(p, clk, 1);
    h->m->eval();
}
RTV_API void rtv_step(void* p, uint32_t clk, uint32_t nin, const uint32_t* in_idx, const uint64_t* in_val,
                      uint32_t nout, const uint32_t* out_idx, uint64_t* out_val) {
    for (uint32_t k = 0; k < nin; ++k) rtv_set(p, in_idx[k], in_val[k]);
    rtv_cycle(p, clk);
    for (uint32_t k = 0; k < nout; ++k) out_val[k] = rtv_get(p, out_idx[k]);
}
RTV_API int rtv_trace_open(void* p, const char* path) {
#if VM_TRACE
    Handle* h = static_cast<Handle*>(p);
    h->vcd.reset(new VerilatedVcdC);
    h->m->trace(h->vcd.get(), 99);
    h->vcd->open(path);
    return h->vcd->isOpen() ? 0 : -1;
#else
    (void)p; (void)path;
    return -1;
#endif
}
RTV_API void rtv_trace_dump(void* p, uint64_t t) {
#if VM_TRACE
    Handle* h = static_cast<Handle*>(p);
    if (h->vcd) h->vcd->dump(t);
#else
    (void)p; (void)t;
#endif
}
RTV_API void rtv_trace_close(void* p) {
#if VM_TRACE
    Handle* h = static_cast<Handle*>(p);
    if (h->vcd) { h->vcd->close(); h->vcd.reset(); }
#else
    (void)p;
#endif
}
}
"#;

/// Clock inputs whose cycle can be one eval instead of two: the model acts
/// on their rising edge only and reads them nowhere else (checked in the
/// Verilated code), so clearing Verilator's record of the previous clock
/// value and evaluating with the clock high is the falling edge and the
/// rising edge at once (the inputs settle first, in Verilator's
/// input-combinational region, as they would at the falling edge).
fn one_eval_clocks(obj: &Path, ports: &[Port]) -> Result<Vec<String>> {
    let root = std::fs::read_to_string(obj.join("Vmodel___024root.h")).unwrap_or_default();
    let mut fast_code = String::new();
    for e in std::fs::read_dir(obj)? {
        let p = e?.path();
        let n = p.file_name().unwrap_or_default().to_string_lossy().to_string();
        if n.starts_with("Vmodel___024root__DepSet") && n.ends_with(".cpp") && !n.contains("Slow") {
            fast_code.push_str(&std::fs::read_to_string(&p)?);
        }
    }
    let code: String = fast_code.chars().filter(|c| !c.is_whitespace()).collect();
    Ok(ports
        .iter()
        .filter(|p| p.dir == Dir::In && p.width == 1)
        .filter(|p| {
            let prev = format!("__Vtrigrprev__TOP__{}", p.name);
            let rising = format!("((IData)(vlSelf->{})&(~(IData)(vlSelf->{prev})))", p.name);
            let record = format!("vlSelf->{prev}=vlSelf->{};", p.name);
            let uses = code.matches(&format!("vlSelf->{})", p.name)).count() + code.matches(&format!("vlSelf->{};", p.name)).count();
            root.contains(&format!("{prev};")) && code.matches(&rising).count() == 1 && code.contains(&record) && uses == 2
        })
        .map(|p| p.name.clone())
        .collect())
}

fn shim(ports: &[Port], fast: &[String]) -> String {
    let mut cycle = String::new();
    for (i, p) in ports.iter().enumerate() {
        if fast.contains(&p.name) {
            cycle.push_str(&format!(
                "    case {i}: m->rootp->__Vtrigrprev__TOP__{0} = 0; m->{0} = 1; m->eval(); return;\n",
                p.name
            ));
        }
    }
    let mut table = String::new();
    let mut set = String::new();
    let mut get = String::new();
    for (i, p) in ports.iter().enumerate() {
        let dir = match p.dir {
            Dir::In => 0,
            Dir::Out => 1,
            Dir::InOut => 2,
        };
        table.push_str(&format!("    {{\"{}\", {}, {dir}}},\n", p.name, p.width));
        if p.dir != Dir::Out {
            set.push_str(&format!("    case {i}: m->{} = v & mask({}); break;\n", p.name, p.width));
        }
        get.push_str(&format!("    case {i}: return m->{};\n", p.name));
    }
    SHIM.replace("@PORTS@", &table).replace("@SET@", &set).replace("@GET@", &get).replace("@ABI@", &ABI.to_string()).replace("@FAST@", &cycle)
}

/// Generates the shim and compiles the Verilated model with it into
/// `dir/libmodel.so` (`g++ -O3 -fPIC`, two compiles at a time).
fn compile(dir: &Path, trace: bool) -> Result<()> {
    let header = std::fs::read_to_string(dir.join("obj/Vmodel.h")).context("Verilator wrote no obj/Vmodel.h")?;
    let ports = parse_ports(&header)?;
    let fast = one_eval_clocks(&dir.join("obj"), &ports)?;
    std::fs::write(dir.join("obj/rtv_shim.cpp"), shim(&ports, &fast))?;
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

fn load(dir: &Path, traced: bool) -> Result<Library> {
    let path = dir.join("libmodel.so");
    // SAFETY: the library is our own build; its initialisers are Verilator's.
    let lib = unsafe { libloading::Library::new(&path) }.with_context(|| format!("cannot load {}", path.display()))?;
    macro_rules! sym {
        ($name:literal, $t:ty) => {{
            // SAFETY: the shim defines the symbol with this signature.
            let s: libloading::Symbol<$t> =
                unsafe { lib.get(concat!($name, "\0").as_bytes()) }.with_context(|| format!("{}: no {}", path.display(), $name))?;
            *s
        }};
    }
    let abi = sym!("rtv_abi", unsafe extern "C" fn() -> u32);
    // SAFETY: a function of the shim without arguments.
    let v = unsafe { abi() };
    if v != ABI {
        bail!("{}: shim ABI {v}, this program expects {ABI}", path.display());
    }
    let count = sym!("rtv_port_count", unsafe extern "C" fn() -> u32);
    let name = sym!("rtv_port_name", unsafe extern "C" fn(u32) -> *const c_char);
    let width = sym!("rtv_port_width", unsafe extern "C" fn(u32) -> u32);
    let dir_of = sym!("rtv_port_dir", unsafe extern "C" fn(u32) -> u32);
    let mut ports = vec![];
    // SAFETY: the shim's port table is static; names are NUL-terminated.
    unsafe {
        for i in 0..count() {
            ports.push(Port {
                name: CStr::from_ptr(name(i)).to_string_lossy().into_owned(),
                width: width(i),
                dir: match dir_of(i) {
                    0 => Dir::In,
                    1 => Dir::Out,
                    _ => Dir::InOut,
                },
            });
        }
    }
    Ok(Library {
        dir: dir.to_path_buf(),
        traced,
        ports,
        new: sym!("rtv_new", NewFn),
        free: sym!("rtv_free", FreeFn),
        set: sym!("rtv_set", SetFn),
        get: sym!("rtv_get", GetFn),
        eval: sym!("rtv_eval", FreeFn),
        cycle: sym!("rtv_cycle", CycleFn),
        step: sym!("rtv_step", StepFn),
        trace_open: sym!("rtv_trace_open", OpenFn),
        trace_dump: sym!("rtv_trace_dump", SetTimeFn),
        trace_close: sym!("rtv_trace_close", FreeFn),
        _lib: lib,
    })
}
