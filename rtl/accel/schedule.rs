//! Static list scheduling of the program (`program.rs`) onto the shared FPU,
//! register allocation, and the microcode that the sequencer runs.
//! (One file above 600 lines on purpose: the placer, the register
//! allocator and the exit steps are one algorithm sharing its tables; its
//! tests check them together.)
//!
//! Runs when the hardware is elaborated, not in hardware. The result is a
//! table of *steps*, one per clock cycle of the `Run` phase: which FPU
//! operation to start (and from which operands), which FPU result to write
//! into which register, which compare result to test, and where the unit
//! may exit. Because every step is fixed, the latency of each exit of the
//! algorithm is a constant (`Schedule::exit_step`).
//!
//! Rules the scheduler obeys (those of `rtl/fpu/fpu.rs`, with the latencies
//! and division interval of the configuration's FPU, `raytri_spec::config`):
//! - at most one FPU start per step; an operation started at step `c` has its
//!   result on `result_o` at step `c + L` (L from `FpuConfig::latency`);
//! - no two results due in the same step; a div ≥ `div_interval()` steps
//!   after another (there is only one here);
//! - no start at all in the `busy(op)` steps after an operation (the
//!   iterative product and the blocking divider hold their operands in the
//!   FPU's S1 registers; 0 for every other);
//! - an operand is read from the register file from the step after its
//!   result was due, or taken straight off `result_o` (forwarding, if the
//!   configuration has it) in the step it is due;
//! - an exit waits until every operation started by then is due before the
//!   next transaction can start ([`next_start`]: 17 steps later, or 2 with
//!   the overlapped load).
//!
//! `Scheduling::Sequential` (the thesis' schedule) places the operations
//! one at a time in program order instead ([`sequential_issue`]); the rest
//! below is the list schedule.
//!
//! Operations are placed one at a time, each at its earliest legal step, in
//! priority order: operations feeding an earlier exit first (so each early exit is
//! as short as it can be), then the longest path (in cycles) to the end of
//! the program, then program order. The `a` → `1/a` chain is the critical
//! one; the rest fills the FPU's pipeline while the division runs.
use super::program::{Check, Constant, FpuOp, Program, Src};
use raytri_spec::Exit;
use raytri_spec::config::{Config, Scheduling};
use std::collections::BTreeMap;

/// Registers in the register file; the 15 input words occupy 0‥14 at start.
pub const NUM_REGS: usize = 32;

/// An FPU operand as the sequencer selects it.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Operand {
    Reg(u8),
    Const(Constant),
    /// The FPU's `result_o` in this very step.
    Forward,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Issue {
    pub op: FpuOp,
    pub a: Operand,
    pub abs_a: bool,
    pub b: Operand,
    /// Program operation number (for listings).
    pub id: usize,
}

/// One step (clock cycle) of the `Run` phase.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Step {
    pub issue: Option<Issue>,
    /// Write `result_o` into this register.
    pub write: Option<u8>,
    /// Test `result_o` (a compare result) and record a miss for its exit.
    pub check: Option<Check>,
    /// Exit here with a miss if any exit group up to this one has recorded one.
    pub exit: Option<Exit>,
    /// The last step: no miss recorded means a hit; `t` is read from `t_reg`.
    pub last: bool,
}

#[derive(Clone, Debug)]
pub struct Schedule {
    pub steps: Vec<Step>,
    /// Step at which each exit is decided (`Hit` and `T` share the last step).
    pub exit_step: BTreeMap<Exit, u32>,
    /// Register holding `t` at the last step.
    pub t_reg: u8,
    /// Issue step of every program operation.
    pub issue_step: Vec<u32>,
    /// Registers used in all (inputs included).
    pub regs_used: usize,
    pub names: Vec<String>,
}

fn op_index(s: Src) -> Option<usize> {
    match s {
        Src::Op(n) => Some(n),
        _ => None,
    }
}

