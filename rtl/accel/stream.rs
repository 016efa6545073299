//! `RayTriangleStream` — the stream top (Verilog module
//! `ray_triangle_stream`, SPEC §3a): the configuration's compute core behind
//! an AXI4-Stream request port of W words a beat and a 64-bit result port,
//! in `lanes` copies (`StreamLane`).
//!
//! Ports: `clk`, `rst` (synchronous, active high); `s_axis_tvalid`,
//! `s_axis_tdata[32·W−1:0]` in, `s_axis_tready` out; `m_axis_tvalid`,
//! `m_axis_tdata[63:0]` out (bits 31:0 `data_o`, bit 32 `collision_o`, bits
//! 63:33 zero), `m_axis_tready` in.
//!
//! Dispatch and order. Requests go to the lanes in turn: request k to lane
//! k mod `lanes` (`fill`, the lane that takes the next beat), and results
//! come out in the same turn (`next`, the lane whose result is next), so
//! they leave in request order whatever order the lanes finish in (a miss
//! exits early). A lane is free again only when its result has moved out,
//! and results move out in request order, so the lane in turn is always the
//! first one to be free: taking turns loses nothing against handing a
//! request to any free lane, and the reorder stage is the turn pointer.
//!
//! Handshake. `s_axis_tready` is the turn lane's `ready_o` (it depends on
//! no input); `m_axis_tvalid` is the turn lane's `have_o`, a register, and
//! `m_axis_tdata` its result, held by its core until that lane's next start
//! strobe, which comes only after the result moved. So both are stable
//! until the result moves, and `m_axis_tvalid` never waits for
//! `m_axis_tready`. In a cycle with `rst` high both `s_axis_tready` and
//! `m_axis_tvalid` are 0, so nothing moves at an edge that resets. `rst`
//! clears the lanes (their cores, buffers and
//! results) and both turn pointers: from the edge that samples it,
//! `m_axis_tvalid` is 0 until a new result.
//!
//! Latency (SPEC §3a: from the edge that takes a request's last beat to the
//! first that samples its `m_axis_tvalid` high, nothing else in flight): a
//! free lane takes a beat a cycle (its buffer holds a beat at W = 1 and 15,
//! the request at W = 3 and 5) and sends its core a word a cycle from the
//! cycle after the first beat, so 15 edges from the first beat send the
//! words, one the start strobe, the core's latency L for the exit, one sets
//! the held result: L + 17 from the first beat, L + 18 − 15 / W from the
//! last. Initiation interval of an unbroken stream: the port takes a
//! request every 15 / W cycles while the lane in turn is free; a lane is
//! busy from its first beat to the edge its result moves, and the next
//! request's beats come to it the cycle after (L + 18 cycles a request per
//! lane). `raytri_spec::latency::StreamFigures` computes both from the
//! schedule's latencies, and the tests measure them.
use super::stream_lane::StreamLane;
use crate::bits::HdlBits;
use crate::prelude::*;
use rust_hdl::core::bits::bit_cast;
use raytri_spec::config::Config;

#[derive(LogicBlock)]
pub struct RayTriangleStream<const TD: usize> {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    pub s_axis_tvalid: Signal<In, Bit>,
    pub s_axis_tready: Signal<Out, Bit>,
    /// W words of a request in SPEC §3's load order, the first in bits 31:0.
    pub s_axis_tdata: Signal<In, HdlBits<TD>>,
    pub m_axis_tvalid: Signal<Out, Bit>,
    pub m_axis_tready: Signal<In, Bit>,
    /// Bits 31:0 `data_o`, bit 32 `collision_o`, bits 63:33 zero.
    pub m_axis_tdata: Signal<Out, HdlBits<64>>,
    pub lanes: Vec<StreamLane<TD>>,
    /// The lane that takes the next beat (0 ‥ lanes − 1).
    pub fill: DFF<Bits<3>>,
    /// The lane whose result leaves next (0 ‥ lanes − 1).
    pub next: DFF<Bits<3>>,
    take: Signal<Local, Bit>,
    retire: Signal<Local, Bit>,
    collision: Signal<Local, Bit>,
    data: Signal<Local, HdlBits<32>>,
    /// The last lane's index.
    last_lane: Constant<Bits<3>>,
    _n: usize,
}

impl<const TD: usize> RayTriangleStream<TD> {
    /// The stream top of configuration `cfg` (TD = 32 · `cfg.stream.words`;
    /// [`super::StreamTop::new`] picks it).
    pub fn new(cfg: &Config) -> Self {
        let n = cfg.stream.lanes as usize;
        Self {
            clk: Default::default(),
            rst: Default::default(),
            s_axis_tvalid: Default::default(),
            s_axis_tready: Default::default(),
            s_axis_tdata: Default::default(),
            m_axis_tvalid: Default::default(),
            m_axis_tready: Default::default(),
            m_axis_tdata: Default::default(),
            lanes: (0..n).map(|_| StreamLane::new(cfg)).collect(),
            fill: Default::default(),
            next: Default::default(),
            take: Default::default(),
            retire: Default::default(),
            collision: Default::default(),
            data: Default::default(),
            last_lane: Constant::new(((n - 1) as u64).into()),
            _n: n,
        }
    }
}

