//! stub
/// stub
pub fn check(_data: &[u8]) {}
