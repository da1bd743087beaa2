//! Prints the storage each layout needs for a few sizes (texels), for the
//! table in the layout docs: `cargo run --example storage_table`.
use mipfilter::{Linear, Tiled, TiledN};
fn main() {
    println!("| size | Linear | Tiled (16x16) | Tiled / Linear | bound: Linear + level-0 padding | TiledN<2> (4x4) |");
    println!("|---|---|---|---|---|---|");
    for (w, h) in [
        (1, 1),
        (4, 4),
        (16, 16),
        (32, 32),
        (64, 64),
        (100, 100),
        (256, 256),
        (1000, 1000),
        (1024, 1024),
        (4096, 4096),
        (256, 64),
        (64, 4),
        (1, 256),
    ] {
        let (linear, tiled) = (Linear::required_len(w, h), Tiled::required_len(w, h));
        let padding = w.div_ceil(16) as usize * 16 * h.div_ceil(16) as usize * 16 - (w * h) as usize;
        let small = TiledN::<2>::required_len(w, h);
        println!(
            "| {w}x{h} | {linear} | {tiled} | {:.3} | {} | {small} |",
            tiled as f64 / linear as f64,
            linear + padding
        );
    }
}
