use raytri::rtl::accel::RayTriangleIntersection;
use raytri::sim::native::Clocked;

fn mt(w: &[f32; 15]) -> (bool, u32) {
    let sub = |a: [f32; 3], b: [f32; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let dot = |a: [f32; 3], b: [f32; 3]| (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2];
    let cross = |a: [f32; 3], b: [f32; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let v = |i: usize| [w[3 * i], w[3 * i + 1], w[3 * i + 2]];
    let (o, d, v0, v1, v2) = (v(0), v(1), v(2), v(3), v(4));
    let eps = f32::from_bits(0x33D6BF95);
    let e1 = sub(v1, v0);
    let e2 = sub(v2, v0);
    let h = cross(d, e2);
    let a = dot(e1, h);
    if a > -eps && a < eps { return (false, 0x7F800000); }
    let f = 1.0 / a;
    let s = sub(o, v0);
    let u = f * dot(s, h);
    if u < 0.0 || u > 1.0 { return (false, 0x7F800000); }
    let q = cross(s, e1);
    let vv = f * dot(d, q);
    if vv < 0.0 || u + vv > 1.0 { return (false, 0x7F800000); }
    let t = f * dot(e2, q);
    if t > eps { (true, t.to_bits()) } else { (false, 0x7F800000) }
}

fn main() {
    let mut sim = Clocked::new(RayTriangleIntersection::default());
    sim.uut.rst.next = true;
    sim.cycle();
    sim.uut.rst.next = false;
    let cases: Vec<[f32; 15]> = vec![
        [0.1, 0.1, -1.0, 0.0, 0.0, 1.0, -0.1, 0.0, 0.2, 0.4, 0.0, -0.2, 0.15, 0.4, -0.1],
        [0.15, 0.1, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        [5.0, 0.1, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        [0.5, 0.9, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        [0.1, 0.1, -1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        [0.2, 0.2, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
    ];
    let t0 = std::time::Instant::now();
    for c in &cases {
        for w in c {
            sim.uut.data_av_i.next = true;
            sim.uut.data_i.next = (w.to_bits() as u64).into();
            sim.cycle();
        }
        sim.uut.data_av_i.next = true; // start strobe
        sim.cycle();
        sim.uut.data_av_i.next = false;
        let mut lat = 1;
        loop {
            sim.settle();
            if sim.uut.done_o.val() { break; }
            sim.cycle();
            lat += 1;
            assert!(lat < 500);
        }
        let got = (sim.uut.collision_o.val(), sim.uut.data_o.val().to_u32());
        println!("{:?} -> rtl {:?} golden {:?} latency {}", &c[..3], got, mt(c), lat);
        sim.cycle();
    }
    println!("{:.0} cycles/s", sim.cycles() as f64 / t0.elapsed().as_secs_f64());
}
