//! A small software renderer: PNG pictures of segmented meshes with their
//! curve-skeletons, for documentation and galleries.
//!
//! [`render`] projects a [`TriMesh`] orthographically (fitted to the view),
//! rasterises its triangles into a z-buffer at twice the resolution, shades
//! each face flat with a camera-attached light (two-sided, so inverted
//! normals do not go black), darkens silhouettes, draws the skeleton on top
//! and box-filters down to the requested size. [`Image`] holds the result,
//! writes it as PNG ([`Image::write_png`]), tiles pictures into a gallery
//! ([`Image::blit`]) and labels them with a built-in 5×7 bitmap font
//! ([`Image::draw_text`]).
//!
//! Everything is deterministic: the same inputs give the same bytes on every
//! platform (integer edge functions, no threads, no time stamps in the PNG).
//!
//! ```
//! use bfg_render::{face_colors_from_labels, render, View};
//! let mesh = bfg_mesh::shapes::tetrahedron();
//! let colors = face_colors_from_labels(&[0, 1, 2, 3]);
//! let view = View { width: 64, height: 48, ..View::default() };
//! let img = render(&mesh, &colors, None, &view);
//! assert_eq!((img.width, img.height, img.rgb.len()), (64, 48, 64 * 48 * 3));
//! assert_eq!(img.pixel(0, 0), Some(view.background));
//! let mut png = Vec::new();
//! img.write_png(&mut png).unwrap();
//! assert_eq!(&png[1..4], b"PNG");
//! ```

use std::io::{self, Write};

use bfg_mesh::write::segment_color;
use bfg_mesh::TriMesh;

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

/// Which world axis points up in the picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Up {
    /// +x up; at zero yaw and pitch the camera looks along −z, +y to the left.
    X,
    /// +y up; at zero yaw and pitch the camera looks along −z, +x to the right.
    Y,
    /// +z up; at zero yaw and pitch the camera looks along +y, +x to the right.
    Z,
}

/// Camera and style of [`render`].
///
/// The camera is orthographic and always fitted: the projection of the mesh
/// (and skeleton) is centred and scaled to fill the picture less `margin`,
/// keeping the aspect ratio.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Turn of the camera about the up axis, in radians; positive moves the
    /// camera towards the +right side of the zero-yaw view.
    pub yaw: f64,
    /// Elevation of the camera above the horizontal, in radians (positive
    /// looks down on the shape).
    pub pitch: f64,
    /// The world axis drawn upwards.
    pub up: Up,
    /// Picture width in pixels.
    pub width: u32,
    /// Picture height in pixels.
    pub height: u32,
    /// Colour where no face is drawn.
    pub background: [u8; 3],
    /// Darken the pixels along silhouettes and occluding contours.
    pub outline: bool,
    /// Width of skeleton edges in pixels (0 draws none).
    pub line_width: f64,
    /// Radius of skeleton node dots in pixels (0 draws none).
    pub node_radius: f64,
    /// Empty border on each side as a fraction of the picture size, clamped to
    /// `[0, 0.45]`.
    pub margin: f64,
}

impl Default for View {
    /// A three-quarter view (yaw 35°, pitch 20°) of a +z-up shape, 640 × 640
    /// on white, outlined, 2-pixel skeleton edges and 3-pixel node dots, 5 %
    /// margin.
    fn default() -> Self {
        View {
            yaw: 35f64.to_radians(),
            pitch: 20f64.to_radians(),
            up: Up::Z,
            width: 640,
            height: 640,
            background: [255, 255, 255],
            outline: true,
            line_width: 2.0,
            node_radius: 3.0,
            margin: 0.05,
        }
    }
}

/// A skeleton to draw over the mesh: node positions, edges between nodes and
/// optionally one colour per node.
///
/// Edges naming a node that does not exist, and nodes with a non-finite
/// position, are skipped; missing node colours are white, missing node radii
/// are [`View::node_radius`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SkeletonOverlay<'a> {
    /// Node positions (world coordinates, like the mesh).
    pub positions: &'a [[f64; 3]],
    /// Edges as pairs of node indices.
    pub edges: &'a [[u32; 2]],
    /// One colour per node (e.g. [`bfg_mesh::write::kind_color`] of its kind);
    /// `None` draws every node white.
    pub node_colors: Option<&'a [[u8; 3]]>,
    /// One dot radius in pixels per node (0 hides the dot), e.g. small for
    /// pipe nodes and large for caps and junctions; `None` uses
    /// [`View::node_radius`] for all.
    pub node_radii: Option<&'a [f64]>,
}

