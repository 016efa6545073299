//! Verilog emission with the SPEC's module names.
//!
//! `rust_hdl::generate_verilog` names the top module `top` and every nested
//! module `top$path$to$block`. [`emit`] renames them: the top becomes the
//! given name, and `top$a$b` becomes `<name>__a__b`, so each file is
//! self-contained and two emitted files never define the same module.
use rust_hdl::prelude::*;

/// Emits the Verilog of `uut` (already `connect_all`-ed) with its top module
/// named `top_name`. Panics if Rust-HDL's structural checks fail (an
/// undriven input, a combinational loop, a write to an input).
pub fn emit<U: Block>(uut: &U, top_name: &str) -> String {
    let raw = generate_verilog(uut);
    rename_modules(&raw, top_name)
}

/// Renames every identifier `top` / `top$…` (and only those) in `src`.
pub fn rename_modules(src: &str, top_name: &str) -> String {
    let mut out = String::with_capacity(src.len() + src.len() / 8);
    let bytes = src.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let starts_ident = (c.is_ascii_alphabetic() || c == b'_')
            && (i == 0 || !is_ident_byte(bytes[i - 1]));
        if starts_ident {
            let start = i;
            while i < bytes.len() && is_ident_byte(bytes[i]) {
                i += 1;
            }
            let ident = &src[start..i];
            if ident == "top" {
                out.push_str(top_name);
            } else if let Some(rest) = ident.strip_prefix("top$") {
                out.push_str(top_name);
                out.push_str("__");
                out.push_str(&rest.replace('$', "__"));
            } else {
                out.push_str(ident);
            }
        } else {
            out.push(c as char);
            i += 1;
        }
    }
    out
}

fn is_ident_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_' || b == b'$'
}

#[cfg(test)]
mod tests {
    use super::rename_modules;

    #[test]
    fn renames_only_top_identifiers() {
        let v = "module top(a);\n top$ua$norm norm(.x(ua$x));\nendmodule // top$ua\nwire stop$q; wire top_x;";
        let r = rename_modules(v, "fpu");
        assert_eq!(
            r,
            "module fpu(a);\n fpu__ua__norm norm(.x(ua$x));\nendmodule // fpu__ua\nwire stop$q; wire top_x;"
        );
    }
}

/// The standalone FPU, top module `fpu`.
pub fn fpu_verilog() -> String {
    let mut f = super::fpu::Fpu::default();
    f.connect_all();
    emit(&f, "fpu")
}

/// The accelerator, top module `ray_triangle_intersection`, self-contained
/// (its FPU and every other submodule included, prefixed with its name).
pub fn accelerator_verilog() -> String {
    let mut a = super::accel::RayTriangleIntersection::default();
    a.connect_all();
    emit(&a, "ray_triangle_intersection")
}

/// Every design `raytri verilog` writes, as (module/file name, Verilog text).
pub fn all_designs() -> Vec<(&'static str, String)> {
    vec![
        ("ray_triangle_intersection", accelerator_verilog()),
        ("fpu", fpu_verilog()),
    ]
}
