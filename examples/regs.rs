fn main() { let (s, _) = raytri::rtl::accel::default_schedule(); println!("regs_used {} steps {}", s.regs_used, s.steps.len()); }
