//! `RayTriangleIntersection` — the accelerator (Verilog module
//! `ray_triangle_intersection`): one ray against one triangle, Möller–Trumbore
//! in binary32 (SPEC §2), fed over a 32-bit serial protocol (SPEC §3).
//!
//! Ports: `clk`, `rst` (synchronous, active high), `data_av_i`,
//! `data_i[31:0]` in; `done_o`, `collision_o`, `data_o[31:0]` out.
//!
//! Protocol. While loading, every rising edge with `data_av_i` high takes
//! `data_i` as the next of 15 words (O.x O.y O.z D.x D.y D.z V0.x … V2.z);
//! gaps are allowed. The next cycle with `data_av_i` high after the 15th word
//! is the start strobe (its `data_i` is ignored). While computing
//! `data_av_i` is ignored. `done_o` is high for exactly one cycle; from then
//! until the next result (or `rst`) `collision_o` is 1 on a hit and `data_o`
//! holds `t`, or `collision_o` is 0 and `data_o` is +∞ (`0x7F800000`) on a
//! miss. `data_av_i` is still ignored in the cycle `done_o` is high; the
//! first word of the next transaction may be presented in the cycle after
//! it or any later cycle. `rst` in any cycle returns the
//! unit to loading the first word with `done_o`, `collision_o`, `data_o` at 0.
//!
//! With the overlapped load (`Config::overlap_load`, a protocol extension;
//! the piece `OVERLAPPED_LOAD` below), `data_av_i` is not ignored while computing and in the done
//! cycle: from the cycle after a start strobe its words are the next
//! transaction's 15 words, then its start strobe, then ignored until that
//! transaction starts — in the cycle after `done_o` if the strobe came (that
//! cycle counts as its strobe: `data_av_i` there is ignored), else at its
//! strobe, the load going on after `done_o` where it stood.
//!
//! Latency, from the start strobe's cycle `s` to the cycle `done_o` is high:
//! see `Schedule::exit_step` (`raytri info --config NAME` prints the table);
//! it is a constant per exit of the algorithm because the whole computation
//! is a fixed microprogram.
//!
//! Configurations (`raytri_spec::config::Config`, [`RayTriangleIntersection::new`]):
//! the FPU is `Fpu::new(cfg.fpu)`, and the microprogram is scheduled with
//! that FPU's latencies and division interval, the configuration's
//! forwarding and its scheduling — the list schedule (operations overlap on
//! the pipelined FPU) or the thesis' sequential one (one operation in
//! flight, in program order; its long microprogram is run-length coded in
//! the ROM, `microcode_rom.rs`). Ports, protocol and arithmetic are the same
//! in every configuration; the default one is `Default`.
//!
//! Structure (how it maps onto the thesis' blocks): the thesis'
//! `rayTriangle_intersection` had one FPU behind a multiplexer and three
//! vector units (`sub_vector`, `dot_product`, `cross_product`), each with its
//! own FSM, sequenced by a 36-state top FSM. Here the three vector units are
//! three small programs (`program.rs`) that one *sequencer* runs from a
//! microcode ROM (`microcode.rs`), interleaved by a static scheduler
//! (`schedule.rs`) so the FPU's pipeline overlaps independent operations; the
//! multiplexer is the operand selection below, the vector units' operand
//! registers are the register file (`regfile.rs`), and the top FSM is the
//! four states of `State` (the thesis' 15 load states are the `word`
//! counter of `Load`).
use super::microcode::{self, Microcode};
use super::microcode_rom::MicrocodeRom;
use super::program::{moller_trumbore, Constant};
use super::regfile::RegFile;
use super::schedule::{schedule, Schedule};
use raytri_spec::config::Config;
use crate::fpu::parts::{self, Opt};
use crate::fpu::{code, Fpu};
use crate::prelude::*;
use std::sync::OnceLock;

pub use fsm::State;

/// The FSM's state type. Its own module because `LogicState` expands to code
/// naming Rust-HDL's own `Bits`, which the block files shadow.
mod fsm {
    use rust_hdl::prelude::*;

    /// The top FSM.
    #[derive(Copy, Clone, PartialEq, Eq, Debug, LogicState)]
    pub enum State {
        /// Taking the 15 input words, one per cycle with `data_av_i` high.
        Load,
        /// All words in; the next `data_av_i` is the start strobe, and microcode
        /// step 0 runs in that very cycle.
        WaitStart,
        /// Running microcode step `pc` (1, 2, …) every cycle until an exit.
        Run,
        /// `done_o` is high; `data_av_i` is still ignored (with the
        /// overlapped load: taken as in `Run`). Next: `Load` (with the
        /// overlapped load, `WaitStart` once the next 15 words are in).
        Done,
    }
}

