//! The givens' generator: the same seed gives the same exercise in every release, on every
//! machine (integers only until a given is made, no float rounding in the drawing).
//!
//! It is SplitMix64 (Steele, Lea and Flood, 2014: the generator `java.util.SplittableRandom`
//! seeds with), started from the kind's name and the seed: `state = fnv1a64(name) ^ seed ·
//! 0x9E3779B97F4A7C15`. A kind draws its givens in a fixed order from it; changing that order
//! or a range changes every exercise of the kind, which the golden seed-to-givens pairs of
//! the tests refuse.

/// The 64-bit FNV-1a hash of `bytes` (also the hash `--for NAME` makes a seed from).
#[must_use]
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

/// The seed of a student's own exercise: the FNV-1a hash of their name (or ID) as written,
/// surrounding spaces left out and letters in lower case, reduced to 1…2³²−1 (`--for NAME`).
#[must_use]
pub fn seed_for(name: &str) -> u64 {
    let h = fnv1a64(name.trim().to_lowercase().as_bytes());
    h % super::MAX_SEED + 1
}

/// A stream of draws for one exercise.
#[derive(Clone, Debug)]
pub struct Draw {
    state: u64,
}

impl Draw {
    /// The draws of the kind `kind` at `seed`.
    #[must_use]
    pub fn new(kind: &str, seed: u64) -> Draw {
        Draw { state: fnv1a64(kind.as_bytes()) ^ seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) }
    }

    /// The next 64 random bits (SplitMix64).
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A whole number in `lo..=hi` (by the remainder: the bias, under 2⁻⁵⁰ for these ranges,
    /// does not matter for exercises, and the remainder is the same everywhere).
    pub fn int(&mut self, lo: i64, hi: i64) -> i64 {
        let span = (hi - lo + 1).max(1).unsigned_abs();
        lo + (self.next_u64() % span) as i64
    }

    /// One of `items`.
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.int(0, items.len() as i64 - 1) as usize]
    }

    /// A multiple of `step` degrees in `lo..=hi` (both multiples of it).
    pub fn degrees(&mut self, lo: i64, hi: i64, step: i64) -> f64 {
        (self.int(lo / step, hi / step) * step) as f64
    }

    /// A coin.
    pub fn coin(&mut self) -> bool {
        self.next_u64() >> 63 == 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_generator_is_splitmix64() {
        // SplitMix64's reference output from state 0 (the first three of Vigna's splitmix64.c).
        let mut d = Draw { state: 0 };
        assert_eq!([d.next_u64(), d.next_u64(), d.next_u64()], [0xe220_a839_7b1d_cdaf, 0x6e78_9e6a_a1b9_65f4, 0x06c4_5d18_8009_454f]);
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c, "FNV-1a's published value of \"a\"");
    }

    #[test]
    fn draws_stay_in_range_and_seeds_for_names_are_stable() {
        let mut d = Draw::new("quat", 7);
        for _ in 0..1000 {
            assert!((-3..=4).contains(&d.int(-3, 4)));
            let a = d.degrees(-90, 90, 15);
            assert!((-90.0..=90.0).contains(&a) && a % 15.0 == 0.0);
        }
        assert_eq!(seed_for("  Ada Lovelace "), seed_for("ada lovelace"));
        assert_ne!(seed_for("ada"), seed_for("adb"));
        assert!((1..=super::super::MAX_SEED).contains(&seed_for("")));
    }
}
