//! Microcode: the schedule (`schedule.rs`) encoded as two ROMs addressed by
//! the sequencer's step counter `pc`: an issue word (what the FPU starts
//! this step) and a control word (what the sequencer does with `result_o`).
//! One word pair per step; a schedule longer than the ROM is run-length
//! coded, see [`Microcode`].
//!
//! The layout of both words is one typed table, [`ISSUE_FIELDS`] and
//! [`CONTROL_FIELDS`]: [`encode`] packs the fields with it, the ROM
//! (`microcode_rom.rs`) unpacks them into one port per field with it (in
//! the native model and in the Verilog it emits), and the monitors read
//! those ports. Nothing else knows a bit position. `raytri info --schedule`
//! prints the table.
//!
//! Operand coding (`src_a`, `src_b`): 0‥31 a register, [`SRC_ZERO`] +0.0,
//! [`SRC_ONE`] 1.0, [`SRC_EPSILON`] EPSILON, [`SRC_FORWARD`] `result_o`
//! (forwarded). At the last step `src_a` names the register holding `t`,
//! which becomes `data_o` on a hit.
use super::program::{Constant, FpuOp};
use raytri_spec::Exit;
use super::schedule::{Operand, Schedule};

pub const SRC_ZERO: u32 = 32;
pub const SRC_ONE: u32 = 33;
pub const SRC_EPSILON: u32 = 34;
pub const SRC_FORWARD: u32 = 35;

/// Address width of the microcode ROMs.
pub const PC_BITS: usize = 7;

/// Which ROM word a field is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Word {
    Issue,
    Control,
}

/// One field of a microcode word: bits `lsb .. lsb + width` of `word`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Field {
    /// Its name; the ROM's port for it is `NAME_o`.
    pub name: &'static str,
    pub word: Word,
    pub lsb: u32,
    pub width: u32,
    /// What it does.
    pub meaning: &'static str,
}

impl Field {
    /// The field's value in `word`.
    pub const fn get(self, word: u32) -> u32 {
        (word >> self.lsb) & ((1 << self.width) - 1)
    }

    /// `v` in the field's place (panics if `v` does not fit).
    pub fn put(self, v: u32) -> u32 {
        assert!(v >> self.width == 0, "{v} does not fit the {}-bit field {}", self.width, self.name);
        v << self.lsb
    }

    /// Its highest bit.
    pub const fn msb(self) -> u32 {
        self.lsb + self.width - 1
    }
}

const fn field(name: &'static str, word: Word, lsb: u32, width: u32, meaning: &'static str) -> Field {
    Field { name, word, lsb, width, meaning }
}

/// Raise the FPU's `start_i`.
pub const ISSUE: Field = field("issue", Word::Issue, 0, 1, "raise the FPU's start_i");
/// The FPU operation (SPEC §4 codes).
pub const OP: Field = field("op", Word::Issue, 1, 3, "FPU operation (SPEC §4 codes)");
/// Operand a (see the operand coding above).
pub const SRC_A: Field = field("src_a", Word::Issue, 4, 6, "operand a: register 0..31, or SRC_ZERO/ONE/EPSILON/FORWARD");
/// Clear a's sign bit (`|a|`).
pub const ABS_A: Field = field("abs_a", Word::Issue, 10, 1, "clear a's sign bit (|a|)");
/// Operand b, coded as `src_a`.
pub const SRC_B: Field = field("src_b", Word::Issue, 11, 6, "operand b, coded as src_a");
/// Write `result_o` into register `waddr`.
pub const WE: Field = field("we", Word::Control, 0, 1, "write result_o into register waddr");
/// The register written.
pub const WADDR: Field = field("waddr", Word::Control, 1, 5, "register written");
/// Miss when `result_o[3:0] & chk_mask ≠ 0` (`{unordered, gt, eq, lt}`).
pub const CHK_MASK: Field = field("chk_mask", Word::Control, 6, 4, "miss when result_o[3:0] & chk_mask != 0 ({unordered, gt, eq, lt})");
/// The one-hot exit group a miss is recorded for (Parallel, U, V, T).
pub const CHK_GROUP: Field = field("chk_group", Word::Control, 10, 4, "one-hot exit group the miss is recorded for (bit 0 Parallel, U, V, T)");
/// Exit with a miss if one is recorded for a group of `exit_mask`.
pub const EXIT: Field = field("exit", Word::Control, 14, 1, "exit with a miss if one is recorded for any group in exit_mask");
/// The last step: no miss means a hit.
pub const LAST: Field = field("last", Word::Control, 15, 1, "last step: no miss means a hit");
/// The groups decided at this step (every group up to this one).
pub const EXIT_MASK: Field = field("exit_mask", Word::Control, 16, 4, "groups decided at this step (every group up to this one)");

