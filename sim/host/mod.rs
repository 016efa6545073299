//! The host's side of the board link: the framing of `rtl/board/bridge.rs`
//! (`frame.rs`), serial lines behind one trait — a real port and a
//! simulated one that drives the board top's pins bit by bit (`line.rs`,
//! with the host's UART in `uart.rs`) — and the driver that sends
//! ray–triangle tests and reads the answers (`driver.rs`).
pub mod driver;
pub mod engines;
pub mod frame;
pub mod line;
pub mod uart;
