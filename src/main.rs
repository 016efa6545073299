use raytri::rtl::{emit::emit, fpu::Fpu};
use rust_hdl::prelude::*;

fn main() {
    let mut f = Fpu::default();
    f.connect_all();
    std::fs::create_dir_all("out").unwrap();
    std::fs::write("out/fpu.v", emit(&f, "fpu")).unwrap();
}
