//! Modulo scheduling of the program (`program.rs`) onto function units of
//! their own kind: the scheduler for the datapaths beyond the one shared
//! FPU (issue 20), from a few units taking turns to one unit per operation.
//!
//! Runs when the hardware is elaborated, not in hardware. A new transaction
//! starts every `ii` cycles (the initiation interval); the operations of
//! one transaction are placed at fixed offsets from its start, so the
//! schedule of every transaction is the same, and the resources are
//! claimed in a *modulo reservation table*: a unit kept busy from offset t
//! for `interval` cycles holds the slots t, t + 1, … t + interval − 1
//! (mod `ii`) of its instance, and no two operations (of any transactions)
//! may hold one slot of one instance. With `ii` = 1 and a unit per
//! operation the schedule is a spatial pipeline: each operation its own
//! unit, its offset the stage its operands reach it.
//!
//! Rules the scheduler obeys:
//! - an operation starts at or after the offset its operands are due
//!   (`start + latency` of the operation making them; the 15 input words
//!   are there at offset 0, constants always);
//! - each [`UnitKind`]'s instances, [`Unit::count`] of them, each take a new
//!   operation every [`Unit::interval`] cycles (1: pipelined);
//! - optionally ([`Units::ports`]) at most `reads` operand reads and
//!   `writes` result writes of a register file in one slot (mod `ii`), for
//!   a datapath whose units meet at a register file; a spatial pipeline has
//!   no such ports (`None`).
//!
//! Operations are placed one at a time, in priority order (the longest path
//! in cycles to the end of the program first, then program order), each at
//! the first offset from its earliest one where a unit instance and the
//! ports are free. An operation that finds no free slot in `ii` successive
//! offsets cannot be placed at this `ii` (the table repeats): the scheduler
//! tries the next `ii`, from the lower bound [`Units::res_mii`] up (there is
//! no recurrence between transactions, so no other bound). With pipelined
//! units and no ports it reaches that bound (an operation tries every slot);
//! with register-file ports a read slot and a write slot `latency` apart
//! must both be free, and the placement (which never moves an operation
//! once placed) may need a larger `ii`.
use super::program::{FpuOp, Program, Src};
use raytri_spec::Exit;
use std::collections::BTreeMap;

/// The kinds of function unit: each of SPEC §2's operations runs on one.
#[derive(Copy, Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum UnitKind {
    /// Add and subtract.
    AddSub,
    Mul,
    /// Division (SPEC §2 divides only `1.0 / a`: a reciprocal will do).
    Div,
    Compare,
}

impl UnitKind {
    pub const ALL: [UnitKind; 4] = [UnitKind::AddSub, UnitKind::Mul, UnitKind::Div, UnitKind::Compare];

    /// The unit an FPU operation runs on.
    pub fn of(op: FpuOp) -> UnitKind {
        match op {
            FpuOp::Add | FpuOp::Sub => UnitKind::AddSub,
            FpuOp::Mul => UnitKind::Mul,
            FpuOp::Div => UnitKind::Div,
            FpuOp::Cmp => UnitKind::Compare,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            UnitKind::AddSub => "add/sub",
            UnitKind::Mul => "mul",
            UnitKind::Div => "div",
            UnitKind::Compare => "compare",
        }
    }
}

/// The instances of one kind of unit.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Unit {
    /// Instances (≥ 1).
    pub count: u32,
    /// Cycles from an operation's start to its result (≥ 1).
    pub latency: u32,
    /// Cycles between two starts on one instance (≥ 1; 1: pipelined).
    pub interval: u32,
}

/// The function units of a datapath, and its register file's ports.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Units {
    pub units: BTreeMap<UnitKind, Unit>,
    /// (reads, writes) of a register file per cycle; `None`: operands are
    /// carried from unit to unit (a pipeline), no port is a resource.
    pub ports: Option<(u32, u32)>,
}

/// Operations of `prog` that run on each kind of unit.
pub fn op_counts(prog: &Program) -> BTreeMap<UnitKind, u32> {
    let mut n = BTreeMap::new();
    for o in &prog.ops {
        *n.entry(UnitKind::of(o.op)).or_insert(0) += 1;
    }
    n
}

