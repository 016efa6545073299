//! raytri — RTL generator and verification harness for a ray–triangle
//! intersection accelerator: the command line's library, the renderer of
//! the thesis' scenes (`render`) and the figures (`figures`). The roles are
//! the workspace's crates (see README.md): `raytri_spec` (the contract),
//! `raytri_golden` (the reference), `raytri_rtl` (the hardware),
//! `raytri_sim` (the harness), `raytri_flow` (synthesis, proofs, bitstream)
//! and `raytri_tools` (the external tools).
pub mod campaign;
pub mod figures;
pub mod render;
