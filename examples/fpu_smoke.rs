use raytri::rtl::fpu::Fpu;
use raytri::sim::native::Clocked;

fn run(sim: &mut Clocked<Fpu>, op: u8, a: u32, b: u32) -> (u32, u8, u64) {
    sim.uut.start_i.next = true;
    sim.uut.op_i.next = (op as u64).into();
    sim.uut.a_i.next = (a as u64).into();
    sim.uut.b_i.next = (b as u64).into();
    sim.cycle();
    sim.uut.start_i.next = false;
    let mut n = 1;
    loop {
        sim.settle();
        if sim.uut.ready_o.val() { break; }
        sim.cycle();
        n += 1;
    }
    (sim.uut.result_o.val().to_u32(), sim.uut.flags_o.val().to_u32() as u8, n)
}

fn main() {
    let mut sim = Clocked::new(Fpu::default());
    sim.uut.rst.next = true; sim.cycle(); sim.uut.rst.next = false;
    let cases: &[(u8, f32, f32)] = &[(0, 1.5, 2.25), (1, 1.0, 3.0), (2, 3.0, -7.5), (3, 1.0, 3.0), (4, 1.0, 2.0), (0, 1e-40, 1e-40), (2, 1e-20, 1e-20), (3, 1.0, 0.0)];
    let t = std::time::Instant::now();
    for &(op, a, b) in cases {
        let (r, f, n) = run(&mut sim, op, a.to_bits(), b.to_bits());
        let exp = match op { 0 => a + b, 1 => a - b, 2 => a * b, 3 => a / b, _ => f32::NAN };
        println!("op{op} {a:e} {b:e} -> {:e} ({r:08x}) flags {f:05b} lat {n}  expect {:e} ({:08x})", f32::from_bits(r), exp, exp.to_bits());
    }
    let n = 20000;
    let t0 = std::time::Instant::now();
    for i in 0..n { sim.uut.start_i.next = true; sim.uut.op_i.next = 2.into(); sim.uut.a_i.next = (i as u64).into(); sim.cycle(); }
    println!("{} cycles/s", n as f64 / t0.elapsed().as_secs_f64());
    let _ = t;
}
