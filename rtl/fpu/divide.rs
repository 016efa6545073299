//! `Divider` — iterative significand division for div, 1, 2 or 4 quotient
//! bits a cycle ([`raytri_spec::config::FpuConfig::div_bits`]).
//!
//! Restoring radix-2 division, `div_bits` steps per clock. Started by
//! `start_i` (the cycle the operation sits in pipeline stage S1), it runs
//! [`FpuConfig::div_cycles`] = 28 / `div_bits` cycles (28, 14 or 7) — the
//! first with `start_i` high, then the others with `busy_o` high — and in the
//! last one raises `done_o` for one cycle with the result on its outputs,
//! which the FPU forwards to the shared rounder. The FPU's division latency
//! and interval and the counter's last value below are derived from the same
//! [`FpuConfig`] (`spec/config.rs`).
//!
//! With normalised significands `a, b ∈ [2^23, 2^24)` and partial remainder
//! `r₀ = a`, each step takes `q = (r ≥ b)`, `r ← 2·(r − q·b)`; the
//! invariant `r < 2b < 2^25` keeps `r` in 26 bits. After 28 steps
//! `q ≈ a/b · 2^27`, in the rounder's layout (`addsub.rs`) with integer bit at
//! 27 (a ≥ b) or 26; the remainder's non-zero test is ORed into bit 0
//! (sticky). The caller passes `exp_i = ea − eb + 126`.
//!
//! Special-case results ride along unchanged (`sp_*`), so every division has
//! the same latency. A `start_i` while busy restarts the unit.
//!
//! Structure per configuration (`parts.rs`): steps 1 and 2 (`q1`/`r1`,
//! `q2`/`r2`) as ever; 4 bits a cycle adds steps 3 and 4; 1 bit a cycle has
//! step 1 only, and a 5-bit counter `cnt5` for its 28 cycles in place of the
//! 4-bit `cnt`. The 2-bit divider is the statements it always was.
//!
//! The blocking divider (`FpuConfig::div_blocking`, depth 3) keeps no
//! copies: the divisor (`b_sig_i`) and the fields `sign_i`‥`sp_flags_i`
//! come from the FPU's S1 registers in every cycle, which hold because the
//! FPU starts nothing while it divides (`FpuConfig::busy`); so `dvs`,
//! `sign`, `exp`, `sp`, `sp_bits` and `sp_flags` do not exist (the pieces
//! `*_BLOCKING` in place of `OPERANDS`, `KEEP`, `CONTROL`/`CONTROL5` and
//! `FIELDS_OUT`).
//!
//! In the FPUs of depth 4 and 5 ([`Divider::preloads`]) the operands do not
//! pass a multiplexer in front of the steps: `load_i`, one cycle before
//! `start_i` (in pipeline stage S0), loads `rem`, `dvs` and `quo` from
//! `a_load_i`, `b_load_i`, so every cycle's steps start from registers;
//! `start_i` then starts the count and takes the other fields as before.
use super::parts::{self, Opt};
use raytri_spec::config::FpuConfig;
use crate::prelude::*;

