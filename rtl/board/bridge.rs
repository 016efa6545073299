//! `Bridge` — from UART frames to the accelerator's serial protocol
//! (SPEC §3) and back: the board's link protocol.
//!
//! Ports: `clk`, `rst` in; the receiver's `rx_data_i[7:0]`, `rx_valid_i`,
//! `rx_err_i` in; the transmitter's `tx_data_o[7:0]`, `tx_start_o` out and
//! `tx_busy_i` in (`uart_rx.rs`, `uart_tx.rs`); the accelerator's
//! `acc_rst_o`, `acc_av_o`, `acc_data_o[31:0]` out and `acc_done_i`,
//! `acc_collision_i`, `acc_data_i[31:0]` in; status `busy_o`, `hit_o`,
//! `err_o` out (the board's LEDs).
//!
//! ## The framing (8N1 bytes)
//!
//! A request is [`REQUEST_BYTES`] = 62 bytes:
//!
//! | byte | value |
//! |---|---|
//! | 0 | [`SYNC`] = `0xA5` |
//! | 1‥60 | the 15 words of SPEC §3 in load order, each most significant byte first |
//! | 61 | checksum: the sum of bytes 1‥60 modulo 256 |
//!
//! Each request is answered by a reply of [`REPLY_BYTES`] = 7 bytes:
//! `status, d[31:24], d[23:16], d[15:8], d[7:0], latency, sum`, where `sum`
//! is the sum of the first six bytes modulo 256, and
//!
//! | status | meaning | `d` | latency |
//! |---|---|---|---|
//! | [`STATUS_HIT`] `'H'` | `collision_o` = 1 | `data_o` = t | cycles, start strobe to `done_o` |
//! | [`STATUS_MISS`] `'M'` | `collision_o` = 0 | `data_o` (+∞) | the same |
//! | [`STATUS_ERROR`] `'E'` | the frame was refused | `{code, bytes received, 0, 0}` | 0 |
//!
//! Error codes: [`ERR_SYNC`] (1) a byte other than `SYNC` where a frame
//! must begin; [`ERR_FRAMING`] (2) a byte with a low stop bit (line noise,
//! a wrong baud rate, a break); [`ERR_TIMEOUT`] (3) a short frame: no byte
//! for `timeout_cycles` (256 bit times) in the middle of a frame;
//! [`ERR_CHECKSUM`] (4). "Bytes received" counts the frame's bytes so far,
//! `SYNC` included.
//!
//! ## Behaviour
//!
//! The bridge sends each word to the accelerator as its fourth byte
//! arrives, and the start strobe when the checksum matches; the reply goes
//! out when `done_o` comes. A host may send the next request without
//! waiting for the reply (a byte arriving while the bridge waits for
//! `done_o` is held; see `MIN_CLOCKS_PER_BIT`), and replies come in
//! request order.
//!
//! On an error the bridge resets the accelerator (`acc_rst_o`, ending a
//! half-loaded transaction), sends the error reply, and then ignores the
//! line until it has been quiet — no byte, no framing error — for
//! `timeout_cycles`; then it waits for `SYNC` again. So a bad frame gets
//! exactly one error reply, nothing hangs, and the next good frame after a
//! pause works. An error that happens while a reply is still being sent
//! gets no reply of its own (the error LED shows it). A break (the line low
//! for `break_cycles`, 32 bit times) resets the whole board top
//! (`board_top.rs`), a reply being sent included: the host's way to start
//! from a known state.
//!
//! Status outputs: `busy_o` is high while a frame, a computation, a reply
//! or a quiet period is in progress; `hit_o` shows the last result's
//! `collision_o`; `err_o` is high from an error until the next result.
use super::link::LinkConfig;
use crate::prelude::*;

/// The first byte of every request.
pub const SYNC: u8 = 0xA5;
/// Bytes per request: `SYNC`, 60 payload bytes, the checksum.
pub const REQUEST_BYTES: usize = 62;
/// Payload bytes per request: 15 words of 4 bytes.
pub const PAYLOAD_BYTES: usize = 60;
/// Bytes per reply.
pub const REPLY_BYTES: usize = 7;
/// Reply status: a hit.
pub const STATUS_HIT: u8 = b'H';
/// Reply status: a miss.
pub const STATUS_MISS: u8 = b'M';
/// Reply status: the frame was refused.
pub const STATUS_ERROR: u8 = b'E';
/// Error code: a byte other than `SYNC` where a frame must begin.
pub const ERR_SYNC: u8 = 1;
/// Error code: a byte with a low stop bit.
pub const ERR_FRAMING: u8 = 2;
/// Error code: no byte for the time-out, mid-frame.
pub const ERR_TIMEOUT: u8 = 3;
/// Error code: the checksum does not match.
pub const ERR_CHECKSUM: u8 = 4;