/// Schedules `prog` for configuration `cfg`: its FPU's latencies and
/// division interval, its forwarding (the `result_o` → operand bypass) and
/// its scheduling ([`Scheduling::List`]: [`list_issue`];
/// [`Scheduling::Sequential`]: [`sequential_issue`]).
pub fn schedule(prog: &Program, cfg: &Config) -> Schedule {
    let n = prog.ops.len();
    let lat: Vec<u32> = prog.ops.iter().map(|o| o.op.latency(&cfg.fpu)).collect();
    let hop = if cfg.forwarding { 0 } else { 1 };
    let issue = match cfg.scheduling {
        Scheduling::List => list_issue(prog, &lat, cfg),
        Scheduling::Sequential => sequential_issue(&lat, hop),
    };
    // Rule (3) of the FPU: the list schedule places by it; the sequential
    // one keeps it since each operation waits for the previous result, due
    // after the busy steps (`latency(op) > busy(op)`).
    for (i, o) in prog.ops.iter().enumerate() {
        let busy = cfg.fpu.busy(o.op as u8);
        if let Some(j) = (0..n).find(|&j| issue[j] > issue[i] && issue[j] <= issue[i] + busy) {
            panic!("configuration `{}`: {} starts in the busy steps of {}", cfg.name, prog.ops[j].name, o.name);
        }
    }
    let due: Vec<u32> = (0..n).map(|i| issue[i] + lat[i]).collect();

    let e = exit_steps(prog, &issue, &lat, next_start(cfg));
    let mut exit_step: BTreeMap<Exit, u32> = BTreeMap::new();
    for (k, g) in Exit::MISSES.into_iter().enumerate() {
        exit_step.insert(g, e[k]);
    }
    exit_step.insert(Exit::Hit, e[3]);
    let last = e[3];

    let t_op = prog.t;
    let (reg_of, regs_used) = allocate(prog, &issue, &due, last);

    let operand = |s: Src, at: u32, abs: bool| -> (Operand, bool) {
        let o = match s {
            Src::Input(k) => Operand::Reg(k),
            Src::Const(c) => Operand::Const(c),
            Src::Op(p) if due[p] == at => Operand::Forward,
            Src::Op(p) => Operand::Reg(reg_of[p].expect("value kept in a register")),
        };
        (o, abs)
    };
    let mut steps = vec![Step::default(); last as usize + 1];
    for i in 0..n {
        let o = &prog.ops[i];
        let (a, abs_a) = operand(o.a, issue[i], o.abs_a);
        let (b, _) = operand(o.b, issue[i], false);
        let s = &mut steps[issue[i] as usize];
        assert!(s.issue.is_none());
        s.issue = Some(Issue { op: o.op, a, abs_a, b, id: i });
        let d = &mut steps[due[i] as usize];
        if let Some(r) = reg_of[i] {
            assert!(d.write.is_none());
            d.write = Some(r);
        }
        if let Some(c) = o.check {
            assert!(d.check.is_none());
            d.check = Some(c);
        }
    }
    for (&g, &s) in &exit_step {
        if g == Exit::Hit {
            continue;
        }
        let st = &mut steps[s as usize];
        // Several exits decided in one step: the latest group decides (its
        // mask covers every earlier group).
        if st.exit.map_or(true, |e| e < g) {
            st.exit = Some(g);
        }
    }
    steps[last as usize].last = true;
    Schedule {
        steps,
        exit_step,
        t_reg: reg_of[t_op].unwrap(),
        issue_step: issue,
        regs_used,
        names: prog.ops.iter().map(|o| o.name.clone()).collect(),
    }
}

