//! A loaded Verilated model: the library of one build ([`Library`], its
//! ports and the shim's functions, bound by `shim.rs`) and its instances
//! ([`Model`]), driven cycle by cycle through the shim's C ABI (the module
//! header of `verilated/mod.rs`).
use crate::native::HALF_PERIOD_PS;
use anyhow::{anyhow, bail, Context, Result};
use std::ffi::{c_char, c_int, c_void, CString};
use std::path::{Path, PathBuf};
use std::sync::Arc;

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

pub(super) type NewFn = unsafe extern "C" fn() -> *mut c_void;
pub(super) type FreeFn = unsafe extern "C" fn(*mut c_void);
pub(super) type SetFn = unsafe extern "C" fn(*mut c_void, u32, u64);
pub(super) type GetFn = unsafe extern "C" fn(*mut c_void, u32) -> u64;
pub(super) type CycleFn = unsafe extern "C" fn(*mut c_void, u32);
pub(super) type StepFn = unsafe extern "C" fn(*mut c_void, u32, u32, *const u32, *const u64, u32, *const u32, *mut u64);
pub(super) type SetTimeFn = unsafe extern "C" fn(*mut c_void, u64);
pub(super) type OpenFn = unsafe extern "C" fn(*mut c_void, *const c_char) -> c_int;

/// A built and loaded model library.
pub struct Library {
    /// The cache directory of the build.
    pub dir: PathBuf,
    /// Built with VCD support.
    pub traced: bool,
    pub(super) ports: Vec<Port>,
    pub(super) new: NewFn,
    pub(super) free: FreeFn,
    pub(super) set: SetFn,
    pub(super) get: GetFn,
    pub(super) eval: FreeFn,
    pub(super) cycle: CycleFn,
    pub(super) step: StepFn,
    pub(super) trace_open: OpenFn,
    pub(super) trace_dump: SetTimeFn,
    pub(super) trace_close: FreeFn,
    // Last: the functions above point into it.
    pub(super) _lib: libloading::Library,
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
