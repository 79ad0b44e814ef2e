//! OBJ reader on arbitrary bytes: never a panic, and any accepted mesh
//! passes `check_mesh`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(m) = bfg_mesh::read::read_obj(data) {
        bfg_fuzz::check_mesh(&m);
    }
});