/// The request side's FSM.
/// The FSM's states (in a module of its own: `LogicState` expands to
/// Rust-HDL's `Bits`, not the crate's).
mod bridge_state {
    use rust_hdl::prelude::*;

    #[derive(Copy, Clone, PartialEq, Eq, Debug, LogicState)]
    pub enum BridgeState {
        /// Waiting for `SYNC`.
        Idle,
        /// Taking the 60 payload bytes (`count` of them so far).
        Payload,
        /// Waiting for the checksum byte.
        Check,
        /// The accelerator is computing: waiting for `done_o` (`lat` counts).
        WaitDone,
        /// After an error: ignoring the line until it has been quiet for the time-out.
        Discard,
    }
}
pub use bridge_state::BridgeState;

#[derive(LogicBlock)]
pub struct Bridge {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    pub rx_data_i: Signal<In, Bits<8>>,
    pub rx_valid_i: Signal<In, Bit>,
    pub rx_err_i: Signal<In, Bit>,
    pub tx_data_o: Signal<Out, Bits<8>>,
    pub tx_start_o: Signal<Out, Bit>,
    pub tx_busy_i: Signal<In, Bit>,
    pub acc_rst_o: Signal<Out, Bit>,
    pub acc_av_o: Signal<Out, Bit>,
    pub acc_data_o: Signal<Out, Bits<32>>,
    pub acc_done_i: Signal<In, Bit>,
    pub acc_collision_i: Signal<In, Bit>,
    pub acc_data_i: Signal<In, Bits<32>>,
    pub busy_o: Signal<Out, Bit>,
    pub hit_o: Signal<Out, Bit>,
    pub err_o: Signal<Out, Bit>,
    /// `timeout_cycles`.
    timeout: Constant<Bits<24>>,
    // The framing's byte values (the constants above).
    k_sync: Constant<Bits<8>>,
    k_hit: Constant<Bits<8>>,
    k_miss: Constant<Bits<8>>,
    k_error: Constant<Bits<8>>,
    k_err_sync: Constant<Bits<8>>,
    k_err_framing: Constant<Bits<8>>,
    k_err_timeout: Constant<Bits<8>>,
    k_err_checksum: Constant<Bits<8>>,
    /// Request FSM state (invariant: one of `BridgeState`'s values).
    pub state: DFF<BridgeState>,
    /// A received byte not yet taken (the receiver holds no byte itself).
    pending: DFF<Bit>,
    rx_byte: DFF<Bits<8>>,
    /// Payload bytes taken: 0‥60 (0 outside `Payload`/`Check`).
    count: DFF<Bits<6>>,
    /// Sum of the payload bytes so far, modulo 256.
    sum: DFF<Bits<8>>,
    /// The word being assembled, most significant byte first.
    word: DFF<Bits<32>>,
    /// Cycles since the last byte or framing error (mid-frame, `Discard`).
    quiet: DFF<Bits<24>>,
    /// Cycles since the start strobe (`WaitDone`).
    lat: DFF<Bits<8>>,
    acc_rst: DFF<Bit>,
    acc_av: DFF<Bit>,
    acc_word: DFF<Bits<32>>,
    hit: DFF<Bit>,
    err: DFF<Bit>,
    /// Reply side: sending reply byte `idx` (0‥6) of the held reply.
    sending: DFF<Bit>,
    idx: DFF<Bits<3>>,
    r_status: DFF<Bits<8>>,
    r_data: DFF<Bits<32>>,
    r_lat: DFF<Bits<8>>,
    /// Sum of the reply bytes sent so far, modulo 256.
    r_sum: DFF<Bits<8>>,
    // A reply to hand to the reply side this cycle.
    go: Signal<Local, Bit>,
    go_status: Signal<Local, Bits<8>>,
    go_data: Signal<Local, Bits<32>>,
    go_lat: Signal<Local, Bits<8>>,
    // An error this cycle: its code and the frame's bytes so far.
    fail: Signal<Local, Bit>,
    fail_code: Signal<Local, Bits<8>>,
    fail_n: Signal<Local, Bits<8>>,
    next_word: Signal<Local, Bits<32>>,
    tx_byte: Signal<Local, Bits<8>>,
}

