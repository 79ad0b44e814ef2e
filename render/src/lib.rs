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
//!
//! The code is split by concern (private modules; everything public is
//! re-exported here): `image` ([`Image`], PNG, blit), `font` (the 5×7
//! bitmap font of [`Image::draw_text`]), `view` ([`View`], [`Up`], the
//! fitted orthographic projection), `raster` (the triangle rasteriser and
//! z-buffer), `skeleton` ([`SkeletonOverlay`] and how it is drawn), and this
//! file: [`render`], its shading and resolve passes, [`render_segmented`]
//! and [`render_overlay`] (several meshes in one picture, one colour each).

mod font;
mod image;
mod raster;
mod skeleton;
mod view;

pub use image::Image;
pub use skeleton::SkeletonOverlay;
pub use view::{Up, View};

use bfg::vec3::{cross, dot, lin, norm, sub};
use bfg_mesh::write::segment_color;
use bfg_mesh::TriMesh;

use raster::{ZBuffer, EMPTY, SS};
use skeleton::draw_skeleton;
use view::Projection;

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

/// Light not from the lamp.
const AMBIENT: f64 = 0.35;
/// Weight of the Lambert term.
const DIFFUSE: f64 = 0.65;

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
        let n = norm(l);
        [l[0] / n, l[1] / n, l[2] / n]
    };
    let sk_points = skeleton.map_or(&[][..], |s| s.positions);
    let proj = Projection::fit(
        cam,
        mesh.positions().iter().chain(sk_points),
        sw as f64,
        sh as f64,
        view.margin,
    );
    let z = ZBuffer::rasterise(mesh, &proj, sw, sh);
    let shaded = shade_faces(mesh, face_colors, cam.toward, light);
    let mut hi = resolve(&z, &shaded, view);
    if let Some(s) = skeleton {
        draw_skeleton(&mut hi, sw, sh, s, &proj, view);
    }
    downsample(&hi, w, h)
}

/// Flat shading, one colour per face: the face's colour (grey past the end
/// of `face_colors`) times ambient plus Lambert light from `light`, the
/// normal turned towards the viewer (`toward`) so both sides shade alike;
/// full light for a degenerate face.
fn shade_faces(
    mesh: &TriMesh,
    face_colors: &[[u8; 3]],
    toward: [f64; 3],
    light: [f64; 3],
) -> Vec<[u8; 3]> {
    mesh.triangles()
        .iter()
        .enumerate()
        .map(|(f, t)| {
            let base = face_colors
                .get(f)
                .copied()
                .unwrap_or(bfg_mesh::write::UNLABELLED_COLOR);
            let p = |i: u32| {
                mesh.positions()
                    .get(i as usize)
                    .copied()
                    .unwrap_or([0.0; 3])
            };
            let n = cross(sub(p(t[1]), p(t[0])), sub(p(t[2]), p(t[0])));
            let len = norm(n);
            let lambert = if len > 0.0 && len.is_finite() {
                let s = if dot(n, toward) < 0.0 { -1.0 } else { 1.0 };
                (s * dot(n, light) / len).max(0.0)
            } else {
                1.0
            };
            let k = AMBIENT + DIFFUSE * lambert;
            base.map(|c| (f64::from(c) * k).round().clamp(0.0, 255.0) as u8)
        })
        .collect()
}

/// The supersampled picture: each pixel's face colour from `shaded` or the
/// background; with `view.outline`, pixels next to the background, the
/// border or a depth jump of 2 % of the picture size are darkened to 30 %.
fn resolve(z: &ZBuffer, shaded: &[[u8; 3]], view: &View) -> Vec<[u8; 3]> {
    let ids = &z.ids;
    resolve_by(z.width, z.height, &z.depth, view, |i| {
        (ids[i] != EMPTY).then(|| shaded[ids[i] as usize])
    })
}

/// [`resolve`] for any picture: `color(i)` is the colour of supersampled
/// pixel `i` (row by row, `sw` a row) or `None` for the background, `depth`
/// its depth; the outline rule is [`resolve`]'s.
fn resolve_by(
    sw: usize,
    sh: usize,
    depth: &[f32],
    view: &View,
    color: impl Fn(usize) -> Option<[u8; 3]>,
) -> Vec<[u8; 3]> {
    let jump = 0.02 * sw.max(sh) as f32;
    let covered: Vec<Option<[u8; 3]>> = (0..sw * sh).map(color).collect();
    let mut hi: Vec<[u8; 3]> = Vec::with_capacity(sw * sh);
    for y in 0..sh {
        for x in 0..sw {
            let i = y * sw + x;
            let Some(mut c) = covered[i] else {
                hi.push(view.background);
                continue;
            };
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
                        covered[j].is_none() || depth[j] < z - jump
                    });
                if edge {
                    c = c.map(|v| (u16::from(v) * 3 / 10) as u8);
                }
            }
            hi.push(c);
        }
    }
    hi
}

