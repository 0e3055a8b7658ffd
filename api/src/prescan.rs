//! What a request holds, counted on the wire before it is decoded. prost materialises every
//! element of a repeated field: an empty `Vehicle` is 2 bytes on the wire and ~100 in memory,
//! so a 4 MB message of them would cost ~400 MB before validation could refuse it. The counts
//! here stop that at the server's own limits, which it sets with [`set_limits`] (until then
//! nothing is refused), with the messages validation would give.

use std::sync::atomic::{AtomicUsize, Ordering};

use prost::bytes::Buf;
use prost::encoding::{WireType, decode_key, decode_varint};

use crate::v1;

static MAX_FRAMES: AtomicUsize = AtomicUsize::new(usize::MAX);
static MAX_PER_FRAME: AtomicUsize = AtomicUsize::new(usize::MAX);

/// The server's limits: frames per request (T_h), and vehicles plus pedestrians (and, apart,
/// signals) per frame. Process-wide: the codec tonic generates has no other way in.
pub fn set_limits(frames: usize, per_frame: usize) {
    MAX_FRAMES.store(frames, Ordering::Relaxed);
    MAX_PER_FRAME.store(per_frame, Ordering::Relaxed);
}

/// More elements than the limits allow: the field (`frames[1].vehicles`) and the rule, as
/// validation would say them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TooMany {
    pub field: String,
    pub message: String,
}

