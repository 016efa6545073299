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
//! With the overlapped load (`Config::overlap_load`) it also holds a shadow
//! buffer of the 15 input words: `sw_i` writes `sd_i` to shadow word `sa_i`
//! at a rising edge, and `copy_i` copies the whole buffer into registers
//! 0‥14 at a rising edge — including a shadow word written at that same
//! edge, and overriding a write through the main port to those registers.
//! So the next transaction's words can arrive while the current one still
//! computes in the registers. Without it, none of these ports exists.
//!
//! Like Rust-HDL's own `RAM` widget, it is a custom-Verilog block with a
//! native model: the Verilog is a plain `reg [31:0] mem[0:31]` array (flip-
//! flops plus read multiplexers after synthesis; no reset — data, not
//! control state), and the cross-simulation of the whole accelerator against
//! Icarus and Verilator proves the model and the Verilog equal.
use crate::fpu::parts::Opt;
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
    /// The shadow buffer's write port and its copy into registers 0‥14
    /// (overlapped load only).
    pub sw_i: Opt<Signal<In, Bit>>,
    pub sa_i: Opt<Signal<In, Bits<4>>>,
    pub sd_i: Opt<Signal<In, Bits<32>>>,
    pub copy_i: Opt<Signal<In, Bit>>,
    _mem: Vec<Bits<32>>,
    /// The shadow buffer: 15 words, or none.
    _shadow: Vec<Bits<32>>,
}

/// Words in the shadow buffer: the 15 input words.
pub const SHADOW_WORDS: usize = 15;

impl RegFile {
    /// A register file of `depth` words (1‥32), with the shadow buffer of
    /// the overlapped load if `shadow` (then `depth` ≥ 15).
    pub fn new(depth: usize, shadow: bool) -> Self {
        assert!((1..=32).contains(&depth), "register file depth {depth} not in 1..=32");
        assert!(!shadow || depth >= SHADOW_WORDS, "a shadow buffer needs the 15 input registers");
        Self {
            clk: Default::default(),
            ra_i: Default::default(),
            rb_i: Default::default(),
            rd_a_o: Default::default(),
            rd_b_o: Default::default(),
            we_i: Default::default(),
            wa_i: Default::default(),
            wd_i: Default::default(),
            sw_i: Opt::when(shadow),
            sa_i: Opt::when(shadow),
            sd_i: Opt::when(shadow),
            copy_i: Opt::when(shadow),
            _mem: vec![Bits::default(); depth],
            _shadow: vec![Bits::default(); if shadow { SHADOW_WORDS } else { 0 }],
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
        if self.clk.pos_edge() && self.sw_i.is_some() {
            let sa = self.sa_i.val().index();
            if self.sw_i.val() && sa < SHADOW_WORDS {
                self._shadow[sa] = self.sd_i.val();
            }
            if self.copy_i.val() {
                self._mem[..SHADOW_WORDS].copy_from_slice(&self._shadow);
            }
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
        let (mut decl, mut copy) = (String::new(), String::new());
        if !self._shadow.is_empty() {
            // In the same block as the main port's write, after it, so that
            // the copy wins; each word takes a shadow write of this same
            // edge (the native model writes the buffer first, then copies it).
            decl = format!("reg [31:0] shadow [0:{}];\n\n", SHADOW_WORDS - 1);
            let words: String = (0..SHADOW_WORDS)
                .map(|i| format!("      mem[{i}] <= (sw_i && (sa_i == 4'd{i})) ? sd_i : shadow[{i}];\n"))
                .collect();
            copy = format!(
                "   if (sw_i && (sa_i < 4'd{n})) begin\n      shadow[sa_i] <= sd_i;\n   end\n   if (copy_i) begin\n{words}   end\n",
                n = SHADOW_WORDS
            );
        }
        Verilog::Custom(format!(
            "\
reg [31:0] mem [0:{last}];
{decl}
always @(*) begin
   rd_a_o = (ra_i < 6'd{depth}) ? mem[ra_i] : 32'd0;
   rd_b_o = (rb_i < 6'd{depth}) ? mem[rb_i] : 32'd0;
end

always @(posedge clk) begin
   if (we_i && (wa_i < 6'd{depth})) begin
      mem[wa_i] <= wd_i;
   end
{copy}end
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
