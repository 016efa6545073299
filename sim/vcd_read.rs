//! The project's one VCD reader (on the `vcd` crate): what the waveform
//! pictures (`raytri::figures::wave`), the net toggle counts of the
//! gate-level netlist (`netlist/toggles.rs`) and the checks of formal
//! counterexample traces (`testbench/formal.rs`) read VCDs with.
//!
//! Two ways in:
//! - [`Waves::read`] keeps the changes of a few signals, each named by its
//!   dotted path (`uut.fpu.ready_o`), as [`Trace`]s of [`Value`]s;
//! - [`Reader`] streams every change ([`Reader::for_each`]) to a caller
//!   that keeps its own state of many signals (every net of a netlist).
//!
//! A dotted path is matched scope by scope from the top; a variable whose
//! own name has dots in it (Yosys' `sim` writes `dut.clk` as one name under
//! the top scope) is found by the same path. A vector shorter than its
//! declared width is extended on the left as the VCD format says.
use anyhow::{anyhow, bail, Context, Result};
use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

/// One value of a signal.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// Bits, most significant first (a vector shorter than the declared
    /// width is extended on the left as the VCD format says).
    Bits(Vec<vcd::Value>),
    /// A string (`s…` in the VCD), as Rust-HDL writes an enum state.
    Text(String),
    /// A real (`r…`).
    Real(f64),
}

impl Value {
    /// The value as text: a bit for 1-bit values, hex for vectors (see
    /// [`hex`]), a string as itself, a real as the number.
    pub fn label(&self) -> String {
        match self {
            Value::Text(s) => s.clone(),
            Value::Real(r) => format!("{r}"),
            Value::Bits(b) if b.len() == 1 => bit_char(b[0]).to_string(),
            Value::Bits(b) => hex(b),
        }
    }

    /// A single bit.
    pub fn is_scalar(&self) -> bool {
        matches!(self, Value::Bits(b) if b.len() == 1)
    }

    /// Bits with an `x` among them.
    pub fn has_unknown(&self) -> bool {
        matches!(self, Value::Bits(b) if b.iter().any(|v| matches!(v, vcd::Value::X)))
    }

    /// Bits, all `z`.
    pub fn all_z(&self) -> bool {
        matches!(self, Value::Bits(b) if b.iter().all(|v| matches!(v, vcd::Value::Z)))
    }
}

fn bit_char(v: vcd::Value) -> char {
    match v {
        vcd::Value::V0 => '0',
        vcd::Value::V1 => '1',
        vcd::Value::X => 'x',
        vcd::Value::Z => 'z',
    }
}

/// Hex of bits given most significant first: a nibble of 0/1 as its digit,
/// all `x` as `x`, all `z` as `z`, partly `x` as `X`, partly `z` as `Z`.
fn hex(bits: &[vcd::Value]) -> String {
    use vcd::Value::*;
    let pad = (4 - bits.len() % 4) % 4;
    let fill = match bits.first() {
        Some(X) => X,
        Some(Z) => Z,
        _ => V0,
    };
    let padded: Vec<vcd::Value> = std::iter::repeat_n(fill, pad)
        .chain(bits.iter().copied())
        .collect();
    padded
        .chunks(4)
        .map(|n| {
            if n.iter().all(|b| matches!(b, V0 | V1)) {
                let d = n.iter().fold(0u32, |a, b| a * 2 + matches!(b, V1) as u32);
                char::from_digit(d, 16).unwrap()
            } else if n.iter().all(|b| matches!(b, X)) {
                'x'
            } else if n.iter().all(|b| matches!(b, Z)) {
                'z'
            } else if n.contains(&X) {
                'X'
            } else {
                'Z'
            }
        })
        .collect()
}

/// The changes of one signal.
#[derive(Clone, Debug)]
pub struct Trace {
    /// Dotted scope path, as asked for.
    pub name: String,
    /// Declared width in bits (0 for Rust-HDL's enum states).
    pub width: u32,
    /// (time in VCD units, value): times strictly increasing, consecutive
    /// values different; the last change at a timestamp wins.
    pub changes: Vec<(u64, Value)>,
}

impl Trace {
    fn push(&mut self, t: u64, v: Value) {
        if matches!(self.changes.last(), Some((lt, _)) if *lt == t) {
            self.changes.pop();
        }
        if matches!(self.changes.last(), Some((_, lv)) if *lv == v) {
            return;
        }
        self.changes.push((t, v));
    }