/// Register allocation of the schedule `issue` (results due at `due`, the
/// hit decided at step `last`): each value kept in a register from the end
/// of its due step to its last read (the register file is read in the
/// issue step; a value only forwarded needs none; `t` is read at `last`),
/// the 15 inputs in registers 0‥14 until their last reads. A register is
/// free for a value due at step d (written at the end of d) if its previous
/// value was last read at ≤ d; values take the lowest free register in the
/// order they are due, which for such intervals uses the fewest registers.
/// Returns each operation's register and the registers used (inputs
/// included).
fn allocate(prog: &Program, issue: &[u32], due: &[u32], last: u32) -> (Vec<Option<u8>>, usize) {
    let n = prog.ops.len();
    let mut last_read: Vec<Option<u32>> = vec![None; n];
    let mut input_last_read = [0u32; 15];
    for i in 0..n {
        let o = &prog.ops[i];
        for s in [o.a, o.b] {
            match s {
                Src::Op(p) if issue[i] > due[p] => {
                    last_read[p] = Some(last_read[p].map_or(issue[i], |x: u32| x.max(issue[i])));
                }
                Src::Input(k) => {
                    input_last_read[k as usize] = input_last_read[k as usize].max(issue[i]);
                }
                _ => {}
            }
        }
    }
    last_read[prog.t] = Some(last);

    let mut free_at = [0u32; NUM_REGS];
    for (k, &r) in input_last_read.iter().enumerate() {
        free_at[k] = r;
    }
    let mut reg_of: Vec<Option<u8>> = vec![None; n];
    let mut order: Vec<usize> = (0..n).filter(|&i| last_read[i].is_some()).collect();
    order.sort_by_key(|&i| due[i]);
    let mut regs_used = 15;
    for i in order {
        let r = (0..NUM_REGS)
            .filter(|&r| r >= 15 || free_at[r] <= due[i])
            .find(|&r| free_at[r] <= due[i] && (r < regs_used || r == regs_used))
            .expect("out of registers");
        regs_used = regs_used.max(r + 1);
        reg_of[i] = Some(r as u8);
        free_at[r] = last_read[i].unwrap();
    }
    (reg_of, regs_used)
}

/// The list schedule of `prog` on configuration `cfg`: the issue step of
/// every operation (latencies `lat`; results through the register file
/// one step later without forwarding; divisions `div_interval` apart; no
/// start in the `busy(op)` steps after an operation; the next transaction's step
/// 0 [`next_start`] steps after an exit).
///
/// Operations are placed one at a time, each at its earliest legal step, in
/// priority order (see the module's header), over a deterministic search
/// of priority orders. With `Config::fewest_registers` the search prefers
/// the schedule needing the fewest registers ([`allocate`]), then the
/// shortest.
pub fn list_issue(prog: &Program, lat: &[u32], cfg: &Config) -> Vec<u32> {
    let hop = if cfg.forwarding { 0 } else { 1 };
    let (div_interval, next) = (cfg.fpu.div_interval(), next_start(cfg));
    let busy: Vec<u32> = prog.ops.iter().map(|o| cfg.fpu.busy(o.op as u8)).collect();
    let n = prog.ops.len();
    let mut consumers: Vec<Vec<usize>> = vec![vec![]; n];
    for (i, o) in prog.ops.iter().enumerate() {
        for s in [o.a, o.b] {
            if let Some(p) = op_index(s) {
                assert!(p < i, "program must be in dependency order");
                consumers[p].push(i);
            }
        }
    }
    // Longest path to the end of the program, in cycles.
    let mut height = vec![0u32; n];
    for i in (0..n).rev() {
        let tail = consumers[i].iter().map(|&c| height[c] + hop).max().unwrap_or(0);
        height[i] = lat[i] + tail;
    }

    // Exit class: the earliest exit an operation feeds.
    let mut class = vec![Exit::Hit; n];
    for i in (0..n).rev() {
        let own = prog.ops[i].check.map(|c| c.exit).unwrap_or(Exit::Hit);
        class[i] = consumers[i].iter().map(|&c| class[c]).fold(own, |a, b| a.min(b));
    }

    // Search over priority orders: start from three heuristic orders (exit
    // class first; height first; the first exit's class first, then
    // height), then deterministic random perturbations of them. Each order
    // is placed greedily; the best by (sum of the four exit steps, hit step,
    // first exit, U exit) wins — misses at U and V are the common case when
    // rendering, so their latency counts as much as the worst case's. With
    // `fewest_registers`, the registers the schedule needs come first.
    let placer = Placer { prog, lat, hop, div_interval, busy: &busy };
    let mut best: Option<(Vec<u32>, [u32; 5])> = None;
    let mut consider = |keys: &[i64]| {
        let issue = placer.place(&topological(keys, prog));
        let e = exit_steps(prog, &issue, lat, next);
        let regs = if cfg.fewest_registers {
            let due: Vec<u32> = (0..n).map(|i| issue[i] + lat[i]).collect();
            allocate(prog, &issue, &due, e[3]).1 as u32
        } else {
            0
        };
        let score = [regs, e.iter().sum(), e[3], e[0], e[1]];
        if best.as_ref().map_or(true, |(_, b)| score < *b) {
            best = Some((issue, score));
        }
    };
    let rank = |key: &dyn Fn(usize) -> (Exit, i64)| -> Vec<i64> {
        let mut idx: Vec<usize> = (0..n).collect();
        idx.sort_by_key(|&i| (key(i), i));
        let mut r = vec![0i64; n];
        for (k, &i) in idx.iter().enumerate() {
            r[i] = k as i64 * 16;
        }
        r
    };
    let bases = [
        rank(&|i| (class[i], -(height[i] as i64))),
        rank(&|i| (Exit::Parallel, -(height[i] as i64))),
        rank(&|i| (class[i].min(Exit::U), -(height[i] as i64))),
    ];
    let mut rng = 0x9E37_79B9_7F4A_7C15u64;
    for base in &bases {
        consider(base);
        for _ in 0..SEARCH_ROUNDS {
            let keys: Vec<i64> = base
                .iter()
                .map(|&k| {
                    rng ^= rng << 13;
                    rng ^= rng >> 7;
                    rng ^= rng << 17;
                    k + (rng % (16 * SEARCH_SPREAD)) as i64
                })
                .collect();
            consider(&keys);
        }
    }
    best.unwrap().0
}

