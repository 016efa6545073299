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
    /// An input other than the clock was given a new value (`next`) that
    /// the design has not seen yet.
    fn inputs_changed(&self) -> bool;
}

/// `next` differs from the value the design sees, for each input signal.
macro_rules! any_input_changed {
    ($self: ident, $($port: ident),+) => {
        $($self.$port.next != $self.$port.val())||+
    };
}

/// Half a clock period in the VCD time base (picoseconds): 10 ns cycles
/// (the native model's VCDs and the Verilated model's).
pub const HALF_PERIOD_PS: u64 = 5_000;
/// Settling iterations before the design is declared not to converge.
const MAX_SETTLE: usize = 1000;

/// Settles a block (combinational, or clocked with its clock held): passes
/// over its hierarchy until no signal changes. Returns the passes; panics if
/// it does not converge.
pub fn settle<B: Block>(uut: &mut B) -> u64 {
    for k in 1..=MAX_SETTLE {
        uut.update_all();
        if !uut.has_changed() {
            return k as u64;
        }
    }
    panic!("design did not settle within {MAX_SETTLE} iterations (combinational loop?)");
}

pub struct Clocked<B: ClockedBlock> {
    pub uut: B,
    cycle: u64,
    passes: u64,
    /// The last settle converged and the clock has not moved since.
    settled: bool,
    vcd: Option<VCDProbe<Box<dyn Write>>>,
}

impl<B: ClockedBlock> Clocked<B> {
    /// Connects `uut`, checks its structure, and settles it with the clock low.
    pub fn new(mut uut: B) -> Self {
        uut.connect_all();
        check_all(&uut).expect("Rust-HDL structural check failed");
        let mut s = Clocked { uut, cycle: 0, passes: 0, settled: false, vcd: None };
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

    /// Passes over the whole hierarchy (`update_all`) so far: the cost of
    /// the simulation.
    pub fn passes(&self) -> u64 {
        self.passes
    }

    /// Propagates the inputs the caller set through the combinational logic.
    /// Free when the design is settled and no input changed.
    pub fn settle(&mut self) {
        if self.settled && !self.uut.inputs_changed() {
            return;
        }
        self.passes += settle(&mut self.uut);
        self.settled = true;
    }

    /// Ends the current cycle: settles the inputs the caller set, then
    /// applies a rising clock edge and settles it. Registered outputs then
    /// show the next cycle.
    ///
    /// The falling edge costs nothing when not tracing: the clock input is
    /// raised for one settling pass and lowered again, so the rising edge
    /// travels down the hierarchy (Rust-HDL hands a clock on one level per
    /// pass) with the falling edge one pass behind it. Every flip-flop still
    /// sees one rising edge, in the same pass as with a full half period
    /// (nothing in these designs acts on a falling edge or reads a clock as
    /// data), and the design ends the cycle settled with the clock low. A
    /// separate falling edge would cost a quarter of the passes of a cycle.
    /// When tracing, the clock stays high until the next cycle's inputs, so
    /// the VCD shows a clock of 10 ns period.
    pub fn cycle(&mut self) {
        self.settle();
        self.settled = false;
        if self.vcd.is_some() {
            self.trace(2 * self.cycle * HALF_PERIOD_PS);
            self.uut.clock().next = Clock { clk: true };
            self.settle();
            self.trace((2 * self.cycle + 1) * HALF_PERIOD_PS);
            // Settled together with the next cycle's inputs.
            self.uut.clock().next = Clock { clk: false };
            self.settled = false;
        } else {
            self.uut.clock().next = Clock { clk: true };
            self.pass();
            self.uut.clock().next = Clock { clk: false };
            self.settle();
        }
        self.cycle += 1;
    }

    /// One pass over the hierarchy; true if a signal changed.
    fn pass(&mut self) -> bool {
        self.passes += 1;
        self.uut.update_all();
        self.uut.has_changed()
    }

    fn trace(&mut self, t: u64) {
        if let Some(mut probe) = self.vcd.take() {
            probe.timestamp(t).expect("VCD write failed");
            self.vcd = Some(write_vcd_change(probe, &self.uut));
        }
    }
}

impl ClockedBlock for raytri_rtl::fpu::Fpu {
    fn clock(&mut self) -> &mut Signal<In, Clock> {
        &mut self.clk
    }
    fn inputs_changed(&self) -> bool {
        any_input_changed!(self, rst, start_i, op_i, a_i, b_i)
    }
}

impl ClockedBlock for raytri_rtl::fpu::divide::Divider {
    fn clock(&mut self) -> &mut Signal<In, Clock> {
        &mut self.clk
    }
    fn inputs_changed(&self) -> bool {
        any_input_changed!(self, rst, start_i, sign_i, exp_i, sp_i, sp_bits_i, sp_flags_i)
            || if self.preloads() {
                any_input_changed!(self, load_i, a_load_i, b_load_i)
            } else {
                any_input_changed!(self, a_sig_i, b_sig_i)
            }
    }
}

impl ClockedBlock for raytri_rtl::accel::RayTriangleIntersection {
    fn clock(&mut self) -> &mut Signal<In, Clock> {
        &mut self.clk
    }
    fn inputs_changed(&self) -> bool {
        any_input_changed!(self, rst, data_av_i, data_i)
    }
}

impl<const TD: usize> ClockedBlock for raytri_rtl::accel::RayTriangleStream<TD> {
    fn clock(&mut self) -> &mut Signal<In, Clock> {
        &mut self.clk
    }
    fn inputs_changed(&self) -> bool {
        raytri_rtl::accel::StreamPorts::inputs_changed(self)
    }
}