/// The schedule and microcode of configuration `cfg`, computed once per
/// configuration (the list scheduler's search takes a moment).
pub fn schedule_of(cfg: &Config) -> &'static (Schedule, Microcode) {
    use std::collections::HashMap;
    use std::sync::Mutex;
    static S: OnceLock<Mutex<HashMap<Config, &'static (Schedule, Microcode)>>> = OnceLock::new();
    let mut map = S.get_or_init(Default::default).lock().unwrap_or_else(|e| e.into_inner());
    map.entry(cfg.clone()).or_insert_with(|| {
        let s = schedule(&moller_trumbore(), cfg);
        let m = microcode::encode(&s);
        Box::leak(Box::new((s, m)))
    })
}

/// The schedule and microcode of the default configuration (forwarding
/// on, list schedule).
pub fn default_schedule() -> &'static (Schedule, Microcode) {
    schedule_of(&raytri_spec::config::DEFAULT)
}

#[derive(LogicBlock)]
pub struct RayTriangleIntersection {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    /// `data_i` holds a word (or, after the 15th, the start strobe).
    pub data_av_i: Signal<In, Bit>,
    pub data_i: Signal<In, Bits<32>>,
    /// One-cycle pulse: the result is on `collision_o`/`data_o`.
    pub done_o: Signal<Out, Bit>,
    /// 1 on a hit.
    pub collision_o: Signal<Out, Bit>,
    /// `t` on a hit, +∞ on a miss.
    pub data_o: Signal<Out, Bits<32>>,
    pub fpu: Fpu,
    pub rf: RegFile,
    /// The microcode step `pc` executing this cycle (0 outside `Run`:
    /// invariant) and its ROM words (layout: `microcode.rs`).
    pub ucode: MicrocodeRom,
    /// FSM state (invariant: one of `State`'s four values).
    pub state: DFF<State>,
    /// Next input word to load: 0‥14 in `Load`, 0 elsewhere (invariant);
    /// with the overlapped load also counting in `Run` and `Done`.
    pub word: DFF<Bits<4>>,
    /// Misses recorded per exit group {T, V, U, Parallel} (bit 0 = Parallel).
    miss: DFF<Bits<4>>,
    done: DFF<Bit>,
    collision: DFF<Bit>,
    data: DFF<Bits<32>>,
    miss_next: Signal<Local, Bits<4>>,
    opa: Signal<Local, Bits<32>>,
    opb: Signal<Local, Bits<32>>,
    /// The microcode's constant operands (`SRC_ONE`, `SRC_EPSILON`) and the
    /// miss answer.
    one: Param<ONE, 32>,
    epsilon: Param<EPSILON, 32>,
    pos_inf: Param<{ code::INF }, 32>,
    // The overlapped load (`Config::overlap_load`, piece `OVERLAPPED_LOAD`). While the unit
    // computes (`Run`, `Done`), `word` counts the next transaction's words
    // into the register file's shadow buffer. Invariants: `full` is high
    // once all 15 of them are in, until that transaction starts; `pending`
    // (only with `full`) once its start strobe came too. Both low after a
    // reset cycle and in `Load`.
    /// The next transaction's 15 words are in the shadow buffer.
    pub full: Opt<DFF<Bit>>,
    /// … and its start strobe came: it starts in the cycle after `done_o`.
    pub pending: Opt<DFF<Bit>>,
    full_next: Opt<Signal<Local, Bit>>,
    _overlap: bool,
}

/// The microcode's constants 1.0 and EPSILON ([`Constant::bits`]), as the
/// `u64` values of `Param` fields.
pub const ONE: u64 = Constant::One.bits() as u64;
pub const EPSILON: u64 = Constant::Epsilon.bits() as u64;

/// The operand codes beyond the registers (`microcode::SRC_*`), as the
/// operand multiplexers compare `src_a`/`src_b` with them: `u64` natively,
/// the 32-bit literals in the Verilog ([`OPERAND_CODES`]).
const SEL_ZERO: u64 = microcode::SRC_ZERO as u64;
const SEL_ONE: u64 = microcode::SRC_ONE as u64;
const SEL_EPSILON: u64 = microcode::SRC_EPSILON as u64;
const SEL_FORWARD: u64 = microcode::SRC_FORWARD as u64;