/// One colour per face from one segment label per face, with
/// [`bfg_mesh::write::segment_color`] (unlabelled `u32::MAX` is grey).
/// Cost O(F).
///
/// ```
/// use bfg_render::face_colors_from_labels;
/// let c = face_colors_from_labels(&[0, 0, u32::MAX]);
/// assert_eq!(c, vec![[230, 25, 75], [230, 25, 75], [128, 128, 128]]);
/// ```
pub fn face_colors_from_labels(labels: &[u32]) -> Vec<[u8; 3]> {
    labels.iter().map(|&l| segment_color(l)).collect()
}

/// Supersampling factor per axis.
const SS: u32 = 2;
/// Sub-pixel precision of projected vertices: 1/256 of a (supersampled) pixel.
const SUB: i64 = 256;
/// Light not from the lamp.
const AMBIENT: f64 = 0.35;
/// Weight of the Lambert term.
const DIFFUSE: f64 = 0.65;
/// Colour of skeleton edges and of the rim of node dots.
const INK: [u8; 3] = [25, 25, 25];
/// Colour of the halo around skeleton edges.
const HALO: [u8; 3] = [255, 255, 255];
/// No face at this pixel.
const EMPTY: u32 = u32::MAX;

/// Orthonormal camera frame: screen right, screen up, towards the viewer.
struct Camera {
    right: [f64; 3],
    up: [f64; 3],
    toward: [f64; 3],
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn lin(a: f64, u: [f64; 3], b: f64, v: [f64; 3]) -> [f64; 3] {
    [
        a * u[0] + b * v[0],
        a * u[1] + b * v[1],
        a * u[2] + b * v[2],
    ]
}

impl View {
    fn camera(&self) -> Camera {
        // (right, up, toward) at zero yaw and pitch; right × up = toward.
        let (r, u, b) = match self.up {
            Up::X => ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            Up::Y => ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
            Up::Z => ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]),
        };
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        let horizontal = lin(cy, b, sy, r);
        Camera {
            right: lin(cy, r, -sy, b),
            up: lin(-sp, horizontal, cp, u),
            toward: lin(cp, horizontal, sp, u),
        }
    }
}

/// Maps world points to supersampled pixel coordinates: x right, y down,
/// depth growing towards the viewer, all in pixels.
struct Projection {
    cam: Camera,
    centre: [f64; 3],
    scale: f64,
    half: [f64; 2],
}

impl Projection {
    fn fit<'a>(
        cam: Camera,
        points: impl Iterator<Item = &'a [f64; 3]>,
        w: f64,
        h: f64,
        margin: f64,
    ) -> Projection {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in points {
            let q = [dot(*p, cam.right), dot(*p, cam.up), dot(*p, cam.toward)];
            if q.iter().all(|c| c.is_finite()) {
                for k in 0..3 {
                    lo[k] = lo[k].min(q[k]);
                    hi[k] = hi[k].max(q[k]);
                }
            }
        }
        let mut centre = [0.0; 3];
        let mut scale = 1.0;
        if lo[0] <= hi[0] {
            centre = [
                0.5 * (lo[0] + hi[0]),
                0.5 * (lo[1] + hi[1]),
                0.5 * (lo[2] + hi[2]),
            ];
            let m = margin.clamp(0.0, 0.45);
            let (ex, ey) = (hi[0] - lo[0], hi[1] - lo[1]);
            let sx = if ex > 0.0 {
                w * (1.0 - 2.0 * m) / ex
            } else {
                f64::INFINITY
            };
            let sy = if ey > 0.0 {
                h * (1.0 - 2.0 * m) / ey
            } else {
                f64::INFINITY
            };
            let s = sx.min(sy);
            if s.is_finite() && s > 0.0 {
                scale = s;
            }
        }
        Projection {
            cam,
            centre,
            scale,
            half: [0.5 * w, 0.5 * h],
        }
    }

    /// `[x, y, depth]` in pixels, or `None` if not finite.
    fn project(&self, p: [f64; 3]) -> Option<[f64; 3]> {
        let q = [
            self.half[0] + (dot(p, self.cam.right) - self.centre[0]) * self.scale,
            self.half[1] - (dot(p, self.cam.up) - self.centre[1]) * self.scale,
            (dot(p, self.cam.toward) - self.centre[2]) * self.scale,
        ];
        // Far outside (only with a degenerate fit): dropped rather than
        // risking fixed-point overflow.
        let ok = q.iter().all(|c| c.is_finite() && c.abs() < 1e9);
        ok.then_some(q)
    }
}

