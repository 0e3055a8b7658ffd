//! A `/v1/predict` body as the HTTP handler takes it: counted, parsed, validated, rasterised.
#![no_main]

use libfuzzer_sys::fuzz_target;
use maip_api::v1 as pb;

fuzz_target!(|body: &[u8]| {
    maip_fuzz::fixture();
    if maip_api::prescan::json_request(body).is_err() {
        return;
    }
    if let Ok(req) = serde_json::from_slice::<pb::PredictRequest>(body) {
        maip_fuzz::request(&req);
    }
});
