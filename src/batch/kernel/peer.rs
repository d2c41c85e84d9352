//! Other renderers' spot lights (`models/peer.rs`): the spotlight's kernel
//! (`spot.rs`) with the renderer's cone as the profile and its distance
//! factor in place of POV-Ray's fade.

use super::fade::DistanceLanes;
use super::spot::{spot_at_offsets, spot_robust, SpotLanes};
use super::{dispatch_cone, light_kernel, ProfileLanes, WithProfile};
use crate::batch::lanes::Lanes;
use crate::models::peer::PeerSpotModel;

/// A renderer's spot light as the spotlight's lanes.
#[derive(Clone, Copy)]
struct PeerLanes<V> {
    location: [V; 3],
    spot: SpotLanes<V, DistanceLanes<V>>,
}

impl<V: Lanes> PeerLanes<V> {
    #[inline(always)]
    fn new(m: &PeerSpotModel<V::Real>) -> Self {
        let spot = SpotLanes::with(
            [m.location, m.axis],
            [m.lit_sin2, m.lit_cos2],
            ProfileLanes::cone(&m.cone),
            DistanceLanes::new(&m.distance),
        );
        PeerLanes {
            location: spot.location,
            spot,
        }
    }
}

light_kernel! {
    PeerSpotModel, PeerLanes;
    at_offsets |lanes, d| spot_at_offsets::<V, _, BAND, POWER, FAST>(&lanes.spot, d, None);
    robust |exact, point| spot_robust::<_, BAND, POWER, FAST>(&PeerLanes::new(exact).spot, point);
    dispatch |model, job| dispatch_cone(&model.cone, model.fast, job);
}
