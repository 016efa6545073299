//! Microcode: the schedule (`schedule.rs`) encoded as two ROMs addressed by
//! the sequencer's step counter `pc` (one word per step; a schedule longer
//! than the ROM is run-length coded, see [`Microcode`]).
//!
//! Issue word (17 bits) — what the FPU starts this step:
//!
//! | bits    | field   | meaning |
//! |---------|---------|---------|
//! | 0       | `issue` | raise the FPU's `start_i` |
//! | 3:1     | `op`    | FPU operation (SPEC §4 codes) |
//! | 9:4     | `src_a` | operand a: 0‥31 register, 32 +0.0, 33 1.0, 34 EPSILON, 35 `result_o` (forwarded) |
//! | 10      | `abs_a` | clear a's sign bit (`|a|`) |
//! | 16:11   | `src_b` | operand b, same coding |
//!
//! At the last step `src_a` names the register holding `t`, which becomes
//! `data_o` on a hit.
//!
//! Control word (17 bits) — what the sequencer does with `result_o`:
//!
//! | bits    | field       | meaning |
//! |---------|-------------|---------|
//! | 0       | `we`        | write `result_o` into register `waddr` |
//! | 5:1     | `waddr`     | register written |
//! | 9:6     | `chk_mask`  | miss when `result_o[3:0] & chk_mask ≠ 0` (`{unordered, gt, eq, lt}`) |
//! | 13:10   | `chk_group` | one-hot exit group the miss is recorded for (Parallel, U, V, T) |
//! | 14      | `exit`      | exit with a miss if one is recorded for any group in `exit_mask` |
//! | 15      | `last`      | last step: no miss means a hit |
//! | 19:16   | `exit_mask` | groups decided at this step (every group up to this one) |
use super::program::{Constant, ExitKind, FpuOp};
use super::schedule::{Operand, Schedule};

pub const SRC_ZERO: u32 = 32;
pub const SRC_ONE: u32 = 33;
pub const SRC_EPSILON: u32 = 34;
pub const SRC_FORWARD: u32 = 35;

/// Address width of the microcode ROMs.
pub const PC_BITS: usize = 7;

fn group(e: ExitKind) -> u32 {
    match e {
        ExitKind::Parallel => 0,
        ExitKind::U => 1,
        ExitKind::V => 2,
        ExitKind::T | ExitKind::Hit => 3,
    }
}

fn src(o: Operand) -> u32 {
    match o {
        Operand::Reg(r) => r as u32,
        Operand::Const(Constant::Zero) => SRC_ZERO,
        Operand::Const(Constant::One) => SRC_ONE,
        Operand::Const(Constant::Epsilon) => SRC_EPSILON,
        Operand::Forward => SRC_FORWARD,
    }
}

/// The two ROM images, one word per entry, and the idle steps before each.
///
/// A schedule of at most `2^PC_BITS` steps is stored one entry per step,
/// `hold` all 0 (the list schedules: one ROM word per cycle of `Run`). A
/// longer one (the sequential schedules, whose steps are mostly waits for the
/// one operation in flight) is *run-length coded*: only the steps that do
/// something are entries, and `hold[k]` counts the idle steps before entry
/// `k`, during which the ROM puts out 0 words and keeps `pc` (see
/// `microcode_rom.rs`). The cycle-by-cycle behaviour is the schedule's
/// either way.
pub struct Microcode {
    pub issue: Vec<u32>,
    pub control: Vec<u32>,
    pub hold: Vec<u32>,
}

impl Microcode {
    /// Whether the ROM is run-length coded (some `hold` is not 0).
    pub fn coded(&self) -> bool {
        self.hold.iter().any(|&h| h != 0)
    }
}

pub fn encode(s: &Schedule) -> Microcode {
    let coded = s.steps.len() > 1 << PC_BITS;
    let first = &s.steps[0];
    assert!(
        first.write.is_none() && first.check.is_none() && first.exit.is_none(),
        "step 0 runs in the start cycle and may only issue"
    );
    let mut issue = vec![];
    let mut control = vec![];
    let mut hold = vec![];
    let mut idle = 0;
    for st in &s.steps {
        if coded && *st == super::schedule::Step::default() {
            idle += 1;
            continue;
        }
        hold.push(idle);
        idle = 0;
        let mut w = 0u32;
        if let Some(i) = &st.issue {
            w |= 1;
            w |= (i.op as u32) << 1;
            w |= src(i.a) << 4;
            w |= (i.abs_a as u32) << 10;
            w |= src(i.b) << 11;
        }
        if st.last {
            assert!(st.issue.is_none(), "the last step reads t on port a");
            w |= (s.t_reg as u32) << 4;
        }
        issue.push(w);
        let mut c = 0u32;
        if let Some(r) = st.write {
            c |= 1 | (r as u32) << 1;
        }
        if let Some(k) = st.check {
            c |= (k.mask as u32) << 6;
            c |= (1 << group(k.exit)) << 10;
        }
        if let Some(e) = st.exit {
            c |= 1 << 14;
            c |= ((2u32 << group(e)) - 1) << 16;
        }
        if st.last {
            c |= 1 << 15;
        }
        control.push(c);
    }
    // Coded, `pc` + 1 must not wrap to 0 (the ROM holds only while the top
    // asks for a step other than 0).
    assert!(issue.len() < 1 << PC_BITS, "program longer than the ROM, even run-length coded");
    assert_eq!(hold[0], 0, "step 0 runs in the start cycle");
    Microcode { issue, control, hold }
}

/// Opcode of an issue word (for monitors and listings).
pub fn issue_op(word: u32) -> Option<FpuOp> {
    if word & 1 == 0 {
        return None;
    }
    Some(match (word >> 1) & 7 {
        0 => FpuOp::Add,
        1 => FpuOp::Sub,
        2 => FpuOp::Mul,
        3 => FpuOp::Div,
        _ => FpuOp::Cmp,
    })
}
