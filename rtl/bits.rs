//! `Bits<N>` for the blocks of this crate: Rust-HDL's bit-vector type with
//! the same interface and arithmetic, for widths 1‥32, without its slow
//! path.
//!
//! Why. Rust-HDL 0.46 (`rust_hdl::core::bits::Bits`) computes every shift —
//! and so every `get_bits` slice, which is a shift — through a heap-allocated
//! `BigUint`, even for words of 32 bits or fewer. The FPU slices and shifts
//! on nearly every line, and the native simulation evaluates every block on
//! every settling pass, so those allocations were about two thirds of the
//! simulation's time. This type is a plain `u32` masked to `N` bits.
//!
//! What stays the same. Only the value type changes: the blocks are still
//! Rust-HDL blocks (`Signal`, `DFF`, `#[hdl_gen]`), simulated by Rust-HDL's
//! own `update_all`/`has_changed` loop, and their Verilog is generated from
//! the same source text (`hdl_gen` translates the syntax, not the values),
//! so the emitted Verilog is byte for byte what it was. Every operation
//! matches `rust_hdl::core::bits::Bits` bit for bit, including its panics on
//! literals that do not fit; the tests at the end check each one against it
//! on random operands. The type descriptor, VCD values and Verilog literals
//! are Rust-HDL's own.
//!
//! Use: the RTL files import [`crate::prelude`] (Rust-HDL's prelude
//! with this `Bits`, [`bits`] and [`bit_cast`] in place of its own). Widths
//! above 32 do not compile (the blocks never need them; split wide values).
//! A Rust-HDL widget whose ports fix Rust-HDL's own type would take
//! [`HdlBits`] (none does today: the microcode ROM is `MicrocodeRom`).
use rust_hdl::core::ast::VerilogLiteral;
use rust_hdl::core::synth::{Synth, VCDValue};
use rust_hdl::core::type_descriptor::{TypeDescriptor, TypeKind};
use std::cmp::Ordering;

/// Rust-HDL's own bit vector (for widgets whose ports fix it).
pub type HdlBits<const N: usize> = rust_hdl::core::bits::Bits<N>;

/// Integer literals in operations (`x + 1`, `x == 3`): Rust-HDL's `LiteralType`.
pub type Literal = u64;

/// An `N`-bit unsigned value, 1 ≤ N ≤ 32; arithmetic wraps modulo 2^N.
#[derive(Copy, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Bits<const N: usize>(u32);

impl<const N: usize> Bits<N> {
    /// Compile-time check of the width (evaluated wherever the type is built).
    const WIDTH_OK: () = assert!(N >= 1 && N <= 32, "crate::bits::Bits is for widths 1..=32");
    const MASK: u32 = {
        let () = Self::WIDTH_OK;
        if N >= 32 {
            u32::MAX
        } else {
            (1u32 << N) - 1
        }
    };

    #[inline(always)]
    fn raw(x: u32) -> Self {
        Bits(x & Self::MASK)
    }

    /// The value as a literal; panics if it does not fit in N bits (as Rust-HDL).
    #[inline(always)]
    fn lit(x: Literal) -> Self {
        assert!(x <= Self::MASK as Literal, "Value 0x{x:x} does not fit into bitvector of length {N}");
        Bits(x as u32)
    }

    #[inline(always)]
    pub fn any(&self) -> bool {
        self.0 != 0
    }

    #[inline(always)]
    pub fn all(&self) -> bool {
        self.0 == Self::MASK
    }

    /// Parity (odd number of ones).
    #[inline(always)]
    pub fn xor(&self) -> bool {
        self.0.count_ones() & 1 == 1
    }

    pub fn index(&self) -> usize {
        self.0 as usize
    }

    pub fn len(&self) -> usize {
        N
    }

    pub fn is_empty(&self) -> bool {
        false
    }

    pub const fn width() -> usize {
        N
    }

    pub fn mask() -> Self {
        Bits(Self::MASK)
    }

    #[inline(always)]
    pub fn get_bit(&self, index: usize) -> bool {
        assert!(index < N);
        self.0 >> index & 1 == 1
    }

    pub fn replace_bit(&self, index: usize, val: bool) -> Self {
        assert!(index < N);
        let m = 1u32 << index;
        Bits(if val { self.0 | m } else { self.0 & !m })
    }

