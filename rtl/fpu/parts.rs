//! How one block type builds different circuits per configuration.
//!
//! A Rust-HDL block's structure is its fields, and its logic is one
//! `#[hdl_gen]` function. The FPU's blocks vary with the configuration
//! ([`raytri_spec::config::FpuConfig`]) in two ways, both chosen when the block is
//! constructed:
//!
//! - [`Opt<T>`]: a field that exists only in some configurations. When
//!   absent, Rust-HDL neither simulates nor declares it (no register, no
//!   wire, no submodule in the Verilog); when present, it is exactly a field
//!   of type `T` of the same name.
//! - [`Part<K>`]: the logic, split into pieces in statement order, each
//!   named by a `usize` constant that says what it does (a const generic
//!   takes a number, not a name: `impl Part<S1_TO_S2> for Fpu`).
//!   Each piece is an ordinary `#[hdl_gen]` function; the block's `Logic`
//!   runs (natively) and emits (Verilog) the pieces of its configuration, one
//!   after the other, as one combinational block ([`hdl`]). A piece only
//!   present in some configurations touches only the fields present in them.
//!   `dff_setup!` lists registers at compile time, so a block whose registers
//!   vary sets them up itself: natively with `dff_setup!` per register group,
//!   [`connect_dffs!`] likewise, and in Verilog with [`dff_setup_hdl`] over
//!   the names in the order the default configuration always had.
//!
//! So the default configuration emits exactly the statements and the
//! declarations it had as one function (the FPU's, since its input stage,
//! with S0 reading the ports through a pass-through block, `input.rs`), and
//! another configuration emits its own, with no dead logic left for the
//! synthesizer. Every configuration's
//! Verilog is simulated against the native model (testbench/fpu.rs): that
//! comparison is what shows each composition right.
use rust_hdl::prelude::*;
use std::ops::{Deref, DerefMut};

/// A field present in some configurations only (see the module comment);
/// `ON` says whether `Default` builds it (the default configuration's blocks
/// derive `Default`).
#[derive(Clone, Debug)]
pub struct Opt<T, const ON: bool = false>(Option<T>);

impl<T, const ON: bool> Opt<T, ON> {
    /// The field, present.
    pub fn some(t: T) -> Self {
        Opt(Some(t))
    }

    /// The field, absent.
    pub fn none() -> Self {
        Opt(None)
    }

    /// Present when `on`, with its default value.
    pub fn when(on: bool) -> Self
    where
        T: Default,
    {
        Opt(on.then(T::default))
    }

    pub fn is_some(&self) -> bool {
        self.0.is_some()
    }
}

impl<T: Default, const ON: bool> Default for Opt<T, ON> {
    fn default() -> Self {
        Opt(ON.then(T::default))
    }
}

impl<T, const ON: bool> Deref for Opt<T, ON> {
    type Target = T;
    fn deref(&self) -> &T {
        self.0.as_ref().expect("a field used in a configuration that does not build it")
    }
}

impl<T, const ON: bool> DerefMut for Opt<T, ON> {
    fn deref_mut(&mut self) -> &mut T {
        self.0.as_mut().expect("a field used in a configuration that does not build it")
    }
}

// `#[hdl_gen]`'s `connect` calls `self.field.connect()`, which finds this
// method before the one behind `Deref`: it must mark the field itself.
impl<T: Block, const ON: bool> Logic for Opt<T, ON> {
    fn update(&mut self) {}

    fn connect(&mut self) {
        if let Some(t) = &mut self.0 {
            t.connect();
        }
    }
}

impl<T: Block, const ON: bool> Block for Opt<T, ON> {
    fn connect_all(&mut self) {
        if let Some(t) = &mut self.0 {
            t.connect_all();
        }
    }

    fn update_all(&mut self) {
        if let Some(t) = &mut self.0 {
            t.update_all();
        }
    }

    fn has_changed(&self) -> bool {
        self.0.as_ref().is_some_and(|t| t.has_changed())
    }

    fn accept(&self, name: &str, probe: &mut dyn Probe) {
        if let Some(t) = &self.0 {
            t.accept(name, probe);
        }
    }
}

/// Piece `K` of a block's logic (see the module comment): implemented with
/// `#[hdl_gen] fn update`, which also generates `connect` and `hdl`.
pub trait Part<const K: usize> {
    fn update(&mut self);
    fn connect(&mut self);
    fn hdl(&self) -> Verilog;
}