/// The names the `#[hdl_gen]` body uses for the operand codes, and their
/// values, written into the Verilog by [`parts::with_literals`].
const OPERAND_CODES: [(&str, u32); 4] = [
    ("SEL_ZERO", microcode::SRC_ZERO),
    ("SEL_ONE", microcode::SRC_ONE),
    ("SEL_EPSILON", microcode::SRC_EPSILON),
    ("SEL_FORWARD", microcode::SRC_FORWARD),
];

impl Default for RayTriangleIntersection {
    /// The default configuration's design ([`raytri_spec::config::DEFAULT`]).
    fn default() -> Self {
        Self::new(&raytri_spec::config::DEFAULT)
    }
}

impl RayTriangleIntersection {
    /// The accelerator of configuration `cfg`: its FPU
    /// (`Fpu::new(cfg.fpu)`), and the microcode of its schedule
    /// ([`schedule_of`]: the FPU's latencies and division interval, its
    /// forwarding and scheduling). Panics if the FPU of `cfg` is not built.
    pub fn new(cfg: &Config) -> Self {
        let (s, m) = schedule_of(cfg);
        Self {
            clk: Default::default(),
            rst: Default::default(),
            data_av_i: Default::default(),
            data_i: Default::default(),
            done_o: Default::default(),
            collision_o: Default::default(),
            data_o: Default::default(),
            fpu: Fpu::new(cfg.fpu),
            rf: RegFile::new(s.regs_used, cfg.overlap_load),
            ucode: MicrocodeRom::new(m),
            state: Default::default(),
            word: Default::default(),
            miss: Default::default(),
            done: Default::default(),
            collision: Default::default(),
            data: Default::default(),
            miss_next: Default::default(),
            opa: Default::default(),
            opb: Default::default(),
            one: Default::default(),
            epsilon: Default::default(),
            pos_inf: Default::default(),
            full: Opt::when(cfg.overlap_load),
            pending: Opt::when(cfg.overlap_load),
            full_next: Opt::when(cfg.overlap_load),
            _overlap: cfg.overlap_load,
        }
    }

    /// The pieces of the logic in order (see `rtl/fpu/parts.rs`): the
    /// design of SPEC §3, then the overlapped load, whose statements come
    /// after and take precedence where both assign.
    fn pieces(&self) -> &'static [usize] {
        if self._overlap {
            &[UNIT_CLOCKS_AND_READS, OPERAND_A, OPERAND_B, UNIT, OVERLAPPED_LOAD]
        } else {
            &[UNIT_CLOCKS_AND_READS, OPERAND_A, OPERAND_B, UNIT]
        }
    }
}

/// The pieces of the logic (`rtl/fpu/parts.rs`): the unit of SPEC §3 (its
/// clocks and register reads, the two operand multiplexers, the rest), and
/// the overlapped load (`Config::overlap_load`).
const UNIT_CLOCKS_AND_READS: usize = 2;
const OPERAND_A: usize = 3;
const OPERAND_B: usize = 4;
const UNIT: usize = 0;
const OVERLAPPED_LOAD: usize = 1;

parts::pieces_logic!(
    RayTriangleIntersection,
    [UNIT_CLOCKS_AND_READS, OPERAND_A, OPERAND_B, UNIT, OVERLAPPED_LOAD],
    literals = &OPERAND_CODES
);

// The unit of SPEC §3: its registers and clocks, the ROM's step held and
// the register file's read addresses; then the operand multiplexers
// (`OPERAND_A`, `OPERAND_B`) and the rest (`UNIT`).
impl parts::Part<UNIT_CLOCKS_AND_READS> for RayTriangleIntersection {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, state, word, miss, done, collision, data);
        self.fpu.clk.next = self.clk.val();
        self.fpu.rst.next = self.rst.val();
        self.rf.clk.next = self.clk.val();
        self.ucode.clk.next = self.clk.val();
        self.ucode.pc_d_i.next = self.ucode.pc_o.val();

        // The microcode fields of step pc come from the ROM's ports, one per
        // field (layout: the table of microcode.rs).
        self.rf.ra_i.next = self.ucode.src_a_o.val().get_bits::<5>(0);
        self.rf.rb_i.next = self.ucode.src_b_o.val().get_bits::<5>(0);
    }
}

