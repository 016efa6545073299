//! `Param<V, N>` — a named constant of a block, emitted as a Verilog
//! `localparam`.
//!
//! Inside `#[hdl_gen]` only literals and signals can be written, so a Rust
//! `const` cannot stand in an expression. Rust-HDL's `Constant` can (the
//! field `qnan: Constant<Bits<32>>` is read as `self.qnan.val()` and
//! declared `localparam qnan = 32'h7fc00000;`), but it has no `Default`, so
//! every block holding one would need a hand-written constructor. `Param`
//! carries its value in its type instead: `qnan: Param<{ code::QNAN }, 32>`
//! takes its value from the named Rust constant, and the blocks keep
//! `#[derive(Default)]`. It is the same `Constant` underneath, so the Verilog
//! is what Rust-HDL emits for one.
use super::bits::Bits;
use rust_hdl::prelude::{Block, Constant, Logic, Probe};

#[derive(Copy, Clone, Debug)]
pub struct Param<const V: u64, const N: usize>(Constant<Bits<N>>);

impl<const V: u64, const N: usize> Param<V, N> {
    /// The value (`V` as N bits).
    #[inline(always)]
    pub fn val(&self) -> Bits<N> {
        self.0.val()
    }
}

impl<const V: u64, const N: usize> Default for Param<V, N> {
    fn default() -> Self {
        Param(Constant::new(Bits::<N>::from(V)))
    }
}

impl<const V: u64, const N: usize> Logic for Param<V, N> {
    fn update(&mut self) {}

    fn connect(&mut self) {}
}

impl<const V: u64, const N: usize> Block for Param<V, N> {
    fn connect_all(&mut self) {}

    fn update_all(&mut self) {}

    fn has_changed(&self) -> bool {
        false
    }

    fn accept(&self, name: &str, probe: &mut dyn Probe) {
        self.0.accept(name, probe);
    }
}
