//! `BoardTop` — the accelerator on the Lattice iCE40-HX8K Breakout Board
//! (Verilog module `raytri_hx8k`): the unchanged `ray_triangle_intersection`
//! behind a UART bridge on the FT2232H's second channel.
//!
//! Ports (pins in `rtl/board/hx8k-breakout.pcf`): `clk` (the 12 MHz
//! oscillator, J3) in; `uart_rx` (B10, from the FT2232H's channel B TXD)
//! in; `uart_tx` (B12, to its RXD) out; `leds[7:0]` (D2‥D9) out.
//!
//! Clock: the design runs on the 12 MHz oscillator directly — the
//! accelerator closes timing well above it (`raytri bitstream` checks), so
//! no PLL is needed, and the simulation of this block is the whole board
//! circuit with nothing bypassed.
//!
//! Reset: there is no reset pin. A power-on counter holds everything in
//! reset for the first 15 cycles after configuration (iCE40 flip-flops
//! power up at 0), and a break on the line — `uart_rx` low for
//! `break_cycles` (32 bit times) — holds it in reset until the line goes
//! high again. The host sends a break to start from a known state.
//!
//! The line goes through a two-flip-flop synchroniser (kept inverted, so
//! that the power-up 0 is an idle line), then to `UartRx`; the bridge
//! (`bridge.rs`, which defines the framing) feeds the accelerator and
//! `UartTx`.
//!
//! LEDs: `leds[0]` alive (blinks, 2^24 cycles a period: 1.4 s), `leds[1]`
//! busy (a frame, computation, reply or post-error quiet period in
//! progress), `leds[2]` the last result was a hit, `leds[3]` error (from a
//! refused frame until the next result), `leds[4]` in reset (power-on or
//! break), `leds[7:5]` off.
use super::bridge::Bridge;
use super::link::LinkConfig;
use super::uart_rx::UartRx;
use super::uart_tx::UartTx;
use crate::accel::RayTriangleIntersection;
use crate::prelude::*;

/// The Verilog module name of the board top.
pub const MODULE: &str = "raytri_hx8k";

#[derive(LogicBlock)]
pub struct BoardTop {
    pub clk: Signal<In, Clock>,
    pub uart_rx: Signal<In, Bit>,
    pub uart_tx: Signal<Out, Bit>,
    pub leds: Signal<Out, Bits<8>>,
    pub rx: UartRx,
    pub tx: UartTx,
    pub bridge: Bridge,
    pub accel: RayTriangleIntersection,
    /// `break_cycles`.
    brk_len: Constant<Bits<24>>,
    /// Synchroniser, holding the inverted line (power-up 0 = idle high).
    rx_n1: DFF<Bit>,
    rx_n2: DFF<Bit>,
    /// Power-on reset counter: 0‥15, reset while below 15.
    por: DFF<Bits<4>>,
    /// Cycles the line has been low, saturating at `break_cycles`.
    brk: DFF<Bits<24>>,
    heartbeat: DFF<Bits<24>>,
    rst: Signal<Local, Bit>,
}

impl BoardTop {
    pub fn new(link: &LinkConfig) -> Self {
        assert!(link.break_cycles > 0 && link.break_cycles < 1 << 24, "break {} cycles", link.break_cycles);
        Self {
            clk: Default::default(),
            uart_rx: Default::default(),
            uart_tx: Default::default(),
            leds: Default::default(),
            rx: UartRx::new(link.clocks_per_bit),
            tx: UartTx::new(link.clocks_per_bit),
            bridge: Bridge::new(link),
            accel: Default::default(),
            brk_len: Constant::new((link.break_cycles as u64).into()),
            rx_n1: Default::default(),
            rx_n2: Default::default(),
            por: Default::default(),
            brk: Default::default(),
            heartbeat: Default::default(),
            rst: Default::default(),
        }
    }
}

impl Logic for BoardTop {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clk, rx_n1, rx_n2, por, brk, heartbeat);
        self.rx.clk.next = self.clk.val();
        self.tx.clk.next = self.clk.val();
        self.bridge.clk.next = self.clk.val();
        self.accel.clk.next = self.clk.val();
        self.rx_n1.d.next = !self.uart_rx.val();
        self.rx_n2.d.next = self.rx_n1.q.val();
        self.heartbeat.d.next = self.heartbeat.q.val() + 1;
        if self.por.q.val() != 15 {
            self.por.d.next = self.por.q.val() + 1;
        }
        self.brk.d.next = 0.into();
        if self.rx_n2.q.val() {
            self.brk.d.next = self.brk.q.val();
            if self.brk.q.val() != self.brk_len.val() {
                self.brk.d.next = self.brk.q.val() + 1;
            }
        }
        self.rst.next = (self.por.q.val() != 15) | (self.brk.q.val() == self.brk_len.val());

        self.rx.rst.next = self.rst.val();
        self.rx.rx_i.next = !self.rx_n2.q.val();
        self.tx.rst.next = self.rst.val();
        self.bridge.rst.next = self.rst.val();
        self.bridge.rx_data_i.next = self.rx.data_o.val();
        self.bridge.rx_valid_i.next = self.rx.valid_o.val();
        self.bridge.rx_err_i.next = self.rx.frame_err_o.val();
        self.tx.data_i.next = self.bridge.tx_data_o.val();
        self.tx.start_i.next = self.bridge.tx_start_o.val();
        self.bridge.tx_busy_i.next = self.tx.busy_o.val();
        self.accel.rst.next = self.rst.val() | self.bridge.acc_rst_o.val();
        self.accel.data_av_i.next = self.bridge.acc_av_o.val();
        self.accel.data_i.next = self.bridge.acc_data_o.val();
        self.bridge.acc_done_i.next = self.accel.done_o.val();
        self.bridge.acc_collision_i.next = self.accel.collision_o.val();
        self.bridge.acc_data_i.next = self.accel.data_o.val();

        self.uart_tx.next = self.tx.tx_o.val();
        self.leds.next = 0.into();
        if self.heartbeat.q.val().get_bit(23) {
            self.leds.next = 0x01.into();
        }
        if self.bridge.busy_o.val() {
            self.leds.next = self.leds.val() | 0x02;
        }
        if self.bridge.hit_o.val() {
            self.leds.next = self.leds.val() | 0x04;
        }
        if self.bridge.err_o.val() {
            self.leds.next = self.leds.val() | 0x08;
        }
        if self.rst.val() {
            self.leds.next = self.leds.val() | 0x10;
        }
    }
}
