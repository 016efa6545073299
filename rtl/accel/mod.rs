//! The intersection accelerator (Verilog module `ray_triangle_intersection`):
//! the top with its FSM (`ray_triangle_intersection.rs`), the register file,
//! and the program → schedule → microcode chain that it runs; the stream
//! top (`stream.rs`, module `ray_triangle_stream`) and its lanes.
pub mod latency;
pub mod microcode;
pub mod microcode_rom;
pub mod modulo;
pub mod program;
pub mod ray_triangle_intersection;
pub mod regfile;
pub mod schedule;
pub mod stream;
pub mod stream_lane;
pub mod stream_request;

pub use latency::{latency, latency_table, transaction_cycles, try_latency_table};
pub use stream::{RayTriangleStream, StreamPorts, StreamTop};
pub use ray_triangle_intersection::{default_schedule, schedule_of, RayTriangleIntersection, State};
