//! Compiles `proto/maip/v1/predictor.proto` into OUT_DIR (server and client stubs) and writes
//! its file-descriptor set for gRPC reflection. `protoc` comes from protoc-bin-vendored, so a
//! bare machine needs no system protobuf compiler.
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let protoc = protoc_bin_vendored::protoc_bin_path()?;
    // SAFETY: the build script is single-threaded here; nothing else reads the environment yet.
    #[allow(unsafe_code)]
    unsafe {
        std::env::set_var("PROTOC", protoc)
    };
    let out = PathBuf::from(std::env::var("OUT_DIR")?);
    tonic_prost_build::configure()
        // Malformed messages are INVALID_ARGUMENT, not prost's INTERNAL.
        .codec_path("crate::serve::grpc::codec::StrictCodec")
        .file_descriptor_set_path(out.join("maip_v1_descriptor.bin"))
        .compile_protos(&["proto/maip/v1/predictor.proto"], &["proto"])?;
    println!("cargo:rerun-if-changed=proto");
    Ok(())
}
