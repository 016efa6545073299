//! `UartRx` — UART receiver: 8 data bits, LSB first, no parity, one stop
//! bit (8N1), `clocks_per_bit` clock cycles per bit.
//!
//! Ports: `clk`, `rst` (synchronous, active high) in; `rx_i` (the line,
//! already synchronised to `clk`; idle high) in; `data_o[7:0]`, `valid_o`,
//! `frame_err_o` out.
//!
//! Usage: wait for `valid_o` (a one-cycle pulse), then take `data_o`, which
//! holds until the next byte. `frame_err_o` pulses instead of `valid_o` when
//! the stop bit is low (a framing error, or a break); the receiver then
//! waits for the line to go high before it looks for the next start bit, so
//! a held-low line gives one error, not a stream of zero bytes.
//!
//! Timing: a falling edge seen in cycle 0 starts a frame; bit `i` (0 the
//! start bit, 1‥8 the data bits, 9 the stop bit) is sampled in cycle
//! `i * clocks_per_bit + clocks_per_bit / 2`, and `valid_o`/`frame_err_o`
//! are high in the cycle after the stop bit's sample. A start bit that is
//! high again at its middle is a glitch and is ignored. The receiver looks
//! for the next start bit from the middle of the stop bit on, so a sender
//! up to half a bit per frame faster is still received.
use crate::prelude::*;

/// The receiver's FSM.
/// The FSM's states (in a module of its own: `LogicState` expands to
/// Rust-HDL's `Bits`, not the crate's).
mod rx_state {
    use rust_hdl::prelude::*;

    #[derive(Copy, Clone, PartialEq, Eq, Debug, LogicState)]
    pub enum RxState {
        /// Line idle: waiting for a falling edge.
        Idle,
        /// In the start bit, up to its middle.
        Start,
        /// Sampling the 8 data bits (`nbit` counts them).
        Data,
        /// Up to the middle of the stop bit.
        Stop,
        /// After a framing error: waiting for the line to go high.
        WaitHigh,
    }
}
pub use rx_state::RxState;

#[derive(LogicBlock)]
pub struct UartRx {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    /// The line, synchronised to `clk`.
    pub rx_i: Signal<In, Bit>,
    /// The last byte received (holds until the next one).
    pub data_o: Signal<Out, Bits<8>>,
    /// One-cycle pulse: a byte is on `data_o`.
    pub valid_o: Signal<Out, Bit>,
    /// One-cycle pulse: a frame ended with a low stop bit.
    pub frame_err_o: Signal<Out, Bit>,
    /// `clocks_per_bit - 1`.
    last: Constant<Bits<16>>,
    /// `clocks_per_bit / 2`.
    half: Constant<Bits<16>>,
    /// FSM state (invariant: one of `RxState`'s values).
    state: DFF<RxState>,
    /// Cycles into the current bit: 0‥clocks_per_bit-1.
    count: DFF<Bits<16>>,
    /// Data bits taken so far in `Data`: 0‥7.
    nbit: DFF<Bits<3>>,
    /// The byte being received, shifted in from the top (LSB first).
    shift: DFF<Bits<8>>,
    data: DFF<Bits<8>>,
    valid: DFF<Bit>,
    frame_err: DFF<Bit>,
}

impl UartRx {
    pub fn new(clocks_per_bit: u32) -> Self {
        assert!((2..1 << 16).contains(&clocks_per_bit), "clocks per bit {clocks_per_bit} not in 2..65536");
        Self {
            clk: Default::default(),
            rst: Default::default(),
            rx_i: Default::default(),
            data_o: Default::default(),
            valid_o: Default::default(),
            frame_err_o: Default::default(),
            last: Constant::new(((clocks_per_bit - 1) as u64).into()),
            half: Constant::new(((clocks_per_bit / 2) as u64).into()),
            state: Default::default(),
            count: Default::default(),
            nbit: Default::default(),
            shift: Default::default(),
            data: Default::default(),
            valid: Default::default(),
            frame_err: Default::default(),
        }
    }
}

impl Logic for UartRx {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, state, count, nbit, shift, data, valid, frame_err);
        self.valid.d.next = false;
        self.frame_err.d.next = false;
        self.count.d.next = self.count.q.val() + 1;
        match self.state.q.val() {
            RxState::Idle => {
                self.count.d.next = 0.into();
                if !self.rx_i.val() {
                    self.count.d.next = 1.into();
                    self.state.d.next = RxState::Start;
                }
            }
            RxState::Start => {
                if self.count.q.val() == self.half.val() {
                    self.count.d.next = 0.into();
                    self.nbit.d.next = 0.into();
                    if self.rx_i.val() {
                        self.state.d.next = RxState::Idle;
                    } else {
                        self.state.d.next = RxState::Data;
                    }
                }
            }
            RxState::Data => {
                if self.count.q.val() == self.last.val() {
                    self.count.d.next = 0.into();
                    self.shift.d.next = self.shift.q.val() >> 1;
                    if self.rx_i.val() {
                        self.shift.d.next = (self.shift.q.val() >> 1) | 0x80;
                    }
                    self.nbit.d.next = self.nbit.q.val() + 1;
                    if self.nbit.q.val() == 7 {
                        self.state.d.next = RxState::Stop;
                    }
                }
            }
            RxState::Stop => {
                if self.count.q.val() == self.last.val() {
                    self.count.d.next = 0.into();
                    if self.rx_i.val() {
                        self.data.d.next = self.shift.q.val();
                        self.valid.d.next = true;
                        self.state.d.next = RxState::Idle;
                    } else {
                        self.frame_err.d.next = true;
                        self.state.d.next = RxState::WaitHigh;
                    }
                }
            }
            RxState::WaitHigh => {
                self.count.d.next = 0.into();
                if self.rx_i.val() {
                    self.state.d.next = RxState::Idle;
                }
            }
            _ => {
                self.count.d.next = 0.into();
                self.state.d.next = RxState::Idle;
            }
        }
        if self.rst.val() {
            self.state.d.next = RxState::Idle;
            self.count.d.next = 0.into();
            self.nbit.d.next = 0.into();
            self.valid.d.next = false;
            self.frame_err.d.next = false;
        }
        self.data_o.next = self.data.q.val();
        self.valid_o.next = self.valid.q.val();
        self.frame_err_o.next = self.frame_err.q.val();
    }
}
