//! A multiply-rotate hasher for the maps of polynomial products and of the CSE, whose keys are
//! monomials, small integers, node keys and polynomials: SipHash's resistance to chosen keys
//! buys nothing here and cost a tenth of a mesh model's generation. The maps are only looked
//! up, or drained and sorted, so the hash does not reach the output.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// A [`HashMap`] with [`FastHasher`].
pub(crate) type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<FastHasher>>;

/// The Fx hash of rustc: rotate, xor the word in, multiply.
#[derive(Clone, Copy, Default)]
pub(crate) struct FastHasher(u64);

const SEED: u64 = 0x51_7c_c1_b7_27_22_0a_95;

impl FastHasher {
    #[inline]
    fn add(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(SEED);
    }
}

impl Hasher for FastHasher {
    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            let mut word = [0u8; 8];
            word.copy_from_slice(c);
            self.add(u64::from_le_bytes(word));
        }
        let rest = chunks.remainder();
        if !rest.is_empty() {
            let mut word = [0u8; 8];
            word[..rest.len()].copy_from_slice(rest);
            self.add(u64::from_le_bytes(word));
        }
    }

    #[inline]
    fn write_u8(&mut self, i: u8) {
        self.add(u64::from(i));
    }

    #[inline]
    fn write_u32(&mut self, i: u32) {
        self.add(u64::from(i));
    }

    #[inline]
    fn write_u64(&mut self, i: u64) {
        self.add(i);
    }

    #[inline]
    fn write_i64(&mut self, i: i64) {
        self.add(i as u64);
    }

    #[inline]
    fn write_usize(&mut self, i: usize) {
        self.add(i as u64);
    }

    #[inline]
    fn finish(&self) -> u64 {
        self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_keys_hash_equal_and_a_map_finds_what_it_holds() {
        let mut map: FastMap<(usize, Vec<(usize, u32)>), u32> = FastMap::default();
        for k in 0..1000u32 {
            map.insert((k as usize, vec![(k as usize % 7, k)]), k);
        }
        assert_eq!(map.len(), 1000);
        for k in 0..1000u32 {
            assert_eq!(map.get(&(k as usize, vec![(k as usize % 7, k)])), Some(&k));
        }
        assert_eq!(map.get(&(3, vec![(4, 3)])), None);
    }
}
