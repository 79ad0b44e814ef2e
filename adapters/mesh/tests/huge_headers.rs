//! Headers claiming 10^12 elements are refused at once, without allocating
//! for the claim: every reader, with a counting global allocator (a test
//! binary of its own with one test, so no other test allocates meanwhile;
//! the pattern of tests/memory.rs). Bytes are deterministic, so the bound
//! is a real assertion; the time is only printed.

use bfg_mesh::read::{read_obj, read_off, read_ply, read_stl};
use bfg_mesh::MeshErrorKind;

#[path = "../../../tests/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::peak_extra;

type Reader = fn(&[u8]) -> Result<bfg_mesh::TriMesh, bfg_mesh::MeshError>;

#[test]
fn headers_claiming_a_trillion_elements_are_refused_without_allocating() {
    const T: u64 = 1_000_000_000_000;
    let ply = |fmt: &str, nv: u64, nf: u64| {
        format!("ply\nformat {fmt} 1.0\nelement vertex {nv}\nproperty float x\nproperty float y\nproperty float z\nelement face {nf}\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n")
            .into_bytes()
    };
    let mut stl = vec![b' '; 80];
    stl.extend(u32::MAX.to_le_bytes());
    stl.extend([0u8; 50]);
    let cases: Vec<(&str, Vec<u8>, Reader)> = vec![
        (
            "OFF vertices",
            format!("OFF\n{T} 1 0\n0 0 0\n").into_bytes(),
            |b| read_off(b),
        ),
        (
            "OFF faces",
            format!("OFF\n3 {T} 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").into_bytes(),
            |b| read_off(b),
        ),
        (
            "OFF polygon",
            format!("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n{T} 0 1 2\n").into_bytes(),
            |b| read_off(b),
        ),
        ("PLY ascii", ply("ascii", T, T), |b| read_ply(b)),
        ("PLY binary LE", ply("binary_little_endian", T, T), |b| {
            read_ply(b)
        }),
        ("PLY binary BE faces", ply("binary_big_endian", 0, T), |b| {
            read_ply(b)
        }),
        ("STL binary", stl, |b| read_stl(b)),
        (
            "OBJ face",
            format!("v 0 0 0\nf 1 1 {T}\n").into_bytes(),
            |b| read_obj(b),
        ),
    ];
    for (name, input, read) in cases {
        let t = std::time::Instant::now();
        let (r, peak) = peak_extra(|| read(&input[..]).map(|_| ()));
        let e = r.expect_err(name);
        println!("{name}: {e} (peak {peak} bytes, {:?})", t.elapsed());
        assert!(
            matches!(
                e.kind(),
                MeshErrorKind::UnexpectedEof
                    | MeshErrorKind::CountMismatch
                    | MeshErrorKind::IndexOutOfRange
                    | MeshErrorKind::InvalidHeader
                    | MeshErrorKind::TooLarge
            ),
            "{name}: {e}"
        );
        // The readers reserve at most 2^16 elements from a header: 2^16
        // positions of 24 bytes are 1.5 MiB; 4 MiB covers that, the line
        // buffer and the parser state, and is a millionth of the claim.
        assert!(peak < 4 << 20, "{name}: {peak} bytes");
    }
}