impl Units {
    /// One instance per operation of `prog`, every unit pipelined, no
    /// register file: the spatial pipeline (II = 1).
    pub fn one_per_operation(prog: &Program, latency: impl Fn(UnitKind) -> u32) -> Units {
        let units = op_counts(prog).into_iter().map(|(k, n)| (k, Unit { count: n, latency: latency(k), interval: 1 })).collect();
        Units { units, ports: None }
    }

    /// The resource bound on the initiation interval: for every kind, its
    /// operations' busy cycles over its instances (and the ports' reads and
    /// writes over theirs), rounded up; at least 1.
    pub fn res_mii(&self, prog: &Program) -> u32 {
        let mut mii = 1;
        for (k, n) in op_counts(prog) {
            let u = self.units[&k];
            mii = mii.max((n * u.interval).div_ceil(u.count));
        }
        if let Some((r, w)) = self.ports {
            let (reads, writes) = port_uses(prog);
            mii = mii.max(reads.div_ceil(r)).max(writes.div_ceil(w));
        }
        mii
    }

    /// Why these units cannot run `prog`, if they cannot.
    pub fn problems(&self, prog: &Program) -> Vec<String> {
        let mut p = vec![];
        for k in op_counts(prog).keys() {
            match self.units.get(k) {
                None => p.push(format!("no {} unit, and the program has {} operations", k.name(), k.name())),
                Some(u) if u.count == 0 || u.latency == 0 || u.interval == 0 => {
                    p.push(format!("the {} unit needs a count, latency and interval ≥ 1 (has {u:?})", k.name()))
                }
                Some(_) => {}
            }
        }
        if let Some((r, w)) = self.ports {
            if r < 2 || w == 0 {
                p.push(format!("a register file needs ≥ 2 read ports (an operation's two operands) and ≥ 1 write port (has {r}, {w})"));
            }
        }
        p
    }
}

/// Register-file reads (operands that are not constants) and writes (every
/// result) of one transaction of `prog`.
fn port_uses(prog: &Program) -> (u32, u32) {
    let reads = prog.ops.iter().map(|o| [o.a, o.b].iter().filter(|s| !matches!(s, Src::Const(_))).count() as u32).sum();
    (reads, prog.ops.len() as u32)
}

/// A modulo schedule of the program.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModuloSchedule {
    /// Cycles between the starts of two transactions.
    pub ii: u32,
    /// Start offset of every operation (program order).
    pub start: Vec<u32>,
    /// The unit instance of every operation: its kind and index.
    pub unit: Vec<(UnitKind, u32)>,
    /// Offset at which each exit is decided: the last result its checks
    /// (and every earlier exit's) need is due. `Hit` is the end: `t` and
    /// every check due.
    pub decided: BTreeMap<Exit, u32>,
    /// Cycles from a transaction's start to its last result (`decided[Hit]`).
    pub length: u32,
}

fn latency_of(units: &Units, op: FpuOp) -> u32 {
    units.units[&UnitKind::of(op)].latency
}

/// For every operation, the longest path in cycles from its start to the
/// end of the program (its latency and those of the operations it feeds).
fn path_to_end(prog: &Program, units: &Units) -> Vec<u32> {
    let n = prog.ops.len();
    let mut tail = vec![0u32; n];
    for i in (0..n).rev() {
        let own = latency_of(units, prog.ops[i].op);
        let after = (i + 1..n)
            .filter(|&j| [prog.ops[j].a, prog.ops[j].b].contains(&Src::Op(i)))
            .map(|j| tail[j])
            .max()
            .unwrap_or(0);
        tail[i] = own + after;
    }
    tail
}

/// Offset at which the operands of operation `i` are due, given the starts
/// of those already placed (program order keeps producers before users).
fn ready(prog: &Program, units: &Units, start: &[Option<u32>], i: usize) -> u32 {
    [prog.ops[i].a, prog.ops[i].b]
        .iter()
        .filter_map(|s| match s {
            Src::Op(p) => Some(start[*p].expect("a producer is placed before its users") + latency_of(units, prog.ops[*p].op)),
            _ => None,
        })
        .max()
        .unwrap_or(0)
}

