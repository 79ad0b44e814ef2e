//! Binary STL reader: an 80-byte header, then a triangle count that is
//! right for the body (first byte % 3 == 0), drawn from the input (sometimes
//! 4·10^9), or the input as the whole file. Never a panic; accepted meshes
//! pass `check_mesh`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let file = match mode % 3 {
        2 => rest.to_vec(),
        m => {
            let (count, body) = if m == 0 || rest.len() < 4 {
                ((rest.len() / 50) as u32, rest)
            } else {
                (
                    u32::from_le_bytes(rest[..4].try_into().unwrap()),
                    &rest[4..],
                )
            };
            let mut f = vec![b' '; 80];
            f[..10].copy_from_slice(b"binary stl");
            f.extend(count.to_le_bytes());
            f.extend_from_slice(body);
            f
        }
    };
    if let Ok(m) = bfg_mesh::read::read_stl(&file[..]) {
        bfg_fuzz::check_mesh(&m);
    }
});
