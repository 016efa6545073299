//! `raytri info` — what the generated hardware is: the FPU's operations,
//! latencies and overlap rules (from `rtl::fpu`, the table its header documents).
use anyhow::Result;
use raytri::golden::fpu_ref::op_name;
use raytri::rtl::fpu::{DIV_INTERVAL, LATENCY};

#[derive(clap::Args)]
pub struct Args {}

pub fn run(_a: Args) -> Result<()> {
    println!("fpu (Verilog module `fpu`, rtl/fpu/fpu.rs): IEEE-754 binary32, round to nearest even,");
    println!("subnormals supported, canonical NaN 0x7FC00000, flags {{NV, DZ, OF, UF, NX}}");
    println!();
    println!("  op_i  operation  latency  accepts a new operation");
    for (code, &lat) in LATENCY.iter().enumerate() {
        let (what, rate) = match code {
            0 => ("a + b", "every cycle (pipelined)".to_string()),
            1 => ("a - b", "every cycle (pipelined)".to_string()),
            2 => ("a * b", "every cycle (pipelined)".to_string()),
            3 => ("a / b", format!("iterative: next div >= {DIV_INTERVAL} cycles later; other ops meanwhile")),
            4 => ("compare", "every cycle".to_string()),
            _ => ("reserved", "every cycle; result 0x7FC00000, flags NV".to_string()),
        };
        println!("  {code:>4}  {:<4} {what:<9} {lat:>4}     {rate}", op_name(code as u8));
    }
    println!();
    println!("latency L: start_i high in cycle c -> ready_o high in cycle c + L; result_o/flags_o");
    println!("held until the next result. Simple protocol (always works): start in the cycle");
    println!("ready_o is high or later. Overlapping is allowed if (1) no two results fall due in");
    println!("the same cycle and (2) divisions start >= {DIV_INTERVAL} cycles apart.");
    Ok(())
}