/// The modulo schedule of `prog` on `units` with the smallest initiation
/// interval the scheduler finds, from [`Units::res_mii`] up to `max_ii`.
pub fn modulo_schedule(prog: &Program, units: &Units, max_ii: u32) -> Result<ModuloSchedule, String> {
    let p = units.problems(prog);
    if !p.is_empty() {
        return Err(p.join("; "));
    }
    let mii = units.res_mii(prog);
    (mii..=max_ii.max(mii))
        .find_map(|ii| schedule_at(prog, units, ii))
        .ok_or_else(|| format!("no modulo schedule with II ≤ {} (the resource bound is {mii})", max_ii.max(mii)))
}

/// The schedule at initiation interval `ii`, if every operation finds a slot.
pub fn schedule_at(prog: &Program, units: &Units, ii: u32) -> Option<ModuloSchedule> {
    let n = prog.ops.len();
    let tail = path_to_end(prog, units);
    // Placing in priority order needs every producer placed first: a
    // producer's path to the end is longer than each user's, so the order
    // (longest path first, then program order) keeps them first.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| tail[b].cmp(&tail[a]).then(a.cmp(&b)));
    let slots = ii as usize;
    // busy[kind][instance][slot], reads[slot], writes[slot]
    let mut busy: BTreeMap<UnitKind, Vec<Vec<bool>>> =
        units.units.iter().map(|(k, u)| (*k, vec![vec![false; slots]; u.count as usize])).collect();
    let mut reads = vec![0u32; slots];
    let mut writes = vec![0u32; slots];
    let mut start: Vec<Option<u32>> = vec![None; n];
    let mut unit = vec![(UnitKind::AddSub, 0); n];
    for &i in &order {
        let o = &prog.ops[i];
        let kind = UnitKind::of(o.op);
        let u = units.units[&kind];
        let earliest = ready(prog, units, &start, i);
        let n_reads = [o.a, o.b].iter().filter(|s| !matches!(s, Src::Const(_))).count() as u32;
        let mut placed = false;
        for t in earliest..earliest + ii {
            let s = |k: u32| ((t + k) % ii) as usize;
            if let Some((r, w)) = units.ports {
                if reads[s(0)] + n_reads > r || writes[s(u.latency)] + 1 > w {
                    continue;
                }
            }
            let inst = busy[&kind].iter().position(|b| (0..u.interval).all(|k| !b[s(k)]));
            if let Some(x) = inst {
                for k in 0..u.interval {
                    busy.get_mut(&kind).unwrap()[x][s(k)] = true;
                }
                reads[s(0)] += n_reads;
                writes[s(u.latency)] += 1;
                start[i] = Some(t);
                unit[i] = (kind, x as u32);
                placed = true;
                break;
            }
        }
        if !placed {
            return None;
        }
    }
    let start: Vec<u32> = start.into_iter().map(|s| s.unwrap()).collect();
    let due = |i: usize| start[i] + latency_of(units, prog.ops[i].op);
    let mut decided = BTreeMap::new();
    let mut so_far = 0;
    for g in Exit::MISSES {
        let d = (0..n).filter(|&i| prog.ops[i].check.is_some_and(|c| c.exit == g)).map(due).max().unwrap_or(0);
        so_far = so_far.max(d);
        decided.insert(g, so_far);
    }
    let length = (0..n).map(due).max().unwrap_or(0);
    decided.insert(Exit::Hit, length);
    Some(ModuloSchedule { ii, start, unit, decided, length })
}