/// The issue word, lowest field first.
pub const ISSUE_FIELDS: [Field; 5] = [ISSUE, OP, SRC_A, ABS_A, SRC_B];
/// The control word, lowest field first.
pub const CONTROL_FIELDS: [Field; 7] = [WE, WADDR, CHK_MASK, CHK_GROUP, EXIT, LAST, EXIT_MASK];
/// Width of an issue word.
pub const ISSUE_BITS: usize = (SRC_B.lsb + SRC_B.width) as usize;
/// Width of a control word.
pub const CTRL_BITS: usize = (EXIT_MASK.lsb + EXIT_MASK.width) as usize;

/// The field table as text, one line a field (for listings).
pub fn field_table() -> String {
    let mut out = String::new();
    for (word, fields, bits) in [("issue", &ISSUE_FIELDS[..], ISSUE_BITS), ("control", &CONTROL_FIELDS[..], CTRL_BITS)] {
        out.push_str(&format!("{word} word, {bits} bits:\n"));
        for f in fields {
            let bits = if f.width == 1 { format!("{}", f.lsb) } else { format!("{}:{}", f.msb(), f.lsb) };
            out.push_str(&format!("  {bits:>5}  {:<9}  {}\n", f.name, f.meaning));
        }
    }
    out
}

fn group(e: Exit) -> u32 {
    match e {
        Exit::Parallel => 0,
        Exit::U => 1,
        Exit::V => 2,
        Exit::T | Exit::Hit => 3,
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
            w |= ISSUE.put(1) | OP.put(i.op as u32) | SRC_A.put(src(i.a)) | ABS_A.put(i.abs_a as u32) | SRC_B.put(src(i.b));
        }
        if st.last {
            assert!(st.issue.is_none(), "the last step reads t on port a");
            w |= SRC_A.put(s.t_reg as u32);
        }
        issue.push(w);
        let mut c = 0u32;
        if let Some(r) = st.write {
            c |= WE.put(1) | WADDR.put(r as u32);
        }
        if let Some(k) = st.check {
            c |= CHK_MASK.put(k.mask as u32) | CHK_GROUP.put(1 << group(k.exit));
        }
        if let Some(e) = st.exit {
            c |= EXIT.put(1) | EXIT_MASK.put((2u32 << group(e)) - 1);
        }
        if st.last {
            c |= LAST.put(1);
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
    if ISSUE.get(word) == 0 {
        return None;
    }
    Some(match OP.get(word) {
        0 => FpuOp::Add,
        1 => FpuOp::Sub,
        2 => FpuOp::Mul,
        3 => FpuOp::Div,
        _ => FpuOp::Cmp,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each word's fields tile it: contiguous from bit 0, no overlap, no gap.
    #[test]
    fn fields_tile_their_words() {
        for (fields, bits, word) in [(&ISSUE_FIELDS[..], ISSUE_BITS, Word::Issue), (&CONTROL_FIELDS[..], CTRL_BITS, Word::Control)] {
            let mut next = 0;
            for f in fields {
                assert_eq!(f.word, word, "{} is in the wrong table", f.name);
                assert_eq!(f.lsb, next, "{} does not start where the previous field ends", f.name);
                next = f.lsb + f.width;
            }
            assert_eq!(next as usize, bits);
        }
        assert_eq!((ISSUE_BITS, CTRL_BITS), (17, 20));
        assert!(SRC_FORWARD < 1 << SRC_A.width && SRC_FORWARD < 1 << SRC_B.width);
    }

    #[test]
    fn put_and_get_are_inverse_and_put_refuses_what_does_not_fit() {
        for f in ISSUE_FIELDS.iter().chain(&CONTROL_FIELDS) {
            let top = (1u32 << f.width) - 1;
            assert_eq!(f.get(f.put(top) | !(top << f.lsb)), top, "{}", f.name);
            assert!(std::panic::catch_unwind(|| f.put(top + 1)).is_err(), "{} took a value too wide", f.name);
        }
    }
}
