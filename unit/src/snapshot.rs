//! Serialized FMU states: one envelope for both layers. What it holds beside
//! the model's own bytes is what every Co-Simulation instance has: the
//! machine state (as the layer's byte), the times. Each layer passes its own
//! magic bytes, so a state of one FMI version is refused by the other.

use crate::error::SnapshotError;
use crate::model::Model;

/// The layer's part of a state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Envelope {
    /// The machine state, as the layer numbers it.
    pub state: u8,
    /// Current time, s.
    pub time: f64,
    /// Experiment start, s.
    pub start_time: f64,
    /// Experiment stop, if defined, s.
    pub stop_time: Option<f64>,
    /// Last time a step ended successfully, s.
    pub last_successful_time: f64,
}

/// Version of the serialized snapshot format (2: the guidance solver's state
/// carries sin α and cos α; 3: the models' part in postcard's encoding, the
/// atmosphere as its enumeration, no resources folder; 6: the aerodynamic
/// table's FMI 3.0 arrays in the models' part; 7: the solver's part its own
/// versioned struct, `rocket_guidance::guidance::SavedState`; 8:
/// RocketGuidance's run carries its clock, the step `beta_hold` assumes and
/// whether `beta_hold` was asked for, for the anchor rule and the lazy
/// look-ahead; RocketPlant's its servo's state and its wind table, and its
/// settings the real rocket's departures; 9: the wind table is the
/// registry's, one of both units' tables, with the thrust curve, and
/// RocketGuidance's run carries the measured wind its solver flies in).
pub const SNAPSHOT_VERSION: u32 = 9;

/// Serializes a snapshot: a self-describing envelope (`magic`, format
/// version, model identifier, GUID, machine state, times), the model's bytes,
/// and a CRC-32 of all of it.
pub fn serialize<M: Model>(magic: &[u8; 8], data: &Envelope, model: &M) -> Vec<u8> {
    let info = M::info();
    let guid = info.guid();
    let model = model.to_bytes();
    let mut b = Vec::with_capacity(64 + model.len());
    b.extend_from_slice(magic);
    b.extend_from_slice(&SNAPSHOT_VERSION.to_le_bytes());
    b.extend_from_slice(&0u32.to_le_bytes()); // total length, filled in below
    for s in [info.model_identifier, guid] {
        b.extend_from_slice(&(s.len() as u16).to_le_bytes());
        b.extend_from_slice(s.as_bytes());
    }
    b.push(data.state);
    for x in [
        data.time,
        data.start_time,
        data.stop_time.unwrap_or(f64::NAN),
        data.last_successful_time,
    ] {
        b.extend_from_slice(&x.to_le_bytes());
    }
    b.push(data.stop_time.is_some() as u8);
    b.extend_from_slice(&(model.len() as u32).to_le_bytes());
    b.extend_from_slice(&model);
    let total = (b.len() + 4) as u32;
    b[12..16].copy_from_slice(&total.to_le_bytes());
    let crc = crc32fast::hash(&b);
    b.extend_from_slice(&crc.to_le_bytes());
    b
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], SnapshotError> {
        let end = self
            .at
            .checked_add(n)
            .filter(|e| *e <= self.b.len())
            .ok_or_else(|| SnapshotError::Truncated {
                len: self.b.len(),
                needed: self.at.saturating_add(n),
            })?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u16(&mut self) -> Result<u16, SnapshotError> {
        Ok(u16::from_le_bytes(
            self.take(2)?.try_into().expect("2 bytes"),
        ))
    }
    fn u32(&mut self) -> Result<u32, SnapshotError> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, SnapshotError> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn str(&mut self) -> Result<&'a str, SnapshotError> {
        let n = self.u16()? as usize;
        std::str::from_utf8(self.take(n)?).map_err(|_| SnapshotError::NotUtf8)
    }
}

/// Reads what [`serialize`] wrote with the same `magic`; refuses truncated,
/// corrupted, other-version, other-layer and other-unit byte strings with a
/// message that says which.
pub fn deserialize<M: Model>(
    magic: &[u8; 8],
    bytes: &[u8],
) -> Result<(Envelope, M), SnapshotError> {
    let info = M::info();
    if bytes.len() < magic.len() || &bytes[..magic.len()] != magic {
        let other =
            if bytes.len() >= 8 && bytes[..8].starts_with(b"FMI") && bytes[4..8] == magic[4..8] {
                format!(
                    " (it is a state of the {} layer)",
                    String::from_utf8_lossy(&bytes[..4])
                )
            } else {
                String::new()
            };
        return Err(SnapshotError::Magic { other });
    }
    let mut r = Reader {
        b: bytes,
        at: magic.len(),
    };
    let version = r.u32()?;
    if version != SNAPSHOT_VERSION {
        return Err(SnapshotError::Version {
            found: version,
            reads: SNAPSHOT_VERSION,
        });
    }
    let total = r.u32()? as usize;
    if bytes.len() != total {
        let what = if bytes.len() < total {
            "truncated"
        } else {
            "too long"
        };
        return Err(SnapshotError::Length {
            what,
            len: bytes.len(),
            total,
        });
    }
    let (body, crc) = bytes.split_at(bytes.len() - 4);
    if crc32fast::hash(body).to_le_bytes() != crc {
        return Err(SnapshotError::Checksum);
    }
    let mut r = Reader {
        b: body,
        at: magic.len() + 8,
    };
    let id = r.str()?;
    if id != info.model_identifier {
        return Err(SnapshotError::OtherUnit {
            found: id.to_string(),
            expected: info.model_identifier,
        });
    }
    let guid = r.str()?;
    if guid != info.guid() {
        return Err(SnapshotError::OtherBuild {
            found: guid.to_string(),
            expected: info.guid(),
        });
    }
    let state = r.take(1)?[0];
    let (time, start_time, stop, last) = (r.f64()?, r.f64()?, r.f64()?, r.f64()?);
    let has_stop = r.take(1)?[0] != 0;
    let n = r.u32()? as usize;
    let model_bytes = r.take(n)?;
    if r.at != body.len() {
        return Err(SnapshotError::Trailing(body.len() - r.at));
    }
    Ok((
        Envelope {
            state,
            time,
            start_time,
            stop_time: has_stop.then_some(stop),
            last_successful_time: last,
        },
        M::from_bytes(model_bytes).map_err(|e| SnapshotError::Model(Box::new(e)))?,
    ))
}
