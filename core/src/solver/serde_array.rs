//! Serde for `[T; N]` at any N, in the form serde itself gives fixed-size arrays: a tuple of
//! N elements, with no length. Serde implements arrays only up to N = 32 and not for a
//! generic const N, hence this module, used as `#[serde(with = "serde_array")]` (and
//! `serde_array::nested` for `[[T; N]; M]`). The form is the same, so the bytes are the same:
//! bincode writes a tuple's elements one after the other, exactly as it writes serde's own
//! `[f64; 14]`, and the FMU's serialized state keeps its format.

use serde::de::{Deserialize, Deserializer, Error, SeqAccess, Visitor};
use serde::ser::{Serialize, SerializeTuple, Serializer};
use std::fmt;
use std::marker::PhantomData;

pub fn serialize<S: Serializer, T: Serialize, const N: usize>(
    a: &[T; N],
    s: S,
) -> Result<S::Ok, S::Error> {
    let mut tuple = s.serialize_tuple(N)?;
    for x in a {
        tuple.serialize_element(x)?;
    }
    tuple.end()
}

pub fn deserialize<'de, D, T, const N: usize>(d: D) -> Result<[T; N], D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de> + Copy + Default,
{
    d.deserialize_tuple(N, ArrayVisitor::<T, N>(PhantomData))
}

struct ArrayVisitor<T, const N: usize>(PhantomData<T>);

impl<'de, T: Deserialize<'de> + Copy + Default, const N: usize> Visitor<'de>
    for ArrayVisitor<T, N>
{
    type Value = [T; N];

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "an array of length {N}")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[T; N], A::Error> {
        let mut a = [T::default(); N];
        for (i, x) in a.iter_mut().enumerate() {
            *x = seq
                .next_element()?
                .ok_or_else(|| A::Error::invalid_length(i, &self))?;
        }
        Ok(a)
    }
}

/// An array as one element of an outer array, in the same tuple form.
#[derive(Clone, Copy)]
struct Row<T, const N: usize>([T; N]);

impl<T: Copy + Default, const N: usize> Default for Row<T, N> {
    fn default() -> Self {
        Row([T::default(); N])
    }
}

impl<T: Serialize, const N: usize> Serialize for Row<T, N> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serialize(&self.0, s)
    }
}

impl<'de, T: Deserialize<'de> + Copy + Default, const N: usize> Deserialize<'de> for Row<T, N> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        deserialize(d).map(Row)
    }
}

/// `[[T; N]; M]` as a tuple of M tuples of N elements.
pub mod nested {
    use super::Row;
    use serde::de::{Deserialize, Deserializer};
    use serde::ser::{Serialize, SerializeTuple, Serializer};

    pub fn serialize<S, T, const N: usize, const M: usize>(
        a: &[[T; N]; M],
        s: S,
    ) -> Result<S::Ok, S::Error>
    where
        S: Serializer,
        T: Serialize + Copy,
    {
        let mut tuple = s.serialize_tuple(M)?;
        for row in a {
            tuple.serialize_element(&Row(*row))?;
        }
        tuple.end()
    }

