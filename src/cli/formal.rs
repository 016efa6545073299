//! `raytri formal --out DIR` — proofs of the protocol, the sequencer and the
//! FPU's handshake (Yosys + ABC PDR), with a report and counterexample traces.
use anyhow::{bail, Result};
use raytri_flow::formal::{self, Design, Group, Options};
use std::path::PathBuf;

#[derive(clap::Args)]
#[command(
    about = "Prove the protocol, sequencer and FPU-handshake properties; write DIR/report.md and DIR/report.json",
    after_help = "Emits the accelerator's Verilog (DIR/rtl/ray_triangle_intersection.v), the accelerator with its \
FPU cut onto ports (DIR/rtl/rti_cut.v) and the property harness (DIR/rtl/formal_harness.sv: SystemVerilog \
immediate assertions and covers around the design, an abstract FPU with the real one's handshake timing, a \
two-copy harness for the noise property, the real FPU beside the abstract one). Yosys turns each property \
into an AIGER model (read_verilog -formal, flatten, write_aiger; the design's initial values removed: any \
power-up state, rst in the first cycle); ABC's `pdr` proves each assertion unbounded (`bmc3` to --depth if \
PDR gives up within --timeout: reported as bounded); each cover is searched with `bmc3` to --depth. A failed \
assertion's counterexample and each cover's witness are written as DIR/traces/NAME.vcd with a GTKWave save \
file DIR/traces/NAME.gtkw (relative paths) opening it on the ports. Needs yosys and yosys-abc (Debian: \
`apt-get install -y yosys`). Exits with an error if a property is not proved or a cover not reached.\n\n\
Groups: port (SPEC section 3, FPU abstracted), inside (sequencer and handshake, FPU abstracted), fpu (the \
real FPU), cover.\n\n--config NAME|FILE proves that configuration's design: its own exits and latencies, its FPU's \
latencies, division interval and busy rules (the iterative product, the blocking divider: the abstract FPU flags a \
start in a busy cycle, `i_busy_rules`, and the real FPU's harness keeps them), and for a configuration with the \
overlapped load that protocol's monitor and its own properties (`p_overlap_isolated`, the `c_overlap_*` covers).\n\n\
--port stream proves the stream top (SPEC section 3a) instead: every lane's core cut and replaced by an abstract \
core of SPEC section 3's protocol (its exit latencies, a result made of the request's tags), a host with free \
tvalid/tready and a reference count of requests; the properties s_* (no result without a request, none lost, none \
twice, request order, tvalid/tdata held while stalled, no beat without room, reset clears all), each proved with ABC's `dprove -j` (sequential reductions, then BDD reachability or PDR; \
unbounded), and the covers c_stream_*.\n\n\
Example: raytri formal --out target/formal --group port --config fast"
)]
pub struct Args {
    /// Output directory (created if missing)
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// BMC depth in cycles: for covers, and for assertions PDR does not decide
    /// [default: the forced reset, a load and the longest exit (two with the
    /// overlapped load) and 10 more, at least 100]
    #[arg(long, value_name = "N")]
    pub depth: Option<u32>,
    /// Only this group (repeatable): port, inside, fpu, cover; default: all
    #[arg(long, value_name = "NAME")]
    pub group: Vec<String>,
    /// Only this property (repeatable), e.g. p_done_pulse; default: every one of the groups
    #[arg(long, value_name = "NAME")]
    pub prop: Vec<String>,
    /// PDR time limit per property, seconds
    #[arg(long, value_name = "SECS", default_value_t = 300)]
    pub timeout: u32,
    /// Which top: `serial` (ray_triangle_intersection, SPEC §3) or `stream` (ray_triangle_stream,
    /// SPEC §3a: each lane's core cut and replaced by an abstract core; the configuration's
    /// [stream] lanes and words shape it)
    #[arg(long, default_value = "serial", value_parser = ["serial", "stream"])]
    pub port: String,
    #[command(flatten)]
    pub config: super::ConfigArg,
}

pub fn run(a: Args) -> Result<()> {
    let design = if a.port == "stream" { Design::stream_for_config(&a.config.config) } else { Design::for_config(&a.config.config) };
    let depth = a.depth.unwrap_or_else(|| design.cover_depth());
    if depth == 0 {
        bail!("--depth must be at least 1 cycle");
    }
    if a.timeout == 0 {
        bail!("--timeout must be at least 1 second");
    }
    let groups = a.group.iter().map(|g| Group::parse(g)).collect::<Result<Vec<_>>>()?;
    let opts = Options { out: a.out.clone(), design, groups, props: a.prop.clone(), depth, pdr_timeout: a.timeout, bmc_first: false, helpers: true };
    let invocation = std::iter::once("raytri".to_string()).chain(std::env::args().skip(1)).collect::<Vec<_>>().join(" ");
    let report = formal::run(&opts, &invocation, &|l| eprintln!("raytri formal: {l}"))?;
    let bad: Vec<String> = report
        .results
        .iter()
        .filter(|r| !r.outcome.ok())
        .map(|r| {
            let trace = r.vcd.as_ref().map(|p| format!(", trace {}", p.display())).unwrap_or_default();
            format!("{}: {}{trace}", r.prop.name, r.outcome_text())
        })
        .collect();
    println!(
        "{} of {} properties proved or covers reached in {:.1} s; wrote {} and {}",
        report.results.len() - bad.len(),
        report.results.len(),
        report.seconds,
        a.out.join("report.md").display(),
        a.out.join("report.json").display()
    );
    if !bad.is_empty() {
        bail!("not proved:\n  {}", bad.join("\n  "));
    }
    Ok(())
}
