fn main() {
    let t = rust_hdl::prelude::vcd_to_svg;
    let _ = t;
    let s = rust_hdl::docs::vcd2svg::vcd_to_txt("target/raytri/sim-default.vcd", &["uut.done_o", "uut.data_o", "uut.collision_o"], 780_000, 850_000, 100).unwrap();
    println!("{s}");
}
