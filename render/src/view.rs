//! The camera: which axis is up ([`Up`]), the [`View`] (orientation, size,
//! style) and the orthographic projection fitted to the mesh.

use bfg::vec3::{dot, lin};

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

/// Camera and style of [`render`](crate::render()).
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

/// Orthonormal camera frame: screen right, screen up, towards the viewer.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Camera {
    pub(crate) right: [f64; 3],
    pub(crate) up: [f64; 3],
    pub(crate) toward: [f64; 3],
}

impl View {
    /// The camera frame of this view's yaw, pitch and up axis.
    pub(crate) fn camera(&self) -> Camera {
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
pub(crate) struct Projection {
    cam: Camera,
    centre: [f64; 3],
    scale: f64,
    half: [f64; 2],
}

impl Projection {
    /// Fits the projection of `points` (non-finite ones ignored) into a
    /// `w × h` picture less `margin` on each side, centred; a single point
    /// or no point at all gets scale 1.
    pub(crate) fn fit<'a>(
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
    pub(crate) fn project(&self, p: [f64; 3]) -> Option<[f64; 3]> {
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
