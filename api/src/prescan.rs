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

/// Counted before decoding (see the module); the default counts nothing.
pub trait Prescan {
    fn prescan(_wire: &[u8]) -> Result<(), String> {
        Ok(())
    }
}

/// Calls `each(field, bytes)` for every length-delimited field of the message in `wire`;
/// other fields are skipped. Stops quietly at anything malformed: decoding says what.
fn fields(
    mut wire: &[u8],
    mut each: impl FnMut(u32, &[u8]) -> Result<(), String>,
) -> Result<(), String> {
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
fn frame(at: &dyn Fn() -> String, wire: &[u8]) -> Result<(), String> {
    let most = MAX_PER_FRAME.load(Ordering::Relaxed);
    let (mut entities, mut signals) = (0usize, 0usize);
    fields(wire, |tag, _| {
        match tag {
            2 | 3 => entities += 1,
            4 => signals += 1,
            _ => {}
        }
        if entities > most {
            return Err(format!(
                "{}.vehicles: more than {most} vehicles and pedestrians; at most {most} per frame",
                at()
            ));
        }
        if signals > most {
            return Err(format!("{}.signals: more than {most} signals", at()));
        }
        Ok(())
    })
}

impl Prescan for v1::PredictRequest {
    fn prescan(wire: &[u8]) -> Result<(), String> {
        let most = MAX_FRAMES.load(Ordering::Relaxed);
        let mut frames = 0;
        fields(wire, |tag, body| {
            if tag != 2 {
                return Ok(());
            }
            frames += 1;
            if frames > most {
                return Err(format!(
                    "frames: more than {most} frames; at most {most} (T_h), oldest first"
                ));
            }
            let i = frames - 1;
            frame(&|| format!("frames[{i}]"), body)
        })
    }
}

impl Prescan for v1::PredictStreamRequest {
    fn prescan(wire: &[u8]) -> Result<(), String> {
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
        .unwrap_err();
        assert!(e.starts_with("frames[1].vehicles: more than 256"), "{e}");
        let e = v1::PredictRequest::prescan(&request(vec![v1::Frame::default(); 11])).unwrap_err();
        assert!(e.starts_with("frames: more than 10 frames"), "{e}");
        let stream = v1::PredictStreamRequest {
            frame: Some(v1::Frame {
                pedestrians: vec![v1::Pedestrian::default(); 257],
                ..Default::default()
            }),
            ..Default::default()
        }
        .encode_to_vec();
        let e = v1::PredictStreamRequest::prescan(&stream).unwrap_err();
        assert!(e.starts_with("frame.vehicles: more than 256"), "{e}");
        // Bytes that are no message: left to the decoder, which says what is wrong.
        assert_eq!(v1::PredictRequest::prescan(&[0xff; 16]), Ok(()));
    }
}
