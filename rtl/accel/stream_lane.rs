//! `StreamLane` — one compute lane of the stream top (`stream.rs`): the
//! serial core `RayTriangleIntersection` of the configuration, a buffer that
//! feeds it a word a cycle over SPEC §3, and the slot that holds its result
//! until the stream top hands it out. The buffer holds one beat (W words,
//! `wbuf`) at W = 1 and 15, and a whole request (15 words, `req`, a
//! `RequestBuffer`) at W = 3 and 5, so that the lane takes a request's
//! 15 / W beats back to back rather than a beat every W cycles.
//!
//! Ports (all driven by `RayTriangleStream`): `clk`, `rst` in; `take_i`
//! (the beat on `beat_i[32·W−1:0]` moves into this lane at this edge) in;
//! `ready_o` (a beat may move in this cycle), `last_o` (that beat is the
//! request's last) out; `have_o` (a result is held), `collision_o`,
//! `data_o[31:0]` (it, as SPEC §3's outputs) out; `retire_i` (the held result
//! moves out at this edge) in.
//!
//! A request's life in the lane: its 15 / W beats come in (`got` counts the
//! words, `fill` the words of the buffer not yet sent), each beat's words go
//! to the core one per cycle from the cycle after the beat came; with the
//! one-beat buffer the next beat may come in the cycle the buffer sends its
//! last word, with the request buffer in any cycle until the request's
//! words are all in. One cycle after the 15th word is sent the lane sends
//! the start strobe (`busy` from then); the core's `done_o` sets `have`
//! (its outputs hold the result until its next start strobe, which cannot
//! come before `retire_i`); `retire_i` clears it, and the lane takes the next
//! request's first beat from the cycle after. `rst` clears all of it.
//!
//! Invariants: `fill` ≤ W (one-beat buffer) or ≤ 15 (request buffer);
//! `got` ≤ 15, a multiple of W, and `got` ≥ `fill`;
//! `busy` and `have` never both high, and `got` = `fill` = 0 while either is.
use super::ray_triangle_intersection::RayTriangleIntersection;
use super::stream_request::RequestBuffer;
use crate::bits::HdlBits;
use crate::prelude::*;
use raytri_spec::config::Config;

/// A lane of W words a beat buffers the whole request (`RequestBuffer`)
/// where a beat is neither a word nor the request, W = 3 and 5; else one
/// beat.
pub fn request_buffer(words: u32) -> bool {
    matches!(words, 3 | 5)
}

/// The lane's buffer at W = `words`, in words (the emitted header and
/// `raytri info` name it).
pub fn buffer_name(words: u32) -> &'static str {
    if request_buffer(words) {
        "request buffer (15 words)"
    } else {
        "one-beat buffer"
    }
}

#[derive(LogicBlock)]
pub struct StreamLane<const TD: usize> {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    /// The beat on `beat_i` moves into the lane at this edge.
    pub take_i: Signal<In, Bit>,
    /// The stream's `s_axis_tdata`: W words, the first in bits 31:0.
    pub beat_i: Signal<In, HdlBits<TD>>,
    /// The lane takes a beat this cycle if one is offered.
    pub ready_o: Signal<Out, Bit>,
    /// The beat it takes this cycle is its request's last.
    pub last_o: Signal<Out, Bit>,
    /// A result is held: `collision_o`, `data_o`.
    pub have_o: Signal<Out, Bit>,
    pub collision_o: Signal<Out, Bit>,
    pub data_o: Signal<Out, HdlBits<32>>,
    /// The held result moves out at this edge.
    pub retire_i: Signal<In, Bit>,
    pub core: RayTriangleIntersection,
    /// The one-beat buffer (W = 1, 15; empty at 3, 5): the beat's words not
    /// yet sent, `wbuf[0]` goes to the core next.
    pub wbuf: Vec<DFF<Bits<32>>>,
    /// The request buffer (W = 3, 5: one; none at 1, 15).
    pub req: Vec<RequestBuffer<TD>>,
    /// Words of the buffer not yet sent (0 ‥ W, or 0 ‥ 15 with `req`).
    pub fill: DFF<Bits<4>>,
    /// Words of the request received (0 ‥ 15).
    pub got: DFF<Bits<4>>,
    /// The start strobe was sent; the core computes.
    pub busy: DFF<Bit>,
    /// The core's result is held for the stream top.
    pub have: DFF<Bit>,
    strobe: Signal<Local, Bit>,
    /// W, and 15 − W: the count of words before a request's last beat.
    words: Constant<Bits<4>>,
    before_last: Constant<Bits<4>>,
    /// Words of the one-beat buffer (W, or 0 with `req`), for its loops.
    _w: usize,
    /// 1 with the one-beat buffer, 0 with `req`; and `req`'s length.
    _beat: usize,
    _req: usize,
}

