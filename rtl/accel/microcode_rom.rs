//! `MicrocodeRom` — the sequencer's step register `pc` and the two microcode
//! ROMs it addresses (word layouts: `microcode.rs`).
//!
//! `pc_o` is a register loaded from `pc_d_i` at every rising edge of `clk`
//! (its reset value comes through `pc_d_i`: the top drives 0 while `rst` is
//! high); the ROM words at address `pc_o` come out combinationally, one port
//! per microcode field (`NAME_o` for field `NAME` of the table in
//! `microcode.rs`, unpacked with that table). Addresses past the program read 0 (no issue, no write, no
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
//!
//! Run-length coded microcode (`Microcode::hold`, the sequential
//! schedules): entering entry `k` (the top asks for `pc_d_i = k`) loads a
//! hold counter with `hold[k]`; while it is not 0 the ROM puts out 0 words
//! (idle steps), counts down and keeps `pc_o`, unless the top asks for step
//! 0 (reset, exit, not running), which it always takes at once. Entry `k`'s
//! words come out in the cycle after the counter reaches 0. A plain
//! microcode (every `hold` 0) emits exactly the ROM above, with no counter.
use super::microcode::{self as mc, Field, Microcode, Word, CTRL_BITS, ISSUE_BITS, PC_BITS};
use crate::prelude::*;

/// Width of field `f`'s port.
const fn w(f: Field) -> usize {
    f.width as usize
}

#[derive(LogicBlock)]
pub struct MicrocodeRom {
    pub clk: Signal<In, Clock>,
    /// Step of the next cycle.
    pub pc_d_i: Signal<In, Bits<PC_BITS>>,
    /// Step executing this cycle.
    pub pc_o: Signal<Out, Bits<PC_BITS>>,
    // The issue word of step `pc_o`.
    pub issue_o: Signal<Out, Bit>,
    pub op_o: Signal<Out, Bits<{ w(mc::OP) }>>,
    pub src_a_o: Signal<Out, Bits<{ w(mc::SRC_A) }>>,
    pub abs_a_o: Signal<Out, Bit>,
    pub src_b_o: Signal<Out, Bits<{ w(mc::SRC_B) }>>,
    // The control word of step `pc_o`.
    pub we_o: Signal<Out, Bit>,
    pub waddr_o: Signal<Out, Bits<{ w(mc::WADDR) }>>,
    pub chk_mask_o: Signal<Out, Bits<{ w(mc::CHK_MASK) }>>,
    pub chk_group_o: Signal<Out, Bits<{ w(mc::CHK_GROUP) }>>,
    pub exit_o: Signal<Out, Bit>,
    pub last_o: Signal<Out, Bit>,
    pub exit_mask_o: Signal<Out, Bits<{ w(mc::EXIT_MASK) }>>,
    _issue: Vec<u32>,
    _ctrl: Vec<u32>,
    /// Idle steps before each entry (all 0: not coded).
    _hold: Vec<u32>,
    /// The hold counter (coded microcode only).
    _wait: u32,
}

/// Width of the hold counter for `hold`.
fn hold_bits(hold: &[u32]) -> u32 {
    32 - hold.iter().copied().max().unwrap_or(0).leading_zeros()
}

impl MicrocodeRom {
    pub fn new(m: &Microcode) -> Self {
        assert_eq!(m.issue.len(), m.control.len(), "one issue and one control word per step");
        assert_eq!(m.issue.len(), m.hold.len(), "one hold count per step");
        assert!(m.issue.len() <= 1 << PC_BITS, "program longer than the ROM");
        assert!(m.issue.iter().all(|&w| w >> ISSUE_BITS == 0) && m.control.iter().all(|&w| w >> CTRL_BITS == 0));
        Self {
            clk: Default::default(),
            pc_d_i: Default::default(),
            pc_o: Default::default(),
            issue_o: Default::default(),
            op_o: Default::default(),
            src_a_o: Default::default(),
            abs_a_o: Default::default(),
            src_b_o: Default::default(),
            we_o: Default::default(),
            waddr_o: Default::default(),
            chk_mask_o: Default::default(),
            chk_group_o: Default::default(),
            exit_o: Default::default(),
            last_o: Default::default(),
            exit_mask_o: Default::default(),
            _issue: m.issue.clone(),
            _ctrl: m.control.clone(),
            _hold: m.hold.clone(),
            _wait: 0,
        }
    }
}