impl std::fmt::Display for TooMany {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for TooMany {}

fn too_many(field: String, message: String) -> TooMany {
    TooMany { field, message }
}

/// Counted before decoding (see the module); the default counts nothing.
pub trait Prescan {
    fn prescan(_wire: &[u8]) -> Result<(), TooMany> {
        Ok(())
    }
}

/// Calls `each(field, bytes)` for every length-delimited field of the message in `wire`;
/// other fields are skipped. Stops quietly at anything malformed: decoding says what.
fn fields(
    mut wire: &[u8],
    mut each: impl FnMut(u32, &[u8]) -> Result<(), TooMany>,
) -> Result<(), TooMany> {
    while wire.has_remaining() {
        let Ok((tag, kind)) = decode_key(&mut wire) else {
            return Ok(());
        };
        let skip = match kind {
            WireType::Varint => match decode_varint(&mut wire) {
                Ok(_) => 0,
                Err(_) => return Ok(()),
            },
            WireType::SixtyFourBit => 8,
            WireType::ThirtyTwoBit => 4,
            WireType::LengthDelimited => {
                let Ok(len) = decode_varint(&mut wire) else {
                    return Ok(());
                };
                let Some(body) = usize::try_from(len).ok().and_then(|n| wire.get(..n)) else {
                    return Ok(());
                };
                each(tag, body)?;
                body.len()
            }
            // proto3 has no groups; decoding refuses them.
            WireType::StartGroup | WireType::EndGroup => return Ok(()),
        };
        if skip > wire.len() {
            return Ok(());
        }
        wire.advance(skip);
    }
    Ok(())
}

/// `maip.v1.Frame`: vehicles (2) and pedestrians (3) together, signals (4) apart.
fn frame(at: &dyn Fn() -> String, wire: &[u8]) -> Result<(), TooMany> {
    let most = MAX_PER_FRAME.load(Ordering::Relaxed);
    let (mut entities, mut signals) = (0usize, 0usize);
    fields(wire, |tag, _| {
        match tag {
            2 | 3 => entities += 1,
            4 => signals += 1,
            _ => {}
        }
        if entities > most {
            return Err(too_many(
                format!("{}.vehicles", at()),
                format!("more than {most} vehicles and pedestrians; at most {most} per frame"),
            ));
        }
        if signals > most {
            return Err(too_many(
                format!("{}.signals", at()),
                format!("more than {most} signals"),
            ));
        }
        Ok(())
    })
}

impl Prescan for v1::PredictRequest {
    fn prescan(wire: &[u8]) -> Result<(), TooMany> {
        let most = MAX_FRAMES.load(Ordering::Relaxed);
        let mut frames = 0;
        fields(wire, |tag, body| {
            if tag != 2 {
                return Ok(());
            }
            frames += 1;
            if frames > most {
                return Err(too_many(
                    "frames".into(),
                    format!("more than {most} frames; at most {most} (T_h), oldest first"),
                ));
            }
            let i = frames - 1;
            frame(&|| format!("frames[{i}]"), body)
        })
    }
}

impl Prescan for v1::PredictStreamRequest {
    fn prescan(wire: &[u8]) -> Result<(), TooMany> {
        fields(wire, |tag, body| match tag {
            2 => frame(&|| "frame".to_owned(), body),
            _ => Ok(()),
        })
    }
}

// Small or server-built: nothing to count.
impl Prescan for v1::ListMapsRequest {}
impl Prescan for v1::GetModelInfoRequest {}
impl Prescan for v1::PredictResponse {}
impl Prescan for v1::PredictStreamResponse {}
impl Prescan for v1::ListMapsResponse {}
impl Prescan for v1::GetModelInfoResponse {}
impl Prescan for v1::GetMapGeometryRequest {}
impl Prescan for v1::MapGeometry {}
impl Prescan for v1::ListExamplesRequest {}
impl Prescan for v1::ListExamplesResponse {}
impl Prescan for v1::GetExampleRequest {}
impl Prescan for v1::Example {}
// A registration's size is bounded by the transport's message limit and checked again, after
// decompression, where the net is read.
impl Prescan for v1::RegisterMapRequest {}
impl Prescan for v1::RegisterMapResponse {}
impl Prescan for v1::DeleteMapRequest {}
impl Prescan for v1::DeleteMapResponse {}

/// The same counts over a request's proto3 JSON, before it is parsed (an empty `{}` in an
/// array is 3 bytes and ~100 decoded): arrays named `frames` at the top, and `vehicles`,
/// `pedestrians` and `signals` in a frame. A structural scan — strings and their escapes
/// skipped, containers tracked with the key that opened them; what is not JSON is left to
/// the parser.
pub fn json_request(body: &[u8]) -> Result<(), TooMany> {
    let max_frames = MAX_FRAMES.load(Ordering::Relaxed);
    let most = MAX_PER_FRAME.load(Ordering::Relaxed);
    // A container: an object (its last key), or an array (the key that named it, its
    // elements so far, whether the next token starts an element).
    enum C<'a> {
        Object {
            key: Option<&'a [u8]>,
        },
        Array {
            key: Option<&'a [u8]>,
            n: usize,
            want: bool,
        },
    }
    let mut stack: Vec<C> = Vec::new();
    let mut entities = 0usize;
    let mut frame = 0usize;
    let mut last_string: Option<&[u8]> = None;
    let mut i = 0;
    while i < body.len() {
        let b = body[i];
        if b.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        // An element begins: count it by the name of its array and how deep it is (the
        // request object, `frames`, a frame, its arrays).
        let depth = stack.len();
        if let Some(C::Array { key, n, want }) = stack.last_mut()
            && *want
            && b != b']'
        {
            *want = false;
            *n += 1;
            match (key.map(|k| k as &[u8]), depth) {
                (Some(b"frames"), 2) => {
                    frame = *n - 1;
                    entities = 0;
                    if *n > max_frames {
                        return Err(too_many(
                            "frames".into(),
                            format!(
                                "more than {max_frames} frames; at most {max_frames} (T_h), oldest first"
                            ),
                        ));
                    }
                }
                (Some(b"vehicles" | b"pedestrians"), 4) => {
                    entities += 1;
                    if entities > most {
                        return Err(too_many(
                            format!("frames[{frame}].vehicles"),
                            format!(
                                "more than {most} vehicles and pedestrians; at most {most} per frame"
                            ),
                        ));
                    }
                }
                (Some(b"signals"), 4) if *n > most => {
                    return Err(too_many(
                        format!("frames[{frame}].signals"),
                        format!("more than {most} signals"),
                    ));
                }
                _ => {}
            }
        }
        match b {
            b'"' => {
                let start = i + 1;
                i += 1;
                while i < body.len() && body[i] != b'"' {
                    i += if body[i] == b'\\' { 2 } else { 1 };
                }
                last_string = body.get(start..i.min(body.len()));
            }
            b':' => {
                if let Some(C::Object { key }) = stack.last_mut() {
                    *key = last_string;
                }
            }
            b'{' => stack.push(C::Object { key: None }),
            b'[' => {
                let key = match stack.last() {
                    Some(C::Object { key }) => *key,
                    _ => None,
                };
                stack.push(C::Array {
                    key,
                    n: 0,
                    want: true,
                });
            }
            b'}' | b']' => {
                stack.pop();
            }
            b',' => {
                if let Some(C::Array { want, .. }) = stack.last_mut() {
                    *want = true;
                }
            }
            _ => {}
        }
        i += 1;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use prost::Message;

    use super::*;

    /// One test sets the process-wide limits and checks every case (tests run in parallel).
    #[test]
    fn requests_over_the_limits_are_refused_before_decoding_and_others_pass() {
        set_limits(10, 256);
        let empty_vehicles = |n: usize| v1::Frame {
            vehicles: vec![v1::Vehicle::default(); n],
            ..Default::default()
        };
        let request = |frames: Vec<v1::Frame>| {
            v1::PredictRequest {
                map_id: "m".into(),
                frames,
                options: None,
            }
            .encode_to_vec()
        };
        let fine = request(vec![empty_vehicles(256); 10]);
        assert_eq!(v1::PredictRequest::prescan(&fine), Ok(()));
        let e = v1::PredictRequest::prescan(&request(vec![
            empty_vehicles(3),
            empty_vehicles(2_000_000),
        ]))
        .unwrap_err()
        .to_string();
        assert!(e.starts_with("frames[1].vehicles: more than 256"), "{e}");
        let e = v1::PredictRequest::prescan(&request(vec![v1::Frame::default(); 11]))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("frames: more than 10 frames"), "{e}");
        let stream = v1::PredictStreamRequest {
            frame: Some(v1::Frame {
                pedestrians: vec![v1::Pedestrian::default(); 257],
                ..Default::default()
            }),
            ..Default::default()
        }
        .encode_to_vec();
        let e = v1::PredictStreamRequest::prescan(&stream)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("frame.vehicles: more than 256"), "{e}");
        // Bytes that are no message: left to the decoder, which says what is wrong.
        assert_eq!(v1::PredictRequest::prescan(&[0xff; 16]), Ok(()));

        // JSON: the same limits, keys inside strings not mistaken for structure.
        let json = |frames: Vec<v1::Frame>| {
            serde_json::to_vec(&v1::PredictRequest {
                map_id: "frames\\\"[".into(),
                frames,
                options: None,
            })
            .unwrap()
        };
        assert_eq!(json_request(&json(vec![empty_vehicles(256); 10])), Ok(()));
        let e = json_request(&json(vec![empty_vehicles(3), empty_vehicles(300)]))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("frames[1].vehicles: more than 256"), "{e}");
        let e = json_request(&json(vec![v1::Frame::default(); 11]))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("frames: more than 10 frames"), "{e}");
        let mut mixed = empty_vehicles(200);
        mixed.pedestrians = vec![v1::Pedestrian::default(); 57];
        let e = json_request(&json(vec![mixed])).unwrap_err().to_string();
        assert!(e.starts_with("frames[0].vehicles: more than 256"), "{e}");
        // Not JSON: left to the parser.
        assert_eq!(json_request(b"[[[{\"frames\": ["), Ok(()));
    }
}