    pub fn deserialize<'de, D, T, const N: usize, const M: usize>(
        d: D,
    ) -> Result<[[T; N]; M], D::Error>
    where
        D: Deserializer<'de>,
        T: Deserialize<'de> + Copy + Default,
    {
        let rows: [Row<T, N>; M] = super::deserialize(d)?;
        Ok(rows.map(|row| row.0))
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Dense, Tolerance};
    use bincode::Options;
    use serde::{Deserialize, Serialize};

    /// The FMU's options (src/fmi/snapshot.rs).
    fn options() -> impl Options {
        bincode::DefaultOptions::new()
    }

    /// The solver's types as they were before they became generic: `DIM = 14` and serde's
    /// own array impls.
    #[derive(Serialize, Deserialize, Debug, PartialEq)]
    struct OldDense {
        t0: f64,
        h: f64,
        r: [[f64; 14]; 5],
    }

    #[derive(Serialize, Deserialize, Debug, PartialEq)]
    struct OldTolerance {
        rtol: f64,
        atol: [f64; 14],
        controlled: [bool; 14],
    }

    /// Distinct values with varied bit patterns (negative, subnormal, infinite, NaN).
    fn value(k: usize) -> f64 {
        match k % 7 {
            0 => -(k as f64) / 3.0,
            1 => f64::MIN_POSITIVE / (k as f64 + 2.0),
            2 => f64::INFINITY,
            3 => f64::from_bits(0x7ff8_0000_0000_0000 | k as u64),
            _ => (k as f64).sqrt() * 1e10,
        }
    }

    fn bits(x: &[f64]) -> Vec<u64> {
        x.iter().map(|v| v.to_bits()).collect()
    }

    #[test]
    fn dense_14_encodes_as_before() {
        let r: [[f64; 14]; 5] = std::array::from_fn(|k| std::array::from_fn(|i| value(14 * k + i)));
        let new = Dense {
            t0: 0.25,
            h: 1e-3,
            r,
        };
        let old = OldDense {
            t0: 0.25,
            h: 1e-3,
            r,
        };
        let bytes = options().serialize(&new).unwrap();
        assert_eq!(bytes, options().serialize(&old).unwrap());
        // By hand: t0, h and the 70 coefficients row by row, 8 bytes each, little endian.
        let mut expected = Vec::new();
        for x in [0.25, 1e-3].iter().chain(r.iter().flatten()) {
            expected.extend_from_slice(&x.to_le_bytes());
        }
        assert_eq!(bytes.len(), 8 * 72);
        assert_eq!(bytes, expected);
        let back: Dense<14> = options().deserialize(&bytes).unwrap();
        assert_eq!((back.t0, back.h), (0.25, 1e-3));
        for (got, want) in back.r.iter().zip(&r) {
            assert_eq!(bits(got), bits(want));
        }
    }

    #[test]
    fn tolerance_14_encodes_as_before() {
        let atol: [f64; 14] = std::array::from_fn(value);
        let controlled: [bool; 14] = std::array::from_fn(|i| i % 3 != 1);
        let new = Tolerance {
            rtol: 1e-6,
            atol,
            controlled,
        };
        let old = OldTolerance {
            rtol: 1e-6,
            atol,
            controlled,
        };
        let bytes = options().serialize(&new).unwrap();
        assert_eq!(bytes, options().serialize(&old).unwrap());
        // By hand: rtol, the 14 atol, then one byte 0/1 per flag.
        let mut expected = Vec::new();
        for x in [1e-6].iter().chain(&atol) {
            expected.extend_from_slice(&x.to_le_bytes());
        }
        expected.extend(controlled.iter().map(|&c| c as u8));
        assert_eq!(bytes.len(), 8 * 15 + 14);
        assert_eq!(bytes, expected);
        let back: Tolerance<14> = options().deserialize(&bytes).unwrap();
        assert_eq!(back.rtol, 1e-6);
        assert_eq!(bits(&back.atol), bits(&atol));
        assert_eq!(back.controlled, controlled);
    }

    #[test]
    fn bytes_of_the_old_types_decode_into_the_new() {
        let r: [[f64; 14]; 5] = std::array::from_fn(|k| std::array::from_fn(|i| (k * i) as f64));
        let old = OldDense {
            t0: -1.0,
            h: 0.5,
            r,
        };
        let new: Dense<14> = options()
            .deserialize(&options().serialize(&old).unwrap())
            .unwrap();
        assert_eq!(
            new,
            Dense {
                t0: -1.0,
                h: 0.5,
                r
            }
        );
    }

    #[test]
    fn a_short_array_is_refused() {
        // A sequence of 2 where 3 are expected is an error, not an array padded with defaults.
        use serde::de::value::{Error, SeqDeserializer};
        let short = SeqDeserializer::<_, Error>::new([1.0f64, 2.0].into_iter());
        let e = super::deserialize::<_, f64, 3>(short).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid length 2, expected an array of length 3"
        );
        let full = SeqDeserializer::<_, Error>::new([1.0f64, 2.0, 3.0].into_iter());
        assert_eq!(
            super::deserialize::<_, f64, 3>(full).unwrap(),
            [1.0, 2.0, 3.0]
        );
    }

    #[test]
    fn dimensions_above_32_work() {
        // Serde's own impls stop at 32; the helper does not.
        let tol = Tolerance {
            rtol: 0.5,
            atol: [0.25; 40],
            controlled: [false; 40],
        };
        let bytes = options().serialize(&tol).unwrap();
        assert_eq!(bytes.len(), 8 * 41 + 40);
        assert_eq!(options().deserialize::<Tolerance<40>>(&bytes).unwrap(), tol);
    }
}