impl Bridge {
    pub fn new(link: &LinkConfig) -> Self {
        assert!(link.timeout_cycles > 0 && link.timeout_cycles < 1 << 24, "time-out {} cycles", link.timeout_cycles);
        Self {
            clk: Default::default(),
            rst: Default::default(),
            rx_data_i: Default::default(),
            rx_valid_i: Default::default(),
            rx_err_i: Default::default(),
            tx_data_o: Default::default(),
            tx_start_o: Default::default(),
            tx_busy_i: Default::default(),
            acc_rst_o: Default::default(),
            acc_av_o: Default::default(),
            acc_data_o: Default::default(),
            acc_done_i: Default::default(),
            acc_collision_i: Default::default(),
            acc_data_i: Default::default(),
            busy_o: Default::default(),
            hit_o: Default::default(),
            err_o: Default::default(),
            timeout: Constant::new((link.timeout_cycles as u64).into()),
            k_sync: Constant::new((SYNC as u64).into()),
            k_hit: Constant::new((STATUS_HIT as u64).into()),
            k_miss: Constant::new((STATUS_MISS as u64).into()),
            k_error: Constant::new((STATUS_ERROR as u64).into()),
            k_err_sync: Constant::new((ERR_SYNC as u64).into()),
            k_err_framing: Constant::new((ERR_FRAMING as u64).into()),
            k_err_timeout: Constant::new((ERR_TIMEOUT as u64).into()),
            k_err_checksum: Constant::new((ERR_CHECKSUM as u64).into()),
            state: Default::default(),
            pending: Default::default(),
            rx_byte: Default::default(),
            count: Default::default(),
            sum: Default::default(),
            word: Default::default(),
            quiet: Default::default(),
            lat: Default::default(),
            acc_rst: Default::default(),
            acc_av: Default::default(),
            acc_word: Default::default(),
            hit: Default::default(),
            err: Default::default(),
            sending: Default::default(),
            idx: Default::default(),
            r_status: Default::default(),
            r_data: Default::default(),
            r_lat: Default::default(),
            r_sum: Default::default(),
            go: Default::default(),
            go_status: Default::default(),
            go_data: Default::default(),
            go_lat: Default::default(),
            fail: Default::default(),
            fail_code: Default::default(),
            fail_n: Default::default(),
            next_word: Default::default(),
            tx_byte: Default::default(),
        }
    }
}

