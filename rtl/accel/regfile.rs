//! `RegFile` — 32 × 32-bit register file: two combinational read ports, one
//! synchronous write port.
//!
//! Holds the 15 input words (written during the load phase, words 0‥14 in
//! load order) and every intermediate value of the algorithm (written from
//! the FPU's `result_o` at the steps the microcode says). A write at a rising
//! edge is visible on the read ports in the next cycle; reading and writing
//! the same register in one cycle reads the old value.
//!
//! Like Rust-HDL's own `RAM` widget, it is a custom-Verilog block with a
//! native model: the Verilog is a plain `reg [31:0] mem[0:31]` array (flip-
//! flops plus read multiplexers after synthesis; no reset — data, not
//! control state), and the cross-simulation of the whole accelerator against
//! Icarus and Verilator proves the model and the Verilog equal.
use rust_hdl::prelude::*;

#[derive(LogicBlock)]
pub struct RegFile {
    pub clk: Signal<In, Clock>,
    pub ra_i: Signal<In, Bits<5>>,
    pub rb_i: Signal<In, Bits<5>>,
    pub rd_a_o: Signal<Out, Bits<32>>,
    pub rd_b_o: Signal<Out, Bits<32>>,
    pub we_i: Signal<In, Bit>,
    pub wa_i: Signal<In, Bits<5>>,
    pub wd_i: Signal<In, Bits<32>>,
    _mem: [Bits<32>; 32],
}

impl Default for RegFile {
    fn default() -> Self {
        Self {
            clk: Default::default(),
            ra_i: Default::default(),
            rb_i: Default::default(),
            rd_a_o: Default::default(),
            rd_b_o: Default::default(),
            we_i: Default::default(),
            wa_i: Default::default(),
            wd_i: Default::default(),
            _mem: [Bits::default(); 32],
        }
    }
}

impl Logic for RegFile {
    fn update(&mut self) {
        if self.clk.pos_edge() && self.we_i.val() {
            self._mem[self.wa_i.val().index()] = self.wd_i.val();
        }
        self.rd_a_o.next = self._mem[self.ra_i.val().index()];
        self.rd_b_o.next = self._mem[self.rb_i.val().index()];
    }

    fn connect(&mut self) {
        self.rd_a_o.connect();
        self.rd_b_o.connect();
    }

    fn hdl(&self) -> Verilog {
        Verilog::Custom(
            "\
reg [31:0] mem [0:31];

always @(*) begin
   rd_a_o = mem[ra_i];
   rd_b_o = mem[rb_i];
end

always @(posedge clk) begin
   if (we_i) begin
      mem[wa_i] <= wd_i;
   end
end
"
            .into(),
        )
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "regfile_write".into(),
            clock: "clk".into(),
            inputs: vec!["we_i".into(), "wa_i".into(), "wd_i".into()],
            outputs: vec![],
        }]
    }
}