    /// The value at time `t` (VCD units), `None` before the first one.
    pub fn at(&self, t: u64) -> Option<&Value> {
        let i = self.changes.partition_point(|(ct, _)| *ct <= t);
        i.checked_sub(1).map(|i| &self.changes[i].1)
    }

    /// A 1-bit signal whose every value is a bit (drawn as a waveform, not a bus).
    pub fn is_digital(&self) -> bool {
        self.width == 1 && self.changes.iter().all(|(_, v)| v.is_scalar())
    }

    /// The times of its rising edges (a change to 1 from 0).
    pub fn rising_edges(&self) -> Vec<u64> {
        let one = Value::Bits(vec![vcd::Value::V1]);
        let zero = Value::Bits(vec![vcd::Value::V0]);
        self.changes.windows(2).filter(|w| w[0].1 == zero && w[1].1 == one).map(|w| w[1].0).collect()
    }
}

/// The signals read from a VCD.
#[derive(Clone, Debug)]
pub struct Waves {
    /// Picoseconds per VCD time unit (from `$timescale`).
    pub ps_per_unit: f64,
    /// The last timestamp of the VCD, in its units: the end of the data.
    pub end: u64,
    /// In the order asked for.
    pub traces: Vec<Trace>,
}

impl Waves {
    /// Parses a VCD, keeping the signals `names` (dotted scope paths, e.g.
    /// `uut.fpu.ready_o`). A name not in the VCD is an error naming it, and
    /// so is a VCD without `$timescale`.
    pub fn read(r: impl Read, names: &[&str]) -> Result<Waves> {
        let reader = Reader::new(r)?;
        let (n, unit) = reader.header.timescale.ok_or_else(|| anyhow!("the VCD has no $timescale"))?;
        let ps_per_unit = n as f64 * 1e12 / unit.divisor() as f64;
        let (traces, end) = collect(reader, names)?;
        Ok(Waves { ps_per_unit, end, traces })
    }

    /// [`Waves::read`] of the file `path`.
    pub fn open(path: &Path, names: &[&str]) -> Result<Waves> {
        let file = std::fs::File::open(path).with_context(|| format!("cannot open VCD {}", path.display()))?;
        Waves::read(std::io::BufReader::new(file), names).with_context(|| format!("cannot read VCD {}", path.display()))
    }

    /// The end of the data in picoseconds.
    pub fn end_ps(&self) -> u64 {
        (self.end as f64 * self.ps_per_unit).round() as u64
    }

    /// Picoseconds as VCD time units.
    pub fn units(&self, ps: u64) -> u64 {
        (ps as f64 / self.ps_per_unit).round() as u64
    }

    /// VCD time units as nanoseconds.
    pub fn ns(&self, t: u64) -> f64 {
        t as f64 * self.ps_per_unit / 1000.0
    }
}

/// The changes of the signals `names` (dotted scope paths) in a VCD, in its
/// time units, with or without a `$timescale` (Yosys' `sim` writes none),
/// and its last timestamp.
pub fn traces(r: impl Read, names: &[&str]) -> Result<(Vec<Trace>, u64)> {
    collect(Reader::new(r)?, names)
}

fn collect<R: Read>(reader: Reader<R>, names: &[&str]) -> Result<(Vec<Trace>, u64)> {
    let mut by_code: HashMap<vcd::IdCode, Vec<usize>> = HashMap::new();
    let mut traces = vec![];
    for (i, name) in names.iter().enumerate() {
        let var = reader.var(name)?;
        by_code.entry(var.code).or_default().push(i);
        traces.push(Trace { name: name.to_string(), width: var.size, changes: vec![] });
    }
    let mut t = 0u64;
    let end = reader.for_each(|c| {
        let (code, v) = match c {
            Change::Time(ts) => {
                t = ts;
                return;
            }
            Change::Bits(c, b) => (c, Value::Bits(b.to_vec())),
            Change::Real(c, r) => (c, Value::Real(r)),
            Change::Text(c, s) => (c, Value::Text(s.to_string())),
        };
        for &i in by_code.get(&code).into_iter().flatten() {
            let tr = &mut traces[i];
            let v = match v.clone() {
                Value::Bits(b) => Value::Bits(extend(b, tr.width)),
                other => other,
            };
            tr.push(t, v);
        }
    })?;
    Ok((traces, end))
}

