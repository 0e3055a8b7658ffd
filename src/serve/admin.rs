//! What changes a running server: maps registered, replaced and deleted, behind the admin
//! token. One admin call at a time (registrations are rare, and the store and the served maps
//! must agree): the map is built on a blocking thread, written to the store, and only then
//! swapped in — a refused or failed call leaves both as they were.

use std::sync::Arc;
use std::time::SystemTime;

use maip_api::v1 as pb;
use subtle::ConstantTimeEq;

use super::error::{ServeError, quote};
use std::collections::BTreeMap;

use super::maps::store::{MapStore, Stamp, StoreError, StoredMap};
use super::maps::{MapRegistry, Source, register};
use crate::model::ArtifactMeta;

/// The admin side of an engine.
#[derive(Debug)]
pub struct Admin {
    /// `None`: administration is off.
    token: Option<String>,
    /// `None`: registrations live in memory only (tests, or a server told not to keep them).
    store: Option<Arc<MapStore>>,
    meta: ArtifactMeta,
    max_net_bytes: usize,
    one_at_a_time: tokio::sync::Mutex<()>,
    /// The stamp of each store entry as last applied (or skipped).
    seen: std::sync::Mutex<BTreeMap<String, Stamp>>,
}

/// What a [`Admin::sync`] changed.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Synced {
    pub added: usize,
    pub replaced: usize,
    pub removed: usize,
    pub skipped: usize,
}

impl Admin {
    pub fn new(
        token: Option<String>,
        store: Option<MapStore>,
        meta: ArtifactMeta,
        max_net_bytes: usize,
    ) -> Self {
        Self {
            token: token.filter(|t| !t.is_empty()),
            store: store.map(Arc::new),
            meta,
            max_net_bytes,
            one_at_a_time: tokio::sync::Mutex::new(()),
            seen: Default::default(),
        }
    }

    /// Checks an `authorization` header (or gRPC metadata) value: `Bearer <token>`.
    pub fn authorize(&self, authorization: Option<&[u8]>) -> Result<(), ServeError> {
        let Some(token) = &self.token else {
            return Err(ServeError::PermissionDenied(
                "map administration is off on this server (start it with --admin-token or \
                 MAIP_ADMIN_TOKEN)"
                    .into(),
            ));
        };
        let Some(given) = authorization else {
            return Err(ServeError::Unauthenticated(
                "map administration needs the admin token: authorization: Bearer <token>".into(),
            ));
        };
        let Some(given) = given
            .strip_prefix(b"Bearer ")
            .or_else(|| given.strip_prefix(b"bearer "))
        else {
            return Err(ServeError::Unauthenticated(
                "the authorization is not a bearer token (Bearer <token>)".into(),
            ));
        };
        if bool::from(given.ct_eq(token.as_bytes())) {
            Ok(())
        } else {
            metrics::counter!("maip_admin_denied_total").increment(1);
            Err(ServeError::PermissionDenied(
                "the admin token is not this server's".into(),
            ))
        }
    }

    /// Brings `maps` in line with the store: an entry new or changed since it was last seen is
    /// built and served, and a registered map whose entry is gone stops being served. At
    /// start-up every entry is new; later calls ([`super::Engine::rescan_store`]) pick up what
    /// other replicas sharing the store wrote. An entry that does not read or build, or whose id
    /// is a shipped map's, is skipped with a warning naming it (once per version of its file).
    pub fn sync(&self, maps: &MapRegistry) -> Result<Synced, StoreError> {
        let mut synced = Synced::default();
        let Some(store) = &self.store else {
            return Ok(synced);
        };
        let stamps = store.stamps()?;
        let mut seen = self.seen.lock().unwrap_or_else(|e| e.into_inner());
        for (id, stamp) in &stamps {
            if seen.get(id) == Some(stamp) {
                continue;
            }
            let skip = |why: &dyn std::fmt::Display| {
                tracing::warn!(map = %id, store = %store.dir().display(), reason = %why,
                    "skipping a map store entry");
            };
            match store.get(id) {
                Err(e) => {
                    skip(&e);
                    synced.skipped += 1;
                }
                Ok((stored, stamp)) => {
                    seen.insert(id.clone(), stamp);
                    let Some(req) = &stored.request else { continue };
                    if maps.get(id).is_ok_and(|m| m.source == Source::Shipped) {
                        skip(&"a shipped map has its id");
                        synced.skipped += 1;
                        continue;
                    }
                    match register::build(
                        req,
                        &self.meta,
                        self.max_net_bytes,
                        stored.registered_at(),
                    ) {
                        Ok(entry) => {
                            tracing::info!(map = %entry.id, version = %entry.version,
                                "map served from the store");
                            match maps.insert(Arc::new(entry)) {
                                Some(_) => synced.replaced += 1,
                                None => synced.added += 1,
                            }
                        }
                        Err(e) => {
                            skip(&format!("it no longer builds: {e}"));
                            synced.skipped += 1;
                        }
                    }
                }
            }
        }
        let gone: Vec<String> = seen
            .keys()
            .filter(|id| !stamps.contains_key(*id))
            .cloned()
            .collect();
        for id in gone {
            seen.remove(&id);
            if maps
                .get(&id)
                .is_ok_and(|m| matches!(m.source, Source::Registered(_)))
            {
                maps.remove(&id);
                tracing::info!(map = %id, "map removed from the store: no longer served");
                synced.removed += 1;
            }
        }
        // Entries in the store that are not served: damaged, not building, or shadowed.
        let unserved = stamps
            .keys()
            .filter(|id| {
                !maps
                    .get(id)
                    .is_ok_and(|m| matches!(m.source, Source::Registered(_)))
            })
            .count();
        metrics::gauge!("maip_map_store_skipped").set(unserved as f64);
        Ok(synced)
    }