#[derive(LogicBlock)]
pub struct Divider {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    /// Load the operands and run the first iteration.
    pub start_i: Signal<In, Bit>,
    /// The significands (not in a preloading divider: `a_load_i`, `b_load_i`).
    pub a_sig_i: Opt<Signal<In, Bits<24>>>,
    pub b_sig_i: Opt<Signal<In, Bits<24>>>,
    pub sign_i: Signal<In, Bit>,
    pub exp_i: Signal<In, Bits<10>>,
    pub sp_i: Signal<In, Bit>,
    pub sp_bits_i: Signal<In, Bits<32>>,
    pub sp_flags_i: Signal<In, Bits<5>>,
    /// Preloading dividers only: load the significands (the cycle before
    /// `start_i`).
    pub load_i: Opt<Signal<In, Bit>>,
    pub a_load_i: Opt<Signal<In, Bits<24>>>,
    pub b_load_i: Opt<Signal<In, Bits<24>>>,
    /// Iterations 2‥`div_cycles` in progress.
    pub busy_o: Signal<Out, Bit>,
    /// Last iteration: the outputs below are valid this cycle.
    pub done_o: Signal<Out, Bit>,
    pub sign_o: Signal<Out, Bit>,
    pub exp_o: Signal<Out, Bits<10>>,
    pub sig_o: Signal<Out, Bits<28>>,
    pub sp_o: Signal<Out, Bit>,
    pub sp_bits_o: Signal<Out, Bits<32>>,
    pub sp_flags_o: Signal<Out, Bits<5>>,
    // Invariants: `busy` is high from the cycle after a start until the last
    // cycle (cnt = last_count), and low after a reset; `cnt` (`cnt5` at 1
    // bit a cycle) counts the cycles of the division, 1 in the cycle after
    // the start. While busy, `rem` is the partial remainder r < 2·dvs (26
    // bits suffice), `dvs` the divisor b ∈ [2^23, 2^24), `quo` the quotient
    // bits so far, `div_bits` per cycle; `sign`…`sp_flags` hold the
    // operation's other fields unchanged.
    busy: DFF<Bit>,
    cnt: Opt<DFF<Bits<4>>>,
    rem: DFF<Bits<26>>,
    dvs: Opt<DFF<Bits<26>>>,
    quo: DFF<Bits<28>>,
    sign: Opt<DFF<Bit>>,
    exp: Opt<DFF<Bits<10>>>,
    sp: Opt<DFF<Bit>>,
    sp_bits: Opt<DFF<Bits<32>>>,
    sp_flags: Opt<DFF<Bits<5>>>,
    r_in: Signal<Local, Bits<26>>,
    d_in: Signal<Local, Bits<26>>,
    q_in: Signal<Local, Bits<28>>,
    q1: Signal<Local, Bit>,
    q2: Opt<Signal<Local, Bit>>,
    r1: Signal<Local, Bits<26>>,
    r2: Opt<Signal<Local, Bits<26>>>,
    q_next: Signal<Local, Bits<28>>,
    /// Value of `cnt` in the last cycle: `div_cycles − 1`.
    last_count: Opt<Constant<Bits<4>>>,
    // 4 bits a cycle: steps 3 and 4.
    q3: Opt<Signal<Local, Bit>>,
    q4: Opt<Signal<Local, Bit>>,
    r3: Opt<Signal<Local, Bits<26>>>,
    r4: Opt<Signal<Local, Bits<26>>>,
    // 1 bit a cycle: 28 cycles, a 5-bit counter.
    cnt5: Opt<DFF<Bits<5>>>,
    last_count5: Opt<Constant<Bits<5>>>,
    _bits: u32,
    _blocking: bool,
}

impl Divider {
    /// The divider of `cfg`: `cfg.div_bits` quotient bits a cycle (1, 2 or 4).
    pub fn new(cfg: FpuConfig) -> Divider {
        let k = cfg.div_bits;
        assert!(matches!(k, 1 | 2 | 4), "the divider retires 1, 2 or 4 quotient bits a cycle, not {k}");
        assert_eq!(raytri_spec::config::QUOTIENT_BITS % k, 0);
        let last = cfg.div_cycles() as u64 - 1;
        let wide = last >= 16;
        assert!(last < 32, "cnt5 is 5 bits wide");
        let copies = !cfg.div_blocking;
        assert!(copies || cfg.depth < 4, "the blocking divider is built for the 3-stage FPU");
        Divider {
            clk: Default::default(),
            rst: Default::default(),
            start_i: Default::default(),
            a_sig_i: Opt::when(cfg.depth < 4),
            b_sig_i: Opt::when(cfg.depth < 4),
            sign_i: Default::default(),
            exp_i: Default::default(),
            sp_i: Default::default(),
            sp_bits_i: Default::default(),
            sp_flags_i: Default::default(),
            load_i: Opt::when(cfg.depth >= 4),
            a_load_i: Opt::when(cfg.depth >= 4),
            b_load_i: Opt::when(cfg.depth >= 4),
            busy_o: Default::default(),
            done_o: Default::default(),
            sign_o: Default::default(),
            exp_o: Default::default(),
            sig_o: Default::default(),
            sp_o: Default::default(),
            sp_bits_o: Default::default(),
            sp_flags_o: Default::default(),
            busy: Default::default(),
            cnt: Opt::when(!wide),
            rem: Default::default(),
            dvs: Opt::when(copies),
            quo: Default::default(),
            sign: Opt::when(copies),
            exp: Opt::when(copies),
            sp: Opt::when(copies),
            sp_bits: Opt::when(copies),
            sp_flags: Opt::when(copies),
            r_in: Default::default(),
            d_in: Default::default(),
            q_in: Default::default(),
            q1: Default::default(),
            q2: Opt::when(k >= 2),
            r1: Default::default(),
            r2: Opt::when(k >= 2),
            q_next: Default::default(),
            last_count: if wide { Opt::none() } else { Opt::some(Constant::new(last.into())) },
            q3: Opt::when(k == 4),
            q4: Opt::when(k == 4),
            r3: Opt::when(k == 4),
            r4: Opt::when(k == 4),
            cnt5: Opt::when(wide),
            last_count5: if wide { Opt::some(Constant::new(last.into())) } else { Opt::none() },
            _bits: k,
            _blocking: cfg.div_blocking,
        }
    }