/// Left-extends a vector to `width` bits (with 0, or with `x`/`z` if that
/// is its leading bit), as the VCD format specifies.
pub fn extend(mut b: Vec<vcd::Value>, width: u32) -> Vec<vcd::Value> {
    let w = width as usize;
    if w > 1 && b.len() < w {
        let fill = match b.first() {
            Some(vcd::Value::X) => vcd::Value::X,
            Some(vcd::Value::Z) => vcd::Value::Z,
            _ => vcd::Value::V0,
        };
        b.splice(0..0, std::iter::repeat_n(fill, w - b.len()));
    }
    b
}

/// One item of a VCD's data, as [`Reader::for_each`] gives it.
#[derive(Clone, Copy, Debug)]
pub enum Change<'a> {
    /// A timestamp (VCD units): the changes after it happen then.
    Time(u64),
    /// New bits of a variable, most significant first, as written (a
    /// vector may be shorter than its width: see [`extend`]).
    Bits(vcd::IdCode, &'a [vcd::Value]),
    Real(vcd::IdCode, f64),
    Text(vcd::IdCode, &'a str),
}

/// A VCD's header, and its data to stream.
pub struct Reader<R: Read> {
    pub header: vcd::Header,
    parser: vcd::Parser<R>,
}

impl Reader<std::io::BufReader<std::fs::File>> {
    /// The VCD file `path` (read through a 1 MiB buffer: a netlist's VCD
    /// has tens of MB).
    pub fn open(path: &Path) -> Result<Self> {
        let f = std::fs::File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
        Reader::new(std::io::BufReader::with_capacity(1 << 20, f)).with_context(|| format!("cannot read {}", path.display()))
    }
}

impl<R: Read> Reader<R> {
    /// Parses the header of the VCD `r`.
    pub fn new(r: R) -> Result<Self> {
        let mut parser = vcd::Parser::new(r);
        let header = parser.parse_header().context("bad VCD header")?;
        Ok(Reader { header, parser })
    }

    /// The variable at dotted path `name` (see the module's doc); an error
    /// naming it and the top scopes if there is none.
    pub fn var(&self, name: &str) -> Result<&vcd::Var> {
        find_var(&self.header.items, name)
            .ok_or_else(|| anyhow!("signal `{name}` is not in the VCD (top scopes: {})", top_scopes(&self.header)))
    }

    /// Every variable with the path of its scopes, in header order.
    pub fn vars(&self) -> Vec<(Vec<&str>, &vcd::Var)> {
        fn walk<'h>(items: &'h [vcd::ScopeItem], scope: &mut Vec<&'h str>, out: &mut Vec<(Vec<&'h str>, &'h vcd::Var)>) {
            for it in items {
                match it {
                    vcd::ScopeItem::Scope(s) => {
                        scope.push(&s.identifier);
                        walk(&s.children, scope, out);
                        scope.pop();
                    }
                    vcd::ScopeItem::Var(v) => out.push((scope.clone(), v)),
                }
            }
        }
        let mut out = vec![];
        walk(&self.header.items, &mut vec![], &mut out);
        out
    }

    /// Every scope at dotted path `path` (Icarus writes a scope once per
    /// `$dumpvars` that reaches it: the same path can be there several times).
    pub fn scopes(&self, path: &str) -> Vec<&vcd::Scope> {
        let mut out = vec![];
        find_scopes(&self.header.items, path, &mut out);
        out
    }

    /// Streams the data to `f`, in file order; returns the last timestamp.
    /// Time going back is an error.
    pub fn for_each(self, mut f: impl FnMut(Change<'_>)) -> Result<u64> {
        let mut t = 0u64;
        for cmd in self.parser {
            match cmd.context("bad VCD data")? {
                vcd::Command::Timestamp(ts) => {
                    if ts < t {
                        bail!("VCD time goes back from {t} to {ts}");
                    }
                    t = ts;
                    f(Change::Time(ts));
                }
                vcd::Command::ChangeScalar(c, v) => f(Change::Bits(c, std::slice::from_ref(&v))),
                vcd::Command::ChangeVector(c, v) => f(Change::Bits(c, &v)),
                vcd::Command::ChangeReal(c, r) => f(Change::Real(c, r)),
                vcd::Command::ChangeString(c, s) => f(Change::Text(c, &s)),
                _ => {}
            }
        }
        Ok(t)
    }
}

/// The remainder of `name` after the scope `s` and a dot.
fn below<'n>(s: &vcd::Scope, name: &'n str) -> Option<&'n str> {
    name.strip_prefix(s.identifier.as_str())?.strip_prefix('.')
}