/// The `w × h` image of the supersampled picture `hi` (`SS · w` pixels a
/// row): each 2 × 2 block averaged, rounded.
fn downsample(hi: &[[u8; 3]], w: u32, h: u32) -> Image {
    let sw = (w * SS) as usize;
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

/// Depth within which the surfaces of two layers of [`render_overlay`]
/// count as coincident, as a fraction of the larger picture side.
pub const OVERLAY_COINCIDENT: f64 = 0.005;

/// Width of the hatching stripes of [`render_overlay`] in output pixels.
const HATCH: usize = 4;

/// Renders several meshes in one picture, each in one colour, to show how
/// well they lie on each other (e.g. an alignment's target and the source
/// moved onto it).
///
/// One orthographic projection is fitted to all layers together, each layer
/// is rasterised into its own z-buffer and shaded as [`render`] shades it
/// (flat, two-sided, the camera's lamp). At each supersampled pixel the
/// nearest layer wins; every layer whose surface lies within
/// [`OVERLAY_COINCIDENT`] of the picture size behind it counts as
/// coincident, and coincident layers share the pixel in diagonal stripes
/// 4 output pixels wide (stripe `k` shows the `k mod n`-th of the `n`
/// coincident layers, in the order given). So where two meshes agree the
/// surface is hatched in both colours, and where they do not, each shows in
/// its own colour. Silhouettes are outlined as in [`render`] (with
/// `view.outline`), from the nearest depth of all layers.
///
/// Odd input: no layers or only empty meshes give the background; a zero
/// width or height gives an empty image; degenerate triangles are skipped.
/// Deterministic like [`render`]: the same inputs give the same bytes.
///
/// Cost: O(layers · (V + F + covered pixels)) time; 8 bytes per layer and
/// 4 more per supersampled pixel, plus 3 bytes per face.
///
/// ```
/// use bfg_render::{render_overlay, View};
/// let a = bfg_mesh::shapes::tetrahedron();
/// let view = View { width: 64, height: 64, ..View::default() };
/// let img = render_overlay(&[(&a, [40, 110, 220]), (&a, [235, 130, 30])], &view);
/// assert_eq!(img.rgb.len(), 64 * 64 * 3);
/// // The same mesh twice: hatched, so both the blue and the orange show.
/// let blue = |p: &[u8]| u16::from(p[2]) > u16::from(p[0]) + 60;
/// let orange = |p: &[u8]| u16::from(p[0]) > u16::from(p[2]) + 60;
/// assert!(img.rgb.chunks(3).any(blue) && img.rgb.chunks(3).any(orange));
/// ```
pub fn render_overlay(layers: &[(&TriMesh, [u8; 3])], view: &View) -> Image {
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
        let n = norm(l);
        [l[0] / n, l[1] / n, l[2] / n]
    };
    let proj = Projection::fit(
        cam,
        layers.iter().flat_map(|(m, _)| m.positions().iter()),
        sw as f64,
        sh as f64,
        view.margin,
    );
    let buffers: Vec<ZBuffer> = layers
        .iter()
        .map(|(m, _)| ZBuffer::rasterise(m, &proj, sw, sh))
        .collect();
    let shaded: Vec<Vec<[u8; 3]>> = layers
        .iter()
        .map(|(m, c)| shade_faces(m, &vec![*c; m.face_count()], cam.toward, light))
        .collect();
    let near: Vec<f32> = (0..sw * sh)
        .map(|i| {
            buffers
                .iter()
                .map(|z| z.depth[i])
                .fold(f32::NEG_INFINITY, f32::max)
        })
        .collect();
    let tol = (OVERLAY_COINCIDENT * sw.max(sh) as f64) as f32;
    let stripe = HATCH * SS as usize;
    let hi = resolve_by(sw, sh, &near, view, |i| {
        let z = near[i];
        if z == f32::NEG_INFINITY {
            return None;
        }
        // The coincident layers, in order; the nearest is always one.
        let coincident = || {
            buffers
                .iter()
                .enumerate()
                .filter(move |(_, b)| b.ids[i] != EMPTY && b.depth[i] >= z - tol)
        };
        let n = coincident().count();
        let (x, y) = (i % sw, i / sw);
        let k = ((x + y) / stripe) % n;
        let (layer, b) = coincident().nth(k)?;
        Some(shaded[layer][b.ids[i] as usize])
    });
    downsample(&hi, w, h)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skeleton::INK;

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

    /// The unit square in the x-z plane (facing the camera at zero yaw and
    /// pitch with +z up), as two triangles.
    fn unit_square() -> TriMesh {
        mesh(
            vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [1.0, 0.0, 1.0],
                [0.0, 0.0, 1.0],
            ],
            vec![[0, 1, 2], [0, 2, 3]],
        )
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
        let m = unit_square();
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
        let m = unit_square();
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
        // A degenerate triangle and a face without a colour (out-of-range
        // corners cannot be built: TriMesh::new rejects them).
        let m = mesh(
            vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
            vec![[0, 0, 1], [0, 1, 2]],
        );
        let img = render(&m, &[[1, 2, 3]], None, &view);
        let grey = (128.0 * HEAD_ON).round() as u8;
        assert_eq!(img.pixel(14, 26), Some([grey; 3]));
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

    /// `unit_square` moved by `d`.
    fn square_at(d: [f64; 3]) -> TriMesh {
        let (p, t) = unit_square().into_parts();
        let p = p
            .into_iter()
            .map(|q| [q[0] + d[0], q[1] + d[1], q[2] + d[2]])
            .collect();
        mesh(p, t)
    }

    fn count(img: &Image, c: [u8; 3]) -> usize {
        img.rgb.chunks(3).filter(|p| *p == c).count()
    }

    const BLUE: [u8; 3] = [0, 0, 200];
    const ORANGE: [u8; 3] = [200, 100, 0];

    #[test]
    fn overlay_of_one_layer_is_the_plain_render() {
        let m = bfg_mesh::shapes::figure(500);
        for outline in [false, true] {
            let view = View {
                width: 90,
                height: 70,
                outline,
                ..View::default()
            };
            let plain = render(&m, &vec![BLUE; m.face_count()], None, &view);
            assert_eq!(render_overlay(&[(&m, BLUE)], &view), plain);
        }
    }

    #[test]
    fn overlay_nearer_layer_hides_the_farther() {
        // The camera is on −y: the square at y = 0 is in front of the one at
        // y = 0.5 (36 supersampled pixels behind, far beyond the tolerance).
        let front = square_at([0.0; 3]);
        let back = square_at([0.0, 0.5, 0.0]);
        let view = flat_view(Up::Z);
        let blue = BLUE.map(|c| (f64::from(c) * HEAD_ON).round() as u8);
        for layers in [
            [(&front, BLUE), (&back, ORANGE)],
            [(&back, ORANGE), (&front, BLUE)],
        ] {
            let img = render_overlay(&layers, &view);
            assert_eq!(img.pixel(20, 20), Some(blue));
            assert_eq!(count(&img, blue), 36 * 36);
        }
    }

    #[test]
    fn overlay_hatches_coincident_surfaces() {
        let view = flat_view(Up::Z);
        let shade = |c: [u8; 3]| c.map(|v| (f64::from(v) * HEAD_ON).round() as u8);
        let (blue, orange) = (shade(BLUE), shade(ORANGE));
        // The same square twice: stripes of both colours, about half each
        // (pixels on a stripe border blend the two).
        let a = square_at([0.0; 3]);
        let img = render_overlay(&[(&a, BLUE), (&a, ORANGE)], &view);
        let (nb, no) = (count(&img, blue), count(&img, orange));
        assert!(nb > 400 && no > 400, "{nb} blue, {no} orange");
        assert_eq!(covered(&img, WHITE), 36 * 36);
        // Output pixel (x, y) covers supersampled pixels with x + y from
        // 2(x + y) to 2(x + y) + 2; the stripe is that sum / 8: (2, 2) is
        // stripe 1 (the second layer), (5, 3) stripe 2 (the first).
        assert_eq!(img.pixel(2, 2), Some(orange));
        assert_eq!(img.pixel(5, 3), Some(blue));
        // Shifted sideways by half its width in its own plane: the left
        // third is the first layer only, the right third the second only,
        // the middle hatched.
        let b = square_at([0.5, 0.0, 0.0]);
        let img = render_overlay(&[(&a, BLUE), (&b, ORANGE)], &view);
        // Box 1.5 × 1 fitted to 36 pixels wide: x = 2 + 24 · world x.
        assert_eq!(img.pixel(6, 20), Some(blue));
        assert_eq!(img.pixel(34, 20), Some(orange));
        let mid: Vec<_> = (16..24).map(|x| img.pixel(x, 20).unwrap()).collect();
        assert!(mid.contains(&blue) && mid.contains(&orange), "{mid:?}");
    }

    #[test]
    fn overlay_odd_input_and_determinism() {
        let view = flat_view(Up::Z);
        assert_eq!(render_overlay(&[], &view), Image::new(40, 40, WHITE));
        let empty = TriMesh::default();
        assert_eq!(
            render_overlay(&[(&empty, BLUE)], &view),
            Image::new(40, 40, WHITE)
        );
        let tiny = View { height: 0, ..view };
        assert!(render_overlay(&[(&empty, BLUE)], &tiny).rgb.is_empty());
        let m = bfg_mesh::shapes::figure(500);
        let n = bfg_mesh::shapes::star(4, 500);
        let png = || {
            let mut out = Vec::new();
            render_overlay(&[(&m, BLUE), (&n, ORANGE)], &View::default())
                .write_png(&mut out)
                .unwrap();
            out
        };
        assert_eq!(png(), png());
    }
}