    /// The operands come one cycle early, through `load_i` (see the module
    /// comment): the divider of an FPU of depth 4 or 5.
    pub fn preloads(&self) -> bool {
        self.load_i.is_some()
    }

    /// The pieces of the logic in order (see `parts.rs`).
    fn pieces(&self) -> Vec<usize> {
        let b = self._blocking;
        let mut v = vec![if self.preloads() { OPERANDS_PRELOADED } else if b { OPERANDS_BLOCKING } else { OPERANDS }, STEP1];
        v.extend(match self._bits {
            1 => vec![SHIFT_IN1],
            2 => vec![STEP2, SHIFT_IN2],
            _ => vec![STEP2, STEP3, STEP4, SHIFT_IN4],
        });
        v.push(if self.preloads() { KEEP_OR_PRELOAD } else if b { KEEP_BLOCKING } else { KEEP });
        v.push(match (self.cnt.is_some(), b) {
            (true, false) => CONTROL,
            (false, false) => CONTROL5,
            (true, true) => CONTROL_BLOCKING,
            (false, true) => CONTROL5_BLOCKING,
        });
        v.push(if b { FIELDS_OUT_BLOCKING } else { FIELDS_OUT });
        v.push(match self._bits {
            1 => QUOTIENT_OUT1,
            2 if self.preloads() => QUOTIENT_OUT2_EARLY_STICKY,
            2 => QUOTIENT_OUT2,
            _ => QUOTIENT_OUT4,
        });
        v
    }
}

impl Default for Divider {
    /// Today's divider: 2 bits a cycle.
    fn default() -> Divider {
        Divider::new(raytri_spec::config::DEFAULT.fpu)
    }
}

// The registers, listed once (`parts::registers!`), in the order the 2-bit
// divider always set them up.
parts::registers!(Divider {
    |_: &Divider| true => [busy],
    |d: &Divider| d.cnt.is_some() => [cnt],
    |d: &Divider| !d.cnt.is_some() => [cnt5],
    |_: &Divider| true => [rem],
    |d: &Divider| !d._blocking => [dvs],
    |_: &Divider| true => [quo],
    |d: &Divider| !d._blocking => [sign, exp, sp, sp_bits, sp_flags],
});

/// The pieces (`parts.rs`), in the order a divider takes them: this
/// cycle's operands (from the inputs and copies, from the S1 registers when
/// blocking, from the registers when preloading); the restoring steps; the
/// quotient bits shifted in at 1, 2 or 4 bits a cycle; the registers kept
/// (or loaded with the next division's operands); the control with the
/// 4-bit or the 5-bit counter, with or without the copies; the fields out;
/// the quotient out with its sticky bit.
const OPERANDS: usize = 0;
const OPERANDS_BLOCKING: usize = 50;
const OPERANDS_PRELOADED: usize = 10;
const STEP1: usize = 1;
const STEP2: usize = 2;
const STEP3: usize = 3;
const STEP4: usize = 4;
const SHIFT_IN1: usize = 21;
const SHIFT_IN2: usize = 22;
const SHIFT_IN4: usize = 24;
const KEEP: usize = 5;
const KEEP_BLOCKING: usize = 55;
const KEEP_OR_PRELOAD: usize = 15;
const CONTROL: usize = 6;
const CONTROL5: usize = 26;
const CONTROL_BLOCKING: usize = 56;
const CONTROL5_BLOCKING: usize = 66;
const FIELDS_OUT: usize = 7;
const FIELDS_OUT_BLOCKING: usize = 57;
const QUOTIENT_OUT1: usize = 31;
const QUOTIENT_OUT2: usize = 32;
const QUOTIENT_OUT4: usize = 34;
const QUOTIENT_OUT2_EARLY_STICKY: usize = 42;

/// Runs, connects or emits piece `k` of the block (see `parts.rs`).
macro_rules! divider_piece {
    ($self:ident, $k:expr, $f:ident) => {
        parts::piece!(
            Divider,
            [
                OPERANDS, OPERANDS_BLOCKING, OPERANDS_PRELOADED, STEP1, STEP2, STEP3, STEP4, SHIFT_IN1, SHIFT_IN2,
                SHIFT_IN4, KEEP, KEEP_BLOCKING, KEEP_OR_PRELOAD, CONTROL, CONTROL5, CONTROL_BLOCKING,
                CONTROL5_BLOCKING, FIELDS_OUT, FIELDS_OUT_BLOCKING, QUOTIENT_OUT1, QUOTIENT_OUT2, QUOTIENT_OUT4,
                QUOTIENT_OUT2_EARLY_STICKY
            ],
            $self,
            $k,
            $f
        )
    };
}

