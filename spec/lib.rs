//! The contract's transaction types (SPEC §3), shared by every layer: the
//! golden model, the harness, the renderer and the figures; EPSILON and the
//! algorithm's exits (`algorithm`, SPEC §2), the vector file format
//! (`vectors`, SPEC §5) and the generator's configurations (`config`), the latency per exit
//! (`latency`, SPEC §3), the FPU's codes (`fpu`, SPEC §4), the thesis' cited figures (`thesis`).

pub mod algorithm;
pub mod config;
pub mod fpu;
pub mod latency;
pub mod thesis;
pub mod vectors;

pub use algorithm::{Exit, EPSILON, EPSILON_BITS};

/// FNV-1a, 64-bit, of `bytes`: the fingerprint that ties a report to the
/// exact text it was made from (a configuration file, a design's Verilog).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3))
}

/// Words of one request.
pub const WORDS: usize = 15;

/// One ray–triangle request: the 15 input words in SPEC §3 load order,
/// `O.x O.y O.z D.x D.y D.z V0.x V0.y V0.z V1.x V1.y V1.z V2.x V2.y V2.z`.
pub type Request = [u32; WORDS];

/// The accelerator's answer to one request, as its ports show it.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Response {
    /// `collision_o`.
    pub collision: bool,
    /// `data_o`: `t` on a hit, `+Inf` (`0x7F800000`) on a miss.
    pub data: u32,
    /// Cycles from the start strobe to `done_o` (measured by a simulator;
    /// the cycle model's for the golden model).
    pub latency: u32,
}

/// `data_o` on a miss: `+Inf` (SPEC §3).
pub const MISS_DATA: u32 = fpu::INF;
