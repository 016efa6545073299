//! `UartTx` — UART transmitter: 8N1 (a low start bit, 8 data bits LSB
//! first, a high stop bit), `clocks_per_bit` clock cycles per bit.
//!
//! Ports: `clk`, `rst` (synchronous, active high) in; `data_i[7:0]`,
//! `start_i` in; `busy_o`, `tx_o` (the line, registered; idle high) out.
//!
//! Usage: when `busy_o` is low, raise `start_i` for one cycle with the byte
//! on `data_i` (sampled in that cycle); `busy_o` is high from the next cycle
//! until the stop bit has lasted its full `clocks_per_bit` cycles, and
//! `start_i` is ignored meanwhile. A byte started in cycle `c` puts its
//! start bit on `tx_o` from cycle `c + 1`, each bit for exactly
//! `clocks_per_bit` cycles; the next byte may start in the cycle `busy_o`
//! is low again, so the stop bit of back-to-back bytes lasts one cycle
//! longer than the others. `rst` returns the line to idle
//! (high) in the next cycle, cutting a byte short.
use crate::prelude::*;

#[derive(LogicBlock)]
pub struct UartTx {
    pub clk: Signal<In, Clock>,
    pub rst: Signal<In, Bit>,
    pub data_i: Signal<In, Bits<8>>,
    /// Start sending `data_i` (ignored while `busy_o`).
    pub start_i: Signal<In, Bit>,
    /// A byte is being sent.
    pub busy_o: Signal<Out, Bit>,
    /// The line.
    pub tx_o: Signal<Out, Bit>,
    /// `clocks_per_bit - 1`.
    last: Constant<Bits<16>>,
    /// Sending (invariant: `nbit` and `count` are 0 when not).
    busy: DFF<Bit>,
    /// Cycles into the current bit: 0‥clocks_per_bit-1.
    count: DFF<Bits<16>>,
    /// Bits of the frame sent so far: 0‥9.
    nbit: DFF<Bits<4>>,
    /// The frame still to send, bit 0 on the line: {stop, data, start}
    /// shifted right once per bit.
    frame: DFF<Bits<10>>,
    /// The line, inverted so that the flip-flop's power-up 0 is idle.
    tx_n: DFF<Bit>,
}

impl UartTx {
    pub fn new(clocks_per_bit: u32) -> Self {
        assert!((2..1 << 16).contains(&clocks_per_bit), "clocks per bit {clocks_per_bit} not in 2..65536");
        Self {
            clk: Default::default(),
            rst: Default::default(),
            data_i: Default::default(),
            start_i: Default::default(),
            busy_o: Default::default(),
            tx_o: Default::default(),
            last: Constant::new(((clocks_per_bit - 1) as u64).into()),
            busy: Default::default(),
            count: Default::default(),
            nbit: Default::default(),
            frame: Default::default(),
            tx_n: Default::default(),
        }
    }
}

impl Logic for UartTx {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, busy, count, nbit, frame, tx_n);
        if self.busy.q.val() {
            self.count.d.next = self.count.q.val() + 1;
            if self.count.q.val() == self.last.val() {
                self.count.d.next = 0.into();
                self.nbit.d.next = self.nbit.q.val() + 1;
                self.frame.d.next = self.frame.q.val() >> 1;
                self.tx_n.d.next = !self.frame.q.val().get_bit(1);
                if self.nbit.q.val() == 9 {
                    self.nbit.d.next = 0.into();
                    self.busy.d.next = false;
                    self.tx_n.d.next = false;
                }
            }
        } else if self.start_i.val() {
            // {stop = 1, data, start = 0}
            self.frame.d.next = (bit_cast::<10, 8>(self.data_i.val()) << 1) | 0x200;
            self.busy.d.next = true;
            self.count.d.next = 0.into();
            self.nbit.d.next = 0.into();
            self.tx_n.d.next = true;
        }
        if self.rst.val() {
            self.busy.d.next = false;
            self.count.d.next = 0.into();
            self.nbit.d.next = 0.into();
            self.tx_n.d.next = false;
        }
        self.busy_o.next = self.busy.q.val();
        self.tx_o.next = !self.tx_n.q.val();
    }
}
