//! Reading a fuzz input: bytes front to back, zeros past the end (so that
//! every input decodes to something, and a short input is a light with
//! zeros for its last parameters).
//!
//! A float costs a tag byte and then either its raw little-endian bits
//! (tags 0 to 127: every bit pattern, NaN, infinities and subnormals
//! included) or one signed byte times a power of two from `2^-16` to
//! `2^15` (tags 128 to 255: the small, exact values, 0.5, 30 or 45, at
//! which lights are usually built, so that the fuzzer reaches ordinary
//! geometry as easily as the extremes).

/// The bytes not read yet.
#[derive(Clone, Copy, Debug)]
pub struct Bytes<'a>(&'a [u8]);

/// A float type the input can hold.
pub trait Float: Copy + Into<f64> {
    /// The float of these little-endian bytes (zero-padded).
    fn from_raw(bytes: &mut Bytes) -> Self;
    /// `x` rounded to this type.
    fn round(x: f64) -> Self;
}

impl Float for f32 {
    fn from_raw(bytes: &mut Bytes) -> Self {
        f32::from_bits(u32::from_le_bytes(bytes.array()))
    }
    fn round(x: f64) -> Self {
        x as f32
    }
}

impl Float for f64 {
    fn from_raw(bytes: &mut Bytes) -> Self {
        f64::from_bits(u64::from_le_bytes(bytes.array()))
    }
    fn round(x: f64) -> Self {
        x
    }
}

/// Tags from this one on read a small value instead of raw bits.
const SMALL_TAG: u8 = 128;
/// The exponent of tag 128's power of two.
const SMALL_EXPONENT_BIAS: i32 = 16;

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Bytes(data)
    }

    /// Whether every byte has been read.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The next byte, 0 past the end.
    pub fn byte(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }

    /// The next `N` bytes, zero-padded.
    pub fn array<const N: usize>(&mut self) -> [u8; N] {
        core::array::from_fn(|_| self.byte())
    }

    /// A number below `n` (at least 1) from the next byte.
    pub fn below(&mut self, n: usize) -> usize {
        usize::from(self.byte()) % n
    }

    /// A float of type `F` (see the module documentation).
    pub fn float<F: Float>(&mut self) -> F {
        let tag = self.byte();
        if tag < SMALL_TAG {
            F::from_raw(self)
        } else {
            let mantissa = f64::from(self.byte() as i8);
            let exponent = i32::from(tag - SMALL_TAG) % 32 - SMALL_EXPONENT_BIAS;
            F::round(mantissa * 2f64.powi(exponent))
        }
    }

    /// A float of type `F`, widened (exactly) to `f64`.
    pub fn wide<F: Float>(&mut self) -> f64 {
        self.float::<F>().into()
    }

    /// Three floats of type `F`, widened.
    pub fn point<F: Float>(&mut self) -> [f64; 3] {
        core::array::from_fn(|_| self.wide::<F>())
    }
}
