//! Planted bugs: for every property of a design, at least one mutation of
//! the emitted Verilog (a bug a designer could make) or of the harness's
//! view of the design (a latency, a rule, a step the properties are checked
//! against) under which that property must fail. `testbench/formal.rs` runs
//! each and requires a counterexample, and checks that every property of
//! the default design, of `small` and of `fast` has one, so a property that
//! cannot fail (a lost label, a vacuous assertion) is an error.
use super::catalogue::properties;
pub use super::design::Mutant;
use super::design::edit_module;
use super::design::Design;
use anyhow::{anyhow, Result};

fn top(d: &mut Design, from: &str, to: &str) -> Result<()> {
    let t = d.top.clone();
    edit_module(d, &t, from, to)
}

fn fpu(d: &mut Design, from: &str, to: &str) -> Result<()> {
    let t = format!("{}__fpu", d.top);
    edit_module(d, &t, from, to)
}

/// Every planted bug there is; [`for_design`] picks those whose property
/// the design has.
pub fn all() -> Vec<Mutant> {
    vec![
        Mutant {
            prop: "p_done_pulse",
            what: "the Done state raises done again: done_o high two cycles in a row",
            edit: |d| top(d, "state$d = State$Load;\n                end\n            default:", "state$d = State$Load;\n                    done$d = 1'b1;\n                end\n            default:"),
        },
        Mutant {
            prop: "p_reset_outputs",
            what: "rst no longer clears data_o",
            edit: |d| top(d, "            collision$d = 1'b0;\n            data$d = 32'h0;\n        end", "            collision$d = 1'b0;\n        end"),
        },
        Mutant {
            prop: "p_done_after_load",
            what: "WaitStart starts the run without the start strobe",
            edit: |d| {
                top(d, "State$WaitStart:\n                begin\n                    if (data_av_i) begin", "State$WaitStart:\n                begin\n                    if (1'b1) begin")
            },
        },
        Mutant {
            prop: "p_noise_ignored",
            what: "while running, a word on data_i (data_av_i high) is written over the register the step writes",
            edit: |d| top(d, "rf$we_i = ucode$we_o;", "rf$we_i = ucode$we_o | data_av_i;\n                    if (data_av_i) rf$wd_i = data_i;"),
        },
        Mutant {
            prop: "p_exit_latency",
            what: "the harness expects the hit one cycle later than the schedule gives it",
            edit: |d| {
                let e = d.exits.iter_mut().find(|e| e.hit).ok_or_else(|| anyhow!("no hit exit"))?;
                e.latency += 1;
                Ok(())
            },
        },
        Mutant {
            prop: "p_result_hold",
            what: "data_o takes 1 in every Run cycle, not only with done_o",
            edit: |d| top(d, "        data$d = data$q;\n", "        data$d = data$q;\n        if (state$q == State$Run) data$d = 32'h1;\n"),
        },
        Mutant { prop: "p_miss_inf", what: "a miss reports 0x7F800001", edit: |d| top(d, "pos_inf = 32'h7f800000;", "pos_inf = 32'h7f800001;") },
        Mutant {
            prop: "i_start_in_run",
            what: "the Done state starts the FPU",
            edit: |d| top(d, "State$Done:\n                begin\n", "State$Done:\n                begin\n                    fpu$start_i = 1'b1;\n"),
        },
        Mutant {
            prop: "i_one_result_per_cycle",
            what: "the harness's FPU takes one cycle more for an add than the schedule was made for",
            edit: |d| {
                d.fpu_latency[0] += 1;
                Ok(())
            },
        },
        Mutant {
            prop: "i_div_interval",
            what: "the harness requires 63 cycles between divisions (more than two back-to-back transactions leave)",
            edit: |d| {
                d.div_interval = 63;
                Ok(())
            },
        },
        Mutant {
            prop: "i_busy_rules",
            what: "the harness makes an add block the FPU for two cycles, which the schedule does not allow for",
            edit: |d| {
                d.fpu_busy[0] = 2;
                Ok(())
            },
        },
        Mutant {
            prop: "i_ready_on_consume",
            what: "the harness says step 1 consumes an FPU result (none is due then)",
            edit: |d| {
                *d.consumes.get_mut(1).ok_or_else(|| anyhow!("no step 1"))? = true;
                Ok(())
            },
        },
        Mutant {
            prop: "i_pc_word_range",
            what: "the harness allows one step fewer than the schedule has",
            edit: |d| {
                d.steps -= 1;
                Ok(())
            },
        },
        Mutant {
            prop: "u_fpu_latency",
            what: "the harness expects an add one cycle later",
            edit: |d| {
                d.fpu_latency[0] += 1;
                Ok(())
            },
        },
        Mutant {
            prop: "u_fpu_reset",
            what: "rst no longer clears the FPU's result register",
            edit: |d| fpu(d, "            ready$d = 1'b0;\n            result$d = 32'h0;\n", "            ready$d = 1'b0;\n"),
        },
        Mutant {
            prop: "u_fpu_hold",
            what: "result_o flips its low bit whenever an operation is in S1",
            edit: |d| fpu(d, "        result_o = result$q;\n", "        result_o = result$q ^ {31'h0, s1_valid$q};\n"),
        },
        Mutant {
            prop: "p_overlap_isolated",
            what: "the shadow of the register file is copied into it while the unit computes",
            edit: |d| top(d, "rf$copy_i = 1'b0;", "rf$copy_i = data_av_i;"),
        },
    ]
    .into_iter()
    .chain(super::stream::mutants())
    .collect()
}

/// The planted bugs for the properties `d` has.
pub fn for_design(d: &Design) -> Vec<Mutant> {
    let props = properties(d);
    all().into_iter().filter(|m| props.iter().any(|p| p.name == m.prop)).collect()
}

/// The properties (not covers) of `d` that no planted bug targets.
pub fn uncovered(d: &Design) -> Vec<String> {
    let ms = all();
    properties(d).into_iter().filter(|p| !p.cover && !ms.iter().any(|m| m.prop == p.name)).map(|p| p.name).collect()
}