/// Piece `$k`: the operand multiplexer of `$op` (register `$rd`, constant or
/// forwarded result, chosen by the microcode field `$src`), with `|x|` when
/// the field `$abs` is set.
macro_rules! operand {
    ($k:ident, $op:ident, $src:ident, $rd:ident $(, $abs:ident)?) => {
        impl parts::Part<$k> for RayTriangleIntersection {
            #[hdl_gen]
            fn update(&mut self) {
                self.$op.next = self.rf.$rd.val();
                if self.ucode.$src.val() == SEL_ZERO {
                    self.$op.next = 0.into();
                } else if self.ucode.$src.val() == SEL_ONE {
                    self.$op.next = self.one.val();
                } else if self.ucode.$src.val() == SEL_EPSILON {
                    self.$op.next = self.epsilon.val();
                } else if self.ucode.$src.val() == SEL_FORWARD {
                    self.$op.next = self.fpu.result_o.val();
                }
                $(if self.ucode.$abs.val() {
                    self.$op.next = self.$op.val() & 0x7FFF_FFFF;
                })?
            }
        }
    };
}
operand!(OPERAND_A, opa, src_a_o, rd_a_o, abs_a_o);
operand!(OPERAND_B, opb, src_b_o, rd_b_o);

impl parts::Part<UNIT> for RayTriangleIntersection {
    #[hdl_gen]
    fn update(&mut self) {
        self.fpu.a_i.next = self.opa.val();
        self.fpu.b_i.next = self.opb.val();
        self.fpu.op_i.next = self.ucode.op_o.val();
        self.fpu.start_i.next = false;

        // Checks of compare results, per exit group.
        self.miss_next.next = self.miss.q.val();
        if (self.fpu.result_o.val().get_bits::<4>(0) & self.ucode.chk_mask_o.val()).any() {
            self.miss_next.next = self.miss.q.val() | self.ucode.chk_group_o.val();
        }

        // Register file write port: input words while loading, FPU results
        // while running.
        self.rf.we_i.next = false;
        self.rf.wa_i.next = self.ucode.waddr_o.val();
        self.rf.wd_i.next = self.fpu.result_o.val();
        self.done.d.next = false;

        match self.state.q.val() {
            State::Load => {
                self.rf.wa_i.next = bit_cast::<5, 4>(self.word.q.val());
                self.rf.wd_i.next = self.data_i.val();
                if self.data_av_i.val() {
                    self.rf.we_i.next = true;
                    if self.word.q.val() == 14 {
                        self.word.d.next = 0.into();
                        self.state.d.next = State::WaitStart;
                    } else {
                        self.word.d.next = self.word.q.val() + 1;
                    }
                }
            }
            State::WaitStart => {
                if self.data_av_i.val() {
                    self.fpu.start_i.next = self.ucode.issue_o.val();
                    self.miss.d.next = 0.into();
                    self.ucode.pc_d_i.next = 1.into();
                    self.state.d.next = State::Run;
                }
            }
            State::Run => {
                self.fpu.start_i.next = self.ucode.issue_o.val();
                self.rf.we_i.next = self.ucode.we_o.val();
                self.miss.d.next = self.miss_next.val();
                self.ucode.pc_d_i.next = self.ucode.pc_o.val() + 1;
                if self.ucode.exit_o.val()
                    & (self.miss_next.val() & self.ucode.exit_mask_o.val()).any()
                {
                    self.done.d.next = true;
                    self.collision.d.next = false;
                    self.data.d.next = self.pos_inf.val();
                    self.ucode.pc_d_i.next = 0.into();
                    self.state.d.next = State::Done;
                } else if self.ucode.last_o.val() {
                    self.done.d.next = true;
                    self.collision.d.next = true;
                    self.data.d.next = self.rf.rd_a_o.val();
                    self.ucode.pc_d_i.next = 0.into();
                    self.state.d.next = State::Done;
                }
            }
            State::Done => {
                self.state.d.next = State::Load;
            }
            _ => {
                self.ucode.pc_d_i.next = 0.into();
                self.state.d.next = State::Load;
            }
        }

        if self.rst.val() {
            self.state.d.next = State::Load;
            self.word.d.next = 0.into();
            self.ucode.pc_d_i.next = 0.into();
            self.miss.d.next = 0.into();
            self.done.d.next = false;
            self.collision.d.next = false;
            self.data.d.next = 0.into();
        }
        self.done_o.next = self.done.q.val();
        self.collision_o.next = self.collision.q.val();
        self.data_o.next = self.data.q.val();
    }
}

