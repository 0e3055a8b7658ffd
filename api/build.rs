//! Generates the wire layer from `../proto/maip/v1/predictor.proto` (the repository's top-level `proto/`), the one source of the API:
//!
//! 1. `protoc` (from protoc-bin-vendored: a bare machine needs no system protobuf compiler)
//!    writes the file-descriptor set, which gRPC reflection serves and steps 2–3 read;
//! 2. tonic-prost-build writes the messages and the client stubs, with `utoipa::ToSchema`
//!    derived (behind the `openapi` feature) under the names and types the JSON mapping uses,
//!    then in a second pass the server stubs, with `Predict`'s answer taken as bytes encoded
//!    ahead of time (`src/encoded.rs`);
//! 3. pbjson-build writes their proto3 JSON mapping (serde), which is then made to write
//!    non-finite doubles as the mapping's "NaN" / "Infinity" / "-Infinity" strings (pbjson
//!    writes JSON `null`, which no parser reads back as a number) and to read numbers through
//!    `crate::json::Number` (pbjson's own formats an error message for every number it reads).
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

use prost::Message;
use prost_types::field_descriptor_proto::{Label, Type};
use prost_types::{DescriptorProto, FileDescriptorSet};

const PROTO: &str = "../proto/maip/v1/predictor.proto";
const PACKAGE: &str = "maip.v1";

type BuildResult<T> = Result<T, Box<dyn std::error::Error>>;

fn main() -> BuildResult<()> {
    println!("cargo:rerun-if-changed=../proto");
    let out = PathBuf::from(std::env::var("OUT_DIR")?);
    let descriptor_path = out.join("maip_v1_descriptor.bin");
    let status = Command::new(protoc_bin_vendored::protoc_bin_path()?)
        .args([
            "--include_imports",
            "--include_source_info",
            "-I",
            "../proto",
            "-o",
        ])
        .arg(&descriptor_path)
        .arg(PROTO)
        .status()?;
    if !status.success() {
        return Err(format!("protoc failed on {PROTO}: {status}").into());
    }
    let bytes = std::fs::read(&descriptor_path)?;
    let fds = FileDescriptorSet::decode(bytes.as_slice())?;

    let mut tonic = tonic_prost_build::configure()
        // A message that does not decode is INVALID_ARGUMENT, not prost's INTERNAL.
        .codec_path("crate::codec::StrictCodec");
    let inputs = inputs(&fds);
    for file in fds.file.iter().filter(|f| f.package() == PACKAGE) {
        for message in &file.message_type {
            tonic = schema_attributes(tonic, message, inputs.contains(message.name()));
        }
        for e in &file.enum_type {
            let path = format!(".{PACKAGE}.{}", e.name());
            tonic = tonic.enum_attribute(
                &path,
                "#[cfg_attr(feature = \"openapi\", derive(utoipa::ToSchema))]",
            );
            // The JSON mapping names an enum value by its proto name (SIGNAL_COLOUR_RED).
            for v in &e.value {
                tonic = tonic.field_attribute(
                    format!("{path}.{}", v.name()),
                    format!(
                        "#[cfg_attr(feature = \"openapi\", schema(rename = \"{}\"))]",
                        v.name()
                    ),
                );
            }
        }
    }
    // The messages and the client stubs here; the server stubs below.
    tonic.build_server(false).compile_fds(fds.clone())?;
    // The server stubs, every message taken from the first pass but for `Predict`'s answer,
    // which the server sends encoded ahead of time (src/encoded.rs); into a directory of their
    // own, as the file has the same name.
    let server = out.join("server");
    std::fs::create_dir_all(&server)?;
    tonic_prost_build::configure()
        .codec_path("crate::codec::StrictCodec")
        .build_client(false)
        .extern_path(format!(".{PACKAGE}"), "crate::v1")
        .extern_path(
            format!(".{PACKAGE}.PredictResponse"),
            "crate::encoded::EncodedPredictResponse",
        )
        .out_dir(&server)
        .compile_fds(fds.clone())?;

    pbjson_build::Builder::new()
        .register_descriptors(&bytes)?
        // Every field, defaults included: an answer always has the same keys.
        .emit_fields()
        .build(&[format!(".{PACKAGE}")])?;
    let serde = out.join(format!("{PACKAGE}.serde.rs"));
    proto3_doubles(&serde, &fds)?;
    direct_numbers(&serde)?;
    Ok(())
}

/// pbjson reads every number through an untagged enum (a string, else the number): serde
/// buffers the value, tries the string first and formats that failure's message — the float
/// written out — before taking the number. Reading a 29-vehicle answer (8 700 points) spent
/// most of its time there. `crate::json::Number` reads the same two forms with one visitor.
fn direct_numbers(path: &Path) -> BuildResult<()> {
    let text = std::fs::read_to_string(path)?;
    let from = "::pbjson::private::NumberDeserialize";
    if !text.contains(from) {
        return Err(format!("pbjson's output changed: no `{from}` to replace").into());
    }
    std::fs::write(path, text.replace(from, "crate::json::Number"))?;
    Ok(())
}