/// Renders `mesh` with one colour per face and, optionally, a skeleton drawn
/// on top, as seen from `view`.
///
/// Orthographic projection fitted to the mesh and skeleton; triangles are
/// rasterised at twice the resolution (integer edge functions on vertices
/// snapped to 1/256 pixel, `f32` z-buffer), shaded flat with ambient light
/// plus a Lambert term from a lamp attached to the camera (a little above and
/// left of it), two-sided so faces with inverted normals shade like the
/// others; with `view.outline`, pixels next to the background or in front of
/// a depth jump are darkened. The skeleton is drawn over everything, not
/// depth tested, so it shows through the surface: first a thin white halo
/// under all edges, then the edges in dark ink, then the node dots far to
/// near (node colour, with a dark rim from 2 pixels radius up).
/// Finally each 2 × 2 block is averaged.
///
/// Odd input: faces without a colour (past the end of `face_colors`) are
/// grey, extra colours are ignored; triangles with an out-of-range corner or
/// non-finite corner, and degenerate (zero-area on screen) triangles are
/// skipped; an empty mesh gives the background (with the skeleton, if any);
/// a zero width or height gives an empty image.
///
/// Cost: O(V + F + covered pixels) time, 11 bytes per supersampled pixel
/// (44 per output pixel) plus 3 per face; about 0.25 s for a million faces at
/// 640 × 640 (release build).
///
/// ```
/// use bfg_render::{render, SkeletonOverlay, View};
/// use bfg_mesh::TriMesh;
/// // A square in the x-z plane, seen head-on (+z up, camera on −y).
/// let mesh = TriMesh::new(
///     vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 1.0], [0.0, 0.0, 1.0]],
///     vec![[0, 1, 2], [0, 2, 3]],
/// ).unwrap();
/// let nodes = [[0.2, 0.0, 0.5], [0.8, 0.0, 0.5]];
/// let skeleton = SkeletonOverlay {
///     positions: &nodes,
///     edges: &[[0, 1]],
///     node_colors: None,
///     node_radii: None,
/// };
/// let view = View { yaw: 0.0, pitch: 0.0, width: 40, height: 40, ..View::default() };
/// let img = render(&mesh, &[[200, 0, 0], [200, 0, 0]], Some(&skeleton), &view);
/// // Head-on the lamp is 0.93 of full: 200 * (0.35 + 0.65 * 0.93) = 191.
/// assert_eq!(img.pixel(20, 10), Some([191, 0, 0]));
/// assert_eq!(img.pixel(20, 20), Some([25, 25, 25])); // on the skeleton edge
/// assert_eq!(img.pixel(0, 0), Some([255, 255, 255])); // in the margin
/// ```
pub fn render(
    mesh: &TriMesh,
    face_colors: &[[u8; 3]],
    skeleton: Option<&SkeletonOverlay<'_>>,
    view: &View,
) -> Image {
    let (w, h) = (view.width, view.height);
    if w == 0 || h == 0 {
        return Image {
            width: w,
            height: h,
            rgb: Vec::new(),
        };
    }
    let (sw, sh) = ((w * SS) as usize, (h * SS) as usize);
    let cam = view.camera();
    let light = {
        let l = lin(1.0, cam.toward, 0.35, cam.up);
        let l = lin(1.0, l, -0.2, cam.right);
        let n = dot(l, l).sqrt();
        [l[0] / n, l[1] / n, l[2] / n]
    };
    let toward = cam.toward;
    let sk_points = skeleton.map_or(&[][..], |s| s.positions);
    let proj = Projection::fit(
        cam,
        mesh.positions.iter().chain(sk_points),
        sw as f64,
        sh as f64,
        view.margin,
    );

    // Rasterise face ids into the z-buffer.
    let verts: Vec<Option<[i64; 2]>> = mesh
        .positions
        .iter()
        .map(|p| {
            proj.project(*p).map(|q| {
                [
                    (q[0] * SUB as f64).round() as i64,
                    (q[1] * SUB as f64).round() as i64,
                ]
            })
        })
        .collect();
    let depths: Vec<f32> = mesh
        .positions
        .iter()
        .map(|p| proj.project(*p).map_or(0.0, |q| q[2] as f32))
        .collect();
    let mut depth = vec![f32::NEG_INFINITY; sw * sh];
    let mut ids = vec![EMPTY; sw * sh];
    for (f, t) in mesh.triangles.iter().enumerate() {
        let corner = |i: u32| -> Option<([i64; 2], f32)> {
            let v = (*verts.get(i as usize)?)?;
            Some((v, depths[i as usize]))
        };
        let (Some(a), Some(b), Some(c)) = (corner(t[0]), corner(t[1]), corner(t[2])) else {
            continue;
        };
        raster_triangle(a, b, c, f as u32, sw, sh, &mut depth, &mut ids);
    }

    // Flat shading, one colour per face.
    let shaded: Vec<[u8; 3]> = mesh
        .triangles
        .iter()
        .enumerate()
        .map(|(f, t)| {
            let base = face_colors
                .get(f)
                .copied()
                .unwrap_or(bfg_mesh::write::UNLABELLED_COLOR);
            let p = |i: u32| mesh.positions.get(i as usize).copied().unwrap_or([0.0; 3]);
            let n = cross(sub(p(t[1]), p(t[0])), sub(p(t[2]), p(t[0])));
            let len = dot(n, n).sqrt();
            let lambert = if len > 0.0 && len.is_finite() {
                let s = if dot(n, toward) < 0.0 { -1.0 } else { 1.0 };
                (s * dot(n, light) / len).max(0.0)
            } else {
                1.0
            };
            let k = AMBIENT + DIFFUSE * lambert;
            base.map(|c| (f64::from(c) * k).round().clamp(0.0, 255.0) as u8)
        })
        .collect();

    // Resolve to colours, outlining silhouettes and depth jumps.
    let jump = 0.02 * sw.max(sh) as f32;
    let mut hi: Vec<[u8; 3]> = Vec::with_capacity(sw * sh);
    for y in 0..sh {
        for x in 0..sw {
            let i = y * sw + x;
            let id = ids[i];
            if id == EMPTY {
                hi.push(view.background);
                continue;
            }
            let mut c = shaded[id as usize];
            if view.outline {
                let z = depth[i];
                let edge = [(-1i64, 0i64), (1, 0), (0, -1), (0, 1)]
                    .iter()
                    .any(|&(dx, dy)| {
                        let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                        if nx < 0 || ny < 0 || nx >= sw as i64 || ny >= sh as i64 {
                            return true;
                        }
                        let j = ny as usize * sw + nx as usize;
                        ids[j] == EMPTY || depth[j] < z - jump
                    });
                if edge {
                    c = c.map(|v| (u16::from(v) * 3 / 10) as u8);
                }
            }
            hi.push(c);
        }
    }

    if let Some(s) = skeleton {
        draw_skeleton(&mut hi, sw, sh, s, &proj, view);
    }

    // 2 × 2 box filter.
    let mut rgb = Vec::with_capacity(w as usize * h as usize * 3);
    for y in 0..h as usize {
        for x in 0..w as usize {
            let i = 2 * y * sw + 2 * x;
            let q = [hi[i], hi[i + 1], hi[i + sw], hi[i + sw + 1]];
            for k in 0..3 {
                let sum: u16 = q.iter().map(|c| u16::from(c[k])).sum();
                rgb.push(((sum + 2) / 4) as u8);
            }
        }
    }
    Image {
        width: w,
        height: h,
        rgb,
    }
}

