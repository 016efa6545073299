//! Each FPU sub-block on its own, on the native Rust-HDL
//! simulation, against the golden FPU oracles of `golden/fpu_ref.rs`:
//!
//! - `Unpack`: the class bits, and the exact value of every finite operand
//!   (the host CPU's own decoding of the binary32 word);
//! - `AddCore`, `MulCore`: their unrounded result, rounded by the host CPU
//!   (`f64` → `f32`, one correct rounding of the exact value), equals
//!   SoftFloat's sum, difference or product bit for bit;
//! - `Round` (with the three `RoundPrep`s that feed it in the FPU): result
//!   and flags equal SoftFloat's on values the cores produce, result equals
//!   the host's rounding on arbitrary far-path inputs, and special cases pass
//!   through;
//! - `AddCore::aligner` → `AddSum` (the split add core of depth 4 and 5):
//!   equal to `AddCore` bit for bit;
//! - `MulProducts` → `MulSum` (the 4-stage FPU's product, split over two
//!   stages): their result equals `MulCore`'s bit for bit, and so rounds to
//!   SoftFloat's product;
//! - `Divider` at 1, 2 and 4 bits a cycle: its timing (`div_cycles` of its
//!   configuration), the integer quotient with sticky bit, the value against
//!   SoftFloat's quotient, restart and reset.
//!
//! The cores and the rounder are fed from a model of the unpacked form
//! written here from `unpack.rs`' documented contract, not from the
//! `Unpack` block, so each block is tested alone. The whole FPU is tested
//! in `fpu.rs`.
mod common;

use raytri_golden::fpu_ref::{self, op};
use raytri_rtl::fpu::addsub::{AddCore, AddSum};
use raytri_rtl::fpu::divide::Divider;
use raytri_rtl::fpu::mul::MulCore;
use raytri_rtl::fpu::round::Round;
use raytri_rtl::fpu::round_prep::RoundPrep;
use raytri_rtl::fpu::unpack::Unpack;
use raytri_spec::config::FpuConfig;
use raytri_rtl::fpu::mul_split::{MulProducts, MulSum};
use raytri_sim::fpu_cases::{self, PAIR_KINDS, SPECIALS};
use raytri_sim::native::{settle, Clocked};
use raytri_rtl::prelude::Clock;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// Random pairs per pair kind and operation.
const PAIRS_PER_KIND: usize = 1500;

/// The unpacked form of `unpack.rs` for a finite, non-zero word: sign,
/// biased exponent of the normalised significand, significand with bit 23 set.
fn unpacked(x: u32) -> (bool, i32, u32) {
    let e = (x >> 23 & 0xFF) as i32;
    let f = x & 0x7F_FFFF;
    assert!(e != 255 && (e != 0 || f != 0), "{x:#010x} is not finite and non-zero");
    let (sig, e) = if e == 0 { (f, 1) } else { (f | 0x80_0000, e) };
    let k = sig.leading_zeros() as i32 - 8;
    (x >> 31 == 1, e - k, sig << k)
}

/// A 10-bit two's complement exponent as the blocks carry it.
fn exp10(e: i32) -> u64 {
    assert!((-512..512).contains(&e));
    (e as u64) & 0x3FF
}

/// The 10-bit two's complement `e` as an integer.
fn from_exp10(e: u32) -> i32 {
    ((e as i32) << 22) >> 22
}

