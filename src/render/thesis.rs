//! The thesis' published figures (Tables 4, 5, 7 and 8 of "Acelerador
//! gráfico para ray tracing", chapter 4.4 and 5.1), as printed there, for
//! comparison with ours. These are citations, not measurements of this
//! project.
//!
//! Scene order everywhere: default ("Cena Padrão"), teapot, bunny, cube.
//! Two cells of Table 8 are garbled in the text extraction of the thesis
//! ("490" and "1E-8" in the MaxDesempenho row); the values below are the ones
//! Table 5's times give (1000 / 204 ms = 4.90 FPS, 1000 / 951216 ms =
//! 1.05E-3 FPS), marked in [`GARBLED`].

/// Scene names in the order of the thesis' columns.
pub const SCENES: [&str; 4] = ["default", "teapot", "bunny", "cube"];

/// Table 4: triangles of the thesis' scenes (its teapot and bunny are finer
/// meshes than the shared ones).
pub const TRIANGLES: [u64; 4] = [1, 15_704, 144_046, 12];

/// One processor's row.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    pub processor: &'static str,
    /// Clock of the processor, MHz (Table 3 for the Xtensa configurations).
    pub mhz: f64,
    /// Table 5: time per frame, ms.
    pub ms: [f64; 4],
    /// Table 7: average rays/s.
    pub rays_per_s: [f64; 4],
    /// Table 8: frames/s.
    pub fps: [f64; 4],
}

/// Tables 5, 7, 8. The Xtensa configurations (28 nm HPM, Table 3) ran in the
/// Xtensa Xplorer instruction-set simulator; the i7 is an Intel Core
/// i7-9750H at 2.6 GHz running the same C code compiled with `gcc -O`.
pub const ROWS: [Row; 5] = [
    Row {
        processor: "Xtensa Controle (no FPU)",
        mhz: 875.0,
        ms: [1282.0, 341_054.0, 3_185_672.0, 264.0],
        rays_per_s: [38e3, 30.0, 3.0, 37e3],
        fps: [0.78, 2.9e-3, 3.1e-4, 3.79],
    },
    Row {
        processor: "Xtensa Controle_FPU",
        mhz: 874.0,
        ms: [340.0, 127_440.0, 1_824_644.0, 88.0],
        rays_per_s: [143e3, 79.0, 6.0, 114e3],
        fps: [2.94, 7.9e-3, 5.5e-4, 11.41],
    },
    Row {
        processor: "Xtensa Equilibrado",
        mhz: 1091.0,
        ms: [217.0, 71_319.0, 1_015_735.0, 55.0],
        rays_per_s: [224e3, 141.0, 10.0, 181e3],
        fps: [4.61, 1.4e-2, 9.9e-4, 18.15],
    },
    Row {
        processor: "Xtensa MaxDesempenho",
        mhz: 1165.0,
        ms: [204.0, 66_835.0, 951_216.0, 52.0],
        rays_per_s: [239e3, 151.0, 11.0, 193e3],
        fps: [4.90, 1.5e-2, 1.05e-3, 19.30],
    },
    Row {
        processor: "Intel Core i7-9750H",
        mhz: 2600.0,
        ms: [47.0, 12_781.0, 232_844.0, 16.0],
        rays_per_s: [1e6, 788.0, 43.0, 640e3],
        fps: [21.3, 7.82e-2, 4.3e-3, 64.0],
    },
];

/// Cells of [`ROWS`]`[..].fps` restored from Table 5: `(row, scene)`.
pub const GARBLED: [(usize, usize); 2] = [(3, 0), (3, 2)];

/// Column of a scene in the thesis' tables.
pub fn column(scene: &str) -> Option<usize> {
    SCENES.iter().position(|s| *s == scene)
}

/// The thesis' accelerator (SPEC §1): 250 MHz in 180 nm, 796 cycles per
/// intersection in the worst case (hit), about 465 in the best (early miss).
pub const ASIC_MHZ: f64 = 250.0;
pub const ASIC_WORST_CYCLES: u64 = 796;
pub const ASIC_BEST_CYCLES: u64 = 465;

/// One of the thesis' four Xtensa LX7 configurations, as its Table 3
/// ("Tabela comparativa entre as configurações do processador", chapter
/// 4.3.1, source Xtensa Xplorer; 28 nm HPM) printed it, with its FoM of
/// Table 10 (chapter 5.1.2: FoM = 1 / (area · energy · time), formula 4.1,
/// gate equivalents × mJ × ms per scene, normalized to `Controle`).
#[derive(Clone, Copy, Debug)]
pub struct XtensaConfig {
    pub name: &'static str,
    /// Clock, MHz. Table 3's text extraction reads 871 for Controle_FPU;
    /// the text of chapter 4.3.1 (and Table 5's row above) says 874.
    pub mhz: f64,
    pub pipeline_stages: u32,
    /// Memory interface, bits.
    pub memory_bits: u32,
    /// AR (address) registers.
    pub ar_registers: u32,
    pub flix: bool,
    pub prefetch: bool,
    pub fpu: bool,
    /// Area in gates, and in mm².
    pub gates: f64,
    pub area_mm2: f64,
    /// Power estimate of the tool, mW (not measured on the application).
    pub power_mw: f64,
    /// Table 10: FoM normalized to Controle, per scene in [`SCENES`] order.
    pub fom_rel: [f64; 4],
}

/// Tables 3 and 10 of the thesis, its four Xtensa configurations.
pub const XTENSA_CONFIGS: [XtensaConfig; 4] = [
    XtensaConfig {
        name: "Controle",
        mhz: 875.0,
        pipeline_stages: 5,
        memory_bits: 32,
        ar_registers: 32,
        flix: false,
        prefetch: false,
        fpu: false,
        gates: 132_793.0,
        area_mm2: 0.131,
        power_mw: 41.00,
        fom_rel: [1.0, 1.0, 1.0, 1.0],
    },
    XtensaConfig {
        name: "Controle_FPU",
        mhz: 874.0,
        pipeline_stages: 5,
        memory_bits: 32,
        ar_registers: 32,
        flix: false,
        prefetch: false,
        fpu: true,
        gates: 173_502.0,
        area_mm2: 0.176,
        power_mw: 41.58,
        fom_rel: [10.7, 5.4, 2.3, 6.8],
    },
    XtensaConfig {
        name: "Equilibrado",
        mhz: 1091.0,
        pipeline_stages: 5,
        memory_bits: 64,
        ar_registers: 64,
        flix: true,
        prefetch: true,
        fpu: true,
        gates: 179_943.0,
        area_mm2: 0.183,
        power_mw: 57.50,
        fom_rel: [18.4, 12.0, 5.2, 12.1],
    },
    XtensaConfig {
        name: "MaxDesempenho",
        mhz: 1165.0,
        pipeline_stages: 7,
        memory_bits: 64,
        ar_registers: 64,
        flix: true,
        prefetch: true,
        fpu: true,
        gates: 195_080.0,
        area_mm2: 0.2,
        power_mw: 74.25,
        fom_rel: [14.9, 9.8, 4.2, 9.8],
    },
];

/// Table 10's row of the thesis' VHDL accelerator (its best case, 537.8 k
/// intersections/s, applied to each scene's ray–triangle tests), normalized
/// to Controle like the Xtensa rows.
pub const VHDL_FOM_REL: [f64; 4] = [1.89e2, 3.14e2, 2.74e2, 1.91e2];