impl Logic for MicrocodeRom {
    fn update(&mut self) {
        if self.clk.pos_edge() {
            if self._wait != 0 && self.pc_d_i.val().any() {
                self._wait -= 1;
            } else {
                self.pc_o.next = self.pc_d_i.val();
                self._wait = self._hold.get(self.pc_d_i.val().index()).copied().unwrap_or(0);
            }
        }
        let a = self.pc_o.val().index();
        let (iw, cw) = if self._wait != 0 {
            (0, 0)
        } else {
            (self._issue.get(a).copied().unwrap_or(0), self._ctrl.get(a).copied().unwrap_or(0))
        };
        let bits = |f: Field| -> u64 { f.get(if f.word == Word::Issue { iw } else { cw }) as u64 };
        self.issue_o.next = bits(mc::ISSUE) != 0;
        self.op_o.next = bits(mc::OP).into();
        self.src_a_o.next = bits(mc::SRC_A).into();
        self.abs_a_o.next = bits(mc::ABS_A) != 0;
        self.src_b_o.next = bits(mc::SRC_B).into();
        self.we_o.next = bits(mc::WE) != 0;
        self.waddr_o.next = bits(mc::WADDR).into();
        self.chk_mask_o.next = bits(mc::CHK_MASK).into();
        self.chk_group_o.next = bits(mc::CHK_GROUP).into();
        self.exit_o.next = bits(mc::EXIT) != 0;
        self.last_o.next = bits(mc::LAST) != 0;
        self.exit_mask_o.next = bits(mc::EXIT_MASK).into();
    }

    fn connect(&mut self) {
        self.pc_o.connect();
        self.issue_o.connect();
        self.op_o.connect();
        self.src_a_o.connect();
        self.abs_a_o.connect();
        self.src_b_o.connect();
        self.we_o.connect();
        self.waddr_o.connect();
        self.chk_mask_o.connect();
        self.chk_group_o.connect();
        self.exit_o.connect();
        self.last_o.connect();
        self.exit_mask_o.connect();
    }

    fn hdl(&self) -> Verilog {
        let cases: String = self
            ._issue
            .iter()
            .zip(&self._ctrl)
            .enumerate()
            .map(|(k, (i, c))| {
                format!(
                    "    {PC_BITS}'d{k}: begin iw = {ISSUE_BITS}'h{i:x}; cw = {CTRL_BITS}'h{c:x}; end\n"
                )
            })
            .collect();
        if self._hold.iter().any(|&h| h != 0) {
            return self.coded_hdl(&cases);
        }
        let (words, fields) = (words(), fields());
        Verilog::Custom(format!(
            "\
{words}
initial begin
   pc_o = {PC_BITS}'d0;
end

always @(posedge clk) begin
   pc_o <= pc_d_i;
end

always @(*) begin
   case (pc_o)
{cases}    default: begin iw = {ISSUE_BITS}'h0; cw = {CTRL_BITS}'h0; end
   endcase
{fields}end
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

impl MicrocodeRom {
    /// The Verilog of a run-length coded microcode: the ROM `cases` behind
    /// the hold counter.
    fn coded_hdl(&self, cases: &str) -> Verilog {
        let w = hold_bits(&self._hold);
        let holds: String = self
            ._hold
            .iter()
            .enumerate()
            .filter(|(_, &h)| h != 0)
            .map(|(k, h)| format!("    {PC_BITS}'d{k}: hold_d = {w}'d{h};\n"))
            .collect();
        let (words, fields) = (words(), fields());
        Verilog::Custom(format!(
            "\
{words}
reg [{wm}:0] hold_q;
reg [{wm}:0] hold_d;

initial begin
   pc_o = {PC_BITS}'d0;
   hold_q = {w}'d0;
end

always @(*) begin
   case (pc_d_i)
{holds}    default: hold_d = {w}'d0;
   endcase
end

always @(posedge clk) begin
   if ((hold_q != {w}'d0) && (pc_d_i != {PC_BITS}'d0)) begin
      hold_q <= hold_q - {w}'d1;
   end else begin
      pc_o <= pc_d_i;
      hold_q <= hold_d;
   end
end

always @(*) begin
   if (hold_q != {w}'d0) begin
      iw = {ISSUE_BITS}'h0;
      cw = {CTRL_BITS}'h0;
   end else begin
      case (pc_o)
{cases}       default: begin iw = {ISSUE_BITS}'h0; cw = {CTRL_BITS}'h0; end
      endcase
   end
{fields}end
",
            wm = w - 1
        ))
    }
}

/// The Verilog declarations of the two ROM words.
fn words() -> String {
    format!("reg [{}:0] iw;\nreg [{}:0] cw;\n", ISSUE_BITS - 1, CTRL_BITS - 1)
}

/// One assignment per microcode field, from the table.
fn fields() -> String {
    mc::ISSUE_FIELDS
        .iter()
        .chain(&mc::CONTROL_FIELDS)
        .map(|f| {
            let word = if f.word == Word::Issue { "iw" } else { "cw" };
            let bits = if f.width == 1 { format!("{}", f.lsb) } else { format!("{}:{}", f.msb(), f.lsb) };
            format!("   {}_o = {word}[{bits}];\n", f.name)
        })
        .collect()
}