/// 2^e exactly, for the exponents these tests meet.
fn pow2(e: i32) -> f64 {
    assert!((-1022..=1023).contains(&e));
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// ±sig · 2^(exp − 127 − frac_bits), exactly (sig < 2^53).
fn value(sign: bool, exp: i32, sig: u32, frac_bits: i32) -> f64 {
    let v = sig as f64 * pow2(exp - 127 - frac_bits);
    if sign {
        -v
    } else {
        v
    }
}

/// One correct rounding (to nearest, ties to even) of the exact `v` to binary32.
fn round_host(v: f64) -> u32 {
    (v as f32).to_bits()
}

fn finite_nonzero(x: u32) -> bool {
    let f = f32::from_bits(x);
    f.is_finite() && f != 0.0
}

/// Operand pairs for `op`: every pair kind of the FPU's stimulus, and the
/// grid's operands against a sample of themselves; only finite, non-zero
/// ones (the others are `special.rs`' job).
fn pairs(op: u8, seed: u64) -> Vec<(u32, u32)> {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut v = Vec::new();
    for kind in PAIR_KINDS {
        for _ in 0..PAIRS_PER_KIND {
            v.push(fpu_cases::pair(&mut rng, op, kind));
        }
    }
    let grid = fpu_cases::grid_operands();
    for (i, &a) in grid.iter().enumerate() {
        for &b in grid.iter().skip(i % 7).step_by(7) {
            v.push((a, b));
        }
    }
    v.retain(|&(a, b)| finite_nonzero(a) && finite_nonzero(b));
    v
}

fn operands(seed: u64) -> Vec<u32> {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut v: Vec<u32> = fpu_cases::grid_operands();
    v.extend(SPECIALS);
    for _ in 0..20_000 {
        let x: u32 = rng.gen();
        v.push(x);
        v.push(x & 0x807F_FFFF); // subnormal (or zero)
        v.push(x & (0x807F_FFFF >> rng.gen_range(0..23))); // subnormal, fewer bits
    }
    v
}

#[test]
fn unpack_classifies_and_keeps_the_value() {
    let mut u = Unpack::default();
    let mut finite = 0;
    for x in operands(common::seed(1)) {
        u.x_i.next = (x as u64).into();
        settle(&mut u);
        let f = f32::from_bits(x);
        let ctx = format!("x = {x:#010x} ({f:e})");
        assert_eq!(u.sign_o.val(), x >> 31 == 1, "sign_o, {ctx}");
        assert_eq!(u.nan_o.val(), f.is_nan(), "nan_o, {ctx}");
        assert_eq!(u.snan_o.val(), fpu_ref::is_snan(x), "snan_o, {ctx}");
        assert_eq!(u.inf_o.val(), f.is_infinite(), "inf_o, {ctx}");
        assert_eq!(u.zero_o.val(), f == 0.0, "zero_o, {ctx}");
        if finite_nonzero(x) {
            finite += 1;
            let sig = u.sig_o.val().to_u32();
            let exp = from_exp10(u.exp_o.val().to_u32());
            assert!(sig >> 23 == 1, "sig_o {sig:#x} not normalised, {ctx}");
            assert!((-22..=254).contains(&exp), "exp_o {exp} out of range, {ctx}");
            assert_eq!(value(u.sign_o.val(), exp, sig, 23), f as f64, "value of (exp_o {exp}, sig_o {sig:#x}), {ctx}");
        }
    }
    assert!(finite > 40_000, "only {finite} finite operands");
}

/// Gives a core (`AddCore` or `MulCore`, same operand ports) the unpacked
/// `a` and `b`.
macro_rules! set_operands {
    ($core: expr, $a: expr, $b: expr) => {{
        let (sa, ea, ma) = unpacked($a);
        let (sb, eb, mb) = unpacked($b);
        $core.a_sign_i.next = sa;
        $core.a_exp_i.next = exp10(ea).into();
        $core.a_sig_i.next = (ma as u64).into();
        $core.b_sign_i.next = sb;
        $core.b_exp_i.next = exp10(eb).into();
        $core.b_sig_i.next = (mb as u64).into();
    }};
}

/// A core's settled output: (sign, exp, sig).
macro_rules! core_output {
    ($core: expr) => {{
        settle($core);
        ($core.sign_o.val(), from_exp10($core.exp_o.val().to_u32()), $core.sig_o.val().to_u32())
    }};
}

/// The add core's output for `op` (ADD or SUB) on `a`, `b`: (sign, exp, sig).
fn add_core(core: &mut AddCore, op: u8, a: u32, b: u32) -> (bool, i32, u32) {
    let b_eff = if op == op::SUB { b ^ 0x8000_0000 } else { b };
    set_operands!(core, a, b_eff);
    core.swap_i.next = f32::from_bits(a).abs() < f32::from_bits(b).abs();
    core_output!(core)
}

/// The mul core's output on `a`, `b`: (sign, exp, sig).
fn mul_core(core: &mut MulCore, a: u32, b: u32) -> (bool, i32, u32) {
    set_operands!(core, a, b);
    core_output!(core)
}

#[test]
fn add_core_sum_rounds_to_softfloat() {
    let mut core = AddCore::default();
    for (n, op) in [op::ADD, op::SUB].into_iter().enumerate() {
        let ps = pairs(op, common::seed(2) + n as u64);
        for &(a, b) in &ps {
            let (s, e, m) = add_core(&mut core, op, a, b);
            let (want, _) = fpu_ref::softfloat(op, a, b);
            assert!(m >> 28 == 0, "sig_o wider than 28 bits");
            let got = round_host(value(s, e, m, 26));
            assert_eq!(
                got, want,
                "{} {a:#010x} {b:#010x}: core gives sign {s} exp {e} sig {m:#09x}, rounding to {got:#010x}; SoftFloat {want:#010x}",
                fpu_ref::op_name(op)
            );
        }
        println!("add core, {}: {} pairs", fpu_ref::op_name(op), ps.len());
    }
}

#[test]
fn mul_core_product_rounds_to_softfloat() {
    let mut core = MulCore::default();
    let ps = pairs(op::MUL, common::seed(3));
    for &(a, b) in &ps {
        let (s, e, m) = mul_core(&mut core, a, b);
        let (want, _) = fpu_ref::softfloat(op::MUL, a, b);
        assert!(m >> 26 != 0 && m >> 28 == 0, "mul {a:#010x} {b:#010x}: sig_o {m:#x} has no integer bit at 27 or 26");
        let got = round_host(value(s, e, m, 26));
        assert_eq!(got, want, "mul {a:#010x} {b:#010x}: core gives sign {s} exp {e} sig {m:#09x}, rounding to {got:#010x}; SoftFloat {want:#010x}");
    }
    println!("mul core: {} pairs", ps.len());
}

/// The split add core (`AddCore::aligner`, then `AddSum` on its words, as
/// the FPU of depth 4 and 5 registers them) equals `AddCore` in sign,
/// exponent and significand.
#[test]
fn split_add_core_equals_add_core() {
    let (mut core, mut align, mut sum) = (AddCore::default(), AddCore::aligner(), AddSum::default());
    let mut count = 0;
    for (n, op) in [op::ADD, op::SUB].into_iter().enumerate() {
        for (a, b) in pairs(op, common::seed(8) + n as u64) {
            let want = add_core(&mut core, op, a, b);
            let b_eff = if op == op::SUB { b ^ 0x8000_0000 } else { b };
            set_operands!(align, a, b_eff);
            align.swap_i.next = f32::from_bits(a).abs() < f32::from_bits(b).abs();
            settle(&mut align);
            sum.greater_i.next = align.greater_o.val();
            sum.aligned_i.next = align.aligned_o.val();
            sum.sub_i.next = align.sub_o.val();
            sum.sign_i.next = align.sign_o.val();
            settle(&mut sum);
            let got = (sum.sign_o.val(), from_exp10(align.exp_o.val().to_u32()), sum.sig_o.val().to_u32());
            assert_eq!(got, want, "{} {a:#010x} {b:#010x}: split add core vs AddCore", fpu_ref::op_name(op));
            count += 1;
        }
    }
    println!("split add core (aligner + AddSum): {count} pairs");
}

/// The split product (`MulProducts`, then `MulSum` on its four partial
/// products, as the 4-stage FPU registers them) equals `MulCore` in sign,
/// exponent and significand, so it rounds to SoftFloat's product too.
#[test]
fn split_product_equals_mul_core_and_rounds_to_softfloat() {
    let (mut core, mut pp, mut sum) = (MulCore::default(), MulProducts::default(), MulSum::default());
    let ps = pairs(op::MUL, common::seed(7));
    for &(a, b) in &ps {
        let want_core = mul_core(&mut core, a, b);
        set_operands!(pp, a, b);
        settle(&mut pp);
        sum.ll_i.next = pp.ll_o.val();
        sum.lh_i.next = pp.lh_o.val();
        sum.hl_i.next = pp.hl_o.val();
        sum.hh_i.next = pp.hh_o.val();
        settle(&mut sum);
        let got = (pp.sign_o.val(), from_exp10(pp.exp_o.val().to_u32()), sum.sig_o.val().to_u32());
        assert_eq!(got, want_core, "mul {a:#010x} {b:#010x}: split product (sign, exp, sig) vs MulCore");
        let (want, _) = fpu_ref::softfloat(op::MUL, a, b);
        assert_eq!(round_host(value(got.0, got.1, got.2, 26)), want, "mul {a:#010x} {b:#010x}: split product's value");
    }
    println!("split product (MulProducts + MulSum): {} pairs", ps.len());
}

/// The rounder with its three `RoundPrep`s, wired as in the FPU.
#[derive(Default)]
struct Rounder {
    round: Round,
    prep: [RoundPrep; 3],
}

/// The rounders tested: in one stage (depth 3 and 4), and split over two
/// (depth 5), whose result is read after one clock edge.
fn rounders() -> [(&'static str, Rounder); 2] {
    [
        ("one stage", Rounder::default()),
        ("two stages", Rounder { round: Round::new(5), prep: Default::default() }),
    ]
}

impl Rounder {
    /// (result, flags) for the value ±sig · 2^(exp − 153), or the special
    /// case (bits, flags) when `sp` is given.
    fn run(&mut self, sign: bool, exp: i32, sig: u32, sp: Option<(u32, u8)>) -> (u32, u8) {
        for (k, p) in self.prep.iter_mut().enumerate() {
            p.e_i.next = exp10(exp + 1 - k as i32).into();
            settle(p);
        }
        let r = &mut self.round;
        r.sign_i.next = sign;
        r.exp_i.next = exp10(exp).into();
        r.sig_i.next = (sig as u64).into();
        r.c0_i.next = self.prep[0].w_o.val();
        r.c1_i.next = self.prep[1].w_o.val();
        r.c2_i.next = self.prep[2].w_o.val();
        r.sp_i.next = sp.is_some();
        let (bits, flags) = sp.unwrap_or((0, 0));
        r.sp_bits_i.next = (bits as u64).into();
        r.sp_flags_i.next = (flags as u64).into();
        settle(r);
        if r.split() {
            r.clk.next = Clock { clk: true };
            settle(r);
            r.clk.next = Clock { clk: false };
            settle(r);
        }
        (r.result_o.val().to_u32(), r.flags_o.val().to_u32() as u8)
    }
}

#[test]
fn round_of_core_results_matches_softfloat_with_flags() {
    for (what, rounder) in rounders() {
        round_of_core_results_matches_softfloat_with_flags_on(what, rounder);
    }
}

fn round_of_core_results_matches_softfloat_with_flags_on(what: &str, mut rounder: Rounder) {
    let mut add = AddCore::default();
    let mut mul = MulCore::default();
    let mut count = 0;
    for (n, op) in [op::ADD, op::SUB, op::MUL].into_iter().enumerate() {
        for (a, b) in pairs(op, common::seed(4) + n as u64) {
            let (s, e, m) = if op == op::MUL { mul_core(&mut mul, a, b) } else { add_core(&mut add, op, a, b) };
            let got = rounder.run(s, e, m, None);
            let want = fpu_ref::softfloat(op, a, b);
            assert_eq!(
                got,
                want,
                "{} {a:#010x} {b:#010x} (sign {s} exp {e} sig {m:#09x}): round gives {:#010x} {}, SoftFloat {:#010x} {}",
                fpu_ref::op_name(op),
                got.0,
                fpu_ref::flags_str(got.1),
                want.0,
                fpu_ref::flags_str(want.1)
            );
            count += 1;
        }
    }
    println!("round ({what}): {count} core results");
}

#[test]
fn round_of_any_far_path_value_is_the_host_rounding() {
    for (what, rounder) in rounders() {
        round_of_any_far_path_value_is_the_host_rounding_on(what, rounder);
    }
}

fn round_of_any_far_path_value_is_the_host_rounding_on(what: &str, mut rounder: Rounder) {
    let mut rng = StdRng::seed_from_u64(common::seed(5));
    for _ in 0..100_000 {
        // The FPU's exponent range (mul: −171‥381, div: −150‥402), and a
        // significand with one of its three top bits set (the far path).
        let exp = rng.gen_range(-171..=402);
        let sig = match rng.gen_range(0..3) {
            0 => rng.gen_range(1u32 << 25..1 << 28),
            1 => (1u32 << rng.gen_range(25..28)) | (rng.gen::<u32>() & rng.gen::<u32>() & 0xFF_FFFF),
            _ => (1u32 << 28) - 1 - (rng.gen::<u32>() & 0xF),
        };
        let sign = rng.gen();
        let v = value(sign, exp, sig, 26);
        let (got, flags) = rounder.run(sign, exp, sig, None);
        assert_eq!(got, round_host(v), "{what}: sign {sign} exp {exp} sig {sig:#09x} ({v:e})");
        let exact = f32::from_bits(got) as f64 == v;
        assert_eq!(flags & fpu_ref::flag::NX == 0, exact, "NX for sign {sign} exp {exp} sig {sig:#09x}");
    }
    // Special cases pass through untouched, whatever the arithmetic inputs.
    for _ in 0..1000 {
        let sp = (rng.gen::<u32>(), rng.gen::<u8>() & 0x1F);
        assert_eq!(rounder.run(rng.gen(), rng.gen_range(-171..=402), rng.gen::<u32>() >> 4, Some(sp)), sp);
    }
}

/// The dividers tested: 1, 2 (today) and 4 quotient bits a cycle, with the
/// operands at the start (depth 3) or preloaded a cycle earlier (depth 4, 5).
const DIVIDERS: [FpuConfig; 6] = [
    FpuConfig { depth: 3, div_bits: 1, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 3, div_bits: 2, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 3, div_bits: 4, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 5, div_bits: 1, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 5, div_bits: 2, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
    FpuConfig { depth: 5, div_bits: 4, input_stage: false, mul_bits: 24, prep_in_s2: false, div_blocking: false },
];

/// One division on the divider of `cfg`: starts it with `a`, `b` (finite,
/// non-zero), checks `busy_o`/`done_o` every cycle against `cfg.div_cycles()`,
/// returns (sign, exp, sig) of the done cycle and the special-case fields it carried.
fn divide(
    cfg: FpuConfig,
    sim: &mut Clocked<Divider>,
    a: u32,
    b: u32,
    sp: (bool, u32, u8),
) -> ((bool, i32, u32), (bool, u32, u8)) {
    #[allow(non_snake_case)]
    let DIV_CYCLES = cfg.div_cycles();
    let (sa, ea, ma) = unpacked(a);
    let (sb, eb, mb) = unpacked(b);
    if sim.uut.preloads() {
        // The operands a cycle early; garbage at the start.
        let u = &mut sim.uut;
        u.rst.next = false;
        u.start_i.next = false;
        u.load_i.next = true;
        u.a_load_i.next = (ma as u64).into();
        u.b_load_i.next = (mb as u64).into();
        sim.cycle();
        let u = &mut sim.uut;
        u.load_i.next = false;
        u.a_load_i.next = (!ma as u64 & 0xFF_FFFF).into();
        u.b_load_i.next = ((mb >> 5) as u64).into();
    }
    let u = &mut sim.uut;
    u.rst.next = false;
    u.start_i.next = true;
    if !u.preloads() {
        u.a_sig_i.next = (ma as u64).into();
        u.b_sig_i.next = (mb as u64).into();
    }
    u.sign_i.next = sa ^ sb;
    u.exp_i.next = exp10(ea - eb + 126).into();
    u.sp_i.next = sp.0;
    u.sp_bits_i.next = (sp.1 as u64).into();
    u.sp_flags_i.next = (sp.2 as u64).into();
    sim.settle();
    assert!(!sim.uut.done_o.val(), "done_o in the start cycle");
    sim.cycle();
    let mut out = None;
    for k in 1..DIV_CYCLES + 3 {
        let u = &mut sim.uut;
        // Inputs other than start_i are don't-care after the start cycle.
        u.start_i.next = false;
        if !u.preloads() {
            u.a_sig_i.next = (!ma as u64 & 0xFF_FFFF).into();
            u.b_sig_i.next = ((mb >> 3) as u64).into();
        }
        u.sp_bits_i.next = (!sp.1 as u64).into();
        sim.settle();
        let u = &sim.uut;
        let last = k == DIV_CYCLES - 1;
        assert_eq!(u.done_o.val(), last, "done_o in cycle {k} after the start ({a:#010x} / {b:#010x})");
        assert_eq!(u.busy_o.val(), k < DIV_CYCLES, "busy_o in cycle {k} after the start");
        if last {
            out = Some((
                (u.sign_o.val(), from_exp10(u.exp_o.val().to_u32()), u.sig_o.val().to_u32()),
                (u.sp_o.val(), u.sp_bits_o.val().to_u32(), u.sp_flags_o.val().to_u32() as u8),
            ));
        }
        sim.cycle();
    }
    out.unwrap()
}

#[test]
fn divider_quotient_timing_and_value() {
    for cfg in DIVIDERS {
        divider_quotient_timing_and_value_of(cfg);
    }
}

fn divider_quotient_timing_and_value_of(cfg: FpuConfig) {
    let mut sim = Clocked::new(Divider::new(cfg));
    let mut rng = StdRng::seed_from_u64(common::seed(6));
    let mut ps = pairs(op::DIV, common::seed(6));
    // 4000 divisions at 2 bits a cycle; the same number of cycles at the others.
    ps.truncate(4000 * 14 / cfg.div_cycles() as usize);
    for &(a, b) in &ps {
        let sp = (rng.gen(), rng.gen(), rng.gen::<u8>() & 0x1F);
        let ((s, e, q), sp_out) = divide(cfg, &mut sim, a, b, sp);
        let (ma, mb) = (unpacked(a).2 as u64, unpacked(b).2 as u64);
        let exact = (ma << 27) / mb | ((ma << 27) % mb != 0) as u64;
        assert_eq!(q as u64, exact, "{a:#010x} / {b:#010x}: quotient with sticky");
        assert_eq!(sp_out, sp, "special-case fields carried");
        let (want, _) = fpu_ref::softfloat(op::DIV, a, b);
        assert_eq!(round_host(value(s, e, q, 26)), want, "{a:#010x} / {b:#010x}: value of sign {s} exp {e} sig {q:#09x}");
    }
    let how = if cfg.depth >= 4 { ", operands preloaded" } else { "" };
    println!("divider, {} bits a cycle ({} cycles{how}): {} divisions", cfg.div_bits, cfg.div_cycles(), ps.len());
}

#[test]
fn divider_restarts_and_resets() {
    // (The preloading dividers' restarts and resets are tested in the FPU,
    // testbench/fpu.rs: directed resets, divisions at their interval.)
    for cfg in DIVIDERS.into_iter().filter(|c| c.depth == 3) {
        divider_restarts_and_resets_of(cfg);
    }
}

fn divider_restarts_and_resets_of(cfg: FpuConfig) {
    #[allow(non_snake_case)]
    let DIV_CYCLES = cfg.div_cycles();
    let mut sim = Clocked::new(Divider::new(cfg));
    let (a, b, c, d) = (0x3F80_0000, 0x4040_0000, 0x40A0_0000, 0x3FC0_0000); // 1/3, then 5/1.5
    let run = |sim: &mut Clocked<Divider>, x: u32, y: u32, start: bool, rst: bool| {
        let u = &mut sim.uut;
        u.rst.next = rst;
        u.start_i.next = start;
        u.a_sig_i.next = (unpacked(x).2 as u64).into();
        u.b_sig_i.next = (unpacked(y).2 as u64).into();
        sim.settle();
        let done = sim.uut.done_o.val();
        sim.cycle();
        done
    };
    // A start while busy restarts the unit: only the second division finishes.
    assert!(!run(&mut sim, a, b, true, false));
    for _ in 0..5 {
        assert!(!run(&mut sim, a, b, false, false));
    }
    assert!(!run(&mut sim, c, d, true, false));
    for k in 1..DIV_CYCLES + 2 {
        sim.uut.start_i.next = false;
        sim.settle();
        let (done, q) = (sim.uut.done_o.val(), sim.uut.sig_o.val().to_u32() as u64);
        assert_eq!(done, k == DIV_CYCLES - 1, "done_o {k} cycles after the restart");
        if done {
            let (mc, md) = (unpacked(c).2 as u64, unpacked(d).2 as u64);
            assert_eq!(q, (mc << 27) / md | ((mc << 27) % md != 0) as u64, "the restarted division's quotient");
        }
        sim.cycle();
    }
    // A reset mid-division: no done_o, not busy.
    assert!(!run(&mut sim, a, b, true, false));
    assert!(!run(&mut sim, a, b, false, false));
    assert!(!run(&mut sim, a, b, false, true));
    for k in 0..DIV_CYCLES + 2 {
        sim.uut.rst.next = false;
        sim.settle();
        assert!(!sim.uut.done_o.val() && !sim.uut.busy_o.val(), "busy_o or done_o {k} cycles after a reset");
        sim.cycle();
    }
}