// The overlapped load. Words with `data_av_i` high are taken in
// `Load` (as the unit does, into the shadow buffer as well), and in `Run` and
// `Done` into the shadow buffer only, counted by `word`; the next one after
// the 15th is the start strobe (`pending`); more are ignored. `Done` copies
// the buffer into registers 0‥14 and goes on to `WaitStart` if all 15 words
// are in, else to `Load` at the next word; `WaitStart` starts at once if the
// strobe is pending.
impl parts::Part<OVERLAPPED_LOAD> for RayTriangleIntersection {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, full, pending);
        self.rf.sw_i.next = false;
        self.rf.sa_i.next = self.word.q.val();
        self.rf.sd_i.next = self.data_i.val();
        self.rf.copy_i.next = false;
        self.full_next.next = self.full.q.val();
        if self.state.q.val() == State::Load {
            self.rf.sw_i.next = self.data_av_i.val();
        }
        if ((self.state.q.val() == State::Run) | (self.state.q.val() == State::Done)) & self.data_av_i.val() {
            if !self.full.q.val() {
                self.rf.sw_i.next = true;
                if self.word.q.val() == 14 {
                    self.word.d.next = 0.into();
                    self.full_next.next = true;
                } else {
                    self.word.d.next = self.word.q.val() + 1;
                }
            } else {
                self.pending.d.next = true;
            }
        }
        self.full.d.next = self.full_next.val();
        if self.state.q.val() == State::Done {
            self.rf.copy_i.next = true;
            if self.full_next.val() {
                self.state.d.next = State::WaitStart;
            }
        }
        if (self.state.q.val() == State::WaitStart) & self.pending.q.val() {
            self.fpu.start_i.next = self.ucode.issue_o.val();
            self.miss.d.next = 0.into();
            self.ucode.pc_d_i.next = 1.into();
            self.state.d.next = State::Run;
        }
        if (self.state.q.val() == State::WaitStart) & (self.data_av_i.val() | self.pending.q.val()) {
            self.full.d.next = false;
            self.pending.d.next = false;
        }
        // The reset once more, after this piece's own assignments: they come
        // after the unit's reset and would override it (state, word, pc, miss).
        if self.rst.val() {
            self.state.d.next = State::Load;
            self.word.d.next = 0.into();
            self.ucode.pc_d_i.next = 0.into();
            self.miss.d.next = 0.into();
            self.full.d.next = false;
            self.pending.d.next = false;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use raytri_spec::config::{FpuConfig, Scheduling, DEFAULT};

    /// `Config::validate` is the whole rule: every combination of the
    /// parameters it passes builds (schedule, microcode, register file,
    /// FPU) without a panic, over a space that also holds values it refuses.
    #[test]
    fn every_configuration_validate_passes_builds() {
        // One thread per depth: the list schedule's search takes a moment
        // per configuration.
        let counts: Vec<(u32, u32)> = std::thread::scope(|scope| {
            let per_depth: Vec<_> = (2..=6u32)
                .map(|depth| {
                    scope.spawn(move || {
                        let (mut valid, mut refused) = (0, 0);
                        for div_bits in [0, 1, 2, 3, 4] {
                            for mul_bits in [2, 3, 4, 24] {
                                for bits in 0..128u32 {
                                    let b = |k: u32| bits >> k & 1 == 1;
                                    let cfg = Config {
                                        fpu: FpuConfig { depth, div_bits, mul_bits, input_stage: b(0), prep_in_s2: b(1), div_blocking: b(2) },
                                        forwarding: b(3),
                                        scheduling: if b(4) { Scheduling::Sequential } else { Scheduling::List },
                                        overlap_load: b(5),
                                        fewest_registers: b(6),
                                        ..DEFAULT
                                    };
                                    if !cfg.problems().is_empty() {
                                        refused += 1;
                                        continue;
                                    }
                                    valid += 1;
                                    let built = std::panic::catch_unwind(|| {
                                        let _ = RayTriangleIntersection::new(&cfg);
                                    });
                                    assert!(built.is_ok(), "{cfg:?} passes validate() but does not build");
                                }
                            }
                        }
                        (valid, refused)
                    })
                })
                .collect();
            per_depth.into_iter().map(|h| h.join().expect("no configuration panicked")).collect()
        });
        let (valid, refused) = counts.iter().fold((0, 0), |(v, r), &(a, b)| (v + a, r + b));
        println!("{valid} valid configurations built, {refused} refused by validate()");
        // Depths 3 to 5 with every divider and product validate() allows.
        assert!(valid >= 500 && refused > valid, "{valid} valid, {refused} refused");
        assert!(counts[0].0 == 0 && counts[4].0 == 0, "depths 2 and 6 are refused: {counts:?}");
    }
}
