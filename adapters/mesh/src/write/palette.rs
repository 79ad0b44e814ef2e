//! Colours for segment ids.
//!
//! Segments 0 to 19 get a fixed qualitative palette: the 19 coloured entries
//! of Sasha Trubetskoy's "20 distinct colours" (grey, white and black left
//! out) plus a wine red chosen to be as far as possible (in CIELAB) from
//! those 19 and from grey. The smallest CIELAB distance between two of the 20
//! is about 17 (beige and apricot); every other pair is further apart.
//! From 20 on the hue steps by the golden ratio, with saturation and value
//! cycling over a few fixed levels, so neighbouring ids stay apart; those
//! colours are saturated (never grey) but may resemble earlier ones.

/// The colour of unlabelled elements (`u32::MAX`): mid grey.
pub const UNLABELLED_COLOR: [u8; 3] = [128, 128, 128];

/// The first 20 segment colours, in order.
const PALETTE: [[u8; 3]; 20] = [
    [230, 25, 75],   // red
    [60, 180, 75],   // green
    [255, 225, 25],  // yellow
    [67, 99, 216],   // blue
    [245, 130, 49],  // orange
    [145, 30, 180],  // purple
    [66, 212, 244],  // cyan
    [240, 50, 230],  // magenta
    [191, 239, 69],  // lime
    [250, 190, 212], // pink
    [70, 153, 144],  // teal
    [220, 190, 255], // lavender
    [154, 99, 36],   // brown
    [255, 250, 200], // beige
    [128, 0, 0],     // maroon
    [170, 255, 195], // mint
    [128, 128, 0],   // olive
    [255, 216, 177], // apricot
    [0, 0, 117],     // navy
    [105, 15, 75],   // wine
];

/// The colour of segment `label` as 8-bit sRGB.
///
/// Deterministic: the same label always gives the same colour, on every
/// platform. Labels 0–19 come from a fixed palette of well-separated colours
/// (see the module docs); larger labels step the hue by the golden ratio with
/// saturation in {0.85, 0.6} and value in {0.95, 0.75, 0.55}, so they are
/// never grey. `u32::MAX` (unlabelled) is mid grey, [`UNLABELLED_COLOR`].
/// Cost O(1).
///
/// ```
/// use bfg_mesh::write::segment_color;
/// assert_eq!(segment_color(0), [230, 25, 75]);
/// assert_ne!(segment_color(0), segment_color(1));
/// assert_eq!(segment_color(u32::MAX), [128, 128, 128]);
/// ```
pub fn segment_color(label: u32) -> [u8; 3] {
    if label == u32::MAX {
        return UNLABELLED_COLOR;
    }
    if let Some(c) = PALETTE.get(label as usize) {
        return *c;
    }
    const PHI_INV: f64 = 0.618_033_988_749_894_9;
    let hue = (0.1 + f64::from(label) * PHI_INV).fract();
    let v = [0.95, 0.75, 0.55][(label % 3) as usize];
    let s = [0.85, 0.6][((label / 3) % 2) as usize];
    hsv_to_rgb(hue, s, v)
}

/// HSV (all in `[0, 1]`) to 8-bit RGB.
fn hsv_to_rgb(h: f64, s: f64, v: f64) -> [u8; 3] {
    let h6 = h * 6.0;
    let sector = (h6.floor() as i64).rem_euclid(6);
    let f = h6 - h6.floor();
    let p = v * (1.0 - s);
    let q = v * (1.0 - s * f);
    let t = v * (1.0 - s * (1.0 - f));
    let (r, g, b) = match sector {
        0 => (v, t, p),
        1 => (q, v, p),
        2 => (p, v, t),
        3 => (p, q, v),
        4 => (t, p, v),
        _ => (v, p, q),
    };
    [r, g, b].map(|c| (c * 255.0).round().clamp(0.0, 255.0) as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn is_greyish(c: [u8; 3]) -> bool {
        let max = c.iter().copied().max().unwrap();
        let min = c.iter().copied().min().unwrap();
        max - min < 30
    }

    #[test]
    fn first_twenty_pairwise_distinct_and_not_grey() {
        let cols: Vec<[u8; 3]> = (0..20).map(segment_color).collect();
        for (i, a) in cols.iter().enumerate() {
            assert!(!is_greyish(*a), "colour {i} {a:?} is grey");
            for (j, b) in cols.iter().enumerate().skip(i + 1) {
                // Manhattan distance in RGB of at least 40 between any two.
                let d: i32 = (0..3).map(|k| (a[k] as i32 - b[k] as i32).abs()).sum();
                assert!(d >= 40, "colours {i} {a:?} and {j} {b:?} too close ({d})");
            }
        }
    }

    #[test]
    fn unlabelled_is_grey_and_differs_from_all() {
        assert_eq!(segment_color(u32::MAX), [128, 128, 128]);
        for l in 0..200 {
            assert_ne!(segment_color(l), UNLABELLED_COLOR, "label {l}");
        }
    }

    #[test]
    fn beyond_palette_saturated_and_deterministic() {
        // label 20: hue = frac(0.1 + 20 * 0.6180339887) = 0.460679…;
        // 20 % 3 = 2 -> v = 0.55; (20 / 3) % 2 = 0 -> s = 0.85.
        // h6 = 2.764 -> sector 2: (p, v, t) with p = 0.0825,
        // t = 0.55 * (1 - 0.85 * (1 - 0.764)) = 0.4397.
        assert_eq!(segment_color(20), [21, 140, 112]);
        for l in 20..2000 {
            let c = segment_color(l);
            assert!(!is_greyish(c), "label {l} {c:?}");
            assert_eq!(c, segment_color(l));
            assert_ne!(segment_color(l), segment_color(l + 1), "label {l}");
        }
    }

    #[test]
    fn hsv_primaries() {
        assert_eq!(hsv_to_rgb(0.0, 1.0, 1.0), [255, 0, 0]);
        assert_eq!(hsv_to_rgb(1.0 / 3.0, 1.0, 1.0), [0, 255, 0]);
        assert_eq!(hsv_to_rgb(2.0 / 3.0, 1.0, 1.0), [0, 0, 255]);
        assert_eq!(hsv_to_rgb(0.5, 0.0, 0.5), [128, 128, 128]);
    }
}