    /// Registers or replaces map `req.map_id`.
    pub async fn register(
        &self,
        maps: &MapRegistry,
        req: pb::RegisterMapRequest,
    ) -> Result<pb::RegisterMapResponse, ServeError> {
        let _one = self.one_at_a_time.lock().await;
        register::map_id("mapId", &req.map_id).map_err(refused)?;
        self.not_shipped(maps, &req.map_id)?;
        let started = std::time::Instant::now();
        let at = SystemTime::now();
        let (meta, max) = (self.meta.clone(), self.max_net_bytes);
        let (req, built) = tokio::task::spawn_blocking(move || {
            let built = register::build(&req, &meta, max, at);
            (req, built)
        })
        .await
        .map_err(|_| ServeError::Internal("building the map failed".into()))?;
        let entry = built.map_err(|e| {
            metrics::counter!("maip_map_registrations_total", "outcome" => "refused").increment(1);
            refused(e)
        })?;
        if let Some(store) = &self.store {
            let (store, stored) = (store.clone(), StoredMap::new(req, at));
            let stamp = blocking(move || store.put(&stored)).await?.map_err(|e| {
                tracing::error!(error = %e, "cannot write the map store");
                ServeError::Unavailable(format!(
                    "the map could not be stored ({}); nothing changed",
                    e.to_string().chars().take(200).collect::<String>()
                ))
            })?;
            self.seen().insert(entry.id.clone(), stamp);
        }
        let entry = Arc::new(entry);
        let replaced = maps.insert(entry.clone());
        metrics::counter!("maip_map_registrations_total", "outcome" => "registered").increment(1);
        metrics::histogram!("maip_map_registration_duration_seconds")
            .record(started.elapsed().as_secs_f64());
        tracing::info!(map = %entry.id, version = %entry.version, replaced = replaced.is_some(),
            lanes = entry.layout.lanes.len(), "map registered");
        Ok(pb::RegisterMapResponse {
            map: Some(entry.info()),
            replaced: replaced.is_some(),
        })
    }

    /// Deletes registered map `id`.
    pub async fn delete(
        &self,
        maps: &MapRegistry,
        id: &str,
    ) -> Result<pb::DeleteMapResponse, ServeError> {
        let _one = self.one_at_a_time.lock().await;
        let entry = maps.get(id)?;
        self.not_shipped(maps, id)?;
        if let Some(store) = &self.store {
            let (store, owned) = (store.clone(), id.to_owned());
            blocking(move || store.remove(&owned)).await?.map_err(|e| {
                tracing::error!(error = %e, "cannot write the map store");
                ServeError::Unavailable(
                    "the map store could not be changed; nothing changed".into(),
                )
            })?;
            self.seen().remove(id);
        }
        maps.remove(id);
        metrics::counter!("maip_map_deletions_total").increment(1);
        tracing::info!(map = %id, version = %entry.version, "map deleted");
        Ok(pb::DeleteMapResponse {
            map: Some(entry.info()),
        })
    }

    fn seen(&self) -> std::sync::MutexGuard<'_, BTreeMap<String, Stamp>> {
        self.seen.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// [`Admin::sync`] between admin calls, off the async threads.
    pub async fn rescan(self: &Arc<Self>, maps: &Arc<MapRegistry>) -> Result<Synced, StoreError> {
        let _one = self.one_at_a_time.lock().await;
        let (admin, maps) = (self.clone(), maps.clone());
        tokio::task::spawn_blocking(move || admin.sync(&maps))
            .await
            .unwrap_or(Ok(Synced::default()))
    }

    fn not_shipped(&self, maps: &MapRegistry, id: &str) -> Result<(), ServeError> {
        match maps.get(id) {
            Ok(m) if matches!(m.source, Source::Shipped) => {
                Err(ServeError::FailedPrecondition(format!(
                    "map {} is shipped with this server (loaded at start-up) and cannot be \
                     changed at run time; register under another id",
                    quote(id)
                )))
            }
            _ => Ok(()),
        }
    }
}

/// File work off the async threads.
async fn blocking<T: Send + 'static>(
    f: impl FnOnce() -> T + Send + 'static,
) -> Result<T, ServeError> {
    tokio::task::spawn_blocking(f)
        .await
        .map_err(|_| ServeError::Internal("the map store call failed".into()))
}

fn refused(e: register::Refusal) -> ServeError {
    ServeError::invalid(e.field, e.message)
}
