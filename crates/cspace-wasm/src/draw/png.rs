//! A minimal PNG encoder (RGBA, 8 bits) with its own small deflate: one block of the fixed Huffman codes (RFC 1951
//! §3.2.6) and greedy matches against the previous pixel and the pixel above, which is what a raster of flat
//! regions repeats. Enough to embed a raster in an SVG figure or to save one, with no dependency: the Morph's
//! 360 × 360 chart went from 519 KB stored to a few tens of KB (issue 32).

fn crc32(bytes: &[u8]) -> u32 {
    let mut c = 0xffff_ffffu32;
    for &b in bytes {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xedb8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

fn adler32(bytes: &[u8]) -> u32 {
    let (mut a, mut b) = (1u32, 0u32);
    for &x in bytes {
        a = (a + x as u32) % 65521;
        b = (b + a) % 65521;
    }
    (b << 16) | a
}

fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let start = out.len();
    out.extend_from_slice(kind);
    out.extend_from_slice(data);
    let crc = crc32(&out[start..]);
    out.extend_from_slice(&crc.to_be_bytes());
}

/// A PNG of `w × h` packed RGBA pixels ([`super::palette::Rgba::packed`]), row-major.
pub fn encode(pixels: &[u32], w: usize, h: usize) -> Vec<u8> {
    let mut raw = Vec::with_capacity(h * (1 + 4 * w));
    for row in pixels.chunks(w.max(1)).take(h) {
        raw.push(0);
        for p in row {
            raw.extend_from_slice(&p.to_le_bytes());
        }
    }
    let mut z = vec![0x78, 0x01];
    deflate_fixed(&raw, 1 + 4 * w, &mut z);
    z.extend_from_slice(&adler32(&raw).to_be_bytes());
    let mut out = vec![0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
    let mut ihdr = Vec::with_capacity(13);
    ihdr.extend_from_slice(&(w as u32).to_be_bytes());
    ihdr.extend_from_slice(&(h as u32).to_be_bytes());
    ihdr.extend_from_slice(&[8, 6, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(&mut out, b"IDAT", &z);
    chunk(&mut out, b"IEND", &[]);
    out
}

/// Bits written least significant first, as deflate packs them.
struct Bits<'a> {
    out: &'a mut Vec<u8>,
    acc: u64,
    n: u32,
}

impl Bits<'_> {
    /// The low `n` bits of v, least significant first (extra bits, block headers).
    fn put(&mut self, v: u32, n: u32) {
        self.acc |= (v as u64) << self.n;
        self.n += n;
        while self.n >= 8 {
            self.out.push(self.acc as u8);
            self.acc >>= 8;
            self.n -= 8;
        }
    }
    /// A Huffman code of `n` bits, most significant first.
    fn code(&mut self, c: u32, n: u32) {
        self.put(c.reverse_bits() >> (32 - n), n);
    }
    fn flush(&mut self) {
        if self.n > 0 {
            self.out.push(self.acc as u8);
        }
        (self.acc, self.n) = (0, 0);
    }
}

/// Literal/length symbol s in the fixed code (RFC 1951 §3.2.6).
fn fixed_symbol(b: &mut Bits, s: u32) {
    match s {
        0..=143 => b.code(0x30 + s, 8),
        144..=255 => b.code(0x190 + s - 144, 9),
        256..=279 => b.code(s - 256, 7),
        _ => b.code(0xc0 + s - 280, 8),
    }
}

const LEN_BASE: [u16; 29] = [
    3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131,
    163, 195, 227, 258,
];
const LEN_EXTRA: [u8; 29] = [
    0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0,
];
const DIST_BASE: [u16; 30] = [
    1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769, 1025, 1537,
    2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577,
];
const DIST_EXTRA: [u8; 30] = [
    0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13,
    13,
];

/// A match of `len` (3…258) bytes at distance `dist` (1…32,768).
fn put_match(b: &mut Bits, len: usize, dist: usize) {
    let k = LEN_BASE
        .iter()
        .rposition(|&l| l as usize <= len)
        .unwrap_or(0);
    fixed_symbol(b, 257 + k as u32);
    b.put((len - LEN_BASE[k] as usize) as u32, LEN_EXTRA[k] as u32);
    let d = DIST_BASE
        .iter()
        .rposition(|&x| x as usize <= dist)
        .unwrap_or(0);
    b.code(d as u32, 5);
    b.put((dist - DIST_BASE[d] as usize) as u32, DIST_EXTRA[d] as u32);
}

/// `data` as one final deflate block of fixed codes, matching greedily against the byte 4 back (the previous pixel)
/// and `stride` back (the pixel above); appended to `out`.
fn deflate_fixed(data: &[u8], stride: usize, out: &mut Vec<u8>) {
    let mut b = Bits { out, acc: 0, n: 0 };
    b.put(1, 1);
    b.put(1, 2);
    let mut i = 0;
    while i < data.len() {
        let run = |d: usize| {
            if d == 0 || d > i || d > 32_768 {
                return 0;
            }
            let max = (data.len() - i).min(258);
            (0..max)
                .take_while(|&k| data[i + k] == data[i + k - d])
                .count()
        };
        let (len, dist) = [4, stride]
            .into_iter()
            .map(|d| (run(d), d))
            .max()
            .unwrap_or((0, 0));
        if len >= 3 {
            put_match(&mut b, len, dist);
            i += len;
        } else {
            fixed_symbol(&mut b, data[i] as u32);
            i += 1;
        }
    }
    fixed_symbol(&mut b, 256);
    b.flush();
}

/// Standard base64 with padding.
pub fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                s.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checksums_and_base64_match_known_values() {
        assert_eq!(crc32(b"IEND"), 0xae42_6082);
        assert_eq!(adler32(b"Wikipedia"), 0x11e6_0398);
        assert_eq!(base64(b"Man"), "TWFu");
        assert_eq!(base64(b"Ma"), "TWE=");
        let png = encode(&[0xff00_00ff, 0xff00_ff00], 2, 1);
        assert_eq!(&png[1..4], b"PNG");
        assert_eq!(&png[png.len() - 8..png.len() - 4], b"IEND");
    }

    /// The deflate stream inflates (by miniz_oxide, a test oracle only) to the filtered rows, on flat regions,
    /// noise and an empty image, and flat regions shrink by far.
    #[test]
    fn the_deflate_stream_inflates_back() {
        let flat: Vec<u32> = (0..360 * 360)
            .map(|k| {
                if (k % 360) < 120 || k / 360 > 300 {
                    0xff00_80ff
                } else {
                    0xffff_ffff
                }
            })
            .collect();
        let mut seed = 7u64;
        let noise: Vec<u32> = (0..97 * 31)
            .map(|_| {
                seed = seed
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (seed >> 32) as u32
            })
            .collect();
        for (pixels, w, h) in [(&flat[..], 360, 360), (&noise[..], 97, 31), (&[][..], 0, 0)] {
            let mut raw = Vec::new();
            for row in pixels.chunks(w.max(1)).take(h) {
                raw.push(0);
                for p in row {
                    raw.extend_from_slice(&p.to_le_bytes());
                }
            }
            let mut z = Vec::new();
            deflate_fixed(&raw, 1 + 4 * w, &mut z);
            let back = miniz_oxide::inflate::decompress_to_vec(&z).expect("a valid deflate stream");
            assert_eq!(back, raw, "{w} × {h}");
        }
        let png = encode(&flat, 360, 360);
        assert!(
            png.len() < 20_000,
            "the flat chart's PNG is {} bytes",
            png.len()
        );
    }
}
