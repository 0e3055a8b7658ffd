//! A gRPC `Predict` message as the server's codec takes it: counted on the wire, decoded,
//! validated, rasterised.
#![no_main]

use libfuzzer_sys::fuzz_target;
use maip_api::prescan::Prescan;
use maip_api::v1 as pb;
use prost::Message;

fuzz_target!(|wire: &[u8]| {
    maip_fuzz::fixture();
    if pb::PredictRequest::prescan(wire).is_err() {
        return;
    }
    if let Ok(req) = pb::PredictRequest::decode(wire) {
        maip_fuzz::request(&req);
    }
});
