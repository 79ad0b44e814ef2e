//! OFF reader on arbitrary bytes: never a panic; read whole and in small
//! chunks (the block lexer's refills and carried-over lines everywhere) it
//! gives the same mesh or the same error; any accepted mesh passes
//! `check_mesh`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    bfg_fuzz::same_in_chunks(data, |r| bfg_mesh::read::read_off(r));
});
