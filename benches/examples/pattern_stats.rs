//! Tap statistics of the benchmark patterns: `cargo run --release -p mipfilter-benches --features pattern-stats --example pattern_stats`.
#[path = "../benches/common/mod.rs"]
mod common;
use mipfilter::__testing::lod;
use mipfilter::*;
fn main() {
    for p in [common::Pattern::ground_plane(1024), common::Pattern::grazing(1024)] {
        let s = Sampler::anisotropic(16.0);
        let mut hist = [0u64; 17];
        let mut lambda = 0.0;
        for i in 0..p.len() {
            let plan = lod::anisotropic_plan(&s, p.ddx[i], p.ddy[i], 1024, 1024, 11);
            hist[plan.taps as usize] += 1;
            lambda += plan.lambda as f64;
        }
        let n = p.len() as f64;
        let taps: f64 = hist.iter().enumerate().map(|(k, c)| k as f64 * *c as f64).sum::<f64>() / n;
        println!(
            "{}: mean taps {taps:.2}, 16 taps {:.1}%, 1 tap {:.1}%, mean lambda {:.2}",
            p.name,
            hist[16] as f64 / n * 100.0,
            hist[1] as f64 / n * 100.0,
            lambda / n
        );
    }
}