impl<const TD: usize> StreamLane<TD> {
    /// A lane of configuration `cfg` (TD = 32 · `cfg.stream.words`).
    pub fn new(cfg: &Config) -> Self {
        let w = cfg.stream.words as usize;
        assert_eq!(TD, 32 * w, "a lane of {w} words a beat has a {}-bit beat", 32 * w);
        let request = request_buffer(cfg.stream.words);
        let (bw, req) = if request { (0, 1) } else { (w, 0) };
        Self {
            clk: Default::default(),
            rst: Default::default(),
            take_i: Default::default(),
            beat_i: Default::default(),
            ready_o: Default::default(),
            last_o: Default::default(),
            have_o: Default::default(),
            collision_o: Default::default(),
            data_o: Default::default(),
            retire_i: Default::default(),
            core: RayTriangleIntersection::new(cfg),
            wbuf: (0..bw).map(|_| Default::default()).collect(),
            req: (0..req).map(|_| RequestBuffer::new()).collect(),
            fill: Default::default(),
            got: Default::default(),
            busy: Default::default(),
            have: Default::default(),
            strobe: Default::default(),
            words: Constant::new((w as u64).into()),
            before_last: Constant::new((15 - w as u64).into()),
            _w: bw,
            _beat: 1 - req,
            _req: req,
        }
    }
}

impl<const TD: usize> Logic for StreamLane<TD> {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, fill, got, busy, have);
        for k in 0..self._w {
            self.wbuf[k].clock.next = self.clk.val();
            self.wbuf[k].d.next = self.wbuf[k].q.val();
        }
        self.core.clk.next = self.clk.val();
        self.core.rst.next = self.rst.val();

        // The core: the buffer's next word, or the start strobe once all 15
        // words are in.
        self.strobe.next = (self.got.q.val() == 15) & (self.fill.q.val() == 0);
        self.core.data_av_i.next = (self.fill.q.val() != 0) | self.strobe.val();
        for b in 0..self._beat {
            self.core.data_i.next = self.wbuf[b].q.val();
        }
        if self.fill.q.val() != 0 {
            for k in 1..self._w {
                self.wbuf[k - 1].d.next = self.wbuf[k].q.val();
            }
            self.fill.d.next = self.fill.q.val() - 1;
        }
        if self.strobe.val() {
            self.got.d.next = 0.into();
            self.busy.d.next = true;
        }
        if self.core.done_o.val() {
            self.busy.d.next = false;
            self.have.d.next = true;
        }
        if self.retire_i.val() {
            self.have.d.next = false;
        }

        // A beat: taken while the request is incomplete and the buffer sends
        // its last word this cycle or holds none.
        self.ready_o.next = !self.busy.q.val()
            & !self.have.q.val()
            & (self.got.q.val() != 15)
            & (self.fill.q.val() < 2);
        self.last_o.next = self.got.q.val() == self.before_last.val();
        if self.take_i.val() {
            for k in 0..self._w {
                self.wbuf[k].d.next = self.beat_i.val().get_bits::<32>(k * 32).into();
            }
            self.fill.d.next = self.words.val();
            self.got.d.next = self.got.q.val() + self.words.val();
        }

        // The request buffer: it sends as the one-beat buffer does, takes a
        // beat whenever the request is incomplete, and then holds the words
        // not sent plus the beat's W.
        for r in 0..self._req {
            self.req[r].clk.next = self.clk.val();
            self.req[r].rst.next = self.rst.val();
            self.req[r].take_i.next = self.take_i.val();
            self.req[r].beat_i.next = self.beat_i.val();
            self.req[r].send_i.next = self.fill.q.val() != 0;
            self.core.data_i.next = self.req[r].word_o.val();
            self.ready_o.next = !self.busy.q.val() & !self.have.q.val() & (self.got.q.val() != 15);
            if self.take_i.val() & (self.fill.q.val() != 0) {
                self.fill.d.next = self.fill.q.val() + self.words.val() - 1;
            }
        }

        self.have_o.next = self.have.q.val();
        self.collision_o.next = self.core.collision_o.val();
        self.data_o.next = self.core.data_o.val().into();

        if self.rst.val() {
            self.fill.d.next = 0.into();
            self.got.d.next = 0.into();
            self.busy.d.next = false;
            self.have.d.next = false;
        }
    }
}