impl Logic for Divider {
    fn update(&mut self) {
        self.setup_dffs();
        for k in self.pieces() {
            divider_piece!(self, k, update);
        }
    }

    fn connect(&mut self) {
        self.connect_dffs();
        for k in self.pieces() {
            divider_piece!(self, k, connect);
        }
    }

    fn hdl(&self) -> Verilog {
        let mut v = vec![parts::dff_setup_hdl("clk", &self.dff_names())];
        v.extend(self.pieces().into_iter().map(|k| divider_piece!(self, k, hdl)));
        parts::hdl(v)
    }
}

// The operands of this cycle's steps.
impl parts::Part<OPERANDS> for Divider {
    #[hdl_gen]
    fn update(&mut self) {
        self.r_in.next = self.rem.q.val();
        self.d_in.next = self.dvs.q.val();
        self.q_in.next = self.quo.q.val();
        if self.start_i.val() {
            self.r_in.next = bit_cast::<26, 24>(self.a_sig_i.val());
            self.d_in.next = bit_cast::<26, 24>(self.b_sig_i.val());
            self.q_in.next = 0.into();
        }
    }
}

// Blocking: the operands of this cycle's steps; the divisor
// straight from the FPU's S1 register.
impl parts::Part<OPERANDS_BLOCKING> for Divider {
    #[hdl_gen]
    fn update(&mut self) {
        self.r_in.next = self.rem.q.val();
        self.d_in.next = bit_cast::<26, 24>(self.b_sig_i.val());
        self.q_in.next = self.quo.q.val();
        if self.start_i.val() {
            self.r_in.next = bit_cast::<26, 24>(self.a_sig_i.val());
            self.q_in.next = 0.into();
        }
    }
}

// Blocking: the quotient so far (the divisor is not kept).
impl parts::Part<KEEP_BLOCKING> for Divider {
    #[hdl_gen]
    fn update(&mut self) {
        self.quo.d.next = self.q_next.val();
    }
}

// Blocking: the division's other fields, straight from the inputs.
impl parts::Part<FIELDS_OUT_BLOCKING> for Divider {
    #[hdl_gen]
    fn update(&mut self) {
        self.busy_o.next = self.busy.q.val();
        self.sign_o.next = self.sign_i.val();
        self.exp_o.next = self.exp_i.val();
        self.sp_o.next = self.sp_i.val();
        self.sp_bits_o.next = self.sp_bits_i.val();
        self.sp_flags_o.next = self.sp_flags_i.val();
    }
}

// Preloading: the operands of this cycle's steps, from the registers.
impl parts::Part<OPERANDS_PRELOADED> for Divider {
    #[hdl_gen]
    fn update(&mut self) {
        self.r_in.next = self.rem.q.val();
        self.d_in.next = self.dvs.q.val();
        self.q_in.next = self.quo.q.val();
    }
}

// Preloading: the registers, or the next division's operands.
impl parts::Part<KEEP_OR_PRELOAD> for Divider {
    #[hdl_gen]
    fn update(&mut self) {
        self.quo.d.next = self.q_next.val();
        self.dvs.d.next = self.d_in.val();
        if self.load_i.val() {
            self.rem.d.next = bit_cast::<26, 24>(self.a_load_i.val());
            self.dvs.d.next = bit_cast::<26, 24>(self.b_load_i.val());
            self.quo.d.next = 0.into();
        }
    }
}

/// Piece `$k`: one restoring step, remainder `$r` → quotient bit `$q`,
/// remainder `$rn`.
macro_rules! step {
    ($k:ident, $r:ident, $q:ident, $rn:ident) => {
        impl parts::Part<$k> for Divider {
            #[hdl_gen]
            fn update(&mut self) {
                self.$q.next = !(self.$r.val() < self.d_in.val());
                self.$rn.next = self.$r.val() << 1;
                if self.$q.val() {
                    self.$rn.next = (self.$r.val() - self.d_in.val()) << 1;
                }
            }
        }
    };
}
step!(STEP1, r_in, q1, r1);
step!(STEP2, r1, q2, r2);
step!(STEP3, r2, q3, r3);
step!(STEP4, r3, q4, r4);