    /// `M` bits from bit `index` up (bits above the top read 0).
    #[inline(always)]
    pub fn get_bits<const M: usize>(&self, index: usize) -> Bits<M> {
        assert!(index <= N);
        bit_cast::<M, N>(*self >> index as Literal)
    }

    pub fn set_bits<const M: usize>(&mut self, index: usize, rhs: Bits<M>) {
        assert!(index <= N);
        assert!(index + M <= N);
        let mask = !(bit_cast::<N, M>(Bits::<M>::mask()) << index as Literal);
        *self = (*self & mask) | (bit_cast::<N, M>(rhs) << index as Literal);
    }

    pub fn to_u8(self) -> u8 {
        assert!(N <= 8, "Cannot convert Bits::<{N}> to u8 - too many bits");
        self.0 as u8
    }

    pub fn to_u16(self) -> u16 {
        assert!(N <= 16, "Cannot convert Bits::<{N}> to u16 - too many bits");
        self.0 as u16
    }

    pub fn to_u32(self) -> u32 {
        self.0
    }

    pub fn to_u64(self) -> u64 {
        self.0 as u64
    }

    pub fn to_u128(self) -> u128 {
        self.0 as u128
    }

    /// The same value as Rust-HDL's own type.
    pub fn to_hdl(self) -> HdlBits<N> {
        HdlBits::<N>::from(self.0 as u64)
    }
}

impl<const N: usize> From<Bits<N>> for HdlBits<N> {
    /// [`Bits::to_hdl`]: for a port of Rust-HDL's own type (`.into()` in a
    /// block is the identity in the Verilog).
    fn from(x: Bits<N>) -> Self {
        x.to_hdl()
    }
}

/// `x` as an `N`-bit value (panics if it does not fit), like `rust_hdl::bits`.
#[inline(always)]
pub fn bits<const N: usize>(x: Literal) -> Bits<N> {
    Bits::<N>::lit(x)
}

/// Truncates to, or zero-extends to, `M` bits, like `rust_hdl::bit_cast`.
#[inline(always)]
pub fn bit_cast<const M: usize, const N: usize>(x: Bits<N>) -> Bits<M> {
    Bits::<M>::raw(x.0)
}

impl<const N: usize> From<Literal> for Bits<N> {
    #[inline(always)]
    fn from(x: Literal) -> Self {
        Bits::<N>::lit(x)
    }
}

impl<const N: usize> From<Bits<N>> for Literal {
    fn from(x: Bits<N>) -> Self {
        x.0 as Literal
    }
}

impl<const N: usize> From<HdlBits<N>> for Bits<N> {
    fn from(x: HdlBits<N>) -> Self {
        Bits::<N>::lit(x.to_u64())
    }
}

macro_rules! binary {
    ($trait: ident, $func: ident, $op: expr) => {
        impl<const N: usize> std::ops::$trait<Bits<N>> for Bits<N> {
            type Output = Bits<N>;
            #[inline(always)]
            fn $func(self, rhs: Bits<N>) -> Bits<N> {
                Bits::<N>::raw($op(self.0, rhs.0))
            }
        }
        impl<const N: usize> std::ops::$trait<Literal> for Bits<N> {
            type Output = Bits<N>;
            #[inline(always)]
            fn $func(self, rhs: Literal) -> Bits<N> {
                Bits::<N>::raw($op(self.0, Bits::<N>::lit(rhs).0))
            }
        }
        impl<const N: usize> std::ops::$trait<Bits<N>> for Literal {
            type Output = Bits<N>;
            #[inline(always)]
            fn $func(self, rhs: Bits<N>) -> Bits<N> {
                Bits::<N>::raw($op(Bits::<N>::lit(self).0, rhs.0))
            }
        }
    };
}

binary!(Add, add, u32::wrapping_add);
binary!(Sub, sub, u32::wrapping_sub);
binary!(BitAnd, bitand, |a: u32, b: u32| a & b);
binary!(BitOr, bitor, |a: u32, b: u32| a | b);
binary!(BitXor, bitxor, |a: u32, b: u32| a ^ b);

impl<const N: usize> std::ops::Not for Bits<N> {
    type Output = Bits<N>;
    #[inline(always)]
    fn not(self) -> Bits<N> {
        Bits::<N>::raw(!self.0)
    }
}

