//! prost's codec with one change: a message that does not decode is the client's fault, so it
//! is INVALID_ARGUMENT (prost's codec says INTERNAL).

use std::marker::PhantomData;
use std::sync::OnceLock;

use prost::bytes::Buf;
use tonic::Status;
use tonic::codec::{BufferSettings, Codec, DecodeBuf, Decoder};
use tonic_prost::{ProstDecoder, ProstEncoder};

use crate::prescan::Prescan;

static ON_REJECTION: OnceLock<fn(&'static str)> = OnceLock::new();

/// Has `hook` called each time the decoder refuses a message, with why: `"counts"` (over the
/// limits of [`crate::prescan`]) or `"malformed"` (not protobuf of the type). A server counts
/// them (tonic answers such a message without calling a handler). Process-wide, set once.
pub fn on_rejection(hook: fn(&'static str)) {
    let _ = ON_REJECTION.set(hook);
}

fn rejected(why: &'static str) {
    if let Some(hook) = ON_REJECTION.get() {
        hook(why);
    }
}

#[derive(Debug, Clone)]
pub struct StrictCodec<T, U> {
    _pd: PhantomData<(T, U)>,
}

impl<T, U> Default for StrictCodec<T, U> {
    fn default() -> Self {
        Self { _pd: PhantomData }
    }
}

impl<T, U> Codec for StrictCodec<T, U>
where
    T: prost::Message + Send + 'static,
    U: prost::Message + Default + Prescan + Send + 'static,
{
    type Encode = T;
    type Decode = U;
    type Encoder = ProstEncoder<T>;
    type Decoder = StrictDecoder<U>;

    fn encoder(&mut self) -> Self::Encoder {
        ProstEncoder::default()
    }

    fn decoder(&mut self) -> Self::Decoder {
        StrictDecoder(ProstDecoder::default())
    }
}

#[derive(Debug, Clone)]
pub struct StrictDecoder<U>(ProstDecoder<U>);

impl<U: prost::Message + Default + Prescan> Decoder for StrictDecoder<U> {
    type Item = U;
    type Error = Status;

    fn decode(&mut self, buf: &mut DecodeBuf<'_>) -> Result<Option<U>, Status> {
        // Counted before decoding (crate::prescan says why); contiguous as tonic buffers it.
        let wire = buf.copy_to_bytes(buf.remaining());
        U::prescan(&wire).map_err(|e| {
            rejected("counts");
            Status::invalid_argument(e.to_string())
        })?;
        U::decode(wire).map(Some).map_err(|e| {
            rejected("malformed");
            Status::invalid_argument(format!("malformed protobuf message: {e}"))
        })
    }

    fn buffer_settings(&self) -> BufferSettings {
        self.0.buffer_settings()
    }
}
