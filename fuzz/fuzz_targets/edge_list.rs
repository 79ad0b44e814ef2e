//! Edge-list reader on arbitrary text, with each id mode (first byte):
//! never a panic or an allocation the input does not justify (index ids up
//! to 10^12 included); accepted networks pass `check_network`.
#![no_main]
use bfg_fuzz::{check_network, Draw};
use bfg_network::{read_edge_list_str, EdgeListOptions, IdMode};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let ids = match mode % 4 {
        0 => IdMode::Auto,
        1 => IdMode::Names,
        2 => IdMode::Index { base: 0 },
        _ => IdMode::Index { base: 1 },
    };
    if let Ok(net) = read_edge_list_str(text, &EdgeListOptions { ids }) {
        check_network(&net, &mut Draw::new(&[mode, mode]));
    }
});
