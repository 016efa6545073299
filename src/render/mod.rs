//! The thesis' scenes rendered through a model of the accelerator: every
//! ray–triangle test goes through a [`raytri_sim::dut::Dut`] (the golden
//! model, the native simulation, or the Verilog under Icarus or Verilator,
//! in batches: one traversal round of one tile per call), so the picture is
//! made by the hardware's arithmetic, and the tests counted give the
//! hardware's throughput on a real workload.
//!
//! - `obj`: Wavefront OBJ loader;
//! - `scene`: the scenes (default, cube, teapot, bunny, any OBJ file);
//! - `bvh`: binned-SAH bounding volume hierarchy;
//! - `trace`: the wave tracer, shading, statistics, PNG output;
pub mod bvh;
pub mod obj;
pub mod scene;
pub mod trace;
