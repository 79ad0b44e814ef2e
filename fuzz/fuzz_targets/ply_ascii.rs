//! ASCII PLY reader: the input is the body of one of the header templates
//! (with drawn, sometimes absurd, counts), or with the first byte odd and
//! above 200, the whole file. Never a panic; accepted meshes pass
//! `check_mesh`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let file = bfg_fuzz::ply_input(data, |_| "ascii");
    if let Ok(m) = bfg_mesh::read::read_ply(&file[..]) {
        bfg_fuzz::check_mesh(&m);
    }
});