/// The messages a client sends: the RPCs' inputs and the messages they hold.
fn inputs(fds: &FileDescriptorSet) -> BTreeSet<String> {
    let files: Vec<_> = fds.file.iter().filter(|f| f.package() == PACKAGE).collect();
    let message = |name: &str| {
        files
            .iter()
            .flat_map(|f| &f.message_type)
            .find(|m| m.name() == name)
    };
    let short = |t: &str| t.rsplit('.').next().unwrap_or_default().to_owned();
    let mut todo: Vec<String> = files
        .iter()
        .flat_map(|f| &f.service)
        .flat_map(|s| &s.method)
        .map(|m| short(m.input_type()))
        .collect();
    let mut seen = BTreeSet::new();
    while let Some(name) = todo.pop() {
        if let Some(m) = message(&name).filter(|_| seen.insert(name.clone())) {
            todo.extend(
                m.field
                    .iter()
                    .filter(|f| f.r#type() == Type::Message)
                    .map(|f| short(f.type_name())),
            );
        }
    }
    seen
}

/// ToSchema under the JSON mapping's names (lowerCamelCase) and types: 64-bit integers are
/// strings, enums their names. What a client sends may leave any field out (it is then its
/// default); what the server answers has every field (`emit_fields`), its messages included.
fn schema_attributes(
    mut b: tonic_prost_build::Builder,
    m: &DescriptorProto,
    input: bool,
) -> tonic_prost_build::Builder {
    let path = format!(".{PACKAGE}.{}", m.name());
    // A oneof's JSON is its set member's key in the parent, which a derived schema cannot
    // say; such messages (PredictStreamResponse) are gRPC-only and get none.
    if m.field
        .iter()
        .any(|f| f.oneof_index.is_some() && !f.proto3_optional())
    {
        return b;
    }
    b = b.message_attribute(
        &path,
        "#[cfg_attr(feature = \"openapi\", derive(utoipa::ToSchema), schema(rename_all = \"camelCase\"))]",
    );
    for f in &m.field {
        let optional =
            f.proto3_optional() || (f.label() == Label::Optional && f.r#type() == Type::Message);
        let short = f.type_name().rsplit('.').next().unwrap_or_default();
        let value_type = match f.r#type() {
            Type::Uint64 | Type::Int64 | Type::Sint64 | Type::Fixed64 | Type::Sfixed64 => {
                Some("String")
            }
            Type::Enum => Some(short),
            // The JSON mapping's bytes are a base64 string.
            Type::Bytes => Some("String"),
            // An answer's message fields are always set.
            Type::Message if !input && f.label() != Label::Repeated => Some(short),
            _ => None,
        };
        let mut schema = vec![];
        if let Some(t) = value_type {
            let t = match (f.label() == Label::Repeated, optional && input) {
                (true, _) => format!("Vec<{t}>"),
                (false, true) => format!("Option<{t}>"),
                (false, false) => t.to_owned(),
            };
            schema.push(format!("value_type = {t}"));
        }
        if f.r#type() == Type::Bytes {
            schema.push("format = Byte".to_owned());
        }
        schema.push(format!("required = {}", !input && !f.proto3_optional()));
        b = b.field_attribute(
            format!("{path}.{}", f.name()),
            format!(
                "#[cfg_attr(feature = \"openapi\", schema({}))]",
                schema.join(", ")
            ),
        );
    }
    b
}

/// pbjson serialises a double with serde's `f64`, which serde_json writes as `null` when it
/// is not finite; proto3 JSON writes "NaN", "Infinity", "-Infinity". Each double field's
/// `serialize_field` call in the generated file is routed through `crate::json::Double`.
fn proto3_doubles(path: &Path, fds: &FileDescriptorSet) -> BuildResult<()> {
    let text = std::fs::read_to_string(path)?;
    let mut out = String::with_capacity(text.len() + 4096);
    let marker = "impl serde::Serialize for ";
    let mut blocks = text.split(marker);
    out.push_str(blocks.next().unwrap_or_default());
    let messages: Vec<&DescriptorProto> = fds
        .file
        .iter()
        .filter(|f| f.package() == PACKAGE)
        .flat_map(|f| &f.message_type)
        .collect();
    let mut patched = 0;
    for block in blocks {
        out.push_str(marker);
        let name = block.split_whitespace().next().unwrap_or_default();
        let Some(m) = messages.iter().find(|m| m.name() == name) else {
            out.push_str(block);
            continue;
        };
        let mut block = block.to_owned();
        for f in m.field.iter().filter(|f| f.r#type() == Type::Double) {
            if f.label() == Label::Repeated {
                return Err(
                    format!("{name}.{}: repeated doubles are not patched", f.name()).into(),
                );
            }
            let json = f.json_name();
            let field = f.name();
            let (from, to) = if f.proto3_optional() {
                (
                    format!("serialize_field(\"{json}\", v)?"),
                    format!("serialize_field(\"{json}\", &crate::json::Double(*v))?"),
                )
            } else {
                (
                    format!("serialize_field(\"{json}\", &self.{field})?"),
                    format!("serialize_field(\"{json}\", &crate::json::Double(self.{field}))?"),
                )
            };
            if block.matches(&from).count() != 1 {
                return Err(format!(
                    "{name}.{field}: pbjson's output changed; expected `{from}` once"
                )
                .into());
            }
            block = block.replace(&from, &to);
            patched += 1;
        }
        out.push_str(&block);
    }
    if patched == 0 {
        return Err("no double field was patched: pbjson's output changed".into());
    }
    std::fs::write(path, out)?;
    Ok(())
}