fn find_var<'h>(items: &'h [vcd::ScopeItem], name: &str) -> Option<&'h vcd::Var> {
    items.iter().find_map(|it| match it {
        vcd::ScopeItem::Var(v) if v.reference == name => Some(v),
        vcd::ScopeItem::Scope(s) => below(s, name).and_then(|rest| find_var(&s.children, rest)),
        _ => None,
    })
}

fn find_scopes<'h>(items: &'h [vcd::ScopeItem], path: &str, out: &mut Vec<&'h vcd::Scope>) {
    for it in items {
        if let vcd::ScopeItem::Scope(s) = it {
            if s.identifier == path {
                out.push(s);
            } else if let Some(rest) = below(s, path) {
                find_scopes(&s.children, rest, out);
            }
        }
    }
}

fn top_scopes(header: &vcd::Header) -> String {
    let names: Vec<&str> = header
        .items
        .iter()
        .filter_map(|it| match it {
            vcd::ScopeItem::Scope(s) => Some(s.identifier.as_str()),
            _ => None,
        })
        .collect();
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hex_of_unknown_nibbles() {
        use vcd::Value::*;
        assert_eq!(hex(&extend(vec![X], 8)), "xx");
        assert_eq!(hex(&extend(vec![V1, X, V0, V1, Z, Z, Z, Z], 8)), "Xz");
        assert_eq!(hex(&extend(vec![V1, V0, V1], 7)), "05");
        assert_eq!(hex(&[V1, V1, V1, V1, V1, V1, V1]), "7f");
    }

    /// As Yosys' `sim` writes a trace: dotted names under one top scope, 1-bit
    /// values as vectors; and a scope written twice (two `$dumpvars`).
    const YOSYS_LIKE: &str = "$version Yosys $end\n\
        $scope module top $end\n\
        $var wire 1 ! dut.clk $end\n\
        $var wire 1 \" dut.done_o $end\n\
        $upscope $end\n\
        $scope module tb $end\n$var wire 1 # a $end\n$upscope $end\n\
        $scope module tb $end\n$var wire 1 $ b $end\n$upscope $end\n\
        $enddefinitions $end\n\
        #0\nb0 !\nb0 \"\n#5\nb1 !\nb1 \"\n#10\nb0 !\n#15\nb1 !\n#20\nb0 !\nb0 \"\n#25\nb1 !\n";

    #[test]
    fn dotted_names_repeated_scopes_and_edges() {
        assert!(Waves::read(YOSYS_LIKE.as_bytes(), &["tb.b"]).unwrap_err().to_string().contains("$timescale"));
        let (tr, end) = traces(YOSYS_LIKE.as_bytes(), &["top.dut.clk", "top.dut.done_o", "tb.b"]).unwrap();
        assert_eq!(end, 25);
        let (clk, done) = (&tr[0], &tr[1]);
        assert_eq!(clk.rising_edges(), vec![5, 15, 25]);
        let at: Vec<String> = clk.rising_edges().iter().map(|&t| done.at(t).unwrap().label()).collect();
        assert_eq!(at, ["1", "1", "0"]);
        let r = Reader::new(YOSYS_LIKE.as_bytes()).unwrap();
        assert_eq!(r.scopes("tb").len(), 2);
        let vars: Vec<String> = r.vars().iter().map(|(s, v)| format!("{}.{}", s.join("."), v.reference)).collect();
        assert_eq!(vars, ["top.dut.clk", "top.dut.done_o", "tb.a", "tb.b"]);
        assert!(r.var("top.dut.nope").unwrap_err().to_string().contains("`top.dut.nope`"));
        let mut times = vec![];
        let end = r.for_each(|c| if let Change::Time(t) = c { times.push(t) }).unwrap();
        assert_eq!((times.len(), end), (6, 25));
    }
}
