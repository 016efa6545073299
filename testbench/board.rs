//! The board: the UART (loopback fixture) and the board top natively and
//! as emitted Verilog, event for event; the host driver against the
//! golden model through a simulated serial line (bit-accurate UART frames
//! at the simulated baud into the board top under Verilator); bad frames,
//! a break mid-frame, the host's errors; the uart-sim render; the bitstreams
//! (the ULX3S's in `board/ulx3s.rs`). The fixtures these tests share:
//! `board/fixtures.rs`.

mod common;
#[path = "board/fixtures.rs"]
mod fixtures;
#[path = "board/ulx3s.rs"]
mod ulx3s;

use fixtures::*;
use raytri_golden::model;
use raytri_sim::host::uart::{self, Decoded};
use raytri_rtl::board::{self, BoardTop, UartLoopback};
use raytri_sim::uart_line::{self, Native, PinDut};
use raytri_sim::verilog::Simulator;
use rand::{Rng, SeedableRng};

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
        if !common::tool_present(sim.name(), raytri_sim::verilog::require(sim)) {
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

// ---------------------------------------------------------------------------
// The board top
// ---------------------------------------------------------------------------

use raytri_sim::host::driver::Driver;
use raytri_sim::host::frame::{self, Reply};
use raytri_sim::host::line::SerialLine;
use raytri_spec::Request;
use std::time::{Duration, Instant};

/// The board top's emitted Verilog under Verilator equals its native
/// model event for event, through good frames, a bad checksum, a short
/// frame (time-out), a bad sync byte, a framing error and a break; and
/// the native replies decode to the golden answers.
#[test]
fn board_top_verilog_equals_native_event_for_event() {
    let l = link();
    let reqs = two_requests();
    let quiet = l.timeout_cycles as u64 + 50;
    let mut s = Vec::new();
    uart::push(&mut s, true, 40);
    bytes(&mut s, &frame::encode(&reqs[0]));
    bytes(&mut s, &frame::encode(&reqs[1]));
    uart::push(&mut s, true, 100 * CPB as u64);
    let mut bad = frame::encode(&reqs[0]);
    bad[61] ^= 0x01;
    bytes(&mut s, &bad);
    uart::push(&mut s, true, quiet);
    bytes(&mut s, &frame::encode(&reqs[1])[..9]);
    uart::push(&mut s, true, l.timeout_cycles as u64 + quiet);
    bytes(&mut s, &[0x00]);
    uart::push(&mut s, true, quiet);
    bytes(&mut s, &frame::encode(&reqs[0])[..5]);
    uart::push(&mut s, false, 10 * CPB as u64);
    uart::push(&mut s, true, quiet);
    uart::push(&mut s, false, 2 * l.break_cycles as u64);
    uart::push(&mut s, true, 100);
    bytes(&mut s, &frame::encode(&reqs[0]));
    uart::push(&mut s, true, 100 * CPB as u64);

    let t = Instant::now();
    let mut native = Native::new(BoardTop::new(&l));
    let want = play(&mut native, &s);
    let end = native.now().cycle;
    let native_s = t.elapsed().as_secs_f64();
    let replies: Vec<u8> = decode(&want, end)
        .into_iter()
        .map(|d| match d {
            Decoded::Byte(b) => b,
            other => panic!("native uart_tx: {other:?}"),
        })
        .collect();
    let reply = |c: &[u8]| frame::decode(c.try_into().expect("7 bytes")).unwrap_or_else(|e| panic!("{e:#}"));
    let ans = |q: &Request| {
        let g = model::intersect_words(q);
        Reply::Answer { collision: g.collision(), data: g.data_o, latency: raytri_rtl::accel::latency(&raytri_spec::config::DEFAULT, g.exit) as u8 }
    };
    let refused = |code, received| Reply::Refused { code, received };
    let expect = [
        ans(&reqs[0]),
        ans(&reqs[1]),
        refused(frame::ERR_CHECKSUM, 62),
        refused(frame::ERR_TIMEOUT, 9),
        refused(frame::ERR_SYNC, 0),
        refused(frame::ERR_FRAMING, 5),
    ];
    let n = frame::REPLY_BYTES;
    assert!(replies.len() > (expect.len() + 1) * n, "too few reply bytes: {replies:02x?}");
    let r: Vec<Reply> = replies[..expect.len() * n].chunks(n).map(reply).collect();
    assert_eq!(r, expect, "native replies");
    // The break's first zero byte is a framing error; the reset the break
    // makes cuts its reply short. Then the frame after the break.
    let cut = &replies[expect.len() * n..replies.len() - n];
    assert!(!cut.is_empty() && cut.len() < n && cut[0] == frame::STATUS_ERROR, "the cut reply: {cut:02x?}");
    assert_eq!(reply(&replies[replies.len() - n..]), ans(&reqs[0]), "the frame after the break");
    let r = replies.len() / n;

    if common::tool_present("verilator", raytri_sim::verilog::require(Simulator::Verilator)) {
        let bench = uart_line::board_bench(&l, false);
        let mut v = uart_line::Verilog::start(Simulator::Verilator, &bench, &work("board-x"), None).unwrap_or_else(|e| panic!("{e:#}"));
        let got = play(&mut v, &s);
        if let Some(i) = (0..want.len().max(got.len())).find(|&i| want.get(i) != got.get(i)) {
            panic!("board top: verilator differs from native at event {i}: native {:?}, verilator {:?}", want.get(i), got.get(i));
        }
        assert_eq!(v.now().cycle, end);
        println!(
            "board top: verilator = native, {} events over {end} cycles ({} replies; native {native_s:.1} s)",
            got.len(),
            r
        );
    }
}

/// Random tests of every category through the host driver, the simulated
/// line and the board top under Verilator: every answer equals the golden
/// model's, latency included; no retry.
#[test]
fn uart_sim_answers_equal_the_golden_model() {
    let Some(line) = verilator_line("golden") else { return };
    let mut d = Driver::new(line, Duration::ZERO);
    let reqs = requests(150, 12);
    let t = Instant::now();
    let got = d.run(&reqs).unwrap_or_else(|e| panic!("{e:#}"));
    let wall = t.elapsed().as_secs_f64();
    let exits = check_answers(&reqs, &got);
    assert_eq!(d.stats.retries, 0, "no retry on a clean line: {:?}", d.stats.problems);
    let line_s = d.stats.line_time.as_secs_f64();
    let rate = reqs.len() as f64 / line_s;
    let limit = d.line.baud() / (frame::REQUEST_BYTES as f64 * 10.0);
    assert!(rate > 0.9 * limit && rate <= limit * 1.001, "{rate:.0} tests/s against a link limit of {limit:.0}");
    println!(
        "uart-sim: {} tests = golden (exits parallel/u/v/t/hit {exits:?}), {} cycles = {:.2} ms simulated: {rate:.0} tests/s \
         at {:.0} baud (link limit {limit:.0}); {wall:.1} s wall",
        reqs.len(),
        d.line.cycles(),
        line_s * 1e3,
        d.line.baud()
    );
}

#[test]
fn bad_frames_get_one_error_reply_and_the_next_good_frame_works() {
    let Some(line) = verilator_line("bad") else { return };
    let mut d = Driver::new(line, Duration::ZERO);
    let good = frame::encode(&two_requests()[0]);
    // Not a sync byte.
    d.line.send(&[0x5A]).unwrap();
    refused_then_recovers(&mut d, "a bad sync byte", Reply::Refused { code: frame::ERR_SYNC, received: 0 });
    // A framing error after 10 payload bytes: the byte's stop bit is low.
    d.line.send(&good[..11]).unwrap();
    let mut s = Vec::new();
    uart::push(&mut s, false, 10 * CPB as u64);
    uart::push(&mut s, true, CPB as u64);
    d.line.send_levels(&s);
    refused_then_recovers(&mut d, "a framing error", Reply::Refused { code: frame::ERR_FRAMING, received: 11 });
    // A short frame: 31 bytes, then nothing.
    d.line.send(&good[..31]).unwrap();
    refused_then_recovers(&mut d, "a short frame", Reply::Refused { code: frame::ERR_TIMEOUT, received: 31 });
    // A wrong checksum.
    let mut bad = good;
    bad[61] = bad[61].wrapping_add(1);
    d.line.send(&bad).unwrap();
    refused_then_recovers(&mut d, "a bad checksum", Reply::Refused { code: frame::ERR_CHECKSUM, received: 62 });
    // A payload byte flipped (the checksum catches it).
    let mut bad = good;
    bad[20] ^= 0x10;
    d.line.send(&bad).unwrap();
    refused_then_recovers(&mut d, "a flipped payload bit", Reply::Refused { code: frame::ERR_CHECKSUM, received: 62 });
    // Garbage: 300 random bytes, back to back.
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    let mut junk: Vec<u8> = (0..300).map(|_| rng.gen()).collect();
    junk[0] = 0x00;
    d.line.send(&junk).unwrap();
    refused_then_recovers(&mut d, "300 bytes of garbage", Reply::Refused { code: frame::ERR_SYNC, received: 0 });
    // A host at the wrong baud rate: a whole frame at 9 clocks per bit (33 % fast).
    let mut s = Vec::new();
    for &b in &good {
        uart::encode(b, 9, &mut s);
    }
    d.line.send_levels(&s);
    refused_like_then_recovers(&mut d, "a frame at the wrong baud rate", "a sync or framing error", |r| {
        matches!(r, Reply::Refused { code: frame::ERR_SYNC | frame::ERR_FRAMING, .. })
    });
}

/// A break in the middle of a frame resets the board (the LED shows it);
/// the half-loaded accelerator starts over, and the next frame works.
#[test]
fn a_break_mid_frame_resets_the_board_and_the_next_frame_works() {
    let Some(line) = verilator_line("break") else { return };
    let mut d = Driver::new(line, Duration::ZERO);
    let reqs = two_requests();
    let first = d.run(&reqs[..1]).unwrap_or_else(|e| panic!("{e:#}"));
    check_answers(&reqs[..1], &first);
    assert!(first[0].collision && d.line.leds & 0x04 != 0, "a hit lights the last-hit LED");
    // Half of a frame: SYNC and 7 of the 15 words.
    let f = frame::encode(&reqs[1]);
    d.line.send(&f[..29]).unwrap();
    d.line.flush().unwrap();
    assert!(d.line.leds & 0x02 != 0, "mid-frame, the busy LED is on");
    d.line.leds_seen = 0;
    d.reset().unwrap_or_else(|e| panic!("{e:#}"));
    assert!(d.line.leds_seen & 0x10 != 0, "the break held the board in reset (leds[4])");
    assert!(d.line.leds & 0x12 == 0, "after the break: not in reset, not busy (leds {:08b})", d.line.leds);
    let got = d.run(&reqs).unwrap_or_else(|e| panic!("after the break: {e:#}"));
    check_answers(&reqs, &got);
    assert_eq!(d.stats.retries, 0);
    assert!(!got[1].collision && d.line.leds & 0x04 == 0, "a miss puts the last-hit LED out");
    println!("a break after 29 of 62 bytes: reset seen on leds[4]; the next 2 frames answer right");
}

// ---------------------------------------------------------------------------
// The host's errors
// ---------------------------------------------------------------------------

#[test]
fn the_host_names_a_missing_port_a_time_out_and_garbage() {
    let e = raytri_sim::host::line::PortLine::open("/dev/ttyRAYTRI-missing", 115_200).err().expect("no such port");
    assert!(format!("{e:#}").contains("does not exist"), "{e:#}");

    let mut d = Driver::new(Canned { reply: vec![], at: 0, clock: Duration::ZERO, breaks: 0 }, Duration::from_millis(1));
    let e = d.run(&two_requests()).err().expect("a mute line must fail");
    let msg = format!("{e:#}");
    assert!(msg.contains("time-out") && msg.contains("test 1 of 2"), "{msg}");
    assert_eq!(d.line.breaks, d.retries as usize, "a reset (break) before every retry");

    let junk = b"Hello from another bitstream! ".to_vec();
    let mut d = Driver::new(Canned { reply: junk, at: 0, clock: Duration::ZERO, breaks: 0 }, Duration::from_millis(1));
    let e = d.run(&two_requests()).err().expect("garbage must fail");
    let msg = format!("{e:#}");
    assert!(msg.contains("garbage on the line: reply [48 65 6c 6c 6f 20 66]"), "{msg}");
    assert!(msg.contains("does not go quiet"), "{msg}");
    let mut junk = [0x13u8, 1, 2, 3, 4, 5, 0];
    junk[6] = frame::checksum(&junk[..6]);
    let mut d = Driver::new(Canned { reply: junk.to_vec(), at: 0, clock: Duration::ZERO, breaks: 0 }, Duration::from_millis(1));
    let e = d.run(&two_requests()).err().expect("garbage must fail");
    assert!(format!("{e:#}").contains("not a status ('H', 'M' or 'E')"), "{e:#}");
    println!("missing port, time-out and garbage: clear errors, e.g. {msg:?}");
}

// ---------------------------------------------------------------------------
// Renders through the simulated board, and the command line
// ---------------------------------------------------------------------------

/// `uart-sim` renders the default scene and the cube byte-identical to the
/// golden engine, with the same exits and latencies (measured by the
/// simulated board's bridge).
#[test]
fn uart_sim_renders_the_golden_images() {
    use raytri_sim::host::engines;
    use raytri::render::{scene, trace};
    use raytri_sim::dut::{Backend, OpenDut};
    if !common::tool_present("the uart-sim engine", raytri_sim::verilog::require(Simulator::Verilator)) {
        return;
    }
    let f = engines::UartSim::new(engines::UART_SIM_BAUD).unwrap_or_else(|e| panic!("{e:#}"));
    let settings = trace::Settings { width: 16, height: 12, tile: 8, progress: false, ..trace::Settings::default() };
    for name in ["default", "cube"] {
        let s = scene::load(name, None).unwrap_or_else(|e| panic!("{e:#}"));
        let want = trace::render(&s, &Backend::Golden.opener(), &settings).unwrap_or_else(|e| panic!("{e:#}"));
        let t = Instant::now();
        let got = trace::render(&s, &f, &settings).unwrap_or_else(|e| panic!("{name} on {}: {e:#}", f.name()));
        let secs = t.elapsed().as_secs_f64();
        assert!(want.image == got.image, "{name}: uart-sim gives a different image");
        assert_eq!(want.stats.exits, got.stats.exits, "{name}: exits");
        assert_eq!(want.stats.latency_cycles, got.stats.latency_cycles, "{name}: latencies vs the cycle model");
        assert!(got.stats.total_tests() > 0);
        println!(
            "uart-sim render of {name} 16x12: image identical to golden, {} tests (exits {:?}) in {secs:.1} s",
            got.stats.total_tests(),
            got.stats.exits
        );
    }
}

use common::run_raytri as raytri;

#[test]
fn the_fpga_command_checks_the_simulated_board_and_names_a_missing_port() {
    let dir = work("cli");
    let vec = vector_file(&dir, 12, 5);
    let v = vec.to_str().unwrap();

    let o = raytri(&["fpga", "--port", "/dev/ttyRAYTRI-missing", "--vectors", v]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("does not exist"), "{err}");
    let o = raytri(&["render", "--engine", "fpga", "--width", "4", "--height", "3"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("needs the board's serial port"), "{err}");
    let o = raytri(&["fpga", "--port", "sim", "--baud", "7000000", "--vectors", v]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("too fast"), "{err}");

    if !common::tool_present("raytri fpga --port sim", raytri_sim::verilog::require(Simulator::Verilator)) {
        return;
    }
    let o = raytri(&["fpga", "--port", "sim", "--baud", "1000000", "--vectors", v]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    let out = String::from_utf8_lossy(&o.stdout);
    let golden = raytri(&["golden", "--vectors", v]);
    assert_eq!(out, String::from_utf8_lossy(&golden.stdout), "raytri fpga --port sim prints what raytri golden prints");
    assert!(err.contains("12 = golden, 0 mismatches") && err.contains("link limit: 1613 tests/s"), "{err}");
    println!("{err}");

    // raytri render --engine uart-sim gives the golden engine's bytes.
    let mut pngs = Vec::new();
    for e in ["golden", "uart-sim"] {
        let png = dir.join(format!("default-{e}.png"));
        let o = raytri(&["render", "--scene", "default", "--engine", e, "--width", "16", "--height", "12", "--quiet", "--out", png.to_str().unwrap()]);
        assert!(o.status.success(), "render --engine {e}: {}", String::from_utf8_lossy(&o.stderr));
        pngs.push(std::fs::read(&png).unwrap());
    }
    assert!(pngs[0] == pngs[1], "raytri render --engine uart-sim: not the golden engine's PNG");
}

// ---------------------------------------------------------------------------
// The bitstream
// ---------------------------------------------------------------------------

/// `raytri bitstream`'s flow (one nextpnr run): the bitstream is written,
/// is an iCE40 bitstream, and timing holds at the board's 12 MHz by
/// nextpnr and by icetime; the report carries the figures.
#[test]
fn the_bitstream_is_produced_and_meets_timing() {
    for t in ["yosys", "nextpnr-ice40", "icepack", "icetime"] {
        let probe = raytri_flow::synth::require_tool(t).map(|_| ());
        if !common::tool_present(&format!("raytri bitstream ({t})"), probe) {
            return;
        }
    }
    let out = work("bitstream");
    let progress = raytri_flow::synth::Progress::named(true, "raytri bitstream");
    let t = Instant::now();
    let b = raytri_flow::bitstream::run("hx8k-breakout", board::DEFAULT_BAUD, &out, &progress).unwrap_or_else(|e| panic!("{e:#}"));
    let bin = std::fs::read(out.join("raytri.bin")).expect("DIR/raytri.bin");
    // iCE40 bitstreams start (after 0xFF padding) with the preamble 7EAA997E.
    assert!(bin.windows(4).take(16).any(|w| w == [0x7E, 0xAA, 0x99, 0x7E]), "no iCE40 preamble in raytri.bin");
    let icetime = b.fmax_icetime_mhz.expect("icetime's Fmax on the HX8K");
    assert!(b.fmax_nextpnr_mhz >= 12.0 && icetime >= 12.0, "{b:?}");
    assert!(b.lcs.0 > 5000 && b.lcs.0 <= b.lcs.1, "LCs {:?}: the accelerator alone is ~5900", b.lcs);
    assert_eq!(b.link.clocks_per_bit, 104);
    let md = std::fs::read_to_string(out.join("timing.md")).expect("timing.md");
    assert!(md.contains(&format!("| logic cells | {} / {} |", b.lcs.0, b.lcs.1)), "{md}");
    assert!(md.contains("(met)") && !md.contains("NOT MET"), "{md}");
    let j: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("bitstream.json")).unwrap()).unwrap();
    assert_eq!(j["timing_met"], true);
    // The check that fails a run: figures below the clock.
    let e = raytri_flow::bitstream::check_timing(12.0, 11.9, 40.0).unwrap_err();
    assert!(format!("{e}").contains("timing not met at the board's 12 MHz clock"), "{e}");
    assert!(raytri_flow::bitstream::check_timing(12.0, 40.0, 11.0).is_err());
    println!(
        "bitstream: {} bytes, {} / {} LCs, Fmax nextpnr {:.2} MHz, icetime {:.2} MHz at a 12 MHz clock ({:.0} s)",
        bin.len(),
        b.lcs.0,
        b.lcs.1,
        b.fmax_nextpnr_mhz,
        icetime,
        t.elapsed().as_secs_f64()
    );
}

/// The README's "On the board" figures are the design's constants.
#[test]
fn the_readme_framing_figures_are_the_design_ones() {
    use raytri_rtl::board::bridge;
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let i = readme.find("## On the board").expect("README section \"On the board\"");
    let sec = &readme[i..];
    let sec = &sec[..sec[3..].find("\n## ").map_or(sec.len(), |j| j + 3)];
    let flat = sec.split_whitespace().collect::<Vec<_>>().join(" ");
    for want in [
        format!("| request | {} |", bridge::REQUEST_BYTES),
        format!("| reply | {} |", bridge::REPLY_BYTES),
        format!("`0x{:X}`", bridge::SYNC),
        format!("the sum of those {} bytes", bridge::PAYLOAD_BYTES),
        format!("no byte for {} bit times", board::TIMEOUT_BITS),
        format!("quiet for {} bit times", board::TIMEOUT_BITS),
        format!("the line low for {} bit times", board::BREAK_BITS),
        format!("{} bytes × 10 bits", bridge::REQUEST_BYTES),
        format!("baud ÷ {} tests/s", bridge::REQUEST_BYTES * 10),
        format!("the {}-byte replies", bridge::REPLY_BYTES),
        format!("needs {} clocks per bit", board::MIN_CLOCKS_PER_BIT),
        format!("at most {:.1} Mbaud", (board::BOARD_CLOCK_HZ / board::MIN_CLOCKS_PER_BIT) as f64 / 1e6),
        format!("{} clocks per bit)", board::BOARD_CLOCK_HZ / raytri_sim::host::engines::UART_SIM_BAUD),
        format!("{} a byte other than", bridge::ERR_SYNC),
        format!("{} a framing error", bridge::ERR_FRAMING),
        format!("{} a short frame", bridge::ERR_TIMEOUT),
        format!("{} a bad checksum", bridge::ERR_CHECKSUM),
    ] {
        assert!(flat.contains(&want), "README \"On the board\" should say {want:?}");
    }
}