/// Z-buffers one triangle given in fixed-point pixel coordinates (`SUB` per
/// pixel) with depths; pixel `(x, y)` is sampled at its centre. Depth grows
/// towards the viewer; ties keep the earlier face.
#[allow(clippy::too_many_arguments)]
fn raster_triangle(
    a: ([i64; 2], f32),
    mut b: ([i64; 2], f32),
    mut c: ([i64; 2], f32),
    id: u32,
    sw: usize,
    sh: usize,
    depth: &mut [f32],
    ids: &mut [u32],
) {
    let edge = |p: [i64; 2], q: [i64; 2], r: [i64; 2]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    let mut area = edge(a.0, b.0, c.0);
    if area == 0 {
        return;
    }
    if area < 0 {
        std::mem::swap(&mut b, &mut c);
        area = -area;
    }
    let (pa, pb, pc) = (a.0, b.0, c.0);
    let half = SUB / 2;
    let lo = |v: i64| (v - half + SUB - 1).div_euclid(SUB);
    let hi = |v: i64| (v - half).div_euclid(SUB);
    let x0 = lo(pa[0].min(pb[0]).min(pc[0])).max(0);
    let x1 = hi(pa[0].max(pb[0]).max(pc[0])).min(sw as i64 - 1);
    let y0 = lo(pa[1].min(pb[1]).min(pc[1])).max(0);
    let y1 = hi(pa[1].max(pb[1]).max(pc[1])).min(sh as i64 - 1);
    if x0 > x1 || y0 > y1 {
        return;
    }
    let start = [x0 * SUB + half, y0 * SUB + half];
    // Barycentric weights (times `area`) of a, b, c at the first sample and
    // their exact integer steps per pixel.
    let mut row = [
        edge(pb, pc, start),
        edge(pc, pa, start),
        edge(pa, pb, start),
    ];
    let dx = [
        (pb[1] - pc[1]) * SUB,
        (pc[1] - pa[1]) * SUB,
        (pa[1] - pb[1]) * SUB,
    ];
    let dy = [
        (pc[0] - pb[0]) * SUB,
        (pa[0] - pc[0]) * SUB,
        (pb[0] - pa[0]) * SUB,
    ];
    let inv = 1.0 / area as f64;
    let (za, zb, zc) = (
        f64::from(a.1) * inv,
        f64::from(b.1) * inv,
        f64::from(c.1) * inv,
    );
    for y in y0..=y1 {
        let mut e = row;
        let base = y as usize * sw;
        for x in x0..=x1 {
            if e[0] >= 0 && e[1] >= 0 && e[2] >= 0 {
                let z = (e[0] as f64 * za + e[1] as f64 * zb + e[2] as f64 * zc) as f32;
                let i = base + x as usize;
                if z > depth[i] {
                    depth[i] = z;
                    ids[i] = id;
                }
            }
            for k in 0..3 {
                e[k] += dx[k];
            }
        }
        for k in 0..3 {
            row[k] += dy[k];
        }
    }
}

