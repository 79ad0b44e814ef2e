//! [`Image`]: an 8-bit RGB raster with pixel access, rectangle fills,
//! clipped copies (to tile a gallery) and a deterministic PNG writer. Text
//! drawing is in `font.rs`.

use std::io::{self, Write};

/// An 8-bit RGB raster, rows top to bottom, 3 bytes per pixel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height * 3` bytes: red, green, blue of each pixel, row by row.
    pub rgb: Vec<u8>,
}

impl Image {
    /// A `width × height` image filled with `color`. Cost O(width · height).
    ///
    /// ```
    /// let img = bfg_render::Image::new(2, 1, [1, 2, 3]);
    /// assert_eq!(img.rgb, vec![1, 2, 3, 1, 2, 3]);
    /// ```
    pub fn new(width: u32, height: u32, color: [u8; 3]) -> Image {
        let n = width as usize * height as usize;
        let mut rgb = Vec::with_capacity(n * 3);
        for _ in 0..n {
            rgb.extend_from_slice(&color);
        }
        Image { width, height, rgb }
    }

    /// The colour at `(x, y)` (`x` rightwards, `y` downwards from the top-left
    /// corner), or `None` outside the image. Cost O(1).
    ///
    /// ```
    /// let img = bfg_render::Image::new(2, 2, [9, 9, 9]);
    /// assert_eq!(img.pixel(1, 1), Some([9, 9, 9]));
    /// assert_eq!(img.pixel(2, 0), None);
    /// ```
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 3]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        let i = (y as usize * self.width as usize + x as usize) * 3;
        let p = self.rgb.get(i..i + 3)?;
        Some([p[0], p[1], p[2]])
    }

    /// Sets the pixel at `(x, y)`; does nothing outside the image. Cost O(1).
    ///
    /// ```
    /// let mut img = bfg_render::Image::new(2, 2, [0; 3]);
    /// img.set_pixel(1, 0, [255, 0, 0]);
    /// img.set_pixel(-1, 5, [255, 0, 0]); // outside: ignored
    /// assert_eq!(img.pixel(1, 0), Some([255, 0, 0]));
    /// ```
    pub fn set_pixel(&mut self, x: i64, y: i64, color: [u8; 3]) {
        if x < 0 || y < 0 || x >= i64::from(self.width) || y >= i64::from(self.height) {
            return;
        }
        let i = (y as usize * self.width as usize + x as usize) * 3;
        if let Some(p) = self.rgb.get_mut(i..i + 3) {
            p.copy_from_slice(&color);
        }
    }

    /// Fills the `w × h` rectangle with top-left corner `(x, y)`, clipped to
    /// the image. Cost O(w · h) after clipping.
    ///
    /// ```
    /// let mut img = bfg_render::Image::new(3, 3, [0; 3]);
    /// img.fill_rect(-1, -1, 2, 2, [7; 3]);
    /// assert_eq!(img.pixel(0, 0), Some([7; 3]));
    /// assert_eq!(img.pixel(1, 1), Some([0; 3]));
    /// ```
    pub fn fill_rect(&mut self, x: i64, y: i64, w: u32, h: u32, color: [u8; 3]) {
        let x0 = x.max(0);
        let y0 = y.max(0);
        let x1 = (x + i64::from(w)).min(i64::from(self.width));
        let y1 = (y + i64::from(h)).min(i64::from(self.height));
        for py in y0..y1 {
            for px in x0..x1 {
                self.set_pixel(px, py, color);
            }
        }
    }

    /// Copies `other` into this image with its top-left corner at `(x, y)`
    /// (which may be negative or past the edge: the copy is clipped). Used to
    /// tile pictures into a gallery. Cost O(other's area after clipping).
    ///
    /// ```
    /// use bfg_render::Image;
    /// let mut sheet = Image::new(4, 2, [0; 3]);
    /// sheet.blit(&Image::new(2, 2, [5; 3]), 3, 0);
    /// assert_eq!(sheet.pixel(3, 1), Some([5; 3]));
    /// assert_eq!(sheet.pixel(2, 1), Some([0; 3]));
    /// ```
    pub fn blit(&mut self, other: &Image, x: i64, y: i64) {
        let (sw, sh) = (i64::from(self.width), i64::from(self.height));
        let x0 = x.max(0);
        let x1 = (x + i64::from(other.width)).min(sw);
        if x0 >= x1 || other.rgb.len() < other.width as usize * other.height as usize * 3 {
            return;
        }
        let len = (x1 - x0) as usize * 3;
        for oy in 0..i64::from(other.height) {
            let ty = y + oy;
            if ty < 0 || ty >= sh {
                continue;
            }
            let src = (oy as usize * other.width as usize + (x0 - x) as usize) * 3;
            let dst = (ty as usize * self.width as usize + x0 as usize) * 3;
            if let (Some(d), Some(s)) = (
                self.rgb.get_mut(dst..dst + len),
                other.rgb.get(src..src + len),
            ) {
                d.copy_from_slice(s);
            }
        }
    }

    /// Writes the image as an 8-bit RGB PNG (no ancillary chunks, so the bytes
    /// depend only on the pixels). Cost O(width · height).
    ///
    /// # Errors
    /// `InvalidInput` if the image is empty (PNG needs at least one pixel) or
    /// `rgb` does not hold `width * height * 3` bytes; otherwise any error of
    /// the writer.
    ///
    /// ```
    /// let img = bfg_render::Image::new(3, 2, [0, 128, 255]);
    /// let mut out = Vec::new();
    /// img.write_png(&mut out).unwrap();
    /// assert_eq!(&out[..8], b"\x89PNG\r\n\x1a\n");
    /// assert!(bfg_render::Image::new(0, 5, [0; 3]).write_png(Vec::new()).is_err());
    /// ```
    pub fn write_png(&self, w: impl Write) -> io::Result<()> {
        let invalid = |m: String| io::Error::new(io::ErrorKind::InvalidInput, m);
        if self.width == 0 || self.height == 0 {
            return Err(invalid(format!(
                "cannot write an empty {}x{} image as PNG",
                self.width, self.height
            )));
        }
        let expected = self.width as usize * self.height as usize * 3;
        if self.rgb.len() != expected {
            return Err(invalid(format!(
                "a {}x{} RGB image needs {expected} bytes, it has {}",
                self.width,
                self.height,
                self.rgb.len()
            )));
        }
        let png_err = |e: png::EncodingError| match e {
            png::EncodingError::IoError(e) => e,
            other => io::Error::new(io::ErrorKind::InvalidInput, other.to_string()),
        };
        let mut enc = png::Encoder::new(w, self.width, self.height);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Balanced);
        let mut writer = enc.write_header().map_err(png_err)?;
        writer.write_image_data(&self.rgb).map_err(png_err)?;
        writer.finish().map_err(png_err)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_decodes_back_to_the_pixels() {
        let mut img = Image::new(5, 3, [10, 20, 30]);
        img.set_pixel(4, 2, [255, 0, 128]);
        let mut bytes = Vec::new();
        img.write_png(&mut bytes).unwrap();
        let dec = png::Decoder::new(std::io::Cursor::new(bytes));
        let mut reader = dec.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (5, 3));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        assert_eq!(info.bit_depth, png::BitDepth::Eight);
        assert_eq!(&buf[..info.buffer_size()], &img.rgb[..]);
    }

    #[test]
    fn png_rejects_inconsistent_images() {
        let bad = Image {
            width: 2,
            height: 2,
            rgb: vec![0; 11],
        };
        let err = bad.write_png(Vec::new()).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::InvalidInput);
        assert!(
            err.to_string().contains("needs 12 bytes, it has 11"),
            "{err}"
        );
    }

    #[test]
    fn blit_clips_on_every_side() {
        let mut sheet = Image::new(3, 3, [0; 3]);
        let tile = Image::new(2, 2, [9; 3]);
        sheet.blit(&tile, -1, -1);
        sheet.blit(&tile, 2, 2);
        sheet.blit(&tile, 5, 0); // fully outside
        let nine: Vec<(u32, u32)> = (0..3)
            .flat_map(|y| (0..3).map(move |x| (x, y)))
            .filter(|&(x, y)| sheet.pixel(x, y) == Some([9; 3]))
            .collect();
        assert_eq!(nine, vec![(0, 0), (2, 2)]);
    }
}
