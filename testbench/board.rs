//! The board: the UART (loopback fixture) and the board top natively and
//! as emitted Verilog, event for event; the host driver against the
//! golden model through a simulated serial line (bit-accurate UART frames
//! at the simulated baud into the board top under Verilator); bad frames,
//! a break mid-frame, the host's errors; the uart-sim render.

mod common;

use raytri::golden::{cycle, model};
use raytri::host::uart::{self, Decoded, Decoder, Segment};
use raytri::rtl::board::{self, BoardTop, LinkConfig, UartLoopback};
use raytri::sim::uart_line::{self, Event, Native, PinDut};
use raytri::sim::verilog::Simulator;
use rand::{Rng, SeedableRng};

/// The simulations' link: 12 clocks per bit (1 Mbaud at 12 MHz).
const CPB: u32 = 12;

fn work(name: &str) -> std::path::PathBuf {
    raytri::sim::verilog::target_dir().join("board-tests").join(format!("{name}-{}", std::process::id()))
}

fn play(dut: &mut dyn PinDut, segs: &[Segment]) -> Vec<Event> {
    let mut ev = Vec::new();
    dut.drive(segs, &mut ev).unwrap_or_else(|e| panic!("{}: {e:#}", dut.name()));
    ev
}

fn decode(events: &[Event], end: u64) -> Vec<Decoded> {
    let mut d = Decoder::new(CPB as u64, true);
    for e in events {
        d.change(e.cycle, e.tx);
    }
    d.advance(end);
    let mut out = Vec::new();
    d.decode(&mut out);
    out
}

/// Bytes with random gaps, a byte sent 4 % slow, a byte with a low stop
/// bit, a glitch shorter than half a bit, and more bytes after them.
fn loopback_stimulus(seed: u64) -> (Vec<Segment>, Vec<u8>) {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let cpb = CPB as u64;
    let mut s = Vec::new();
    let mut sent = Vec::new();
    uart::push(&mut s, true, 40);
    let mut bytes: Vec<u8> = vec![0x00, 0xFF, 0x55, 0xAA, 0x01, 0x80];
    bytes.extend((0..20).map(|_| rng.gen::<u8>()));
    for b in &bytes {
        uart::encode(*b, cpb, &mut s);
        uart::push(&mut s, true, rng.gen_range(2..3 * cpb));
        sent.push(*b);
    }
    // 4 % slow: 12.5 cycles a bit, as alternating 12 and 13.
    let slow = 0x3Cu8;
    let levels = std::iter::once(false).chain((0..8).map(|i| slow >> i & 1 == 1)).chain(std::iter::once(true));
    for (i, l) in levels.enumerate() {
        uart::push(&mut s, l, cpb + (i as u64 % 2));
    }
    sent.push(slow);
    uart::push(&mut s, true, 3 * cpb);
    // A glitch: low for less than half a bit.
    uart::push(&mut s, false, cpb / 2 - 2);
    uart::push(&mut s, true, 3 * cpb);
    // A frame with a low stop bit (then the line high again).
    uart::push(&mut s, false, 10 * cpb);
    uart::push(&mut s, true, 3 * cpb);
    for b in [0x42u8, 0x24] {
        uart::encode(b, cpb, &mut s);
        uart::push(&mut s, true, 2 * cpb);
        sent.push(b);
    }
    uart::push(&mut s, true, 20 * cpb);
    (s, sent)
}

#[test]
fn uart_loopback_echoes_every_byte_and_flags_a_framing_error() {
    let (segs, sent) = loopback_stimulus(1);
    let mut dut = Native::new(UartLoopback::new(CPB));
    let ev = play(&mut dut, &segs);
    let end = dut.now().cycle;
    let echoed: Vec<Decoded> = decode(&ev, end);
    let expect: Vec<Decoded> = sent.iter().map(|&b| Decoded::Byte(b)).collect();
    assert_eq!(echoed, expect, "the echo differs from the bytes sent");
    let leds = dut.now().leds;
    assert_eq!(leds & 0x7F, sent.len() as u8, "leds[6:0] count the bytes received");
    assert_eq!(leds & 0x80, 0x80, "leds[7]: the framing error was seen");
    println!("uart loopback (native, {CPB} clocks per bit): {} bytes echoed, 1 framing error, 1 glitch ignored, {end} cycles", sent.len());
}

#[test]
fn uart_loopback_verilog_equals_native_event_for_event() {
    let (segs, _) = loopback_stimulus(2);
    let mut native = Native::new(UartLoopback::new(CPB));
    let want = play(&mut native, &segs);
    assert!(want.len() > 100, "the stimulus should make the outputs move");
    for sim in Simulator::ALL {
        if !common::tool_present(sim.name(), raytri::sim::verilog::require(sim)) {
            continue;
        }
        let bench = uart_line::loopback_bench(CPB, false);
        let mut v = uart_line::Verilog::start(sim, &bench, &work("loopback"), None).unwrap_or_else(|e| panic!("{e:#}"));
        let got = play(&mut v, &segs);
        assert_eq!(v.now().cycle, native.now().cycle);
        if let Some(i) = (0..want.len().max(got.len())).find(|&i| want.get(i) != got.get(i)) {
            panic!("uart loopback: {} differs from native at event {i}: native {:?}, {} {:?}", sim.name(), want.get(i), sim.name(), got.get(i));
        }
        println!("uart loopback: {} = native, {} events over {} cycles", sim.name(), got.len(), v.now().cycle);
    }
}