/// The thesis' schedule: one FPU operation in flight at a time, every
/// operation in program order (each vector unit's, and the units in the
/// order of SPEC §2), as the thesis' FSMs ran them. Operation 0 starts at
/// step 0; each next one starts when the previous result is due (with
/// forwarding, taking it off `result_o`) or, without forwarding, one step
/// later (from the register file): `issue[i+1] = issue[i] + lat[i] + hop`.
/// Only one division is in flight at a time by construction.
pub fn sequential_issue(lat: &[u32], hop: u32) -> Vec<u32> {
    let mut issue = Vec::with_capacity(lat.len());
    let mut t = 0;
    for &l in lat {
        issue.push(t);
        t += l + hop;
    }
    issue
}

/// Random perturbation rounds per heuristic order, and how many places an
/// operation may move (in units of the base order).
const SEARCH_ROUNDS: usize = 3000;
const SEARCH_SPREAD: u64 = 12;

/// The order in which `keys` (lower first) place the operations, with every
/// operation after its producers: of the operations whose producers are all
/// placed, the one of lowest (key, index) goes next (Kahn's algorithm with a
/// priority queue).
fn topological(keys: &[i64], prog: &Program) -> Vec<usize> {
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;
    let n = keys.len();
    let mut waiting = vec![0u32; n];
    let mut consumers: Vec<Vec<usize>> = vec![vec![]; n];
    for (i, o) in prog.ops.iter().enumerate() {
        for p in [o.a, o.b].into_iter().filter_map(op_index) {
            waiting[i] += 1;
            consumers[p].push(i);
        }
    }
    let mut ready: BinaryHeap<Reverse<(i64, usize)>> =
        (0..n).filter(|&i| waiting[i] == 0).map(|i| Reverse((keys[i], i))).collect();
    let mut order = Vec::with_capacity(n);
    while let Some(Reverse((_, i))) = ready.pop() {
        order.push(i);
        for &c in &consumers[i] {
            waiting[c] -= 1;
            if waiting[c] == 0 {
                ready.push(Reverse((keys[c], c)));
            }
        }
    }
    assert_eq!(order.len(), n, "program must be in dependency order");
    order
}

struct Placer<'a> {
    prog: &'a Program,
    lat: &'a [u32],
    hop: u32,
    div_interval: u32,
    /// Steps after each operation's start with no start (`FpuConfig::busy`).
    busy: &'a [u32],
}

