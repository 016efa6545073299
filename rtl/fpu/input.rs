//! `FpuInput` — what the FPU's S0 works on: its ports, passed through, or
//! (with the input stage, `FpuConfig::input_stage`) the ports of the cycle
//! before, registered.
//!
//! A block of its own rather than local variables of the FPU's logic: the
//! FPU's S0 reads these outputs in the statement that also reads the unpack
//! blocks' outputs, and a variable of that same combinational block would
//! tie the two together into a false loop for Verilator (UNOPTFLAT).
//!
//! `start_o` of the input stage is low in the cycle after a reset cycle
//! (`in_start` is reset by `rst`); the operands are data, not reset.
use super::parts::{self, Opt};
use crate::prelude::*;

#[derive(LogicBlock)]
pub struct FpuInput {
    /// The input stage's clock and reset (none without it).
    pub clk: Opt<Signal<In, Clock>>,
    pub rst: Opt<Signal<In, Bit>>,
    pub start_i: Signal<In, Bit>,
    pub op_i: Signal<In, Bits<3>>,
    pub a_i: Signal<In, Bits<32>>,
    pub b_i: Signal<In, Bits<32>>,
    pub start_o: Signal<Out, Bit>,
    pub op_o: Signal<Out, Bits<3>>,
    pub a_o: Signal<Out, Bits<32>>,
    pub b_o: Signal<Out, Bits<32>>,
    in_start: Opt<DFF<Bit>>,
    in_op: Opt<DFF<Bits<3>>>,
    in_a: Opt<DFF<Bits<32>>>,
    in_b: Opt<DFF<Bits<32>>>,
}

impl FpuInput {
    /// The ports passed through, or registered if `registered`.
    pub fn new(registered: bool) -> FpuInput {
        FpuInput {
            clk: Opt::when(registered),
            rst: Opt::when(registered),
            start_i: Default::default(),
            op_i: Default::default(),
            a_i: Default::default(),
            b_i: Default::default(),
            start_o: Default::default(),
            op_o: Default::default(),
            a_o: Default::default(),
            b_o: Default::default(),
            in_start: Opt::when(registered),
            in_op: Opt::when(registered),
            in_a: Opt::when(registered),
            in_b: Opt::when(registered),
        }
    }

    /// The one piece of the logic (see `parts.rs`).
    fn piece(&self) -> usize {
        if self.registered() {
            INPUT_REGISTERS
        } else {
            PORTS
        }
    }

    /// Registered: the input stage.
    pub fn registered(&self) -> bool {
        self.in_start.is_some()
    }
}

/// The pieces (`parts.rs`): S0 works on the ports themselves, or on the
/// input stage's registers.
const PORTS: usize = 0;
const INPUT_REGISTERS: usize = 1;

impl Logic for FpuInput {
    fn update(&mut self) {
        parts::piece!(FpuInput, [PORTS, INPUT_REGISTERS], self, self.piece(), update)
    }

    fn connect(&mut self) {
        parts::piece!(FpuInput, [PORTS, INPUT_REGISTERS], self, self.piece(), connect)
    }

    fn hdl(&self) -> Verilog {
        parts::piece!(FpuInput, [PORTS, INPUT_REGISTERS], self, self.piece(), hdl)
    }
}

// The ports themselves.
impl parts::Part<PORTS> for FpuInput {
    #[hdl_gen]
    fn update(&mut self) {
        self.start_o.next = self.start_i.val();
        self.op_o.next = self.op_i.val();
        self.a_o.next = self.a_i.val();
        self.b_o.next = self.b_i.val();
    }
}

// The input stage.
impl parts::Part<INPUT_REGISTERS> for FpuInput {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, in_start, in_op, in_a, in_b);
        self.in_start.d.next = self.start_i.val() & !self.rst.val();
        self.in_op.d.next = self.op_i.val();
        self.in_a.d.next = self.a_i.val();
        self.in_b.d.next = self.b_i.val();
        self.start_o.next = self.in_start.q.val();
        self.op_o.next = self.in_op.q.val();
        self.a_o.next = self.in_a.q.val();
        self.b_o.next = self.in_b.q.val();
    }
}