impl<const N: usize> std::ops::Shl<Literal> for Bits<N> {
    type Output = Bits<N>;
    #[inline(always)]
    fn shl(self, rhs: Literal) -> Bits<N> {
        if rhs >= N as Literal {
            Bits(0)
        } else {
            Bits::<N>::raw(self.0 << rhs)
        }
    }
}

impl<const N: usize> std::ops::Shr<Literal> for Bits<N> {
    type Output = Bits<N>;
    #[inline(always)]
    fn shr(self, rhs: Literal) -> Bits<N> {
        if rhs >= N as Literal {
            Bits(0)
        } else {
            Bits(self.0 >> rhs)
        }
    }
}

impl<const M: usize, const N: usize> std::ops::Shl<Bits<M>> for Bits<N> {
    type Output = Bits<N>;
    #[inline(always)]
    fn shl(self, rhs: Bits<M>) -> Bits<N> {
        self << rhs.0 as Literal
    }
}

impl<const M: usize, const N: usize> std::ops::Shr<Bits<M>> for Bits<N> {
    type Output = Bits<N>;
    #[inline(always)]
    fn shr(self, rhs: Bits<M>) -> Bits<N> {
        self >> rhs.0 as Literal
    }
}

/// The only multiplication Rust-HDL has: 16 × 16 → 32 bits.
impl std::ops::Mul<Bits<16>> for Bits<16> {
    type Output = Bits<32>;
    #[inline(always)]
    fn mul(self, rhs: Bits<16>) -> Bits<32> {
        Bits(self.0 * rhs.0)
    }
}

impl<const N: usize> PartialEq<Literal> for Bits<N> {
    #[inline(always)]
    fn eq(&self, other: &Literal) -> bool {
        *self == Bits::<N>::lit(*other)
    }
}

impl<const N: usize> PartialEq<Bits<N>> for Literal {
    fn eq(&self, other: &Bits<N>) -> bool {
        Bits::<N>::lit(*self) == *other
    }
}

impl<const N: usize> PartialOrd<Literal> for Bits<N> {
    #[inline(always)]
    fn partial_cmp(&self, other: &Literal) -> Option<Ordering> {
        self.partial_cmp(&Bits::<N>::lit(*other))
    }
}

impl<const N: usize> PartialOrd<Bits<N>> for Literal {
    fn partial_cmp(&self, other: &Bits<N>) -> Option<Ordering> {
        Bits::<N>::lit(*self).partial_cmp(other)
    }
}

impl<const N: usize> std::fmt::Debug for Bits<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{N}'h{:x}", self.0)
    }
}

impl<const N: usize> std::fmt::LowerHex for Bits<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        std::fmt::LowerHex::fmt(&self.0, f)
    }
}

impl<const N: usize> std::fmt::Binary for Bits<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:0width$b}", self.0, width = N)
    }
}

/// Declared, traced and emitted exactly as Rust-HDL's `Bits<N>`.
impl<const N: usize> Synth for Bits<N> {
    const BITS: usize = N;

    fn descriptor() -> TypeDescriptor {
        TypeDescriptor { name: format!("Bits::<{N}>"), kind: TypeKind::Bits(N) }
    }

    fn vcd(self) -> VCDValue {
        self.to_hdl().into()
    }

    fn verilog(self) -> VerilogLiteral {
        self.to_hdl().into()
    }
}

#[cfg(test)]
mod tests {
    //! Each operation against Rust-HDL's own `Bits`, on random operands.
    use super::{bit_cast, Bits, HdlBits, Literal};
    use proptest::prelude::*;
    use proptest::test_runner::FileFailurePersistence;
    use rust_hdl::core::synth::Synth;

    fn ours<const N: usize>(x: u64) -> Bits<N> {
        Bits::<N>::from(x & Bits::<N>::mask().to_u64())
    }

    fn theirs<const N: usize>(x: u64) -> HdlBits<N> {
        HdlBits::<N>::from(x & Bits::<N>::mask().to_u64())
    }