impl Placer<'_> {
    /// Places the operations in `order`, each at the first step where its
    /// operands are ready, the issue slot is free, its result slot is free,
    /// (for a div) the divider is free, and no operation's busy steps cover
    /// it (and none of its own busy steps has a start). Returns the issue
    /// steps.
    fn place(&self, order: &[usize]) -> Vec<u32> {
        let n = order.len();
        let mut issue: Vec<Option<u32>> = vec![None; n];
        // Steps whose issue slot / result slot is taken.
        let mut issue_taken: Vec<bool> = vec![];
        let mut due_taken: Vec<bool> = vec![];
        let taken = |v: &Vec<bool>, t: u32| v.get(t as usize).copied().unwrap_or(false);
        let take = |v: &mut Vec<bool>, t: u32| {
            if v.len() <= t as usize {
                v.resize(t as usize + 1, false);
            }
            v[t as usize] = true;
        };
        let mut divs: Vec<u32> = vec![];
        for &i in order {
            let o = &self.prog.ops[i];
            let ready = [o.a, o.b]
                .iter()
                .filter_map(|&s| op_index(s))
                .map(|p| issue[p].expect("topological order") + self.lat[p] + self.hop)
                .max()
                .unwrap_or(0);
            let mut t = ready;
            loop {
                let div_ok = o.op != FpuOp::Div
                    || divs.iter().all(|&d| t.abs_diff(d) >= self.div_interval);
                // Busy steps are taken issue slots (below), so an operation
                // needs its own busy steps free of starts.
                let busy_ok = (1..=self.busy[i]).all(|k| !taken(&issue_taken, t + k));
                if !taken(&issue_taken, t) && !taken(&due_taken, t + self.lat[i]) && div_ok && busy_ok {
                    break;
                }
                t += 1;
            }
            issue[i] = Some(t);
            take(&mut issue_taken, t);
            for k in 1..=self.busy[i] {
                take(&mut issue_taken, t + k);
            }
            take(&mut due_taken, t + self.lat[i]);
            if o.op == FpuOp::Div {
                divs.push(t);
            }
        }
        issue.into_iter().map(Option::unwrap).collect()
    }
}

/// Steps from an exit's step to the next transaction's step 0, at the
/// earliest: `done_o` in the next cycle, the next request's 15 words in the
/// 15 after it (SPEC §3), its start strobe (step 0) in the one after those.
pub const NEXT_START: u32 = 17;

/// [`NEXT_START`] of configuration `cfg`: with the overlapped load the next
/// transaction's words and strobe may all be in by `done_o`, and its step 0
/// comes in the cycle after it, 2 steps after the exit.
pub fn next_start(cfg: &Config) -> u32 {
    if cfg.overlap_load {
        2
    } else {
        NEXT_START
    }
}

/// Decision step of the exits Parallel, U, V, T: a group is decided when all
/// its checks are in and every earlier group has been decided, and not
/// before every operation started so far is due within `next` steps of it
/// ([`next_start`]): an operation still in flight when the unit exits (in
/// practice the division, when the divider is slow) must have put its
/// result out before the next transaction's step 0, where it would land on
/// `result_o` in a step that expects another result.
fn exit_steps(prog: &Program, issue: &[u32], lat: &[u32], next: u32) -> [u32; 4] {
    let mut out = [0u32; 4];
    let mut prev = 0;
    for (k, g) in Exit::MISSES.into_iter().enumerate() {
        let s = (0..prog.ops.len())
            .filter(|&i| prog.ops[i].check.map(|c| c.exit) == Some(g))
            .map(|i| issue[i] + lat[i])
            .max()
            .expect("every exit has a check");
        prev = prev.max(s);
        loop {
            let drain = (0..prog.ops.len())
                .filter(|&i| issue[i] <= prev)
                .map(|i| (issue[i] + lat[i]).saturating_sub(next))
                .max()
                .unwrap_or(0);
            if drain <= prev {
                break;
            }
            prev = drain;
        }
        out[k] = prev;
    }
    out
}