/// The statements of one piece.
pub fn statements(v: Verilog) -> ast::VerilogBlock {
    match v {
        Verilog::Combinatorial(b) => b,
        _ => unreachable!("an #[hdl_gen] piece is combinational"),
    }
}

/// The pieces' statements in order, as one combinational block.
pub fn hdl(pieces: impl IntoIterator<Item = Verilog>) -> Verilog {
    Verilog::Combinatorial(pieces.into_iter().flat_map(statements).collect())
}

/// `v` with each signal named in `constants` replaced by that constant's
/// value, a 32-bit literal: how an `#[hdl_gen]` body names a constant of
/// ours. `#[hdl_gen]` takes a path for a signal's name, so the body
/// compares with the constant natively and names it in the Verilog, where
/// this writes the number in as if it were a literal of the body.
pub fn with_literals(v: Verilog, constants: &[(&str, u32)]) -> Verilog {
    fn expr(e: &mut ast::VerilogExpression, c: &[(&str, u32)]) {
        use ast::VerilogExpression as E;
        match e {
            E::Signal(name) => {
                if let Some(&(_, value)) = c.iter().find(|(n, _)| n == name) {
                    *e = E::Literal(value.into());
                }
            }
            E::Literal(_) => {}
            E::Cast(x, _) | E::Signed(x) | E::Unsigned(x) | E::Paren(x) | E::Unary(_, x) => expr(x, c),
            E::Binary(x, _, y) | E::Index(x, y) | E::Slice(x, _, y) => {
                expr(x, c);
                expr(y, c);
            }
            E::IndexReplace(x, y, z) => {
                expr(x, c);
                expr(y, c);
                expr(z, c);
            }
        }
    }
    fn block(b: &mut ast::VerilogBlock, c: &[(&str, u32)]) {
        for s in b.iter_mut() {
            statement(s, c);
        }
    }
    fn statement(s: &mut ast::VerilogStatement, c: &[(&str, u32)]) {
        use ast::VerilogStatement as S;
        match s {
            S::Assignment(l, r) => {
                expr(l, c);
                expr(r, c);
            }
            S::SliceAssignment { base, offset, replacement, .. } => {
                expr(base, c);
                expr(offset, c);
                expr(replacement, c);
            }
            S::If(i) => {
                expr(&mut i.test, c);
                block(&mut i.then, c);
                match &mut i.otherwise {
                    ast::VerilogBlockOrConditional::Block(b) => block(b, c),
                    ast::VerilogBlockOrConditional::Conditional(s) => statement(s, c),
                    ast::VerilogBlockOrConditional::None => {}
                }
            }
            S::Match(m) => {
                expr(&mut m.test, c);
                for case in &mut m.cases {
                    block(&mut case.block, c);
                }
            }
            S::Loop(l) => block(&mut l.block, c),
            S::Macro(b) => block(b, c),
            S::Comment(_) | S::Link(_) => {}
        }
    }
    let mut b = statements(v);
    block(&mut b, constants);
    Verilog::Combinatorial(b)
}

/// What `dff_setup!(self, clk, a, b, …)` emits in Verilog, for the register
/// names `dffs` (each `x.clock = clk`, then each `x.d = x.q`), as one piece.
pub fn dff_setup_hdl(clk: &str, dffs: &[&str]) -> Verilog {
    let sig = |s: String| ast::VerilogExpression::Signal(s);
    let mut ret: Vec<ast::VerilogStatement> = dffs
        .iter()
        .map(|d| ast::VerilogStatement::Assignment(sig(format!("{d}$clock$next")), sig(clk.to_string())))
        .collect();
    ret.extend(
        dffs.iter()
            .map(|d| ast::VerilogStatement::Assignment(sig(format!("{d}$d$next")), sig(format!("{d}$q")))),
    );
    Verilog::Combinatorial(vec![ast::VerilogStatement::Macro(ret)])
}

/// What `#[hdl_gen]` makes of `dff_setup!(self, clk, a, b, …)` in `connect`.
macro_rules! connect_dffs {
    ($self:ident, $($dff:ident),+) => {
        $(
            rust_hdl::core::logic::logic_connect_fn(&mut $self.$dff.clock);
            rust_hdl::core::logic::logic_connect_fn(&mut $self.$dff.d);
        )+
    };
}
pub(crate) use connect_dffs;