impl<const TD: usize> Logic for RayTriangleStream<TD> {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, fill, next);
        self.s_axis_tready.next = false;
        self.m_axis_tvalid.next = false;
        self.collision.next = false;
        self.data.next = 0.into();
        for l in 0..self._n {
            self.lanes[l].clk.next = self.clk.val();
            self.lanes[l].rst.next = self.rst.val();
            self.lanes[l].beat_i.next = self.s_axis_tdata.val();
            if self.fill.q.val().index() == l {
                self.s_axis_tready.next = self.lanes[l].ready_o.val();
            }
            if self.next.q.val().index() == l {
                self.m_axis_tvalid.next = self.lanes[l].have_o.val();
                self.collision.next = self.lanes[l].collision_o.val();
                self.data.next = self.lanes[l].data_o.val();
            }
        }
        // Nothing moves at an edge that samples `rst`.
        self.s_axis_tready.next = self.s_axis_tready.val() & !self.rst.val();
        self.m_axis_tvalid.next = self.m_axis_tvalid.val() & !self.rst.val();
        self.take.next = self.s_axis_tvalid.val() & self.s_axis_tready.val();
        self.retire.next = self.m_axis_tvalid.val() & self.m_axis_tready.val();
        for l in 0..self._n {
            self.lanes[l].take_i.next = self.take.val() & (self.fill.q.val().index() == l);
            self.lanes[l].retire_i.next = self.retire.val() & (self.next.q.val().index() == l);
            if (self.fill.q.val().index() == l) & self.take.val() & self.lanes[l].last_o.val() {
                self.fill.d.next = self.fill.q.val() + 1;
                if self.fill.q.val() == self.last_lane.val() {
                    self.fill.d.next = 0.into();
                }
            }
        }
        if self.retire.val() {
            self.next.d.next = self.next.q.val() + 1;
            if self.next.q.val() == self.last_lane.val() {
                self.next.d.next = 0.into();
            }
        }
        self.m_axis_tdata.next = bit_cast::<64, 32>(self.data.val()) | (bit_cast::<64, 1>(self.collision.val().into()) << 32);
        if self.rst.val() {
            self.fill.d.next = 0.into();
            self.next.d.next = 0.into();
        }
    }
}

/// The stream top of a configuration, whatever its W: the port width is a
/// type parameter of the block, W a field of the configuration.
pub enum StreamTop {
    W1(RayTriangleStream<32>),
    W3(RayTriangleStream<96>),
    W5(RayTriangleStream<160>),
    W15(RayTriangleStream<480>),
}

/// Runs `$body` with `$s` bound to the block inside a [`StreamTop`].
#[macro_export]
macro_rules! with_stream {
    ($top:expr, $s:ident => $body:expr) => {
        match $top {
            $crate::accel::stream::StreamTop::W1($s) => $body,
            $crate::accel::stream::StreamTop::W3($s) => $body,
            $crate::accel::stream::StreamTop::W5($s) => $body,
            $crate::accel::stream::StreamTop::W15($s) => $body,
        }
    };
}

impl StreamTop {
    /// The stream top of `cfg` (validated: W is 1, 3, 5 or 15).
    pub fn new(cfg: &Config) -> StreamTop {
        match cfg.stream.words {
            1 => StreamTop::W1(RayTriangleStream::new(cfg)),
            3 => StreamTop::W3(RayTriangleStream::new(cfg)),
            5 => StreamTop::W5(RayTriangleStream::new(cfg)),
            15 => StreamTop::W15(RayTriangleStream::new(cfg)),
            w => panic!("stream.words = {w}: not 1, 3, 5 or 15 (Config::validate refuses it)"),
        }
    }
}

/// What a test bench needs of a stream top, whatever its width.
pub trait StreamPorts: Block {
    fn clock(&mut self) -> &mut Signal<In, Clock>;
    /// Sets the inputs for this cycle: `words` are the beat's W words.
    fn drive(&mut self, rst: bool, s_tvalid: bool, words: &[u32], m_tready: bool);
    /// `(s_axis_tready, m_axis_tvalid, m_axis_tdata)` as the design drives them now.
    fn outputs(&self) -> (bool, bool, u64);
    /// An input was given a value the design has not seen yet.
    fn inputs_changed(&self) -> bool;
}

impl<const TD: usize> StreamPorts for RayTriangleStream<TD> {
    fn clock(&mut self) -> &mut Signal<In, Clock> {
        &mut self.clk
    }

    fn drive(&mut self, rst: bool, s_tvalid: bool, words: &[u32], m_tready: bool) {
        assert_eq!(words.len() * 32, TD, "a beat of this port is {} words", TD / 32);
        let mut d = HdlBits::<TD>::default();
        for (k, w) in words.iter().enumerate() {
            d.set_bits::<32>(32 * k, HdlBits::<32>::from(*w as u64));
        }
        self.rst.next = rst;
        self.s_axis_tvalid.next = s_tvalid;
        self.s_axis_tdata.next = d;
        self.m_axis_tready.next = m_tready;
    }

    fn outputs(&self) -> (bool, bool, u64) {
        (self.s_axis_tready.val(), self.m_axis_tvalid.val(), self.m_axis_tdata.val().to_u64())
    }

    fn inputs_changed(&self) -> bool {
        self.rst.next != self.rst.val()
            || self.s_axis_tvalid.next != self.s_axis_tvalid.val()
            || self.s_axis_tdata.next != self.s_axis_tdata.val()
            || self.m_axis_tready.next != self.m_axis_tready.val()
    }
}
