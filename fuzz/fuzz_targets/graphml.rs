//! GraphML reader on arbitrary bytes (XML with entities, DTDs, deep
//! nesting, undeclared nodes): never a panic, hang or huge allocation;
//! accepted networks pass `check_network`. The last 4 bytes choose the
//! summary's options.
#![no_main]
use bfg_fuzz::{check_network, Draw};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let cut = data.len().saturating_sub(4);
    if let Ok(net) = bfg_network::read_graphml_bytes(&data[..cut]) {
        check_network(&net, &mut Draw::new(&data[cut..]));
    }
});
