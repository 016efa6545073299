//! The host's side of a simulated UART line: bytes to line levels (8N1,
//! run-length encoded, `clocks_per_bit` cycles a bit) and line levels back
//! to bytes, sampled in the middle of each bit. Independent of the RTL's
//! UART (`rtl/board/uart_*.rs`): it is the other end of the wire.

/// A line segment: a level held for a number of cycles.
pub type Segment = (bool, u64);

/// Appends the 8N1 frame of `byte` (start bit low, 8 data bits LSB first,
/// stop bit high, each `clocks_per_bit` cycles) to `out`, merging equal
/// adjacent levels.
pub fn encode(byte: u8, clocks_per_bit: u64, out: &mut Vec<Segment>) {
    let bits = std::iter::once(false).chain((0..8).map(|i| byte >> i & 1 == 1)).chain(std::iter::once(true));
    for b in bits {
        push(out, b, clocks_per_bit);
    }
}

/// Appends `level` for `cycles` cycles to `out`, merging it with the last segment if equal.
pub fn push(out: &mut Vec<Segment>, level: bool, cycles: u64) {
    if cycles == 0 {
        return;
    }
    match out.last_mut() {
        Some((l, n)) if *l == level => *n += cycles,
        _ => out.push((level, cycles)),
    }
}

/// What the decoder found on the line.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Decoded {
    Byte(u8),
    /// A frame whose stop bit was low, starting at this cycle.
    FramingError(u64),
}

/// Decodes a line given as level changes. Cycle `c` of a change means the
/// line has the new level from cycle `c` on.
#[derive(Clone, Debug)]
pub struct Decoder {
    clocks_per_bit: u64,
    /// Level before the first kept change.
    base_level: bool,
    /// Changes (cycle, new level), ascending.
    changes: std::collections::VecDeque<(u64, bool)>,
    /// Cycles up to which the line is known.
    known: u64,
    /// The next start bit is a falling edge at this cycle or later.
    search_from: u64,
}

impl Decoder {
    /// A decoder of a line that is at `level` at cycle 0.
    pub fn new(clocks_per_bit: u64, level: bool) -> Self {
        Decoder { clocks_per_bit, base_level: level, changes: Default::default(), known: 0, search_from: 0 }
    }

    /// The line is `level` from cycle `cycle` on.
    pub fn change(&mut self, cycle: u64, level: bool) {
        if self.level_at(cycle) != level {
            self.changes.push_back((cycle, level));
        }
        self.known = self.known.max(cycle);
    }

    /// The line is known up to cycle `cycle`.
    pub fn advance(&mut self, cycle: u64) {
        self.known = self.known.max(cycle);
    }

    fn level_at(&self, cycle: u64) -> bool {
        self.changes.iter().rev().find(|(c, _)| *c <= cycle).map(|&(_, l)| l).unwrap_or(self.base_level)
    }

    /// Every frame that is complete on the known line, in order.
    pub fn decode(&mut self, out: &mut Vec<Decoded>) {
        let cpb = self.clocks_per_bit;
        loop {
            let Some(&(start, _)) = self.changes.iter().find(|&&(c, l)| c >= self.search_from && !l) else {
                break;
            };
            let sample = |i: u64| start + i * cpb + cpb / 2;
            if self.known < sample(9) {
                break;
            }
            if self.level_at(sample(0)) {
                // A glitch, not a start bit.
                self.search_from = start + 1;
            } else {
                let byte = (0..8).fold(0u8, |b, i| b | (self.level_at(sample(1 + i)) as u8) << i);
                out.push(if self.level_at(sample(9)) { Decoded::Byte(byte) } else { Decoded::FramingError(start) });
                self.search_from = sample(9) + 1;
            }
            // Forget changes nobody will look at again.
            while self.changes.len() > 1 && self.changes[1].0 <= self.search_from {
                let (_, l) = self.changes.pop_front().expect("non-empty");
                self.base_level = l;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encoded_bytes_decode_back() {
        let cpb = 7;
        let mut segs = Vec::new();
        push(&mut segs, true, 13);
        for b in [0x00u8, 0xFF, 0xA5, 0x5A, 0x01, 0x80] {
            encode(b, cpb, &mut segs);
        }
        let mut d = Decoder::new(cpb, true);
        let mut t = 0;
        for (l, n) in segs {
            d.change(t, l);
            t += n;
        }
        d.advance(t);
        let mut out = Vec::new();
        d.decode(&mut out);
        assert_eq!(
            out,
            [0x00u8, 0xFF, 0xA5, 0x5A, 0x01, 0x80].map(Decoded::Byte).to_vec()
        );
    }

    #[test]
    fn a_low_stop_bit_is_a_framing_error() {
        let cpb = 4;
        let mut d = Decoder::new(cpb, true);
        d.change(10, false);
        d.advance(10 + 12 * cpb);
        let mut out = Vec::new();
        d.decode(&mut out);
        assert_eq!(out, vec![Decoded::FramingError(10)]);
    }
}