/// Piece `$k`: the `$n` quotient bits of this cycle (`$q`, most
/// significant first, worth `$bit`) shifted in, and the remainder `$r` kept.
macro_rules! shift_in {
    ($k:ident, $n:tt, $r:ident, [$($q:ident => $bit:tt),+]) => {
        impl parts::Part<$k> for Divider {
            #[hdl_gen]
            fn update(&mut self) {
                self.q_next.next = self.q_in.val() << $n;
                $(if self.$q.val() {
                    self.q_next.next = self.q_next.val() | $bit;
                })+
                self.rem.d.next = self.$r.val();
            }
        }
    };
}
shift_in!(SHIFT_IN1, 1, r1, [q1 => 1]);
shift_in!(SHIFT_IN2, 2, r2, [q1 => 2, q2 => 1]);
shift_in!(SHIFT_IN4, 4, r4, [q1 => 8, q2 => 4, q3 => 2, q4 => 1]);

// The quotient so far and the divisor, kept.
impl parts::Part<KEEP> for Divider {
    #[hdl_gen]
    fn update(&mut self) {
        self.quo.d.next = self.q_next.val();
        self.dvs.d.next = self.d_in.val();
    }
}

/// Piece `$k`: the control, with counter `$cnt` and its last value `$last`;
/// in the start cycle it also copies each input `$i` into register `$f`
/// (the fields the divider keeps; none in the blocking divider).
macro_rules! control {
    ($k:ident, $cnt:ident, $last:ident, [$($f:ident = $i:ident),*]) => {
        impl parts::Part<$k> for Divider {
            #[hdl_gen]
            fn update(&mut self) {
                self.done_o.next = self.busy.q.val() & (self.$cnt.q.val() == self.$last.val()) & !self.start_i.val();
                if self.start_i.val() {
                    self.busy.d.next = true;
                    self.$cnt.d.next = 1.into();
                    $(self.$f.d.next = self.$i.val();)*
                } else if self.busy.q.val() {
                    self.$cnt.d.next = self.$cnt.q.val() + 1;
                    if self.$cnt.q.val() == self.$last.val() {
                        self.busy.d.next = false;
                    }
                }
                if self.rst.val() {
                    self.busy.d.next = false;
                    self.$cnt.d.next = 0.into();
                }
            }
        }
    };
    ($k:ident, $cnt:ident, $last:ident, copies) => {
        control!($k, $cnt, $last, [sign = sign_i, exp = exp_i, sp = sp_i, sp_bits = sp_bits_i, sp_flags = sp_flags_i]);
    };
}
control!(CONTROL, cnt, last_count, copies);
control!(CONTROL5, cnt5, last_count5, copies);
// The blocking divider's.
control!(CONTROL_BLOCKING, cnt, last_count, []);
control!(CONTROL5_BLOCKING, cnt5, last_count5, []);

// `busy_o` and the division's other fields, from the copies.
impl parts::Part<FIELDS_OUT> for Divider {
    #[hdl_gen]
    fn update(&mut self) {
        self.busy_o.next = self.busy.q.val();
        self.sign_o.next = self.sign.q.val();
        self.exp_o.next = self.exp.q.val();
        self.sp_o.next = self.sp.q.val();
        self.sp_bits_o.next = self.sp_bits.q.val();
        self.sp_flags_o.next = self.sp_flags.q.val();
    }
}

/// Piece `$k`: the quotient out, with the sticky bit of the last remainder `$r`.
macro_rules! quotient_out {
    ($k:ident, $r:ident) => {
        impl parts::Part<$k> for Divider {
            #[hdl_gen]
            fn update(&mut self) {
                self.sig_o.next = self.q_next.val();
                if self.$r.val().any() {
                    self.sig_o.next = self.q_next.val() | 1;
                }
            }
        }
    };
}
quotient_out!(QUOTIENT_OUT1, r1);
quotient_out!(QUOTIENT_OUT2, r2);
quotient_out!(QUOTIENT_OUT4, r4);

// Preloading, 2 bits a cycle: the same quotient out, with the
// sticky bit found without waiting for `r2`. Since r2 = 2·(r1 − q2·d),
// r2 ≠ 0 exactly when r1 ≠ d (q2 set) or r1 ≠ 0 (q2 clear); both tests run
// beside step 2's subtraction instead of after it, which takes the OR of
// the remainder's 26 bits off the divider's longest path (the critical path
// of the 5-stage FPU with its input stage).
impl parts::Part<QUOTIENT_OUT2_EARLY_STICKY> for Divider {
    #[hdl_gen]
    fn update(&mut self) {
        self.sig_o.next = self.q_next.val();
        if self.q2.val() {
            if self.r1.val() != self.d_in.val() {
                self.sig_o.next = self.q_next.val() | 1;
            }
        } else if self.r1.val().any() {
            self.sig_o.next = self.q_next.val() | 1;
        }
    }
}
