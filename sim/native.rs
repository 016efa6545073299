//! Native cycle-accurate simulation of Rust-HDL blocks.
//!
//! [`Clocked`] owns a block, drives its clock and settles its logic after
//! every edge (Rust-HDL evaluates a design by running every block's
//! `update` until no signal changes). One call of [`Clocked::cycle`] is one
//! clock cycle: the inputs the caller set are seen at the rising edge that
//! ends it. Optionally every signal is traced to a VCD file.
use rust_hdl::core::vcd_probe::VCDProbe;
use rust_hdl::prelude::*;
use std::io::Write;

/// Blocks with a clock input the driver can toggle.
pub trait ClockedBlock: Block {
    fn clock(&mut self) -> &mut Signal<In, Clock>;
}

/// Half a clock period in the VCD time base (picoseconds): 10 ns cycles.
const HALF_PERIOD_PS: u64 = 5_000;
/// Settling iterations before the design is declared not to converge.
const MAX_SETTLE: usize = 1000;

pub struct Clocked<B: ClockedBlock> {
    pub uut: B,
    cycle: u64,
    vcd: Option<VCDProbe<Box<dyn Write>>>,
}

impl<B: ClockedBlock> Clocked<B> {
    /// Connects `uut`, checks its structure, and settles it with the clock low.
    pub fn new(mut uut: B) -> Self {
        uut.connect_all();
        check_all(&uut).expect("Rust-HDL structural check failed");
        let mut s = Clocked { uut, cycle: 0, vcd: None };
        s.uut.clock().next = Clock { clk: false };
        s.settle();
        s
    }

    /// Starts tracing every signal to `writer` in VCD format.
    pub fn trace_to(&mut self, writer: Box<dyn Write>) {
        let probe = write_vcd_header(writer, &self.uut);
        let probe = write_vcd_dump(probe, &self.uut);
        self.vcd = Some(probe);
    }

    /// Stops tracing and flushes the VCD writer.
    pub fn finish_trace(&mut self) {
        self.vcd = None;
    }

    /// Cycles simulated so far.
    pub fn cycles(&self) -> u64 {
        self.cycle
    }

    /// Propagates the inputs the caller set through the combinational logic.
    pub fn settle(&mut self) {
        for _ in 0..MAX_SETTLE {
            self.uut.update_all();
            if !self.uut.has_changed() {
                return;
            }
        }
        panic!("design did not settle within {MAX_SETTLE} iterations (combinational loop?)");
    }

    /// Ends the current cycle: settles the inputs, then a rising clock edge
    /// and its settling. Registered outputs then show the next cycle. The
    /// falling edge is applied here too but settles together with the next
    /// cycle's inputs (nothing in these designs acts on it), which saves a
    /// third of the work.
    pub fn cycle(&mut self) {
        self.settle();
        self.trace(2 * self.cycle * HALF_PERIOD_PS);
        self.uut.clock().next = Clock { clk: true };
        self.settle();
        self.trace((2 * self.cycle + 1) * HALF_PERIOD_PS);
        self.uut.clock().next = Clock { clk: false };
        self.cycle += 1;
    }

    fn trace(&mut self, t: u64) {
        if let Some(mut probe) = self.vcd.take() {
            probe.timestamp(t).expect("VCD write failed");
            self.vcd = Some(write_vcd_change(probe, &self.uut));
        }
    }
}

impl ClockedBlock for crate::rtl::fpu::Fpu {
    fn clock(&mut self) -> &mut Signal<In, Clock> {
        &mut self.clk
    }
}

impl ClockedBlock for crate::rtl::accel::RayTriangleIntersection {
    fn clock(&mut self) -> &mut Signal<In, Clock> {
        &mut self.clk
    }
}
