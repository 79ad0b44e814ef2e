//! Matrix Market reader on arbitrary text (wrong banners, sizes claiming
//! 10^12 rows, entries out of range): never a panic or a huge allocation;
//! accepted networks pass `check_network`.
#![no_main]
use bfg_fuzz::{check_network, Draw};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(net) = bfg_network::read_matrix_market_str(text) {
        check_network(&net, &mut Draw::new(data));
    }
});
