//! `UartLoopback` — the UART alone behind the board's pins (`clk`,
//! `uart_rx`, `uart_tx`, `leds[7:0]`): a test fixture for the receiver and
//! transmitter, cross-simulated against its emitted Verilog with the same
//! line driver as the board top (`sim/uart_line.rs`).
//!
//! Every byte received is sent back; `leds[6:0]` count the bytes received
//! (modulo 128) and `leds[7]` is set by the first framing error. The line
//! goes through the same inverted two-flip-flop synchroniser as in
//! `BoardTop`; a byte received while the previous echo is still being sent
//! is not echoed (the count still shows it).
use super::uart_rx::UartRx;
use super::uart_tx::UartTx;
use crate::prelude::*;

#[derive(LogicBlock)]
pub struct UartLoopback {
    pub clk: Signal<In, Clock>,
    pub uart_rx: Signal<In, Bit>,
    pub uart_tx: Signal<Out, Bit>,
    pub leds: Signal<Out, Bits<8>>,
    pub rx: UartRx,
    pub tx: UartTx,
    rx_n1: DFF<Bit>,
    rx_n2: DFF<Bit>,
    count: DFF<Bits<7>>,
    frame_err: DFF<Bit>,
}

impl UartLoopback {
    pub fn new(clocks_per_bit: u32) -> Self {
        Self {
            clk: Default::default(),
            uart_rx: Default::default(),
            uart_tx: Default::default(),
            leds: Default::default(),
            rx: UartRx::new(clocks_per_bit),
            tx: UartTx::new(clocks_per_bit),
            rx_n1: Default::default(),
            rx_n2: Default::default(),
            count: Default::default(),
            frame_err: Default::default(),
        }
    }
}

impl Logic for UartLoopback {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, rx_n1, rx_n2, count, frame_err);
        self.rx.clk.next = self.clk.val();
        self.tx.clk.next = self.clk.val();
        self.rx_n1.d.next = !self.uart_rx.val();
        self.rx_n2.d.next = self.rx_n1.q.val();
        self.rx.rst.next = false;
        self.tx.rst.next = false;
        self.rx.rx_i.next = !self.rx_n2.q.val();
        self.tx.data_i.next = self.rx.data_o.val();
        self.tx.start_i.next = self.rx.valid_o.val() & !self.tx.busy_o.val();
        if self.rx.valid_o.val() {
            self.count.d.next = self.count.q.val() + 1;
        }
        if self.rx.frame_err_o.val() {
            self.frame_err.d.next = true;
        }
        self.uart_tx.next = self.tx.tx_o.val();
        self.leds.next = bit_cast::<8, 7>(self.count.q.val());
        if self.frame_err.q.val() {
            self.leds.next = bit_cast::<8, 7>(self.count.q.val()) | 0x80;
        }
    }
}
