//! Cosines: the profile as a function of `cos θ`, for renderers that have
//! the cosine already.

use super::{dispatch, shade, ProfileLanes, WithProfile, MAX_WIDTH};
use crate::batch::lanes::Lanes;
use crate::models::profile::Profile;
use crate::real::{KernelReal, Real};

/// A batch of cosines, with lane type `V`.
pub(crate) struct CosBatch<'a, V: Lanes> {
    pub(crate) profile: &'a Profile<V::Real>,
    pub(crate) cos: &'a [V::Real],
    pub(crate) out: &'a mut [V::Real],
}

/// The attenuation for cosines `c`: 0 for `c <= 0` (and NaN); cosines
/// above 1 count as 1.
#[inline(always)]
pub(crate) fn spot_at_cosines<V: Lanes, const BAND: u8, const POWER: u8, const FAST: bool>(
    p: &ProfileLanes<V>,
    c: V,
) -> V {
    let zero = V::splat(V::Real::ZERO);
    let one = V::splat(V::Real::ONE);
    let u = one - c.min(one);
    V::select(zero.lt(c), shade::<V, BAND, POWER, FAST>(p, u), zero)
}

impl<V: Lanes> WithProfile for CosBatch<'_, V> {
    type Output = ();
    #[inline(always)]
    fn run<const BAND: u8, const POWER: u8, const FAST: bool>(self) {
        let p = ProfileLanes::<V>::new(self.profile);
        let w = V::WIDTH;
        let n = self.out.len();
        let full = n - n % w;
        let mut i = 0;
        while i < full {
            spot_at_cosines::<V, BAND, POWER, FAST>(&p, V::load(&self.cos[i..]))
                .store(&mut self.out[i..]);
            i += w;
        }
        if full < n {
            let rest = n - full;
            let mut buf = [V::Real::ZERO; MAX_WIDTH];
            buf[..rest].copy_from_slice(&self.cos[full..]);
            spot_at_cosines::<V, BAND, POWER, FAST>(&p, V::load(&buf)).store(&mut buf);
            self.out[full..].copy_from_slice(&buf[..rest]);
        }
    }
}

/// One cosine through the one-lane kernel.
struct ScalarCos<'a, F> {
    profile: &'a Profile<F>,
    cos: F,
}

impl<F: KernelReal + Lanes<Real = F>> WithProfile for ScalarCos<'_, F> {
    type Output = F;
    #[inline(always)]
    fn run<const BAND: u8, const POWER: u8, const FAST: bool>(self) -> F {
        spot_at_cosines::<F, BAND, POWER, FAST>(&ProfileLanes::new(self.profile), self.cos)
    }
}

/// The attenuation for one cosine.
#[inline]
pub(crate) fn cos_scalar<F: KernelReal + Lanes<Real = F>>(
    profile: &Profile<F>,
    fast: bool,
    cos: F,
) -> F {
    dispatch(
        profile.band,
        profile.power,
        fast,
        ScalarCos { profile, cos },
    )
}
