//! Requests through the serial protocol, back to back, on every simulator:
//! [`drive`] on any [`Ports`] (the native and the Verilated model),
//! [`run_compiled`] on the request testbench `tb/rti_req_tb.v` (Icarus).
//! One entry for all of them: `super::dut::Dut::run`.
//!
//! Each request (15 input words) is sent one word per cycle, then the start
//! strobe; the driver waits for `done_o` and sends the next request's first
//! word in the cycle after it. It measures each latency (start strobe to
//! `done_o`) itself: nothing here knows the design's latencies. The native
//! driver and `tb/rti_req_tb.v` follow the same cycle rules (cycle 0 is a
//! reset cycle; inputs are applied after sampling the outputs of a cycle).
use super::rti_driver::{CycleIn, NativePorts, Ports};
use super::verilog::{Bench, Compiled};
use raytri_spec::config::Config;
use raytri_spec::{Request, Response};
use anyhow::{bail, Context, Result};
use std::io::Write;
use std::path::Path;

/// Cycles to wait for `done_o` before declaring the unit hung.
pub const TIMEOUT: u32 = 1000;

/// The reactive request driver, on any simulator's [`Ports`]: cycle 0 is a
/// reset cycle; each request is sent one word per cycle, then the start
/// strobe; the driver waits for `done_o` (at most [`TIMEOUT`] cycles) and
/// sends the next request's first word in the cycle after it; a few idle
/// cycles end the run.
pub fn drive(dut: &mut impl Ports, reqs: &[Request]) -> Result<Vec<Response>> {
    let word = |data| CycleIn { rst: false, av: true, data };
    let idle = CycleIn::default();
    dut.cycle(CycleIn { rst: true, av: false, data: 0 }); // cycle 0
    let mut out = Vec::with_capacity(reqs.len());
    for (n, w) in reqs.iter().enumerate() {
        for &x in w {
            dut.cycle(word(x));
        }
        dut.cycle(word(0)); // start strobe
        let mut waited = 1;
        let o = loop {
            let o = dut.outputs();
            if o.done {
                break o;
            }
            if waited > TIMEOUT {
                bail!("request {}: no done_o within {TIMEOUT} cycles of the start strobe", n + 1);
            }
            dut.cycle(idle);
            waited += 1;
        };
        out.push(Response { collision: o.collision, data: o.data, latency: waited });
        dut.cycle(idle); // the done cycle
    }
    // A few idle cycles, so a trace shows the outputs holding after done_o.
    for _ in 0..4 {
        dut.cycle(idle);
    }
    Ok(out)
}

/// Native model of configuration `cfg`, reactive driver. Optionally writes
/// a VCD of every signal.
pub fn run_native(cfg: &Config, reqs: &[Request], vcd: Option<&Path>) -> Result<Vec<Response>> {
    let mut dut = NativePorts::new(cfg, false, vcd)?;
    let out = drive(&mut dut, reqs);
    dut.finish();
    out
}

/// The request testbench.
pub const RTI_REQ_TB: &str = include_str!("tb/rti_req_tb.v");

/// The request testbench with the emitted `ray_triangle_intersection.v` of
/// configuration `cfg`.
pub fn bench(cfg: &Config, trace: bool) -> Bench {
    super::rti_driver::accelerator_bench(cfg, "rti_req_tb", RTI_REQ_TB, trace)
}

/// Runs `reqs` on a built request testbench in `workdir`.
pub fn run_compiled(bench: &Compiled, reqs: &[Request], workdir: &Path, vcd: Option<&Path>) -> Result<Vec<Response>> {
    std::fs::create_dir_all(workdir).with_context(|| format!("cannot create {}", workdir.display()))?;
    let vec_path = workdir.join("requests.txt");
    let out_path = workdir.join("responses.txt");
    {
        let f = std::fs::File::create(&vec_path).with_context(|| format!("cannot create {}", vec_path.display()))?;
        let mut w = std::io::BufWriter::new(f);
        for r in reqs {
            let line: Vec<String> = r.iter().map(|x| format!("{x:08x}")).collect();
            writeln!(w, "{}", line.join(" "))?;
        }
        w.flush()?;
    }
    let _ = std::fs::remove_file(&out_path);
    let mut args = vec![format!("vectors={}", vec_path.display()), format!("out={}", out_path.display())];
    args.push(format!("timeout={TIMEOUT}"));
    if let Some(v) = vcd {
        args.push(format!("vcd={}", v.display()));
    }
    bench.run(&args, workdir)?;
    let text = std::fs::read_to_string(&out_path)
        .with_context(|| format!("{} bench wrote no {}", bench.sim.name(), out_path.display()))?;
    let mut out = Vec::with_capacity(reqs.len());
    for (n, line) in text.lines().enumerate() {
        let f: Vec<&str> = line.split_whitespace().collect();
        match f.as_slice() {
            [c, d, l] => out.push(Response {
                collision: match *c {
                    "0" => false,
                    "1" => true,
                    _ => bail!("response {}: collision_o is {c:?}, not 0 or 1 ({line:?})", n + 1),
                },
                data: u32::from_str_radix(d, 16).with_context(|| format!("bad response line {line:?}"))?,
                latency: l.parse().with_context(|| format!("bad response line {line:?}"))?,
            }),
            ["x", c] => bail!("request {}: no done_o within {TIMEOUT} cycles (cycle {c})", n + 1),
            _ => bail!("bad response line {}: {line:?}", n + 1),
        }
    }
    if out.len() != reqs.len() {
        bail!("{} answered {} of {} requests", bench.sim.name(), out.len(), reqs.len());
    }
    Ok(out)
}
