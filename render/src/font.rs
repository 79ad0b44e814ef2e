//! The built-in 5×7 bitmap font (after the classic HD44780 character set)
//! and [`Image::draw_text`] / [`Image::text_width`], for captions.

use crate::Image;

impl Image {
    /// Draws `text` with the built-in 5×7 bitmap font, each font pixel a
    /// `scale × scale` square, the top-left corner of the first glyph at
    /// `(x, y)`; clipped to the image. Glyphs advance by 6 · `scale` pixels;
    /// `\n` starts a new line 9 · `scale` pixels lower. The font has digits,
    /// A–Z (lower case is drawn as upper case), space and `- . : _ ( ) / , % +
    /// = ? #`; any other character is drawn as `?`. A `scale` of 0 draws
    /// nothing. Cost O(text length · scale²).
    ///
    /// ```
    /// use bfg_render::Image;
    /// let mut img = Image::new(12, 7, [255; 3]);
    /// img.draw_text(0, 0, "I1", [0; 3], 1);
    /// // "I" is 01110 on its first row, "1" is 00100.
    /// assert_eq!(img.pixel(0, 0), Some([255; 3]));
    /// assert_eq!(img.pixel(1, 0), Some([0; 3]));
    /// assert_eq!(img.pixel(8, 0), Some([0; 3]));
    /// assert_eq!(Image::text_width("I1", 1), 11);
    /// ```
    pub fn draw_text(&mut self, x: i64, y: i64, text: &str, color: [u8; 3], scale: u32) {
        let s = i64::from(scale);
        let (mut cx, mut cy) = (x, y);
        for ch in text.chars() {
            if ch == '\n' {
                cx = x;
                cy += 9 * s;
                continue;
            }
            let rows = glyph(ch);
            for (r, bits) in rows.iter().enumerate() {
                for c in 0..5 {
                    if bits & (0x10 >> c) != 0 {
                        self.fill_rect(cx + c * s, cy + r as i64 * s, scale, scale, color);
                    }
                }
            }
            cx += 6 * s;
        }
    }

    /// The width in pixels of the longest line of `text` drawn by
    /// [`Image::draw_text`] at `scale` (no trailing gap). Cost O(text length).
    ///
    /// ```
    /// assert_eq!(bfg_render::Image::text_width("AB\nC", 2), 22);
    /// assert_eq!(bfg_render::Image::text_width("", 2), 0);
    /// ```
    pub fn text_width(text: &str, scale: u32) -> u32 {
        let longest = text
            .split('\n')
            .map(|l| l.chars().count() as u32)
            .max()
            .unwrap_or(0);
        if longest == 0 {
            0
        } else {
            (6 * longest - 1) * scale
        }
    }
}

/// The 5×7 bitmap of `ch`: seven rows, bit 4 the leftmost column.
fn glyph(ch: char) -> [u8; 7] {
    let c = ch.to_ascii_uppercase();
    if c == ' ' {
        return [0; 7];
    }
    let find = |k: u8| FONT.iter().find(|(g, _)| *g == k).map(|(_, rows)| *rows);
    u8::try_from(c)
        .ok()
        .and_then(find)
        .or_else(|| find(b'?'))
        .unwrap_or([0; 7])
}

/// The built-in font (after the classic HD44780 character set).
const FONT: [(u8, [u8; 7]); 49] = [
    (b'0', [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E]),
    (b'1', [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E]),
    (b'2', [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F]),
    (b'3', [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E]),
    (b'4', [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02]),
    (b'5', [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E]),
    (b'6', [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E]),
    (b'7', [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08]),
    (b'8', [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E]),
    (b'9', [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C]),
    (b'A', [0x0E, 0x11, 0x11, 0x11, 0x1F, 0x11, 0x11]),
    (b'B', [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E]),
    (b'C', [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E]),
    (b'D', [0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C]),
    (b'E', [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F]),
    (b'F', [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10]),
    (b'G', [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F]),
    (b'H', [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11]),
    (b'I', [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E]),
    (b'J', [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C]),
    (b'K', [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11]),
    (b'L', [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F]),
    (b'M', [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11]),
    (b'N', [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11]),
    (b'O', [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E]),
    (b'P', [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10]),
    (b'Q', [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D]),
    (b'R', [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11]),
    (b'S', [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E]),
    (b'T', [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04]),
    (b'U', [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E]),
    (b'V', [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04]),
    (b'W', [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A]),
    (b'X', [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11]),
    (b'Y', [0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04]),
    (b'Z', [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F]),
    (b'-', [0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00]),
    (b'.', [0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C]),
    (b':', [0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00]),
    (b'_', [0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F]),
    (b'(', [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02]),
    (b')', [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08]),
    (b'/', [0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00]),
    (b',', [0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08]),
    (b'%', [0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03]),
    (b'+', [0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00]),
    (b'=', [0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00]),
    (b'?', [0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04]),
    (b'#', [0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A]),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_uses_the_font_and_falls_back_to_question_mark() {
        let mut img = Image::new(6, 7, [0; 3]);
        img.draw_text(0, 0, "-", [1; 3], 1);
        // '-' is row 3 only, columns 0..5.
        for y in 0..7 {
            for x in 0..6 {
                let want = if y == 3 && x < 5 { [1; 3] } else { [0; 3] };
                assert_eq!(img.pixel(x, y), Some(want), "({x}, {y})");
            }
        }
        assert_eq!(glyph('~'), glyph('?'));
        assert_eq!(glyph('a'), glyph('A'));
        assert_eq!(glyph(' '), [0; 7]);
        // Every glyph is unique, 5 columns wide, and not blank.
        for (i, (c, rows)) in FONT.iter().enumerate() {
            assert!(rows.iter().all(|r| *r < 32), "{}", *c as char);
            assert!(rows.iter().any(|r| *r != 0), "{}", *c as char);
            assert!(FONT[i + 1..].iter().all(|(d, _)| d != c));
        }
        // Scale 2, second line 18 px lower.
        let mut big = Image::new(20, 40, [0; 3]);
        big.draw_text(0, 0, "\n.", [1; 3], 2);
        // '.' rows 5-6, columns 1-2 -> pixels x 2..6, y 18 + 10..14.
        assert_eq!(big.pixel(2, 28), Some([1; 3]));
        assert_eq!(big.pixel(5, 31), Some([1; 3]));
        assert_eq!(big.pixel(6, 28), Some([0; 3]));
        assert_eq!(big.pixel(2, 27), Some([0; 3]));
    }
}
