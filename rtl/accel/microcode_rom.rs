//! `MicrocodeRom` — the sequencer's step register `pc` and the two microcode
//! ROMs it addresses (word layouts: `microcode.rs`).
//!
//! `pc_o` is a register loaded from `pc_d_i` at every rising edge of `clk`
//! (its reset value comes through `pc_d_i`: the top drives 0 while `rst` is
//! high); `issue_o` and `ctrl_o` are the ROM words at address `pc_o`,
//! combinational. Addresses past the program read 0 (no issue, no write, no
//! exit).
//!
//! Why one block. As a `DFF` and two Rust-HDL `ROM` widgets, every step
//! costs the native simulation two settling passes more per cycle (the
//! address crosses into the ROMs, the words back), and each ROM looks its
//! word up in a `BTreeMap`. Here the words follow `pc_o` in the same pass.
//! The hardware is the same: a 7-bit register and a case table, in Verilog
//! as in the model; the cross-simulation of the accelerator against Icarus
//! and Verilator proves the two equal. Like the `DFF` widget, the register
//! has an `initial` value, which nothing relies on (`rst` resets it).
use super::microcode::{Microcode, PC_BITS};
use crate::prelude::*;

/// Width of an issue word.
pub const ISSUE_BITS: usize = 17;
/// Width of a control word.
pub const CTRL_BITS: usize = 20;

#[derive(LogicBlock)]
pub struct MicrocodeRom {
    pub clk: Signal<In, Clock>,
    /// Step of the next cycle.
    pub pc_d_i: Signal<In, Bits<PC_BITS>>,
    /// Step executing this cycle.
    pub pc_o: Signal<Out, Bits<PC_BITS>>,
    /// Issue word of step `pc_o`.
    pub issue_o: Signal<Out, Bits<ISSUE_BITS>>,
    /// Control word of step `pc_o`.
    pub ctrl_o: Signal<Out, Bits<CTRL_BITS>>,
    _issue: Vec<u32>,
    _ctrl: Vec<u32>,
}

impl MicrocodeRom {
    pub fn new(m: &Microcode) -> Self {
        assert_eq!(m.issue.len(), m.control.len(), "one issue and one control word per step");
        assert!(m.issue.len() <= 1 << PC_BITS, "program longer than the ROM");
        assert!(m.issue.iter().all(|&w| w >> ISSUE_BITS == 0) && m.control.iter().all(|&w| w >> CTRL_BITS == 0));
        Self {
            clk: Default::default(),
            pc_d_i: Default::default(),
            pc_o: Default::default(),
            issue_o: Default::default(),
            ctrl_o: Default::default(),
            _issue: m.issue.clone(),
            _ctrl: m.control.clone(),
        }
    }
}

impl Logic for MicrocodeRom {
    fn update(&mut self) {
        if self.clk.pos_edge() {
            self.pc_o.next = self.pc_d_i.val();
        }
        let a = self.pc_o.val().index();
        self.issue_o.next = (self._issue.get(a).copied().unwrap_or(0) as u64).into();
        self.ctrl_o.next = (self._ctrl.get(a).copied().unwrap_or(0) as u64).into();
    }

    fn connect(&mut self) {
        self.pc_o.connect();
        self.issue_o.connect();
        self.ctrl_o.connect();
    }

    fn hdl(&self) -> Verilog {
        let cases: String = self
            ._issue
            .iter()
            .zip(&self._ctrl)
            .enumerate()
            .map(|(k, (i, c))| {
                format!(
                    "    {PC_BITS}'d{k}: begin issue_o = {ISSUE_BITS}'h{i:x}; ctrl_o = {CTRL_BITS}'h{c:x}; end\n"
                )
            })
            .collect();
        Verilog::Custom(format!(
            "\
initial begin
   pc_o = {PC_BITS}'d0;
end

always @(posedge clk) begin
   pc_o <= pc_d_i;
end

always @(*) begin
   case (pc_o)
{cases}    default: begin issue_o = {ISSUE_BITS}'h0; ctrl_o = {CTRL_BITS}'h0; end
   endcase
end
"
        ))
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "pc".into(),
            clock: "clk".into(),
            inputs: vec!["pc_d_i".into()],
            outputs: vec!["pc_o".into()],
        }]
    }
}