    /// Every operation of width N on (a, b), shift amount s, bit index i.
    fn check<const N: usize>(a: u64, b: u64, s: u64, i: usize) {
        let (x, y, hx, hy) = (ours::<N>(a), ours::<N>(b), theirs::<N>(a), theirs::<N>(b));
        let same = |o: Bits<N>, h: HdlBits<N>, what: &str| {
            assert_eq!(o.to_u64(), h.to_u64(), "Bits<{N}> {what}: a={a:#x} b={b:#x} s={s} i={i}")
        };
        same(x + y, hx + hy, "+");
        same(x - y, hx - hy, "-");
        same(x & y, hx & hy, "&");
        same(x | y, hx | hy, "|");
        same(x ^ y, hx ^ hy, "^");
        same(!x, !hx, "!");
        same(x << s, hx << s, "<< lit");
        same(x >> s, hx >> s, ">> lit");
        let s5 = Bits::<6>::from(s % 64);
        same(x << s5, hx << HdlBits::<6>::from(s % 64), "<< bits");
        same(x >> s5, hx >> HdlBits::<6>::from(s % 64), ">> bits");
        let l = b & Bits::<N>::mask().to_u64();
        same(x + l, hx + l, "+ lit");
        same(x - l, hx - l, "- lit");
        same(l - x, l - hx, "lit -");
        same(x & l, hx & l, "& lit");
        same(x | l, hx | l, "| lit");
        same(x ^ l, hx ^ l, "^ lit");
        assert_eq!(x < y, hx < hy);
        assert_eq!(x == y, hx == hy);
        assert_eq!(x >= l, hx >= l);
        assert_eq!(x == l, hx == l);
        assert_eq!(x.any(), hx.any());
        assert_eq!(x.all(), hx.all());
        assert_eq!(x.xor(), hx.xor());
        let i = i % N;
        assert_eq!(x.get_bit(i), hx.get_bit(i));
        same(x.replace_bit(i, b & 1 == 1), hx.replace_bit(i, b & 1 == 1), "replace_bit");
        assert_eq!(x.get_bits::<5>(i).to_u64(), hx.get_bits::<5>(i).to_u64(), "get_bits<5>({i})");
        assert_eq!(x.get_bits::<1>(i).to_u64(), hx.get_bits::<1>(i).to_u64(), "get_bits<1>({i})");
        assert_eq!(bit_cast::<7, N>(x).to_u64(), rust_hdl::core::bits::bit_cast::<7, N>(hx).to_u64());
        assert_eq!(bit_cast::<32, N>(x).to_u64(), rust_hdl::core::bits::bit_cast::<32, N>(hx).to_u64());
        assert_eq!(x.vcd(), hx.vcd());
        assert_eq!(format!("{:?}", x.verilog()), format!("{:?}", hx.verilog()));
        assert_eq!(format!("{:?}", Bits::<N>::descriptor()), format!("{:?}", HdlBits::<N>::descriptor()));
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: Some(Box::new(FileFailurePersistence::Direct(concat!(env!("CARGO_MANIFEST_DIR"), "/../testbench/proptest-regressions/bits.txt")))), ..ProptestConfig::default() })]
        #[test]
        fn every_operation_matches_rust_hdl(a: u64, b: u64, s in 0u64..70, i in 0usize..32) {
            check::<1>(a, b, s, i);
            check::<3>(a, b, s, i);
            check::<5>(a, b, s, i);
            check::<10>(a, b, s, i);
            check::<16>(a, b, s, i);
            check::<24>(a, b, s, i);
            check::<28>(a, b, s, i);
            check::<31>(a, b, s, i);
            check::<32>(a, b, s, i);
        }

        #[test]
        fn multiply_matches_rust_hdl(a in 0u64..65536, b in 0u64..65536) {
            let p = Bits::<16>::from(a) * Bits::<16>::from(b);
            let h = HdlBits::<16>::from(a) * HdlBits::<16>::from(b);
            prop_assert_eq!(p.to_u64(), h.to_u64());
        }
    }

    #[test]
    fn literals_that_do_not_fit_panic_like_rust_hdl() {
        for (n, x) in [(4usize, 16 as Literal), (10, 1024)] {
            let ours = std::panic::catch_unwind(|| match n {
                4 => Bits::<4>::from(x).to_u64(),
                _ => Bits::<10>::from(x).to_u64(),
            });
            let theirs = std::panic::catch_unwind(|| match n {
                4 => HdlBits::<4>::from(x).to_u64(),
                _ => HdlBits::<10>::from(x).to_u64(),
            });
            assert!(ours.is_err() && theirs.is_err(), "{x} into Bits<{n}> must panic in both");
        }
    }
}
