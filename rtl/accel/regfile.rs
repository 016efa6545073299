//! `RegFile` — register file of `depth` 32-bit words (at most 32, 5-bit
//! addresses): two combinational read ports, one synchronous write port.
//!
//! Holds the 15 input words (written during the load phase, words 0‥14 in
//! load order) and every intermediate value of the algorithm (written from
//! the FPU's `result_o` at the steps the microcode says); the depth is what
//! the register allocation of the schedule needs. A write at a rising edge
//! is visible on the read ports in the next cycle; reading and writing the
//! same register in one cycle reads the old value. Addresses ≥ `depth` read
//! 0 and ignore writes (the microcode never uses them).
//!
//! Like Rust-HDL's own `RAM` widget, it is a custom-Verilog block with a
//! native model: the Verilog is a plain `reg [31:0] mem[0:31]` array (flip-
//! flops plus read multiplexers after synthesis; no reset — data, not
//! control state), and the cross-simulation of the whole accelerator against
//! Icarus and Verilator proves the model and the Verilog equal.
use crate::prelude::*;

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
    _mem: Vec<Bits<32>>,
}

impl RegFile {
    /// A register file of `depth` words (1‥32).
    pub fn new(depth: usize) -> Self {
        assert!((1..=32).contains(&depth), "register file depth {depth} not in 1..=32");
        Self {
            clk: Default::default(),
            ra_i: Default::default(),
            rb_i: Default::default(),
            rd_a_o: Default::default(),
            rd_b_o: Default::default(),
            we_i: Default::default(),
            wa_i: Default::default(),
            wd_i: Default::default(),
            _mem: vec![Bits::default(); depth],
        }
    }

    fn read(&self, a: usize) -> Bits<32> {
        self._mem.get(a).copied().unwrap_or_default()
    }
}

impl Logic for RegFile {
    fn update(&mut self) {
        let wa = self.wa_i.val().index();
        if self.clk.pos_edge() && self.we_i.val() && wa < self._mem.len() {
            self._mem[wa] = self.wd_i.val();
        }
        self.rd_a_o.next = self.read(self.ra_i.val().index());
        self.rd_b_o.next = self.read(self.rb_i.val().index());
    }

    fn connect(&mut self) {
        self.rd_a_o.connect();
        self.rd_b_o.connect();
    }

    fn hdl(&self) -> Verilog {
        let depth = self._mem.len();
        Verilog::Custom(format!(
            "\
reg [31:0] mem [0:{last}];

always @(*) begin
   rd_a_o = (ra_i < 6'd{depth}) ? mem[ra_i] : 32'd0;
   rd_b_o = (rb_i < 6'd{depth}) ? mem[rb_i] : 32'd0;
end

always @(posedge clk) begin
   if (we_i && (wa_i < 6'd{depth})) begin
      mem[wa_i] <= wd_i;
   end
end
",
            last = depth - 1
        ))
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