/// A block's registers, listed once: each group with the configurations
/// that build it (a predicate on the block), in the order of the Verilog's
/// `dff_setup` block. Makes the block's `dff_names` (for
/// [`dff_setup_hdl`]), `setup_dffs` (what `dff_setup!` does natively) and
/// `connect_dffs` (what `#[hdl_gen]` connects for it, [`connect_dffs!`]).
macro_rules! registers {
    ($ty:ty { $($built:expr => [$($dff:ident),+ $(,)?],)+ }) => {
        impl $ty {
            /// The registers' names, in the order of the Verilog's `dff_setup` block.
            fn dff_names(&self) -> Vec<&'static str> {
                let mut v = vec![];
                $(if ($built)(&*self) {
                    v.extend([$(stringify!($dff)),+]);
                })+
                v
            }

            /// What `dff_setup!` does natively, for every register built.
            fn setup_dffs(&mut self) {
                $(if ($built)(&*self) {
                    dff_setup!(self, clk, $($dff),+);
                })+
            }

            /// What `#[hdl_gen]` connects for `dff_setup!`, for every register built.
            fn connect_dffs(&mut self) {
                $(if ($built)(&*self) {
                    $crate::fpu::parts::connect_dffs!(self, $($dff),+);
                })+
            }
        }
    };
}
pub(crate) use registers;

/// Runs, connects or emits (`$f` = `update`, `connect`, `hdl`) piece `$k`
/// of block type `$ty`, one of its pieces `$n…` (their constants).
macro_rules! piece {
    ($ty:ty, [$($n:tt),+], $self:ident, $k:expr, $f:ident) => {
        match $k {
            $($n => <$ty as $crate::fpu::parts::Part<$n>>::$f($self),)+
            k => unreachable!("no piece {k}"),
        }
    };
}
pub(crate) use piece;

/// A block's `Logic`, put together from its pieces: `update`, `connect` and
/// `hdl` run, connect or emit each of `self.pieces()` in order (`[$n, …]`
/// names every piece the block has). With `registers`, the block's
/// registers ([`registers!`]) are set up and connected first and their
/// `dff_setup` block heads the Verilog; with `literals = C`, the Verilog's
/// numbers that equal one of the constants `C` are written as their names
/// ([`with_literals`]).
macro_rules! pieces_logic {
    ($ty:ty, [$($n:tt),+]) => {
        $crate::fpu::parts::pieces_logic!(@ self, $ty, [$($n),+], {}, {}, vec![], |v| v);
    };
    ($ty:ty, [$($n:tt),+], registers) => {
        $crate::fpu::parts::pieces_logic!(
            @ self, $ty, [$($n),+],
            { self.setup_dffs(); },
            { self.connect_dffs(); },
            vec![$crate::fpu::parts::dff_setup_hdl("clk", &self.dff_names())],
            |v| v
        );
    };
    ($ty:ty, [$($n:tt),+], literals = $lit:expr) => {
        $crate::fpu::parts::pieces_logic!(@ self, $ty, [$($n),+], {}, {}, vec![], |v| $crate::fpu::parts::with_literals(v, $lit));
    };
    (@ $s:ident, $ty:ty, [$($n:tt),+], { $($setup:tt)* }, { $($connect:tt)* }, $head:expr, |$v:ident| $wrap:expr) => {
        impl Logic for $ty {
            fn update(&mut $s) {
                $($setup)*
                for k in $s.pieces().iter().copied() {
                    $crate::fpu::parts::piece!($ty, [$($n),+], $s, k, update);
                }
            }

            fn connect(&mut $s) {
                $($connect)*
                for k in $s.pieces().iter().copied() {
                    $crate::fpu::parts::piece!($ty, [$($n),+], $s, k, connect);
                }
            }

            fn hdl(&$s) -> Verilog {
                let mut v: Vec<Verilog> = $head;
                v.extend($s.pieces().iter().map(|&k| $crate::fpu::parts::piece!($ty, [$($n),+], $s, k, hdl)));
                let $v = $crate::fpu::parts::hdl(v);
                $wrap
            }
        }
    };
}
pub(crate) use pieces_logic;
