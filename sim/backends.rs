//! The back ends behind the DUT interface (`dut.rs`): opening each one
//! ([`Backend::open_with`]) and the DUTs of the golden model, the native
//! Rust-HDL model, and the emitted Verilog under Icarus and Verilator (the
//! gate-level netlist's is `netlist/`).
use super::dut::{cold_name, golden_for, private_dir, Dut, Options, Played, WithOptions};
use super::rti_driver::{self, Trace};
use super::rti_requests;
use super::verilog::{self, Compiled, Simulator};
use super::verilated;
use super::backend::Backend;
use raytri_spec::config::Config;
use raytri_spec::{Request, Response};
use anyhow::Result;
use std::path::PathBuf;

/// Opening a DUT of a back end.
impl Backend {
    /// This back end as an [`OpenDut`] (default options).
    pub fn opener(self) -> WithOptions {
        WithOptions(self, Options::default())
    }

    /// Opens a DUT with the default options (cached builds, no VCD).
    pub fn open(self) -> Result<Box<dyn Dut>> {
        self.open_with(&Options::default())
    }

    /// Opens a DUT of configuration `opt.config`; builds what it needs
    /// (cached under target/).
    pub fn open_with(self, opt: &Options) -> Result<Box<dyn Dut>> {
        Ok(match self {
            Backend::Golden => Box::new(Golden { config: opt.config.clone() }),
            Backend::Native => Box::new(Native { vcd: opt.vcd.clone(), config: opt.config.clone() }),
            Backend::Icarus => Box::new(Icarus::new(opt)?),
            Backend::Verilator => Box::new(Verilator::new(opt)?),
            Backend::Netlist => Box::new(super::netlist::Netlist::open(opt, Default::default())?),
        })
    }
}

/// The golden model, with the cycle model of a configuration.
pub struct Golden {
    config: Config,
}

impl Dut for Golden {
    fn name(&self) -> String {
        "golden".into()
    }
    fn run(&mut self, reqs: &[Request]) -> Result<Vec<Response>> {
        Ok(golden_for(&self.config, reqs))
    }
}

/// The native Rust-HDL model: a fresh model per call.
pub struct Native {
    vcd: Option<PathBuf>,
    config: Config,
}

impl Dut for Native {
    fn name(&self) -> String {
        "native".into()
    }
    fn run(&mut self, reqs: &[Request]) -> Result<Vec<Response>> {
        rti_requests::run_native(&self.config, reqs, self.vcd.as_deref())
    }
    fn play(&mut self, trace: &Trace) -> Result<Played> {
        let n = rti_driver::run_native(&self.config, trace, self.vcd.as_deref())?;
        Ok(Played { log: n.log, violations: n.violations })
    }
}

/// The emitted Verilog under Icarus: the request testbench for
/// [`Dut::run`], the cycle-trace testbench for [`Dut::play`] (built on
/// first use), each run through files in a directory of its own.
pub struct Icarus {
    config: Config,
    req: Compiled,
    trace: Option<Compiled>,
    vcd: Option<PathBuf>,
    dir: PathBuf,
    remove: Option<PathBuf>,
}

impl Icarus {
    fn new(opt: &Options) -> Result<Icarus> {
        verilog::require(Simulator::Icarus)?;
        let mut b = rti_requests::bench(&opt.config, false);
        if opt.cold {
            b.name = cold_name(&b.name);
        }
        let req = verilog::build(Simulator::Icarus, &b)?;
        let vcd = opt.vcd.as_ref().map(|p| std::path::absolute(p).unwrap_or_else(|_| p.clone()));
        Ok(Icarus {
            config: opt.config.clone(),
            remove: opt.cold.then(|| req.dir.clone()),
            req,
            trace: None,
            vcd,
            dir: private_dir("icarus"),
        })
    }
}

impl Dut for Icarus {
    fn name(&self) -> String {
        "icarus".into()
    }
    fn run(&mut self, reqs: &[Request]) -> Result<Vec<Response>> {
        rti_requests::run_compiled(&self.req, reqs, &self.dir, self.vcd.as_deref())
    }
    fn play(&mut self, trace: &Trace) -> Result<Played> {
        if self.trace.is_none() {
            self.trace = Some(verilog::build(Simulator::Icarus, &rti_driver::bench(&self.config, false))?);
        }
        let b = self.trace.as_ref().expect("built");
        let log = rti_driver::run_compiled(b, trace, &self.dir, self.vcd.as_deref())?;
        Ok(Played { log, violations: vec![] })
    }
    fn build_dir(&self) -> Option<PathBuf> {
        Some(self.req.dir.clone())
    }
}

impl Drop for Icarus {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
        if let Some(d) = self.remove.take() {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}

/// The emitted Verilog, Verilated in process: a fresh model per call.
pub struct Verilator {
    lib: std::sync::Arc<verilated::Library>,
    vcd: Option<PathBuf>,
    remove: Option<PathBuf>,
}

impl Verilator {
    fn new(opt: &Options) -> Result<Verilator> {
        let trace = opt.vcd.is_some();
        let lib = if opt.cold {
            let mut b = rti_driver::verilated_bench(&opt.config, trace);
            b.name = cold_name(&b.name);
            verilated::build(&b)?
        } else {
            rti_driver::verilated_library(&opt.config, trace)?
        };
        Ok(Verilator { remove: opt.cold.then(|| lib.dir.clone()), lib, vcd: opt.vcd.clone() })
    }

    fn ports(&self) -> Result<rti_driver::VerilatedPorts> {
        rti_driver::VerilatedPorts::new(&self.lib, self.vcd.as_deref())
    }
}

impl Dut for Verilator {
    fn name(&self) -> String {
        "verilator".into()
    }
    fn run(&mut self, reqs: &[Request]) -> Result<Vec<Response>> {
        let mut p = self.ports()?;
        let out = rti_requests::drive(&mut p, reqs);
        p.finish();
        out
    }
    fn play(&mut self, trace: &Trace) -> Result<Played> {
        let mut p = self.ports()?;
        let log = rti_driver::play(&mut p, trace);
        p.finish();
        Ok(Played { log, violations: vec![] })
    }
    fn build_dir(&self) -> Option<PathBuf> {
        Some(self.lib.dir.clone())
    }
}

impl Drop for Verilator {
    fn drop(&mut self) {
        if let Some(d) = self.remove.take() {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}

