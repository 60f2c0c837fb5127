//! The lesson's parameter: the probe p, the world point it traces to NDC (`probe=`).

use glam::DVec3;

use super::model::DEFAULT_PROBE;

/// The probe's world point (the state's `params` hold it; its key is `probe=`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Probe(pub DVec3);

impl Default for Probe {
    fn default() -> Probe {
        Probe(DEFAULT_PROBE)
    }
}
