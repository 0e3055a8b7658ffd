//! A message encoded ahead of time, for the server stubs to send as it is.
//!
//! A prediction's answer is large (29 vehicles × K = 20 samples × 15 points: ~430 KB of
//! protobuf) and the stubs encode what a handler returns on the transport's own threads, where
//! under overload the refusals wait behind it. The server stubs are generated with
//! `PredictResponse` in the answer's place taken by [`EncodedPredictResponse`] (build.rs), so
//! the server encodes the answer where it computed it, off those threads, and the transport
//! copies bytes. The messages and the client stubs are unchanged: on the wire the two are the
//! same bytes.

use std::marker::PhantomData;

use prost::Message;
use prost::bytes::{Buf, BufMut, Bytes, BytesMut};
use prost::encoding::{DecodeContext, WireType, decode_varint, encode_key, encode_varint};

/// `M`'s protobuf encoding, which encodes as those bytes.
pub struct Encoded<M> {
    bytes: Bytes,
    _message: PhantomData<fn() -> M>,
}

/// The answer of `maip.v1.Predictor/Predict` as the server stubs send it.
pub type EncodedPredictResponse = Encoded<crate::v1::PredictResponse>;

impl<M: Message> Encoded<M> {
    pub fn new(message: &M) -> Self {
        Self {
            bytes: message.encode_to_vec().into(),
            _message: PhantomData,
        }
    }
}

impl<M> Clone for Encoded<M> {
    fn clone(&self) -> Self {
        Self {
            bytes: self.bytes.clone(),
            _message: PhantomData,
        }
    }
}

impl<M> std::fmt::Debug for Encoded<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Encoded<{}>({} bytes)",
            std::any::type_name::<M>(),
            self.bytes.len()
        )
    }
}

impl<M> Default for Encoded<M> {
    fn default() -> Self {
        Self {
            bytes: Bytes::new(),
            _message: PhantomData,
        }
    }
}

impl<M> PartialEq for Encoded<M> {
    fn eq(&self, other: &Self) -> bool {
        self.bytes == other.bytes
    }
}

impl<M: Send + Sync> Message for Encoded<M> {
    fn encode_raw(&self, buf: &mut impl BufMut) {
        buf.put_slice(&self.bytes);
    }

    /// Decoding keeps each field's bytes as they came (a decoded `Encoded` encodes as the
    /// message it was decoded from); proto3 has no groups, which are skipped.
    fn merge_field(
        &mut self,
        tag: u32,
        wire_type: WireType,
        buf: &mut impl Buf,
        ctx: DecodeContext,
    ) -> Result<(), prost::DecodeError> {
        let mut out = BytesMut::from(std::mem::take(&mut self.bytes));
        match wire_type {
            WireType::Varint => {
                let v = decode_varint(buf)?;
                encode_key(tag, wire_type, &mut out);
                encode_varint(v, &mut out);
            }
            WireType::SixtyFourBit | WireType::ThirtyTwoBit => {
                let n = if wire_type == WireType::SixtyFourBit {
                    8
                } else {
                    4
                };
                if buf.remaining() < n {
                    // prost's own error for a buffer that ends inside a field.
                    return prost::encoding::skip_field(wire_type, tag, buf, ctx);
                }
                encode_key(tag, wire_type, &mut out);
                out.put(buf.copy_to_bytes(n));
            }
            WireType::LengthDelimited => {
                let len = decode_varint(buf)?;
                if (buf.remaining() as u64) < len {
                    // prost's own error for a field longer than what is left: its length put
                    // back in front for `skip_field` to read.
                    let mut head = BytesMut::new();
                    encode_varint(len, &mut head);
                    return prost::encoding::skip_field(wire_type, tag, &mut head.chain(buf), ctx);
                }
                encode_key(tag, wire_type, &mut out);
                encode_varint(len, &mut out);
                out.put(buf.copy_to_bytes(len as usize));
            }
            WireType::StartGroup | WireType::EndGroup => {
                prost::encoding::skip_field(wire_type, tag, buf, ctx)?;
            }
        }
        self.bytes = out.freeze();
        Ok(())
    }

    fn encoded_len(&self) -> usize {
        self.bytes.len()
    }

    fn clear(&mut self) {
        self.bytes = Bytes::new();
    }
}
