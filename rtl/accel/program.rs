//! The Möller–Trumbore algorithm of SPEC §2 as a program of FPU operations.
//!
//! The thesis ran it on three vector units (`sub_vector`, `dot_product`,
//! `cross_product`), each with its own FSM, taking turns on one FPU. Here the
//! same three vector operations are *small programs* — templates that expand
//! into FPU operations in exactly the SPEC's order of evaluation — and one
//! sequencer runs all of them, interleaved by the scheduler (`schedule.rs`)
//! so that independent operations overlap in the FPU's pipeline.
//!
//! The early exits become compare operations whose results the sequencer
//! tests (`Check`): `|a| < EPSILON` is the SPEC's `a > −EPSILON and
//! a < EPSILON` (both are false for NaN, and they agree for every other
//! value including ±0), so exit 1 costs one compare instead of two.

use raytri_spec::Exit;

/// FPU operation codes (SPEC §4).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum FpuOp {
    Add = 0,
    Sub = 1,
    Mul = 2,
    Div = 3,
    Cmp = 4,
}

impl FpuOp {
    /// Latency in cycles on the FPU of configuration `fpu`
    /// ([`raytri_spec::config::FpuConfig::latency`]).
    pub fn latency(self, fpu: &raytri_spec::config::FpuConfig) -> u32 {
        fpu.latency(self as u8)
    }
}

/// Where an operand comes from.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Src {
    /// Input word `0..15` in load order (O.x O.y O.z D.x … V2.z).
    Input(u8),
    /// The result of operation number `n` of the program.
    Op(usize),
    /// A constant.
    Const(Constant),
}

/// Constants the sequencer can feed to the FPU without a register.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum Constant {
    Zero,
    One,
    Epsilon,
}

impl Constant {
    /// The constant as binary32.
    pub const fn bits(self) -> u32 {
        match self {
            Constant::Zero => 0x0000_0000,
            Constant::One => 0x3F80_0000,
            Constant::Epsilon => raytri_spec::EPSILON_BITS,
        }
    }
}

/// A test of a compare result: the unit misses when `result & mask != 0`,
/// where the compare result is `{unordered, gt, eq, lt}`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Check {
    pub mask: u8,
    pub exit: Exit,
}

pub const LT: u8 = 0b0001;
pub const EQ: u8 = 0b0010;
pub const GT: u8 = 0b0100;
pub const UNORDERED: u8 = 0b1000;

/// One FPU operation of the program.
#[derive(Clone, Debug)]
pub struct Operation {
    pub op: FpuOp,
    pub a: Src,
    /// Feed `|a|` (sign bit cleared) instead of `a`.
    pub abs_a: bool,
    pub b: Src,
    /// For compares: the test applied to the result.
    pub check: Option<Check>,
    /// Name for listings and traces, e.g. `h.x` or `dot(s,h).p1`.
    pub name: String,
}

/// The whole program plus the operation whose result is `t`.
pub struct Program {
    pub ops: Vec<Operation>,
    pub t: usize,
}

struct Builder {
    ops: Vec<Operation>,
}

type V3 = [Src; 3];

impl Builder {
    fn push(&mut self, op: FpuOp, a: Src, b: Src, name: String) -> Src {
        self.ops.push(Operation { op, a, abs_a: false, b, check: None, name });
        Src::Op(self.ops.len() - 1)
    }

    fn check(&mut self, a: Src, abs_a: bool, b: Src, mask: u8, exit: Exit, name: &str) {
        self.ops.push(Operation {
            op: FpuOp::Cmp,
            a,
            abs_a,
            b,
            check: Some(Check { mask, exit }),
            name: name.into(),
        });
    }

    /// `sub(a, b) = (a.x − b.x, a.y − b.y, a.z − b.z)`
    fn sub_vector(&mut self, a: V3, b: V3, n: &str) -> V3 {
        let c = ["x", "y", "z"];
        [0, 1, 2].map(|i| self.push(FpuOp::Sub, a[i], b[i], format!("{n}.{}", c[i])))
    }

    /// `dot(a, b) = (a.x·b.x + a.y·b.y) + a.z·b.z`
    fn dot_product(&mut self, a: V3, b: V3, n: &str) -> Src {
        let p0 = self.push(FpuOp::Mul, a[0], b[0], format!("{n}.p0"));
        let p1 = self.push(FpuOp::Mul, a[1], b[1], format!("{n}.p1"));
        let p2 = self.push(FpuOp::Mul, a[2], b[2], format!("{n}.p2"));
        let s = self.push(FpuOp::Add, p0, p1, format!("{n}.s01"));
        self.push(FpuOp::Add, s, p2, n.to_string())
    }

    /// `cross(a, b) = (a.y·b.z − a.z·b.y, a.z·b.x − a.x·b.z, a.x·b.y − a.y·b.x)`
    fn cross_product(&mut self, a: V3, b: V3, n: &str) -> V3 {
        let c = ["x", "y", "z"];
        let idx = [(1, 2), (2, 0), (0, 1)];
        idx.iter()
            .enumerate()
            .map(|(i, &(j, k))| {
                let l = self.push(FpuOp::Mul, a[j], b[k], format!("{n}.{}l", c[i]));
                let r = self.push(FpuOp::Mul, a[k], b[j], format!("{n}.{}r", c[i]));
                self.push(FpuOp::Sub, l, r, format!("{n}.{}", c[i]))
            })
            .collect::<Vec<_>>()
            .try_into()
            .unwrap()
    }
}

fn input(v: u8) -> V3 {
    [Src::Input(3 * v), Src::Input(3 * v + 1), Src::Input(3 * v + 2)]
}

/// SPEC §2, operation by operation.
pub fn moller_trumbore() -> Program {
    use Constant::*;
    use Exit::*;
    let (o, d, v0, v1, v2) = (input(0), input(1), input(2), input(3), input(4));
    let mut b = Builder { ops: vec![] };
    let edge1 = b.sub_vector(v1, v0, "edge1");
    let edge2 = b.sub_vector(v2, v0, "edge2");
    let h = b.cross_product(d, edge2, "h");
    let a = b.dot_product(edge1, h, "a");
    b.check(a, true, Src::Const(Epsilon), LT, Parallel, "|a|<eps");
    let f = b.push(FpuOp::Div, Src::Const(One), a, "f".into());
    let s = b.sub_vector(o, v0, "s");
    let dsh = b.dot_product(s, h, "dot(s,h)");
    let u = b.push(FpuOp::Mul, f, dsh, "u".into());
    b.check(u, false, Src::Const(Zero), LT, U, "u<0");
    b.check(u, false, Src::Const(One), GT, U, "u>1");
    let q = b.cross_product(s, edge1, "q");
    let ddq = b.dot_product(d, q, "dot(D,q)");
    let v = b.push(FpuOp::Mul, f, ddq, "v".into());
    b.check(v, false, Src::Const(Zero), LT, V, "v<0");
    let upv = b.push(FpuOp::Add, u, v, "u+v".into());
    b.check(upv, false, Src::Const(One), GT, V, "u+v>1");
    let de2q = b.dot_product(edge2, q, "dot(edge2,q)");
    let t = b.push(FpuOp::Mul, f, de2q, "t".into());
    // Miss unless t > EPSILON: unordered, equal or less all miss.
    b.check(t, false, Src::Const(Epsilon), UNORDERED | EQ | LT, T, "t>eps");
    let t = match t {
        Src::Op(n) => n,
        _ => unreachable!(),
    };
    Program { ops: b.ops, t }
}