/// Checks `s` against the rules of the module comment, independently of
/// the scheduler: every operand due before its use, no slot of an instance
/// or of the ports held twice (mod II), each operation on a unit of its
/// kind, the exits' offsets those of the results they need.
pub fn check(prog: &Program, units: &Units, s: &ModuloSchedule) -> Result<(), String> {
    let n = prog.ops.len();
    if s.start.len() != n || s.unit.len() != n || s.ii == 0 {
        return Err(format!("a schedule of {} operations (II {}) for a program of {n}", s.start.len(), s.ii));
    }
    let lat = |i: usize| units.units[&UnitKind::of(prog.ops[i].op)].latency;
    let mut held: BTreeMap<(UnitKind, u32, u32), usize> = BTreeMap::new();
    let mut reads = vec![0u32; s.ii as usize];
    let mut writes = vec![0u32; s.ii as usize];
    for i in 0..n {
        let o = &prog.ops[i];
        for src in [o.a, o.b] {
            if let Src::Op(p) = src {
                if s.start[p] + lat(p) > s.start[i] {
                    return Err(format!("{} starts at {} before its operand {} is due at {}", o.name, s.start[i], prog.ops[p].name, s.start[p] + lat(p)));
                }
            }
        }
        let (kind, x) = s.unit[i];
        let u = units.units.get(&kind).ok_or_else(|| format!("{} on a {} unit the datapath lacks", o.name, kind.name()))?;
        if kind != UnitKind::of(o.op) || x >= u.count {
            return Err(format!("{} on {} #{x}", o.name, kind.name()));
        }
        for k in 0..u.interval {
            let slot = (s.start[i] + k) % s.ii;
            if let Some(j) = held.insert((kind, x, slot), i) {
                return Err(format!("{} and {} hold slot {slot} of {} #{x}", prog.ops[j].name, o.name, kind.name()));
            }
        }
        reads[(s.start[i] % s.ii) as usize] += [o.a, o.b].iter().filter(|s| !matches!(s, Src::Const(_))).count() as u32;
        writes[((s.start[i] + lat(i)) % s.ii) as usize] += 1;
    }
    if let Some((r, w)) = units.ports {
        if let Some(slot) = (0..s.ii as usize).find(|&k| reads[k] > r || writes[k] > w) {
            return Err(format!("slot {slot}: {} reads and {} writes, the ports are {r} and {w}", reads[slot], writes[slot]));
        }
    }
    let last = (0..n).map(|i| s.start[i] + lat(i)).max().unwrap_or(0);
    if s.length != last || s.decided.get(&Exit::Hit) != Some(&last) {
        return Err(format!("length {} and hit at {:?}, the last result is due at {last}", s.length, s.decided.get(&Exit::Hit)));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::program::moller_trumbore;

    fn lat(k: UnitKind) -> u32 {
        match k {
            UnitKind::AddSub => 4,
            UnitKind::Mul => 3,
            UnitKind::Div => 30,
            UnitKind::Compare => 1,
        }
    }

    /// The longest path through the program, in cycles, computed forward
    /// (the dual of the scheduler's backward `path_to_end`).
    fn critical_path(prog: &Program, units: &Units) -> u32 {
        let mut due = vec![0u32; prog.ops.len()];
        for (i, o) in prog.ops.iter().enumerate() {
            let at = [o.a, o.b].iter().filter_map(|s| if let Src::Op(p) = s { Some(due[*p]) } else { None }).max().unwrap_or(0);
            due[i] = at + latency_of(units, o.op);
        }
        due.into_iter().max().unwrap()
    }

    /// A unit per operation, pipelined: II 1, every operation as early as
    /// its operands allow, so the length is the program's critical path.
    #[test]
    fn one_unit_per_operation_is_a_pipeline_of_ii_1() {
        let prog = moller_trumbore();
        let units = Units::one_per_operation(&prog, lat);
        assert_eq!(units.res_mii(&prog), 1);
        let s = modulo_schedule(&prog, &units, 64).unwrap();
        check(&prog, &units, &s).unwrap();
        assert_eq!(s.ii, 1);
        assert_eq!(s.length, critical_path(&prog, &units));
        assert_eq!(op_counts(&prog).values().sum::<u32>(), prog.ops.len() as u32);
        // The exits come in order, each no later than the hit.
        let d: Vec<u32> = Exit::MISSES.iter().map(|e| s.decided[e]).collect();
        assert!(d.windows(2).all(|w| w[0] <= w[1]) && d[3] <= s.length, "{d:?}");
    }

    /// Few units: the schedule reaches the resource bound, and a divider
    /// that takes a new division only every 14 cycles bounds II at 14.
    #[test]
    fn few_units_reach_the_resource_bound() {
        let prog = moller_trumbore();
        let counts = op_counts(&prog);
        for (add, mul, div_interval, ports) in [(3, 4, 1, None), (1, 2, 1, None), (1, 1, 14, None), (2, 3, 1, Some((4, 2)))] {
            let units = Units {
                units: [
                    (UnitKind::AddSub, Unit { count: add, latency: 4, interval: 1 }),
                    (UnitKind::Mul, Unit { count: mul, latency: 3, interval: 1 }),
                    (UnitKind::Div, Unit { count: 1, latency: 30, interval: div_interval }),
                    (UnitKind::Compare, Unit { count: 1, latency: 1, interval: 1 }),
                ]
                .into(),
                ports,
            };
            let s = modulo_schedule(&prog, &units, 200).unwrap();
            check(&prog, &units, &s).unwrap();
            let mut bound = counts[&UnitKind::AddSub].div_ceil(add).max(counts[&UnitKind::Mul].div_ceil(mul)).max(div_interval);
            bound = bound.max(counts[&UnitKind::Compare]);
            if let Some((r, w)) = ports {
                let (reads, writes) = port_uses(&prog);
                bound = bound.max(reads.div_ceil(r)).max(writes.div_ceil(w));
            }
            assert_eq!(units.res_mii(&prog), bound);
            // Pipelined units alone: an operation tries all II slots, so it
            // finds one while its kind has room, and II is the bound. With
            // ports, a read slot and a write slot `latency` apart must both
            // be free: the placement may need a larger II.
            let what = format!("{add} add/sub, {mul} mul, div every {div_interval}, ports {ports:?}");
            match ports {
                None => assert_eq!(s.ii, bound, "{what}"),
                Some(_) => assert!(s.ii >= bound && s.ii <= bound + bound / 4, "{what}: II {} against the bound {bound}", s.ii),
            }
            assert!(s.length >= critical_path(&prog, &units));
        }
    }

    /// The checker is not the scheduler: each broken rule is found.
    #[test]
    fn the_checker_finds_every_broken_rule() {
        let prog = moller_trumbore();
        let units = Units {
            units: UnitKind::ALL.iter().map(|&k| (k, Unit { count: 2, latency: lat(k), interval: 1 })).collect(),
            ports: Some((4, 2)),
        };
        let good = modulo_schedule(&prog, &units, 200).unwrap();
        check(&prog, &units, &good).unwrap();
        // An operand used before it is due.
        let user = (0..prog.ops.len()).find(|&i| matches!(prog.ops[i].a, Src::Op(_))).unwrap();
        let mut s = good.clone();
        s.start[user] = 0;
        assert!(check(&prog, &units, &s).unwrap_err().contains("before its operand"));
        // Two operations in one slot of one instance.
        let (a, b) = (0, 1); // edge1.x, edge1.y: both sub, both ready at 0
        let mut s = good.clone();
        s.start[b] = s.start[a] + s.ii;
        s.unit[b] = s.unit[a];
        assert!(check(&prog, &units, &s).unwrap_err().contains("hold slot"));
        // A unit of the wrong kind, and one the datapath has not.
        let mut s = good.clone();
        s.unit[0] = (UnitKind::Mul, 0);
        assert!(check(&prog, &units, &s).is_err());
        let mut s = good.clone();
        s.unit[0].1 = 2;
        assert!(check(&prog, &units, &s).is_err());
        // Ports over their count, a wrong length.
        let mut tight = units.clone();
        tight.ports = Some((2, 1));
        assert!(check(&prog, &tight, &good).unwrap_err().contains("the ports are"));
        let mut s = good.clone();
        s.length += 1;
        assert!(check(&prog, &units, &s).unwrap_err().contains("last result"));
    }

    /// Units the program cannot run on are refused with the reason.
    #[test]
    fn missing_or_empty_units_are_refused() {
        let prog = moller_trumbore();
        let mut units = Units::one_per_operation(&prog, lat);
        units.units.remove(&UnitKind::Div);
        assert!(modulo_schedule(&prog, &units, 8).unwrap_err().contains("no div unit"));
        let mut units = Units::one_per_operation(&prog, lat);
        units.units.get_mut(&UnitKind::Mul).unwrap().count = 0;
        assert!(modulo_schedule(&prog, &units, 8).unwrap_err().contains("mul unit needs"));
        let mut units = Units::one_per_operation(&prog, lat);
        units.ports = Some((1, 1));
        assert!(modulo_schedule(&prog, &units, 8).unwrap_err().contains("read ports"));
    }
}