impl Schedule {
    /// A human-readable listing, one line per step.
    pub fn listing(&self) -> String {
        let mut s = String::new();
        for (k, st) in self.steps.iter().enumerate() {
            let mut parts = vec![];
            if let Some(i) = &st.issue {
                parts.push(format!(
                    "start {:?} {}{:?}, {:?}  ({})",
                    i.op,
                    if i.abs_a { "|.|" } else { "" },
                    i.a,
                    i.b,
                    self.names[i.id]
                ));
            }
            if let Some(r) = st.write {
                parts.push(format!("write r{r}"));
            }
            if let Some(c) = st.check {
                parts.push(format!("check mask {:04b} → {:?}", c.mask, c.exit));
            }
            if let Some(e) = st.exit {
                parts.push(format!("exit ≤{e:?}"));
            }
            if st.last {
                parts.push(format!("last: hit, t = r{}", self.t_reg));
            }
            s.push_str(&format!("{k:3}: {}\n", parts.join("; ")));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use raytri_spec::config::{DEFAULT, PRESETS};
    use crate::accel::program::moller_trumbore;

    /// Every preset, and each with forwarding flipped, in both schedulings.
    fn configs() -> Vec<Config> {
        let mut v = vec![];
        for c in PRESETS {
            for forwarding in [c.forwarding, !c.forwarding] {
                for scheduling in [Scheduling::List, Scheduling::Sequential] {
                    v.push(Config { forwarding, scheduling, ..c.clone() });
                }
            }
        }
        v
    }

    #[test]
    fn fewest_registers_searches_for_registers_first() {
        // `small` takes the schedule needing the fewest registers; the
        // latency-first search on the same configuration needs more.
        let p = moller_trumbore();
        let c = raytri_spec::config::SMALL;
        assert!(c.fewest_registers);
        let few = schedule(&p, &c);
        let plain = schedule(&p, &Config { fewest_registers: false, ..c.clone() });
        println!("small: {} registers, hit {}; latency first: {} registers, hit {}",
            few.regs_used, few.exit_step[&Exit::Hit], plain.regs_used, plain.exit_step[&Exit::Hit]);
        assert!(few.regs_used < plain.regs_used);
        assert_eq!(allocate(&p, &few.issue_step, &due_of(&p, &few, &c), few.exit_step[&Exit::Hit]).1, few.regs_used);
    }

    fn due_of(p: &Program, s: &Schedule, c: &Config) -> Vec<u32> {
        s.issue_step.iter().enumerate().map(|(i, &t)| t + p.ops[i].op.latency(&c.fpu)).collect()
    }

    #[test]
    fn schedule_obeys_the_fpu_rules() {
        let p = moller_trumbore();
        for cfg in configs() {
            let f = &cfg.fpu;
            let fwd = cfg.forwarding;
            let s = schedule(&p, &cfg);
            let mut due = BTreeMap::new();
            let mut divs = vec![];
            for (i, &c) in s.issue_step.iter().enumerate() {
                let d = c + p.ops[i].op.latency(f);
                assert!(due.insert(d, i).is_none(), "{cfg:?}: two results due at step {d}");
                if p.ops[i].op == FpuOp::Div {
                    divs.push(c);
                }
                for src in [p.ops[i].a, p.ops[i].b] {
                    if let Src::Op(q) = src {
                        let ready = s.issue_step[q] + p.ops[q].op.latency(f);
                        assert!(c > ready || (fwd && c == ready), "{cfg:?}: {} too early", p.ops[i].name);
                    }
                }
            }
            for w in divs.windows(2) {
                assert!(w[1] - w[0] >= f.div_interval(), "{cfg:?}: divisions too close");
            }
            // No start in an operation's busy steps (the iterative product,
            // the blocking divider).
            for (i, &c) in s.issue_step.iter().enumerate() {
                let busy = f.busy(p.ops[i].op as u8);
                for (j, &d) in s.issue_step.iter().enumerate() {
                    assert!(d <= c || d > c + busy, "{cfg:?}: {} in the busy steps of {}", p.ops[j].name, p.ops[i].name);
                }
            }
            // Nothing started by an exit's step is due after the next
            // transaction's step 0.
            for (&g, &e) in &s.exit_step {
                for (i, &c) in s.issue_step.iter().enumerate() {
                    let d = c + p.ops[i].op.latency(f);
                    assert!(c > e || d <= e + next_start(&cfg), "{cfg:?}: {} in flight past exit {g:?}", p.ops[i].name);
                }
            }
            if cfg.scheduling == Scheduling::Sequential {
                // One operation in flight at a time, in program order.
                for i in 1..p.ops.len() {
                    let prev_due = s.issue_step[i - 1] + p.ops[i - 1].op.latency(f);
                    assert!(s.issue_step[i] >= prev_due, "{cfg:?}: {} overlaps", p.ops[i].name);
                }
            }
            assert!(s.regs_used <= NUM_REGS);
            println!("{} forwarding {fwd} {:?}: {:?}", cfg.name, cfg.scheduling, s.exit_step);
        }
        println!("{}", schedule(&p, &DEFAULT).listing());
    }
}
