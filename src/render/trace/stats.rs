//! What a rendering counts: rays and tests by kind of ray, exits, latency
//! and batches ([`Stats`]).

/// Kinds of rays, for the counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RayKind {
    Primary = 0,
    Reflection = 1,
    Shadow = 2,
}

impl RayKind {
    pub const ALL: [RayKind; 3] = [RayKind::Primary, RayKind::Reflection, RayKind::Shadow];
    pub fn name(self) -> &'static str {
        match self {
            RayKind::Primary => "primary",
            RayKind::Reflection => "reflection",
            RayKind::Shadow => "shadow",
        }
    }
}

/// What a rendering did. All counts are exact integers.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Rays traced, by [`RayKind`].
    pub rays: [u64; 3],
    /// Ray–triangle tests run, by [`RayKind`].
    pub tests: [u64; 3],
    /// Tests that testing every traced ray against every triangle would run
    /// (shadow rays skip the triangle they start on).
    pub tests_all_pairs: u64,
    /// Tests by exit, in [`Exit::ALL`](raytri_golden::model::Exit::ALL) order.
    pub exits: [u64; 5],
    /// Σ latency (start strobe to `done_o`) of every test, in cycles.
    pub latency_cycles: u64,
    /// Most tests any one ray needed.
    pub max_tests_per_ray: u64,
    /// Engine calls.
    pub batches: u64,
}

impl Stats {
    pub(super) fn add(&mut self, o: &Stats) {
        for k in 0..3 {
            self.rays[k] += o.rays[k];
            self.tests[k] += o.tests[k];
        }
        for k in 0..5 {
            self.exits[k] += o.exits[k];
        }
        self.tests_all_pairs += o.tests_all_pairs;
        self.latency_cycles += o.latency_cycles;
        self.max_tests_per_ray = self.max_tests_per_ray.max(o.max_tests_per_ray);
        self.batches += o.batches;
    }

    pub fn total_rays(&self) -> u64 {
        self.rays.iter().sum()
    }

    pub fn total_tests(&self) -> u64 {
        self.tests.iter().sum()
    }

    /// Cycles the accelerator is busy: per test, the serial load and start
    /// strobe ([`raytri_spec::latency::LOAD_CYCLES`]) plus the latency, tests back to back
    /// over the protocol of SPEC §3, as the engines drive it (a configuration
    /// with the overlapped load would take latency + 1 a test if fed so).
    pub fn accelerator_cycles(&self) -> u64 {
        self.latency_cycles + raytri_spec::latency::LOAD_CYCLES as u64 * self.total_tests()
    }
}
