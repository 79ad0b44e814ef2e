//! The PLY header, parsed by `ply-rs-bw`, and where the mesh data is in it.

use ply_rs_bw::ply::{ElementDef, Header, PropertyAccess, PropertyType, ScalarType};

use crate::{Location, MeshError, MeshErrorKind as Kind};

/// A `ply-rs-bw` header error as a [`MeshError`] at its line.
pub(super) fn header_error(e: &ply_rs_bw::parser::ParseError) -> MeshError {
    let text = e.to_string();
    match e.line() {
        Some(l) => {
            let prefix = format!("Line {l}: ");
            let msg = text.strip_prefix(&prefix).unwrap_or(&text);
            MeshError::new(
                Kind::InvalidHeader,
                Some(Location::Line(l)),
                format!("invalid PLY header: {msg}"),
            )
        }
        None => MeshError::new(
            Kind::InvalidHeader,
            None,
            format!("invalid PLY header: {text}"),
        ),
    }
}

/// Where the mesh data is in the header: element indices and the property
/// positions inside them.
pub(super) struct Layout {
    /// Index of the `vertex` element and of its `x`, `y`, `z` properties.
    pub(super) vertex: (usize, [usize; 3]),
    /// Index of the `face` element and of its index-list property.
    pub(super) face: Option<(usize, usize)>,
}

impl Layout {
    pub(super) fn new(header: &Header) -> Result<Layout, String> {
        let elements: Vec<&ElementDef> = header.elements.values().collect();
        let Some(vi) = elements.iter().position(|e| e.name == "vertex") else {
            return Err("the PLY header has no 'vertex' element".into());
        };
        let v = elements[vi];
        let mut xyz = [0; 3];
        for (k, name) in ["x", "y", "z"].iter().enumerate() {
            let Some(p) = v.properties.get_index_of(*name) else {
                return Err(format!("the 'vertex' element has no property '{name}'"));
            };
            if !matches!(v.properties[p].data_type, PropertyType::Scalar(_)) {
                return Err(format!(
                    "vertex property '{name}' is a list: expected a scalar number"
                ));
            }
            xyz[k] = p;
        }
        let face = match elements.iter().position(|e| e.name == "face") {
            None => None,
            Some(fi) => {
                let f = elements[fi];
                let Some(p) = f
                    .properties
                    .get_index_of("vertex_indices")
                    .or_else(|| f.properties.get_index_of("vertex_index"))
                else {
                    return Err(
                        "the 'face' element has no list property 'vertex_indices' or 'vertex_index'"
                            .into(),
                    );
                };
                match &f.properties[p].data_type {
                    PropertyType::List(count, item) if is_int(count) && is_int(item) => {}
                    t => {
                        return Err(format!(
                            "face property '{}' has type {t:?}: expected a list of integers with an integer count",
                            f.properties[p].name
                        ))
                    }
                }
                Some((fi, p))
            }
        };
        // Every list count type must be an integer for the payload to be
        // readable at all.
        for e in &elements {
            for p in e.properties.values() {
                if let PropertyType::List(c, _) = &p.data_type {
                    if !is_int(c) {
                        return Err(format!(
                            "property '{}' of element '{}' has a list count of type {c:?}: expected an integer type",
                            p.name, e.name
                        ));
                    }
                }
            }
        }
        Ok(Layout {
            vertex: (vi, xyz),
            face,
        })
    }
}

fn is_int(t: &ScalarType) -> bool {
    !matches!(t, ScalarType::Float | ScalarType::Double)
}

/// An element whose properties are all ignored: the element type of the
/// header parse, and how the ASCII decoder skips elements other than the
/// vertices and faces.
pub(super) struct Skip;

impl PropertyAccess for Skip {
    fn new() -> Self {
        Skip
    }
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::*;
    use crate::Location;

    #[test]
    fn bad_headers() {
        let (l, m) = ply_err(b"");
        assert_eq!(l, None);
        assert!(m.contains("invalid PLY header"), "{m}");
        let (l, m) = ply_err(
            ASCII
                .replace("element vertex 5", "element vertex -5")
                .as_bytes(),
        );
        assert_eq!(l, Some(Location::Line(4)));
        assert!(m.contains("invalid PLY header"), "{m}");
        let (_, m) = ply_err(ASCII.replace("property int z", "property int w").as_bytes());
        assert_eq!(m, "the 'vertex' element has no property 'z'");
        let (_, m) = ply_err(ASCII.replace("vertex_indices", "corners").as_bytes());
        assert!(m.contains("no list property 'vertex_indices'"), "{m}");
        let (_, m) = ply_err(ASCII.replace("element vertex", "element point").as_bytes());
        assert_eq!(m, "the PLY header has no 'vertex' element");
        let (_, m) = ply_err(
            ASCII
                .replace("list uchar uint", "list float uint")
                .as_bytes(),
        );
        assert!(m.contains("expected a list of integers"), "{m}");
        let garbage: Vec<u8> = (0..=255u8).rev().cycle().take(3000).collect();
        assert!(ply_err(&garbage).1.contains("invalid PLY header"));
        let (l, _) = ply_err(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
        assert!(matches!(l, Some(Location::Line(_))), "{l:?}");
    }
}
