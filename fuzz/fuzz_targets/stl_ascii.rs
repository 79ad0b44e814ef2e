//! ASCII STL reader: the input after `solid fuzz\n` (first byte even) or
//! as it is. Never a panic; accepted meshes pass `check_mesh`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let file = match data.split_first() {
        Some((b, rest)) if b % 2 == 0 => [&b"solid fuzz\n"[..], rest].concat(),
        _ => data.to_vec(),
    };
    if let Ok(m) = bfg_mesh::read::read_stl(&file[..]) {
        bfg_fuzz::check_mesh(&m);
    }
});
