//! `RequestBuffer` — the whole-request buffer of a stream lane
//! (`stream_lane.rs`) at W = 3 and 5 words a beat: 15 words, written a beat
//! (W words) an edge, read a word an edge, so the lane takes a request's
//! 15 / W beats back to back while it sends the words to its core one a
//! cycle. (At W = 1 the lane's one-beat buffer already takes a beat a
//! cycle; at W = 15 the beat is the request.)
//!
//! Ports (driven by `StreamLane`): `clk`, `rst` in; `take_i` (the beat on
//! `beat_i[32·W−1:0]` is written at this edge, into the next beat's W
//! words) in; `send_i` (the word on `word_o` goes to the core at this edge,
//! the next one is read from the cycle after) in; `word_o[31:0]` out, the
//! oldest word not yet sent.
//!
//! The buffer knows nothing of a request's bounds: the lane offers `take_i`
//! only for the 15 / W beats of a request and `send_i` only for words taken
//! and not yet sent, so both pointers come back to 0 after each request (a
//! request is exactly 15 / W beats and 15 words), and `rst` puts them there.
//!
//! Invariants: `beat` < 15 / W, `word` < 15; the lane never lets `send_i`
//! run ahead of `take_i` (its `fill`, words taken and not sent, is never
//! negative), so `word_o` is always a word of the request in progress.
use crate::bits::HdlBits;
use crate::prelude::*;

#[derive(LogicBlock)]
pub struct RequestBuffer<const TD: usize> {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    /// The beat on `beat_i` is written at this edge.
    pub take_i: Signal<In, Bit>,
    /// The stream's `s_axis_tdata`: W words, the first in bits 31:0.
    pub beat_i: Signal<In, HdlBits<TD>>,
    /// The word on `word_o` is sent at this edge.
    pub send_i: Signal<In, Bit>,
    /// The oldest word not yet sent.
    pub word_o: Signal<Out, Bits<32>>,
    /// The request's words in load order (SPEC §3): beat j in words j·W ‥ j·W + W − 1.
    pub buf: Vec<DFF<Bits<32>>>,
    /// The beat the next `take_i` writes (0 ‥ 15 / W − 1).
    pub beat: DFF<Bits<3>>,
    /// The word `word_o` shows (0 ‥ 14).
    pub word: DFF<Bits<4>>,
    /// 15 / W − 1 and 14: the last beat and the last word.
    last_beat: Constant<Bits<3>>,
    last_word: Constant<Bits<4>>,
    /// W, W + 1 and 15 / W, for the loops.
    _w: usize,
    _w_end: usize,
    _beats: usize,
}

impl<const TD: usize> RequestBuffer<TD> {
    /// The buffer of a lane of W = TD / 32 words a beat (3 or 5).
    pub fn new() -> Self {
        let w = TD / 32;
        assert!(matches!(w, 3 | 5), "a request buffer serves 3 or 5 words a beat, not {w}");
        Self {
            clk: Default::default(),
            rst: Default::default(),
            take_i: Default::default(),
            beat_i: Default::default(),
            send_i: Default::default(),
            word_o: Default::default(),
            buf: (0..15).map(|_| Default::default()).collect(),
            beat: Default::default(),
            word: Default::default(),
            last_beat: Constant::new(((15 / w - 1) as u64).into()),
            last_word: Constant::new(14u64.into()),
            _w: w,
            _w_end: w + 1,
            _beats: 15 / w,
        }
    }
}

impl<const TD: usize> Default for RequestBuffer<TD> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const TD: usize> Logic for RequestBuffer<TD> {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, beat, word);
        for k in 0..15 {
            self.buf[k].clock.next = self.clk.val();
            self.buf[k].d.next = self.buf[k].q.val();
        }

        // Read: the word the pointer shows; it moves on as the word is sent.
        self.word_o.next = self.buf[0].q.val();
        for k in 0..15 {
            if self.word.q.val().index() == k {
                self.word_o.next = self.buf[k].q.val();
            }
        }
        if self.send_i.val() {
            self.word.d.next = self.word.q.val() + 1;
            if self.word.q.val() == self.last_word.val() {
                self.word.d.next = 0.into();
            }
        }

        // Write: beat j into words j·W ‥ j·W + W − 1. `w` runs over W alone,
        // a loop variable so that the emitter can compute the index.
        for w in self._w..self._w_end {
            for j in 0..self._beats {
                for i in 0..self._w {
                    if self.take_i.val() & (self.beat.q.val().index() == j) {
                        self.buf[j * w + i].d.next = self.beat_i.val().get_bits::<32>(i * 32).into();
                    }
                }
            }
        }
        if self.take_i.val() {
            self.beat.d.next = self.beat.q.val() + 1;
            if self.beat.q.val() == self.last_beat.val() {
                self.beat.d.next = 0.into();
            }
        }

        if self.rst.val() {
            self.beat.d.next = 0.into();
            self.word.d.next = 0.into();
        }
    }
}
