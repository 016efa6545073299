//! Requests and replies of the board link, as defined in the header of
//! `rtl/board/bridge.rs` (whose constants this uses).
use raytri_spec::Request;
pub use raytri_rtl::board::bridge::{
    ERR_CHECKSUM, ERR_FRAMING, ERR_SYNC, ERR_TIMEOUT, PAYLOAD_BYTES, REPLY_BYTES, REQUEST_BYTES, STATUS_ERROR,
    STATUS_HIT, STATUS_MISS, SYNC,
};
use anyhow::{bail, Result};

/// The 62 bytes of a request: `SYNC`, the 15 words most significant byte
/// first, the sum of the payload modulo 256.
pub fn encode(req: &Request) -> [u8; REQUEST_BYTES] {
    let mut f = [0u8; REQUEST_BYTES];
    f[0] = SYNC;
    for (i, w) in req.iter().enumerate() {
        f[1 + 4 * i..5 + 4 * i].copy_from_slice(&w.to_be_bytes());
    }
    f[REQUEST_BYTES - 1] = checksum(&f[1..1 + PAYLOAD_BYTES]);
    f
}

/// The sum of `bytes` modulo 256.
pub fn checksum(bytes: &[u8]) -> u8 {
    bytes.iter().fold(0u8, |s, b| s.wrapping_add(*b))
}

/// A reply.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Reply {
    /// The accelerator's answer: `collision_o`, `data_o` and the latency
    /// in cycles (start strobe to `done_o`) the bridge measured.
    Answer { collision: bool, data: u32, latency: u8 },
    /// The frame was refused: the error code and the bytes of it received.
    Refused { code: u8, received: u8 },
}

/// The name of an error code.
pub fn error_name(code: u8) -> &'static str {
    match code {
        ERR_SYNC => "bad sync byte",
        ERR_FRAMING => "framing error",
        ERR_TIMEOUT => "time-out (short frame)",
        ERR_CHECKSUM => "checksum mismatch",
        _ => "unknown error code",
    }
}

impl std::fmt::Display for Reply {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Reply::Answer { collision, data, latency } => {
                write!(f, "{} {data:08x} after {latency} cycles", if collision { "hit" } else { "miss" })
            }
            Reply::Refused { code, received } => {
                write!(f, "refused: {} (code {code}) after {received} bytes", error_name(code))
            }
        }
    }
}

/// Decodes the 7 bytes of a reply; an error names what is wrong (a byte
/// that is no status, a bad sum, fields that break the framing's rules),
/// i.e. garbage on the line.
pub fn decode(b: &[u8; REPLY_BYTES]) -> Result<Reply> {
    let hex = || b.iter().map(|x| format!("{x:02x}")).collect::<Vec<_>>().join(" ");
    let sum = checksum(&b[..REPLY_BYTES - 1]);
    if sum != b[REPLY_BYTES - 1] {
        bail!("garbage on the line: reply [{}] has sum byte {:02x}, its bytes sum to {sum:02x}", hex(), b[6]);
    }
    let data = u32::from_be_bytes([b[1], b[2], b[3], b[4]]);
    match b[0] {
        STATUS_HIT | STATUS_MISS => Ok(Reply::Answer { collision: b[0] == STATUS_HIT, data, latency: b[5] }),
        STATUS_ERROR => {
            if !(ERR_SYNC..=ERR_CHECKSUM).contains(&b[1]) || b[3] != 0 || b[4] != 0 || b[5] != 0 {
                bail!("garbage on the line: error reply [{}] breaks the framing", hex());
            }
            Ok(Reply::Refused { code: b[1], received: b[2] })
        }
        s => bail!(
            "garbage on the line: reply [{}] starts with {s:02x}, not a status ('H', 'M' or 'E'): wrong baud rate, \
             or not the raytri bitstream?",
            hex()
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_is_sync_words_and_sum() {
        let mut r = [0u32; 15];
        r[0] = 0x0102_0304;
        r[14] = 0xFF00_00FF;
        let f = encode(&r);
        assert_eq!(f[0], 0xA5);
        assert_eq!(&f[1..5], &[1, 2, 3, 4]);
        assert_eq!(&f[57..61], &[0xFF, 0, 0, 0xFF]);
        assert_eq!(f[61], (1 + 2 + 3 + 4 + 0xFF + 0xFF) as u8);
    }

    #[test]
    fn replies_decode_and_garbage_does_not() {
        let ok = [b'H', 0x3F, 0x80, 0, 0, 65, 0];
        let mut ok2 = ok;
        ok2[6] = checksum(&ok[..6]);
        assert_eq!(decode(&ok2).unwrap(), Reply::Answer { collision: true, data: 0x3F80_0000, latency: 65 });
        assert!(decode(&ok).unwrap_err().to_string().contains("garbage"));
        let mut junk = [0x13u8, 0, 0, 0, 0, 0, 0];
        junk[6] = checksum(&junk[..6]);
        assert!(decode(&junk).unwrap_err().to_string().contains("not a status"));
    }
}