impl Logic for Bridge {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clk, state, pending, rx_byte, count, sum, word, quiet, lat, acc_rst, acc_av, acc_word, hit, err,
            sending, idx, r_status, r_data, r_lat, r_sum
        );
        self.go.next = false;
        self.go_status.next = 0.into();
        self.go_data.next = 0.into();
        self.go_lat.next = 0.into();
        self.fail.next = false;
        self.fail_code.next = 0.into();
        self.fail_n.next = 0.into();
        self.acc_rst.d.next = false;
        self.acc_av.d.next = false;
        self.quiet.d.next = self.quiet.q.val() + 1;
        self.next_word.next = (self.word.q.val() << 8) | bit_cast::<32, 8>(self.rx_byte.q.val());

        // Request side.
        match self.state.q.val() {
            BridgeState::Idle => {
                self.quiet.d.next = 0.into();
                if self.pending.q.val() {
                    self.pending.d.next = false;
                    if self.rx_byte.q.val() == self.k_sync.val() {
                        self.count.d.next = 0.into();
                        self.sum.d.next = 0.into();
                        self.state.d.next = BridgeState::Payload;
                    } else {
                        self.fail.next = true;
                        self.fail_code.next = self.k_err_sync.val();
                    }
                }
            }
            BridgeState::Payload => {
                if self.pending.q.val() {
                    self.pending.d.next = false;
                    self.quiet.d.next = 0.into();
                    self.word.d.next = self.next_word.val();
                    self.sum.d.next = self.sum.q.val() + self.rx_byte.q.val();
                    self.count.d.next = self.count.q.val() + 1;
                    if self.count.q.val().get_bits::<2>(0) == 3 {
                        self.acc_av.d.next = true;
                        self.acc_word.d.next = self.next_word.val();
                    }
                    if self.count.q.val() == 59 {
                        self.state.d.next = BridgeState::Check;
                    }
                } else if self.quiet.q.val() == self.timeout.val() {
                    self.fail.next = true;
                    self.fail_code.next = self.k_err_timeout.val();
                    self.fail_n.next = bit_cast::<8, 6>(self.count.q.val()) + 1;
                }
            }
            BridgeState::Check => {
                if self.pending.q.val() {
                    self.pending.d.next = false;
                    if self.rx_byte.q.val() == self.sum.q.val() {
                        self.acc_av.d.next = true;
                        self.lat.d.next = 0.into();
                        self.state.d.next = BridgeState::WaitDone;
                    } else {
                        self.fail.next = true;
                        self.fail_code.next = self.k_err_checksum.val();
                        self.fail_n.next = 62.into();
                    }
                } else if self.quiet.q.val() == self.timeout.val() {
                    self.fail.next = true;
                    self.fail_code.next = self.k_err_timeout.val();
                    self.fail_n.next = 61.into();
                }
            }
            BridgeState::WaitDone => {
                self.lat.d.next = self.lat.q.val() + 1;
                if self.acc_done_i.val() {
                    self.go.next = true;
                    self.go_status.next = self.k_miss.val();
                    if self.acc_collision_i.val() {
                        self.go_status.next = self.k_hit.val();
                    }
                    self.go_data.next = self.acc_data_i.val();
                    self.go_lat.next = self.lat.q.val();
                    self.hit.d.next = self.acc_collision_i.val();
                    self.err.d.next = false;
                    self.count.d.next = 0.into();
                    self.state.d.next = BridgeState::Idle;
                }
            }
            BridgeState::Discard => {
                if self.pending.q.val() {
                    self.pending.d.next = false;
                    self.quiet.d.next = 0.into();
                } else if self.quiet.q.val() == self.timeout.val() {
                    self.state.d.next = BridgeState::Idle;
                }
            }
            _ => {
                self.state.d.next = BridgeState::Idle;
            }
        }
        if self.rx_err_i.val() {
            self.quiet.d.next = 0.into();
            if self.state.q.val() != BridgeState::Discard {
                self.fail.next = true;
                self.fail_code.next = self.k_err_framing.val();
                self.fail_n.next = 0.into();
                if (self.state.q.val() == BridgeState::Payload) | (self.state.q.val() == BridgeState::Check) {
                    self.fail_n.next = bit_cast::<8, 6>(self.count.q.val()) + 1;
                }
                if self.state.q.val() == BridgeState::WaitDone {
                    self.fail_n.next = 62.into();
                }
            }
        }
        if self.fail.val() {
            self.go.next = true;
            self.go_status.next = self.k_error.val();
            self.go_data.next =
                (bit_cast::<32, 8>(self.fail_code.val()) << 24) | (bit_cast::<32, 8>(self.fail_n.val()) << 16);
            self.go_lat.next = 0.into();
            self.acc_rst.d.next = true;
            self.err.d.next = true;
            self.count.d.next = 0.into();
            self.quiet.d.next = 0.into();
            self.state.d.next = BridgeState::Discard;
        }
        // The receiver's byte waits in `rx_byte` until the FSM takes it.
        if self.rx_valid_i.val() {
            self.pending.d.next = true;
            self.rx_byte.d.next = self.rx_data_i.val();
        }

        // Reply side: bytes status, d[31:24] … d[7:0], latency, sum.
        self.tx_byte.next = self.r_sum.q.val();
        if self.idx.q.val() == 0 {
            self.tx_byte.next = self.r_status.q.val();
        } else if self.idx.q.val() == 1 {
            self.tx_byte.next = self.r_data.q.val().get_bits::<8>(24);
        } else if self.idx.q.val() == 2 {
            self.tx_byte.next = self.r_data.q.val().get_bits::<8>(16);
        } else if self.idx.q.val() == 3 {
            self.tx_byte.next = self.r_data.q.val().get_bits::<8>(8);
        } else if self.idx.q.val() == 4 {
            self.tx_byte.next = self.r_data.q.val().get_bits::<8>(0);
        } else if self.idx.q.val() == 5 {
            self.tx_byte.next = self.r_lat.q.val();
        }
        self.tx_start_o.next = false;
        if self.sending.q.val() & !self.tx_busy_i.val() {
            self.tx_start_o.next = true;
            self.r_sum.d.next = self.r_sum.q.val() + self.tx_byte.val();
            self.idx.d.next = self.idx.q.val() + 1;
            if self.idx.q.val() == 6 {
                self.idx.d.next = 0.into();
                self.sending.d.next = false;
            }
        }
        if self.go.val() & !self.sending.q.val() {
            self.sending.d.next = true;
            self.idx.d.next = 0.into();
            self.r_status.d.next = self.go_status.val();
            self.r_data.d.next = self.go_data.val();
            self.r_lat.d.next = self.go_lat.val();
            self.r_sum.d.next = 0.into();
        }

        if self.rst.val() {
            self.state.d.next = BridgeState::Idle;
            self.pending.d.next = false;
            self.count.d.next = 0.into();
            self.quiet.d.next = 0.into();
            self.lat.d.next = 0.into();
            self.acc_rst.d.next = true;
            self.acc_av.d.next = false;
            self.hit.d.next = false;
            self.err.d.next = false;
            self.sending.d.next = false;
            self.idx.d.next = 0.into();
        }
        self.tx_data_o.next = self.tx_byte.val();
        self.acc_rst_o.next = self.acc_rst.q.val();
        self.acc_av_o.next = self.acc_av.q.val();
        self.acc_data_o.next = self.acc_word.q.val();
        self.busy_o.next = (self.state.q.val() != BridgeState::Idle) | self.sending.q.val();
        self.hit_o.next = self.hit.q.val();
        self.err_o.next = self.err.q.val();
    }
}
