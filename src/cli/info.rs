//! `raytri info` — what the generated hardware is: the FPU's operations,
//! latencies and overlap rules (from `rtl::fpu`, the table its header
//! documents), and the accelerator's latency per exit and microprogram (from
//! the schedule it is built with).
use anyhow::Result;
use raytri::golden::fpu_ref::op_name;

#[derive(clap::Args)]
#[command(
    about = "Print the FPU's latencies and rules and the accelerator's latency per exit",
    long_about = "Prints the FPU's operations, latencies and overlap rules, and the accelerator's latency \
per exit of the algorithm (from the static schedule it is built with; the cycle model of src/golden/cycle.rs \
must agree, which testbench/accel.rs checks). --schedule also prints the microprogram, one line per cycle."
)]
pub struct Args {
    /// Also print the accelerator's schedule, one line per cycle of the Run phase
    #[arg(long)]
    pub schedule: bool,
}

pub fn run(a: Args) -> Result<()> {
    println!("fpu (Verilog module `fpu`, rtl/fpu/fpu.rs): IEEE-754 binary32, round to nearest even,");
    println!("subnormals supported, canonical NaN 0x7FC00000, flags {{NV, DZ, OF, UF, NX}}");
    println!();
    println!("  op_i  operation  latency  accepts a new operation");
    let fpu = raytri::config::DEFAULT.fpu;
    #[allow(non_snake_case)]
    let DIV_INTERVAL = fpu.div_interval();
    for code in 0..8u8 {
        let lat = fpu.latency(code);
        let (what, rate) = match code {
            0 => ("a + b", "every cycle (pipelined)".to_string()),
            1 => ("a - b", "every cycle (pipelined)".to_string()),
            2 => ("a * b", "every cycle (pipelined)".to_string()),
            3 => ("a / b", format!("iterative: next div >= {DIV_INTERVAL} cycles later; other ops meanwhile")),
            4 => ("compare", "every cycle".to_string()),
            _ => ("reserved", "every cycle; result 0x7FC00000, flags NV".to_string()),
        };
        println!("  {code:>4}  {:<4} {what:<9} {lat:>4}     {rate}", op_name(code));
    }
    println!();
    println!("latency L: start_i high in cycle c -> ready_o high in cycle c + L; result_o/flags_o");
    println!("held until the next result. Simple protocol (always works): start in the cycle");
    println!("ready_o is high or later. Overlapping is allowed if (1) no two results fall due in");
    println!("the same cycle and (2) divisions start >= {DIV_INTERVAL} cycles apart.");
    println!();
    let (s, _) = raytri::rtl::accel::default_schedule();
    use raytri::rtl::accel::program::ExitKind;
    println!("ray_triangle_intersection (rtl/accel/): latency from the start strobe to done_o,");
    println!("by exit of the algorithm (SPEC §2); a back-to-back stream adds 16 load cycles each:");
    for (name, k) in [
        ("a in (-eps, eps)  (parallel)", ExitKind::Parallel),
        ("u < 0 or u > 1", ExitKind::U),
        ("v < 0 or u + v > 1", ExitKind::V),
        ("t > eps false", ExitKind::T),
        ("hit", ExitKind::Hit),
    ] {
        println!("  {name:<30} {:>3} cycles", s.exit_step[&k] + 1);
    }
    println!(
        "  ({} FPU operations in {} steps, {} registers; the thesis: 796 cycles for a hit)",
        s.issue_step.len(),
        s.steps.len(),
        s.regs_used
    );
    if a.schedule {
        println!();
        print!("{}", raytri::rtl::emit::schedule_listing());
    }
    Ok(())
}
