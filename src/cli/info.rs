//! `raytri info` — what the generated hardware is: the FPU's operations,
//! latencies and overlap rules (from `rtl::fpu`, the table its header
//! documents), and the accelerator's latency per exit and microprogram (from
//! the schedule it is built with).
use anyhow::Result;
use raytri_golden::fpu_ref::op_name;
use raytri_spec::config::{Origin, Scheduling};

#[derive(clap::Args)]
#[command(
    about = "Print the FPU's latencies and rules and the accelerator's latency per exit",
    long_about = "Prints the FPU's operations, latencies and overlap rules, and the accelerator's latency \
per exit of the algorithm (from the static schedule it is built with, rtl/accel/latency.rs; for a sequential schedule \
the golden cycle model's own count, golden/cycle.rs, must agree). --schedule also prints the microprogram, one line per cycle.\n\n\
--config NAME describes one of the generator's presets (default, small, fast, thesis, lanes): its parameters, \
its FPU's rules and its latency per exit."
)]
pub struct Args {
    /// Also print the accelerator's schedule, one line per cycle of the Run phase
    #[arg(long)]
    pub schedule: bool,
    #[command(flatten)]
    pub config: super::ConfigArg,
}

pub fn run(a: Args) -> Result<()> {
    let cfg = a.config.config;
    let f = cfg.fpu;
    let div_interval = f.div_interval();
    match &cfg.origin {
        Origin::Preset => println!("configuration `{}` (preset, spec/config.rs): {}", cfg.name, cfg.summary),
        o => println!("configuration `{}` ({}): {}", cfg.name, o.describe(), cfg.summary),
    }
    println!("  FPU pipeline depth       {} (add, sub, mul: start_i to ready_o, without the input stage)", f.depth);
    println!(
        "  FPU input stage          {}",
        if f.input_stage { "on (start_i, op_i, a_i, b_i registered; every operation one cycle more)" } else { "off" }
    );
    println!("  divider                  {} quotient bits a cycle ({} cycles a division)", f.div_bits, f.div_cycles());
    if f.mul_iterative() {
        println!("  multiplier               {} bits a cycle, iterative ({} cycles a product)", f.mul_bits, f.mul_cycles());
    } else {
        println!("  multiplier               the whole 24 x 24-bit product at once (pipelined)");
    }
    if f.div_blocking {
        println!("  blocking divider         divisor and fields read from the S1 registers (no op meanwhile)");
    }
    if f.prep_in_s2 {
        println!("  rounder                  exponent words computed in S2 (48 flip-flops fewer)");
    }
    println!("  forwarding               {}", if cfg.forwarding { "on (result_o straight to an operand)" } else { "off (results through the register file)" });
    println!(
        "  scheduling               {}",
        match cfg.scheduling {
            Scheduling::List => "list: operations overlap on the pipelined FPU",
            Scheduling::Sequential => "sequential (the thesis'): one FPU operation at a time, in program order",
        }
    );
    println!(
        "  overlapped load          {}",
        if cfg.overlap_load {
            "on (protocol extension: the next 15 words and strobe may come while computing)"
        } else {
            "off (SPEC §3)"
        }
    );
    println!(
        "  stream top               {} word(s) a beat, {} lane(s) (stream.words, stream.lanes)",
        cfg.stream.words, cfg.stream.lanes
    );
    println!();
    println!("fpu (Verilog module `fpu`, rtl/fpu/fpu.rs): IEEE-754 binary32, round to nearest even,");
    println!("subnormals supported, canonical NaN 0x7FC00000, flags {{NV, DZ, OF, UF, NX}}");
    println!();
    println!("  op_i  operation  latency  accepts a new operation");
    for code in 0..8u8 {
        let lat = f.latency(code);
        let (what, rate) = match code {
            0 => ("a + b", "every cycle (pipelined)".to_string()),
            1 => ("a - b", "every cycle (pipelined)".to_string()),
            2 if f.mul_iterative() => ("a * b", format!("iterative: no operation in the {} cycles after it", f.mul_busy())),
            2 => ("a * b", "every cycle (pipelined)".to_string()),
            3 if f.div_blocking => ("a / b", format!("iterative, blocking: no operation in the {} cycles after it", f.busy(3))),
            3 => ("a / b", format!("iterative: next div >= {div_interval} cycles later; other ops meanwhile")),
            4 => ("compare", "every cycle".to_string()),
            _ => ("reserved", "every cycle; result 0x7FC00000, flags NV".to_string()),
        };
        println!("  {code:>4}  {:<4} {what:<9} {lat:>4}     {rate}", op_name(code));
    }
    println!();
    println!("latency L: start_i high in cycle c -> ready_o high in cycle c + L; result_o/flags_o");
    println!("held until the next result. Simple protocol (always works): start in the cycle");
    println!("ready_o is high or later. Overlapping is allowed if (1) no two results fall due in");
    println!("the same cycle and (2) divisions start >= {div_interval} cycles apart.");
    if f.mul_iterative() {
        println!("(3) No operation of any kind starts in the {} cycles after a mul starts.", f.mul_busy());
    }
    if f.div_blocking {
        let n = if f.mul_iterative() { 4 } else { 3 };
        println!("({n}) No operation of any kind starts in the {} cycles after a div starts.", f.busy(3));
    }
    println!();
    let (s, m) = raytri_rtl::accel::schedule_of(&cfg);
    // A sequential schedule's latencies are counted again, independently, by
    // the golden cycle model; a list schedule's are the scheduler's alone
    // (its search is the design), recorded in rtl/generated/latencies.tsv.
    let model = (cfg.scheduling == raytri_spec::config::Scheduling::Sequential)
        .then(|| raytri_golden::cycle::sequential_table(&cfg));
    println!("ray_triangle_intersection (rtl/accel/): latency from the start strobe to done_o,");
    if cfg.overlap_load {
        println!("by exit of the algorithm (SPEC §2); with the overlapped load a back-to-back stream");
        println!("adds 1 cycle each (the next request's words and strobe come while computing):");
    } else {
        println!(
            "by exit of the algorithm (SPEC §2); a back-to-back stream adds {} load cycles each:",
            raytri_spec::latency::LOAD_CYCLES
        );
    }
    let mut disagree = false;
    for (name, e) in EXITS {
        let l = s.exit_step[&e] + 1;
        let note = match &model {
            Some(t) if t.of(e) == l => "  (the cycle model's count agrees)".into(),
            Some(t) => {
                disagree = true;
                format!("  (cycle model's count: {}: DISAGREES)", t.of(e))
            }
            None => String::new(),
        };
        println!("  {name:<30} {l:>3} cycles{note}");
    }
    println!(
        "  ({} FPU operations in {} steps{}, {} registers; the thesis: {} cycles for a hit)",
        s.issue_step.len(),
        s.steps.len(),
        if m.coded() { format!(", {} microcode words (run-length coded)", m.issue.len()) } else { String::new() },
        s.regs_used,
        raytri_spec::thesis::ASIC_WORST_CYCLES
    );
    if model.is_none() {
        println!("  (a list schedule: these are the scheduler's; simulation checks the design against them)");
    }
    let st = raytri_spec::latency::StreamFigures::new(&cfg, &raytri_rtl::accel::latency_table(&cfg));
    println!();
    println!(
        "ray_triangle_stream (SPEC §3a, rtl/accel/stream.rs): {} word(s) a beat (s_axis_tdata[{}:0], {} beat(s) a request),",
        cfg.stream.words,
        32 * cfg.stream.words - 1,
        cfg.stream.beats()
    );
    println!(
        "{} lane(s), each with a {}, so a free lane takes a beat a cycle; latency from the edge taking the last beat to the first sampling m_axis_tvalid:",
        cfg.stream.lanes,
        raytri_rtl::accel::stream_lane::buffer_name(cfg.stream.words)
    );
    for (name, e) in EXITS {
        println!("  {name:<30} {:>3} cycles   (II of a stream of these: {} cycles)", st.latency.of(e), raytri_rtl::emit::fmt_ii(st.interval(&cfg, e)));
    }
    println!(
        "  II, an unbroken stream of hits: {} cycles a request (the port alone allows one every {}; measured by testbench/stream.rs)",
        raytri_rtl::emit::fmt_ii(st.ii),
        cfg.stream.beats()
    );
    if a.schedule {
        println!();
        print!("{}", raytri_rtl::emit::schedule_listing_for(&cfg));
    }
    if disagree {
        anyhow::bail!("the sequential schedule and the cycle model's count (golden/cycle.rs) disagree for configuration `{}`", cfg.name);
    }
    Ok(())
}

/// The exits of SPEC §2 as the latency tables name them.
const EXITS: [(&str, raytri_spec::Exit); 5] = [
    ("a in (-eps, eps)  (parallel)", raytri_spec::Exit::Parallel),
    ("u < 0 or u > 1", raytri_spec::Exit::U),
    ("v < 0 or u + v > 1", raytri_spec::Exit::V),
    ("t > eps false", raytri_spec::Exit::T),
    ("hit", raytri_spec::Exit::Hit),
];