/// Paints every supersampled pixel whose centre is within `r` of the segment
/// `p`–`q` (a disc when `p == q`).
fn stamp_segment(
    hi: &mut [[u8; 3]],
    sw: usize,
    sh: usize,
    p: [f64; 2],
    q: [f64; 2],
    r: f64,
    color: [u8; 3],
) {
    if r <= 0.0 {
        return;
    }
    let x0 = ((p[0].min(q[0]) - r - 0.5).floor().max(0.0)) as usize;
    let y0 = ((p[1].min(q[1]) - r - 0.5).floor().max(0.0)) as usize;
    let x1 = (p[0].max(q[0]) + r).ceil().min(sw as f64 - 1.0);
    let y1 = (p[1].max(q[1]) + r).ceil().min(sh as f64 - 1.0);
    if x1 < 0.0 || y1 < 0.0 {
        return;
    }
    let (x1, y1) = (x1 as usize, y1 as usize);
    let d = [q[0] - p[0], q[1] - p[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    for y in y0..=y1 {
        for x in x0..=x1 {
            let c = [x as f64 + 0.5 - p[0], y as f64 + 0.5 - p[1]];
            let t = if len2 > 0.0 {
                ((c[0] * d[0] + c[1] * d[1]) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let e = [c[0] - t * d[0], c[1] - t * d[1]];
            if e[0] * e[0] + e[1] * e[1] <= r * r {
                hi[y * sw + x] = color;
            }
        }
    }
}

/// Draws the skeleton over the supersampled picture: the halos of all edges,
/// then their ink, far to near, then node dots far to near.
fn draw_skeleton(
    hi: &mut [[u8; 3]],
    sw: usize,
    sh: usize,
    s: &SkeletonOverlay<'_>,
    proj: &Projection,
    view: &View,
) {
    let ss = f64::from(SS);
    let nodes: Vec<Option<[f64; 3]>> = s.positions.iter().map(|p| proj.project(*p)).collect();
    let mut edges: Vec<([f64; 3], [f64; 3])> = s
        .edges
        .iter()
        .filter_map(|e| {
            let a = (*nodes.get(e[0] as usize)?)?;
            let b = (*nodes.get(e[1] as usize)?)?;
            Some((a, b))
        })
        .collect();
    edges.sort_by(|x, y| (x.0[2] + x.1[2]).total_cmp(&(y.0[2] + y.1[2])));
    let core = 0.5 * view.line_width.max(0.0) * ss;
    if core > 0.0 {
        // All halos first: a halo drawn after the ink of the edge before it
        // would cut the line at every shared node.
        for (radius, color) in [(core + 0.75 * ss, HALO), (core, INK)] {
            for (a, b) in &edges {
                stamp_segment(hi, sw, sh, [a[0], a[1]], [b[0], b[1]], radius, color);
            }
        }
    }
    {
        let mut order: Vec<(usize, [f64; 3])> = nodes
            .iter()
            .enumerate()
            .filter_map(|(i, n)| Some((i, (*n)?)))
            .collect();
        order.sort_by(|x, y| x.1[2].total_cmp(&y.1[2]));
        for (i, n) in order {
            let fill = s
                .node_colors
                .and_then(|c| c.get(i))
                .copied()
                .unwrap_or([255, 255, 255]);
            let r = s
                .node_radii
                .and_then(|r| r.get(i))
                .copied()
                .unwrap_or(view.node_radius);
            let r = if r.is_finite() { r.max(0.0) * ss } else { 0.0 };
            if r <= 0.0 {
                continue;
            }
            let p = [n[0], n[1]];
            // Small dots (dense pipe nodes) go without a rim, which would
            // otherwise turn a run of them into a black bar.
            if r >= 2.0 * ss {
                stamp_segment(hi, sw, sh, p, p, r + 0.75 * ss, INK);
            }
            stamp_segment(hi, sw, sh, p, p, r, fill);
        }
    }
}

/// Renders a segmented mesh with its skeleton: faces coloured by
/// `face_labels` ([`face_colors_from_labels`]), skeleton nodes coloured by
/// kind ([`bfg_mesh::write::kind_color`]) with dots on caps, junctions and lone
/// nodes only (pipes are the lines between them).
///
/// Cost: as [`render`].
///
/// ```
/// use bfg_mesh::analyse::{analyse, AnalyseOptions, Domain};
/// let mesh = bfg_mesh::shapes::figure(2_000);
/// let a = analyse(&mesh, &AnalyseOptions::default());
/// let faces = a.face_labels(&mesh, Domain::Vertices);
/// let view = bfg_render::View { width: 64, height: 64, ..Default::default() };
/// let img = bfg_render::render_segmented(&mesh, &faces, &a.skeleton, &view);
/// assert_eq!(img.rgb.len(), 64 * 64 * 3);
/// ```
pub fn render_segmented(
    mesh: &TriMesh,
    face_labels: &[u32],
    skeleton: &bfg::Skeleton,
    view: &View,
) -> Image {
    let colors = face_colors_from_labels(face_labels);
    let node_colors: Vec<[u8; 3]> = skeleton
        .kinds()
        .iter()
        .map(|&k| bfg_mesh::write::kind_color(k))
        .collect();
    let node_radii: Vec<f64> = skeleton
        .kinds()
        .iter()
        .map(|&k| {
            if k == bfg::FrontKind::Pipe {
                0.0
            } else {
                view.node_radius + 1.0
            }
        })
        .collect();
    let overlay = SkeletonOverlay {
        positions: skeleton.positions(),
        edges: skeleton.edges(),
        node_colors: Some(&node_colors),
        node_radii: Some(&node_radii),
    };
    render(mesh, &colors, Some(&overlay), view)
}

#[cfg(test)]
mod tests {
    use super::*;

    const WHITE: [u8; 3] = [255, 255, 255];

    /// Head-on, unoutlined 40 × 40 view of shapes in the plane facing the
    /// camera.
    fn flat_view(up: Up) -> View {
        View {
            yaw: 0.0,
            pitch: 0.0,
            up,
            width: 40,
            height: 40,
            outline: false,
            ..View::default()
        }
    }

    fn mesh(positions: Vec<[f64; 3]>, triangles: Vec<[u32; 3]>) -> TriMesh {
        TriMesh::new(positions, triangles).unwrap()
    }

    fn covered(img: &Image, bg: [u8; 3]) -> usize {
        img.rgb.chunks(3).filter(|c| *c != bg).count()
    }

    /// The head-on lamp factor: light = normalize(toward + 0.35 up − 0.2
    /// right), n = toward, so n·l = 1/√1.1625 = 0.927478 and the colour is
    /// scaled by 0.35 + 0.65 · 0.927478 = 0.952861.
    const HEAD_ON: f64 = 0.952_861;

    #[test]
    fn single_triangle_covers_its_half() {
        // Right angle at the origin in the x-z plane: on screen x right, z up.
        // Margin 5 %: the triangle's 1 × 1 box maps to hi-res [4, 76]², so it
        // covers the lower-left half of the 36 × 36 pixel inner square.
        let m = mesh(
            vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
            vec![[0, 1, 2]],
        );
        let img = render(&m, &[[100, 200, 40]], None, &flat_view(Up::Z));
        let shaded = [100.0, 200.0, 40.0].map(|c: f64| (c * HEAD_ON).round() as u8);
        assert_eq!(shaded, [95, 191, 38]);
        // Centroid (1/3, 1/3) -> pixel (2 + 36/3, 38 - 36/3) = (14, 26).
        assert_eq!(img.pixel(14, 26), Some(shaded));
        assert_eq!(img.pixel(3, 36), Some(shaded)); // near the right angle
        for (x, y) in [(0, 0), (39, 0), (0, 39), (39, 39), (30, 8)] {
            assert_eq!(img.pixel(x, y), Some(WHITE), "pixel ({x}, {y})");
        }
        // Half of 36²= 648 pixels, give or take the blended diagonal.
        let n = covered(&img, WHITE);
        assert!((630..=670).contains(&n), "{n} pixels covered");
    }

    #[test]
    fn inverted_normal_shades_the_same() {
        let p = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        let a = render(
            &mesh(p.clone(), vec![[0, 1, 2]]),
            &[[90; 3]],
            None,
            &flat_view(Up::Z),
        );
        let b = render(
            &mesh(p, vec![[0, 2, 1]]),
            &[[90; 3]],
            None,
            &flat_view(Up::Z),
        );
        assert_eq!(a, b);
    }

    #[test]
    fn near_triangle_hides_far_one() {
        // The camera is on −y: the triangle at y = −1 is nearer. The far one
        // is larger, so it shows around the near one.
        let positions = vec![
            [0.2, -1.0, 0.2],
            [0.8, -1.0, 0.2],
            [0.5, -1.0, 0.8],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.5, 1.0, 1.0],
        ];
        let red = [200, 0, 0];
        let blue = [0, 0, 200];
        let view = flat_view(Up::Z);
        let near_first = render(
            &mesh(positions.clone(), vec![[0, 1, 2], [3, 4, 5]]),
            &[red, blue],
            None,
            &view,
        );
        let far_first = render(
            &mesh(positions, vec![[3, 4, 5], [0, 1, 2]]),
            &[blue, red],
            None,
            &view,
        );
        assert_eq!(near_first, far_first);
        let r = [191, 0, 0];
        let b = [0, 0, 191];
        // Centre (0.5, 0.45) -> (20, 38 - 0.45 * 36) = (20, 21.8).
        assert_eq!(near_first.pixel(20, 22), Some(r));
        // (0.5, 0.1): under the near triangle's base, inside the far one.
        assert_eq!(near_first.pixel(20, 34), Some(b));
    }

    #[test]
    fn up_axis_and_yaw_orient_the_picture() {
        // For each camera, a right-angled triangle spanned by the screen's
        // right and up directions lands in the lower-left half.
        let cases = [
            (Up::X, 0.0, [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]),
            (Up::Y, 0.0, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
            (Up::Z, 0.0, [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            // Camera turned 90° to look along −x: +y is to the right.
            (Up::Z, 90f64.to_radians(), [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        ];
        for (up, yaw, right, upv) in cases {
            let m = mesh(vec![[0.0; 3], right, upv], vec![[0, 1, 2]]);
            let view = View {
                yaw,
                ..flat_view(up)
            };
            let img = render(&m, &[[0, 0, 0]], None, &view);
            assert_ne!(img.pixel(6, 33), Some(WHITE), "{up:?} {yaw}");
            assert_eq!(img.pixel(33, 6), Some(WHITE), "{up:?} {yaw}");
        }
    }

    #[test]
    fn skeleton_is_drawn_on_top_of_nearer_faces() {
        // Square at y = 0; the skeleton lies behind it at y = 1.
        let m = mesh(
            vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 0.0, 1.0],
                [0.0, 0.0, 1.0],
            ],
            vec![[0, 1, 2], [0, 2, 3]],
        );
        let nodes = [[0.2, 1.0, 0.5], [0.8, 1.0, 0.5]];
        let colors = [[0, 255, 0], [0, 0, 255]];
        let sk = SkeletonOverlay {
            positions: &nodes,
            edges: &[[0, 1], [0, 7]], // the second names a missing node
            node_colors: Some(&colors),
            node_radii: Some(&[3.0]), // node 1 falls back to View::node_radius
        };
        let view = flat_view(Up::Z);
        let img = render(&m, &[[200, 0, 0]; 2], Some(&sk), &view);
        // Node 0 at (2 + 0.2 * 36, 20) = (9.2, 20); node 1 at (30.8, 20).
        assert_eq!(img.pixel(9, 19), Some([0, 255, 0]));
        assert_eq!(img.pixel(30, 19), Some([0, 0, 255]));
        assert_eq!(img.pixel(20, 19), Some(INK)); // edge, 2 px wide: rows 19-20
        assert_eq!(img.pixel(20, 10), Some([191, 0, 0]));
        // No dots or edges at all: the plain picture.
        let bare = SkeletonOverlay {
            positions: &nodes,
            edges: &[[0, 1]],
            node_colors: None,
            node_radii: None,
        };
        let none = View {
            line_width: 0.0,
            node_radius: 0.0,
            ..view
        };
        assert_eq!(
            render(&m, &[[200, 0, 0]; 2], Some(&bare), &none),
            render(&m, &[[200, 0, 0]; 2], None, &none)
        );
    }

    #[test]
    fn outline_darkens_the_silhouette_only() {
        let m = mesh(
            vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 0.0, 1.0],
                [0.0, 0.0, 1.0],
            ],
            vec![[0, 1, 2], [0, 2, 3]],
        );
        let view = View {
            outline: true,
            ..flat_view(Up::Z)
        };
        let img = render(&m, &[[200, 200, 200]; 2], None, &view);
        // The square spans pixels 2..38; its rim pixel (2, 20) holds one dark
        // hi-res column (0.3 · 191 = 57) and one lit (191): (57·2 + 191·2)/4.
        assert_eq!(img.pixel(2, 20), Some([124; 3]));
        // The shared diagonal is no edge.
        assert_eq!(img.pixel(20, 20), Some([191; 3]));
    }

    #[test]
    fn odd_input_does_not_panic() {
        let view = flat_view(Up::Z);
        // Zero size: empty image.
        let tiny = View { width: 0, ..view };
        let e = render(&TriMesh::default(), &[], None, &tiny);
        assert!(e.rgb.is_empty());
        // Empty mesh: background.
        let bg = render(&TriMesh::default(), &[], None, &view);
        assert_eq!(bg, Image::new(40, 40, WHITE));
        // Out-of-range corner (built by hand, bypassing TriMesh::new), a
        // degenerate triangle and a face without a colour.
        let m = TriMesh {
            positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
            triangles: vec![[0, 1, 9], [0, 0, 1], [0, 1, 2]],
        };
        let img = render(&m, &[[1, 2, 3]], None, &view);
        let grey = (128.0 * HEAD_ON).round() as u8;
        assert_eq!(img.pixel(14, 26), Some([grey; 3]));
    }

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
    fn rendering_is_deterministic() {
        let m = bfg_mesh::shapes::figure(500);
        let labels: Vec<u32> = (0..m.face_count() as u32).map(|f| f % 7).collect();
        let colors = face_colors_from_labels(&labels);
        let nodes = [[0.0, 0.0, 0.0], [5.0, 2.0, 8.0]];
        let sk = SkeletonOverlay {
            positions: &nodes,
            edges: &[[0, 1]],
            node_colors: None,
            node_radii: None,
        };
        let view = View {
            width: 120,
            height: 90,
            ..View::default()
        };
        let png = || {
            let mut out = Vec::new();
            render(&m, &colors, Some(&sk), &view)
                .write_png(&mut out)
                .unwrap();
            out
        };
        let a = png();
        assert_eq!(a, png());
        assert!(a.len() > 100);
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
